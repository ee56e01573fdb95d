//! Solving an equation for a symbol (or a power of it) and substituting a value together
//! with its arc-length derivatives, shared by the operations and the compatibility check.

use super::value::Value;
use crate::algebra::{Context, Expr, Kind, Sym, print};
use std::collections::BTreeMap;

/// The pieces of `s` between `sep` outside brackets, blank pieces dropped.
pub(crate) fn split_top(s: &str, sep: char) -> Vec<&str> {
    crate::algebra::parser::split_top_level(s, sep)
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

/// Set the twist angle to a constant: `value` (the right side of `ANGLE = value`, in the
/// ledger's syntax) must be a multiple of π/2 written `0`, `pi/2`, `-pi`, `3*pi/2`, …, so
/// that its sine and cosine are exact (0 or ±1); the angle's jets become 0 (a constant
/// profile) and a bare occurrence of the angle the value itself, which needs a declared
/// `pi` unless the value is 0.
pub(crate) fn substitute_constant_angle(
    e: &Expr,
    angle: Sym,
    value: &str,
    ctx: &Context,
) -> Result<Expr, String> {
    let v = value.trim();
    let quarter = quarter_turns(v, ctx.pi().name()).ok_or_else(|| {
        format!(
            "`{} = {v}`: a constant angle is a multiple of pi/2 (0, pi/2, pi, -pi/2, 3*pi/2, …), whose sine and cosine are exact",
            angle.name()
        )
    })?;
    let (sin, cos) = match quarter.rem_euclid(4) {
        0 => (0, 1),
        1 => (1, 0),
        2 => (0, -1),
        _ => (-1, 0),
    };
    let (s, c) = ctx
        .sin_cos(angle)
        .ok_or_else(|| format!("`{}` is not the twist angle", angle.name()))?;
    let mut out = e.clone();
    let mut targets: Vec<(Sym, Expr)> = vec![(s, Expr::int(sin)), (c, Expr::int(cos))];
    for sym in e.symbols() {
        if let Some(Kind::Jet { base, .. }) = ctx.kind(sym)
            && base == angle
        {
            targets.push((sym, Expr::zero()));
        }
    }
    if e.contains(angle) {
        let bare = if quarter == 0 {
            Expr::zero()
        } else {
            crate::algebra::parse(v, ctx).map_err(|err| {
                format!(
                    "`{} = {v}`: the angle occurs bare and its value cannot be read: {err}",
                    angle.name()
                )
            })?
        };
        targets.push((angle, bare));
    }
    for (t, val) in targets {
        out = out
            .substitute(t, &val, &ctx.nonzero)
            .map_err(|e| format!("division by {}", print::poly_plain(&e.0)))?;
    }
    Ok(ctx.reduce(&out))
}

/// The number of quarter turns in `0`, `pi`, `-pi`, `pi/2`, `3*pi/2`, `-3*pi/2`, `2*pi`, …
/// (None for anything else).
pub(crate) fn quarter_turns(v: &str, pi: &str) -> Option<i64> {
    let v: String = v.chars().filter(|c| !c.is_whitespace()).collect();
    if v == "0" {
        return Some(0);
    }
    let (sign, body) = match v.strip_prefix('-') {
        Some(b) => (-1, b),
        None => (1, v.as_str()),
    };
    let (num, den) = match body.split_once('/') {
        Some((n, d)) => (n, d.parse::<i64>().ok()?),
        None => (body, 1),
    };
    let k: i64 = if num == pi {
        1
    } else {
        num.strip_suffix(pi)?.strip_suffix('*')?.parse().ok()?
    };
    match den {
        1 => Some(sign * 2 * k),
        2 => Some(sign * k),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::quarter_turns;

    #[test]
    fn multiples_of_a_quarter_turn_are_read_and_others_refused() {
        assert_eq!(quarter_turns("0", "pi"), Some(0));
        assert_eq!(quarter_turns("pi/2", "pi"), Some(1));
        assert_eq!(quarter_turns("- pi", "pi"), Some(-2));
        assert_eq!(quarter_turns("3*pi/2", "pi"), Some(3));
        assert_eq!(quarter_turns("2*pi", "pi"), Some(4));
        assert_eq!(quarter_turns("pi/4", "pi"), None);
        assert_eq!(quarter_turns("1", "pi"), None);
        assert_eq!(quarter_turns("x*pi", "pi"), None);
    }
}
