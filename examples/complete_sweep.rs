//! The largest errors of `complete_k`, `complete_e` and their `_from_m1` forms: on every row
//! of the reference data (`tests/data/elliptic_complete.csv`, mpmath) and on random points
//! against the double-double AGMs of `hp.rs` (DLMF 19.8.1, 19.8.6): m1 uniform in (0, 1],
//! m1 log-uniform in [1e-300, 1], m uniform in [0, 1) (m1 = 1 - m exact as a double-double),
//! m = 1 - m1 rounded for m1 log-uniform in [1e-16, 1], and m < 0 with 1 - m log-uniform
//! in [1, 1e6]. Prints the worst point of each group.
//!
//! `cargo run --release --example complete_sweep -- 1000000`

use kirchhoff_audit::elliptic::dd::DD;
use kirchhoff_audit::elliptic::hp::{complete_e_dd, complete_k_dd};
use kirchhoff_audit::elliptic::inputs::unit_stream;
use kirchhoff_audit::elliptic::reference::{GivenAs, complete_rows};
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;

/// Worst (ulp, argument) of K and E.
#[derive(Default)]
struct Worst {
    k: (f64, f64),
    e: (f64, f64),
}

impl Worst {
    fn add(&mut self, arg: f64, k: f64, tk: DD, e: f64, te: DD) {
        let (ek, ee) = (ulp_error(k, tk), ulp_error(e, te));
        if ek > self.k.0 || ek.is_nan() {
            self.k = (ek, arg);
        }
        if ee > self.e.0 || ee.is_nan() {
            self.e = (ee, arg);
        }
    }

    fn print(&self, name: &str) {
        println!(
            "{name:<40} K {:.3} ulp (at {:e})   E {:.3} ulp (at {:e})",
            self.k.0, self.k.1, self.e.0, self.e.1
        );
    }
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200_000);
    let mut w = Worst::default();
    for r in complete_rows() {
        let (k, e) = match r.given {
            GivenAs::M => (complete_k(r.value), complete_e(r.value)),
            GivenAs::M1 => (complete_k_from_m1(r.value), complete_e_from_m1(r.value)),
        };
        w.add(r.value, k, r.k, e, r.e);
    }
    w.print("reference rows (mpmath)");

    let mut next = unit_stream(13);
    let truth = |m1: DD| (complete_k_dd(m1), complete_e_dd(m1));
    let mut groups: Vec<(&str, Worst)> = Vec::new();
    let mut w = Worst::default();
    for _ in 0..n {
        let m1 = 1.0 - next(); // (0, 1]
        let (tk, te) = truth(DD::from_f64(m1));
        w.add(m1, complete_k_from_m1(m1), tk, complete_e_from_m1(m1), te);
    }
    groups.push(("m1 uniform in (0, 1]", w));
    let mut w = Worst::default();
    for _ in 0..n {
        let m1 = 10f64.powf(-300.0 * next());
        let (tk, te) = truth(DD::from_f64(m1));
        w.add(m1, complete_k_from_m1(m1), tk, complete_e_from_m1(m1), te);
    }
    groups.push(("m1 log-uniform in [1e-300, 1]", w));
    let mut w = Worst::default();
    for _ in 0..n {
        let m = next();
        let (tk, te) = truth(DD::new(1.0, -m));
        w.add(m, complete_k(m), tk, complete_e(m), te);
    }
    groups.push(("m uniform in [0, 1)", w));
    let mut w = Worst::default();
    for _ in 0..n {
        let m = 1.0 - 10f64.powf(-16.0 * next());
        let (tk, te) = truth(DD::new(1.0, -m));
        w.add(m, complete_k(m), tk, complete_e(m), te);
    }
    groups.push(("m = 1 - m1 rounded, m1 in [1e-16, 1]", w));
    let mut w = Worst::default();
    for i in 0..n / 4 {
        let m = 1.0 - 10f64.powf(6.0 * next());
        let (tk, te) = truth(DD::new(1.0, -m));
        if i % 2 == 0 {
            w.add(m, complete_k(m), tk, complete_e(m), te);
        } else {
            let m1 = 1.0 - m;
            let (tk, te) = truth(DD::from_f64(m1));
            w.add(m, complete_k_from_m1(m1), tk, complete_e_from_m1(m1), te);
        }
    }
    groups.push(("m < 0, 1 - m log-uniform in [1, 1e6]", w));
    for (name, w) in &groups {
        w.print(name);
    }
}
