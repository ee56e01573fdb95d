//! Rod parameters and the elliptic modulus, validated on construction.
//!
//! Notation follows the paper (Dandoloff & Grahovski): the torque law is
//! `M = k1 d1 + a k2 d2 + b k3 d3` (`eq:torque`), the helix has constant curvature `k0`
//! and torsion `tau0` (`eq:kappa_0`).
//!
//! Physical ranges:
//! - `a > 0`: second bending stiffness relative to the first; `a = 1` is a symmetric
//!   cross section, `a < 1` and `a > 1` are the two asymmetric cases (for `a > 1` the
//!   stable orientation of the cross section is turned by π/2, see `profiles`).
//!   `a ≤ 0` makes the elastic energy `eq:Helast` indefinite and is rejected.
//! - `b > 0`: scaled torsional stiffness (`b = 1` is the paper's "hyperelastic" case).
//! - `k0 ≥ 0`: curvature of the centre line (a sign of `k0` is absorbed by φ → φ + π).
//! - `tau0`: torsion of the centre line, any finite value (its sign is the handedness).
//!
//! The elliptic modulus: the paper writes `sn(x, m)` with `m` the *modulus* (it defines
//! `m' = sqrt(1 − m²)`). We call the modulus `μ` and store the *parameter* `μ²` (the
//! convention of DLMF 22 and of `crate::elliptic`) together with the complementary
//! parameter `1 − μ²`, which can be given directly so that `μ → 1` loses no digits.

use std::fmt;

/// What was wrong with a rod parameter or modulus.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ParamError {
    /// The value is NaN or infinite.
    NotFinite { name: &'static str, value: f64 },
    /// The value lies outside the allowed range.
    OutOfRange {
        name: &'static str,
        value: f64,
        /// The allowed range, written for a person.
        allowed: &'static str,
        /// Why the range is what it is.
        why: &'static str,
    },
}

/// A number for a message: plain where that is short (`0.6`, `-3`), else in exponent form
/// (`1e-300`, `1.5e160`), never hundreds of digits.
pub fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::NotFinite { name, value } => {
                write!(
                    f,
                    "{name} = {} is not a finite number; {name} must be finite",
                    short(*value)
                )
            }
            ParamError::OutOfRange {
                name,
                value,
                allowed,
                why,
            } => {
                write!(
                    f,
                    "{name} = {} is out of range: allowed is {allowed} ({why})",
                    short(*value)
                )
            }
        }
    }
}

impl std::error::Error for ParamError {}

fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::NotFinite { name, value })
    }
}

/// The four constants of a helical Kirchhoff rod (paper `eq:torque`, `eq:kappa_0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RodParams {
    a: f64,
    b: f64,
    k0: f64,
    tau0: f64,
}

impl RodParams {
    /// Validates and builds the parameters: all finite, `a > 0`, `b > 0`, `k0 ≥ 0`.
    pub fn new(a: f64, b: f64, k0: f64, tau0: f64) -> Result<Self, ParamError> {
        let a = finite("a", a)?;
        let b = finite("b", b)?;
        let k0 = finite("k0", k0)?;
        let tau0 = finite("tau0", tau0)?;
        if a <= 0.0 {
            return Err(ParamError::OutOfRange {
                name: "a",
                value: a,
                allowed: "a > 0",
                why: "a is a bending stiffness ratio; a ≤ 0 makes the elastic energy indefinite",
            });
        }
        if b <= 0.0 {
            return Err(ParamError::OutOfRange {
                name: "b",
                value: b,
                allowed: "b > 0",
                why: "b is the scaled torsional stiffness; b ≤ 0 makes the energy indefinite",
            });
        }
        if k0 < 0.0 {
            return Err(ParamError::OutOfRange {
                name: "k0",
                value: k0,
                allowed: "k0 ≥ 0",
                why: "k0 is the curvature |dt/ds| of the centre line; its sign is absorbed by φ → φ + π",
            });
        }
        Ok(RodParams { a, b, k0, tau0 })
    }

    /// Asymmetry of the cross section (`a = 1`: symmetric).
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Scaled torsional stiffness.
    pub fn b(&self) -> f64 {
        self.b
    }
    /// Curvature of the centre line.
    pub fn k0(&self) -> f64 {
        self.k0
    }
    /// Torsion of the centre line.
    pub fn tau0(&self) -> f64 {
        self.tau0
    }

    /// The coefficient `c = (1 − a) k0² / b` of the twist equation `φ_ss = (c/2) sin 2φ`
    /// (paper `eq:Krichhoff-helix-f3` with `eq:kappa_0`), of either sign.
    pub fn twist_coefficient(&self) -> f64 {
        (1.0 - self.a) * self.k0 * self.k0 / self.b
    }
}

/// The documented range of the numerical cross-check (`rod::residuals::standard_residuals`,
/// the `residuals` command): k0 and |tau0| zero or in [1e-160, 1e160], b in [1e-300, 1e300],
/// a in [1e-100, 1e100], and |tau0| at most 1e150·k0. Inside it the scaled evaluation keeps every residual meaningful or
/// says it is undecided; outside it a value carries too few bits (a subnormal k0) or the
/// powers the equations take of it leave double precision whatever the scaling (a ≥ 1e160
/// with the complementary parameter subnormal gave the twist equation a residual of 1e-2
/// along the lattice that solves it: a loss not yet located, so a is bounded tighter).
pub fn check_evaluation_range(p: &RodParams) -> Result<(), ParamError> {
    const WHY: &str = "the documented range of the numerical cross-check, where the scaled residuals keep their meaning";
    let inverse_length = |name: &'static str, x: f64| {
        if x == 0.0 || (1e-160..=1e160).contains(&x.abs()) {
            Ok(())
        } else {
            Err(ParamError::OutOfRange {
                name,
                value: x,
                allowed: "0 or 1e-160 ≤ |value| ≤ 1e160",
                why: WHY,
            })
        }
    };
    let ratio = |name: &'static str, x: f64| {
        if (1e-300..=1e300).contains(&x) {
            Ok(())
        } else {
            Err(ParamError::OutOfRange {
                name,
                value: x,
                allowed: "1e-300 ≤ value ≤ 1e300",
                why: WHY,
            })
        }
    };
    if !(1e-100..=1e100).contains(&p.a()) {
        return Err(ParamError::OutOfRange {
            name: "a",
            value: p.a(),
            allowed: "1e-100 ≤ a ≤ 1e100",
            why: WHY,
        });
    }
    ratio("b", p.b())?;
    inverse_length("k0", p.k0())?;
    inverse_length("tau0", p.tau0())?;
    // no scaling makes both the twist (k0²) and the torsion (tau0²) representable when the
    // torsion is more than 1e150 times the curvature
    if p.k0() != 0.0 && p.tau0() != 0.0 && (p.tau0().abs().log10() - p.k0().log10()) > 150.0 {
        return Err(ParamError::OutOfRange {
            name: "tau0",
            value: p.tau0(),
            allowed: "|tau0| ≤ 1e150·k0 (or k0 = 0)",
            why: WHY,
        });
    }
    Ok(())
}

/// An elliptic modulus `μ ∈ [0, 1]`, stored as the parameter `m = μ²` and the
/// complementary parameter `m1 = 1 − μ²`, each accurate to rounding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EllipticModulus {
    m: f64,
    m1: f64,
}

const MODULUS_WHY: &str = "the Jacobi functions of the soliton lattice need 0 ≤ μ ≤ 1";

impl EllipticModulus {
    /// From the modulus `μ` (the paper's `m`), `0 ≤ μ ≤ 1`.
    pub fn from_modulus(mu: f64) -> Result<Self, ParamError> {
        let mu = finite("modulus", mu)?;
        if !(0.0..=1.0).contains(&mu) {
            return Err(ParamError::OutOfRange {
                name: "modulus",
                value: mu,
                allowed: "0 ≤ modulus ≤ 1",
                why: MODULUS_WHY,
            });
        }
        // (1 − μ)(1 + μ) keeps the digits of 1 − μ² when μ is close to 1.
        Ok(EllipticModulus {
            m: mu * mu,
            m1: (1.0 - mu) * (1.0 + mu),
        })
    }

    /// From the parameter `m = μ²`, `0 ≤ m ≤ 1`.
    pub fn from_parameter(m: f64) -> Result<Self, ParamError> {
        let m = finite("parameter", m)?;
        if !(0.0..=1.0).contains(&m) {
            return Err(ParamError::OutOfRange {
                name: "parameter",
                value: m,
                allowed: "0 ≤ parameter ≤ 1",
                why: MODULUS_WHY,
            });
        }
        Ok(EllipticModulus { m, m1: 1.0 - m })
    }

    /// From the complementary parameter `m1 = 1 − μ²`, `0 ≤ m1 ≤ 1`; use this near `μ = 1`.
    pub fn from_complementary_parameter(m1: f64) -> Result<Self, ParamError> {
        let m1 = finite("complementary parameter", m1)?;
        if !(0.0..=1.0).contains(&m1) {
            return Err(ParamError::OutOfRange {
                name: "complementary parameter",
                value: m1,
                allowed: "0 ≤ complementary parameter ≤ 1",
                why: MODULUS_WHY,
            });
        }
        Ok(EllipticModulus { m: 1.0 - m1, m1 })
    }

    /// The modulus `μ` (the paper's `m`).
    pub fn modulus(&self) -> f64 {
        self.m.sqrt()
    }
    /// The parameter `m = μ²` (DLMF convention).
    pub fn parameter(&self) -> f64 {
        self.m
    }
    /// The complementary parameter `1 − μ²`.
    pub fn complementary_parameter(&self) -> f64 {
        self.m1
    }
    /// The complementary modulus `μ' = sqrt(1 − μ²)` (the paper's `m'`).
    pub fn complementary_modulus(&self) -> f64 {
        self.m1.sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn valid_parameters_are_kept_exactly() {
        let p = RodParams::new(0.5, 1.5, 2.0, -0.25).unwrap();
        assert_eq!((p.a(), p.b(), p.k0(), p.tau0()), (0.5, 1.5, 2.0, -0.25));
        assert_eq!(p.twist_coefficient(), 0.5 * 4.0 / 1.5);
    }

    #[test]
    fn each_bad_parameter_is_named_in_the_error() {
        for (args, name) in [
            ((f64::NAN, 1.0, 1.0, 1.0), "a"),
            ((0.0, 1.0, 1.0, 1.0), "a"),
            ((0.5, 0.0, 1.0, 1.0), "b"),
            ((0.5, -1.0, 1.0, 1.0), "b"),
            ((0.5, 1.0, -1e-300, 1.0), "k0"),
            ((0.5, 1.0, 1.0, f64::INFINITY), "tau0"),
        ] {
            let err = RodParams::new(args.0, args.1, args.2, args.3).unwrap_err();
            let got = match &err {
                ParamError::NotFinite { name, .. } | ParamError::OutOfRange { name, .. } => *name,
            };
            assert_eq!(got, name, "{err}");
            assert!(err.to_string().starts_with(name), "{err}");
        }
    }

    #[test]
    fn messages_print_numbers_in_short_form() {
        let err = RodParams::new(0.5, -1e-300, 1.0, 0.0)
            .unwrap_err()
            .to_string();
        assert!(err.contains("b = -1e-300"), "{err}");
        assert!(err.len() < 200, "{err}");
        assert_eq!(short(0.6), "0.6");
        assert_eq!(short(1.5e160), "1.5e160");
    }

    #[test]
    fn out_of_range_message_says_what_is_allowed() {
        let err = RodParams::new(0.5, -2.0, 1.0, 0.0).unwrap_err().to_string();
        assert!(err.contains("b = -2") && err.contains("b > 0"), "{err}");
    }

    #[test]
    fn modulus_near_one_keeps_complementary_digits() {
        let mu = 1.0 - 1e-12;
        let e = EllipticModulus::from_modulus(mu).unwrap();
        // δ = 1 − μ is exact (Sterbenz), so 1 − μ² = δ (2 − δ) to rounding.
        let delta = 1.0 - mu;
        let exact = delta * (2.0 - delta);
        assert!((e.complementary_parameter() - exact).abs() <= 4.0 * f64::EPSILON * exact);
        let e1 = EllipticModulus::from_complementary_parameter(1e-300).unwrap();
        assert_eq!(e1.complementary_parameter(), 1e-300);
        assert_eq!(e1.parameter(), 1.0);
    }

    #[test]
    fn the_three_ways_to_give_the_modulus_agree() {
        let a = EllipticModulus::from_modulus(0.6).unwrap();
        let b = EllipticModulus::from_parameter(0.36).unwrap();
        let c = EllipticModulus::from_complementary_parameter(0.64).unwrap();
        for e in [a, b, c] {
            assert!((e.modulus() - 0.6).abs() < 1e-15);
            assert!((e.complementary_modulus() - 0.8).abs() < 1e-15);
        }
    }

    #[test]
    fn modulus_outside_unit_interval_is_rejected() {
        for bad in [-0.1, 1.0 + 1e-15, f64::NAN] {
            assert!(EllipticModulus::from_modulus(bad).is_err());
            assert!(EllipticModulus::from_parameter(bad).is_err());
            assert!(EllipticModulus::from_complementary_parameter(bad).is_err());
        }
        assert!(EllipticModulus::from_modulus(0.0).is_ok());
        assert!(EllipticModulus::from_modulus(1.0).is_ok());
    }
}
