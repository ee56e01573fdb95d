//! Randomized sweep of the fixed-parameter form (`JacobiFixedM`, the tables of
//! `src/elliptic/piecewise.rs`), far beyond the proptest case counts: for each of N
//! parameters (m1 uniform in (0, 1), log-uniform down to 1e-12 and down to 1e-32) one form
//! and 2000 arguments (uniform in [-200, 200], near the zeros n K (1 ± 5e-11) for n up to
//! 2000, log-uniform in [1e-8, 1e4], and within 5e-4 of n K for n < 8). The reference is
//! the independent double-double path `hp::sn_cn_dn_dd` for m1 >= 1e-12 (below, where that
//! path loses accuracy, the fresh-parameter routines, which differ in method); am is
//! compared with `jacobi_am_from_m1`. Prints the largest error per function and where.
//!
//! `cargo run --release --example fixed_m_sweep -- 600`

use kirchhoff_audit::elliptic::dd::DD;
use kirchhoff_audit::elliptic::hp::sn_cn_dn_dd;
use kirchhoff_audit::elliptic::inputs::unit_stream;
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;

fn main() {
    let mut next = unit_stream(12345);
    let count: usize = match std::env::args().nth(1).map(|s| s.parse()) {
        None => 300,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("fixed_m_sweep: the argument must be a count of parameters: {e}");
            std::process::exit(2);
        }
    };
    let names = ["sn", "cn", "dn", "am"];
    // worst[0]: against the double-double path, worst[1]: against the fresh routines
    let mut worst = [[(0.0f64, 0.0, 0.0); 4]; 2];
    for i in 0..count {
        let m1 = match i % 3 {
            0 => next(),
            1 => 10f64.powf(-12.0 * next()),
            _ => 10f64.powf(-32.0 * next()),
        };
        let j = JacobiFixedM::from_m1(m1).expect("m1 in (0, 1]");
        let k = j.quarter_period();
        for q in 0..2000 {
            let u = match q % 4 {
                0 => (next() - 0.5) * 400.0,
                1 => (next() * 2000.0).floor() * k * (1.0 + (next() - 0.5) * 1e-10),
                2 => 10f64.powf(-8.0 + 12.0 * next()),
                _ => (next() * 8.0).floor() * k + (next() - 0.5) * 1e-3,
            };
            let truth = if m1 >= 1e-12 {
                let (s, c, d) = sn_cn_dn_dd(u, m1);
                [s, c, d]
            } else {
                let (s, c, d) = jacobi_sn_cn_dn_from_m1(u, m1);
                [s, c, d].map(DD::from_f64)
            };
            let (sn, cn, dn) = j.sn_cn_dn(u);
            let e = [
                ulp_error(sn, truth[0]),
                ulp_error(cn, truth[1]),
                ulp_error(dn, truth[2]),
                ulp_error(j.am(u), DD::from_f64(jacobi_am_from_m1(u, m1))),
            ];
            let w = &mut worst[usize::from(m1 < 1e-12)];
            for f in 0..4 {
                // a NaN error counts as the worst
                if e[f].is_nan() || e[f] > w[f].0 {
                    w[f] = (e[f], u, m1);
                }
            }
        }
    }
    for (w, against) in worst.iter().zip(["hp::sn_cn_dn_dd", "the fresh routines"]) {
        println!("against {against} (am: against jacobi_am_from_m1):");
        for (name, (e, u, m1)) in names.iter().zip(w) {
            println!("  {name}: {e:.3} ulp at u = {u:e}, m1 = {m1:e}");
        }
    }
}
