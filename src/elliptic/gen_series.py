#!/usr/bin/env python3
"""Maclaurin coefficients of sn, 1 - cn and (1 - dn)/m in y = u^2 as polynomials in m
(the short path of the fast tier, `jacobi_fast.rs`, `SERIES_*`).

From the system sn' = cn dn, cn' = -sn dn, dn' = -m sn cn (DLMF 22.13.1-3) with exact
rationals (sympy): sn = u sum_j S_j(m) y^j, 1 - cn = y sum_j A_j(m) y^j,
1 - dn = m y sum_j B_j(m) y^j (B_j is A_j with its coefficients reversed). Prints the Rust
arrays, lowest power of m first, each double the rational rounded to nearest, the rational
beside it. `python3 src/elliptic/gen_series.py` (sympy 1.14).
"""
import sympy as sp

m = sp.symbols("m")
N = 16  # derivatives: enough for S_0..S_6 and A_0..A_5 (u^13, u^12)
s = [sp.Integer(0)] * (N + 1)
c = [sp.Integer(0)] * (N + 1)
d = [sp.Integer(0)] * (N + 1)
c[0] = d[0] = sp.Integer(1)


def conv(a, b, k):
    return sum(a[i] * b[k - i] for i in range(k + 1))


for k in range(N):
    s[k + 1] = sp.expand(conv(c, d, k) / (k + 1))
    c[k + 1] = sp.expand(-conv(s, d, k) / (k + 1))
    d[k + 1] = sp.expand(-m * conv(s, c, k) / (k + 1))


def rows(name, polys, width):
    print(f"const {name}: [[f64; {width}]; {len(polys)}] = [")
    for p in polys:
        co = sp.Poly(p, m).all_coeffs()[::-1]
        co = co + [sp.Integer(0)] * (width - len(co))
        print("    // " + ", ".join(str(x) for x in co))
        print("    [" + ", ".join(repr(float(x)) for x in co) + "],")
    print("];")


rows("SERIES_SN", [s[2 * j + 1] for j in range(7)], 7)
rows("SERIES_A", [-c[2 * j + 2] for j in range(6)], 6)
