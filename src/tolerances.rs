//! Every numerical tolerance of the crate, by name, in one place (after statrs' `prec.rs`).
//! Tests use these names; no test invents its own epsilon.

/// Exact evaluation of an algebra expression at rationals versus its f64 evaluation:
/// relative agreement required (a few dozen roundings in a polynomial of moderate size).
pub const EXACT_VS_F64_REL: f64 = 1e-9;

/// Scaled residual (residual divided by the running magnitude of its terms, see
/// `rod::residuals`) below which an equation counts as satisfied to rounding. The
/// evaluations take at most a few hundred roundings on inputs accurate to a few ulps;
/// measured levels are at most 5.1e-16 (example `witness_levels`, every profile and
/// equation that holds), so this leaves more than two orders of margin.
pub const RESIDUAL_ROUNDING_BOUND: f64 = 1e-13;

/// Magnitude (sum of |terms|) below which a residual's terms have left the normal range of
/// double precision: their rounding is then absolute, not relative, and the scaled residual
/// means nothing. 2^-1022/2^-52 = 2^-970 ≈ 1.0e-292: above it, one ulp of the sum is at most
/// ε of it.
pub const RESIDUAL_MAGNITUDE_FLOOR: f64 = f64::MIN_POSITIVE / f64::EPSILON;

/// Scaled residual above which an equation counts as failing: a failing form shows an O(1)
/// fraction of its own size somewhere along the sampled rod.
pub const RESIDUAL_FAILURE_FLOOR: f64 = 1e-3;

/// An ODE witness agrees with a closed form when its drift is below this multiple of the
/// integrator's estimated global error (difference between runs at tol and tol/100) plus
/// [`WITNESS_CLOSED_FORM_FLOOR`]. The estimate is itself an estimate; the factor covers
/// its uncertainty.
pub const WITNESS_AGREEMENT_FACTOR: f64 = 10.0;

/// The closed form's own rounding, relative to the size of the compared quantity (a lifted
/// angle of size |φ| is known to about ε·|φ|; a few hundred roundings in the Jacobi
/// functions and the argument reduction).
pub const WITNESS_CLOSED_FORM_FLOOR: f64 = 1e-13;

/// Roots `k0²` of the paper's quartic from the `roots` crate versus 25-digit mpmath
/// values: relative agreement (the quadratic formula loses a few digits when the roots
/// are far apart).
pub const QUARTIC_ROOT_REL: f64 = 1e-12;

/// Energy per period by the trapezoidal rule (512 points over one period of a smooth
/// periodic integrand) versus the closed form: relative agreement.
pub const ENERGY_QUADRATURE_REL: f64 = 1e-12;

/// The lifted lattice angle against 40-digit mpmath values, in ulps of `1 + |φ|` (the
/// phase is as accurate as `x = α s` itself: a few roundings in α, one in α s, one in the
/// reduction, and the Jacobi functions' own error). Measured worst case on
/// tests/data/lattice_profiles.csv (up to 3·10⁶ periods, m1 down to 1e-12): 2.7 for φ,
/// 5.5 for the printed (doubled) φ, 1.0 for φ_s (example `lattice_ulps`).
pub const LATTICE_PHASE_ULPS: f64 = 16.0;

/// A witness run is resolved only while its estimated global error stays below this
/// fraction of the compared quantity's size (`1 + scale`). Beyond it the comparison run
/// has itself wandered off (the full Kirchhoff system from non-solution data is
/// sensitive: for a = 1.7 over 1000 periods the two runs differ by 1.2) and the drift
/// says nothing.
pub const WITNESS_RESOLUTION_LIMIT: f64 = 1e-4;

/// Elliptic identities sn² + cn² = 1 and dn² + m sn² = 1 evaluated in f64 from the computed
/// values: each value within 2 ulp, so the residual is a few ulps of 1.
pub const ELLIPTIC_IDENTITY_ABS: f64 = 8.0 * f64::EPSILON;

/// Addition theorem sn(u + v) = (sn u cn v dn v + sn v cn u dn u)/(1 - m sn²u sn²v), right
/// side in f64 from 2-ulp values (a dozen roundings, denominator >= m1 kept away from 0).
pub const ELLIPTIC_ADDITION_ABS: f64 = 32.0 * f64::EPSILON;

/// Central difference (f(u + h) - f(u - h))/(2h) with h = 2^-16 against the derivative:
/// truncation h² |f'''|/6 and rounding 2 ulp/h, both below this for |f'''| <= 20.
pub const ELLIPTIC_DERIVATIVE_ABS: f64 = 1e-8;

/// Period checks am(u + 2K) - am(u) = π with u + 2K rounded: the rounding of the shifted
/// argument (half an ulp of it, times dn <= 1) plus 2 ulp of each value; in units of ulp of
/// the larger argument, added to this many ulps of the result.
pub const ELLIPTIC_PERIOD_ULPS: f64 = 8.0;

/// Legendre's relation E K' + E' K - K K' = π/2 from four 1-ulp values: relative to K K'.
pub const ELLIPTIC_LEGENDRE_REL: f64 = 8.0 * f64::EPSILON;

/// Complex sn, cn, dn through the addition theorem: identities hold to this relative to the
/// size of the terms (cancellation near the poles excluded by the tests' range).
pub const ELLIPTIC_COMPLEX_REL: f64 = 64.0 * f64::EPSILON;

/// A claimed inequality `lhs <= rhs` checked at sample points is refuted where
/// lhs − rhs exceeds this fraction of |lhs| + |rhs| (so rounding cannot refute it).
pub const INEQUALITY_REFUTATION_REL: f64 = 1e-9;

/// A printed form and its derived (true) form that differ are not proportional: at random
/// points of moderate size their ratio moves by more than this, while a proportional pair
/// keeps its ratio to rounding (about 1e-13 relative on the sizes the tests draw).
pub const NONPROPORTIONAL_RATIO_SPREAD: f64 = 1e-6;
