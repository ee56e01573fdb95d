//! Whether two equations `e₁ = 0` and `e₂ = 0` are the same up to a nonzero factor — a
//! rational times powers of declared-nonzero quantities — and which factor.

use super::context::Context;
use super::expr::Expr;
use super::poly::Q;
use std::collections::BTreeMap;

/// `Some(λ)` with `e1 = λ·e2` (modulo the relations) when λ is a nonzero rational times
/// a product of integer powers of declared-nonzero factors; `None` otherwise.
pub fn proportionality(e1: &Expr, e2: &Expr, ctx: &Context) -> Option<Expr> {
    let (a, b) = (ctx.reduce(e1), ctx.reduce(e2));
    match (a.is_zero(), b.is_zero()) {
        (true, true) => return Some(Expr::int(1)),
        (true, false) | (false, true) => return None,
        _ => {}
    }
    let (ra, ea) = ctx.nonzero.strip(a.numerator());
    let (rb, eb) = ctx.nonzero.strip(b.numerator());
    let (_, la) = ra.leading_term()?;
    let (mb, lb) = rb.leading_term()?;
    let c: Q = la / lb;
    if ra.leading_term().map(|t| t.0) != Some(mb) || !ra.sub(&rb.scale(&c)).is_zero() {
        return None;
    }
    // λ = c · Π f^(ea − eb) · den(b)/den(a)
    let mut exps: BTreeMap<_, i64> = BTreeMap::new();
    for (f, k) in ea {
        *exps.entry(f).or_insert(0) += k as i64;
    }
    for (f, k) in eb {
        *exps.entry(f).or_insert(0) -= k as i64;
    }
    for (f, k) in b.denominator() {
        *exps.entry(*f).or_insert(0) += *k as i64;
    }
    for (f, k) in a.denominator() {
        *exps.entry(*f).or_insert(0) -= *k as i64;
    }
    let mut num = Expr::rational(c);
    let mut den = BTreeMap::new();
    for (f, k) in exps {
        if k > 0 {
            num = num.mul(&Expr::from_poly(f.poly()).pow(k as u32));
        } else if k < 0 {
            den.insert(f, (-k) as u32);
        }
    }
    let lambda = num.mul(&Expr::from_parts(super::poly::Poly::int(1), den));
    debug_assert!(!lambda.is_zero());
    Some(lambda)
}

/// Whether `e1 = 0` and `e2 = 0` say the same thing up to a nonzero factor.
pub fn equivalent(e1: &Expr, e2: &Expr, ctx: &Context) -> bool {
    proportionality(e1, e2, ctx).is_some()
}
