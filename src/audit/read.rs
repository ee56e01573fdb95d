//! Reading an entry's printed form into a value: equations, a fitted pattern, conditions,
//! a frame or a closed-form profile, parsed at their ledger line and column.

use super::ledger::{Entry, ErrorKind};
use super::step::{First, Law, Step};
use super::value::*;
use crate::algebra::AlgebraError;
use crate::algebra::parser::Pos;
use crate::algebra::parser::{ParseError, ParseErrorKind};
use crate::algebra::{Context, Expr, Sym};
use crate::rod::closed_form::ClosedForm;
use crate::rod::first_principles::{self, Frame, Vec3};
use std::fmt;

// ---------------------------------------------------------------- reading printed forms

/// Why a printed form cannot be read: a size limit of the language, or its syntax.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadError {
    /// A size limit (tokens, nesting, digits, degree, terms) was hit.
    pub limit: bool,
    /// What is wrong, with the line and column.
    pub message: String,
}

impl ReadError {
    /// The ledger error kind it becomes.
    pub fn kind(&self) -> ErrorKind {
        if self.limit {
            ErrorKind::Limit
        } else {
            ErrorKind::Syntax
        }
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<String> for ReadError {
    fn from(message: String) -> Self {
        ReadError {
            limit: false,
            message,
        }
    }
}

impl From<&str> for ReadError {
    fn from(message: &str) -> Self {
        message.to_string().into()
    }
}

impl From<AlgebraError> for ReadError {
    fn from(e: AlgebraError) -> Self {
        let limit = matches!(
            e,
            AlgebraError::Parse(ParseError {
                kind: ParseErrorKind::TooLarge { .. },
                ..
            })
        );
        ReadError {
            limit,
            message: e.to_string(),
        }
    }
}

impl From<ReadError> for String {
    fn from(e: ReadError) -> Self {
        e.message
    }
}

pub(crate) fn parse_eqs(
    src: &str,
    line: usize,
    col0: usize,
    ctx: &Context,
) -> Result<Vec<Expr>, ReadError> {
    let mut out = Vec::new();
    let mut col = col0;
    for part in src.split(';') {
        let (_, eqs) = crate::algebra::parse_equations(part, Pos { line, col }, ctx)?;
        out.extend(eqs);
        col += part.chars().count() + 1;
    }
    Ok(out)
}

/// Read `;`-separated printed equations (for a correction, checked at load).
pub fn parse_printed_equations(
    src: &str,
    line: usize,
    col: usize,
    ctx: &Context,
) -> Result<Vec<Expr>, ReadError> {
    parse_eqs(src, line, col, ctx)
}

/// The printed form of an entry as a value.
pub fn read_printed(
    entry: &Entry,
    steps: &[(Option<usize>, Step)],
    ctx: &Context,
    angle: Sym,
) -> Result<Value, ReadError> {
    let op = steps.first().map(|s| &s.1.first);
    if let Some(claim) = &entry.claim {
        return Ok(Value::Claim {
            truth: true,
            detail: claim.clone(),
        });
    }
    let (src, line) = entry.printed.clone().ok_or("no printed form")?;
    if matches!(op, Some(First::Inequality(_))) {
        return Ok(Value::Claim {
            truth: true,
            detail: src,
        });
    }
    if matches!(op, Some(First::Solves(_))) {
        let (profile, cond) = match src.split_once(';') {
            Some((p, c)) => (p, Some(c)),
            None => (src.as_str(), None),
        };
        let col = entry.printed_column;
        let cf = ClosedForm::parse(profile, Pos { line, col }, ctx, angle)?;
        let cond = match cond {
            Some(c) => Some(parse_eqs(c, line, col + profile.chars().count() + 1, ctx)?.remove(0)),
            None => None,
        };
        return Ok(Value::Profile(cf, cond));
    }
    let eqs = parse_eqs(&src, line, entry.printed_column, ctx)?;
    if matches!(op, Some(First::Model(Law::Frame))) {
        return Ok(frame_from_eqs(&eqs, ctx).map(|f| Value::Frame(Box::new(f)))?);
    }
    if let Some(unknowns) = steps.iter().find_map(|s| s.1.fitted()) {
        return Ok(Value::Pattern(eqs, unknowns.to_vec()));
    }
    match op {
        Some(First::Vanish { unknowns, .. }) | Some(First::Eliminate { keep: unknowns, .. }) => {
            return Ok(Value::Conditions(eqs, unknowns.clone()));
        }
        _ => {}
    }
    Ok(Value::Eqs(eqs))
}

pub(crate) fn frame_from_eqs(eqs: &[Expr], ctx: &Context) -> Result<Frame, String> {
    let mut d: Vec<Vec3> = Vec::new();
    for (i, e) in eqs.iter().enumerate() {
        let di = Sym::new(&format!("d{}", i + 1));
        let c = e.coefficients_in(di);
        if c.len() != 2 {
            return Err(format!("equation {} must give d{} linearly", i + 1, i + 1));
        }
        let inv = ctx
            .invert(&c[1])
            .ok_or("the coefficient of the frame vector must be invertible")?;
        let value = ctx.reduce(&c[0].mul(&inv).neg());
        let comps = first_principles::names::FRENET.map(|n| {
            let cc = value.coefficients_in(Sym::new(n));
            cc.get(1).cloned().unwrap_or_else(Expr::zero)
        });
        d.push(Vec3(comps));
    }
    let d: [Vec3; 3] = d
        .try_into()
        .map_err(|_| "a frame has three vectors".to_string())?;
    Ok(Frame { d })
}
