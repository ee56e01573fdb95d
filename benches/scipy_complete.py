#!/usr/bin/env python3
"""SciPy's K and E (Cephes `ellpk`, `ellpe` behind `scipy.special.ellipk`, `ellipe`) timed
on arguments shaped like the bulk timing points of `benches/elliptic.rs` (m uniform in
[0, 1) for half the points, 1 - m log-uniform in [1e-12, 1] for the other half), in ns per
element and in units of `numpy.sin` per element on u log-uniform in [1e-3, 30] timed in the
same sitting, so the figures compare with the sin-equivalents of `cargo bench` and
`elliptic-report` (`complete_k`, `complete_e` rows). Fastest of several rounds over 2^16
elements (a ufunc loop in C: no Python overhead per element).

Usage: python3 benches/scipy_complete.py   (needs numpy and scipy from PyPI)
"""
import time

import numpy as np
import scipy
import scipy.special as sp


def best_ns(f, x, rounds=15):
    best = float("inf")
    for _ in range(rounds):
        t = time.perf_counter()
        f(x)
        best = min(best, (time.perf_counter() - t) * 1e9 / x.size)
    return best


def main():
    rng = np.random.default_rng(20261218)
    n = 1 << 16
    u = 10.0 ** rng.uniform(-3.0, np.log10(30.0), n)
    m = np.where(np.arange(n) % 2 == 0, rng.uniform(0.0, 1.0, n), 1.0 - 10.0 ** rng.uniform(-12.0, 0.0, n))
    sin = best_ns(np.sin, u)
    k = best_ns(sp.ellipk, m)
    e = best_ns(sp.ellipe, m)
    sin2 = best_ns(np.sin, u)
    unit = min(sin, sin2)
    print(f"scipy {scipy.__version__}, numpy {np.__version__}")
    print(f"numpy.sin {unit:.2f} ns per element")
    print(f"scipy.special.ellipk {k:.2f} ns = {k / unit:.2f} sin-equivalents")
    print(f"scipy.special.ellipe {e:.2f} ns = {e / unit:.2f} sin-equivalents")


if __name__ == "__main__":
    main()
