//! Complete elliptic integrals K(m) and E(m), parameter m = k² (DLMF 19.2.8), from m or
//! from the complementary parameter m1 = 1 - m.
//!
//! # Method
//!
//! With x = m for m <= 1/2 and x = m1 otherwise (x in [0, 1/2]), every value is a leading
//! part held exactly (a table constant as hi + lo, or for K near m = 1 a multiple of ln 2
//! plus a logarithm by FastTwoSum) and a rest below 0.2 in double, added with one rounding:
//! no double-double product, no division, at most one libm log.
//!
//! * m <= 1/2: the generated tables of K and E themselves (`KCOMP`, `ECOMP`, `gen_tables.py`:
//!   16 intervals of width 1/32, degree 8 in t = x - c_i, fit error below 2^-58 relative),
//!   value = c0_hi + (c0_lo + t P(t)), |t P| below 0.02.
//! * K, m > 1/2: K = A(m1) L + B(m1), L = ln(1/k') = -ln(m1)/2, the logarithmic expansion
//!   DLMF 19.12.1 split into its two analytic factors A = (2/π) K(m1) = 1 + a and
//!   B = ln 4 + b (tables `KLOG_A` = a, `KLOG_B` = b, absolute fit error 2^-58):
//!   K = L' + a L + b with L' = ln(4/k') = (4 - e) ln 2/2 - ln(f)/2, m1 = f 2^e,
//!   f in [sqrt(1/2), sqrt(2)). (4 - e) LN2_HI/2 is exact and -ln(f)/2 (below 0.18) is added
//!   to it exactly by FastTwoSum, so the only roundings below the final one are those of
//!   a L + b + (the FastTwoSum error + (4 - e) LN2_LO/2), a sum below 0.13 in double, and
//!   the libm log of f: m1 = 1e-300 (K = 346.8) is as accurate as m1 = 0.3.
//! * E, m > 1/2: E = 1 + m1 (C(m1) L + D(m1)) (DLMF 19.12.2 split the same way; tables
//!   `ELOG_C` = C, `ELOG_D` = 1 + m1 D with its constant term as hi + lo):
//!   E = d0_hi + ((d0_lo + t P_D(t)) + m1 C L), m1 C L below 0.12.
//! * m < 0: K(m) = K(μ)/sqrt(1 - m), E(m) = sqrt(1 - m) E(μ), μ = -m/(1 - m), μ1 = 1/(1 - m)
//!   (DLMF 19.7.5, imaginary-modulus transformation), with 1 - m, μ1, the square root and the
//!   quotient in double-double and the rounding of μ1 for the tables corrected to first order
//!   by dK/dμ1, dE/dμ1 (DLMF 19.4.1-2); rounded in double they cost up to 1.8 ulp. The
//!   unrounded hi + lo of the kernels above enters there.
//!
//! This is the piecewise-polynomial approach of T. Fukushima, "Precise and fast computation of
//! complete elliptic integrals by piecewise minimax rational function approximation",
//! J. Comput. Appl. Math. 282 (2015) 71-76, and "Fast computation of complete elliptic
//! integrals and Jacobian elliptic functions", Celest. Mech. Dyn. Astron. 105 (2009) 305-328
//! (direct polynomials for small m, the two analytic factors of the logarithmic form near
//! m = 1), with polynomial fits of our own (near-minimax, Chebyshev interpolation). The AGM
//! baseline is in `landen.rs`.
//!
//! Special cases: K(1) = +inf, E(1) = 1; K(m) = E(m) = NaN for m > 1 (complex values) and
//! for NaN; K(-inf) = 0, E(-inf) = +inf.
//!
//! Accuracy (measured against `tests/data/elliptic_complete.csv`, 640 rows from m and from
//! m1, m1 down to 1e-300, m < 0 included): K 0.68 ulp, E 0.74 ulp at most
//! (budgets `K_ULP`, `E_ULP` = 1 in `budget.rs`), both at hard cases taken from a randomized
//! sweep: 30 million points against double-double AGMs (K: `hp.rs`; E: the AGM with the sum
//! of DLMF 19.8.6, in a one-off sweep), 10 million each m1 uniform in (0, 1], m1
//! log-uniform in [1e-300, 1] and m uniform in [0, 1), and 2.9 million m < 0 (1 - m
//! log-uniform up to 1e6): K 0.68 (m near 0.61), E 0.74 (m near 0.67: in the log branch the
//! roundings of m1 C L, below 0.12, add up to 0.25 to the final 0.5), m < 0 K 0.58, E 0.71;
//! against mpmath on 24000 further random points (m uniform, m1 log-uniform, m < 0) K 0.63,
//! E 0.65; subnormal m1 (5e-324, 1e-310, 2^-1022) against mpmath K 0.32, E 0.
//! Median on the reference set: K 0.26, E 0.25.
//!
//! Cost (`ELLIPTIC.md`; sin about 8.2 ns): one table, 5.6 ns (0.7 sin-equivalents), for
//! m <= 1/2; two tables at one t and a libm log (5.7 ns of it), 16 ns for K and 14.6 ns for E,
//! for m > 1/2; over the bulk arguments of the report K 13.2 ns (1.6), E 12.2 ns (1.5).
//! m < 0 evaluates both kernels and divides in double-double.

use super::dd::{DD, fast_two_sum};
use super::poly;
use super::tables::{ECOMP, ELOG_C, ELOG_D, KCOMP, KLOG_A, KLOG_B};
use super::theta::Kind;

/// Interval of the generated tables holding x in [0, 1/2] (16 intervals of width 1/32; 1/2
/// itself goes to the last) and t = x - c_i, c_i = (2i+1)/64 (exact for i >= 1 by Sterbenz'
/// lemma, within 2^-60 absolute for i = 0).
#[inline(always)]
fn locate(x: f64) -> (usize, f64) {
    let i = ((x * 32.0) as i32).min(15) as usize;
    (i, x - (2 * i + 1) as f64 * (1.0 / 64.0))
}

/// c1 + c2 t + ... + cD t^(D-1) for a table row [c0_hi, c0_lo, c1, ..., cD], by Estrin's
/// scheme (`poly::estrin`; multiply-adds fused only where the target has FMA). Two rows
/// evaluated at the same t share the powers of t after inlining.
#[inline(always)]
fn tail<const W: usize>(c: &[f64; W], t: f64) -> f64 {
    let mut a = [0.0f64; 16];
    let n = W - 2;
    a[..n].copy_from_slice(&c[2..W]);
    poly::estrin(&mut a, n, t)
}

/// x = f 2^e with f in [sqrt(1/2), sqrt(2)), for x > 0 finite (subnormals included); e as f64.
#[inline(always)]
fn split_log(x: f64) -> (f64, f64) {
    let (x, e0) = if x < f64::MIN_POSITIVE {
        (x * f64::from_bits(0x4350_0000_0000_0000), -54.0) // 2^54
    } else {
        (x, 0.0)
    };
    let bits = x.to_bits();
    // the exponent of x / sqrt(1/2), rounded down: subtracting the bits of sqrt(1/2)
    let k = (bits.wrapping_sub(0x3fe6_a09e_667f_3bcd) as i64) >> 52;
    let f = f64::from_bits(bits.wrapping_sub((k as u64) << 52));
    (f, k as f64 + e0)
}

/// ln 2 split so that n LN2_HI is exact for |n| < 2^21 (0x3FE62E42_FEE00000, 32 bits).
const LN2_HI: f64 = 0.6931471803691238;
/// ln 2 - LN2_HI.
const LN2_LO: f64 = 1.9082149292705877e-10;

/// K as hi + lo (hi exact, |lo| below 0.13 and below |hi|/10, not normalised; the result is
/// hi + lo rounded once) with table variable x in [0, 1/2]: x = m (`Kind::Real`) or x = m1
/// (`Kind::Imag`).
#[inline(always)]
fn k_parts(kind: Kind, x: f64) -> (f64, f64) {
    let (i, t) = locate(x);
    match kind {
        // K(x) = c0 + t P(t), c0 as hi + lo: K = c0_hi + (c0_lo + t P), one rounding
        Kind::Real => {
            let c = &KCOMP[i];
            (c[0], c[1] + t * tail(c, t))
        }
        // K = (1 + a) L + (ln 4 + b) = L' + a L + b with L = ln(1/sqrt x), L' = ln(4/sqrt x)
        // = (4 - e) ln 2/2 - ln(f)/2 (x = f 2^e, |ln f| <= ln 2/2, so x = 1e-300 is as
        // accurate as x = 0.3): (4 - e) LN2_HI/2 exact, plus -ln(f)/2 exactly by FastTwoSum
        // (|(4 - e) ln 2/2| >= 1.73 > 0.18), the rest (below 0.13) in double; |a| <= 0.19,
        // |b| <= 0.06
        Kind::Imag => {
            if x == 0.0 {
                return (f64::INFINITY, 0.0);
            }
            let (f, e) = split_log(x);
            let lf = f.ln();
            let l = -0.5 * (e * std::f64::consts::LN_2 + lf);
            let (ca, cb) = (&KLOG_A[i], &KLOG_B[i]);
            let a = ca[0] + t * tail(ca, t);
            let b = cb[0] + (cb[1] + t * tail(cb, t));
            let n = 4.0 - e;
            let (s, se) = fast_two_sum(0.5 * n * LN2_HI, -0.5 * lf);
            (s, (a * l + b) + (se + 0.5 * n * LN2_LO))
        }
    }
}

/// E as hi + lo (as [`k_parts`]) with table variable x in [0, 1/2].
#[inline(always)]
fn e_parts(kind: Kind, x: f64) -> (f64, f64) {
    let (i, t) = locate(x);
    match kind {
        Kind::Real => {
            let c = &ECOMP[i];
            (c[0], c[1] + t * tail(c, t))
        }
        // E = (1 + x D) + x C L with L = ln(1/sqrt x) = -(e ln 2 + ln f)/2; 1 + x D = d0 + t P
        // with d0 as hi + lo (hi >= 1), x C L below 0.12, the rest below 0.02
        Kind::Imag => {
            if x == 0.0 {
                return (1.0, 0.0);
            }
            let (f, e) = split_log(x);
            let l = -0.5 * (e * std::f64::consts::LN_2 + f.ln());
            let (cc, cd) = (&ELOG_C[i], &ELOG_D[i]);
            let c = cc[0] + t * tail(cc, t);
            (cd[0], (cd[1] + t * tail(cd, t)) + x * c * l)
        }
    }
}

#[inline(always)]
fn k_core(kind: Kind, x: f64) -> f64 {
    let (hi, lo) = k_parts(kind, x);
    hi + lo
}

#[inline(always)]
fn e_core(kind: Kind, x: f64) -> f64 {
    let (hi, lo) = e_parts(kind, x);
    hi + lo
}

/// Complete elliptic integral of the first kind K(m) = ∫₀^{π/2} dθ / sqrt(1 - m sin²θ),
/// parameter m = k² (DLMF 19.2.8).
///
/// Domain m <= 1; K(1) = +inf; NaN for m > 1 or NaN. For m near 1 prefer
/// [`complete_k_from_m1`], which takes m1 = 1 - m exactly.
///
/// ```
/// use kirchhoff_audit::elliptic::complete_k;
/// assert_eq!(complete_k(0.0), std::f64::consts::FRAC_PI_2);
/// assert!((complete_k(0.5) - 1.8540746773013719).abs() < 1e-15);
/// ```
///
/// Method and accuracy: module documentation of `complete.rs`; DLMF 19.2.8, 19.12.1.
pub fn complete_k(m: f64) -> f64 {
    if m <= 0.5 {
        if m >= 0.0 {
            return k_core(Kind::Real, m);
        }
        return negative(DD::new(1.0, -m)).0;
    }
    if m <= 1.0 {
        return k_core(Kind::Imag, 1.0 - m);
    }
    f64::NAN
}

/// K as a function of the complementary parameter m1 = 1 - m (m1 >= 0); K(m1 = 0) = +inf.
///
/// ```
/// use kirchhoff_audit::elliptic::complete_k_from_m1;
/// // m1 = 1e-300: K = ln(4/sqrt(m1)) + O(m1 ln m1) = 346.77405831022674...
/// assert!((complete_k_from_m1(1e-300) - 346.77405831022674).abs() < 1e-13);
/// ```
pub fn complete_k_from_m1(m1: f64) -> f64 {
    if m1 < 0.5 {
        if m1 >= 0.0 {
            return k_core(Kind::Imag, m1);
        }
        return f64::NAN;
    }
    if m1 <= 1.0 {
        return k_core(Kind::Real, 1.0 - m1);
    }
    if m1 > 1.0 {
        return negative(DD::from_f64(m1)).0;
    }
    f64::NAN
}

/// Complete elliptic integral of the second kind E(m) = ∫₀^{π/2} sqrt(1 - m sin²θ) dθ,
/// parameter m = k² (DLMF 19.2.8). Domain m <= 1; E(1) = 1; NaN for m > 1 or NaN.
///
/// ```
/// use kirchhoff_audit::elliptic::complete_e;
/// assert_eq!(complete_e(1.0), 1.0);
/// assert!((complete_e(0.5) - 1.3506438810476755).abs() < 1e-15);
/// ```
pub fn complete_e(m: f64) -> f64 {
    if m <= 0.5 {
        if m >= 0.0 {
            return e_core(Kind::Real, m);
        }
        return negative(DD::new(1.0, -m)).1;
    }
    if m <= 1.0 {
        return e_core(Kind::Imag, 1.0 - m);
    }
    f64::NAN
}

/// E as a function of the complementary parameter m1 = 1 - m (m1 >= 0); E(m1 = 0) = 1.
///
/// ```
/// use kirchhoff_audit::elliptic::{complete_e, complete_e_from_m1};
/// assert_eq!(complete_e_from_m1(0.0), 1.0);
/// assert!((complete_e_from_m1(1.0) - std::f64::consts::FRAC_PI_2).abs() < 4e-16);
/// assert!((complete_e_from_m1(0.5) - complete_e(0.5)).abs() < 4e-16);
/// ```
pub fn complete_e_from_m1(m1: f64) -> f64 {
    if m1 < 0.5 {
        if m1 >= 0.0 {
            return e_core(Kind::Imag, m1);
        }
        return f64::NAN;
    }
    if m1 <= 1.0 {
        return e_core(Kind::Real, 1.0 - m1);
    }
    if m1 > 1.0 {
        return negative(DD::from_f64(m1)).1;
    }
    f64::NAN
}

/// (K(m), E(m)) for m < 0 from m1 = 1 - m > 1 (exact, as a double-double):
/// K(m) = K(μ)/sqrt(m1), E(m) = sqrt(m1) E(μ) with μ1 = 1/m1 (DLMF 19.7.5). μ1 is rounded to
/// double for the kernels and its rounding error δ taken to first order,
/// dK/dμ1 = -(E - μ1 K)/(2 μ μ1), dE/dμ1 = -(E - K)/(2μ) (DLMF 19.4.1, 19.4.2); the
/// square root and the quotient in double-double, one final rounding. (Each rounded in double,
/// 1 - m, 1/m1, sqrt m1 and the quotient cost up to 1.8 ulp.)
fn negative(m1: DD) -> (f64, f64) {
    if m1.hi.is_infinite() {
        return (0.0, f64::INFINITY);
    }
    // (beyond 2^966 Dekker's split in the division would overflow; there dK/dμ1 δ is below
    // 2^-60 of K and the plain quotient suffices)
    let mu1 = if m1.hi < 1e290 {
        DD::ONE.div(m1)
    } else {
        DD::from_f64(1.0 / m1.hi)
    };
    let (kind, x) = if mu1.hi >= 0.5 {
        (Kind::Real, 1.0 - mu1.hi)
    } else {
        (Kind::Imag, mu1.hi)
    };
    let dd = |(hi, lo): (f64, f64)| {
        let (hi, lo) = fast_two_sum(hi, lo);
        DD { hi, lo }
    };
    let (k, e) = (dd(k_parts(kind, x)), dd(e_parts(kind, x)));
    let mu = 1.0 - mu1.hi;
    let rel = mu1.lo / mu1.hi; // δ/μ1
    // μ1 dK/dμ1 and μ1 dE/dμ1 (series below μ = 1e-4, where E - μ1 K cancels)
    let (dk, de) = if mu < 1e-4 {
        let c = std::f64::consts::FRAC_PI_8 * mu1.hi;
        (-c * (1.0 + 1.125 * mu), c * (1.0 + 0.375 * mu))
    } else {
        let (kd, ed) = (k.hi, e.hi);
        (
            -(ed - mu1.hi * kd) / (2.0 * mu),
            -(ed - kd) * mu1.hi / (2.0 * mu),
        )
    };
    let k = k.add_f64(dk * rel);
    let e = e.add_f64(de * rel);
    let s = if m1.hi < 1e290 {
        m1.sqrt()
    } else {
        // sqrt's exact square would overflow near f64::MAX
        m1.scale(2f64.powi(-600)).sqrt().scale(2f64.powi(300))
    };
    (k.div(s).to_f64(), e.mul(s).to_f64())
}
