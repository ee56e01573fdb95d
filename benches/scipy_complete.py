#!/usr/bin/env python3
"""SciPy's K and E (Cephes `ellpk`, `ellpe` behind `scipy.special.ellipk`, `ellipkm1`,
`ellipe`) timed on arguments shaped like the bulk timing points of `benches/elliptic.rs`,
`elliptic-report` and `examples/complete_timing.rs` (`bench_inputs`: m uniform in [0, 1)
for even indices, 1 - m log-uniform in [1e-12, 1] for odd), in ns per element and in units
of `numpy.sin` per element on u log-uniform in [1e-3, 30] timed in the same rounds.

Fair to both sides: the output array is allocated once (`out=`), so a round times the ufunc
loop alone (a C loop over the elements, no Python per element); each round is one call on
4096 elements (as many as `examples/complete_timing.rs` uses, 32 KiB in and out), the rounds
of the routines interleaved; per routine the fastest round (the least disturbed on a shared
machine) and the median round. The call overhead of a ufunc (about 1 us, 0.25 ns per element
at 4096) is measured on a 1-element array and subtracted. `ellipkm1(p)` is K(1 - p), the
m1 form; SciPy has no m1 form of E.

Usage: python3 benches/scipy_complete.py [rounds]   (numpy and scipy from PyPI)
Run it right after `cargo run --release --example complete_timing` (same sitting); the
criterion figures (`cargo bench --bench elliptic -- complete_`) are means per iteration of 512
calls.
"""
import sys
import time

import numpy as np
import scipy
import scipy.special as sp

N = 4096


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    rng = np.random.default_rng(20261218)
    u = 10.0 ** rng.uniform(-3.0, np.log10(30.0), N)
    even = np.arange(N) % 2 == 0
    m1_log = 10.0 ** rng.uniform(-12.0, 0.0, N)
    m = np.where(even, rng.uniform(0.0, 1.0, N), 1.0 - m1_log)
    m1 = np.where(even, 1.0 - m, m1_log)
    out = np.empty(N)
    one_in, one_out = np.zeros(1), np.empty(1)
    cases = [
        ("numpy.sin", np.sin, u),
        ("scipy.special.ellipk", sp.ellipk, m),
        ("scipy.special.ellipe", sp.ellipe, m),
        ("scipy.special.ellipkm1", sp.ellipkm1, m1),
    ]
    times = {name: [] for name, _, _ in cases}
    overhead = {name: [] for name, _, _ in cases}
    for _ in range(rounds):
        for name, f, x in cases:
            t = time.perf_counter_ns()
            f(x, out=out)
            times[name].append(time.perf_counter_ns() - t)
            t = time.perf_counter_ns()
            f(one_in, out=one_out)
            overhead[name].append(time.perf_counter_ns() - t)
    print(f"scipy {scipy.__version__}, numpy {np.__version__}; {N} elements, {rounds} rounds")
    res = {}
    for name, _, _ in cases:
        o = min(overhead[name])
        ts = sorted((t - o) / N for t in times[name])
        res[name] = (ts[0], ts[len(ts) // 2])
    unit = res["numpy.sin"][0]
    for name, (best, med) in res.items():
        print(f"{name:<24} fastest {best:6.2f} ns ({best / unit:.2f} sin)   median {med:6.2f} ns")


if __name__ == "__main__":
    main()
