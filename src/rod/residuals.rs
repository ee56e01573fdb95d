//! Residuals of the paper's equations along a twist profile.
//!
//! Method: the profile gives φ and its first three derivatives in closed form; the twist
//! vector `k = (k0 sin φ, k0 cos φ, tau0 + φ_s)` (paper `eq:kappa_0`) and everything built
//! from it are carried as derivative jets with running magnitudes ([`super::jet`]).
//!
//! Forces: `F1`, `F2` are *defined* by `eq:Krichhoff-helix-f1`, `-f2` (so those two
//! residuals vanish by construction and are reported as such); `F3` is defined by the
//! combination `cos φ·(f1s) − sin φ·(f2s)`, which is free of φ-derivatives of `F3`:
//! `k0 F3 = k3 (F1 sin φ + F2 cos φ) − (F1_s cos φ − F2_s sin φ)`. For `k0 = 0` this
//! combination is void and `F3` is taken as the constant 0 (any constant solves `f3s`
//! there). The test of a profile is then what is left: the other combination of `f1s`,
//! `f2s` (so both, individually), `f3s` and `f3`.
//!
//! Scaling: each residual is divided by the sum of the magnitudes of every product that
//! went into it (the jet's running magnitude), so for a form that holds exactly the
//! scaled residual is a rounding error, below [`crate::tolerances::RESIDUAL_ROUNDING_BOUND`],
//! and a form that fails shows an O(1) fraction of its own size.

use super::jet::Jet;
use super::numeric_class::NumericClass;
use super::params::RodParams;
use super::profiles::{TwistProfile, TwistState};

/// An equation whose residual is evaluated, keyed by the paper's label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Equation {
    /// `F1_s + k2 F3 − k3 F2 = 0`.
    F1s,
    /// `F2_s + k3 F1 − k1 F3 = 0`.
    F2s,
    /// `F3_s + k1 F2 − k2 F1 = 0`.
    F3s,
    /// `F1 = −a k2_s + (b−1) k1 k3` (defines F1: zero by construction).
    F1,
    /// `F2 = k1_s + (b−a) k2 k3` (defines F2: zero by construction).
    F2,
    /// `b k3_s + (a−1) k1 k2 = 0`.
    F3,
    /// `u_ss + ((a−1)/b) k0² sin u = 0` with `u = 2φ` (`eq:Krichhoff-helix-sg`).
    SineGordon,
    /// `b φ_s² = (1−a) k0² sin²φ + C0` (`eq:phi_s`) with the value the paper gives C0 in
    /// `eq:dens`, `C0 = ((1−a)/b) k0² (μ'/μ)²` (which belongs to `φ_s²`, not `b φ_s²`).
    /// Label `eq:phi_s[C0 of eq:dens]`.
    FirstIntegralPaperC0,
    /// `eq:phi_s` itself, a first integral with the profile's own constant; label
    /// `eq:phi_s`. The constant in that normalisation:
    /// `C0 = (1−a) k0² (μ'/μ)²` for `a < 1`, `(a−1) k0²/μ²` for `a > 1` (μ = 1 for the
    /// kinks; `−(1−a) k0² sin²φ0` for a constant angle φ0).
    FirstIntegralCorrectedC0,
    /// `eq:phi_s` with C0 from `eq:compat-cond3`, `C0 = b tau0²/12 + ((1−a)/4 + b/2) k0²`.
    FirstIntegralCompatC0,
    /// `φ_s² = ((1−a)/b) k0² sin²φ + C0` with `C0 = ((1−a)/b) k0² (μ'/μ)²` (`eq:dens`).
    Dens,
    /// `eq:comb-1` as printed: `[F1_s − k3 F2 + k0 F3 cos φ] sin φ +
    /// [F2_s + k3 F2 − k0 F3 sin φ] cos φ = 0` (note `F2` in the second bracket).
    Comb1,
    /// `eq:comb-2`: `F1_s sin φ + F2_s cos φ + k3 [F1 cos φ − F2 sin φ] = 0`, which is
    /// `sin φ·(f1s) + cos φ·(f2s)`: the combination the profile has to pass.
    Comb2,
    /// `eq:comb-3`: `[4b + 2(1−a) cos 2φ] φ_ss = (1−a)(2φ_s + tau0)² sin 2φ`.
    Comb3,
    /// `eq:comb-4`: `(1−a) k0² sin 4φ + 2b [2k0² − 4φ_s² − 4 tau0 φ_s − tau0²] sin 2φ = 0`.
    Comb4,
    /// `eq:comb-5`: `4b tau0 φ_s = 3(1−a) k0² cos 2φ + 2(b+a−1) k0² − 4 C0 − b tau0²`, with
    /// the profile's own C0 in the normalisation of `eq:phi_s` (the corrected C0).
    Comb5,
    /// `eq:comb-poll` with `eq:comb-coeff`: `A cos² 2φ + B cos 2φ + C = 0` (corrected C0).
    CombPoll,
    /// `eq:comb-poll2`: `−A sin² 2φ − 2B sin²φ + A + B + C = 0` (corrected C0).
    CombPoll2,
    /// `eq:comb-1` derived: `F1` in the second bracket; identical to `eq:comb-2`.
    Comb1Derived,
    /// `eq:comb-3` derived from `eq:comb-2` with f1, f2 substituted:
    /// `[2b + 2(1−a) cos 2φ] φ_ss − (1−a)(2φ_s + tau0)² sin 2φ = 0` (= `(2/k0)·comb-2`).
    Comb3Derived,
    /// `eq:comb-4` derived (f3 substituted):
    /// `(1−a) k0² sin 4φ + 2b [k0² − (2φ_s + tau0)²] sin 2φ = 0`.
    Comb4Derived,
    /// `eq:comb-5` derived (divided by sin 2φ, first integral substituted):
    /// `4b tau0 φ_s = 3(1−a) k0² cos 2φ + (b + 2a − 2) k0² − 4 C0 − b tau0²`.
    Comb5Derived,
}

impl Equation {
    /// The six scalar Kirchhoff equations, in the paper's order.
    pub const KIRCHHOFF: [Equation; 6] = [
        Equation::F1s,
        Equation::F2s,
        Equation::F3s,
        Equation::F1,
        Equation::F2,
        Equation::F3,
    ];

    /// Every equation evaluated here.
    pub const ALL: [Equation; 22] = [
        Equation::F1s,
        Equation::F2s,
        Equation::F3s,
        Equation::F1,
        Equation::F2,
        Equation::F3,
        Equation::SineGordon,
        Equation::FirstIntegralPaperC0,
        Equation::FirstIntegralCorrectedC0,
        Equation::FirstIntegralCompatC0,
        Equation::Dens,
        Equation::Comb1,
        Equation::Comb2,
        Equation::Comb3,
        Equation::Comb4,
        Equation::Comb5,
        Equation::CombPoll,
        Equation::CombPoll2,
        Equation::Comb1Derived,
        Equation::Comb3Derived,
        Equation::Comb4Derived,
        Equation::Comb5Derived,
    ];

    /// The paper's label (with a suffix naming the C0 where one label has several forms).
    pub fn label(&self) -> &'static str {
        match self {
            Equation::F1s => "eq:Krichhoff-helix-f1s",
            Equation::F2s => "eq:Krichhoff-helix-f2s",
            Equation::F3s => "eq:Krichhoff-helix-f3s",
            Equation::F1 => "eq:Krichhoff-helix-f1",
            Equation::F2 => "eq:Krichhoff-helix-f2",
            Equation::F3 => "eq:Krichhoff-helix-f3",
            Equation::SineGordon => "eq:Krichhoff-helix-sg",
            Equation::FirstIntegralPaperC0 => "eq:phi_s[C0 of eq:dens]",
            Equation::FirstIntegralCorrectedC0 => "eq:phi_s",
            Equation::FirstIntegralCompatC0 => "eq:phi_s[C0 of eq:compat-cond3]",
            Equation::Dens => "eq:dens",
            Equation::Comb1 => "eq:comb-1",
            Equation::Comb2 => "eq:comb-2",
            Equation::Comb3 => "eq:comb-3",
            Equation::Comb4 => "eq:comb-4",
            Equation::Comb5 => "eq:comb-5",
            Equation::CombPoll => "eq:comb-poll",
            Equation::CombPoll2 => "eq:comb-poll2",
            Equation::Comb1Derived => "eq:comb-1[derived]",
            Equation::Comb3Derived => "eq:comb-3[derived]",
            Equation::Comb4Derived => "eq:comb-4[derived]",
            Equation::Comb5Derived => "eq:comb-5[derived]",
        }
    }

    /// True for `f1`, `f2`, which define F1 and F2 and so hold by construction.
    pub fn holds_by_construction(&self) -> bool {
        matches!(self, Equation::F1 | Equation::F2)
    }

    fn index(&self) -> usize {
        Equation::ALL.iter().position(|e| e == self).unwrap_or(0)
    }
}

/// The three values of C0 used with the first integral, for a modulus with parameter
/// `m = μ²` and `m1 = 1 − μ²`. Non-lattice profiles use `m = 1, m1 = 0` (μ' = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegrationConstants {
    /// `eq:dens`: `((1−a)/b) k0² (μ'/μ)²`.
    pub paper: f64,
    /// The corrected lattice's constant in the normalisation of `eq:phi_s`.
    pub corrected: f64,
    /// `eq:compat-cond3`: `b tau0²/12 + ((1−a)/4 + b/2) k0²`.
    pub compat: f64,
}

impl IntegrationConstants {
    /// The constants for given parameters and `m`, `m1` (`m = 0` gives infinities, which
    /// only a lattice with unbounded twist rate would need, and no profile has).
    pub fn new(p: &RodParams, m: f64, m1: f64) -> IntegrationConstants {
        let (a, b, k0, tau0) = (p.a(), p.b(), p.k0(), p.tau0());
        let k0sq = k0 * k0;
        // a zero coefficient (a = 1 or k0 = 0) gives C0 = 0 whatever m is, also m = 0
        let times = |c: f64, r: f64| if c == 0.0 { 0.0 } else { c * r };
        let paper = times((1.0 - a) / b * k0sq, m1 / m);
        let corrected = if a <= 1.0 {
            times((1.0 - a) * k0sq, m1 / m)
        } else {
            times((a - 1.0) * k0sq, 1.0 / m)
        };
        let compat = b * tau0 * tau0 / 12.0 + ((1.0 - a) / 4.0 + b / 2.0) * k0sq;
        IntegrationConstants {
            paper,
            corrected,
            compat,
        }
    }

    /// The constants that go with a profile (its modulus, or μ = 1 for the kinks); a
    /// constant angle φ0 has `C0 = b φ_s² − (1−a) k0² sin²φ0 = −(1−a) k0² sin²φ0`.
    pub fn for_profile(profile: &TwistProfile) -> IntegrationConstants {
        let (m, m1) = match profile.parameter() {
            Some(q) => (q.m(), q.m1()),
            None => (1.0, 0.0),
        };
        let mut c = IntegrationConstants::new(profile.params(), m, m1);
        if profile.kind() == super::profiles::ProfileKind::Constant {
            let st = profile.state(0.0);
            let p = profile.params();
            c.corrected = -(1.0 - p.a()) * p.k0() * p.k0() * st.sin_phi * st.sin_phi;
        }
        c
    }
}

/// The force components in the material frame at one point, with their first
/// derivatives (`F1`, `F2` to second order).
#[derive(Debug, Clone, Copy)]
pub struct Forces {
    pub f1: Jet,
    pub f2: Jet,
    pub f3: Jet,
    pub k1: Jet,
    pub k2: Jet,
    pub k3: Jet,
}

/// Twist vector and forces at one state (see the module header for the definitions).
pub fn forces(p: &RodParams, st: &TwistState) -> Forces {
    let (a, b, k0, tau0) = (p.a(), p.b(), p.k0(), p.tau0());
    let phi = Jet::from_derivatives(&[st.phi, st.phi_s, st.phi_ss, st.phi_sss]);
    let (sin, cos) = phi.sin_cos(st.sin_phi, st.cos_phi);
    let k1 = sin.scale(k0);
    let k2 = cos.scale(k0);
    let k3 = Jet::constant(tau0) + phi.d();
    let f1 = k2.d().scale(-a) + (k1 * k3).scale(b - 1.0);
    let f2 = k1.d() + (k2 * k3).scale(b - a);
    let f3 = if k0 != 0.0 {
        (k3 * (f1 * sin + f2 * cos) - (f1.d() * cos - f2.d() * sin)).scale(1.0 / k0)
    } else {
        Jet::constant(0.0)
    };
    Forces {
        f1,
        f2,
        f3,
        k1,
        k2,
        k3,
    }
}

/// Value and magnitude of a jet's order-0 entry.
fn scaled(r: Jet) -> (f64, f64) {
    (r.v[0], r.w[0])
}

/// Scaled residuals of every [`Equation`] at one state, in the order of [`Equation::ALL`].
pub fn point_residuals(p: &RodParams, c0: &IntegrationConstants, st: &TwistState) -> [f64; 22] {
    point_values(p, c0, st).map(|(v, w)| if w == 0.0 { 0.0 } else { v.abs() / w })
}

/// Signed residual (left side minus right side, as written in [`Equation`]) and its
/// running magnitude for every [`Equation`] at one state, in the order of
/// [`Equation::ALL`].
pub fn point_values(p: &RodParams, c0: &IntegrationConstants, st: &TwistState) -> [(f64, f64); 22] {
    let (a, b, k0, tau0) = (p.a(), p.b(), p.k0(), p.tau0());
    let f = forces(p, st);
    let (k1, k2, k3) = (f.k1, f.k2, f.k3);
    let phi = Jet::from_derivatives(&[st.phi, st.phi_s, st.phi_ss, st.phi_sss]);
    let (sin, cos) = phi.sin_cos(st.sin_phi, st.cos_phi);
    let phi_s = phi.d();
    let sin_sq = sin * sin;
    let k0sq = k0 * k0;

    let f1s = f.f1.d() + k2 * f.f3 - k3 * f.f2;
    let f2s = f.f2.d() + k3 * f.f1 - k1 * f.f3;
    let f3s = f.f3.d() + k1 * f.f2 - k2 * f.f1;
    let f1 = f.f1 - (k2.d().scale(-a) + (k1 * k3).scale(b - 1.0));
    let f2 = f.f2 - (k1.d() + (k2 * k3).scale(b - a));
    let f3 = k3.d().scale(b) + (k1 * k2).scale(a - 1.0);
    let sg = phi.d().d().scale(2.0) + (sin * cos).scale(2.0 * (a - 1.0) / b * k0sq);
    let first =
        |c: f64| (phi_s * phi_s).scale(b) - sin_sq.scale((1.0 - a) * k0sq) - Jet::constant(c);
    let dens = phi_s * phi_s - sin_sq.scale((1.0 - a) / b * k0sq) - Jet::constant(c0.paper);

    // The paper's intermediate steps as printed.
    let comb1 = (f.f1.d() - k3 * f.f2 + (f.f3 * cos).scale(k0)) * sin
        + (f.f2.d() + k3 * f.f2 - (f.f3 * sin).scale(k0)) * cos;
    let comb2 = f.f1.d() * sin + f.f2.d() * cos + k3 * (f.f1 * cos - f.f2 * sin);
    let sin2 = (sin * cos).scale(2.0);
    let cos2 = cos * cos - sin * sin;
    let sin4 = (sin2 * cos2).scale(2.0);
    let tau = Jet::constant(tau0);
    let two_phi_s_tau = phi_s.scale(2.0) + tau;
    let comb3 = (Jet::constant(4.0 * b) + cos2.scale(2.0 * (1.0 - a))) * phi_s.d()
        - (two_phi_s_tau * two_phi_s_tau * sin2).scale(1.0 - a);
    let bracket = Jet::constant(2.0 * k0sq - tau0 * tau0)
        - (phi_s * phi_s).scale(4.0)
        - phi_s.scale(4.0 * tau0);
    let comb4 = sin4.scale((1.0 - a) * k0sq) + (bracket * sin2).scale(2.0 * b);
    let cc = c0.corrected;
    // G = 2(b+a−1) k0² − 4 C0 − b tau0², as in eq:comb-5 and eq:comb-coeff.
    let g = 2.0 * (b + a - 1.0) * k0sq - 4.0 * cc - b * tau0 * tau0;
    let comb5 = phi_s.scale(4.0 * b * tau0) - cos2.scale(3.0 * (1.0 - a) * k0sq) - Jet::constant(g);
    let qa = -9.0 * (1.0 - a).powi(2) * k0sq * k0sq;
    let qb = -8.0 * b * tau0 * tau0 * (1.0 - a) * k0sq - 6.0 * (1.0 - a) * k0sq * g;
    let qc = 8.0 * b * tau0 * tau0 * ((1.0 - a) * k0sq + 2.0 * cc) - g * g;
    let poll = (cos2 * cos2).scale(qa) + cos2.scale(qb) + Jet::constant(qc);
    let poll2 = (sin2 * sin2).scale(-qa) - sin_sq.scale(2.0 * qb) + Jet::constant(qa + qb + qc);

    // The same steps as derived (see the variants' documentation).
    let comb1_d = (f.f1.d() - k3 * f.f2 + (f.f3 * cos).scale(k0)) * sin
        + (f.f2.d() + k3 * f.f1 - (f.f3 * sin).scale(k0)) * cos;
    let comb3_d = (Jet::constant(2.0 * b) + cos2.scale(2.0 * (1.0 - a))) * phi_s.d()
        - (two_phi_s_tau * two_phi_s_tau * sin2).scale(1.0 - a);
    let comb4_d = sin4.scale((1.0 - a) * k0sq)
        + ((Jet::constant(k0sq) - two_phi_s_tau * two_phi_s_tau) * sin2).scale(2.0 * b);
    let g_d = (b + 2.0 * a - 2.0) * k0sq - 4.0 * cc - b * tau0 * tau0;
    let comb5_d =
        phi_s.scale(4.0 * b * tau0) - cos2.scale(3.0 * (1.0 - a) * k0sq) - Jet::constant(g_d);
    [
        scaled(f1s),
        scaled(f2s),
        scaled(f3s),
        scaled(f1),
        scaled(f2),
        scaled(f3),
        scaled(sg),
        scaled(first(c0.paper)),
        scaled(first(c0.corrected)),
        scaled(first(c0.compat)),
        scaled(dens),
        scaled(comb1),
        scaled(comb2),
        scaled(comb3),
        scaled(comb4),
        scaled(comb5),
        scaled(poll),
        scaled(poll2),
        scaled(comb1_d),
        scaled(comb3_d),
        scaled(comb4_d),
        scaled(comb5_d),
    ]
}

/// The largest scaled residual of one equation along the sampled rod, and where.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquationResidual {
    pub equation: Equation,
    pub max_scaled: f64,
    pub at_s: f64,
    /// Every sample point had finite terms whose magnitude stayed above
    /// [`crate::tolerances::RESIDUAL_MAGNITUDE_FLOOR`] (or was exactly zero): the scaled
    /// residual means what it says. False where terms overflowed or sank into the subnormal
    /// range, so that their rounding is no longer relative.
    pub well_scaled: bool,
    /// The largest magnitude (sum of |terms|) along the sampled rod.
    pub magnitude: f64,
}

/// The largest scaled residual of each equation over the given arc lengths.
pub fn max_residuals(profile: &TwistProfile, points: &[f64]) -> Vec<EquationResidual> {
    let c0 = IntegrationConstants::for_profile(profile);
    let mut out: Vec<EquationResidual> = Equation::ALL
        .iter()
        .map(|&equation| EquationResidual {
            equation,
            max_scaled: 0.0,
            at_s: f64::NAN,
            well_scaled: true,
            magnitude: 0.0,
        })
        .collect();
    // the largest magnitude of each equation's terms along the rod (it may vanish at single
    // points, where the terms vanish; not everywhere unless the terms underflowed)
    let mut largest = vec![0.0_f64; out.len()];
    let floor = crate::tolerances::RESIDUAL_MAGNITUDE_FLOOR;
    let sunk = |x: f64| x != 0.0 && x.abs() < floor;
    for &s in points {
        let st = profile.state(s);
        // a derivative of φ in the subnormal range has lost its digits before any product
        // and so has a bending curvature k0 sin φ or k0 cos φ below the normal range (a
        // lattice's tails near m = 1 times a small k0), which a large a may multiply back
        let k0 = profile.params().k0();
        let product_sunk = |y: f64| k0 != 0.0 && y != 0.0 && (k0 * y).abs() < floor;
        let state_sunk = (k0 != 0.0 && k0 * k0 < floor)
            || sunk(st.phi_s)
            || sunk(st.phi_ss)
            || sunk(st.phi_sss)
            || product_sunk(st.sin_phi)
            || product_sunk(st.cos_phi);
        let r = point_values(profile.params(), &c0, &st);
        for ((slot, (v, w)), big) in out.iter_mut().zip(r).zip(largest.iter_mut()) {
            let value = if w == 0.0 { 0.0 } else { v.abs() / w };
            // terms in the subnormal range round absolutely: a residual above rounding level
            // there says nothing (a lattice's tails near m = 1 are exponentially small)
            let tiny = state_sunk || sunk(w);
            if !(v.is_finite() && w.is_finite())
                || (tiny && value > crate::tolerances::RESIDUAL_ROUNDING_BOUND)
            {
                slot.well_scaled = false;
            }
            *big = big.max(w);
            // A NaN is recorded too, so that it cannot hide.
            if value.is_nan() || value > slot.max_scaled || slot.at_s.is_nan() {
                slot.max_scaled = value;
                slot.at_s = s;
            }
        }
    }
    for (slot, big) in out.iter_mut().zip(largest) {
        slot.magnitude = big;
        if big > 0.0 && big < crate::tolerances::RESIDUAL_MAGNITUDE_FLOOR {
            slot.well_scaled = false;
        }
    }
    out
}

/// Looks one equation up in a [`max_residuals`] result.
pub fn residual_of(results: &[EquationResidual], equation: Equation) -> f64 {
    results[equation.index()].max_scaled
}

/// `per_length` evenly spaced arc lengths over `lengths` of the profile's length scale,
/// starting off any symmetry point (at 0.137 of the scale, left of the origin for kinks
/// so that the core is covered); the unit length where the profile has no scale.
pub fn sample_points(profile: &TwistProfile, lengths: f64, per_length: usize) -> Vec<f64> {
    let scale = profile.length_scale().unwrap_or(1.0);
    let n = ((lengths * per_length as f64).ceil() as usize).max(1);
    let start = match profile.kind() {
        super::profiles::ProfileKind::KinkPrinted | super::profiles::ProfileKind::KinkCorrected => {
            -0.5 * lengths * scale + 0.137 * scale
        }
        _ => 0.137 * scale,
    };
    (0..n)
        .map(|i| start + scale * lengths * (i as f64) / (n as f64))
        .collect()
}

/// Lengths of the profile's scale sampled by [`standard_residuals`].
pub const STANDARD_LENGTHS: f64 = 4.0;
/// Points per length in [`standard_residuals`].
pub const STANDARD_POINTS_PER_LENGTH: usize = 256;

/// The largest scaled residuals over [`STANDARD_LENGTHS`] of the profile's length scale
/// (four periods of a lattice; four kink widths), [`STANDARD_POINTS_PER_LENGTH`] points
/// each: what the command line and the report show.
///
/// Scaled evaluation: every equation is homogeneous in length (k0, tau0, φ_s are inverse
/// lengths), so its scaled residual is the same for the rod whose lengths are all divided by
/// a power of two, 2^e, and that division is exact in binary floating point. The profile is
/// evaluated at the exponent that brings the largest inverse length — k0, |tau0| or the
/// twist rate k0·sqrt(|1−a|/b)/μ — to order one (nothing overflows), and where an
/// equation's terms still leave the normal range there (k0 ≪ |tau0|: the twist equation's
/// terms are all O(k0²)), at the exponent that brings the twist's own scale, k0 or the
/// rate, to order one (see [`scale_exponents`]); of the evaluations whose terms stay in
/// range, each equation keeps its smallest residual (lost digits only ever enlarge one). Arc lengths are reported in the rod's own units.
pub fn standard_residuals(profile: &TwistProfile) -> Vec<EquationResidual> {
    let mut best: Option<Vec<EquationResidual>> = None;
    for e in scale_exponents(profile) {
        let Ok(p) = profile.rescaled(e) else {
            continue;
        };
        let mut r = max_residuals(
            &p,
            &sample_points(&p, STANDARD_LENGTHS, STANDARD_POINTS_PER_LENGTH),
        );
        for x in &mut r {
            x.at_s = scale_by_power_of_two(x.at_s, e);
        }
        match &mut best {
            None => best = Some(r),
            Some(b) => {
                for (slot, new) in b.iter_mut().zip(r) {
                    // an intermediate that sank into the subnormal range can only make a
                    // residual larger (lost digits), never smaller: of the evaluations with
                    // terms in range, the smallest residual is the one without such loss
                    let usable = |x: &EquationResidual| x.well_scaled && x.magnitude > 0.0;
                    if (usable(&new) && (!usable(slot) || new.max_scaled < slot.max_scaled))
                        || (!slot.well_scaled && new.well_scaled)
                    {
                        *slot = new;
                    }
                }
            }
        }
    }
    let mut out = best.unwrap_or_else(|| {
        max_residuals(
            profile,
            &sample_points(profile, STANDARD_LENGTHS, STANDARD_POINTS_PER_LENGTH),
        )
    });
    // a subnormal parameter m carries fewer than 53 bits, and every derivative of a lattice
    // beyond the first is proportional to it: nothing about the twist is decided there
    if let Some(q) = profile.parameter()
        && q.m() > 0.0
        && q.m() < f64::MIN_POSITIVE
    {
        for r in &mut out {
            if r.max_scaled != 0.0 {
                r.well_scaled = false;
            }
        }
    }
    out
}

/// x·2^e without intermediate overflow or underflow for |e| up to 2100.
pub fn scale_by_power_of_two(x: f64, e: i32) -> f64 {
    let half = e / 2;
    x * 2f64.powi(half) * 2f64.powi(e - half)
}

/// The exponents e (inverse lengths multiplied by 2^e) at which [`standard_residuals`]
/// evaluates a profile: the one that brings max(k0, |tau0|, rate) to order one, then those
/// for max(k0, rate) and for the rate alone (b ≫ 1: the twist is slow), then 0 (the rod as
/// given).
pub fn scale_exponents(profile: &TwistProfile) -> Vec<i32> {
    let p = profile.params();
    let log2 = |x: f64| if x > 0.0 { x.log2() } else { f64::NEG_INFINITY };
    let lk = log2(p.k0());
    let lt = log2(p.tau0().abs());
    // the twist rate k0·sqrt(|1 − a|/b)/μ, in logarithms so that it cannot overflow
    let mu = match profile.kind() {
        super::profiles::ProfileKind::Constant => f64::NAN,
        _ => profile
            .parameter()
            .map_or(1.0, |q| super::params::modulus(&q)),
    };
    let lr = if mu.is_nan() || p.k0() == 0.0 || p.a() == 1.0 {
        f64::NEG_INFINITY
    } else {
        lk + 0.5 * (log2((1.0 - p.a()).abs()) - log2(p.b())) - log2(mu)
    };
    let mut out = Vec::new();
    for l in [lk.max(lt).max(lr), lk.max(lr), lr, 0.0] {
        if l.is_finite() {
            let e = (-l.round()).clamp(-2100.0, 2100.0) as i32;
            if !out.contains(&e) {
                out.push(e);
            }
        }
    }
    out
}

impl EquationResidual {
    /// The class of this residual ([`NumericClass::of_evaluation`]: undecided, with the
    /// reason, where its terms lost their scale). `f1` and `f2` define F1 and F2, so their
    /// residual is zero and they are at rounding level by construction
    /// ([`Equation::holds_by_construction`]).
    pub fn class(&self) -> NumericClass {
        NumericClass::of_evaluation(self.max_scaled, self.well_scaled)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rod::profiles::ProfileKind;
    use crate::tolerances::{RESIDUAL_FAILURE_FLOOR, RESIDUAL_ROUNDING_BOUND};

    fn params(a: f64, tau0: f64) -> RodParams {
        RodParams::new(a, 1.3, 0.8, tau0).unwrap()
    }

    /// The twist equation, its sine-Gordon form and its first integral with the corrected C0.
    const TWIST_FORMS: [Equation; 3] = [
        Equation::F3,
        Equation::SineGordon,
        Equation::FirstIntegralCorrectedC0,
    ];

    /// Asserts that every equation in `equations` holds to rounding in `r`, naming `context`
    /// and the equation if one does not.
    fn assert_hold(r: &[EquationResidual], equations: &[Equation], context: &str) {
        for &e in equations {
            assert!(
                residual_of(r, e) <= RESIDUAL_ROUNDING_BOUND,
                "{context} {} {r:?}",
                e.label()
            );
        }
    }

    /// Asserts that every equation in `equations` fails by at least the failure floor in `r`,
    /// naming `context` and the equation if one does not.
    fn assert_fail(r: &[EquationResidual], equations: &[Equation], context: &str) {
        for &e in equations {
            assert!(
                residual_of(r, e) >= RESIDUAL_FAILURE_FLOOR,
                "{context} {} {r:?}",
                e.label()
            );
        }
    }

    #[test]
    fn untwisted_helix_satisfies_all_six_equations() {
        for (a, tau0) in [(0.5, 0.4), (1.7, -2.0), (1.0, 0.0)] {
            let p = TwistProfile::constant(params(a, tau0));
            let r = max_residuals(&p, &sample_points(&p, 5.0, 20));
            assert_hold(&r, &Equation::KIRCHHOFF, &format!("a={a} tau0={tau0}"));
        }
    }

    #[test]
    fn untwisted_helix_forces_are_the_closed_form() {
        // φ ≡ 0: F1 = 0, F2 = (b−a) k0 tau0, F3 = (b−a) tau0².
        let pr = params(0.5, 0.4);
        let st = TwistProfile::constant(pr).state(1.0);
        let f = forces(&pr, &st);
        assert_eq!(f.f1.v[0], 0.0);
        assert!((f.f2.v[0] - 0.8 * 0.8 * 0.4).abs() < 1e-15);
        assert!((f.f3.v[0] - 0.8 * 0.16).abs() < 1e-15);
    }

    #[test]
    fn corrected_kink_solves_the_twist_equation_but_not_the_force_balance() {
        for a in [0.5, 1.7] {
            let p = TwistProfile::kink_corrected(params(a, 0.4)).unwrap();
            let r = max_residuals(&p, &sample_points(&p, 12.0, 40));
            let case = format!("a={a}");
            assert_hold(&r, &TWIST_FORMS, &case);
            // The paper's C0 (μ = 1: C0 = 0) is the kink's constant only for a < 1; for
            // a > 1 the turned kink has C0 = (a−1) k0² in the normalisation of eq:phi_s.
            let paper_c0 = [Equation::FirstIntegralPaperC0, Equation::Dens];
            if a < 1.0 {
                assert_hold(&r, &paper_c0, &case);
            } else {
                assert_fail(&r, &paper_c0, &case);
            }
            assert_fail(&r, &[Equation::F1s, Equation::F2s, Equation::F3s], &case);
        }
    }

    #[test]
    fn printed_kink_fails_the_twist_equation() {
        let p = TwistProfile::kink_printed(params(0.5, 0.4)).unwrap();
        let r = max_residuals(&p, &sample_points(&p, 12.0, 40));
        assert_fail(
            &r,
            &[
                Equation::F3,
                Equation::SineGordon,
                Equation::FirstIntegralPaperC0,
            ],
            "a=0.5",
        );
    }

    #[test]
    fn defining_equations_vanish_exactly() {
        let p = TwistProfile::kink_printed(params(0.5, 0.4)).unwrap();
        let r = max_residuals(&p, &sample_points(&p, 4.0, 10));
        assert_eq!(residual_of(&r, Equation::F1), 0.0);
        assert_eq!(residual_of(&r, Equation::F2), 0.0);
    }

    fn lattice(kind: ProfileKind, a: f64, tau0: f64, mu: f64) -> TwistProfile {
        TwistProfile::new(kind, params(a, tau0).with_modulus(mu).unwrap()).unwrap()
    }

    /// An equation's (value, scale) at s along the smooth lattice a = 0.5, tau0 = 0.4, μ = 0.6.
    fn smooth_lattice_values() -> impl Fn(f64, Equation) -> (f64, f64) {
        let p = lattice(ProfileKind::Smooth, 0.5, 0.4, 0.6);
        let c0 = IntegrationConstants::for_profile(&p);
        move |s, e| point_values(p.params(), &c0, &p.state(s))[e.index()]
    }

    /// A zero of eq:comb-2 in [2.2, 3.7] by 200 bisections of its sign change there, `val`
    /// giving an equation's (value, scale) at s.
    fn comb2_zero(val: &dyn Fn(f64, Equation) -> (f64, f64)) -> f64 {
        let comb2 = |s: f64| val(s, Equation::Comb2).0;
        let (mut lo, mut hi) = (2.2, 3.7);
        assert!(comb2(lo) * comb2(hi) < 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if comb2(mid) * comb2(lo) <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        lo
    }

    #[test]
    fn smooth_lattice_solves_the_twist_equation_and_its_first_integral() {
        for (a, tau0, mu) in [
            (0.5, 0.4, 0.6),
            (0.2, -1.0, 0.95),
            (1.7, 0.4, 0.6),
            (3.0, 0.0, 0.3),
        ] {
            let p = lattice(ProfileKind::Smooth, a, tau0, mu);
            let r = max_residuals(&p, &sample_points(&p, 4.0, 200));
            let mut holds = TWIST_FORMS.to_vec();
            if a < 1.0 {
                holds.push(Equation::Dens);
            }
            assert_hold(&r, &holds, &format!("a={a} tau0={tau0} mu={mu}"));
        }
    }

    #[test]
    fn smooth_lattice_fails_the_force_balance() {
        // The lead's algebra: no non-constant profile satisfies all six equations.
        for (a, tau0, mu) in [
            (0.5, 0.4, 0.6),
            (0.2, -1.0, 0.95),
            (1.7, 0.4, 0.6),
            (0.5, 0.0, 0.3),
        ] {
            let p = lattice(ProfileKind::Smooth, a, tau0, mu);
            let r = max_residuals(&p, &sample_points(&p, 4.0, 200));
            assert_fail(
                &r,
                &[Equation::F1s, Equation::F2s, Equation::F3s],
                &format!("a={a} tau0={tau0} mu={mu}"),
            );
        }
    }

    #[test]
    fn smooth_lattice_fails_even_where_the_paper_says_it_is_compatible() {
        for (a, b, tau0) in [(0.5, 1.0, 1.0), (0.2, 0.1, 2.0)] {
            for pr in crate::rod::maps::paper_compatible_point(a, b, tau0) {
                let k0 = pr.k0();
                let p = TwistProfile::smooth_lattice(pr).unwrap();
                let r = max_residuals(&p, &sample_points(&p, 2.0, 200));
                let case = format!("a={a} b={b} k0={k0} tau0={tau0}");
                // The paper's C0 and that of eq:compat-cond3 agree there by construction…
                assert_hold(&r, &[Equation::Dens], &case);
                // … and still the force balance fails.
                assert_fail(&r, &[Equation::F1s], &case);
            }
        }
    }

    #[test]
    fn printed_lattice_fails_the_twist_equation_and_the_sine_gordon_form() {
        for a in [0.5, 1.7] {
            let p = lattice(ProfileKind::Printed, a, 0.4, 0.6);
            let r = max_residuals(&p, &sample_points(&p, 4.0, 200));
            assert_fail(
                &r,
                &[
                    Equation::F3,
                    Equation::SineGordon,
                    Equation::FirstIntegralPaperC0,
                    Equation::Dens,
                ],
                &format!("a={a}"),
            );
        }
    }

    #[test]
    fn residual_levels_hold_over_a_million_periods() {
        let p = lattice(ProfileKind::Smooth, 0.5, 0.4, 0.6);
        let d = p.length_scale().unwrap();
        let pts: Vec<f64> = (0..200).map(|i| 1e6 * d + d * i as f64 / 50.0).collect();
        let r = max_residuals(&p, &pts);
        assert_hold(&r, &[Equation::F3], "s ≈ 1e6 d");
        assert_fail(&r, &[Equation::F1s], "s ≈ 1e6 d");
    }

    #[test]
    fn hard_cases_keep_the_verdicts() {
        // (a, b, k0, tau0, 1 − μ²): b small and large, tau0 = 0, k0 tiny, a near 1,
        // a far above 1, μ near 1 and near 0.
        let cases = [
            (0.5, 0.01, 0.8, 0.4, 0.64),
            (0.5, 100.0, 0.8, 0.4, 0.64),
            (0.5, 1.3, 0.8, 0.0, 0.64),
            (0.5, 1.3, 1e-8, 0.4, 0.64),
            (1.0 - 1e-9, 1.3, 0.8, 0.4, 0.64),
            (40.0, 1.3, 0.8, 0.4, 0.64),
            (0.5, 1.3, 0.8, 0.4, 1e-14),
            (0.5, 1.3, 0.8, 0.4, 1.0 - 1e-10),
        ];
        for (a, b, k0, tau0, m1) in cases {
            let pr = RodParams::new(a, b, k0, tau0).unwrap();
            let p = TwistProfile::smooth_lattice(pr.with_m1(m1).unwrap()).unwrap();
            let r = max_residuals(&p, &sample_points(&p, 2.0, 300));
            let case = format!("a={a} b={b} k0={k0} tau0={tau0} m1={m1}");
            assert_hold(&r, &TWIST_FORMS, &case);
            // Near a = 1 the failure shrinks like |1 − a| (next test).
            let floor = RESIDUAL_FAILURE_FLOOR * (1.0 - a).abs().min(1.0);
            assert!(
                [Equation::F1s, Equation::F2s, Equation::F3s]
                    .iter()
                    .any(|&eq| residual_of(&r, eq) >= floor),
                "{case} {r:?}"
            );
            let c = TwistProfile::constant(pr);
            let r = max_residuals(&c, &sample_points(&c, 2.0, 50));
            assert_hold(&r, &Equation::KIRCHHOFF, &case);
        }
    }

    #[test]
    fn force_balance_failure_vanishes_linearly_as_the_rod_becomes_symmetric() {
        let f1s = |one_minus_a: f64| {
            let pr = RodParams::new(1.0 - one_minus_a, 1.3, 0.8, 0.4).unwrap();
            let p = TwistProfile::smooth_lattice(pr.with_modulus(0.6).unwrap()).unwrap();
            residual_of(
                &max_residuals(&p, &sample_points(&p, 1.0, 400)),
                Equation::F1s,
            )
        };
        let ratio = f1s(2f64.powi(-30)) / f1s(2f64.powi(-20));
        assert!(
            (ratio * 1024.0 - 1.0).abs() < 0.05,
            "ratio·2¹⁰ = {}",
            ratio * 1024.0
        );
        assert!(f1s(2f64.powi(-30)) > 1e3 * RESIDUAL_ROUNDING_BOUND);
    }

    #[test]
    fn constant_twist_solves_all_six_only_at_multiples_of_a_right_angle() {
        use std::f64::consts::FRAC_PI_4;
        for a in [0.5, 1.7] {
            let pr = params(a, 0.4);
            // φ ≡ π/2: nonzero forces F1 = (b−1) k0 tau0, F3 = (b−1) tau0², all six hold.
            let p = TwistProfile::constant_at(pr, std::f64::consts::FRAC_PI_2, 1.0, 0.0);
            let f = forces(&pr, &p.state(0.0));
            assert!(
                (f.f1.v[0] - 0.3 * 0.8 * 0.4).abs() < 1e-15
                    && (f.f3.v[0] - 0.3 * 0.16).abs() < 1e-15
            );
            let r = max_residuals(&p, &sample_points(&p, 2.0, 10));
            assert_hold(&r, &Equation::KIRCHHOFF, &format!("a={a} φ=π/2"));
            // φ ≡ π/4 fails the twist equation.
            let q = TwistProfile::constant_at(pr, FRAC_PI_4, FRAC_PI_4.sin(), FRAC_PI_4.cos());
            let r = max_residuals(&q, &sample_points(&q, 2.0, 10));
            assert_fail(&r, &[Equation::F3], &format!("a={a} φ=π/4"));
        }
        // The symmetric rod a = 1 takes any constant angle.
        let q = TwistProfile::constant_at(
            params(1.0, 0.4),
            FRAC_PI_4,
            FRAC_PI_4.sin(),
            FRAC_PI_4.cos(),
        );
        let r = max_residuals(&q, &sample_points(&q, 2.0, 10));
        assert_hold(&r, &Equation::KIRCHHOFF, "a=1 φ=π/4");
    }

    #[test]
    fn force_derivatives_match_finite_differences() {
        // F1_s, F2_s (Leibniz jets) against central differences of F1, F2, and F3_s
        // against differences of F3, along the smooth lattice.
        let p = lattice(ProfileKind::Smooth, 0.5, 0.4, 0.8);
        let pr = *p.params();
        let h = 1e-5;
        for s in [0.3, 1.7, 4.4] {
            let (m, c, q) = (
                forces(&pr, &p.state(s - h)),
                forces(&pr, &p.state(s)),
                forces(&pr, &p.state(s + h)),
            );
            for (jm, jc, jq) in [(m.f1, c.f1, q.f1), (m.f2, c.f2, q.f2), (m.f3, c.f3, q.f3)] {
                let fd = (jq.v[0] - jm.v[0]) / (2.0 * h);
                assert!(
                    (fd - jc.v[1]).abs() < 1e-8 * (1.0 + jc.w[1]),
                    "s={s}: {fd} vs {}",
                    jc.v[1]
                );
            }
        }
    }

    #[test]
    fn printed_steps_on_the_exact_solution_phi_zero() {
        // φ ≡ 0 solves all six, so every correct consequence must vanish on it.
        for a in [0.5, 1.7] {
            let p = TwistProfile::constant(params(a, 0.4));
            let r = max_residuals(&p, &sample_points(&p, 1.0, 10));
            let case = format!("a={a}");
            assert_hold(
                &r,
                &[Equation::Comb2, Equation::Comb3, Equation::Comb4],
                &case,
            );
            // eq:comb-1 has F2 where sin φ·(f1s) + cos φ·(f2s) has F1 in the second
            // bracket: it fails on the exact solution.
            assert_fail(&r, &[Equation::Comb1], &case);
            // eq:comb-5 comes from dividing eq:comb-4 by sin 2φ, which vanishes here.
            assert_fail(&r, &[Equation::Comb5], &case);
        }
    }

    #[test]
    fn comb4_is_4b_times_comb3_wherever_the_twist_equation_holds() {
        let p = lattice(ProfileKind::Smooth, 0.5, 0.4, 0.6);
        let c0 = IntegrationConstants::for_profile(&p);
        for s in [0.1, 0.5, 1.3, 2.2, 3.7] {
            let v = point_values(p.params(), &c0, &p.state(s));
            let (c3, c4) = (v[Equation::Comb3.index()], v[Equation::Comb4.index()]);
            assert!(
                (c4.0 - 4.0 * 1.3 * c3.0).abs() <= 1e-14 * (c4.1 + 5.2 * c3.1),
                "s={s}"
            );
        }
    }

    #[test]
    fn comb3_does_not_vanish_where_comb2_does() {
        // If eq:comb-3 followed from eq:comb-2 with f1, f2, f3 substituted, it would vanish
        // at a zero of eq:comb-2 along a profile that satisfies f3. Find such a zero on the
        // smooth lattice by bisection and look at eq:comb-3 there.
        let val = smooth_lattice_values();
        let lo = comb2_zero(&val);
        let (c2, w2) = val(lo, Equation::Comb2);
        let (c3, w3) = val(lo, Equation::Comb3);
        assert!(c2.abs() <= 1e-12 * w2, "not a zero of comb-2: {c2}");
        assert!(
            c3.abs() >= RESIDUAL_FAILURE_FLOOR * w3,
            "comb-3 = {c3} (scale {w3}) at s = {lo}"
        );
    }

    #[test]
    fn derived_steps_are_multiples_of_the_combination() {
        // comb-1[derived] ≡ comb-2 and comb-3[derived] ≡ (2/k0)·comb-2 pointwise on any
        // profile (no equation needed), checked on the printed lattice, which solves none.
        for kind in [ProfileKind::Printed, ProfileKind::Smooth] {
            let p = lattice(kind, 0.5, 0.4, 0.6);
            let c0 = IntegrationConstants::for_profile(&p);
            for s in [0.1, 0.5, 1.3, 2.2, 3.7] {
                let v = point_values(p.params(), &c0, &p.state(s));
                let c2 = v[Equation::Comb2.index()];
                let c1 = v[Equation::Comb1Derived.index()];
                let c3 = v[Equation::Comb3Derived.index()];
                let k0 = p.params().k0();
                assert!(
                    (c1.0 - c2.0).abs() <= 1e-14 * (c1.1 + c2.1),
                    "{kind:?} s={s}"
                );
                assert!(
                    (c3.0 - 2.0 / k0 * c2.0).abs() <= 1e-14 * (c3.1 + 2.0 / k0 * c2.1),
                    "{kind:?} s={s}"
                );
            }
        }
    }

    #[test]
    fn derived_steps_vanish_where_the_combination_does() {
        // At a zero of comb-2 on the smooth lattice (twist equation and first integral
        // hold), comb-3[derived], comb-4[derived] and comb-5[derived] vanish too; the printed
        // comb-4 and comb-5 do not.
        let val = smooth_lattice_values();
        let lo = comb2_zero(&val);
        for e in [
            Equation::Comb3Derived,
            Equation::Comb4Derived,
            Equation::Comb5Derived,
        ] {
            let (v, w) = val(lo, e);
            assert!(v.abs() <= 1e-12 * w, "{} = {v} (scale {w})", e.label());
        }
        for e in [Equation::Comb4, Equation::Comb5] {
            let (v, w) = val(lo, e);
            assert!(
                v.abs() >= RESIDUAL_FAILURE_FLOOR * w,
                "{} = {v} (scale {w})",
                e.label()
            );
        }
    }

    #[test]
    fn labels_are_unique() {
        let mut l: Vec<_> = Equation::ALL.iter().map(|e| e.label()).collect();
        l.sort();
        l.dedup();
        assert_eq!(l.len(), Equation::ALL.len());
    }
}
