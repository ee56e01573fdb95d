//! Complete elliptic integrals K(m) and E(m), parameter m = k² (DLMF 19.2.8), from m or
//! from the complementary parameter m1 = 1 - m.
//!
//! # Method
//!
//! With x = m for m <= 1/2 and x = m1 otherwise (x <= 1/2, nome q = q(x) <= 0.0432):
//!
//! * K, m <= 1/2: K = (π/2) θ3(0, q)² (DLMF 20.9.2), q from the generated table 16q/x
//!   (`gen_tables.py`, Chebyshev fits on 16 intervals, fit error 2^-64), K = π/2 + (π/2) w with
//!   w = θ3² - 1 (up to 0.18) from q = x Q/16 formed exactly, so that its leading term 4q is
//!   exact; (π/2) w rounded (0.13 ulp), then the sum once. (With q and w rounded in double, as
//!   before, K reached 1.26 ulp at m1 = 0.524.)
//! * K, m > 1/2: K(m) = K(m1) ln(1/q1)/π = θ3(0, q1)² ln(1/q1)/2 (DLMF 19.2.9, 20.9.2 with
//!   the nome of m1), ln(1/q1) = 4 ln 2 - ln m1 - ln(16 q1/m1) with ln m1 split as
//!   e ln 2 + ln f, so m1 = 1e-300 is as accurate as m1 = 0.3; f · 16q1/m1 is formed exactly
//!   and only its libm log rounds.
//! * E, m <= 1/2: the generated table of E itself (`ECOMP`).
//! * E, m > 1/2: E = 1 + m1 (C(m1) ln(1/k') + D(m1)) with k' = sqrt(m1), the logarithmic
//!   expansion DLMF 19.12.2 split into its two analytic factors C, D (generated tables
//!   `ELOG_C`, `ELOG_D`).
//! * m < 0: K(m) = K(μ)/sqrt(1 - m), E(m) = sqrt(1 - m) E(μ), μ = -m/(1 - m), μ1 = 1/(1 - m)
//!   (DLMF 19.7.5, imaginary-modulus transformation), with 1 - m, μ1, the square root and the
//!   quotient in double-double and the rounding of μ1 for the tables corrected to first order
//!   by dK/dμ1, dE/dμ1 (DLMF 19.4.1-2); rounded in double they cost up to 1.8 ulp.
//!
//! This is the piecewise-polynomial approach of T. Fukushima, "Precise and fast computation of
//! complete elliptic integrals by piecewise minimax rational function approximation",
//! J. Comput. Appl. Math. 282 (2015) 71-76, and "Fast computation of complete elliptic
//! integrals and Jacobian elliptic functions", Celest. Mech. Dyn. Astron. 105 (2009) 305-328,
//! with polynomial fits of our own and K taken from the nome (so K shares its table with sn,
//! cn, dn). The AGM baseline is in `landen.rs`.
//!
//! Special cases: K(1) = +inf, E(1) = 1; K(m) = E(m) = NaN for m > 1 (complex values) and
//! for NaN; K(-inf) = 0, E(-inf) = +inf.
//!
//! Accuracy (measured against `tests/data/elliptic_complete.csv`, 636 rows from m and from
//! m1, m1 down to 1e-300, m < 0 included): K 0.83 ulp, E 0.51 ulp at most (budgets `K_ULP`,
//! `E_ULP` = 1 in `budget.rs`); randomized, K from m1 against the double-double AGM on
//! 4.8 million points 0.83, K and E against mpmath on 30000 points in [0, 1] 0.75 and 0.54,
//! on 40000 points m < 0 (down to -1e6) 0.70 and 0.59. The bound for K: final rounding 0.5,
//! the product and sum of (π/2) w or (L/2) w 0.25, the libm log 0.07.
//!
//! Cost (`ELLIPTIC.md`): K about 3.6 sin-equivalents over the bulk (one table, one libm log
//! near m = 1, a few double-double steps; 2.5 before w was carried exactly), E 2.6; m < 0
//! evaluates both tables and divides in double-double.

use super::dd::{DD, frexp, mad, two_prod, two_sum};
use super::poly;
use super::tables::{ECOMP, ELOG_C, ELOG_D, QHAT};
use super::theta::Kind;

/// K with table variable x in [0, 1/2] in the given case.
///
/// w = θ3(0)² - 1 (up to 0.18) is carried in double-double from q = x Q/16 formed exactly;
/// the product of w with π/2 or the quarter period is rounded once (0.13 ulp at most) before
/// the final rounding. (Formed in double, w brought the rounding errors of Q, q, τ and w
/// itself, amplified by w/(1 + w), on top of the final rounding: 1.26 ulp at m1 = 0.524.)
#[inline(always)]
fn k_core(kind: Kind, x: f64) -> f64 {
    k_core_dd(kind, x).to_f64()
}

/// As [`k_core`], unrounded (hi + lo, to about 0.15 ulp).
#[inline(always)]
fn k_core_dd(kind: Kind, x: f64) -> DD {
    let qh = poly::eval(&QHAT, x);
    // q = x Q/16 exactly (q_lo from the product's error and Q's low part)
    let x16 = x * 0.0625;
    let (qd, q_lo) = two_prod(qh.hi, x16);
    let q_lo = mad(qh.lo, x16, q_lo);
    // w = θ3(0)² - 1 = (1 + 2q + 2q^4 + 2q^9 + 2q^16)² - 1
    //   = 4q + 4q² + 4q^4 + 8q^5 + 4q^8 + 4q^9 + 8q^10 + 8q^13 + 8q^16 + O(q^17) (q^17 < 2^-76):
    // the leading 4q (up to 0.17) exactly as hi + lo, the rest (below 0.0075) in double; lo is
    // not normalised against hi, which the products below do not need
    let q2 = qd * qd;
    let q4 = q2 * q2;
    let q5 = q4 * qd;
    let rest =
        4.0 * (q2 + q4 + 2.0 * q5 + q4 * q4 * (1.0 + qd + 2.0 * q2 + 2.0 * q5 + 2.0 * q4 * q4));
    let w = DD {
        hi: 4.0 * qd,
        lo: 4.0 * q_lo + rest,
    };
    match kind {
        // K = (π/2)(1 + w) = π/2 + (π/2) w, the product rounded (0.13 ulp) and the sum once
        Kind::Real => {
            let p = DD::FRAC_PI_2;
            DD {
                hi: p.hi,
                lo: mad(p.hi, w.hi, p.lo + (p.hi * w.lo + p.lo * w.hi)),
            }
        }
        Kind::Imag => {
            if x == 0.0 {
                return DD::from_f64(f64::INFINITY);
            }
            // K = (1 + w) L/2, L = ln(1/q) = (4 - e) ln 2 - ln(f Q) with x = f 2^e; f Q is
            // formed exactly, so only the libm log of it (|ln(f Q)| < 0.7, L >= π) rounds
            let (f, e) = frexp(x);
            // (4 - e) ln 2 with ln 2 split so that the high product is exact (|4 - e| < 2^11)
            const LN2_HI: f64 = 0.6931471803691238; // 0x3FE62E42_FEE00000
            const LN2_LO: f64 = 1.9082149292705877e-10; // 0x3DEA39EF_35793C76
            let n = (4 - e) as f64;
            let (fq, fq_lo) = two_prod(f, qh.hi);
            let fq_lo = mad(f, qh.lo, fq_lo);
            let l = DD::new_fast(n * LN2_HI, n * LN2_LO)
                .add_f64(-fq.ln())
                .add_f64(-fq_lo / fq);
            let h = 0.5 * l.hi;
            DD {
                hi: h,
                lo: mad(h, w.hi, 0.5 * l.lo + (h * w.lo + 0.5 * l.lo * w.hi)),
            }
        }
    }
}

/// E with table variable x in [0, 1/2].
#[inline(always)]
fn e_core(kind: Kind, x: f64) -> f64 {
    e_core_dd(kind, x).to_f64()
}

/// As [`e_core`], unrounded.
#[inline(always)]
fn e_core_dd(kind: Kind, x: f64) -> DD {
    match kind {
        Kind::Real => poly::eval(&ECOMP, x),
        Kind::Imag => {
            if x == 0.0 {
                return DD::ONE;
            }
            // E = 1 + x (C ln(1/k') + D), ln(1/k') = -ln(x)/2; C ln(1/k') and D are positive
            let c = poly::eval(&ELOG_C, x);
            let d = poly::eval(&ELOG_D, x);
            let lp = -0.5 * x.ln();
            let (p, pe) = two_prod(c.hi, lp);
            let (b, be) = two_sum(p, d.hi);
            let b_lo = be + pe + mad(c.lo, lp, d.lo);
            let (t, te) = two_prod(x, b);
            let (s, se) = two_sum(1.0, t);
            DD {
                hi: s,
                lo: se + mad(x, b_lo, te),
            }
        }
    }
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
/// Method and accuracy: module documentation of `complete.rs`; DLMF 19.2.8, 20.9.2.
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
    let (k, e) = (k_core_dd(kind, x), e_core_dd(kind, x));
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
