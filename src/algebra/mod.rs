//! Exact expressions: polynomials over ℚ in named symbols, trigonometric forms in φ, d/ds,
//! side relations, resultants, parsing and printing.

pub mod context;
pub mod equivalence;
pub mod error;
pub mod expr;
pub mod parser;
pub mod poly;
pub mod print;
pub mod resultant;
pub mod symbol;
pub mod trig;

pub use context::{Context, Kind};
pub use equivalence::{equivalent, proportionality};
pub use error::AlgebraError;
pub use expr::{Expr, Factor, NonZero};
pub use parser::{Node, ParseError, ParseErrorKind, Pos, parse, parse_equations};
pub use poly::{Poly, Q, q};
pub use resultant::resultant;
pub use symbol::Sym;
