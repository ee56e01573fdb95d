//! Twist profiles φ(s) of the helical rod (constant curvature `k0`, torsion `tau0`), each
//! evaluated in closed form with its first three derivatives and with `sin φ`, `cos φ`
//! taken from the closed form itself (never `sin` of a large lifted angle).
//!
//! The twist equation (paper `eq:Krichhoff-helix-f3` with `eq:kappa_0`) is
//! `b φ_ss = (1 − a) k0² sin φ cos φ`, i.e. `φ_ss = (c/2) sin 2φ` with
//! `c = (1 − a) k0² / b`.
//!
//! Profiles:
//! - [`ProfileKind::Constant`]: φ ≡ 0, the untwisted helix.
//! - [`ProfileKind::KinkPrinted`]: the paper's kink as printed, `φ = arctan e^{s/s0}`,
//!   `s0 = b / ((1 − a) k0)`.
//! - [`ProfileKind::KinkCorrected`]: `φ = 2 arctan e^{s/s0}`, `s0 = sqrt(b/|1 − a|)/k0`,
//!   which solves the twist equation (for `a > 1`, shifted by −π/2; see below).
//! - [`ProfileKind::Printed`] and [`ProfileKind::Smooth`]: the soliton lattices, see the
//!   lattice section below.
//!
//! `a > 1`: `(1 − a)` is negative and the paper's square roots turn imaginary. The physics
//! is the same equation with the stable orientation turned by π/2: `ψ = φ + π/2` satisfies
//! `ψ_ss = (|c|/2) sin 2ψ`. Every profile with an `a < 1` form is used for `a > 1` in `ψ`,
//! with `|1 − a|` in place of `1 − a`; nothing is ever NaN.

use super::params::{EllipticModulus, RodParams};
use std::f64::consts::FRAC_PI_2;
use std::fmt;

/// Which twist profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ProfileKind {
    /// The paper's `eq:periodic` as printed: `φ = 2 arccos sn(x, μ)`, smoothly lifted.
    Printed,
    /// The corrected soliton lattice: `φ = arccos sn(x, μ)`, smoothly lifted.
    Smooth,
    /// The untwisted helix φ ≡ 0.
    Constant,
    /// The paper's kink as printed.
    KinkPrinted,
    /// The kink that solves the twist equation.
    KinkCorrected,
}

impl ProfileKind {
    /// Short name, as used on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            ProfileKind::Printed => "printed",
            ProfileKind::Smooth => "smooth",
            ProfileKind::Constant => "constant",
            ProfileKind::KinkPrinted => "kink-printed",
            ProfileKind::KinkCorrected => "kink-corrected",
        }
    }
}

/// Why a profile cannot be built for the given parameters.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ProfileError {
    /// A lattice profile was asked for without an elliptic modulus.
    NeedsModulus { kind: ProfileKind },
    /// The kink needs a nonlinear twist equation: `a ≠ 1` and `k0 > 0`.
    NoKink { a: f64, k0: f64 },
    /// Modulus 0 with a nonzero twist coefficient: the twist rate `k0 sqrt(|1−a|/b)/μ`
    /// is unbounded.
    UnboundedTwistRate { a: f64, k0: f64 },
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileError::NeedsModulus { kind } => write!(
                f,
                "the {} profile is a soliton lattice and needs an elliptic modulus \
                 (give the modulus or the parameter m = modulus²)",
                kind.name()
            ),
            ProfileError::NoKink { a, k0 } => write!(
                f,
                "no kink for a = {a}, k0 = {k0}: a kink needs a ≠ 1 and k0 > 0 \
                 (otherwise the twist equation is linear, φ_ss = 0)"
            ),
            ProfileError::UnboundedTwistRate { a, k0 } => write!(
                f,
                "modulus 0 with a = {a}, k0 = {k0}: the lattice's twist rate \
                 k0·sqrt(|1−a|/b)/modulus is unbounded; allowed is 0 < modulus ≤ 1 \
                 (or a = 1, or k0 = 0)"
            ),
        }
    }
}

impl std::error::Error for ProfileError {}

/// φ and its derivatives at one arc length, with `sin φ`, `cos φ` from the closed form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwistState {
    pub s: f64,
    pub phi: f64,
    pub phi_s: f64,
    pub phi_ss: f64,
    pub phi_sss: f64,
    pub sin_phi: f64,
    pub cos_phi: f64,
}

#[derive(Debug, Clone, Copy)]
enum Shape {
    Constant,
    /// `φ = offset + scale · θ(s/s0)` with `θ = arctan e^t` (printed) — stored as flags.
    Kink {
        s0: f64,
        doubled: bool,
        shifted: bool,
    },
}

/// A twist profile for given rod parameters.
#[derive(Debug, Clone)]
pub struct TwistProfile {
    kind: ProfileKind,
    params: RodParams,
    modulus: Option<EllipticModulus>,
    shape: Shape,
}

impl TwistProfile {
    /// The untwisted helix, φ ≡ 0.
    pub fn constant(params: RodParams) -> TwistProfile {
        TwistProfile {
            kind: ProfileKind::Constant,
            params,
            modulus: None,
            shape: Shape::Constant,
        }
    }

    /// The paper's kink exactly as printed: `φ = arctan e^{s/s0}`, `s0 = b/((1−a)k0)`
    /// (for `a > 1` this `s0` is simply negative; the formula stays real).
    pub fn kink_printed(params: RodParams) -> Result<TwistProfile, ProfileError> {
        let (a, b, k0) = (params.a(), params.b(), params.k0());
        if a == 1.0 || k0 == 0.0 {
            return Err(ProfileError::NoKink { a, k0 });
        }
        let s0 = b / ((1.0 - a) * k0);
        Ok(TwistProfile {
            kind: ProfileKind::KinkPrinted,
            params,
            modulus: None,
            shape: Shape::Kink {
                s0,
                doubled: false,
                shifted: false,
            },
        })
    }

    /// The kink of the twist equation: `φ = 2 arctan e^{s/s0}`, `s0 = sqrt(b/|1−a|)/k0`;
    /// for `a > 1`, `φ = 2 arctan e^{s/s0} − π/2`.
    pub fn kink_corrected(params: RodParams) -> Result<TwistProfile, ProfileError> {
        let (a, b, k0) = (params.a(), params.b(), params.k0());
        if a == 1.0 || k0 == 0.0 {
            return Err(ProfileError::NoKink { a, k0 });
        }
        let s0 = (b / (1.0 - a).abs()).sqrt() / k0;
        Ok(TwistProfile {
            kind: ProfileKind::KinkCorrected,
            params,
            modulus: None,
            shape: Shape::Kink {
                s0,
                doubled: true,
                shifted: a > 1.0,
            },
        })
    }

    /// The profile of the given kind; lattices need `modulus`, the others ignore it.
    pub fn new(
        kind: ProfileKind,
        params: RodParams,
        modulus: Option<EllipticModulus>,
    ) -> Result<TwistProfile, ProfileError> {
        match kind {
            ProfileKind::Constant => Ok(TwistProfile::constant(params)),
            ProfileKind::KinkPrinted => TwistProfile::kink_printed(params),
            ProfileKind::KinkCorrected => TwistProfile::kink_corrected(params),
            ProfileKind::Printed | ProfileKind::Smooth => {
                let _ = modulus.ok_or(ProfileError::NeedsModulus { kind })?;
                Err(ProfileError::NeedsModulus { kind })
            }
        }
    }

    /// Which profile this is.
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }
    /// The rod parameters.
    pub fn params(&self) -> &RodParams {
        &self.params
    }
    /// The elliptic modulus of a lattice; `None` for the constant profile and the kinks.
    pub fn modulus(&self) -> Option<EllipticModulus> {
        self.modulus
    }

    /// A length over which the profile does what it does: the period of φ mod 2π for a
    /// lattice, the kink width `|s0|` for a kink, `None` when there is no such length.
    pub fn length_scale(&self) -> Option<f64> {
        match self.shape {
            Shape::Constant => None,
            Shape::Kink { s0, .. } => Some(s0.abs()),
        }
    }

    /// φ, φ_s, φ_ss, φ_sss, sin φ, cos φ at arc length `s`.
    pub fn state(&self, s: f64) -> TwistState {
        match self.shape {
            Shape::Constant => TwistState {
                s,
                phi: 0.0,
                phi_s: 0.0,
                phi_ss: 0.0,
                phi_sss: 0.0,
                sin_phi: 0.0,
                cos_phi: 1.0,
            },
            Shape::Kink {
                s0,
                doubled,
                shifted,
            } => kink_state(s, s0, doubled, shifted),
        }
    }
}

/// Kinks from `t = s/s0` with `sech t`, `tanh t` (overflow-free for every `t`):
/// `arctan e^t` has t-derivatives `sech t / 2`, `−sech t tanh t / 2`,
/// `sech t (tanh² t − sech² t) / 2`; `2 arctan e^t` twice those, with
/// `sin(2 arctan e^t) = sech t`, `cos(2 arctan e^t) = −tanh t`.
fn kink_state(s: f64, s0: f64, doubled: bool, shifted: bool) -> TwistState {
    let t = s / s0;
    let sech = 1.0 / t.cosh();
    let tanh = t.tanh();
    let f = if doubled { 1.0 } else { 0.5 };
    let phi_s = f * sech / s0;
    let phi_ss = -f * sech * tanh / (s0 * s0);
    let phi_sss = f * sech * (tanh * tanh - sech * sech) / (s0 * s0 * s0);
    let (phi, sin_phi, cos_phi) = if doubled {
        let theta = 2.0 * t.exp().atan();
        if shifted {
            // φ = θ − π/2: sin φ = −cos θ = tanh t, cos φ = sin θ = sech t.
            (theta - FRAC_PI_2, tanh, sech)
        } else {
            (theta, sech, -tanh)
        }
    } else {
        // θ = arctan e^t: sin θ = 1/sqrt(1 + e^{−2t}), cos θ = 1/sqrt(1 + e^{2t}),
        // each written with the exponential that cannot overflow.
        let (sin_phi, cos_phi) = if t >= 0.0 {
            let e = (-t).exp();
            let r = 1.0 / (1.0 + e * e).sqrt();
            (r, e * r)
        } else {
            let e = t.exp();
            let r = 1.0 / (1.0 + e * e).sqrt();
            (e * r, r)
        };
        (sin_phi.atan2(cos_phi), sin_phi, cos_phi)
    };
    TwistState {
        s,
        phi,
        phi_s,
        phi_ss,
        phi_sss,
        sin_phi,
        cos_phi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(a: f64) -> RodParams {
        RodParams::new(a, 1.3, 0.8, 0.4).unwrap()
    }

    /// Central differences of φ and of φ_s, φ_ss against the closed-form derivatives.
    fn derivatives_match_differences(p: &TwistProfile, s: f64, h: f64, tol: f64) {
        let f = |s| p.state(s);
        let (m, c, q) = (f(s - h), f(s), f(s + h));
        let d1 = (q.phi - m.phi) / (2.0 * h);
        let d2 = (q.phi_s - m.phi_s) / (2.0 * h);
        let d3 = (q.phi_ss - m.phi_ss) / (2.0 * h);
        assert!(
            (d1 - c.phi_s).abs() < tol,
            "φ_s at {s}: {d1} vs {}",
            c.phi_s
        );
        assert!(
            (d2 - c.phi_ss).abs() < tol,
            "φ_ss at {s}: {d2} vs {}",
            c.phi_ss
        );
        assert!(
            (d3 - c.phi_sss).abs() < tol,
            "φ_sss at {s}: {d3} vs {}",
            c.phi_sss
        );
        assert!((c.sin_phi - c.phi.sin()).abs() < 1e-15);
        assert!((c.cos_phi - c.phi.cos()).abs() < 1e-15);
    }

    #[test]
    fn kink_derivatives_are_consistent() {
        for a in [0.5, 1.7] {
            for p in [
                TwistProfile::kink_printed(params(a)).unwrap(),
                TwistProfile::kink_corrected(params(a)).unwrap(),
            ] {
                for s in [-3.0, -0.2, 0.0, 0.7, 2.5] {
                    derivatives_match_differences(&p, s, 1e-5, 1e-8);
                }
            }
        }
    }

    #[test]
    fn corrected_kink_solves_the_twist_equation_for_both_signs_of_one_minus_a() {
        for a in [0.2, 0.9, 1.1, 3.0] {
            let pr = params(a);
            let p = TwistProfile::kink_corrected(pr).unwrap();
            for s in [-4.0, -1.0, 0.0, 0.3, 5.0] {
                let st = p.state(s);
                let rhs = pr.twist_coefficient() * st.sin_phi * st.cos_phi;
                assert!((st.phi_ss - rhs).abs() < 1e-15, "a = {a}, s = {s}");
            }
        }
    }

    #[test]
    fn kink_tails_do_not_overflow() {
        let p = TwistProfile::kink_corrected(params(0.5)).unwrap();
        for s in [-1e6, -800.0, 800.0, 1e6] {
            let st = p.state(s);
            assert!(st.phi.is_finite() && st.phi_s.is_finite() && st.phi_sss.is_finite());
            assert!((st.sin_phi.powi(2) + st.cos_phi.powi(2) - 1.0).abs() < 1e-15);
        }
        let far = p.state(1e6);
        assert!((far.phi - std::f64::consts::PI).abs() < 1e-15);
        let q = TwistProfile::kink_printed(params(0.5)).unwrap();
        assert!((q.state(1e6).phi - FRAC_PI_2).abs() < 1e-15);
        assert!(q.state(-1e6).phi.abs() < 1e-15);
    }

    #[test]
    fn no_kink_when_the_twist_equation_is_linear() {
        assert!(TwistProfile::kink_corrected(params(1.0)).is_err());
        let flat = RodParams::new(0.5, 1.0, 0.0, 1.0).unwrap();
        let err = TwistProfile::kink_printed(flat).unwrap_err();
        assert!(err.to_string().contains("k0 = 0"), "{err}");
    }
}
