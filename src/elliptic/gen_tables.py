#!/usr/bin/env python3
"""Generates src/elliptic/tables.rs: piecewise polynomial approximations on x in [0, 1/2].

Sixteen intervals [i/32, (i+1)/32], each fitted in t = x - c_i with c_i = (2i+1)/64 by
interpolation at Chebyshev nodes (near-minimax), with mpmath at 80 digits. The degree is the
smallest for which the error of the fit, sampled at 400 points per interval, is below the
table's bound: for QHAT relative 2^-64, for QHAT_FINE 2^-76 (it serves the argument reduction;
the coefficients are stored as double-double pairs, so the stored polynomial is the fitted one
to about 2^-100), for the tables of complete.rs 2^-58 (below).

Functions (the parameter x is m for m <= 1/2 and the complementary m1 for m > 1/2):
  QHAT(x) = 16 q(x) / x, with q the nome exp(-pi K(1-x)/K(x))         (DLMF 22.2.1)
  QHAT_FINE(x): the same to 2^-76
  EPSHAT(x) = (1 - pi/(2K(x)))/x, so that pi/(2K(x)) = 1 - x EPSHAT(x): the factor of the
      working variable v = u pi/(2K) of the fast tier (jacobi_fast.rs), relative 2^-64
  EPSHAT_FINE(x): the same to 2^-76, for its argument reduction

(K and E have their own tables, complete_tables.rs from gen_complete.py.)

Usage: python3 src/elliptic/gen_tables.py > src/elliptic/tables.rs
"""
import mpmath
from mpmath import mp, mpf

mp.dps = 80
N_INT = 16
WIDTH = mpf(1) / 32


def qhat(x):
    return 16 * mpmath.qfrom(m=x) / x


def epshat(x):
    return (1 - mpmath.pi / (2 * mpmath.ellipk(x))) / x


def elog_cd(x):
    """Series of DLMF 19.12.2 with k'^2 = x: returns (C, D)."""
    c = mpf(1)
    d = mpmath.log(4)
    sc = mpf(0)
    sd = mpf(0)
    n = 0
    xn = mpf(1)
    while True:
        tc = c * xn
        td = c * (d - mpf(1) / ((2 * n + 1) * (2 * n + 2))) * xn
        sc += tc
        sd += td
        if abs(tc) < mpf(10) ** -75 and n > 5:
            break
        # next
        c = c * (mpf(1) / 2 + n) * (mpf(3) / 2 + n) / ((n + 2) * (n + 1))
        d = d + mpf(1) / (n + 1) - 1 / (n + mpf(1) / 2)
        xn *= x
        n += 1
    return sc / 2, sd / 2


def k_series(x):
    """Series of DLMF 19.12.1 with k'^2 = x: returns (A, B), K(1-x) = A ln(1/sqrt x) + B."""
    c = mpf(1)
    d = mpmath.log(4)
    sa = mpf(0)
    sb = mpf(0)
    n = 0
    xn = mpf(1)
    while True:
        ta = c * xn
        sa += ta
        sb += c * d * xn
        if abs(ta) < mpf(10) ** -78 and n > 5:
            break
        c = c * ((n + mpf(1) / 2) / (n + 1)) ** 2
        d = d + mpf(1) / (n + 1) - 1 / (n + mpf(1) / 2)
        xn *= x
        n += 1
    return sa, sb


def memo(f):
    cache = {}

    def g(x):
        if x not in cache:
            cache[x] = f(x)
        return cache[x]

    return g


klog_a = memo(lambda x: k_series(x)[0] - 1)
klog_b = memo(lambda x: k_series(x)[1] - mpmath.log(4))
kcomp = memo(mpmath.ellipk)
ecomp_m = memo(mpmath.ellipe)
elog_c = memo(lambda x: elog_cd(x)[0])
elog_dx = memo(lambda x: 1 + x * elog_cd(x)[1])


def fit(f, i, deg):
    c = (2 * i + 1) * WIDTH / 2
    h = WIDTH / 2
    ts = [h * mpmath.cos((2 * j + 1) * mpmath.pi / (2 * (deg + 1))) for j in range(deg + 1)]
    A = mpmath.matrix([[t ** k for k in range(deg + 1)] for t in ts])
    b = mpmath.matrix([f(c + t) for t in ts])
    coef = mpmath.lu_solve(A, b)
    return c, [coef[k] for k in range(deg + 1)]


def max_rel_err(f, i, c, coef, absolute=False):
    h = WIDTH / 2
    worst = mpf(0)
    for j in range(401):
        t = -h + 2 * h * j / 400
        x = c + t
        if x <= 0:
            x = mpf(10) ** -30
            t = x - c
        v = f(x)
        p = mpf(0)
        for a in reversed(coef):
            p = p * t + a
        worst = max(worst, abs(p - v) if absolute else abs(p - v) / abs(v))
    return worst


def dd(a):
    hi = float(a)
    lo = float(a - mpf(hi))
    return hi, lo


def table(name, f, doc, bound_exp=64):
    bound = mpf(2) ** -bound_exp
    fits = []
    deg = 4
    for i in range(N_INT):
        while True:
            c, coef = fit(f, i, deg)
            if max_rel_err(f, i, c, coef) < bound:
                break
            deg += 1
        fits.append((c, coef))
    # one common degree per table (the largest), so the evaluation loop is fixed
    fits = [fit(f, i, deg) for i in range(N_INT)]
    for i, (c, coef) in enumerate(fits):
        assert max_rel_err(f, i, c, coef) < bound
    out = [f"/// {doc}", f"/// Degree {deg} in t = x - c_i on each of the {N_INT} intervals, fit error below 2^-{bound_exp};",
           "/// [hi, lo] pairs, t^0 first.",
           f"pub(crate) const {name}: [[[f64; 2]; {deg + 1}]; {N_INT}] = ["]
    for i, (c, coef) in enumerate(fits):
        out.append(f"    // [{i}/32, {i + 1}/32], c = {2 * i + 1}/64")
        out.append("    [")
        for a in coef:
            hi, lo = dd(a)
            out.append(f"        [{hi!r}, {lo!r}],")
        out.append("    ],")
    out.append("];")
    return "\n".join(out)


def table_rows(name, f, doc, absolute, bound_exp=58):
    """One common degree (the smallest that meets the bound on every interval); rows
    [c0_hi, c0_lo, c1, ..., cD]."""
    bound = mpf(2) ** -bound_exp
    deg = 4
    while True:
        fits = [fit(f, i, deg) for i in range(N_INT)]
        if all(max_rel_err(f, i, c, coef, absolute) < bound for i, (c, coef) in enumerate(fits)):
            break
        deg += 1
    kind = "absolute" if absolute else "relative"
    out = [f"/// {doc}",
           f"/// Degree {deg} in t = x - c_i on each of the {N_INT} intervals, {kind} fit error below 2^-{bound_exp};",
           "/// rows [c0_hi, c0_lo, c1, ..., cD].",
           f"pub(crate) const {name}: [[f64; {deg + 2}]; {N_INT}] = ["]
    for i, (c, coef) in enumerate(fits):
        hi, lo = dd(coef[0])
        out.append(f"    // [{i}/32, {i + 1}/32], c = {2 * i + 1}/64")
        out.append("    [")
        out.append(f"        {hi!r},")
        out.append(f"        {lo!r},")
        for a in coef[1:]:
            out.append(f"        {float(a)!r},")
        out.append("    ],")
    out.append("];")
    return "\n".join(out)


def main():
    # sanity: the DLMF 19.12.2 split reproduces E(1 - x)
    for x in (mpf(1) / 1000, mpf(1) / 7, mpf(1) / 2):
        cc, dd_ = elog_cd(x)
        e = 1 + x * (cc * (-mpmath.log(x) / 2) + dd_)
        assert abs(e - mpmath.ellipe(1 - x)) < mpf(10) ** -70, (x, e)
        a, b = k_series(x)
        k = a * (-mpmath.log(x) / 2) + b
        assert abs(k - mpmath.ellipk(1 - x)) < mpf(10) ** -70, (x, k)
    print("// @generated by src/elliptic/gen_tables.py with mpmath %s at 80 digits; do not edit." % mpmath.__version__)
    print("//! Piecewise polynomial tables on x in [0, 1/2] (16 intervals of width 1/32, centre")
    print("//! c_i = (2i+1)/64). See gen_tables.py for the fitting method and error bounds.")
    print()
    print(table("QHAT", qhat, "16 q(x) / x, q the nome of parameter x (DLMF 22.2.1)."))
    print()
    print(table("QHAT_FINE", qhat, "16 q(x) / x to 2^-76, for the argument reduction without refinement.", 76))
    print_new_tables()


def print_new_tables():
    """The tables of the fast tier (jacobi_fast.rs), printed last."""
    print()
    print(table("EPSHAT", epshat, "(1 - pi/(2K(x)))/x: pi/(2K(x)) = 1 - x EPSHAT(x) (DLMF 19.2.8)."))
    print()
    print(table("EPSHAT_FINE", epshat, "(1 - pi/(2K(x)))/x to 2^-76, for the argument reduction of the fast tier.", 76))


if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--new-only"]:
        # the tables printed last by main(), to append to a tables.rs made by main() before
        # they were added (main() prints the same lines)
        print_new_tables()
    else:
        main()
