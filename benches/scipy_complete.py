#!/usr/bin/env python3
"""SciPy's K and E (Cephes `ellpk`, `ellpe` behind `scipy.special.ellipk`, `ellipkm1`,
`ellipe`) timed on arguments shaped like the bulk timing points of `benches/elliptic.rs`,
`elliptic-report` and `examples/complete_timing.rs` (`bench_inputs`: m uniform in [0, 1)
for even indices, 1 - m log-uniform in [1e-12, 1] for odd), in ns per element and in units
of `numpy.sin` per element on u log-uniform in [1e-3, 30] timed in the same rounds.

Fair to both sides: the output array is allocated once (`out=`), so a round times the ufunc
loop alone (a C loop over the elements, no Python per element); each round is one call on
1024 elements (as many as `examples/complete_timing.rs` uses, 8 KiB in and out, so that the
arrays leave room in L1 for the tables of the Rust side), the rounds of the routines
interleaved; per routine the fastest round (the least disturbed on a shared machine) and the
median round. The call overhead of a ufunc (about 1 us, 1 ns per element at 1024) is
measured on a 1-element array and subtracted. `ellipkm1(p)` is K(1 - p), the
m1 form; SciPy has no m1 form of E.

Usage: python3 benches/scipy_complete.py [rounds]   (numpy and scipy from PyPI)
       python3 benches/scipy_complete.py --accuracy  (SciPy's error on the reference rows of
       tests/data/elliptic_complete.csv with 0 <= m <= 1, in the measure of src/elliptic/ulp.rs:
       ulps of the true value; K from m by ellipk, from m1 by ellipkm1; E from m by ellipe, the
       rows given as m1 left out: SciPy has no m1 form of E, and ellipe(1 - m1) would count
       the rounding of 1 - m1 against it)
Run it right after `cargo run --release --example complete_timing` (same sitting); the
criterion figures (`cargo bench --bench elliptic -- complete_`) are means per iteration of 512
calls.
"""
import math
import os
import sys
import time
from fractions import Fraction

import numpy as np
import scipy
import scipy.special as sp

N = 1024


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


def ulp_err(computed, truth):
    """|computed - truth| in ulps of truth (Fraction), as src/elliptic/ulp.rs for |truth| > 1e-8."""
    if math.isinf(computed) or math.isnan(computed):
        return math.inf
    ulp = math.ulp(float(truth))
    return float(abs(Fraction(computed) - truth) / Fraction(ulp))


def accuracy():
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "elliptic_complete.csv")
    errs = {}
    for line in open(path):
        if line.startswith("#") or line.startswith("kind"):
            continue
        kind, v, k, e, tag = line.strip().split(",")
        v = float(v)
        if not 0.0 <= v <= 1.0:
            continue  # m < 0 (or m1 > 1): outside what ellipkm1 and the m1 form of E cover
        if kind == "m":
            cases = (("K from m (ellipk)", sp.ellipk(v), k), ("E from m (ellipe)", sp.ellipe(v), e))
        else:
            cases = (("K from m1 (ellipkm1)", sp.ellipkm1(v), k),)
        for name, c, t in cases:
            if t.lower() in ("inf", "nan"):
                continue
            errs.setdefault(name, []).append((ulp_err(c, Fraction(t)), kind, v))
    print(f"scipy {scipy.__version__}: error on tests/data/elliptic_complete.csv, rows with 0 <= m <= 1")
    for name, es in errs.items():
        es.sort()
        worst = es[-1]
        print(f"{name}: {len(es)} rows, max {worst[0]:.3g} ulp ({worst[1]} = {worst[2]:.17g}), "
              f"median {es[len(es) // 2][0]:.3f}")


if __name__ == "__main__":
    if sys.argv[1:] == ["--accuracy"]:
        accuracy()
    else:
        main()
