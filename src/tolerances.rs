//! Every numerical tolerance of the crate, by name, in one place (after statrs' `prec.rs`).
//! Tests use these names; no test invents its own epsilon.

/// Exact evaluation of an algebra expression at rationals versus its f64 evaluation:
/// relative agreement required (a few dozen roundings in a polynomial of moderate size).
pub const EXACT_VS_F64_REL: f64 = 1e-9;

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
