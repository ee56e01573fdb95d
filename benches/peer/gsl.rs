//! GSL as an optional peer for the benchmarks and `elliptic-report` (cargo feature `gsl`, off
//! by default): the one FFI declaration, linking the system GSL (Debian: `libgsl-dev`). GSL
//! is GPL: this file is compiled only into `benches/elliptic.rs` and the `kirchhoff-audit`
//! binary built with `--features gsl`, never into the library or the default binary.

use std::os::raw::{c_int, c_void};

#[link(name = "gsl")]
#[link(name = "gslcblas")]
unsafe extern "C" {
    fn gsl_sf_elljac_e(u: f64, m: f64, sn: *mut f64, cn: *mut f64, dn: *mut f64) -> c_int;
    fn gsl_set_error_handler_off() -> *mut c_void;
}

/// Turns off GSL's default error handler (which aborts on a domain error, e.g. m > 1), so
/// that an error is a status code and NaN; call once before [`elljac`].
pub fn init() {
    // SAFETY: no arguments; replaces a process-wide handler pointer, before any GSL call.
    unsafe {
        gsl_set_error_handler_off();
    }
}

/// GSL's `gsl_sf_elljac_e(u, m)`: (sn, cn, dn), NaN where GSL reports an error.
#[inline(never)]
pub fn elljac(u: f64, m: f64) -> (f64, f64, f64) {
    let (mut sn, mut cn, mut dn) = (0.0, 0.0, 0.0);
    // SAFETY: the three out-pointers are valid, distinct f64 locations for the call.
    let status = unsafe { gsl_sf_elljac_e(u, m, &mut sn, &mut cn, &mut dn) };
    if status != 0 {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    (sn, cn, dn)
}
