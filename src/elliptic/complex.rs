//! sn, cn, dn and am of a complex argument z = x + iy, parameter m = k² real.
//!
//! Method: the addition theorem with the imaginary transformation (A&S 16.21.1–4,
//! DLMF 22.8.1–3 with 22.6.12): with s, c, d = sn, cn, dn(x | m) and s1, c1, d1 =
//! sn, cn, dn(y | m1), m1 = 1 - m,
//!
//! ```text
//! sn(z) = (s d1 + i c d s1 c1) / δ,  cn(z) = (c c1 - i s d s1 d1) / δ,
//! dn(z) = (d c1 d1 - i m s c s1) / δ,  δ = c1² + m s² s1².
//! ```
//!
//! Both real evaluations are the accurate ones of `jacobi.rs` (the parameter is passed as
//! (m, m1) swapped, so m1 = 1e-300 stays exact on both sides). For 0 <= m <= 1 every term
//! is a product and δ a sum of two nonnegative terms, so there is no cancellation, near the
//! poles (δ → 0) included; the one hazard was underflow: near the poles c1 and s s1 are both
//! small and δ (and products such as m s) can be subnormal, which lost up to 1.1e11 ulp at
//! m = 1e-300, y = K'(1 - 1e-12). δ is therefore scaled by a power of two σ² with
//! σ ~ max(|c1|, |s s1|) and the factors of 1/σ applied to the small factors first; the
//! numerators and δ are exact in double-double and each quotient is rounded once. The
//! amplitude am(z) (the continuation of the real am along the vertical segment from x to
//! x + iy, see [`jacobi_am_complex`]) comes from the same six values in closed form.
//!
//! Accuracy, normwise (|computed - true| in ulps of |true|, `ulp::ulp_error_complex`),
//! 0 <= m <= 1, on `tests/data/elliptic_jacobi_complex.csv` (1457 rows: random bulk in the
//! strip |y| < K', 120 rows with K' < |y| < 3K', both axes, near the poles 2nK + iK' and the
//! zeros of sn, cn, dn, m from 0 to 1 with m or m1 down to 1e-300): sn 2.01, cn 2.09,
//! dn 1.61, am 1.86 ulp at most, medians 0.38, 0.33, 0.33, 0.33 (near the poles and zeros
//! 1.53, 1.70, 1.50, 0.73); on 2615 random points against mpmath 1.95, 1.63, 1.77, 2.86
//! (budgets `SN_COMPLEX_ULP`, `CN_COMPLEX_ULP`, `DN_COMPLEX_ULP` = 3, `AM_COMPLEX_ULP` = 4 in
//! `budget.rs`). The error is that of the six real values (about 0.6 ulp each) as they
//! enter each quotient, plus its rounding (with the products and δ rounded in double:
//! sn 2.94, cn 3.06 and 3.61 on the random points, dn 3.26). A component much smaller than
//! the modulus is accurate relative to the modulus, not to itself. For m < 0 or m > 1 the
//! same formulas are used (sn, cn, dn only) but δ can cancel; no budget there.
//!
//! Special cases: y = 0 gives the real functions; x = 0 gives sn = i sc(y|m1),
//! cn = nc(y|m1), dn = dc(y|m1) (DLMF 22.6.12); NaN in either part gives NaN.

use num_complex::Complex64;

use super::amplitude::jacobi_am_param;
use super::dd::{DD, frexp, two_prod};
use super::jacobi::sn_cn_dn_param;
use super::parameter::Parameter;

/// The real-argument values at x (parameter m) and y (parameter m1) and the common
/// denominator δ = c1² + m s² s1², scaled: with σ = 2^k >= max(|c1|, |s s1|) > σ/2,
/// `c1s` = c1/σ, `ss1` = s s1/σ, `delta_s` = δ/σ² = c1s² + m ss1² (between m/4 and 2, in
/// double; the main paths form it again in double-double), `inv` = 1/σ. Near the poles c1
/// and s s1 are both small and δ itself would be subnormal (c1 = 3e-160 at m = 1e-300,
/// y = K'(1 - 1e-12): δ = 1e-319, 1e11 ulp lost); scaled by a power of two the quotients
/// keep the roundings they have elsewhere.
struct Parts {
    s: f64,
    c: f64,
    d: f64,
    s1: f64,
    c1: f64,
    d1: f64,
    c1s: f64,
    ss1: f64,
    delta_s: f64,
    inv: f64,
}

#[inline(always)]
fn parts(x: f64, y: f64, p: Parameter) -> Parts {
    let (s, c, d) = sn_cn_dn_param(x, p);
    let (s1, c1, d1) = sn_cn_dn_param(y, p.complementary());
    let big = c1.abs().max((s * s1).abs());
    let k = if big > 0.0 && big.is_finite() {
        frexp(big).1.max(-1000)
    } else {
        0
    };
    let inv = 2f64.powi(-k);
    let c1s = c1 * inv;
    let ss1 = s * (s1 * inv);
    let delta_s = c1s * c1s + p.m() * (ss1 * ss1);
    Parts {
        s,
        c,
        d,
        s1,
        c1,
        d1,
        c1s,
        ss1,
        delta_s,
        inv,
    }
}

/// (sn, cn, dn)(z | p) for complex z.
///
/// ```
/// use kirchhoff_audit::elliptic::{Parameter, jacobi_sn_cn_dn_complex_param};
/// use num_complex::Complex64;
/// // sn² + cn² = 1 and dn² + m sn² = 1 hold off the real axis too
/// let p = Parameter::from_m1(0.4)?;
/// let (sn, cn, dn) = jacobi_sn_cn_dn_complex_param(Complex64::new(0.7, 0.4), p);
/// assert!((sn * sn + cn * cn - 1.0).norm() < 1e-14);
/// assert!((dn * dn + sn * sn * p.m() - 1.0).norm() < 1e-14);
/// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
/// ```
pub fn jacobi_sn_cn_dn_complex_param(
    z: Complex64,
    p: Parameter,
) -> (Complex64, Complex64, Complex64) {
    if z.im == 0.0 {
        let (s, c, d) = sn_cn_dn_param(z.re, p);
        let r = |v: f64| Complex64::new(v, 0.0);
        return (r(s), r(c), r(d));
    }
    let Parts {
        s,
        c,
        d,
        s1,
        d1,
        c1s,
        ss1,
        delta_s: ds,
        inv,
        ..
    } = parts(z.re, z.im, p);
    let m = p.m();
    if inv > DD_SCALE_LIMIT {
        // σ < 1e-270 (both c1 and s s1 that small): Dekker's split of the scaled factors
        // could overflow; in double
        let q = |v: f64| v * inv / ds;
        return (
            Complex64::new(q(s * (d1 * inv)), q(c * d * s1 * c1s)),
            Complex64::new(q(c * c1s), -q(ss1 * d * d1)),
            Complex64::new(q(d * c1s * d1), -q(m * (c * ss1))),
        );
    }
    // N/δ = (N σ^-2)/δs with c1 = σ c1s and s s1 = σ ss1: each numerator and δs exact in
    // double-double from the six real values (the factors of σ^-1 applied to the small
    // factors first, so that no product is subnormal where it matters: m s at m = 1e-300 and
    // x near 2K was, and cost 14 ulp in dn), one rounding of the quotient, then the exact
    // scaling by σ^-1. (In double the products, δ and the quotient added up to about 2 ulp:
    // cn reached 3.6 ulp on random points.)
    let ss1 = prod(s, s1 * inv);
    let delta = delta_dd(c1s, ss1, m);
    let q = |n: DD| n.div(delta).to_f64() * inv;
    (
        Complex64::new(q(prod(s, d1 * inv)), q(prod(c, d).mul_f64(s1).mul_f64(c1s))),
        Complex64::new(q(prod(c, c1s)), -q(ss1.mul_f64(d).mul_f64(d1))),
        Complex64::new(q(prod(d, c1s).mul_f64(d1)), -q(ss1.mul_f64(c).mul_f64(m))),
    )
}

/// a b exactly, as a double-double.
#[inline(always)]
fn prod(a: f64, b: f64) -> DD {
    let (hi, lo) = two_prod(a, b);
    DD { hi, lo }
}

/// δ/σ² = c1s² + m (s s1/σ)² in double-double (exact up to the last low-part roundings),
/// with s s1/σ = `ss1`.
#[inline(always)]
fn delta_dd(c1s: f64, ss1: DD, m: f64) -> DD {
    prod(c1s, c1s).add(ss1.sqr().mul_f64(m))
}

/// Above this σ^-1 the double-double products of the scaled factors could overflow in
/// Dekker's split (2^996).
const DD_SCALE_LIMIT: f64 = 1.0e270;

/// (sn, cn, dn)(z | m) for complex z, parameter m = k².
///
/// ```
/// use kirchhoff_audit::elliptic::{jacobi_sn_cn_dn, jacobi_sn_cn_dn_complex};
/// use num_complex::Complex64;
/// let (sn, _, _) = jacobi_sn_cn_dn_complex(Complex64::new(0.4, 0.0), 0.6);
/// assert_eq!(sn.re, jacobi_sn_cn_dn(0.4, 0.6).0);
/// // sn(iy|m) = i sc(y|1-m)
/// let (sn, _, _) = jacobi_sn_cn_dn_complex(Complex64::new(0.0, 0.7), 0.6);
/// let (s, c, _) = jacobi_sn_cn_dn(0.7, 0.4);
/// assert!((sn.im - s / c).abs() < 1e-15 && sn.re == 0.0);
/// ```
pub fn jacobi_sn_cn_dn_complex(z: Complex64, m: f64) -> (Complex64, Complex64, Complex64) {
    jacobi_sn_cn_dn_complex_param(z, Parameter::from_m_unchecked(m))
}

/// am(z | p) for complex z, 0 <= m <= 1; see [`jacobi_am_complex`].
///
/// ```
/// use kirchhoff_audit::elliptic::{Parameter, jacobi_am_complex_param, jacobi_sn_cn_dn_complex_param};
/// use num_complex::Complex64;
/// let (z, p) = (Complex64::new(0.7, 0.4), Parameter::from_m(0.6)?);
/// let a = jacobi_am_complex_param(z, p);
/// let (sn, cn, _) = jacobi_sn_cn_dn_complex_param(z, p);
/// assert!((a.sin() - sn).norm() < 1e-15 && (a.cos() - cn).norm() < 1e-15);
/// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
/// ```
pub fn jacobi_am_complex_param(z: Complex64, p: Parameter) -> Complex64 {
    let (m, m1) = (p.m(), p.m1());
    let nan = Complex64::new(f64::NAN, f64::NAN);
    if z.re.is_nan() || z.im.is_nan() || m.is_nan() || m1.is_nan() {
        return nan;
    }
    if !(0.0..=1.0).contains(&m) || !(0.0..=1.0).contains(&m1) {
        return nan;
    }
    let ax = jacobi_am_param(z.re, p);
    if z.im == 0.0 {
        return Complex64::new(ax, z.im);
    }
    if !z.re.is_finite() || !z.im.is_finite() {
        return nan;
    }
    if m == 0.0 {
        // dn = 1: am(z | 0) = z
        return z;
    }
    let Parts {
        s,
        c,
        d,
        s1,
        c1,
        d1,
        c1s,
        delta_s,
        inv,
        ..
    } = parts(z.re, z.im, p);
    // e^{i am} = cn + i sn = (1 - d s1)/δ (c c1 + i s d1), the factor positive off the
    // half-lines x = 2nK, |y| >= K'. Re am = am(x) + arg((c c1 + i s d1)(c - i s)):
    // the argument of c² c1 + s² d1 + i s c (d1 - c1), whose imaginary part keeps the sign
    // of s c along the segment, so the principal atan2 is the continuous one.
    // d1 - c1 = m s1²/(d1 + c1) where c1 >= 0 (no cancellation for small y).
    let gap = if c1 >= 0.0 {
        m * (s1 * s1) / (d1 + c1)
    } else {
        d1 - c1
    };
    // (both arguments of atan2 scaled by σ^-1 against subnormal products near the poles)
    let re = ax + (s * c * (gap * inv)).atan2(c * c * c1s + s * s * (d1 * inv));
    // sinh Im am = cos(Re am) Im sn - sin(Re am) Im cn = d s1 |(c c1, s d1)|/δ, scaled:
    // |(c c1, s d1)|/δ = |(c c1s, s d1/σ)|/δs σ^-1
    let r = if inv > DD_SCALE_LIMIT {
        let rho_s = (c * c1s).hypot(s * (d1 * inv));
        d * s1 * (rho_s / delta_s * inv)
    } else {
        // in double-double, rounded once (in double: 2.59 ulp at most on the reference rows
        // instead of 1.86)
        let (a, b) = (prod(c, c1s), prod(s, d1 * inv));
        let rho = a.sqr().add(b.sqr()).sqrt();
        let delta = delta_dd(c1s, prod(s, s1 * inv), m);
        prod(d, s1).mul(rho).div(delta).to_f64() * inv
    };
    let im = r.asinh();
    Complex64::new(re, im)
}

/// Jacobi amplitude am(z | m) of a complex argument z = x + iy, parameter 0 <= m <= 1.
///
/// Convention: the analytic continuation of the real amplitude ([`jacobi_am`](super::jacobi_am), the smooth
/// lift) along the vertical segment from x to x + iy,
///
/// ```text
/// am(x + iy) = am(x) + i ∫₀^y dn(x + it | m) dt,
/// ```
///
/// so that sin am = sn, cos am = cn, d am/dz = dn, am(conj z) = conj am(z) and am is real
/// on the real axis (equal to [`jacobi_am`](super::jacobi_am) there). In the strip |Im z| < K'(m) = K(1 - m)
/// this is the analytic function of z (the first poles of dn are at ±iK' + 2nK); beyond it
/// the vertical path is still defined except on the half-lines x = 2nK, |y| >= K' (branch
/// cuts, where NaN or a one-sided value is returned), and the value is that path's.
///
/// Method: with s, c, d = sn, cn, dn(x | m) and s1, c1, d1 = sn, cn, dn(y | 1 - m) (the
/// imaginary transformation, as [`jacobi_sn_cn_dn_complex`]), e^{i am} = cn + i sn =
/// (1 - d s1)/δ · (c c1 + i s d1) with δ = c1² + m s² s1² and a positive first factor, so
///
/// ```text
/// Re am = am(x) + atan2(s c (d1 - c1), c² c1 + s² d1),   d1 - c1 = m s1²/(d1 + c1),
/// Im am = asinh(d s1 hypot(c c1, s d1)/δ),
/// ```
///
/// products and quotients only (no cancellation in the strip; beyond it c² c1 + s² d1 can
/// cancel, c1 < 0), no logarithm of a number near 1; the argument of asinh is formed in
/// double-double and rounded once.
///
/// Special cases: m = 0 gives z; y = 0 gives [`jacobi_am`](super::jacobi_am); NaN in z or m gives NaN, and so
/// does m outside [0, 1] (the sign arguments above need 0 <= m <= 1) and an infinite part
/// with y != 0. At a pole (x = 2nK, y = ±K') the imaginary part is ±inf.
///
/// Accuracy (module documentation): 1.86 ulp at most, median 0.33, normwise, on the
/// reference rows, 2.86 on random points (budget `AM_COMPLEX_ULP` = 4); the atan2, asinh
/// and real am each add their rounding to that of the six real values.
///
/// ```
/// use kirchhoff_audit::elliptic::{jacobi_am, jacobi_am_complex, jacobi_sn_cn_dn_complex};
/// use num_complex::Complex64;
/// let z = Complex64::new(0.7, 0.4);
/// let a = jacobi_am_complex(z, 0.6);
/// let (sn, cn, _) = jacobi_sn_cn_dn_complex(z, 0.6);
/// assert!((a.sin() - sn).norm() < 1e-15 && (a.cos() - cn).norm() < 1e-15);
/// assert_eq!(jacobi_am_complex(Complex64::new(0.7, 0.0), 0.6).re, jacobi_am(0.7, 0.6));
/// ```
pub fn jacobi_am_complex(z: Complex64, m: f64) -> Complex64 {
    jacobi_am_complex_param(z, Parameter::from_m_unchecked(m))
}

/// am(z | m) with the parameter given as m1 = 1 - m (exact near m = 1).
///
/// ```
/// use kirchhoff_audit::elliptic::{jacobi_am_complex_from_m1, jacobi_am_from_m1};
/// use num_complex::Complex64;
/// // on the real axis, the real amplitude
/// let a = jacobi_am_complex_from_m1(Complex64::new(0.7, 0.0), 0.4);
/// assert_eq!((a.re, a.im), (jacobi_am_from_m1(0.7, 0.4), 0.0));
/// ```
pub fn jacobi_am_complex_from_m1(z: Complex64, m1: f64) -> Complex64 {
    jacobi_am_complex_param(z, Parameter::from_m1_unchecked(m1))
}
