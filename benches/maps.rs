//! Benchmark of one parameter map: the energy per period of the smooth lattice over a
//! 16 × 16 grid in (a, b) (512-point trapezoidal quadrature per cell, rayon across cells),
//! and the cheap quartic-root map over 128 × 128 for comparison.

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_audit::rod::maps::{energy_map_ab, linspace, quartic_positive_root_map};
use kirchhoff_audit::rod::params::RodParams;
use std::hint::black_box;

fn maps(c: &mut Criterion) {
    let base = RodParams::new(0.5, 1.0, 1.0, 0.5)
        .and_then(|p| p.with_modulus(0.8))
        .expect("a valid rod");
    c.bench_function("energy_map_ab 16x16", |bench| {
        bench.iter(|| {
            energy_map_ab(
                black_box(&base),
                linspace(0.05, 0.95, 16),
                linspace(0.1, 3.0, 16),
            )
        })
    });
    c.bench_function("quartic_positive_root_map 128x128", |bench| {
        bench.iter(|| {
            quartic_positive_root_map(
                linspace(0.05, 4.0, 128),
                linspace(0.01, 3.0, 128),
                black_box(1.0),
            )
        })
    });
}

criterion_group!(benches, maps);
criterion_main!(benches);
