//! The Jacobi amplitude am(u | m), parameter m = k², as the smooth lift: for 0 <= m < 1 it is
//! the continuous, unbounded, increasing function with sin am = sn, cos am = cn, am(0) = 0,
//! am(u + 2K) = am(u) + π (DLMF 22.16.1, 22.16.2); for m = 1 it is the Gudermannian
//! gd(u) = atan(sinh u) (DLMF 22.16.3 limit).
//!
//! # Method
//!
//! The theta engine of `theta.rs` reduces v = πu/(2K) by the quarter period to v = M P + d,
//! |d| <= P/2, and then am(u) = M π/2 + sign(d) atan(t) with t = sc(|d|) for even M and
//! t = k' sc(|d|) for odd M (from am(K - r) = π/2 - atan(k' sc r), DLMF 22.4.3); t is formed
//! as one theta quotient and rounded once, M π/2 is added in double-double. No branch of
//! atan2 is involved, so there are no jumps.
//!
//! Other m: for m < 0 (dn > 0, am still increasing) am = atan2(sn, cn) lifted by the nearest
//! multiple of 2π to πu/(2K(m)); for m > 1 am is periodic and bounded, am = asin(sn) =
//! atan2(sn, cn) (cn > 0) (DLMF 22.16.1 with k > 1). NaN in → NaN; am(±inf | m <= 1) = ±inf
//! except m = 1, where am(±inf) = ±π/2, and am(±inf | m > 1) = NaN (no limit); from 2^52
//! quarter periods on (where sn, cn are NaN) am = π u/(2K) for every m <= 1.
//!
//! Accuracy (reference set, 0 <= m <= 1, hard cases included): 1.06 ulp at most, median
//! 0.25 (budget `AM_ULP` = 2 in `budget.rs`): the rounding of t and the libm atan; 1.25
//! against mpmath on 14000 random points; the fixed-parameter form ([`JacobiFixedM::am`],
//! tables of `piecewise.rs`) 0.81. m < 0 and m > 1: the roundings of atan2 and of the
//! transformation, 1.59 ulp at most on `tests/data/elliptic_jacobi_outside.csv` (budget
//! `AM_OUTSIDE_ULP` = 2.5). Complex argument: `complex.rs`.
//!
//! [`JacobiFixedM::am`]: super::JacobiFixedM::am

use super::complete::{complete_k, complete_k_from_m1};
use super::dd::DD;
use super::jacobi::{sn_cn_dn_param, split};
use super::parameter::Parameter;
use super::theta::{Core, fast_am};

/// Beyond this |u| at m = 1, gd(u) = π/2 - 2 e^{-|u|} to double-double accuracy
/// (the next term, 2 e^{-3u}/3, is below 2^-110 of π/2).
const GD_TAIL: f64 = 40.0;

/// Beyond this |u| (2^990) the double-double steps of the theta path overflow; it is far
/// beyond 2^52 quarter periods for every 0 < m1 (K < 375), where am = π u/(2K).
const HUGE_U: f64 = 9.8e297;

/// am for a [`Parameter`]; see [`jacobi_am`].
///
/// ```
/// use kirchhoff_audit::elliptic::{Parameter, jacobi_am_param, jacobi_sn_cn_dn_param};
/// // sin am = sn, cos am = cn
/// let p = Parameter::from_m(0.5)?;
/// let a = jacobi_am_param(0.8, p);
/// let (sn, cn, _) = jacobi_sn_cn_dn_param(0.8, p);
/// assert!((a.sin() - sn).abs() < 1e-15 && (a.cos() - cn).abs() < 1e-15);
/// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
/// ```
pub fn jacobi_am_param(u: f64, p: Parameter) -> f64 {
    let (m, m1) = (p.m(), p.m1());
    if u.is_nan() || m.is_nan() || m1.is_nan() {
        return f64::NAN;
    }
    if (0.0..=1.0).contains(&m) && (0.0..=1.0).contains(&m1) {
        if u.is_infinite() {
            return if m1 == 0.0 {
                std::f64::consts::FRAC_PI_2.copysign(u)
            } else {
                u
            };
        }
        if m1 == 0.0 && u.abs() > GD_TAIL {
            // gd(u) = π/2 - 2 atan(e^{-u}) = π/2 - 2 e^{-u} (1 + O(e^{-2u})); the theta path
            // forms sinh u = 1/(2 e^{-u}) in double-double, which overflows from |u| = 691.8
            let t = DD::FRAC_PI_2.add_f64(-2.0 * (-u.abs()).exp()).to_f64();
            return t.copysign(u);
        }
        if u.abs() > HUGE_U {
            // beyond 2^52 quarter periods am = π u/(2K) to its rounding (as `Core::am`); formed
            // in double, as the double-double product u π/(2K) overflows (Dekker's split)
            let k = if m <= 0.5 {
                complete_k(m)
            } else {
                complete_k_from_m1(m1)
            };
            return u * (std::f64::consts::FRAC_PI_2 / k);
        }
        let (kind, x) = split(p);
        let ua = DD::from_f64(u.abs());
        let a = match fast_am(kind, x, ua.hi) {
            Some(a) => a,
            None => match Core::cheap(kind, x).am_checked(ua, true) {
                Some(a) => a,
                None => Core::new(kind, x).am(ua),
            },
        };
        return if u.is_sign_negative() { -a } else { a };
    }
    if m.is_infinite() || m1.is_infinite() {
        return f64::NAN;
    }
    if u.is_infinite() {
        // m < 0: increasing and unbounded; m > 1: bounded and periodic, no limit
        return if m < 0.0 { u } else { f64::NAN };
    }
    let (sn, cn, _) = sn_cn_dn_param(u, p);
    let base = sn.atan2(cn);
    if m >= 0.0 {
        // m > 1, or m1 in [-1.1e-16, 0) where m = 1 - m1 rounds to 1: periodic and bounded
        return base;
    }
    // m < 0: lift to the linear part π u /(2 K(m)); from 2^52 quarter periods on, where
    // sn and cn are NaN, that linear part is am to its relative rounding (as for 0 <= m <= 1)
    let k = complete_k_from_m1(m1);
    let lin = std::f64::consts::FRAC_PI_2 * u / k;
    if base.is_nan() {
        return lin;
    }
    let j = ((lin - base) / std::f64::consts::TAU).round();
    base + std::f64::consts::TAU * j
}

/// Jacobi amplitude am(u | m), parameter m = k²: the smooth lift with sin am = sn(u|m),
/// cos am = cn(u|m), am(u + 2K) = am(u) + π (DLMF 22.16.1–2).
///
/// ```
/// use kirchhoff_audit::elliptic::{complete_k, jacobi_am};
/// let k = complete_k(0.9);
/// assert!((jacobi_am(2.0 * k, 0.9) - std::f64::consts::PI).abs() < 1e-15);
/// assert!((jacobi_am(100.0 * k, 0.9) - 50.0 * std::f64::consts::PI).abs() < 1e-13);
/// assert_eq!(jacobi_am(0.3, 0.0), 0.3);
/// ```
pub fn jacobi_am(u: f64, m: f64) -> f64 {
    jacobi_am_param(u, Parameter::from_m_unchecked(m))
}

/// am(u | m) with the parameter given as m1 = 1 - m (exact near m = 1).
///
/// ```
/// use kirchhoff_audit::elliptic::jacobi_am_from_m1;
/// // m1 = 0: am(u | 1) = gd(u) = atan(sinh u); m1 = 1: am(u | 0) = u
/// assert!((jacobi_am_from_m1(1.0, 0.0) - 1f64.sinh().atan()).abs() < 1e-15);
/// assert_eq!(jacobi_am_from_m1(0.3, 1.0), 0.3);
/// ```
pub fn jacobi_am_from_m1(u: f64, m1: f64) -> f64 {
    jacobi_am_param(u, Parameter::from_m1_unchecked(m1))
}
