//! ns per call of `complete_k`, `complete_e` and their `_from_m1` forms beside `f64::sin`
//! on the bulk timing points (`bench_inputs`, as `benches/elliptic.rs` and
//! `elliptic-report`): each routine in its own loop over 1024 points (8 KiB of arguments;
//! with 4096, 32 KiB streamed through L1 per round evicted table rows and the figures moved
//! from run to run), the loops run in interleaved rounds, the fastest round of each counts
//! (the least disturbed on a shared machine) and the median round is printed beside it.
//! `benches/scipy_complete.py` times SciPy's Cephes routines the same way, to run right
//! after this one.
//!
//! `cargo run --release --example complete_timing -- 3000`

use kirchhoff_audit::elliptic::inputs::bench_inputs;
use kirchhoff_audit::elliptic::*;
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(400);
    let pts = bench_inputs(1024);
    let m: Vec<f64> = pts.iter().map(|p| p.param.m()).collect();
    let m1: Vec<f64> = pts.iter().map(|p| p.param.m1()).collect();
    let u: Vec<f64> = pts.iter().map(|p| p.u).collect();
    type Loop<'a> = (&'static str, Box<dyn Fn() -> f64 + 'a>);
    let loops: Vec<Loop> = vec![
        (
            "f64::sin",
            Box::new(|| black_box(&u).iter().map(|x| x.sin()).sum()),
        ),
        (
            "complete_k",
            Box::new(|| black_box(&m).iter().map(|&x| complete_k(x)).sum()),
        ),
        (
            "complete_e",
            Box::new(|| black_box(&m).iter().map(|&x| complete_e(x)).sum()),
        ),
        (
            "complete_k_from_m1",
            Box::new(|| black_box(&m1).iter().map(|&x| complete_k_from_m1(x)).sum()),
        ),
        (
            "complete_e_from_m1",
            Box::new(|| black_box(&m1).iter().map(|&x| complete_e_from_m1(x)).sum()),
        ),
    ];
    let mut times = vec![Vec::with_capacity(rounds); loops.len()];
    for _ in 0..rounds {
        for (t, (_, f)) in times.iter_mut().zip(&loops) {
            let start = Instant::now();
            black_box(f());
            t.push(start.elapsed().as_secs_f64() * 1e9 / m.len() as f64);
        }
    }
    let sin_best = times[0].iter().copied().fold(f64::INFINITY, f64::min);
    for (t, (name, _)) in times.iter_mut().zip(&loops) {
        t.sort_by(f64::total_cmp);
        println!(
            "{name:<20} fastest {:6.2} ns ({:.2} sin)   median {:6.2} ns",
            t[0],
            t[0] / sin_best,
            t[t.len() / 2]
        );
    }
}
