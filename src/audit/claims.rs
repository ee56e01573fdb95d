//! Claims decided on a rational grid: a positive root of a quadratic in a square.

use super::value::*;
use crate::algebra::{Context, Expr, Poly, Q, Sym, q};
use crate::rod::first_principles::{self};
use num_traits::{One, Signed, Zero};

// ---------------------------------------------------------------- claims

/// The claim that a quadratic in X = x² has a positive root at every sampled (a, b), a < 1,
/// b > 0 (the model's stiffness ratios). Another symbol with the dimension of x may occur:
/// it sets the unit of length and is taken as 1.
pub(crate) fn positive_root_claim(e: &Expr, x: Sym, ctx: &Context) -> Result<Value, String> {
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

pub(crate) fn positive_root_exists(a: &Q, b: &Q, c: &Q) -> bool {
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
