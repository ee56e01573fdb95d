//! Solving an equation for a symbol (or a power of it) and substituting a value together
//! with its arc-length derivatives, shared by the operations and the compatibility check.

use super::value::Value;
use crate::algebra::{Context, Expr, Kind, Sym, print};
use std::collections::BTreeMap;

/// The pieces of `s` between `sep` outside brackets, blank pieces dropped.
pub(crate) fn split_top(s: &str, sep: char) -> Vec<&str> {
    super::grammar::split_top_level(s, sep)
        .into_iter()
        .filter(|p| !p.trim().is_empty())
        .collect()
}

pub(crate) fn eqs_of(v: &Value) -> Result<Vec<Expr>, String> {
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
