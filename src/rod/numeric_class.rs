//! What a number of the numerical cross-check says: one vocabulary for every largest scaled
//! residual, whoever computed it (the rod's residuals, the ledger evaluator, the report's
//! tables, the command line). The symbolic verdicts (`holds`, `convention`, `typo`, `fails`)
//! are a different thing and live in `audit::verdict`.
//!
//! Bounds: [`RESIDUAL_ROUNDING_BOUND`] and [`RESIDUAL_FAILURE_FLOOR`] in `tolerances.rs`.

use crate::tolerances::{RESIDUAL_FAILURE_FLOOR, RESIDUAL_ROUNDING_BOUND};
use serde::Serialize;

/// The class of a largest scaled residual.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "class", content = "reason", rename_all = "lowercase")]
pub enum NumericClass {
    /// At rounding level (≤ [`RESIDUAL_ROUNDING_BOUND`]): the form holds along the profile.
    Rounding,
    /// An O(1) fraction of itself (≥ [`RESIDUAL_FAILURE_FLOOR`]): the form fails.
    Failure,
    /// Neither, with the reason.
    Undecided(String),
}

/// The reason given for a residual that double precision cannot evaluate here.
pub const NOT_EVALUABLE: &str = "the residual cannot be evaluated in double precision here";

/// The reason given for a residual whose terms left the normal range of double precision.
pub const NOT_WELL_SCALED: &str = "terms of the residual overflowed or sank into the subnormal range for every scaling tried, so its rounding is no longer relative";

impl NumericClass {
    /// The class of a largest scaled residual.
    pub fn of(x: f64) -> NumericClass {
        if !x.is_finite() {
            NumericClass::Undecided(NOT_EVALUABLE.into())
        } else if x <= RESIDUAL_ROUNDING_BOUND {
            NumericClass::Rounding
        } else if x >= RESIDUAL_FAILURE_FLOOR {
            NumericClass::Failure
        } else {
            NumericClass::Undecided(format!(
                "between rounding level ({RESIDUAL_ROUNDING_BOUND:e}) and the failure floor ({RESIDUAL_FAILURE_FLOOR:e})"
            ))
        }
    }

    /// The class of a residual whose evaluation may have lost its scale: undecided, with
    /// that reason, when `well_scaled` is false, else [`NumericClass::of`].
    pub fn of_evaluation(x: f64, well_scaled: bool) -> NumericClass {
        if well_scaled || !x.is_finite() {
            NumericClass::of(x)
        } else {
            NumericClass::Undecided(NOT_WELL_SCALED.into())
        }
    }

    /// A word for tables and the command line: `holds`, `FAILS`, `undecided`.
    pub fn word(&self) -> &'static str {
        match self {
            NumericClass::Rounding => "holds",
            NumericClass::Failure => "FAILS",
            NumericClass::Undecided(_) => "undecided",
        }
    }

    /// True at rounding level.
    pub fn is_rounding(&self) -> bool {
        *self == NumericClass::Rounding
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bounds_separate_the_three_classes() {
        assert_eq!(NumericClass::of(0.0), NumericClass::Rounding);
        assert_eq!(
            NumericClass::of(RESIDUAL_ROUNDING_BOUND),
            NumericClass::Rounding
        );
        assert_eq!(
            NumericClass::of(RESIDUAL_FAILURE_FLOOR),
            NumericClass::Failure
        );
        assert_eq!(NumericClass::of(1.0), NumericClass::Failure);
        let between = (RESIDUAL_ROUNDING_BOUND * RESIDUAL_FAILURE_FLOOR).sqrt();
        assert!(
            matches!(NumericClass::of(between), NumericClass::Undecided(r) if r.contains("failure floor"))
        );
    }

    #[test]
    fn nan_and_lost_scale_are_undecided_with_their_reason() {
        for x in [f64::NAN, f64::INFINITY] {
            assert_eq!(
                NumericClass::of(x),
                NumericClass::Undecided(NOT_EVALUABLE.into())
            );
        }
        // a residual that looks like rounding but whose terms lost their scale says nothing
        assert_eq!(
            NumericClass::of_evaluation(0.0, false),
            NumericClass::Undecided(NOT_WELL_SCALED.into())
        );
        assert_eq!(
            NumericClass::of_evaluation(0.5, true),
            NumericClass::Failure
        );
        assert_eq!(NumericClass::Failure.word(), "FAILS");
    }
}
