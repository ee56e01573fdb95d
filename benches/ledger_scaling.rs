//! Cost of the audit against the number of ledger entries: a synthetic ledger of N entries
//! (a chain of one-line equations, every fifth printed with a slip, so that the typo and
//! failure paths run too) audited for N = 100 … 4 000. Criterion reports the time per
//! audit; the per-entry cost (time / N) must stay flat for the cost to be linear.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kirchhoff_audit::audit::{parse_ledger, run};
use std::fmt::Write;
use std::hint::black_box;

fn synthetic_ledger(n: usize) -> String {
    let mut s = String::from(
        "title: synthetic chain\ndeclare constant k0 tau0 -1\ndeclare constant X -2\n\
         entry c0\nprinted: X = k0*tau0\nstep: given\n",
    );
    for i in 1..n {
        let rhs = if i % 5 == 0 { "2*k0*tau0" } else { "k0*tau0" };
        let _ = write!(s, "entry c{i}\nprinted: X = {rhs}\nstep: from c{}\n", i - 1);
    }
    s
}

fn bench_scaling(crit: &mut Criterion) {
    let mut group = crit.benchmark_group("audit cost against ledger entries");
    group.sample_size(10);
    for n in [100usize, 400, 1000, 4000] {
        let ledger = parse_ledger(&synthetic_ledger(n)).expect("synthetic ledger reads");
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &ledger, |b, l| {
            b.iter(|| run(black_box(l)).expect("synthetic ledger audits"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_scaling);
criterion_main!(benches);
