//! The step language: what each operation of a ledger step does, on printed or true
//! predecessor values, and how a printed form is compared with a derived one.
//!
//! A step is a pipeline `op then op then …`, optionally prefixed `on NAME:` to apply a
//! named substitution set (e.g. constant curvature and torsion) to every input and to the
//! result. The first op takes labels; later ops transform the current equations.
//!
//! The grammar of the operations (one table, which the syntax check, the documentation
//! `docs/STEP_LANGUAGE.md` and the error messages read) is in `grammar.rs`.

use super::engine::Comparison;
use super::ledger::{Convention, Entry};
use crate::algebra::parser::{Pos, parse_equation};
use crate::algebra::{Context, Expr, Kind, Poly, Q, Sym, equivalence, print, q, trig};
use crate::rod::closed_form::{ClosedForm, Family};
use crate::rod::first_principles::{self, Frame, Vec3};
use num_traits::{One, Signed, Zero};
use std::collections::BTreeMap;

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

fn lim<T>(m: impl Into<String>) -> Result<T, StepError> {
    Err(StepError::Limitation(m.into()))
}

fn finding<T>(m: impl Into<String>) -> Result<T, StepError> {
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

fn sym(n: &str) -> Expr {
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
fn declared(name: &str, ctx: &Context) -> Result<Sym, String> {
    let s = Sym::new(name);
    match ctx.kind(s) {
        Some(_) => Ok(s),
        None => Err(format!(
            "`{name}` is not a declared symbol: declare it (e.g. `declare constant {name} 0`)"
        )),
    }
}

// ---------------------------------------------------------------- reading printed forms

fn first_op(entry: &Entry) -> String {
    entry
        .steps
        .first()
        .map(|s| strip_on(&s.1).1.trim().to_string())
        .unwrap_or_default()
}

fn strip_on(step: &str) -> (Option<String>, &str) {
    if let Some(rest) = step.strip_prefix("on ")
        && let Some((name, body)) = rest.split_once(':')
    {
        return (Some(name.trim().to_string()), body.trim());
    }
    (None, step.trim())
}

fn parse_eqs(src: &str, line: usize, col0: usize, ctx: &Context) -> Result<Vec<Expr>, String> {
    let mut out = Vec::new();
    let mut col = col0;
    for part in src.split(';') {
        let (_, eqs) = crate::algebra::parse_equations(part, Pos { line, col }, ctx)
            .map_err(|e| e.to_string())?;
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
) -> Result<Vec<Expr>, String> {
    parse_eqs(src, line, col, ctx)
}

/// The printed form of an entry as a value.
pub fn read_printed(entry: &Entry, ctx: &Context, angle: Sym) -> Result<Value, String> {
    let op = first_op(entry);
    if let Some(claim) = &entry.claim {
        return Ok(Value::Claim {
            truth: true,
            detail: claim.clone(),
        });
    }
    let (src, line) = entry.printed.clone().ok_or("no printed form")?;
    if op.starts_with("inequality") {
        return Ok(Value::Claim {
            truth: true,
            detail: src,
        });
    }
    if op.starts_with("solves ") {
        let (profile, cond) = match src.split_once(';') {
            Some((p, c)) => (p, Some(c)),
            None => (src.as_str(), None),
        };
        let col = entry.printed_column;
        let cf =
            ClosedForm::parse(profile, Pos { line, col }, ctx, angle).map_err(|e| e.to_string())?;
        let cond = match cond {
            Some(c) => Some(parse_eqs(c, line, col + profile.chars().count() + 1, ctx)?.remove(0)),
            None => None,
        };
        return Ok(Value::Profile(cf, cond));
    }
    let eqs = parse_eqs(&src, line, entry.printed_column, ctx)?;
    if op == "model frame" {
        return frame_from_eqs(&eqs, ctx).map(|f| Value::Frame(Box::new(f)));
    }
    if let Some(step) = entry.steps.iter().find(|s| s.1.contains(" then fit ")) {
        let names = step.1.split(" then fit ").nth(1).unwrap_or("");
        let unknowns: Vec<Sym> = names
            .split(" then ")
            .next()
            .unwrap_or("")
            .split_whitespace()
            .map(Sym::new)
            .collect();
        if unknowns.is_empty() {
            return Err("`then fit` names the unknown coefficients, as in `then fit A B C`".into());
        }
        return Ok(Value::Pattern(eqs, unknowns));
    }
    if op.starts_with("vanish ") || op.starts_with("eliminate ") {
        let unknowns = op
            .split(" for ")
            .nth(1)
            .unwrap_or("")
            .split_whitespace()
            .map(Sym::new)
            .collect();
        return Ok(Value::Conditions(eqs, unknowns));
    }
    Ok(Value::Eqs(eqs))
}

fn frame_from_eqs(eqs: &[Expr], ctx: &Context) -> Result<Frame, String> {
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

// ---------------------------------------------------------------- evaluation

struct Env<'a> {
    ctx: &'a Context,
    angle: Sym,
    values: Values<'a>,
    printed: &'a BTreeMap<String, Value>,
    defs: &'a [(String, String, usize)],
    on: Option<String>,
}

impl Env<'_> {
    fn value(&self, label: &str) -> Result<Value, String> {
        let (l, k) = match label.split_once('#') {
            Some((l, k)) => (
                l,
                Some(
                    k.parse::<usize>()
                        .ok()
                        .filter(|k| *k >= 1)
                        .ok_or_else(|| format!("`{label}`: equations are numbered from 1"))?,
                ),
            ),
            None => (label, None),
        };
        let v = self
            .values
            .get(l)
            .ok_or_else(|| format!("no value for {l}"))?;
        let v = match k {
            None => v,
            Some(k) => {
                let eqs = eqs_of(&v)?;
                Value::Eqs(vec![
                    eqs.get(k - 1)
                        .cloned()
                        .ok_or_else(|| format!("{l} has no equation {k}"))?,
                ])
            }
        };
        Ok(match (&self.on, v) {
            (Some(_), Value::Eqs(e)) => Value::Eqs(
                e.iter()
                    .map(|x| self.apply_on(x))
                    .collect::<Result<_, _>>()?,
            ),
            (_, v) => v,
        })
    }

    /// The one equation of a label's value. Where the label is printed as one equation
    /// but its value has several (the true chain gave more conditions than the paper
    /// wrote), the step is impossible: a finding, not an engine limitation.
    fn one_equation(&self, label: &str) -> Result<Expr, StepError> {
        let eqs = eqs_of(&self.value(label)?)?;
        if let [e] = eqs.as_slice() {
            return Ok(e.clone());
        }
        let printed_one = self
            .printed
            .get(label.split('#').next().unwrap_or(label))
            .and_then(|v| eqs_of(v).ok())
            .is_some_and(|p| p.len() == 1);
        if printed_one {
            finding(format!(
                "{label} is printed as one equation, but the step's input is {} equations, so there is no single equation to take it on",
                eqs.len()
            ))
        } else {
            lim(format!(
                "{label} holds {} equations; this operation takes one (name it as {label}#1, {label}#2, …)",
                eqs.len()
            ))
        }
    }

    fn apply_on_value(&self, v: Value) -> Result<Value, String> {
        match (&self.on, v) {
            (Some(_), Value::Eqs(e)) => Ok(Value::Eqs(
                e.iter()
                    .map(|x| self.apply_on(x))
                    .collect::<Result<_, _>>()?,
            )),
            (_, v) => Ok(v),
        }
    }

    fn apply_on(&self, e: &Expr) -> Result<Expr, String> {
        let Some(name) = &self.on else {
            return Ok(e.clone());
        };
        let body = self
            .defs
            .iter()
            .find(|d| &d.0 == name)
            .map(|d| d.1.clone())
            .ok_or_else(|| format!("no definition `{name}`"))?;
        let inner = Env { on: None, ..*self };
        inner.substitute_all(e, &body)
    }

    fn substitute_all(&self, e: &Expr, spec: &str) -> Result<Expr, String> {
        let mut cur = e.clone();
        for item in split_top(spec, ',') {
            cur = self.substitute_one(&cur, item.trim())?;
        }
        Ok(self.ctx.reduce(&cur))
    }

    fn substitute_one(&self, e: &Expr, item: &str) -> Result<Expr, String> {
        if let Some((lhs, label)) = item.split_once(" from ") {
            let (name, power) = match lhs.trim().split_once('^') {
                Some((n, p)) => (
                    n.trim(),
                    p.trim()
                        .parse::<u32>()
                        .map_err(|_| format!("`{lhs}`: the power is a whole number"))?,
                ),
                None => (lhs.trim(), 1),
            };
            let x = Sym::new(name);
            let eqs = eqs_of(&self.value(label.trim())?)?;
            let value = solve_from(&eqs, x, power, self.ctx).ok_or_else(|| {
                format!(
                    "{label} gives no equation linear in {name}{} with an invertible coefficient",
                    if power > 1 {
                        format!("^{power}")
                    } else {
                        String::new()
                    }
                )
            })?;
            if power == 1 {
                substitute_with_jets(e, x, &value, self.ctx)
            } else {
                Ok(self.ctx.reduce(&e.substitute_power(x, power, &value)))
            }
        } else if let Some((lhs, rhs)) = item.split_once('=') {
            let x = Sym::new(lhs.trim());
            let value = crate::algebra::parse(rhs.trim(), self.ctx).map_err(|e| e.to_string())?;
            substitute_with_jets(e, x, &value, self.ctx)
        } else {
            Err(format!(
                "a substitution reads `X from LABEL`, `X^2 from LABEL` or `X = value`, not `{item}`"
            ))
        }
    }
}

fn split_top(s: &str, sep: char) -> Vec<&str> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            c if c == sep && depth == 0 => {
                out.push(&s[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out.into_iter().filter(|p| !p.trim().is_empty()).collect()
}

fn eqs_of(v: &Value) -> Result<Vec<Expr>, String> {
    match v {
        Value::Eqs(e) | Value::Pattern(e, _) | Value::Conditions(e, _) => Ok(e.clone()),
        Value::FirstIntegral { integral, .. } => Ok(vec![integral.clone()]),
        _ => Err("this entry holds no equations".into()),
    }
}

/// Solve one of `eqs` for `x^power` (x occurring only in powers that are multiples of it).
pub(crate) fn solve_from(eqs: &[Expr], x: Sym, power: u32, ctx: &Context) -> Option<Expr> {
    for e in eqs {
        let c = e.coefficients_in(x);
        if c.len() != power as usize + 1 {
            continue;
        }
        if c.iter()
            .enumerate()
            .any(|(k, ck)| k != 0 && k != power as usize && !ck.is_zero())
        {
            continue;
        }
        if e.denominator().keys().any(|f| f.poly().contains(x)) {
            continue;
        }
        if let Some(inv) = ctx.invert(&c[power as usize]) {
            return Some(ctx.reduce(&c[0].mul(&inv).neg()));
        }
    }
    None
}

/// Replace `x` and its jets x_s, x_ss, … by `value` and its derivatives.
pub(crate) fn substitute_with_jets(
    e: &Expr,
    x: Sym,
    value: &Expr,
    ctx: &Context,
) -> Result<Expr, String> {
    let mut max_order = 0;
    for s in e.symbols() {
        if let Some(Kind::Jet { base, order }) = ctx.kind(s)
            && base == x
        {
            max_order = max_order.max(order);
        }
    }
    let mut values = vec![value.clone()];
    for _ in 0..max_order {
        let d = ctx
            .d_ds(values.last().expect("nonempty"))
            .map_err(|e| e.to_string())?;
        values.push(d);
    }
    let mut out = e.clone();
    for (k, v) in values.iter().enumerate().rev() {
        let target = if k == 0 { x } else { ctx.jet(x, k as u32) };
        out = out
            .substitute(target, v, &ctx.nonzero)
            .map_err(|e| format!("division by {}", print::poly_plain(&e.0)))?;
    }
    Ok(ctx.reduce(&out))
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
    /// The ledger's `define` lines: (name, substitutions, line).
    pub defs: &'a [(String, String, usize)],
    /// The symbols and relations.
    pub ctx: &'a Context,
    /// The twist angle φ.
    pub angle: Sym,
}

/// Evaluate an entry's steps on the given predecessor values.
pub fn evaluate(
    entry: &Entry,
    printed: &Value,
    mode: Mode,
    inputs: &Inputs,
) -> Result<Derived, StepError> {
    let per_eq = entry.steps.iter().any(|s| s.0.is_some());
    if !per_eq {
        return run_step(&entry.steps[0].1, entry, printed, mode, inputs);
    }
    let mut out = Vec::new();
    let mut reading = Vec::new();
    let mut steps: Vec<&(Option<usize>, String, usize)> = entry.steps.iter().collect();
    steps.sort_by_key(|s| s.0.unwrap_or(0));
    for s in steps {
        let d = run_step(&s.1, entry, printed, mode, inputs)?;
        out.extend(eqs_of(&d.value)?);
        reading.extend(d.reading);
    }
    Ok(Derived {
        value: Value::Eqs(out),
        reading,
    })
}

fn run_step(
    step: &str,
    entry: &Entry,
    printed: &Value,
    mode: Mode,
    inputs: &Inputs,
) -> Result<Derived, StepError> {
    let (on, body) = strip_on(step);
    let env = Env {
        ctx: inputs.ctx,
        angle: inputs.angle,
        values: inputs.values,
        printed: inputs.printed,
        defs: inputs.defs,
        on,
    };
    // `not CLAIM`: the claim negated
    let (negated, body) = match body.strip_prefix("not ") {
        Some(rest) => (true, rest.trim_start()),
        None => (false, body),
    };
    let ops: Vec<&str> = body.split(" then ").map(str::trim).collect();
    let mut d = first(ops[0], entry, printed, mode, &env)?;
    if negated {
        let Value::Claim { truth, detail } = d.value else {
            return lim(
                "`not` negates a claim (compatible, positive-root, positive-definite, inequality)",
            );
        };
        d.value = Value::Claim {
            truth: !truth,
            detail: format!(
                "the negated claim is {}: {detail}",
                if truth { "false" } else { "true" }
            ),
        };
    }
    check_size(&d.value, ops[0])?;
    for op in &ops[1..] {
        // `on NAME:` holds for the whole step: between operations too
        d.value = env.apply_on_value(d.value)?;
        d.value = then(op, d.value, &env)?;
        check_size(&d.value, op)?;
    }
    d.value = env.apply_on_value(d.value)?;
    Ok(d)
}

/// The most terms an intermediate result of a step may have.
pub const MAX_STEP_TERMS: usize = 20_000;
/// The largest total degree an intermediate result of a step may have.
pub const MAX_STEP_DEGREE: u32 = 256;

/// Refuse a result past the size limits, naming the operation, so that a chain of
/// squarings or substitutions cannot run away with time or memory.
fn check_size(v: &Value, op: &str) -> Result<(), StepError> {
    let Ok(eqs) = eqs_of(v) else {
        return Ok(());
    };
    for e in &eqs {
        let n = e.numerator();
        if n.len() > MAX_STEP_TERMS || n.total_degree() > MAX_STEP_DEGREE {
            return lim(format!(
                "`{op}` gives an equation of {} terms and total degree {}, past the limits of {MAX_STEP_TERMS} terms and degree {MAX_STEP_DEGREE}",
                n.len(),
                n.total_degree()
            ));
        }
    }
    Ok(())
}

/// Check a convention's action: `halve-profile` or `substitute X = EXPR`.
pub fn check_convention_action(action: &str, ctx: &Context) -> Result<(), String> {
    let w = words(action);
    match w.as_slice() {
        ["halve-profile"] => Ok(()),
        ["substitute", ..] => {
            let spec = action.trim_start_matches("substitute").trim();
            let (lhs, rhs) = spec
                .split_once('=')
                .ok_or("a substitution convention reads `substitute X = value`")?;
            if !ctx.is_known(Sym::new(lhs.trim())) {
                return Err(format!("`{}` is not a declared symbol", lhs.trim()));
            }
            crate::algebra::parse(rhs.trim(), ctx).map_err(|e| e.to_string())?;
            Ok(())
        }
        _ => Err(format!(
            "unknown action `{action}`: a convention's action is `halve-profile` (the printed profile is twice the angle) or `substitute X = value`"
        )),
    }
}

fn plain(value: Value) -> Result<Derived, StepError> {
    Ok(Derived {
        value,
        reading: vec![],
    })
}

fn words(op: &str) -> Vec<&str> {
    op.split_whitespace().collect()
}

/// The density an equation defines and its value: the one declared function symbol (kind
/// `Function`, such as the energy density h) that the equations solve for linearly.
fn density_of(eqs: &[Expr], label: &str, ctx: &Context) -> Result<(Sym, Expr), String> {
    let mut found: Vec<(Sym, Expr)> = Vec::new();
    for e in eqs {
        for x in e.symbols() {
            if !matches!(ctx.kind(x), Some(Kind::Function)) || found.iter().any(|(y, _)| *y == x) {
                continue;
            }
            if let Some(v) = solve_from(eqs, x, 1, ctx) {
                found.push((x, v));
            }
        }
    }
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(format!(
            "{label} defines no density: it must solve for one declared function symbol (such as h = …)"
        )),
        _ => Err(format!(
            "{label} defines more than one function symbol ({}): a density equation names one",
            found
                .iter()
                .map(|(x, _)| x.name())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

fn first(
    op: &str,
    entry: &Entry,
    printed: &Value,
    mode: Mode,
    env: &Env,
) -> Result<Derived, StepError> {
    let ctx = env.ctx;
    let w = words(op);
    match w.as_slice() {
        // an axiom of the ledger: the printed form is taken as true
        ["given"] => plain(printed.clone()),
        ["euler-lagrange", "of", label] => {
            let eqs = eqs_of(&env.value(label)?)?;
            let (_, h) = density_of(&eqs, label, ctx)?;
            plain(Value::Eqs(vec![euler_lagrange(&h, env.angle, ctx)?]))
        }
        ["model", "frenet"] => plain(Value::Eqs(first_principles::laws::frenet(ctx))),
        ["model", "torque"] => plain(Value::Eqs(vec![first_principles::laws::torque(ctx)])),
        ["model", "balance"] => plain(Value::Eqs(first_principles::laws::balance_laws(ctx))),
        ["model", "energy"] => {
            plain(Value::Eqs(vec![ctx.reduce(
                &sym("H_s").sub(&first_principles::laws::energy_density(ctx)),
            )]))
        }
        ["model", "frame"] => {
            let Value::Frame(f) = printed else {
                return lim("not a frame");
            };
            let facts = f.facts(ctx).map_err(|e| e.to_string())?;
            let good = |facts: &first_principles::FrameFacts| {
                facts.orthonormal && facts.darboux_ok && facts.orientation == Expr::int(1)
            };
            if mode == Mode::Local || good(&facts) {
                return plain(Value::Frame(f.clone()));
            }
            // the model needs a right-handed orthonormal frame: use the ledger's proposed
            // correction if it is one
            let Some((src, line)) = &entry.correction else {
                return finding(format!(
                    "the printed frame is not right-handed and orthonormal ((d1 × d2)·d3 = {})",
                    print::plain(&facts.orientation)
                ));
            };
            let fixed = frame_from_eqs(&parse_eqs(src, *line, entry.correction_column, ctx)?, ctx)?;
            let ff = fixed.facts(ctx).map_err(|e| e.to_string())?;
            if !good(&ff) {
                return lim(
                    "neither the printed frame nor the proposed correction is right-handed and orthonormal",
                );
            }
            plain(Value::Frame(Box::new(fixed)))
        }
        ["twist", "of", label] => {
            let Value::Frame(f) = env.value(label)? else {
                return lim(format!("{label} is not a frame"));
            };
            let facts = f.facts(ctx).map_err(|e| e.to_string())?;
            let eqs = (0..3)
                .map(|i| ctx.reduce(&sym(first_principles::names::K[i]).sub(&facts.components[i])))
                .collect();
            plain(Value::Eqs(eqs))
        }
        [
            "project",
            kind @ ("force" | "moment"),
            j,
            "on",
            frame,
            "reading",
            "from",
            twist,
        ] => {
            let j: usize = j
                .parse()
                .map_err(|_| "the component is 1, 2 or 3".to_string())?;
            if !(1..=3).contains(&j) {
                return lim("the component is 1, 2 or 3");
            }
            let Value::Frame(f) = env.value(frame)? else {
                return lim(format!("{frame} is not a frame"));
            };
            let bal = first_principles::balance(&f, ctx).map_err(|e| e.to_string())?;
            let e = if *kind == "force" {
                bal.force[j - 1].clone()
            } else {
                bal.moment[j - 1].clone()
            };
            let tw = eqs_of(&env.value(twist)?)?;
            let mut reading = Vec::new();
            for k in first_principles::names::K {
                let x = Sym::new(k);
                let v = solve_from(&tw, x, 1, ctx)
                    .ok_or_else(|| format!("{twist} does not give {k}"))?;
                reading.push((x, v));
            }
            Ok(Derived {
                value: Value::Eqs(vec![e]),
                reading,
            })
        }
        ["substitute", ..] => {
            let rest = op.trim_start_matches("substitute").trim();
            let (spec, label) = rest
                .rsplit_once(" into ")
                .ok_or("write `substitute … into LABEL`")?;
            let eqs = eqs_of(&env.value(label.trim())?)?;
            let out = eqs
                .iter()
                .map(|e| env.substitute_all(e, spec))
                .collect::<Result<_, _>>()?;
            plain(Value::Eqs(out))
        }
        ["combine", ..] => {
            let rest = op.trim_start_matches("combine").trim();
            let mut acc = Expr::zero();
            for part in split_top(rest, ',') {
                let part = part.trim();
                let (coef, label) = part
                    .rsplit_once(' ')
                    .ok_or("write `combine COEF LABEL, COEF LABEL`")?;
                let c = crate::algebra::parse(coef.trim(), ctx).map_err(|e| e.to_string())?;
                let eq = env.one_equation(label.trim())?;
                acc = acc.add(&c.mul(&eq));
            }
            plain(Value::Eqs(vec![ctx.reduce(&acc)]))
        }
        ["same", "as", "printed", label] => plain(
            match env.printed.get(*label).cloned().ok_or("no such entry")? {
                Value::Pattern(e, _) => Value::Eqs(e),
                v => v,
            },
        ),
        ["same", "as", label] => plain(env.value(label)?),
        ["from", label] => plain(env.value(label)?),
        ["first-integral", "of", label] => {
            let src = &env.one_equation(label)?;
            let (h, s) = first_integral(src, env.angle, ctx)?;
            plain(Value::FirstIntegral {
                integral: h,
                source: s,
            })
        }
        [
            "coefficients",
            "of",
            label,
            "in",
            basis,
            "for",
            unknowns @ ..,
        ] if *basis == format!("cos(2*{})", env.angle.name()) => {
            let (pattern, all_unknowns) = match env.printed.get(*label) {
                Some(Value::Pattern(p, u)) => (p.clone(), u.clone()),
                _ => {
                    return lim(format!(
                        "{label} is not a printed pattern with unknown coefficients"
                    ));
                }
            };
            let v = eqs_of(&env.value(label)?)?;
            let fit = fit_pattern(&pattern, &v, &all_unknowns, env.angle, ctx)?;
            let eqs = unknowns
                .iter()
                .map(|u| {
                    let s = Sym::new(u);
                    let val = fit.get(&s).ok_or(format!("{u} is not fitted"))?;
                    Ok(ctx.reduce(&Expr::symbol(s).sub(val)))
                })
                .collect::<Result<_, String>>()?;
            plain(Value::Eqs(eqs))
        }
        ["vanish", label, "in", basis, "powers", rest @ ..]
            if *basis == format!("sin({})^2", env.angle.name()) =>
        {
            let split = rest
                .iter()
                .position(|w| *w == "for")
                .ok_or("write `… powers 1 0 2 for A B C`")?;
            let powers: Vec<usize> = rest[..split]
                .iter()
                .map(|p| {
                    p.parse()
                        .map_err(|_| "powers are whole numbers".to_string())
                })
                .collect::<Result<_, _>>()?;
            let unknowns: Vec<Sym> = rest[split + 1..].iter().map(|u| Sym::new(u)).collect();
            let e = &env.one_equation(label)?;
            let coeffs = trig::in_sin_squared(e, env.angle, ctx).map_err(|e| e.to_string())?;
            let mut conds: Vec<Expr> = powers
                .iter()
                .map(|&p| coeffs.get(p).cloned().unwrap_or_else(Expr::zero))
                .collect();
            for (p, c) in coeffs.iter().enumerate() {
                if !powers.contains(&p) && !c.is_zero() {
                    conds.push(c.clone());
                }
            }
            plain(Value::Conditions(conds, unknowns))
        }
        ["eliminate", x, "in", label, "for", unknowns @ ..] => {
            let conds = eqs_of(&env.value(label)?)?;
            let x = Sym::new(x);
            let pos = conds
                .iter()
                .position(|c| solve_from(std::slice::from_ref(c), x, 1, ctx).is_some())
                .ok_or(StepError::Finding(format!(
                    "no condition of {label} can be solved for {}",
                    x.name()
                )))?;
            let value = solve_from(std::slice::from_ref(&conds[pos]), x, 1, ctx).expect("checked");
            let out = conds
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != pos)
                .map(|(_, c)| {
                    c.substitute(x, &value, &ctx.nonzero)
                        .map(|e| ctx.reduce(&e))
                        .map_err(|_| "division".to_string())
                })
                .collect::<Result<_, _>>()?;
            plain(Value::Conditions(
                out,
                unknowns.iter().map(|u| Sym::new(u)).collect(),
            ))
        }
        ["solves", label] => {
            let Value::Profile(cf, _) = printed else {
                return lim("not a profile");
            };
            let e = &env.one_equation(label)?;
            let source = cf.clone();
            // the multiplier for which the closed form solves the equation (the printed
            // one first), and the condition it puts on free constants (s0)
            let mut tried = vec![source.multiplier];
            tried.extend(
                [1, 2, 4, -1, -2]
                    .iter()
                    .filter(|n| **n != source.multiplier),
            );
            for n in tried {
                let candidate = source.with_multiplier(n);
                let scale = free_scale(&candidate, e, ctx);
                if let Ok(cond) = solves(&candidate, e, scale, ctx, env.angle) {
                    return plain(Value::Profile(candidate, cond));
                }
            }
            finding(format!(
                "no integer multiple of this closed form solves {label}"
            ))
        }
        ["period", "of", label, "as", name] => {
            let Value::Profile(cf, _) = env.value(label)? else {
                return lim(format!("{label} is not a profile"));
            };
            let Family::ArccosSn { rate, .. } = &cf.family else {
                return lim("only the elliptic profile is periodic");
            };
            // φ = N(π/2 − am(r s)) advances by 2π when r s advances by 4K/N
            let inv_rate = ctx
                .invert(rate)
                .ok_or("the rate of the elliptic argument is not invertible")?;
            let d = ctx.reduce(&sym("K").scale(&q(4, cf.multiplier.abs())).mul(&inv_rate));
            let name = declared(name, ctx)?;
            plain(Value::Eqs(vec![ctx.reduce(&Expr::symbol(name).sub(&d))]))
        }
        ["constant", c, "of", label, "along", profile] => {
            let Value::Profile(cf, _) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let eqs = eqs_of(&env.value(label)?)?;
            let cs = Sym::new(c);
            let value =
                solve_from(&eqs, cs, 1, ctx).ok_or(format!("{label} cannot be solved for {c}"))?;
            let along = cf
                .substitute(&value, ctx, env.angle)
                .map_err(|e| e.to_string())?;
            let pctx = cf.context(ctx);
            let along = pctx.reduce(&along);
            if along
                .symbols()
                .iter()
                .any(|s| matches!(pctx.kind(*s), Some(Kind::Ruled)))
            {
                return finding(format!(
                    "{c} is not constant along {profile}: it varies as {}",
                    print::plain(&along)
                ));
            }
            plain(Value::Eqs(vec![ctx.reduce(&Expr::symbol(cs).sub(&along))]))
        }
        ["solve", square, "of", label, "along", profile] => {
            let Some(name) = square.strip_suffix("^2") else {
                return lim(format!(
                    "`solve {square}`: write the constant squared, as s0^2"
                ));
            };
            let Value::Profile(cf, cond) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let e = &env.one_equation(label)?;
            let scale = declared(name, ctx)?;
            match cond.or_else(|| solves(&cf, e, Some(scale), ctx, env.angle).ok().flatten()) {
                Some(c) => plain(Value::Eqs(vec![c])),
                None => finding(format!("no {name} makes {profile} solve {label}")),
            }
        }
        [
            "integrate",
            density,
            "over",
            "period",
            "of",
            profile,
            "as",
            result,
            "with",
            "half-length",
            l,
            "and",
            "twist-change",
            dphi,
        ] => {
            let Value::Profile(cf, _) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let eqs = eqs_of(&env.value(density)?)?;
            let (_, h) = density_of(&eqs, density, ctx)?;
            let names = [
                declared(result, ctx)?,
                declared(l, ctx)?,
                declared(dphi, ctx)?,
            ];
            let e = energy_over_period(&h, &cf, names[1], names[2], ctx, env.angle)?;
            plain(Value::Eqs(vec![
                ctx.reduce(&Expr::symbol(names[0]).sub(&e)),
            ]))
        }
        [
            "integrate",
            density,
            "over",
            length,
            "at",
            at_angle,
            "=",
            "0",
            "as",
            result,
        ] if *at_angle == env.angle.name() => {
            let Some(l) = length.strip_prefix('2') else {
                return lim(format!(
                    "`over {length}`: write the length as twice a declared constant, as 2l"
                ));
            };
            let eqs = eqs_of(&env.value(density)?)?;
            let (_, h) = density_of(&eqs, density, ctx)?;
            let (s, c) = ctx.sin_cos(env.angle).ok_or("no angle")?;
            let mut h0 = h.clone();
            for (x, v) in [(s, Expr::zero()), (c, Expr::int(1))] {
                h0 = h0
                    .substitute(x, &v, &ctx.nonzero)
                    .map_err(|_| "division".to_string())?;
            }
            for k in 1..4 {
                h0 = h0
                    .substitute(ctx.jet(env.angle, k), &Expr::zero(), &ctx.nonzero)
                    .map_err(|_| "division".to_string())?;
            }
            let two_l = Expr::symbol(declared(l, ctx)?).scale(&q(2, 1));
            plain(Value::Eqs(vec![ctx.reduce(
                &Expr::symbol(declared(result, ctx)?).sub(&h0.mul(&two_l)),
            )]))
        }
        [
            "positive-root",
            "of",
            label,
            "in",
            square,
            "for",
            "a<1",
            "b>0",
        ] => {
            let Some(name) = square.strip_suffix("^2") else {
                return lim(format!("`in {square}`: write the unknown squared, as k0^2"));
            };
            let e = &env.one_equation(label)?;
            plain(positive_root_claim(e, declared(name, ctx)?, ctx)?)
        }
        ["compatible", rest @ ..] => plain(super::compat::compatible_claim(
            rest,
            &env.values,
            ctx,
            env.angle,
        )?),
        [
            "positive-definite",
            c,
            "of",
            label,
            "in",
            x,
            y,
            "for",
            "a<1",
            "b>0",
        ] => {
            let eqs = eqs_of(&env.value(label)?)?;
            let cs = Sym::new(c);
            let value =
                solve_from(&eqs, cs, 1, ctx).ok_or(format!("{label} cannot be solved for {c}"))?;
            let vars = (declared(x, ctx)?, declared(y, ctx)?);
            plain(super::compat::positive_definite_claim(&value, vars, ctx)?)
        }
        ["inequality", ..] => plain(super::compat::inequality_claim(entry, ctx)?),
        _ => lim(format!("unknown operation `{op}`")),
    }
}

fn then(op: &str, v: Value, env: &Env) -> Result<Value, StepError> {
    let ctx = env.ctx;
    let w = words(op);
    let eqs = eqs_of(&v)?;
    match w.as_slice() {
        ["substitute", ..] => {
            let spec = op.trim_start_matches("substitute").trim();
            Ok(Value::Eqs(
                eqs.iter()
                    .map(|e| env.substitute_all(e, spec))
                    .collect::<Result<_, _>>()?,
            ))
        }
        ["divide", "by", d] => {
            let d = crate::algebra::parse(d, ctx).map_err(|e| e.to_string())?;
            Ok(Value::Eqs(
                eqs.iter()
                    .map(|e| {
                        ctx.divide_exact(e, &d).ok_or_else(|| {
                            StepError::Finding(format!(
                                "{} does not divide the equation",
                                print::plain(&d)
                            ))
                        })
                    })
                    .collect::<Result<_, _>>()?,
            ))
        }
        ["square", x] => {
            let x = Sym::new(x);
            let terms: usize = eqs.iter().map(|e| e.numerator().len()).sum();
            if terms.saturating_mul(terms) > 4 * MAX_STEP_TERMS {
                return lim(format!(
                    "squaring {terms} terms would pass the limit of {MAX_STEP_TERMS} terms"
                ));
            }
            Ok(Value::Eqs(
                eqs.iter()
                    .map(|e| {
                        let c = e.coefficients_in(x);
                        let (mut odd, mut even) = (Expr::zero(), Expr::zero());
                        for (k, ck) in c.iter().enumerate() {
                            let t = ck.mul(&Expr::symbol(x).pow(k as u32));
                            if k % 2 == 1 {
                                odd = odd.add(&t)
                            } else {
                                even = even.add(&t)
                            }
                        }
                        ctx.reduce(&odd.pow(2).sub(&even.pow(2)))
                    })
                    .collect(),
            ))
        }
        ["solve", "for", x] => {
            let x = Sym::new(x);
            let value =
                solve_from(&eqs, x, 1, ctx).ok_or(StepError::Finding(format!(
                    "the equation cannot be solved for {}: it is not linear in it with an invertible coefficient",
                    x.name()
                )))?;
            Ok(Value::Eqs(vec![ctx.reduce(&Expr::symbol(x).sub(&value))]))
        }
        ["fit", ..] => Ok(Value::Eqs(eqs)),
        ["eliminate", x2, "with", label] => {
            let (name, power) = x2
                .split_once('^')
                .ok_or("write `eliminate m^2 with LABEL`")?;
            let power: u32 = power
                .parse()
                .map_err(|_| "the power is a whole number".to_string())?;
            let x = Sym::new(name);
            let z = Sym::new(&format!("{name}_pow{power}"));
            let o = &env.one_equation(label)?;
            let lift = |e: &Expr| -> Result<Expr, StepError> {
                let n = Expr::from_poly(e.numerator().clone()).substitute_power(
                    x,
                    power,
                    &Expr::symbol(z),
                );
                if n.contains(x) {
                    return lim(format!(
                        "{} occurs in a power that is not a multiple of {power}",
                        x.name()
                    ));
                }
                Ok(n)
            };
            let lo = lift(o)?;
            Ok(Value::Eqs(
                eqs.iter()
                    .map(|e| {
                        let le = lift(e)?;
                        crate::algebra::resultant(&le, &lo, z, ctx)
                            .map_err(|e| StepError::Limitation(e.to_string()))
                    })
                    .collect::<Result<_, StepError>>()?,
            ))
        }
        ["clear", "denominators"] => Ok(Value::Eqs(
            eqs.iter()
                .map(|e| Expr::from_poly(e.numerator().clone()))
                .collect(),
        )),
        _ => lim(format!("unknown operation `{op}`")),
    }
}

/// ∂h/∂φ − d/ds ∂h/∂φ_s for a density h(sin φ, cos φ, φ_s), with
/// ∂/∂φ = cos φ ∂/∂(sin φ) − sin φ ∂/∂(cos φ).
fn euler_lagrange(h: &Expr, angle: Sym, ctx: &Context) -> Result<Expr, String> {
    let (s, c) = ctx.sin_cos(angle).ok_or("no angle")?;
    let phi_s = ctx.jet(angle, 1);
    for x in [s, c, phi_s] {
        if h.denominator().keys().any(|f| f.poly().contains(x)) {
            return Err("the density's denominator must not depend on the angle".into());
        }
    }
    let part = |x: Sym| Expr::from_parts(h.numerator().partial(x), h.denominator().clone());
    let d_phi = Expr::symbol(c)
        .mul(&part(s))
        .sub(&Expr::symbol(s).mul(&part(c)));
    let momentum = part(phi_s);
    let d_mom = ctx.d_ds(&momentum).map_err(|e| e.to_string())?;
    Ok(ctx.reduce(&d_phi.sub(&d_mom)))
}

/// H with dH/ds = φ_s · source for `source` = α φ_ss + f(φ) (α free of the angle).
fn first_integral(source: &Expr, angle: Sym, ctx: &Context) -> Result<(Expr, Expr), String> {
    let phi_ss = ctx.jet(angle, 2);
    let c = source.coefficients_in(phi_ss);
    if c.len() != 2 {
        return Err("the equation must be linear in the second derivative of the angle".into());
    }
    let (f, alpha) = (&c[0], &c[1]);
    let (s, co) = ctx.sin_cos(angle).ok_or("no angle")?;
    let jets_free = |e: &Expr| {
        !e.symbols()
            .iter()
            .any(|x| matches!(ctx.kind(*x), Some(Kind::Jet { .. })))
    };
    if !jets_free(f) || !jets_free(alpha) || alpha.contains(s) || alpha.contains(co) {
        return Err("the equation must be α φ_ss + f(φ) with α constant".into());
    }
    let phi_s = Expr::symbol(ctx.jet(angle, 1));
    let h = alpha
        .mul(&phi_s.pow(2))
        .scale(&q(1, 2))
        .add(&trig::integrate_dangle(f, angle, ctx));
    Ok((ctx.reduce(&h), source.clone()))
}

/// The free scale of a closed form against an equation: the one constant of the profile's
/// rate (not its modulus) that the equation does not contain (the kink's s0 in
/// φ = arctan exp(s/s0)); `None` if there is none or more than one.
fn free_scale(cf: &ClosedForm, e: &Expr, ctx: &Context) -> Option<Sym> {
    let (rate, modulus) = match &cf.family {
        Family::ArccosSn { rate, modulus } => (rate, Some(*modulus)),
        Family::ArctanExp { rate } => (rate, None),
    };
    let free: Vec<Sym> = rate
        .symbols()
        .into_iter()
        .filter(|s| Some(*s) != modulus && !e.contains(*s))
        .filter(|s| matches!(ctx.kind(*s), Some(Kind::Constant)))
        .collect();
    match free.as_slice() {
        [s] => Some(*s),
        _ => None,
    }
}

/// Whether the closed form solves `e`: `Ok(None)` identically, `Ok(Some(c))` under the
/// condition c = 0 on the free scale `scale` (x² = value), `Err` otherwise.
fn solves(
    cf: &ClosedForm,
    e: &Expr,
    scale: Option<Sym>,
    ctx: &Context,
    angle: Sym,
) -> Result<Option<Expr>, String> {
    let r = cf.substitute(e, ctx, angle).map_err(|e| e.to_string())?;
    if r.is_zero() {
        return Ok(None);
    }
    // a free constant may still make it vanish: every coefficient (in the profile's own
    // symbols) must vanish for one value of its square
    let Some(s0) = scale.filter(|s| r.contains(*s)) else {
        return Err("residual does not vanish".into());
    };
    let name = s0.name();
    let pctx = cf.context(ctx);
    let aux: Vec<Sym> = r
        .symbols()
        .into_iter()
        .filter(|s| matches!(pctx.kind(*s), Some(Kind::Ruled)))
        .collect();
    let mut coeffs = vec![Expr::from_poly(r.numerator().clone())];
    for a in aux {
        coeffs = coeffs
            .iter()
            .flat_map(|c| c.coefficients_in(a))
            .filter(|c| !c.is_zero())
            .collect();
    }
    let mut value: Option<Expr> = None;
    for c in &coeffs {
        if let Some(v) = solve_from(std::slice::from_ref(c), s0, 2, ctx) {
            value = Some(v);
            break;
        }
    }
    let v = value.ok_or(format!("residual does not vanish for any {name}"))?;
    for c in &coeffs {
        if !ctx.reduce(&c.substitute_power(s0, 2, &v)).is_zero() {
            return Err(format!("residual does not vanish for any {name}"));
        }
    }
    Ok(Some(ctx.reduce(&Expr::symbol(s0).pow(2).sub(&v))))
}

/// Fit the unknown coefficients of `pattern` (linear in them) so that it equals `value`
/// as a polynomial in cos 2φ.
fn fit_pattern(
    pattern: &[Expr],
    value: &[Expr],
    unknowns: &[Sym],
    angle: Sym,
    ctx: &Context,
) -> Result<BTreeMap<Sym, Expr>, String> {
    let ([p], [v]) = (pattern, value) else {
        return Err("a single equation is fitted".into());
    };
    let pc = trig::in_cos_2angle(p, angle, ctx).map_err(|e| e.to_string())?;
    let vc = trig::in_cos_2angle(v, angle, ctx).map_err(|e| e.to_string())?;
    let n = pc.len().max(vc.len());
    let mut conds = Vec::new();
    for k in 0..n {
        let a = pc.get(k).cloned().unwrap_or_else(Expr::zero);
        let b = vc.get(k).cloned().unwrap_or_else(Expr::zero);
        conds.push(ctx.reduce(&a.sub(&b)));
    }
    let (solved, residual) = solve_linear(&conds, unknowns, ctx)?;
    if residual.iter().any(|r| !r.is_zero()) {
        return Err("the derived polynomial does not have the printed shape".into());
    }
    Ok(solved)
}

/// Solve linear equations for `unknowns` in order by substitution: returns the values
/// (in terms of remaining unknowns, fully back-substituted) and the equations left over.
pub fn solve_linear(
    eqs: &[Expr],
    unknowns: &[Sym],
    ctx: &Context,
) -> Result<(BTreeMap<Sym, Expr>, Vec<Expr>), String> {
    let mut rest: Vec<Expr> = eqs.iter().map(|e| ctx.reduce(e)).collect();
    let mut solved: Vec<(Sym, Expr)> = Vec::new();
    for &u in unknowns {
        let Some(pos) = rest
            .iter()
            .position(|e| solve_from(std::slice::from_ref(e), u, 1, ctx).is_some())
        else {
            continue;
        };
        let e = rest.remove(pos);
        let v = solve_from(std::slice::from_ref(&e), u, 1, ctx).expect("checked");
        rest = rest
            .iter()
            .map(|r| {
                r.substitute(u, &v, &ctx.nonzero)
                    .map(|x| ctx.reduce(&x))
                    .map_err(|_| "division".to_string())
            })
            .collect::<Result<_, _>>()?;
        for s in solved.iter_mut() {
            s.1 = ctx.reduce(
                &s.1.substitute(u, &v, &ctx.nonzero)
                    .map_err(|_| "division".to_string())?,
            );
        }
        solved.push((u, v));
    }
    rest.retain(|r| !r.is_zero());
    Ok((solved.into_iter().collect(), rest))
}

// ---------------------------------------------------------------- energy integrals

/// ∫ over one period of φ of the density `h`: the constant part gives 2l·h₀, the part
/// linear in φ_s gives its coefficient times φ(l) − φ(−l) (`dphi`), the rest is integrated
/// exactly along the elliptic profile with ∫₀^{2K} sn^{2n} (recurrence
/// (2n+1)m² Iₙ₊₁ = 2n(1+m²) Iₙ − (2n−1) Iₙ₋₁, I₀ = K, I₁ = (K − E)/m² on [0, K]) and
/// ∫₀^{2K} dn sn^{2n} = π (2n−1)!!/(2n)!!; odd parts vanish over whole half-periods.
fn energy_over_period(
    h: &Expr,
    cf: &ClosedForm,
    half_length: Sym,
    twist_change: Sym,
    ctx: &Context,
    angle: Sym,
) -> Result<Expr, String> {
    let Family::ArccosSn { rate, modulus } = &cf.family else {
        return Err("only the elliptic profile is integrated".into());
    };
    let (s, c) = ctx.sin_cos(angle).ok_or("no angle")?;
    let phi_s = ctx.jet(angle, 1);
    let by_ps = h.coefficients_in(phi_s);
    let mut constant = Expr::zero();
    let mut linear = Expr::zero();
    let mut oscillating = Expr::zero();
    for (k, ck) in by_ps.iter().enumerate() {
        let term = ck.mul(&Expr::symbol(phi_s).pow(k as u32));
        let trig_free = !ck.contains(s) && !ck.contains(c);
        match k {
            0 if trig_free => constant = constant.add(ck),
            // the twist does not turn uniformly: every φ-dependent term is integrated
            // along the profile, none is replaced by its average over φ; the terms free
            // of φ give 2l times themselves
            0 => {
                let free = ck.coefficients_in(s)[0].coefficients_in(c)[0].clone();
                constant = constant.add(&free);
                oscillating = oscillating.add(&ctx.reduce(&ck.sub(&free)));
            }
            1 if trig_free => linear = linear.add(ck),
            _ => oscillating = oscillating.add(&term),
        }
    }
    // length of one period of φ: 2l = d = 4K/(N r); in x = r s the period is 4K/N
    let n = cf.multiplier.abs();
    if 4 % n != 0 || (4 / n) % 2 != 0 {
        return Err("the period is not a whole number of half-periods 2K".into());
    }
    let half_periods = 4 / n / 2; // number of 2K intervals
    let along = cf
        .substitute(&oscillating, ctx, angle)
        .map_err(|e| e.to_string())?;
    let pctx = cf.context(ctx);
    let along = pctx.reduce(&along);
    let (sn, cn, dn) = (Sym::new("sn"), Sym::new("cn"), Sym::new("dn"));
    let m = Expr::symbol(*modulus);
    let m2 = m.pow(2);
    let inv_m2 = ctx
        .invert(&m2)
        .ok_or("the modulus must be declared nonzero")?;
    // I_n on [0, K]
    let mut i_n = vec![sym("K"), ctx.reduce(&sym("K").sub(&sym("E")).mul(&inv_m2))];
    let mut total = Expr::zero();
    for (mono, coeff) in along.numerator().terms() {
        let (mut esn, mut ecn, mut edn) = (0u32, 0u32, 0u32);
        let mut rest = Vec::new();
        for &(x, e) in mono {
            if x == sn {
                esn = e;
            } else if x == cn {
                ecn = e;
            } else if x == dn {
                edn = e;
            } else {
                rest.push((x, e));
            }
        }
        if ecn % 2 == 1 {
            continue; // odd about x = K: integrates to zero over every 2K interval
        }
        if esn % 2 == 1 {
            if half_periods % 2 == 0 {
                continue; // sn(x + 2K) = −sn(x): zero over an even number of 2K intervals
            }
            return Err("an odd power of sn over a single half-period is not in the table of period integrals".into());
        }
        let nn = (esn / 2) as usize;
        while i_n.len() <= nn + 1 {
            let k = i_n.len() - 1; // compute I_{k+1}
            let kq = k as i64;
            let next = i_n[k]
                .scale(&q(2 * kq, 1))
                .mul(&Expr::int(1).add(&m2))
                .sub(&i_n[k - 1].scale(&q(2 * kq - 1, 1)))
                .mul(&inv_m2)
                .scale(&q(1, 2 * kq + 1));
            i_n.push(ctx.reduce(&next));
        }
        let over_2k = if edn == 0 {
            i_n[nn].scale(&q(2, 1))
        } else {
            // π (2n−1)!!/(2n)!!
            let mut r = Q::one();
            for j in 1..=nn as i64 {
                r *= q(2 * j - 1, 2 * j);
            }
            sym("pi").scale(&r)
        };
        let coeff_e = Expr::from_parts(
            Poly::monomial(rest, coeff.clone()),
            along.denominator().clone(),
        );
        total = total.add(&coeff_e.mul(&over_2k));
    }
    let inv_rate = ctx.invert(rate).ok_or("the rate is not invertible")?;
    let j = ctx.reduce(&total.scale(&q(half_periods, 1)).mul(&inv_rate));
    let e = constant
        .mul(&Expr::symbol(half_length))
        .scale(&q(2, 1))
        .add(&linear.mul(&Expr::symbol(twist_change)))
        .add(&j);
    Ok(ctx.reduce(&e))
}

// ---------------------------------------------------------------- claims

/// The claim that a quadratic in X = x² has a positive root at every sampled (a, b), a < 1,
/// b > 0 (the model's stiffness ratios). Another symbol with the dimension of x may occur:
/// it sets the unit of length and is taken as 1.
fn positive_root_claim(e: &Expr, x: Sym, ctx: &Context) -> Result<Value, String> {
    let xn = x.name();
    let c = e.numerator().coefficients_in(x);
    if c.len() > 5
        || c.iter()
            .enumerate()
            .any(|(k, ck)| k % 2 == 1 && !ck.is_zero())
    {
        return Err(format!("the equation must be a quadratic in {xn}²"));
    }
    let coeff = |k: usize| c.get(k).cloned().unwrap_or_default();
    let (alpha, beta, gamma) = (coeff(4), coeff(2), coeff(0));
    let (sa, sb) = (
        Sym::new(first_principles::names::A),
        Sym::new(first_principles::names::B),
    );
    let mut others: Vec<Sym> = [&alpha, &beta, &gamma]
        .iter()
        .flat_map(|p| p.symbols())
        .filter(|s| *s != sa && *s != sb)
        .collect();
    others.sort();
    others.dedup();
    let unit = match others.as_slice() {
        [] => None,
        [u] if ctx.dimension(*u).is_some() && ctx.dimension(*u) == ctx.dimension(x) => Some(*u),
        _ => {
            return Err(format!(
                "the coefficients may involve only a, b and one constant with the dimension of {xn} (the unit of length), not {}",
                others
                    .iter()
                    .map(|s| s.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    };
    let unit_note = unit
        .map(|u| format!(", {} = 1", u.name()))
        .unwrap_or_default();
    // sample a ∈ (−1, 1), b ∈ (0, 3) on a grid of rationals
    for ia in 0..20 {
        for ib in 1..61 {
            let a = q(-10 + ia, 10);
            let b = q(ib, 20);
            let mut vals = std::collections::HashMap::new();
            vals.insert(sa, a.clone());
            vals.insert(sb, b.clone());
            if let Some(u) = unit {
                vals.insert(u, Q::one());
            }
            let at = |p: &Poly| p.eval_exact(&vals).ok_or("a coefficient did not evaluate");
            let (al, be, ga) = (at(&alpha)?, at(&beta)?, at(&gamma)?);
            if !positive_root_exists(&al, &be, &ga) {
                return Ok(Value::Claim {
                    truth: false,
                    detail: format!(
                        "at a = {a}, b = {b}{unit_note} the quadratic {al}·X² + {be}·X + {ga} in X = {xn}² has no positive root (discriminant {})",
                        &be * &be - q(4, 1) * &al * &ga
                    ),
                });
            }
        }
    }
    Ok(Value::Claim {
        truth: true,
        detail: format!(
            "a positive root {xn}² exists at every sampled a ∈ [−1, 0.9], b ∈ [0.05, 3]{}",
            unit.map(|u| format!(" ({} = 1)", u.name()))
                .unwrap_or_default()
        ),
    })
}

fn positive_root_exists(a: &Q, b: &Q, c: &Q) -> bool {
    if a.is_zero() {
        return !b.is_zero() && (-c / b).is_positive();
    }
    let disc = b * b - q(4, 1) * a * c;
    if disc.is_negative() {
        return false;
    }
    // roots have product c/a and sum −b/a
    let (prod, sum) = (c / a, -b / a);
    prod.is_negative()
        || (sum.is_positive() && !prod.is_negative() && !(prod.is_zero() && sum.is_zero()))
}

// ---------------------------------------------------------------- comparison

/// Apply conventions to a printed value.
pub fn apply_conventions(
    v: &Value,
    convs: &[&Convention],
    ctx: &Context,
    _angle: Sym,
) -> Result<Value, String> {
    let mut v = v.clone();
    for c in convs {
        let w = words(&c.action);
        v = match (w.as_slice(), v) {
            (["halve-profile"], Value::Profile(cf, cond)) => {
                if cf.multiplier % 2 != 0 {
                    return Err("an odd multiplier cannot be halved".into());
                }
                Value::Profile(cf.with_multiplier(cf.multiplier / 2), cond)
            }
            (["substitute", ..], Value::Eqs(eqs)) => {
                let spec = c.action.trim_start_matches("substitute").trim();
                let (lhs, rhs) = spec
                    .split_once('=')
                    .ok_or("a substitution convention reads `substitute X = value`")?;
                let x = Sym::new(lhs.trim());
                let value = crate::algebra::parse(rhs.trim(), ctx).map_err(|e| e.to_string())?;
                Value::Eqs(
                    eqs.iter()
                        .map(|e| substitute_with_jets(e, x, &value, ctx))
                        .collect::<Result<_, _>>()?,
                )
            }
            (_, other) => other,
        };
    }
    Ok(v)
}

fn normalised_difference(p: &Expr, d: &Expr, ctx: &Context) -> Expr {
    // scale d to p's normalisation where a common term has proportional coefficients
    let scaled = match normalise_to(
        &Value::Eqs(vec![p.clone()]),
        &Value::Eqs(vec![d.clone()]),
        ctx,
    ) {
        Value::Eqs(mut v) => v.remove(0),
        _ => d.clone(),
    };
    ctx.reduce(&p.sub(&scaled))
}

/// Compare a printed value with a derived one (after applying the derived side's reading
/// substitutions to the printed equations).
pub fn compare_derived(
    printed: &Value,
    derived: &Derived,
    ctx: &Context,
    angle: Sym,
) -> Comparison {
    let read = match printed {
        Value::Eqs(eqs) if !derived.reading.is_empty() => {
            let mut out = Vec::new();
            for e in eqs {
                let mut x = e.clone();
                for (s, v) in &derived.reading {
                    match substitute_with_jets(&x, *s, v, ctx) {
                        Ok(y) => x = y,
                        Err(m) => {
                            return Comparison {
                                agrees: false,
                                factor: None,
                                difference: None,
                                note: m,
                            };
                        }
                    }
                }
                out.push(x);
            }
            Value::Eqs(out)
        }
        other => other.clone(),
    };
    compare(&read, &derived.value, ctx, angle)
}

fn cmp(agrees: bool, note: impl Into<String>) -> Comparison {
    Comparison {
        agrees,
        factor: None,
        difference: None,
        note: note.into(),
    }
}

/// Compare a printed value with a derived one.
pub fn compare(printed: &Value, derived: &Value, ctx: &Context, angle: Sym) -> Comparison {
    match (printed, derived) {
        (Value::Pattern(p, unknowns), Value::Eqs(d)) => {
            match fit_pattern(p, d, unknowns, angle, ctx) {
                Ok(fit) => cmp(
                    true,
                    format!(
                        "The derived equation has the printed shape, with {}.",
                        fit.iter()
                            .map(|(k, v)| format!("{} = {}", k.name(), print::plain(v)))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ),
                Err(m) => cmp(false, m),
            }
        }
        (Value::Eqs(p), Value::Eqs(d)) => {
            if p.len() != d.len() {
                return cmp(
                    false,
                    format!(
                        "the printed form has {} equation(s), the derivation gives {}",
                        p.len(),
                        d.len()
                    ),
                );
            }
            let mut factors = Vec::new();
            for (i, (pe, de)) in p.iter().zip(d).enumerate() {
                match equivalence::proportionality(pe, de, ctx) {
                    Some(l) => factors.push(print::plain(&l)),
                    None => {
                        if consequence(pe, de, ctx) == Some(true) {
                            factors.push("(one root of the derived square)".into());
                            continue;
                        }
                        let diff = normalised_difference(pe, de, ctx);
                        let which = if p.len() > 1 {
                            format!(" of equation {}", i + 1)
                        } else {
                            String::new()
                        };
                        return Comparison {
                            agrees: false,
                            factor: None,
                            difference: Some(diff),
                            note: format!(
                                "The printed form{which} is not a nonzero multiple of the derived one."
                            ),
                        };
                    }
                }
            }
            let all_one = factors.iter().all(|f| f == "1");
            Comparison {
                agrees: true,
                factor: if all_one {
                    None
                } else {
                    Some(factors.join("; "))
                },
                difference: None,
                note: if all_one {
                    "Agrees exactly.".into()
                } else {
                    format!("Agrees up to the nonzero factor {}.", factors.join("; "))
                },
            }
        }
        (Value::Conditions(p, u), Value::Conditions(d, _)) => {
            let (ps, pr) = match solve_linear(p, u, ctx) {
                Ok(x) => x,
                Err(m) => return cmp(false, m),
            };
            let (ds, dr) = match solve_linear(d, u, ctx) {
                Ok(x) => x,
                Err(m) => return cmp(false, m),
            };
            let show = |s: &BTreeMap<Sym, Expr>, r: &[Expr]| {
                let mut parts: Vec<String> = s
                    .iter()
                    .map(|(k, v)| format!("{} = {}", k.name(), print::plain(v)))
                    .collect();
                parts.extend(r.iter().map(|e| format!("{} = 0", print::plain(e))));
                parts.join(", ")
            };
            let same_vals = ps.len() == ds.len()
                && ps
                    .iter()
                    .all(|(k, v)| ds.get(k).is_some_and(|w| ctx.reduce(&v.sub(w)).is_zero()));
            let same_rest = pr.len() == dr.len()
                && pr
                    .iter()
                    .all(|x| dr.iter().any(|y| equivalence::equivalent(x, y, ctx)));
            if same_vals && same_rest {
                cmp(
                    true,
                    "The printed conditions are equivalent to the derived ones.",
                )
            } else {
                cmp(
                    false,
                    format!(
                        "Printed conditions solve to {{{}}}; the derived ones to {{{}}}.",
                        show(&ps, &pr),
                        show(&ds, &dr)
                    ),
                )
            }
        }
        (Value::Eqs(p), Value::FirstIntegral { integral, source }) => {
            let [pe] = p.as_slice() else {
                return cmp(false, "a first integral is one equation");
            };
            let Ok(dp) = ctx.d_ds(pe) else {
                return cmp(false, "cannot differentiate the printed form");
            };
            let phi_s = Expr::symbol(ctx.jet(angle, 1));
            let target = ctx.reduce(&phi_s.mul(source));
            let has_constant = pe
                .symbols()
                .iter()
                // an integration constant: a constant the integrated equation does not
                // contain, entering the printed first integral linearly
                .any(|s| {
                    matches!(ctx.kind(*s), Some(Kind::Constant))
                        && !source.contains(*s)
                        && pe.degree_in(*s) == 1
                });
            match equivalence::proportionality(&dp, &target, ctx) {
                Some(l) if has_constant => Comparison {
                    agrees: true,
                    factor: Some(print::plain(&l)),
                    difference: None,
                    note: format!(
                        "Its s-derivative is {} × φ_s × the integrated equation: a first integral.",
                        print::plain(&l)
                    ),
                },
                _ => Comparison {
                    agrees: false,
                    factor: None,
                    difference: Some(ctx.reduce(&dp)),
                    note: format!(
                        "Its s-derivative is not a multiple of φ_s × the integrated equation; a first integral is {} = const.",
                        print::plain(integral)
                    ),
                },
            }
        }
        (Value::Frame(p), Value::Frame(d)) => {
            let same = (0..3).all(|i| p.d[i].add(&d.d[i].scale(&Expr::int(-1))).is_zero(ctx));
            let o = p
                .facts(ctx)
                .map(|f| print::plain(&f.orientation))
                .unwrap_or_default();
            if same {
                cmp(true, format!("Orthonormal, (d1 × d2)·d3 = {o}."))
            } else {
                cmp(
                    false,
                    format!(
                        "The printed frame has (d1 × d2)·d3 = {o}: it is left-handed, while the balance laws as printed need a right-handed frame; exchanging d1 and d2 gives one."
                    ),
                )
            }
        }
        (Value::Profile(p, pc), Value::Profile(d, dc)) => {
            let same_n = p.multiplier == d.multiplier && p.family == d.family;
            let same_c = match (pc, dc) {
                (None, _) => true,
                (Some(x), Some(y)) => {
                    equivalence::equivalent(x, y, ctx) || consequence(x, y, ctx) == Some(true)
                }
                (Some(_), None) => false,
            };
            if same_n && same_c {
                match (pc, dc) {
                    (None, Some(c)) => cmp(
                        true,
                        format!(
                            "The closed form satisfies the equation provided {} = 0.",
                            print::plain(c)
                        ),
                    ),
                    _ => cmp(true, "The closed form satisfies the equation identically."),
                }
            } else {
                let cond = dc
                    .as_ref()
                    .map(|c| format!(" with {} = 0", print::plain(c)))
                    .unwrap_or_default();
                cmp(
                    false,
                    format!(
                        "As printed it does not satisfy the equation; {}{} does.",
                        d.plain(angle),
                        cond
                    ),
                )
            }
        }
        (Value::Claim { .. }, Value::Claim { truth, detail }) => cmp(*truth, detail.clone()),
        _ => cmp(
            false,
            "the printed and derived forms are of different kinds",
        ),
    }
}

/// If `p` is linear in a symbol x that `d` contains only as x², whether p's solution for
/// x makes d vanish (printed s0 = X against derived s0² = Y).
fn consequence(p: &Expr, d: &Expr, ctx: &Context) -> Option<bool> {
    // denominators are nonzero factors: compare numerators
    let p = &Expr::from_poly(p.numerator().clone());
    for x in p.symbols() {
        let pc = p.coefficients_in(x);
        let dc = d.coefficients_in(x);
        // derived must be α x² − β with α invertible and β ≠ 0: the printed value of x is
        // then one of the two roots ±√(β/α)
        if pc.len() == 2
            && dc.len() == 3
            && dc[1].is_zero()
            && !dc[0].is_zero()
            && ctx.invert(&dc[2]).is_some()
        {
            let v = solve_from(std::slice::from_ref(p), x, 1, ctx)?;
            // the denominator is a nonzero factor: only the numerator must vanish
            let r = Expr::from_poly(d.numerator().clone())
                .substitute(x, &v, &ctx.nonzero)
                .ok()?;
            return Some(ctx.reduce(&r).is_zero());
        }
    }
    None
}

/// Scale each derived equation to the printed one's normalisation where a common term
/// has proportional coefficients (so a corrected form reads like the paper's).
pub fn normalise_to(printed: &Value, derived: &Value, ctx: &Context) -> Value {
    let (Value::Eqs(p) | Value::Pattern(p, _), Value::Eqs(d)) = (printed, derived) else {
        return derived.clone();
    };
    if p.len() != d.len() {
        return derived.clone();
    }
    let is_main = |s: Sym| !matches!(ctx.kind(s), Some(Kind::Constant) | None);
    let group = |e: &Expr| {
        let mut g: BTreeMap<Vec<(&'static str, u32)>, Poly> = BTreeMap::new();
        for (m, c) in e.numerator().terms() {
            let mut key: Vec<(&'static str, u32)> = m
                .iter()
                .filter(|x| is_main(x.0))
                .map(|x| (x.0.name(), x.1))
                .collect();
            key.sort();
            let rest: Vec<(Sym, u32)> = m.iter().copied().filter(|x| !is_main(x.0)).collect();
            let slot = g.entry(key).or_default();
            *slot = slot.add(&Poly::monomial(rest, c.clone()));
        }
        g
    };
    let out = p
        .iter()
        .zip(d)
        .map(|(pe, de)| {
            let (gp, gd) = (group(pe), group(de));
            for (k, cp) in &gp {
                if let Some(cd) = gd.get(k) {
                    let num = Expr::from_parts(cp.clone(), pe.denominator().clone());
                    let den = Expr::from_parts(cd.clone(), de.denominator().clone());
                    if let Some(l) = equivalence::proportionality(&num, &den, ctx) {
                        return ctx.reduce(&de.mul(&l));
                    }
                }
            }
            de.clone()
        })
        .collect();
    Value::Eqs(out)
}

/// Per-equation reading: each printed equation must agree with its derived one plainly or
/// under one of `convs` applied to that equation alone. Returns the conventions used.
pub fn per_equation(
    printed: &Value,
    derived: &Value,
    convs: &[&Convention],
    ctx: &Context,
    angle: Sym,
) -> Option<Vec<String>> {
    let (Value::Eqs(p), Value::Eqs(d)) = (printed, derived) else {
        return None;
    };
    if p.len() != d.len() || p.len() < 2 {
        return None;
    }
    let mut used = Vec::new();
    for (pe, de) in p.iter().zip(d) {
        let one = |x: &Expr| {
            compare(
                &Value::Eqs(vec![x.clone()]),
                &Value::Eqs(vec![de.clone()]),
                ctx,
                angle,
            )
            .agrees
        };
        if one(pe) {
            continue;
        }
        let mut found = false;
        for c in convs {
            if let Ok(Value::Eqs(r)) =
                apply_conventions(&Value::Eqs(vec![pe.clone()]), &[c], ctx, angle)
                && one(&r[0])
            {
                if !used.contains(&c.name) {
                    used.push(c.name.clone());
                }
                found = true;
                break;
            }
        }
        if !found {
            return None;
        }
    }
    Some(used)
}

// ---------------------------------------------------------------- texts

/// The printed form as LaTeX (from the syntax tree, as written) and plain text.
pub fn printed_texts(entry: &Entry, _ctx: &Context) -> (String, String) {
    if let Some(c) = &entry.claim {
        return (
            c.clone(),
            entry
                .printed
                .as_ref()
                .map(|p| p.0.clone())
                .unwrap_or_default(),
        );
    }
    let Some((src, line)) = &entry.printed else {
        return (String::new(), String::new());
    };
    if let Some((l, r)) = src.split_once("<=") {
        let tex = |t: &str| {
            parse_equation(
                t,
                Pos {
                    line: *line,
                    col: 1,
                },
            )
            .map(|s| s[0].latex())
            .unwrap_or_else(|_| t.to_string())
        };
        return (format!("{} \\le {}", tex(l), tex(r)), src.clone());
    }
    let mut parts = Vec::new();
    for part in src.split(';') {
        match parse_equation(
            part,
            Pos {
                line: *line,
                col: 1,
            },
        ) {
            Ok(sides) => parts.push(
                sides
                    .iter()
                    .map(|s| s.latex())
                    .collect::<Vec<_>>()
                    .join(" = "),
            ),
            Err(_) => parts.push(part.to_string()),
        }
    }
    (parts.join(", \\quad "), src.clone())
}

/// A value as LaTeX and plain text.
pub fn value_texts(v: &Value, ctx: &Context, angle: Sym) -> (String, String) {
    let eqs_tex = |e: &[Expr]| {
        e.iter()
            .map(|x| format!("{} = 0", print::latex_multiple_angle(x, ctx, angle)))
            .collect::<Vec<_>>()
            .join(", \\quad ")
    };
    let eqs_plain = |e: &[Expr]| {
        e.iter()
            .map(|x| format!("{} = 0", print::plain(x)))
            .collect::<Vec<_>>()
            .join("; ")
    };
    match v {
        Value::Eqs(e) | Value::Pattern(e, _) | Value::Conditions(e, _) => {
            (eqs_tex(e), eqs_plain(e))
        }
        Value::FirstIntegral { integral, .. } => (
            format!(
                "{} = \\mathrm{{const}}",
                print::latex_grouped(integral, ctx)
            ),
            format!("{} = const", print::plain(integral)),
        ),
        Value::Frame(f) => {
            let names = ["\\mathbf{t}", "\\mathbf{n}", "\\mathbf{b}"];
            let tex = (0..3)
                .map(|i| {
                    let terms: Vec<String> = (0..3)
                        .filter(|&j| !f.d[i].0[j].is_zero())
                        .map(|j| format!("({}) {}", print::latex(&f.d[i].0[j]), names[j]))
                        .collect();
                    format!("\\mathbf{{d}}_{} = {}", i + 1, terms.join(" + "))
                })
                .collect::<Vec<_>>()
                .join(", \\quad ");
            let pl = (0..3)
                .map(|i| {
                    format!(
                        "d{} = [{}]",
                        i + 1,
                        f.d[i]
                            .0
                            .iter()
                            .map(print::plain)
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
                .collect::<Vec<_>>()
                .join("; ");
            (tex, pl)
        }
        Value::Profile(cf, cond) => {
            let c = cond.as_ref().map(|c| {
                (
                    format!(", \\quad {} = 0", print::latex_grouped(c, ctx)),
                    format!("; {} = 0", print::plain(c)),
                )
            });
            let (ct, cp) = c.unwrap_or_default();
            (
                format!("{}{ct}", cf.latex(angle)),
                format!("{}{cp}", cf.plain(angle)),
            )
        }
        Value::Claim { truth, detail } => (
            format!("\\text{{{}}}", if *truth { "true" } else { "false" }),
            format!("{}: {detail}", if *truth { "true" } else { "false" }),
        ),
    }
}

/// Whether the printed equations are dimensionally homogeneous.
pub fn dimension_issue(v: &Value, ctx: &Context) -> Option<String> {
    let eqs = match v {
        Value::Eqs(e) | Value::Pattern(e, _) | Value::Conditions(e, _) => e.clone(),
        _ => return None,
    };
    for (i, e) in eqs.iter().enumerate() {
        match ctx.term_dimensions(e) {
            Ok(dims) if dims.len() > 1 => {
                let list: Vec<String> = dims.iter().map(|d| format!("L^{d}")).collect();
                return Some(format!(
                    "equation {} mixes terms of dimension {}",
                    i + 1,
                    list.join(", ")
                ));
            }
            Err(e) => return Some(e.to_string()),
            _ => {}
        }
    }
    None
}

/// One sentence answering the central question, from the true values.
pub fn central_answer(ctx: &Context, values: &BTreeMap<String, Value>, angle: Sym) -> String {
    super::compat::central_answer(ctx, values, angle)
}
