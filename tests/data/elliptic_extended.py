#!/usr/bin/env python3
"""Reference values for src/elliptic beyond 0 <= m <= 1 and real u (issue 3).

Writes two files:

* tests/data/elliptic_jacobi_outside.csv: sn, cn, dn, am(u | m) for real u and m < 0
  (down to -1e6) or m > 1 (up to 1e6). Columns u, kind, param, sn, cn, dn, am, tag.
* tests/data/elliptic_jacobi_complex.csv: sn, cn, dn, am(z | m) for complex z = x + iy and
  0 <= m <= 1. Columns x, y, kind, param, then re/im of sn, cn, dn, am, then tag.

Every input is an exact IEEE double (written with repr). The parameter is given either as
m = k^2 or as m1 = 1 - m (column `kind`); the other is derived exactly in mpmath. Near m = 1
from above the rows are written so that m itself is exactly representable: m = 1 + 2^-e
given as m, and m1 = -2^-e given as m1 (the same m), so both entry points are exercised on
one exact parameter. Each value is computed at two working precisions (dps >= 50 and
dps + 25) and the row is kept only if the two agree to 34 significant digits (normwise for
complex values); 36 digits are written.

The amplitude:

* real u (outside file), as in src/elliptic/amplitude.rs: for m < 0 the smooth lift
  atan2(sn, cn) + 2 pi j with j chosen so that am stays within pi of pi u / (2 K(m)); for
  m > 1, where cn(u|m) = dn(u sqrt(m) | 1/m) > 0, am = atan2(sn, cn) in (-pi/2, pi/2).
* complex z (complex file): the analytic continuation of the real am along the vertical
  segment from x to x + iy, am(z) = am(x) + i * integral_0^y dn(x + it | m) dt. It is the
  analytic function of z in the strip |Im z| < K'(m) (the first poles of dn are at
  y = +-K'); beyond the strip the vertical path avoids the poles 2nK + i(2j+1)K' except on
  the half-lines x = 2nK, |y| >= K', where it is not defined (no rows there). Value:
  -i log(cn + i sn) = i log(cn - i sn) at full precision (the log of the one of larger
  modulus, which has no cancellation near the poles; real part arg(cn + i sn) + 2 pi k),
  the branch k chosen by comparison with the quadrature of the definition at 20 digits,
  which has to agree with the whole value to 1e-12 (continuity-tracked log).

Tags, outside file: `bulk` (random u in [1e-3, 30], m in -[1e-4, 1e6] or 1 + [1e-6, 1e6]),
`hard` (special parameters, u tiny, u near n times the quarter period, u up to 1e3),
`near_one` (m = 1 + 2^-e), `near_zero_m` (m = -2^-e).
Complex file: `bulk` (random, inside the strip), `beyond_strip` (K' < |y| < 3K'),
`real_axis`, `imag_axis`, `pole` (near 2nK + iK'), `zero` (near the zeros of sn, cn, dn),
`hard` (special parameters, tiny and large arguments).

Usage: python3 tests/data/elliptic_extended.py   (deterministic: fixed seed)
"""
import os
import random
import sys
import mpmath
from mpmath import mp, mpf, mpc

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# the helpers shared with the first script: exact (m, m1), the agreement test of two
# precisions, the 36-digit format
from elliptic_reference import AGREE, DIGITS_WRITTEN, agree, exact_params, fmt  # noqa: E402

SEED = 20261214


def dps_for(kind, p, size):
    """Working precision: enough that 1 - m1 is exact and |u| large keeps 45 digits."""
    p = float(p)
    extra = 0
    if kind == "m1" and p != 0:
        extra = max(0, int(-mpmath.log10(abs(p))) + 5)
    elif kind == "m" and p != 0 and abs(p) < 1:
        extra = max(0, int(-mpmath.log10(abs(p))) + 5) if abs(p) < 1e-30 else 0
    big = int(max(0, mpmath.log10(abs(size) + 1)))
    return 50 + extra + big


def real_am(u, m, m1, sn, cn):
    """The real amplitude (smooth lift) for any real m, as amplitude.rs defines it."""
    if m1 == 0:
        return mpmath.asin(mpmath.tanh(u))
    base = mpmath.atan2(sn, cn)
    if m > 1:
        return base
    k = mpmath.ellipk(m)
    lin = mpmath.pi * u / (2 * k)
    j = mpmath.nint((lin - base) / (2 * mpmath.pi))
    return base + 2 * mpmath.pi * j


def real_sn_cn_dn(u, m, m1):
    if m1 == 0:
        return mpmath.tanh(u), mpmath.sech(u), mpmath.sech(u)
    if m == 0:
        return mpmath.sin(u), mpmath.cos(u), mpf(1)
    f = [mpmath.re(mpmath.ellipfun(n, u, m=m)) for n in ("sn", "cn", "dn")]
    return tuple(f)


# ---------------------------------------------------------------- real u, m outside [0, 1]

def outside_at(u, kind, p, dps):
    with mp.workdps(dps):
        m, m1 = exact_params(kind, p)
        u = mpf(u)
        sn, cn, dn = real_sn_cn_dn(u, m, m1)
        if m > 1:
            # independent check of mpmath's m > 1 branch by DLMF 22.17.1
            s = mpmath.sqrt(m)
            sn2, cn2, dn2 = real_sn_cn_dn(u * s, 1 / m, (m - 1) / m)
            for a, b in ((sn, sn2 / s), (cn, dn2), (dn, cn2)):
                if abs(a - b) > mpf(10) ** (-dps // 2) * max(1, abs(a)):
                    raise SystemExit(f"DLMF 22.17.1 check failed at u={u} m={m}")
        am = real_am(u, m, m1, sn, cn)
        return sn, cn, dn, am


def outside_row(u, kind, p, tag):
    d = dps_for(kind, p, u * mpmath.sqrt(abs(mpf(p)) + 1))
    a = outside_at(u, kind, p, d)
    b = outside_at(u, kind, p, d + 25)
    for x, y in zip(a, b):
        if not agree(x, y):
            raise SystemExit(f"precision disagreement at u={u!r} {kind}={p!r}")
    with mp.workdps(d + 25):
        return [repr(float(u)), kind, repr(float(p))] + [fmt(x) for x in b] + [tag]


def outside_quarter_period(kind, p):
    """The real quarter period in u: K(m) for m < 0, K(1/m)/sqrt(m) for m > 1."""
    with mp.workdps(60):
        m, m1 = exact_params(kind, p)
        if m < 0:
            return mpmath.ellipk(m)
        return mpmath.ellipk(1 / m) / mpmath.sqrt(m)


# ---------------------------------------------------------------- complex z, 0 <= m <= 1

def complex_funcs(z, m, m1):
    if m1 == 0:
        return mpmath.tanh(z), mpmath.sech(z), mpmath.sech(z)
    if m == 0:
        return mpmath.sin(z), mpmath.cos(z), mpc(1)
    return tuple(mpmath.ellipfun(n, z, m=m) for n in ("sn", "cn", "dn"))


def am_quadrature(x, y, m, m1, dps):
    """am(x) + i * integral_0^y dn(x + it) dt to 20 digits (the integrand evaluated at the
    working precision dps, so that m = 1e-300 is not taken for 0)."""
    def dn_at(t):
        with mp.workdps(dps):
            return +mpmath.ellipfun("dn", mpc(x, t), m=m)
    with mp.workdps(dps):
        sn, cn, _ = real_sn_cn_dn(mpf(x), m, m1)
        ax = real_am(mpf(x), m, m1, sn, cn)
    with mp.workdps(20):
        x, y = mpf(x), mpf(y)
        ax = +ax
        if y == 0:
            return mpc(ax)
        if m1 == 0:
            f = lambda t: mpmath.sech(mpc(x, t))
        elif m == 0:
            f = lambda t: mpc(1)
        else:
            f = dn_at
        # subdivide at multiples of K'/4 (the odd multiples of K', closest to the poles,
        # among them) so that near-poles sit at the ends of the intervals
        kp = mpmath.ellipk(m1) if m != 0 else mpf(1)
        n = int(abs(y) / (kp / 4))
        sg = 1 if y > 0 else -1
        pts = [mpf(0)] + [sg * i * kp / 4 for i in range(1, n + 1)]
        if abs(pts[-1]) < abs(y):
            pts.append(y)
        return ax + 1j * mpmath.quad(f, pts)


def complex_at(x, y, kind, p, dps):
    with mp.workdps(dps):
        m, m1 = exact_params(kind, p)
        z = mpc(mpf(x), mpf(y))
        sn, cn, dn = complex_funcs(z, m, m1)
        if y == 0:
            sn, cn, dn = mpc(sn.real), mpc(cn.real), mpc(dn.real)
            am = mpc(real_am(mpf(x), m, m1, sn.real, cn.real))
        else:
            # e^{i am} = cn + i sn and e^{-i am} = cn - i sn (product 1): take the log of the
            # larger, which has no cancellation (near the poles the other is ~ 1/|cn|)
            wp, wm = cn + 1j * sn, cn - 1j * sn
            am = -1j * mpmath.log(wp) if abs(wp) >= abs(wm) else 1j * mpmath.log(wm)
        return [sn, cn, dn, am], (m, m1)


def complex_agree(a, b):
    scale = max(abs(a), abs(b), mpf(10) ** -30)
    return abs(a - b) <= AGREE * scale


def complex_row(x, y, kind, p, tag):
    d = dps_for(kind, p, abs(x) + abs(y))
    a, _ = complex_at(x, y, kind, p, d)
    b, (m, m1) = complex_at(x, y, kind, p, d + 25)
    if y != 0:
        # branch of the log by the quadrature of the definition
        q = am_quadrature(x, y, m, m1, d)
        with mp.workdps(d + 25):
            for v in (a, b):
                k = mpmath.nint((q.real - v[3].real) / (2 * mpmath.pi))
                v[3] = v[3] + 2 * mpmath.pi * k
            if abs(q - b[3]) > mpf(10) ** -12 * max(1, abs(b[3])):
                raise SystemExit(f"am quadrature disagrees at x={x!r} y={y!r} {kind}={p!r}: {q} {b[3]}")
    for u, v in zip(a, b):
        if not complex_agree(u, v):
            raise SystemExit(f"precision disagreement at x={x!r} y={y!r} {kind}={p!r}")
    with mp.workdps(d + 25):
        vals = []
        for v in b:
            vals += [fmt(mpmath.re(v)), fmt(mpmath.im(v))]
        return [repr(float(x)), repr(float(y)), kind, repr(float(p))] + vals + [tag]


def periods(kind, p):
    """(K, K') at 60 digits (inf where the period is infinite)."""
    with mp.workdps(dps_for(kind, p, 0) + 10):
        m, m1 = exact_params(kind, p)
        k = mpmath.ellipk(m) if m1 != 0 else mpmath.inf
        kp = mpmath.ellipk(m1) if m != 0 else mpmath.inf
        return k, kp


def f64(v):
    with mp.workdps(80):
        return float(v)


def main():
    rng = random.Random(SEED)
    header = "# generated by tests/data/elliptic_extended.py (seed %d) with mpmath %s, Python %s\n" % (
        SEED, mpmath.__version__, sys.version.split()[0])
    header += "# precision: each row at two working precisions (>= 50 and +25 decimal digits), agreeing to 34 digits; %d digits written\n" % DIGITS_WRITTEN

    # ------------------------------------------------------------ outside [0, 1]
    out = []
    for i in range(900):
        u = 10 ** rng.uniform(-3, mpmath.log10(30))
        if rng.random() < 0.2:
            u = -u
        if i % 2 == 0:
            p = -(10 ** rng.uniform(-4, 6))
        else:
            p = 1 + 10 ** rng.uniform(-6, 6)
        out.append(outside_row(u, "m", p, "bulk"))
    hard_params = [("m", -1e-300), ("m", -1e-16), ("m", -1e-8), ("m", -0.5), ("m", -1.0),
                   ("m", -3.0), ("m", -100.0), ("m", -0.9235089584050394),
                   ("m", -5.39609023676766), ("m", -34480.44295754502), ("m", -1e6),
                   ("m1", 1.9235089584050394), ("m1", 1e6 + 0.3),
                   ("m", 1.5), ("m", 2.0), ("m", 3.7), ("m", 100.0), ("m", 12345.678),
                   ("m", 1e6), ("m1", -0.5), ("m1", -99.0)]
    for kind, p in hard_params:
        us = [1e-300, 1e-8, 0.25, 1.0, 2.5, -0.7, -3.3, 7.0, 30.0, 1e3, -1e3]
        K = outside_quarter_period(kind, p)
        for n in (1, 2, 3, 4, 1000):
            if n * K > 1.2e3:
                continue
            for e in (-1e-12, 1e-12):
                us.append(f64(n * K * (1 + e)))
            us.append(f64(n * K))
        for u in us:
            out.append(outside_row(u, kind, p, "hard"))
    # m = 1 + 2^-e exactly, given as m and as m1 = -2^-e
    for e in (52, 40, 30, 20, 10, 4):
        for kind, p in (("m", 1 + 2.0 ** -e), ("m1", -(2.0 ** -e))):
            K = outside_quarter_period(kind, p)
            us = [1e-8, 0.5, 3.0, 20.0, -7.5, 1e3, f64(K), f64(2 * K), f64(K * (1 - 1e-12))]
            for u in us:
                out.append(outside_row(u, kind, p, "near_one"))
    for e in (60, 40, 20, 10):
        p = -(2.0 ** -e)
        K = outside_quarter_period("m", p)
        for u in (1e-8, 0.5, 3.0, 20.0, 1e3, f64(K), f64(2 * K)):
            out.append(outside_row(u, "m", p, "near_zero_m"))
    with open("tests/data/elliptic_jacobi_outside.csv", "w") as f:
        f.write(header)
        f.write("u,kind,param,sn,cn,dn,am,tag\n")
        for r in out:
            f.write(",".join(r) + "\n")

    # ------------------------------------------------------------ complex z
    cx = []
    for i in range(900):
        if i % 2 == 0:
            kind, p = "m", rng.random()
        else:
            kind, p = "m1", 10 ** rng.uniform(-12, 0)
        K, Kp = periods(kind, p)
        x = 10 ** rng.uniform(-3, mpmath.log10(30))
        if rng.random() < 0.3:
            x = -x
        y = f64(rng.uniform(-0.98, 0.98) * Kp)
        cx.append(complex_row(x, y, kind, p, "bulk"))
    # beyond the strip: K' < |y| < 3K', x at least K/8 away from the lines x = 2nK
    n_beyond = 0
    while n_beyond < 120:
        if n_beyond % 2 == 0:
            kind, p = "m", rng.uniform(0.05, 1)
        else:
            kind, p = "m1", 10 ** rng.uniform(-8, 0)
        K, Kp = periods(kind, p)
        x = rng.uniform(-4, 4) * K
        with mp.workdps(30):
            r = abs(x / (2 * K) - mpmath.nint(x / (2 * K)))
        if r < 1 / 16:
            continue
        y = f64(rng.choice([-1, 1]) * rng.uniform(1.02, 2.98) * Kp)
        cx.append(complex_row(f64(x), y, kind, p, "beyond_strip"))
        n_beyond += 1
    hard_params = [("m", 0.0), ("m", 1e-300), ("m", 1e-16), ("m", 1e-8), ("m", 0.3),
                   ("m", 0.5), ("m", 0.8), ("m", 0.99), ("m1", 1e-6), ("m1", 1e-12),
                   ("m1", 1e-300), ("m", 1.0)]
    for kind, p in hard_params:
        K, Kp = periods(kind, p)
        # axes
        for t in (1e-300, 1e-8, 0.3, 1.7, -2.2, 8.0):
            cx.append(complex_row(t, 0.0, kind, p, "real_axis"))
            if not mpmath.isfinite(Kp) or abs(t) < 0.98 * Kp:
                cx.append(complex_row(0.0, t, kind, p, "imag_axis"))
        if mpmath.isfinite(Kp):
            for f in (0.5, 0.9, -0.999999):
                cx.append(complex_row(0.0, f64(f * Kp), kind, p, "imag_axis"))
        # tiny and large arguments
        for x, y in ((1e-300, 1e-300), (1e-8, -1e-8), (1e-3, 2e-3), (1e3, 0.25), (-1e3, -0.1)):
            if mpmath.isfinite(Kp) and abs(y) >= Kp:
                continue
            cx.append(complex_row(x, y, kind, p, "hard"))
        if mpmath.isfinite(Kp):
            # near the pole iK' and 2K + iK' (shared by sn, cn, dn)
            for dx, fy in ((0.0, 1 - 1e-8), (1e-8, 1 - 1e-8), (-1e-5, 1 - 1e-6),
                           (1e-3, -(1 - 1e-3)), (0.0, 1 - 1e-12), (1e-4, 1 + 1e-8)):
                cx.append(complex_row(dx, f64(fy * Kp), kind, p, "pole"))
                if mpmath.isfinite(K):
                    cx.append(complex_row(f64(2 * K + dx), f64(fy * Kp), kind, p, "pole"))
        if mpmath.isfinite(K):
            # zeros: sn at 2K, cn at K, dn at K + iK'
            for x, y in ((2 * K, 1e-9), (2 * K * (1 + 1e-12), -1e-12), (K, 1e-9),
                         (K * (1 - 1e-12), 1e-12), (-K, -1e-6), (3 * K, 0.5)):
                cx.append(complex_row(f64(x), y, kind, p, "zero"))
            if mpmath.isfinite(Kp):
                for dx, dy in ((1e-9, -1e-9), (0.0, -1e-6), (-1e-4, -1e-4)):
                    cx.append(complex_row(f64(K + dx), f64(Kp + dy), kind, p, "zero"))
    with open("tests/data/elliptic_jacobi_complex.csv", "w") as f:
        f.write(header)
        f.write("x,y,kind,param,sn_re,sn_im,cn_re,cn_im,dn_re,dn_im,am_re,am_im,tag\n")
        for r in cx:
            f.write(",".join(r) + "\n")
    print(len(out), "outside rows,", len(cx), "complex rows")


if __name__ == "__main__":
    main()
