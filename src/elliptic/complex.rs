//! sn, cn, dn of a complex argument z = x + iy, parameter m = k² real.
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
//! (m, m1) swapped, so m1 = 1e-300 stays exact on both sides). The combination adds a few
//! roundings and has cancellation near the poles (δ → 0, where the result is infinite) and
//! where the real and imaginary parts are of very different size; no ulp budget is promised,
//! the tests check identities and the real and imaginary axes.
//!
//! Special cases: y = 0 gives the real functions; x = 0 gives sn = i sc(y|m1),
//! cn = nc(y|m1), dn = dc(y|m1) (DLMF 22.6.12); NaN in either part gives NaN.

use num_complex::Complex64;

use super::jacobi::sn_cn_dn_param;
use super::parameter::Parameter;

/// (sn, cn, dn)(z | p) for complex z.
pub fn jacobi_sn_cn_dn_complex_param(
    z: Complex64,
    p: Parameter,
) -> (Complex64, Complex64, Complex64) {
    let (s, c, d) = sn_cn_dn_param(z.re, p);
    if z.im == 0.0 {
        let r = |v: f64| Complex64::new(v, 0.0);
        return (r(s), r(c), r(d));
    }
    let (s1, c1, d1) = sn_cn_dn_param(z.im, p.complementary());
    let m = p.m();
    let delta = c1 * c1 + m * (s * s) * (s1 * s1);
    (
        Complex64::new(s * d1 / delta, c * d * s1 * c1 / delta),
        Complex64::new(c * c1 / delta, -(s * d * s1 * d1) / delta),
        Complex64::new(d * c1 * d1 / delta, -(m * s * c * s1) / delta),
    )
}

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
