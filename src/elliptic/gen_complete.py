#!/usr/bin/env python3
"""Generates src/elliptic/complete_tables.rs: the piecewise polynomials of complete.rs.

Variable x = m1 = 1 - m in (0, 1]. Pieces are indexed by the bits of x (no search): the
binade [2^-(b+1), 2^-b] (b = 0 .. NB-1) is cut into S pieces of equal width by the top
log2(S) bits of the significand, so every piece spans 1/S of its binade and the nearest
singularity of K(1 - x), E(1 - x) (the logarithm at x = 0) is at least S times the piece's
half-width away: one degree serves every binade. Row index (E_x the exponent of x, s the
top bits): ((bits >> (52 - log2 S)) - ((1023 - NB) << log2 S)) + S, i.e. S (NB + 1 + E_x) + s
for x >= 2^-NB.

Direct rows (x >= 2^-NB): K(1 - x), E(1 - x) themselves (DLMF 19.2.8), in t = x - c with c
the piece's centre.
One more direct row, [1, 1 + 1/S], serves x = 1 (m = 0), whose exponent is that of [1, 2).
Universal rows 0 .. S-1 (x < 2^-NB): V(f) = ln 4 - ln(f)/2 on f in [1, 2) (x = f 2^E_x), so
that L' = ln(4/sqrt x) = -E_x ln 2/2 + V(f), and then (DLMF 19.12.1, 19.12.2 with k'^2 = x,
the terms of x^3 and beyond below 2^-60 relative for x < 2^-NB, NB = 20):
    K = L' + (x/4)(L' - 1) + (9/64) x^2 (L' - 7/6)
    E = 1 + (x/2)(L' - 1/2) + (3/16) x^2 (L' - 13/12)
(checked against mpmath below).

Fit: interpolation at the Chebyshev nodes of each piece (near-minimax), mpmath at 50 digits;
the degree is the smallest, common to the table, for which the relative error sampled at 201
points per piece is below 2^-58 (1/64 ulp). `--survey` (2026-12-18): S = 4 needs degree 12,
S = 8 degree 10 (the tables: 169 rows of 12 doubles, 17.5 KiB each), S = 16 degree 9 (the
universal rows set it; 337 rows). Rows [c0_hi, c0_lo, c1, ..., cD]: the constant
term as a double-double, the others in double; the centre c is not stored (complete.rs computes
it from the bits of x: the piece's lower end with the next significand bit set).

Usage: python3 src/elliptic/gen_complete.py > src/elliptic/complete_tables.rs && cargo fmt
       python3 src/elliptic/gen_complete.py --survey   (degrees for S = 4, 8, 16)
"""
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 50
NB = 20  # direct binades: x in [2^-20, 1]
LOG_S = 3
BOUND = mpf(2) ** -58
CHECK = 200


def memo(f):
    cache = {}

    def g(x):
        if x not in cache:
            cache[x] = f(x)
        return cache[x]

    return g


kx = memo(lambda x: mpmath.ellipk(1 - x))
ex = memo(lambda x: mpmath.ellipe(1 - x))
vf = memo(lambda f: mpmath.log(4) - mpmath.log(f) / 2)


def pieces(log_s):
    """(lo, hi) of every row, universal rows first, then direct rows by increasing x."""
    s_n = 1 << log_s
    out = []
    for s in range(s_n):
        out.append(("V", 1 + mpf(s) / s_n, 1 + mpf(s + 1) / s_n))
    for b in range(NB - 1, -1, -1):
        base = mpf(2) ** -(b + 1)
        for s in range(s_n):
            out.append(("D", base * (1 + mpf(s) / s_n), base * (1 + mpf(s + 1) / s_n)))
    # x = 1 exactly (m = 0) has the exponent of [1, 2): one more row, K(1 - x) analytic there
    out.append(("D", mpf(1), 1 + mpf(1) / s_n))
    return out


def fit(f, lo, hi, deg):
    """Coefficients of sum a_k t^k, t = x - c, interpolating f at Chebyshev nodes."""
    c = (lo + hi) / 2
    h = (hi - lo) / 2
    us = [mpmath.cos((2 * j + 1) * mpmath.pi / (2 * (deg + 1))) for j in range(deg + 1)]
    a = mpmath.matrix([[u ** k for k in range(deg + 1)] for u in us])
    b = mpmath.matrix([f(c + h * u) for u in us])
    coef = mpmath.lu_solve(a, b)
    return c, [coef[k] / h ** k for k in range(deg + 1)]


def err(f, lo, hi, c, coef):
    worst = mpf(0)
    for j in range(CHECK + 1):
        x = lo + (hi - lo) * j / CHECK
        t = x - c
        p = mpf(0)
        for a in reversed(coef):
            p = p * t + a
        v = f(x)
        worst = max(worst, abs(p - v) / abs(v))
    return worst


def fits_for(fd, log_s):
    """Smallest common degree meeting BOUND; fd is the direct-row function."""
    rows = pieces(log_s)
    deg = 6
    while True:
        ok = True
        out = []
        for kind, lo, hi in rows:
            f = vf if kind == "V" else fd
            c, coef = fit(f, lo, hi, deg)
            e = err(f, lo, hi, c, coef)
            if e >= BOUND:
                ok = False
                break
            out.append((kind, lo, hi, c, coef, e))
        if ok:
            return deg, out
        deg += 1


def check_universal():
    for x in (mpf(2) ** -20, mpf(2) ** -21, mpf(2) ** -40):
        lp = mpmath.log(4 / mpmath.sqrt(x))
        k = lp + x / 4 * (lp - 1) + mpf(9) / 64 * x ** 2 * (lp - mpf(7) / 6)
        e = 1 + x / 2 * (lp - mpf(1) / 2) + mpf(3) / 16 * x ** 2 * (lp - mpf(13) / 12)
        assert abs(k / kx(x) - 1) < mpf(2) ** -60, x
        assert abs(e / ex(x) - 1) < mpf(2) ** -60, x


def dd(a):
    hi = float(a)
    return hi, float(a - mpf(hi))


def emit(name, doc, deg, rows, log_s):
    s_n = 1 << log_s
    w = deg + 2
    worst = max(r[5] for r in rows)
    lines = [
        f"/// {doc}",
        f"/// Degree {deg} in t = x - c; measured fit error (relative, {CHECK + 1} points per piece) "
        f"2^{float(mpmath.log(worst, 2)):.1f}.",
        f"/// Rows [c0_hi, c0_lo, c1, ..., c{deg}]: {s_n} universal rows (V(f), f in [1, 2)), then",
        f"/// {NB} binades of x = m1 from [2^-{NB}, 2^-{NB - 1}] up to [1/2, 1], {s_n} rows each, and",
        f"/// the row of [1, 1 + 1/{s_n}] (x = 1). The centre c of a row's piece is not stored: it is",
        "/// the piece's lower end with the next significand bit set (complete.rs, `locate`).",
        f"pub(crate) const {name}: [[f64; {w}]; {len(rows)}] = [",
    ]
    for kind, lo, hi, c, coef, e in rows:
        lines.append(f"    // {kind} [{mpmath.nstr(lo, 8)}, {mpmath.nstr(hi, 8)}]")
        hi0, lo0 = dd(coef[0])
        vals = [hi0, lo0] + [float(a) for a in coef[1:]]
        assert float(c) == c
        lines.append("    [" + ", ".join(repr(v) for v in vals) + "],")
    lines.append("];")
    return "\n".join(lines)


def main():
    check_universal()
    if sys.argv[1:] == ["--survey"]:
        for log_s in (2, 3, 4):
            for name, f in (("K", kx), ("E", ex)):
                deg, rows = fits_for(f, log_s)
                print(f"S = {1 << log_s}: {name} degree {deg}, worst 2^{float(mpmath.log(max(r[5] for r in rows), 2)):.1f}")
        return
    kdeg, krows = fits_for(kx, LOG_S)
    edeg, erows = fits_for(ex, LOG_S)
    print(f"// @generated by src/elliptic/gen_complete.py with mpmath {mpmath.__version__} at {mp.dps} digits; do not edit.")
    print("//! Piecewise polynomial tables of complete.rs, indexed by the bits of x = m1 (see")
    print("//! gen_complete.py for the layout, the fitting method and the error bound).")
    print()
    print(f"/// log2 of the number of pieces per binade.")
    print(f"pub(crate) const LOG_S: u32 = {LOG_S};")
    print(f"/// Number of binades of direct rows: x = m1 in [2^-{NB}, 1].")
    print(f"pub(crate) const NB: i64 = {NB};")
    print()
    print(emit("KM1", "K(1 - x) on the direct rows (DLMF 19.2.8); V(f) = ln 4 - ln(f)/2 on the universal rows.", kdeg, krows, LOG_S))
    print()
    print(emit("EM1", "E(1 - x) on the direct rows (DLMF 19.2.8); V(f) = ln 4 - ln(f)/2 on the universal rows.", edeg, erows, LOG_S))


if __name__ == "__main__":
    main()
