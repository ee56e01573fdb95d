//! The algebra's error type: which value was wrong, why, and what is allowed.

use std::fmt;

/// Errors of the exact algebra.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum AlgebraError {
    /// A division by something that is not a product of declared-nonzero quantities.
    NotInvertible {
        /// The divisor, printed.
        divisor: String,
    },
    /// A symbol that no declaration introduces.
    UnknownSymbol {
        /// The symbol's name.
        name: String,
    },
    /// d/ds of a symbol whose dependence on s is unknown.
    NoDerivative {
        /// The symbol's name.
        name: String,
    },
    /// A rewrite that needs a particular shape the expression does not have.
    WrongShape {
        /// What was being done.
        operation: String,
        /// What the expression would have to be.
        needed: String,
    },
    /// A parse error in a transcription.
    Parse(super::parser::ParseError),
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::NotInvertible { divisor } => write!(
                f,
                "cannot divide by {divisor}: only products of quantities declared nonzero may be divided by"
            ),
            AlgebraError::UnknownSymbol { name } => write!(
                f,
                "unknown symbol `{name}`: declare it as a constant, a function of s or an angle first"
            ),
            AlgebraError::NoDerivative { name } => write!(
                f,
                "no derivative known for `{name}`: it is neither a constant nor a declared function of s"
            ),
            AlgebraError::WrongShape { operation, needed } => {
                write!(f, "cannot {operation}: the expression must be {needed}")
            }
            AlgebraError::Parse(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for AlgebraError {}

impl From<super::parser::ParseError> for AlgebraError {
    fn from(e: super::parser::ParseError) -> Self {
        AlgebraError::Parse(e)
    }
}
