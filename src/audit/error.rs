//! The ledger's errors: what kind of fault, where (line, column, entry) and why.

use std::fmt;

/// What kind of fault a [`LedgerError`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file is not UTF-8.
    Encoding,
    /// A line or a printed form is not ledger syntax.
    Syntax,
    /// A size limit of the language (tokens, nesting, digits, degree, terms) was hit.
    Limit,
    /// A declaration, definition, convention or `question:` that cannot be accepted.
    Declaration,
    /// A step that is not an operation of the grammar, or whose label, symbol or slot is
    /// wrong.
    Step,
    /// Entries that refer to themselves or to each other in a circle.
    Cycle,
    /// A step the engine cannot carry out (an error, never a verdict).
    CannotRun,
}

/// A ledger that cannot be read or audited: which entry, which line, what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct LedgerError {
    /// What kind of fault.
    pub kind: ErrorKind,
    /// The line (1-based; 0 when not tied to a line).
    pub line: usize,
    /// The column in that line (1-based; 0 when not known).
    pub column: usize,
    /// The entry, if any.
    pub entry: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for LedgerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = match (self.line, self.column) {
            (0, _) => String::new(),
            (l, 0) => format!(" line {l}"),
            (l, c) => format!(" line {l}, column {c}"),
        };
        match &self.entry {
            Some(e) if at.is_empty() => write!(f, "ledger entry {e}: {}", self.message),
            Some(e) => write!(f, "ledger{at}, entry {e}: {}", self.message),
            None => write!(f, "ledger{at}: {}", self.message),
        }
    }
}

impl std::error::Error for LedgerError {}
