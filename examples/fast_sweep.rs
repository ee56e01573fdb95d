//! The fast tier's largest errors against the double-double path of `hp.rs` (the accurate
//! tier below m1 = 1e-12, where `hp.rs` is not valid) on random points: |u| log-uniform in
//! [1e-3, 31.6], a fifth negative, m1 uniform in (0, 1), log-uniform down to 1e-12 and down
//! to 1e-300; then the time per call of both tiers next to `f64::sin` on the bulk timing
//! points (`bench_inputs`), all of them and split at u = 0.5 (mostly unreduced below,
//! mostly reduced above).
//!
//! `cargo run --release --example fast_sweep -- 200000`

use kirchhoff_audit::elliptic::dd::DD;
use kirchhoff_audit::elliptic::hp::sn_cn_dn_dd;
use kirchhoff_audit::elliptic::inputs::{bench_inputs, unit_stream};
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let mut next = unit_stream(7);
    let mut worst = [(0.0f64, 0.0, 0.0); 3];
    for i in 0..n {
        let m1 = match i % 3 {
            0 => next(),
            1 => 10f64.powf(-12.0 * next()),
            _ => 10f64.powf(-300.0 * next()),
        };
        let u = 10f64.powf(-3.0 + 4.5 * next()) * if i % 5 == 0 { -1.0 } else { 1.0 };
        let (s, c, d) = jacobi_sn_cn_dn_from_m1(u, m1);
        // hp.rs is valid for m1 >= 1e-12; below, the accurate tier (<= 1 ulp) is the truth
        let (ts, tc, td) = if m1 >= 1e-12 {
            sn_cn_dn_dd(u, m1)
        } else {
            let (a, b, c) = jacobi_sn_cn_dn_from_m1_accurate(u, m1);
            (DD::from_f64(a), DD::from_f64(b), DD::from_f64(c))
        };
        for (k, (v, t)) in [(s, ts), (c, tc), (d, td)].into_iter().enumerate() {
            let e = ulp_error(v, t);
            if e > worst[k].0 || e.is_nan() {
                worst[k] = (e, u, m1);
            }
        }
    }
    for (name, w) in ["sn", "cn", "dn"].iter().zip(worst) {
        println!("{name}: {:.3} ulp at u = {:e}, m1 = {:e}", w.0, w.1, w.2);
    }
    let all = bench_inputs(512);
    let small: Vec<_> = all.iter().filter(|p| p.u < 0.5).cloned().collect();
    let large: Vec<_> = all.iter().filter(|p| p.u >= 0.5).cloned().collect();
    for (name, pts) in [("all", &all), ("u < 0.5", &small), ("u >= 0.5", &large)] {
        println!("{name}: {} points", pts.len());
        let time = |f: &dyn Fn(f64, Parameter) -> f64, reps: usize| {
            let t = std::time::Instant::now();
            let mut acc = 0.0;
            for _ in 0..reps {
                for p in black_box(pts) {
                    acc += f(p.u, p.param);
                }
            }
            black_box(acc);
            t.elapsed().as_nanos() as f64 / (reps * pts.len()) as f64
        };
        for _ in 0..3 {
            let sin = time(&|u, _| u.sin(), 4000);
            let fast = time(
                &|u, p| {
                    let (s, c, d) = jacobi_sn_cn_dn_param(u, p);
                    s + c + d
                },
                1000,
            );
            let acc = time(
                &|u, p| {
                    let (s, c, d) = jacobi_sn_cn_dn_param_accurate(u, p);
                    s + c + d
                },
                300,
            );
            println!("sin {sin:.2} ns; fast {fast:.1} ns; accurate {acc:.1} ns");
        }
    }
}
