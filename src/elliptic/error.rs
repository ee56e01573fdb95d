//! The error type of the elliptic module.

use std::fmt;

/// What was wrong with a value handed to a checked elliptic constructor (the batch
/// evaluation's input errors belong to the command line, `src/bin/kirchhoff-audit/`).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum EllipticError {
    /// The parameter m = k² (or m1 = 1 - m) was NaN or infinite.
    ParameterNotFinite {
        /// Which name the value was given under (`"m"`, `"m1"`, `"k"`, `"k'"`).
        name: &'static str,
        /// The value.
        value: f64,
    },
    /// The parameter lies outside the range the routine supports.
    ParameterOutOfRange {
        /// Which name the value was given under.
        name: &'static str,
        /// The value.
        value: f64,
        /// The supported range, for people.
        range: &'static str,
    },
}

impl fmt::Display for EllipticError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EllipticError::ParameterNotFinite { name, value } => {
                write!(
                    f,
                    "the elliptic parameter {name} = {value} is not a finite number"
                )
            }
            EllipticError::ParameterOutOfRange { name, value, range } => {
                write!(
                    f,
                    "the elliptic parameter {name} = {value} is outside the supported range {range}"
                )
            }
        }
    }
}

impl std::error::Error for EllipticError {}
