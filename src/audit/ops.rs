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
use super::step::*;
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
    defs: &'a BTreeMap<String, Vec<Subst>>,
    on: Option<&'a str>,
}

impl Env<'_> {
    fn value(&self, r: &LabelRef) -> Result<Value, String> {
        let l = r.label.as_str();
        let v = self
            .values
            .get(l)
            .ok_or_else(|| format!("no value for {l}"))?;
        let v = match r.equation {
            None => v,
            Some(k) => {
                let eqs = eqs_of(&v)?;
                Value::Eqs(vec![
                    eqs.get(k.wrapping_sub(1))
                        .cloned()
                        .ok_or_else(|| format!("{l} has no equation {k}"))?,
                ])
            }
        };
        self.apply_on_value(v)
    }

    /// The one equation of a label's value. Where the label is printed as one equation
    /// but its value has several (the true chain gave more conditions than the paper
    /// wrote), the step is impossible: a finding, not an engine limitation.
    fn one_equation(&self, r: &LabelRef) -> Result<Expr, StepError> {
        let eqs = eqs_of(&self.value(r)?)?;
        if let [e] = eqs.as_slice() {
            return Ok(e.clone());
        }
        let printed_one = self
            .printed
            .get(&r.label)
            .and_then(|v| eqs_of(v).ok())
            .is_some_and(|p| p.len() == 1);
        if printed_one {
            finding(format!(
                "{r} is printed as one equation, but the step's input is {} equations, so there is no single equation to take it on",
                eqs.len()
            ))
        } else {
            lim(format!(
                "{r} holds {} equations; this operation takes one (name it as {r}#1, {r}#2, …)",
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
        let Some(name) = self.on else {
            return Ok(e.clone());
        };
        let subs = self
            .defs
            .get(name)
            .ok_or_else(|| format!("no definition `{name}`"))?;
        let inner = Env { on: None, ..*self };
        inner.substitute_all(e, subs)
    }

    fn substitute_all(&self, e: &Expr, subs: &[Subst]) -> Result<Expr, String> {
        let mut cur = e.clone();
        for item in subs {
            cur = self.substitute_one(&cur, item)?;
        }
        Ok(self.ctx.reduce(&cur))
    }

    fn substitute_one(&self, e: &Expr, item: &Subst) -> Result<Expr, String> {
        match item {
            Subst::From {
                symbol,
                power,
                source,
            } => {
                let (x, power) = (*symbol, *power);
                let eqs = eqs_of(&self.value(source)?)?;
                let value = solve_from(&eqs, x, power, self.ctx).ok_or_else(|| {
                    format!(
                        "{source} gives no equation linear in {}{} with an invertible coefficient",
                        x.name(),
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
            }
            Subst::ConstantAngle { angle, text } => {
                substitute_constant_angle(e, *angle, text, self.ctx)
            }
            Subst::Value { symbol, value } => substitute_with_jets(e, *symbol, value, self.ctx),
        }
    }
}

/// Evaluate an entry's steps (read, with their per-equation numbers) on the given
/// predecessor values.
pub fn evaluate(
    entry: &Entry,
    steps: &[(Option<usize>, Step)],
    printed: &Value,
    mode: Mode,
    inputs: &Inputs,
) -> Result<Derived, StepError> {
    let per_eq = steps.iter().any(|s| s.0.is_some());
    if !per_eq {
        let Some((_, step)) = steps.first() else {
            return lim(format!("{} has no step", entry.label));
        };
        return run_step(step, entry, printed, mode, inputs);
    }
    let mut out = Vec::new();
    let mut reading = Vec::new();
    let mut sorted: Vec<&(Option<usize>, Step)> = steps.iter().collect();
    sorted.sort_by_key(|s| s.0.unwrap_or(0));
    for (_, step) in sorted {
        let d = run_step(step, entry, printed, mode, inputs)?;
        out.extend(eqs_of(&d.value)?);
        reading.extend(d.reading);
    }
    Ok(Derived {
        value: Value::Eqs(out),
        reading,
    })
}

fn run_step(
    step: &Step,
    entry: &Entry,
    printed: &Value,
    mode: Mode,
    inputs: &Inputs,
) -> Result<Derived, StepError> {
    let env = Env {
        ctx: inputs.ctx,
        angle: inputs.angle,
        values: inputs.values,
        printed: inputs.printed,
        defs: inputs.defs,
        on: step.on.as_deref(),
    };
    let mut d = first(&step.first, entry, printed, mode, &env)?;
    // `not CLAIM`: the claim negated
    if step.negated {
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
    check_size(&d.value, step.first.keyword())?;
    for op in &step.then {
        // `on NAME:` holds for the whole step: between operations too
        d.value = env.apply_on_value(d.value)?;
        d.value = then(op, d.value, &env)?;
        check_size(&d.value, op.keyword())?;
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
    op: &First,
    entry: &Entry,
    printed: &Value,
    mode: Mode,
    env: &Env,
) -> Result<Derived, StepError> {
    let ctx = env.ctx;
    match op {
        // an axiom of the ledger: the printed form is taken as true
        First::Given => plain(printed.clone()),
        First::EulerLagrange(label) => {
            let eqs = eqs_of(&env.value(label)?)?;
            let (_, h) = density_of(&eqs, &label.to_string(), ctx)?;
            plain(Value::Eqs(vec![euler_lagrange(&h, env.angle, ctx)?]))
        }
        First::Model(Law::Frenet) => plain(Value::Eqs(first_principles::laws::frenet(ctx))),
        First::Model(Law::Torque) => plain(Value::Eqs(vec![first_principles::laws::torque(ctx)])),
        First::Model(Law::Balance) => plain(Value::Eqs(first_principles::laws::balance_laws(ctx))),
        First::Model(Law::Energy) => {
            plain(Value::Eqs(vec![ctx.reduce(
                &sym("H_s").sub(&first_principles::laws::energy_density(ctx)),
            )]))
        }
        First::Model(Law::Frame) => {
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
        First::TwistOf(label) => {
            let Value::Frame(f) = env.value(label)? else {
                return lim(format!("{label} is not a frame"));
            };
            let facts = f.facts(ctx).map_err(|e| e.to_string())?;
            let eqs = (0..3)
                .map(|i| ctx.reduce(&sym(first_principles::names::K[i]).sub(&facts.components[i])))
                .collect();
            plain(Value::Eqs(eqs))
        }
        First::Project {
            balance,
            component: j,
            frame,
            twist,
        } => {
            let j = *j;
            if !(1..=3).contains(&j) {
                return lim("the component is 1, 2 or 3");
            }
            let Value::Frame(f) = env.value(frame)? else {
                return lim(format!("{frame} is not a frame"));
            };
            let bal = first_principles::balance(&f, ctx).map_err(|e| e.to_string())?;
            let e = match balance {
                Balance::Force => bal.force[j - 1].clone(),
                Balance::Moment => bal.moment[j - 1].clone(),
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
        First::Substitute { subs, into } => {
            let eqs = eqs_of(&env.value(into)?)?;
            let out = eqs
                .iter()
                .map(|e| env.substitute_all(e, subs))
                .collect::<Result<_, _>>()?;
            plain(Value::Eqs(out))
        }
        First::Combine(terms) => {
            let mut acc = Expr::zero();
            for term in terms {
                let eq = env.one_equation(&term.label)?;
                acc = acc.add(&term.coefficient.mul(&eq));
            }
            plain(Value::Eqs(vec![ctx.reduce(&acc)]))
        }
        First::SameAsPrinted(label) => plain(
            match env
                .printed
                .get(&label.label)
                .cloned()
                .ok_or("no such entry")?
            {
                Value::Pattern(e, _) => Value::Eqs(e),
                v => v,
            },
        ),
        First::SameAs(label) | First::From(label) => plain(env.value(label)?),
        First::FirstIntegral(label) => {
            let src = &env.one_equation(label)?;
            let (h, s) = first_integral(src, env.angle, ctx)?;
            plain(Value::FirstIntegral {
                integral: h,
                source: s,
            })
        }
        First::Coefficients {
            of: label,
            basis: _,
            unknowns,
        } => {
            let (pattern, all_unknowns) = match env.printed.get(&label.label) {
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
                .map(|s| {
                    let val = fit.get(s).ok_or(format!("{} is not fitted", s.name()))?;
                    Ok(ctx.reduce(&Expr::symbol(*s).sub(val)))
                })
                .collect::<Result<_, String>>()?;
            plain(Value::Eqs(eqs))
        }
        First::Vanish {
            of: label,
            basis: _,
            powers,
            unknowns,
        } => {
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
            plain(Value::Conditions(conds, unknowns.clone()))
        }
        First::Eliminate {
            unknown: x,
            of: label,
            keep,
        } => {
            let conds = eqs_of(&env.value(label)?)?;
            let x = *x;
            let Some((pos, value)) = conds
                .iter()
                .enumerate()
                .find_map(|(i, c)| solve_from(std::slice::from_ref(c), x, 1, ctx).map(|v| (i, v)))
            else {
                return finding(format!(
                    "no condition of {label} can be solved for {}",
                    x.name()
                ));
            };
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
            plain(Value::Conditions(out, keep.clone()))
        }
        First::Solves(label) => {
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
        First::Leading {
            quantity,
            of: label,
            parameter,
            target,
        } => {
            let eqs = eqs_of(&env.value(label)?)?;
            let e = super::limits::leading(&eqs, *quantity, *parameter, *target, ctx)?;
            plain(Value::Eqs(vec![e]))
        }
        First::Period { of: label, name } => {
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
            let name = declared(name.name(), ctx)?;
            plain(Value::Eqs(vec![ctx.reduce(&Expr::symbol(name).sub(&d))]))
        }
        First::Constant {
            constant: cs,
            of: label,
            along: profile,
        } => {
            let Value::Profile(cf, cond) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let eqs = eqs_of(&env.value(label)?)?;
            let cs = *cs;
            let c = cs.name();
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
        First::SolveSquare {
            scale,
            of: label,
            along: profile,
        } => {
            let Value::Profile(cf, cond) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let e = &env.one_equation(label)?;
            let name = scale.name();
            let scale = declared(name, ctx)?;
            match cond.or_else(|| solves(&cf, e, Some(scale), ctx, env.angle).ok().flatten()) {
                Some(c) => plain(Value::Eqs(vec![c])),
                None => finding(format!("no {name} makes {profile} solve {label}")),
            }
        }
        First::IntegratePeriod {
            density,
            profile,
            result,
            half_length,
            twist_change,
        } => {
            let Value::Profile(cf, _) = env.value(profile)? else {
                return lim(format!("{profile} is not a profile"));
            };
            let eqs = eqs_of(&env.value(density)?)?;
            let (_, h) = density_of(&eqs, &density.to_string(), ctx)?;
            let names = [
                declared(result.name(), ctx)?,
                declared(half_length.name(), ctx)?,
                declared(twist_change.name(), ctx)?,
            ];
            let e = energy_over_period(&h, &cf, names[1], names[2], ctx, env.angle)?;
            plain(Value::Eqs(vec![
                ctx.reduce(&Expr::symbol(names[0]).sub(&e)),
            ]))
        }
        First::IntegrateUntwisted {
            density,
            half_length,
            result,
        } => {
            let eqs = eqs_of(&env.value(density)?)?;
            let (_, h) = density_of(&eqs, &density.to_string(), ctx)?;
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
            let two_l = Expr::symbol(declared(half_length.name(), ctx)?).scale(&q(2, 1));
            plain(Value::Eqs(vec![ctx.reduce(
                &Expr::symbol(declared(result.name(), ctx)?).sub(&h0.mul(&two_l)),
            )]))
        }
        First::PositiveRoot { of: label, unknown } => {
            let e = &env.one_equation(label)?;
            plain(positive_root_claim(e, declared(unknown.name(), ctx)?, ctx)?)
        }
        First::Compatible {
            families,
            frame,
            assumptions,
        } => plain(super::compat::compatible_claim(
            families,
            frame,
            assumptions,
            &env.values,
            ctx,
            env.angle,
        )?),
        First::PositiveDefinite {
            constant,
            of: label,
            variables: (x, y),
        } => {
            let eqs = eqs_of(&env.value(label)?)?;
            let value = solve_from(&eqs, *constant, 1, ctx)
                .ok_or(format!("{label} cannot be solved for {}", constant.name()))?;
            let vars = (declared(x.name(), ctx)?, declared(y.name(), ctx)?);
            plain(super::compat::positive_definite_claim(&value, vars, ctx)?)
        }
        First::Inequality(points) => plain(super::compat::inequality_claim(
            entry,
            points,
            &env.values,
            ctx,
        )?),
    }
}

fn then(op: &Then, v: Value, env: &Env) -> Result<Value, StepError> {
    let ctx = env.ctx;
    let eqs = eqs_of(&v)?;
    match op {
        Then::Substitute(subs) => Ok(Value::Eqs(
            eqs.iter()
                .map(|e| env.substitute_all(e, subs))
                .collect::<Result<_, _>>()?,
        )),
        Then::DivideBy(d) => Ok(Value::Eqs(
            eqs.iter()
                .map(|e| {
                    ctx.divide_exact(e, d).ok_or_else(|| {
                        StepError::Finding(format!(
                            "{} does not divide the equation",
                            print::plain(d)
                        ))
                    })
                })
                .collect::<Result<_, _>>()?,
        )),
        Then::Square(x) => {
            let x = *x;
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
        Then::SolveFor(x) => {
            let x = *x;
            let value =
                solve_from(&eqs, x, 1, ctx).ok_or(StepError::Finding(format!(
                    "the equation cannot be solved for {}: it is not linear in it with an invertible coefficient",
                    x.name()
                )))?;
            Ok(Value::Eqs(vec![ctx.reduce(&Expr::symbol(x).sub(&value))]))
        }
        Then::Fit(_) => Ok(Value::Eqs(eqs)),
        Then::EliminatePower {
            symbol: x,
            power,
            with: label,
        } => {
            let (x, power) = (*x, *power);
            let z = Sym::new(&format!("{}_pow{power}", x.name()));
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
        Then::ClearDenominators => Ok(Value::Eqs(
            eqs.iter()
                .map(|e| Expr::from_poly(e.numerator().clone()))
                .collect(),
        )),
    }
}
