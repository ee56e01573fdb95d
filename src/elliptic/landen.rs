//! Classic baselines, kept for comparison in `elliptic-report` and the benchmarks:
//!
//! * K and E by the arithmetic-geometric mean (DLMF 19.8.1, 19.8.2; Abramowitz & Stegun
//!   17.6): a0 = 1, b0 = sqrt(m1), c0 = sqrt(m), K = π/(2 a_N), E = K (1 - Σ 2^{n-1} c_n²),
//!   with c_{n+1} = c_n²/(4 a_{n+1}) to avoid the cancellation in (a_n - b_n)/2.
//! * sn, cn, dn, am by the descending Landen transformation in its AGM form (A&S 16.4.3,
//!   the method of GSL's `gsl_sf_elljac_e` and Cephes' `ellpj`): φ_N = 2^N a_N u, then
//!   φ_{n-1} = (φ_n + asin(c_n sin φ_n / a_n))/2, sn = sin φ0, cn = cos φ0,
//!   dn = cos φ0 / cos(φ1 - φ0), am = φ0.
//!
//! Domain 0 <= m <= 1 given as (m, m1). No argument reduction: the error grows with |u|
//! (φ_N carries the rounding of 2^N a_N u), which is the behaviour of the libraries the issue
//! compares against. Accuracy: measured in `ELLIPTIC.md`, not promised.

use super::parameter::Parameter;

/// The AGM sequence length needed for double precision (|c_n| < 2^-53 a_n).
const MAX_STEPS: usize = 40;

/// K and E by the AGM, parameter 0 <= m <= 1.
pub fn agm_complete_k_e(p: Parameter) -> (f64, f64) {
    let (m, m1) = (p.m(), p.m1());
    if m.is_nan() || m1.is_nan() || !(0.0..=1.0).contains(&m) || m1 < 0.0 {
        return (f64::NAN, f64::NAN);
    }
    if m1 == 0.0 {
        return (f64::INFINITY, 1.0);
    }
    let mut a = 1.0;
    let mut b = m1.sqrt();
    let mut c2 = m; // c_n², n = 0
    let mut sum = 0.5 * c2; // 2^{-1} c_0²
    let mut pow = 0.5;
    for _ in 0..MAX_STEPS {
        let an = 0.5 * (a + b);
        // c_{n+1} = c_n²/(4 a_{n+1}), so c_{n+1}² = c_n⁴/(16 a_{n+1}²)
        let c_next2 = c2 * c2 / (16.0 * an * an);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        sum += pow * c_next2;
        c2 = c_next2;
        if c2 < 1e-34 * a * a {
            break;
        }
    }
    let k = std::f64::consts::FRAC_PI_2 / a;
    (k, k * (1.0 - sum))
}

/// sn, cn, dn, am by descending Landen (AGM form), parameter 0 <= m <= 1.
pub fn landen_sn_cn_dn_am(u: f64, p: Parameter) -> (f64, f64, f64, f64) {
    let (m, m1) = (p.m(), p.m1());
    if u.is_nan() || m.is_nan() || m1.is_nan() || !(0.0..=1.0).contains(&m) || m1 < 0.0 {
        return (f64::NAN, f64::NAN, f64::NAN, f64::NAN);
    }
    if m1 == 0.0 {
        let s = 1.0 / u.cosh();
        return (u.tanh(), s, s, u.sinh().atan());
    }
    if m == 0.0 {
        return (u.sin(), u.cos(), 1.0, u);
    }
    let mut a = [0.0f64; MAX_STEPS + 1];
    let mut c = [0.0f64; MAX_STEPS + 1];
    a[0] = 1.0;
    let mut b = m1.sqrt();
    c[0] = m.sqrt();
    let mut n = 0;
    while n < MAX_STEPS {
        let an = 0.5 * (a[n] + b);
        c[n + 1] = 0.5 * (a[n] - b);
        b = (a[n] * b).sqrt();
        a[n + 1] = an;
        n += 1;
        if c[n].abs() < f64::EPSILON * a[n] {
            break;
        }
    }
    let mut phi = (1u64 << n) as f64 * a[n] * u;
    let mut phi_prev = phi;
    for j in (1..=n).rev() {
        phi_prev = phi;
        phi = 0.5 * (phi + (c[j] * phi.sin() / a[j]).asin());
    }
    let (s, co) = phi.sin_cos();
    (s, co, co / (phi_prev - phi).cos(), phi)
}
