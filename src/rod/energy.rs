//! Elastic energy per period of the twisted helix (paper `helix1`, `eq:E-periodic`,
//! `helix3` and the final inequality).
//!
//! Density: the model's `½ M·k` ([`super::first_principles::energy_density_at`]) on the
//! helix's twist vector `(k0 sin φ, k0 cos φ, tau0 + φ_s)` (paper `eq:kappa_0`), which is
//! the paper's `helix1`, `h = ½ [b (tau0 + φ_s)² + (1−a) k0² sin²φ + a k0²]`.
//!
//! - [`energy_per_period_quadrature`]: `∫ h ds` over one period `d` of φ mod 2π by the
//!   trapezoidal rule, which converges geometrically for a smooth periodic integrand over
//!   a full period (Trefethen & Weideman, SIAM Review 56 (2014) 385–458, Thm 3.2); the
//!   result is returned with the difference to the rule with half the points.
//! - [`energy_per_period_corrected`]: the same integral in closed form for the smooth
//!   lattice, from `b φ_s² = (1−a) k0² sin²φ + C0` and `∫_0^K dn² dx = E(m)`
//!   (Jacobi's epsilon function at K, DLMF §22.16(ii)):
//!   `E = l (b tau0² + a k0²) + b tau0 Δφ + b α (4 E(m) − 2 c K(m))`, `2l = d`,
//!   `α = (k0/μ) sqrt(|1−a|/b)`, `c = 1 − m` for `a < 1` and `c = 1` for `a > 1`,
//!   `Δφ = φ(l) − φ(−l) = −2π`.
//! - [`energy_per_period_paper`]: the paper's `eq:E-periodic` as printed,
//!   `l (b tau0² + a k0²) + 2 tau0 Δφ + (k0/μ) sqrt((1−a)/b) (E(m) − (1/3) μ'² K(m))`,
//!   defined (real) only for `a ≤ 1`.
//! - [`energy_no_twist`]: `helix3`, `l (b tau0² + a k0²)`.
//! - [`paper_final_inequality`]: both sides of the paper's last display,
//!   `2 tau0 Δφ + (k0/μ) sqrt((1−a)/b)(E − μ'² K/3) ≤ 4π tau0 − (1/3)(k0²/μ)((1−a)/b) d < 0`.

use super::params::{RodParams, modulus};
use super::profiles::{TwistProfile, TwistState};
use crate::elliptic::{Parameter, complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};
use std::f64::consts::PI;

/// `K(m)` and `E(m)`, from the complementary parameter near `m = 1`.
pub fn complete_integrals(q: &Parameter) -> (f64, f64) {
    let (m, m1) = (q.m(), q.m1());
    if m1 < 0.5 {
        (complete_k_from_m1(m1), complete_e_from_m1(m1))
    } else {
        (complete_k(m), complete_e(m))
    }
}

/// The energy density `h = ½ M·k` at one point of a twist profile: the model's density
/// ([`super::first_principles::energy_density_at`]) on the twist vector
/// `(k0 sin φ, k0 cos φ, tau0 + φ_s)` (paper `eq:kappa_0`).
pub fn energy_density(p: &RodParams, st: &TwistState) -> f64 {
    let kappa = [
        p.k0() * st.sin_phi,
        p.k0() * st.cos_phi,
        p.tau0() + st.phi_s,
    ];
    super::first_principles::energy_density_at(p.a(), p.b(), kappa)
}

/// A quadrature value with the change from halving the number of points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature {
    pub value: f64,
    pub change_from_half: f64,
}

/// `∫ h ds` over one period of the profile (trapezoidal rule, `n` points, `n` even);
/// `None` when the profile has no finite period.
pub fn energy_per_period_quadrature(profile: &TwistProfile, n: usize) -> Option<Quadrature> {
    let d = profile.length_scale()?;
    // Only lattices have a period to integrate over.
    profile.parameter()?;
    let n = n.max(2) & !1;
    let h = d / n as f64;
    let p = profile.params();
    let f: Vec<f64> = (0..n)
        .map(|i| {
            let st = profile.state(-0.5 * d + h * i as f64);
            energy_density(p, &st)
        })
        .collect();
    let full: f64 = f.iter().sum::<f64>() * h;
    let half: f64 = f.iter().step_by(2).sum::<f64>() * 2.0 * h;
    Some(Quadrature {
        value: full,
        change_from_half: (full - half).abs(),
    })
}

/// `α = (k0/μ) sqrt(|1−a|/b)`.
fn alpha(p: &RodParams, q: &Parameter) -> f64 {
    p.k0() * ((1.0 - p.a()).abs() / p.b()).sqrt() / modulus(q)
}

/// Period `d = 4K(m)/α` of the smooth lattice (infinite when `α = 0` or `m = 1`); `None`
/// when the rod has no elliptic parameter.
pub fn lattice_period(p: &RodParams) -> Option<f64> {
    let q = p.parameter()?;
    let (k, _) = complete_integrals(&q);
    Some(4.0 * k / alpha(p, &q))
}

/// The smooth lattice's energy per period in closed form (module header); `None` when the
/// rod has no elliptic parameter.
pub fn energy_per_period_corrected(p: &RodParams) -> Option<f64> {
    let q = p.parameter()?;
    let (k, e) = complete_integrals(&q);
    let al = alpha(p, &q);
    let d = 4.0 * k / al;
    let c = if p.a() <= 1.0 { q.m1() } else { 1.0 };
    Some(
        energy_no_twist(p, d)
            + p.b() * p.tau0() * (-2.0 * PI)
            + p.b() * al * (4.0 * e - 2.0 * c * k),
    )
}

/// `helix3`: `l (b tau0² + a k0²)` for a length `2l = d`: the density of the untwisted
/// helix (φ ≡ 0, constant along the rod) times `d`.
pub fn energy_no_twist(p: &RodParams, d: f64) -> f64 {
    d * energy_density(p, &TwistProfile::constant(*p).state(0.0))
}

/// The paper's `eq:E-periodic` with `Δφ = φ(l) − φ(−l)` and `2l = d`; `None` for `a > 1`
/// (the printed square root is imaginary there) or without an elliptic parameter.
pub fn energy_per_period_paper(p: &RodParams, d: f64, delta_phi: f64) -> Option<f64> {
    let q = p.parameter()?;
    if p.a() > 1.0 {
        return None;
    }
    let (k, e) = complete_integrals(&q);
    let mu = modulus(&q);
    let term = p.k0() / mu * ((1.0 - p.a()) / p.b()).sqrt() * (e - q.m1() * k / 3.0);
    Some(energy_no_twist(p, d) + 2.0 * p.tau0() * delta_phi + term)
}

/// Both sides of the paper's final inequality (`lhs ≤ rhs < 0` is the claim); `None`
/// for `a > 1` or without an elliptic parameter.
pub fn paper_final_inequality(p: &RodParams, d: f64, delta_phi: f64) -> Option<(f64, f64)> {
    let e_paper = energy_per_period_paper(p, d, delta_phi)?;
    let lhs = e_paper - energy_no_twist(p, d);
    let mu = modulus(&p.parameter()?);
    let rhs = 4.0 * PI * p.tau0() - p.k0() * p.k0() / (3.0 * mu) * (1.0 - p.a()) / p.b() * d;
    Some((lhs, rhs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerances::ENERGY_QUADRATURE_REL;

    #[test]
    fn quadrature_matches_the_corrected_closed_form() {
        for (a, b, k0, tau0, mu) in [
            (0.5, 1.3, 0.8, 0.4, 0.6),
            (1.7, 1.3, 0.8, -0.4, 0.9),
            (0.2, 0.05, 2.0, 1.0, 0.3),
        ] {
            let p = RodParams::new(a, b, k0, tau0)
                .unwrap()
                .with_modulus(mu)
                .unwrap();
            let prof = TwistProfile::smooth_lattice(p).unwrap();
            let q = energy_per_period_quadrature(&prof, 512).unwrap();
            let c = energy_per_period_corrected(&p).unwrap();
            assert!(
                (q.value - c).abs() <= ENERGY_QUADRATURE_REL * c.abs(),
                "a={a}: {q:?} vs {c}"
            );
            assert!(
                q.change_from_half <= ENERGY_QUADRATURE_REL * c.abs(),
                "{q:?}"
            );
        }
    }

    #[test]
    fn printed_energy_formula_differs_from_the_quadrature() {
        let p = RodParams::new(0.5, 1.3, 0.8, 0.4)
            .unwrap()
            .with_modulus(0.6)
            .unwrap();
        let prof = TwistProfile::smooth_lattice(p).unwrap();
        let d = prof.length_scale().unwrap();
        let q = energy_per_period_quadrature(&prof, 512).unwrap().value;
        let paper = energy_per_period_paper(&p, d, -2.0 * PI).unwrap();
        assert!((paper - q).abs() > 1e-2 * q.abs(), "{paper} vs {q}");
    }

    #[test]
    fn paper_formulas_are_undefined_for_a_above_one() {
        let p = RodParams::new(1.5, 1.0, 1.0, 1.0)
            .unwrap()
            .with_modulus(0.5)
            .unwrap();
        assert_eq!(energy_per_period_paper(&p, 1.0, -2.0 * PI), None);
        assert!(energy_per_period_corrected(&p).unwrap().is_finite());
    }

    #[test]
    fn the_untwisted_energy_is_helix3_from_the_models_density() {
        // l (b tau0² + a k0²) with 2l = d = 2, by hand
        let p = RodParams::new(0.5, 1.3, 0.8, 0.4).unwrap();
        approx::assert_relative_eq!(
            energy_no_twist(&p, 2.0),
            1.3 * 0.16 + 0.5 * 0.64,
            max_relative = crate::tolerances::EXACT_VS_F64_REL
        );
        // and the density of a twisted state is ½(κ₁² + a κ₂² + b κ₃²) of eq:kappa_0's κ
        let st = TwistProfile::smooth_lattice(p.with_modulus(0.6).unwrap())
            .unwrap()
            .state(0.3);
        let (k1, k2, k3) = (0.8 * st.sin_phi, 0.8 * st.cos_phi, 0.4 + st.phi_s);
        approx::assert_relative_eq!(
            energy_density(&p, &st),
            0.5 * (k1 * k1 + 0.5 * k2 * k2 + 1.3 * k3 * k3),
            max_relative = crate::tolerances::EXACT_VS_F64_REL
        );
    }
}
