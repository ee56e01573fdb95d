//! The values a ledger step computes and reads (equations, patterns, conditions, frames,
//! profiles, first integrals, claims), the view of them a step is given, and the two ways
//! a step can fail: a computed finding or an engine limitation.

use crate::algebra::{Context, Expr, Sym};
use crate::rod::closed_form::ClosedForm;
use crate::rod::first_principles::Frame;
use std::collections::BTreeMap;

/// The outcome of comparing a printed form with a derived one.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Whether they agree (up to a nonzero factor).
    pub agrees: bool,
    /// printed = factor · derived, where they agree and a factor is meaningful.
    pub factor: Option<String>,
    /// printed − derived (normalised to the printed form's leading coefficient), exact.
    pub difference: Option<Expr>,
    /// A one-line account.
    pub note: String,
    /// The paper's step is impossible on these predecessors (a computed finding, the
    /// verdict `fails` with its reason in the note).
    pub impossible: bool,
}

/// Why a step could not be carried out.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Computed: the paper's step is impossible on these predecessors (no s0 makes the
    /// printed kink solve the equation; the true chain gives two equations where the paper
    /// has one). The entry's verdict is `fails`, with this reason.
    Finding(String),
    /// The engine cannot express or carry out the operation (a ledger error, never a
    /// verdict).
    Limitation(String),
}

impl From<String> for StepError {
    fn from(m: String) -> StepError {
        StepError::Limitation(m)
    }
}

impl From<&str> for StepError {
    fn from(m: &str) -> StepError {
        StepError::Limitation(m.to_string())
    }
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::Finding(m) | StepError::Limitation(m) => f.write_str(m),
        }
    }
}

pub(crate) fn lim<T>(m: impl Into<String>) -> Result<T, StepError> {
    Err(StepError::Limitation(m.into()))
}

pub(crate) fn finding<T>(m: impl Into<String>) -> Result<T, StepError> {
    Err(StepError::Finding(m.into()))
}

/// Which predecessors a step is run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The paper's printed predecessors.
    Local,
    /// The true predecessors.
    Global,
}

/// What an entry holds.
#[derive(Clone, Debug)]
pub enum Value {
    /// Equations `e = 0`.
    Eqs(Vec<Expr>),
    /// A printed form with unknown coefficients to be fitted (the paper's A, B, C), and
    /// the unknowns as the step names them (`then fit A B C`).
    Pattern(Vec<Expr>, Vec<Sym>),
    /// Conditions on unknowns.
    Conditions(Vec<Expr>, Vec<Sym>),
    /// A material frame.
    Frame(Box<Frame>),
    /// A closed-form profile, with an optional condition on its constants (s0² = …).
    Profile(ClosedForm, Option<Expr>),
    /// A first integral of `source`: `integral = constant`.
    FirstIntegral {
        /// The conserved quantity.
        integral: Expr,
        /// The equation it integrates.
        source: Expr,
    },
    /// A claim and whether the model bears it out.
    Claim {
        /// Whether it is true.
        truth: bool,
        /// Why.
        detail: String,
    },
}

pub(crate) fn sym(n: &str) -> Expr {
    Expr::symbol(Sym::new(n))
}

/// The predecessor values a step reads: a map shared by every entry, seen through an
/// optional replacement of one label (a typo's corrected form) and an optional re-reading
/// of every profile (a convention), so that trying an alternative costs nothing per entry.
#[derive(Clone, Copy)]
pub struct Values<'a> {
    /// The values, by label.
    pub base: &'a BTreeMap<String, Value>,
    /// One label read with another value.
    pub overlay: Option<(&'a str, &'a Value)>,
    /// Applied to every profile that is looked up.
    pub reread: Option<&'a dyn Fn(&Value) -> Value>,
}

impl<'a> Values<'a> {
    /// The plain view of a map.
    pub fn of(base: &'a BTreeMap<String, Value>) -> Values<'a> {
        Values {
            base,
            overlay: None,
            reread: None,
        }
    }

    /// The value of a label, if it has one.
    pub fn get(&self, label: &str) -> Option<Value> {
        let v = match self.overlay {
            Some((l, v)) if l == label => Some(v),
            _ => self.base.get(label),
        }?;
        Some(match (self.reread, v) {
            (Some(f), Value::Profile(..)) => f(v),
            _ => v.clone(),
        })
    }
}

/// A name a step introduces (a result, a scale, a length): it must be declared.
pub(crate) fn declared(name: &str, ctx: &Context) -> Result<Sym, String> {
    let s = Sym::new(name);
    match ctx.kind(s) {
        Some(_) => Ok(s),
        None => Err(format!(
            "`{name}` is not a declared symbol: declare it (e.g. `declare constant {name} 0`)"
        )),
    }
}

/// What evaluating a step gives: the derived value, and substitutions through which the
/// printed form must be read before comparing (the twist components for f1s…f3).
pub struct Derived {
    /// The derived value.
    pub value: Value,
    /// `(symbol, value)` pairs applied to the printed equations (with jets).
    pub reading: Vec<(Sym, Expr)>,
}

/// What a step reads besides its entry: the predecessor values (true or printed, by the
/// mode), the printed values (for `same as printed`), the ledger's substitution sets, the
/// context and the twist angle.
#[derive(Clone, Copy)]
pub struct Inputs<'a> {
    /// The predecessors' values the step runs on.
    pub values: Values<'a>,
    /// Every entry's printed value.
    pub printed: &'a BTreeMap<String, Value>,
    /// The ledger's `define` lines, read: name → substitutions.
    pub defs: &'a BTreeMap<String, Vec<super::step::Subst>>,
    /// The symbols and relations.
    pub ctx: &'a Context,
    /// The twist angle φ.
    pub angle: Sym,
}

/// The words of an operation.
pub(crate) fn words(op: &str) -> Vec<&str> {
    op.split_whitespace().collect()
}

/// The most terms an intermediate result of a step may have.
pub const MAX_STEP_TERMS: usize = 20_000;
/// The largest total degree an intermediate result of a step may have.
pub const MAX_STEP_DEGREE: u32 = 256;

pub(crate) fn plain(value: Value) -> Result<Derived, StepError> {
    Ok(Derived {
        value,
        reading: vec![],
    })
}
