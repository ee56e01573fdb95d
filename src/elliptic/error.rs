//! The error type of the elliptic module.

use std::fmt;

/// What was wrong with a value handed to a checked elliptic constructor or to the batch CLI.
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
    /// A CSV input row could not be read.
    MalformedRow {
        /// 1-based row number in the input (the header is row 1).
        row: usize,
        /// Column name, or the column number if the header itself is wrong.
        column: String,
        /// What was wrong.
        reason: String,
    },
    /// Reading input or writing output failed.
    Io(String),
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
            EllipticError::MalformedRow {
                row,
                column,
                reason,
            } => {
                write!(f, "input row {row}, column {column}: {reason}")
            }
            EllipticError::Io(e) => write!(f, "input/output error: {e}"),
        }
    }
}

impl std::error::Error for EllipticError {}
