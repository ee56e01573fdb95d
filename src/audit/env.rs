//! The view a step runs in: its predecessors' values by label (or one equation of them),
//! the ledger's definitions and the one the step runs `on`, and substitution of a typed
//! substitution list into an equation.

use super::solve::*;
use super::step::*;
use super::value::*;
use crate::algebra::{Context, Expr, Sym};
use std::collections::BTreeMap;

/// What a step's operations read.
pub(crate) struct Env<'a> {
    pub(crate) ctx: &'a Context,
    pub(crate) angle: Sym,
    pub(crate) values: Values<'a>,
    pub(crate) printed: &'a BTreeMap<String, Value>,
    pub(crate) defs: &'a BTreeMap<String, Vec<Subst>>,
    pub(crate) on: Option<&'a str>,
}

impl Env<'_> {
    pub(crate) fn value(&self, r: &LabelRef) -> Result<Value, String> {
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
    pub(crate) fn one_equation(&self, r: &LabelRef) -> Result<Expr, StepError> {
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

    pub(crate) fn apply_on_value(&self, v: Value) -> Result<Value, String> {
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

    pub(crate) fn substitute_all(&self, e: &Expr, subs: &[Subst]) -> Result<Expr, String> {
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
