//! Claims decided on a rational grid: a positive root of a quadratic in a square.

use super::step::Condition;
use super::value::*;
use crate::algebra::{Context, Expr, Poly, Q, Sym, q};
use num_traits::{One, Signed, Zero};

// ---------------------------------------------------------------- claims

/// The most points a sampled claim's grid may have.
pub const MAX_SAMPLE_POINTS: usize = 20_000;

/// The sample values of each conditioned symbol, in the order the domain names them: below
/// an upper bound c, c − 2, c − 1.9, …, c − 0.1; above a lower bound c, c + 0.05, …, c + 3;
/// between two bounds, 20 interior points evenly spaced.
pub(crate) fn sample_grid(domain: &[Condition]) -> Result<Vec<(Sym, Vec<Q>)>, String> {
    let mut syms: Vec<Sym> = Vec::new();
    for c in domain {
        if !syms.contains(&c.symbol) {
            syms.push(c.symbol);
        }
    }
    let mut grid = Vec::new();
    let mut points: usize = 1;
    for x in syms {
        let lo = domain.iter().find(|c| c.symbol == x && c.above);
        let hi = domain.iter().find(|c| c.symbol == x && !c.above);
        let values: Vec<Q> = match (lo, hi) {
            (Some(lo), Some(hi)) => {
                if lo.bound >= hi.bound {
                    return Err(format!("the domain {lo} {hi} is empty"));
                }
                let w = &hi.bound - &lo.bound;
                (1..=20).map(|k| &lo.bound + &w * q(k, 21)).collect()
            }
            (Some(lo), None) => (1..=60).map(|k| &lo.bound + q(k, 20)).collect(),
            (None, Some(hi)) => (1..=20).rev().map(|k| &hi.bound - q(k, 10)).collect(),
            (None, None) => continue,
        };
        points = points.saturating_mul(values.len());
        grid.push((x, values));
    }
    if points > MAX_SAMPLE_POINTS {
        return Err(format!(
            "the domain's sampling grid has {points} points, past the limit of {MAX_SAMPLE_POINTS}"
        ));
    }
    Ok(grid)
}

/// One point of a sampling grid: each conditioned symbol's value, in the grid's order.
pub(crate) struct GridPoint {
    /// (symbol, value) pairs.
    pub values: Vec<(Sym, Q)>,
}

impl GridPoint {
    /// The point as `a = -1, b = 1/20`.
    pub fn describe(&self) -> String {
        self.values
            .iter()
            .map(|(s, v)| format!("{} = {v}", s.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The values as a map, for exact evaluation.
    pub fn map(&self) -> std::collections::HashMap<Sym, Q> {
        self.values.iter().cloned().collect()
    }
}

/// Every point of a grid, the first symbol varying slowest.
pub(crate) fn grid_points(grid: &[(Sym, Vec<Q>)]) -> impl Iterator<Item = GridPoint> + '_ {
    let mut index = vec![0usize; grid.len()];
    let mut done = grid.iter().any(|g| g.1.is_empty());
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        let point = GridPoint {
            values: grid
                .iter()
                .zip(&index)
                .map(|((s, values), &i)| (*s, values[i].clone()))
                .collect(),
        };
        // advance, the last symbol fastest
        let mut k = grid.len();
        loop {
            if k == 0 {
                done = true;
                break;
            }
            k -= 1;
            index[k] += 1;
            if index[k] < grid[k].1.len() {
                break;
            }
            index[k] = 0;
        }
        Some(point)
    })
}

/// A rational as a short decimal (exact where it terminates), with a true minus sign.
fn short(v: &Q) -> String {
    let f = num_traits::ToPrimitive::to_f64(v).unwrap_or(f64::NAN);
    let t = format!("{}", (f * 1e6).round() / 1e6);
    t.replace('-', "−")
}

/// The claim that a quadratic in X = x² has a positive root at every sampled point of the
/// domain (a grid over the conditioned symbols, `sample_grid`). Another symbol with the
/// dimension of x may occur: it sets the unit of length and is taken as 1.
pub(crate) fn positive_root_claim(
    e: &Expr,
    x: Sym,
    domain: &[Condition],
    ctx: &Context,
) -> Result<Value, String> {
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
    let grid = sample_grid(domain)?;
    let conditioned: Vec<Sym> = grid.iter().map(|g| g.0).collect();
    let mut others: Vec<Sym> = [&alpha, &beta, &gamma]
        .iter()
        .flat_map(|p| p.symbols())
        .filter(|s| !conditioned.contains(s))
        .collect();
    others.sort();
    others.dedup();
    let unit = match others.as_slice() {
        [] => None,
        [u] if ctx.dimension(*u).is_some() && ctx.dimension(*u) == ctx.dimension(x) => Some(*u),
        _ => {
            return Err(format!(
                "the coefficients may involve only the domain's symbols ({}) and one constant with the dimension of {xn} (the unit of length), not {}",
                conditioned
                    .iter()
                    .map(|s| s.name())
                    .collect::<Vec<_>>()
                    .join(", "),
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
    for point in grid_points(&grid) {
        let mut vals = point.map();
        if let Some(u) = unit {
            vals.insert(u, Q::one());
        }
        let at = |p: &Poly| p.eval_exact(&vals).ok_or("a coefficient did not evaluate");
        let (al, be, ga) = (at(&alpha)?, at(&beta)?, at(&gamma)?);
        if !positive_root_exists(&al, &be, &ga) {
            return Ok(Value::Claim {
                truth: false,
                detail: format!(
                    "at {}{unit_note} the quadratic {al}·X² + {be}·X + {ga} in X = {xn}² has no positive root (discriminant {})",
                    point.describe(),
                    &be * &be - q(4, 1) * &al * &ga
                ),
            });
        }
    }
    let ranges = grid
        .iter()
        .map(|(s, v)| match (v.iter().min(), v.iter().max()) {
            (Some(lo), Some(hi)) => format!("{} ∈ [{}, {}]", s.name(), short(lo), short(hi)),
            _ => s.name().to_string(),
        })
        .collect::<Vec<_>>()
        .join(", ");
    Ok(Value::Claim {
        truth: true,
        detail: format!(
            "a positive root {xn}² exists at every sampled {ranges}{}",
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

/// A symbol's name with a bar over it (ā for a).
fn barred(name: &str) -> String {
    match name {
        "a" => "ā".into(),
        "e" => "ē".into(),
        "i" => "ī".into(),
        "o" => "ō".into(),
        "u" => "ū".into(),
        _ => {
            let mut c = name.chars();
            match c.next() {
                Some(first) => format!("{first}\u{304}{}", c.as_str()),
                None => String::new(),
            }
        }
    }
}

/// Whether a polynomial is positive on a claim's domain.
pub(crate) enum Positivity {
    /// Proven: the polynomial in variables positive on the domain, every term positive,
    /// and those variables' definitions.
    Proven(String, String),
    /// A sample point of the domain where it is not positive.
    Refuted(String),
}

/// Decide that `c` is positive on the domain: rewritten in variables positive there
/// (x > l as l + t, x < u as u − t, l < x < u as (l + u t)/(1 + t), the last multiplied
/// by the positive (1 + t)^deg), a polynomial whose terms are all positive is positive —
/// a proof. Otherwise a grid point where `c <= 0` refutes it; with neither, the claim
/// cannot be decided (an error, never a verdict).
pub(crate) fn positive_on(
    c: &Expr,
    domain: &[Condition],
    ctx: &Context,
) -> Result<Positivity, String> {
    if !c.denominator().is_empty() {
        return Err(format!(
            "cannot decide the sign of {}: it has a denominator",
            crate::algebra::print::plain(c)
        ));
    }
    let grid = sample_grid(domain)?;
    let conditioned: Vec<Sym> = grid.iter().map(|g| g.0).collect();
    if let Some(free) = c.symbols().into_iter().find(|s| !conditioned.contains(s)) {
        return Err(format!(
            "cannot decide the sign of {}: {} has no range in the claim's domain (write it after `for`, as {}>0)",
            crate::algebra::print::plain(c),
            free.name(),
            free.name()
        ));
    }
    let mut tmp = ctx.clone();
    let mut e = c.clone();
    let mut how = Vec::new();
    for x in &conditioned {
        let lower = domain.iter().find(|d| d.symbol == *x && d.above);
        let upper = domain.iter().find(|d| d.symbol == *x && !d.above);
        let name = x.name();
        let t = Expr::symbol(tmp.constant(&format!("{name}bar"), 0));
        let bar = barred(name);
        let by = e.coefficients_in(*x);
        let degree = by.len().saturating_sub(1) as u32;
        let (value, homogenise) = match (lower, upper) {
            (Some(lo), None) if lo.bound.is_zero() => continue,
            (Some(lo), None) => {
                how.push(format!("{bar} = {name} − {}", lo.bound));
                (Expr::rational(lo.bound.clone()).add(&t), None)
            }
            (None, Some(hi)) => {
                how.push(format!("{bar} = {} − {name}", hi.bound));
                (Expr::rational(hi.bound.clone()).sub(&t), None)
            }
            (Some(lo), Some(hi)) => {
                how.push(format!(
                    "{name} = ({} + {} {bar})/(1 + {bar}) (times (1 + {bar})^{degree})",
                    lo.bound, hi.bound
                ));
                (
                    Expr::rational(lo.bound.clone()).add(&Expr::rational(hi.bound.clone()).mul(&t)),
                    Some(Expr::int(1).add(&t)),
                )
            }
            (None, None) => continue,
        };
        let mut out = Expr::zero();
        for (j, cj) in by.iter().enumerate() {
            let mut term = cj.mul(&value.pow(j as u32));
            if let Some(h) = &homogenise {
                term = term.mul(&h.pow(degree - j as u32));
            }
            out = out.add(&term);
        }
        e = tmp.reduce(&out);
    }
    let all_positive = !e.is_zero() && e.numerator().terms().all(|(_, q)| q.is_positive());
    if all_positive {
        return Ok(Positivity::Proven(
            crate::algebra::print::plain(&e),
            how.join(", "),
        ));
    }
    // look for a point of the grid where it is not positive
    for point in grid_points(&grid) {
        if let Some(v) = c.eval_exact(&point.map())
            && !v.is_positive()
        {
            return Ok(Positivity::Refuted(format!(
                "{} (value {v})",
                point.describe()
            )));
        }
    }
    Err(format!(
        "cannot decide the sign of {}: positive at every sample point of the domain, but no proof found (not every term is positive in the domain's positive variables)",
        crate::algebra::print::plain(c)
    ))
}
