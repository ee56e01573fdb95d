//! The step language: what each operation of a ledger step does, on printed or true
//! predecessor values, and how a printed form is compared with a derived one.
//!
//! A step is a pipeline `op then op then …`, optionally prefixed `on NAME:` to apply a
//! named substitution set (e.g. constant curvature and torsion) to every input and to the
//! result. The first op takes labels; later ops transform the current equations.
//!
//! The grammar of the operations (one table, which the syntax check, the documentation
//! `docs/STEP_LANGUAGE.md` and the error messages read) is in `grammar.rs`.

use super::calculus::*;
use super::claims::*;
pub use super::compare::{apply_conventions, compare, compare_derived, normalise_to, per_equation};
pub use super::compat::central_answer;
use super::ledger::Entry;
use super::read::*;
pub use super::read::{parse_printed_equations, read_printed};
use super::solve::*;
pub use super::texts::{dimension_issue, printed_texts, value_texts};
pub use super::value::*;
use crate::algebra::{Context, Expr, Kind, Sym, print, q, trig};
use crate::rod::closed_form::Family;
use crate::rod::first_principles::{self};
use std::collections::BTreeMap;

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
            let x = self.ctx.resolve_alias(Sym::new(lhs.trim()));
            if x == self.angle {
                return substitute_constant_angle(e, x, rhs, self.ctx);
            }
            let value = crate::algebra::parse(rhs.trim(), self.ctx).map_err(|e| e.to_string())?;
            substitute_with_jets(e, x, &value, self.ctx)
        } else {
            Err(format!(
                "a substitution reads `X from LABEL`, `X^2 from LABEL` or `X = value`, not `{item}`"
            ))
        }
    }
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

/// `e` with the condition `cond = 0` of a profile used: a constant of the condition that
/// it gives linearly in its square (or itself), and that `e` contains, is replaced.
fn with_condition(e: &Expr, cond: Option<&Expr>, ctx: &Context) -> Expr {
    let Some(cond) = cond else {
        return e.clone();
    };
    let cond = Expr::from_poly(cond.numerator().clone());
    let mut out = e.clone();
    for x in cond.symbols() {
        if !out.contains(x) {
            continue;
        }
        for power in [2, 1] {
            if let Some(v) = solve_from(std::slice::from_ref(&cond), x, power, ctx) {
                out = if power == 1 {
                    out.substitute(x, &v, &ctx.nonzero).unwrap_or(out)
                } else {
                    out.substitute_power(x, power, &v)
                };
                return ctx.reduce(&out);
            }
        }
    }
    out
}

/// 1/|r| for a rate whose sign the declarations decide (`declare positive …`).
pub(crate) fn inverse_of_modulus(rate: &Expr, ctx: &Context) -> Result<Expr, String> {
    let inv = ctx
        .invert(rate)
        .ok_or("the rate of the elliptic argument is not invertible")?;
    match ctx.sign_of(rate) {
        Some(1) => Ok(inv),
        Some(_) => Ok(inv.neg()),
        None => Err(format!(
            "the sign of the rate {} is not known, so neither is the length of a period: declare the constants it is made of positive (as `declare positive k0 m`)",
            print::plain(rate)
        )),
    }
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

/// Check a convention's action: `halve-profile`, `scale-profile P/Q`,
/// `substitute X = EXPR, …` or `swap X Y`. An action applies to the values of its kind (a
/// profile, equations) and leaves others as they are.
pub fn check_convention_action(action: &str, ctx: &Context) -> Result<(), String> {
    let w = words(action);
    let known = |x: &str| {
        if ctx.is_known(Sym::new(x)) {
            Ok(())
        } else {
            Err(format!("`{x}` is not a declared symbol"))
        }
    };
    match w.as_slice() {
        ["halve-profile"] => Ok(()),
        ["scale-profile", f] => super::compare::profile_factor(f).map(|_| ()),
        ["swap", x, y] if x != y => known(x).and(known(y)),
        ["substitute", ..] => {
            let spec = action.trim_start_matches("substitute").trim();
            let items = split_top(spec, ',');
            if items.is_empty() {
                return Err("a substitution convention reads `substitute X = value, …`".into());
            }
            for item in items {
                let (lhs, rhs) = item
                    .split_once('=')
                    .ok_or("a substitution convention reads `substitute X = value, …`")?;
                known(lhs.trim())?;
                crate::algebra::parse(rhs.trim(), ctx).map_err(|e| e.to_string())?;
            }
            Ok(())
        }
        _ => Err(format!(
            "unknown action `{action}`: a convention's action is `halve-profile` (the printed profile is twice the angle), `scale-profile P/Q` (its multiplier is Q/P times the true one), `substitute X = value, …` (a symbol written for a value) or `swap X Y` (two symbols exchanged)"
        )),
    }
}

fn plain(value: Value) -> Result<Derived, StepError> {
    Ok(Derived {
        value,
        reading: vec![],
    })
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
            let fixed = frame_from_eqs(
                &parse_eqs(src, *line, entry.correction_column, ctx).map_err(String::from)?,
                ctx,
            )?;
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
            // the multiplier is determined by the harmonics: if φ = Nθ solves
            // φ_ss = f(φ) (or φ_s² = f(φ)), where θ_ss and θ_s² are of harmonic degree j in θ,
            // then f(Nθ) is of degree N·k in θ for f of degree k in φ, so N = j/k; its sign
            // is the printed one or the other
            let n = match determined_multiplier(&source, e, ctx, env.angle) {
                Ok(n) => n,
                Err(why) => {
                    return finding(format!(
                        "no multiple of this closed form solves {label}: {why}"
                    ));
                }
            };
            let sign = source.multiplier.signum();
            for n in [sign * n, -sign * n] {
                let candidate = source.with_multiplier(n);
                let scale = free_scale(&candidate, e, ctx);
                if let Ok(cond) = solves(&candidate, e, scale, ctx, env.angle) {
                    return plain(Value::Profile(candidate, cond));
                }
            }
            finding(format!(
                "neither {n} nor {} times this closed form solves {label} (the multiplier the harmonics determine)",
                -n
            ))
        }
        ["leading", y, "of", label, "as", x, "->", to] => {
            let target = match *to {
                "0" => super::limits::Target::Zero,
                "1" => super::limits::Target::One,
                _ => return lim(format!("`-> {to}`: a limit is taken to 0 or to 1")),
            };
            let eqs = eqs_of(&env.value(label)?)?;
            let y = ctx.resolve_alias(Sym::new(y));
            let x = ctx.resolve_alias(Sym::new(x));
            let e = super::limits::leading(&eqs, y, x, target, ctx)?;
            plain(Value::Eqs(vec![e]))
        }
        ["period", "of", label, "as", name] => {
            let Value::Profile(cf, _) = env.value(label)? else {
                return lim(format!("{label} is not a profile"));
            };
            let (Family::ArccosSn { rate, .. } | Family::Am { rate, .. }) = &cf.family else {
                return lim("only the elliptic profiles (arccos sn, am) are periodic");
            };
            // φ = N(π/2 − am(r s)) or N am(r s) advances by 2π when r s advances by 4K/N:
            // the period is 4K/(N |r|), whatever the direction the profile turns
            let inv_rate = inverse_of_modulus(rate, ctx)?;
            let d = ctx.reduce(&sym("K").scale(&q(4, cf.multiplier.abs())).mul(&inv_rate));
            let name = declared(name, ctx)?;
            plain(Value::Eqs(vec![ctx.reduce(&Expr::symbol(name).sub(&d))]))
        }
        ["constant", c, "of", label, "along", profile] => {
            let Value::Profile(cf, cond) = env.value(profile)? else {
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
            // the condition the profile carries on its constants (the kink's s0²) holds
            // along it too
            let along = with_condition(&pctx.reduce(&along), cond.as_ref(), &pctx);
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
        ["inequality", "at", "samples"] => lim(
            "`inequality at samples` no longer takes its sample points from the engine: write them, as `inequality at a=1/2 b=1 k0=1 tau0=1/10 m=9/10 dphi=-2*pi; …`",
        ),
        ["inequality", "at", ..] => {
            let points = op.split_once(" at ").map_or("", |x| x.1);
            plain(super::compat::inequality_claim(
                entry,
                points,
                &env.values,
                ctx,
            )?)
        }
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
