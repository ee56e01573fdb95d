//! Criterion benchmarks of the exact algebra and of the whole audit. The heavy algebra
//! operation is the paper's own: square a relation linear in φ_s in six symbols and
//! eliminate φ_s against the first integral by a resultant. The audit benchmark runs every
//! entry of the seed ledger, both verdicts.

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_audit::algebra::{Context, Poly, Sym, parse, resultant};
use std::hint::black_box;

fn ctx() -> Context {
    let mut c = Context::new();
    for (n, d) in [("a", 0), ("b", 0), ("k0", -1), ("tau0", -1), ("C0", -2)] {
        c.constant(n, d);
    }
    c.angle("phi");
    c.declare_nonzero(&Poly::symbol(Sym::new("b")));
    c
}

fn bench_algebra(crit: &mut Criterion) {
    let c = ctx();
    let comb5 = parse(
        "4*b*tau0*phi_s - 3*(1 - a)*k0^2*cos(2*phi) - 2*(b + a - 1)*k0^2 + 4*C0 + b*tau0^2",
        &c,
    )
    .expect("parses");
    let first_integral = parse("b*phi_s^2 - (1 - a)*k0^2*sin(phi)^2 - C0", &c).expect("parses");
    let phi_s = Sym::new("phi_s");
    crit.bench_function("square and eliminate phi_s (resultant, 6 symbols)", |b| {
        b.iter(|| {
            let sq = c.reduce(&black_box(&comb5).mul(&comb5));
            resultant(&sq, black_box(&first_integral), phi_s, &c).expect("resultant")
        })
    });
    crit.bench_function("parse comb-coeff C", |b| {
        b.iter(|| {
            parse(
                black_box(
                    "8*b*tau0^2*((1 - a)*k0^2 + 2*C0) - (2*(b + a - 1)*k0^2 - 4*C0 - b*tau0^2)^2",
                ),
                &c,
            )
        })
    });
}

fn bench_audit(crit: &mut Criterion) {
    let ledger =
        kirchhoff_audit::audit::parse_ledger(kirchhoff_audit::report::SEED_LEDGER).expect("ledger");
    let mut group = crit.benchmark_group("audit");
    group.sample_size(10);
    group.bench_function("whole seed ledger, both verdicts", |b| {
        b.iter(|| kirchhoff_audit::audit::run(black_box(&ledger)).expect("audits"))
    });
    group.finish();
}

criterion_group!(benches, bench_algebra, bench_audit);
criterion_main!(benches);
