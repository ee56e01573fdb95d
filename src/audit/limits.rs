//! Leading asymptotics of a quantity in a parameter: `leading Y of LABEL as X -> 0|1`.
//!
//! The entry's equation is solved for Y = f, and f = P/Q is replaced by the ratio of the
//! leading terms of P and Q:
//!
//! * X → 0 for a constant X that no declared root, logarithm or relation hides: the term of
//!   lowest power in X (exact: P and Q are polynomials in X);
//! * the declared modulus m → 0: K(m), E(m) → π/2 (a declared `pi`) and m′ → 1, each
//!   with relative corrections O(m²) (DLMF 19.5.1, 19.5.2), then the lowest power of m;
//! * the modulus m → 1: K(m) → ln(4/m′) (a declared `log L = 4/mp`), E(m) → 1 and m → 1,
//!   with relative corrections O(m′² ln(1/m′)) (DLMF 19.12.1, 19.12.2), then the lowest
//!   power of m′ and in it the highest power of L (the next power of L is a relative
//!   correction of O(1/L)).
//!
//! Replacing K, E, m by their limits is exact at leading order only if the leading terms do
//! not cancel: the lowest power left must be below the lowest power of P (or Q) before the
//! replacement plus 2, the order of the corrections; otherwise the step cannot be carried
//! out (a ledger error: more terms of the expansions would be needed).

use super::solve::solve_from;
use super::value::StepError;
use crate::algebra::{Context, Expr, Poly, Sym};

fn lim<T>(m: impl Into<String>) -> Result<T, StepError> {
    Err(StepError::Limitation(m.into()))
}

pub(crate) use super::step::Target;

/// `Y = leading part of f` for the entry's equations `eqs` solved for `y`.
pub(crate) fn leading(
    eqs: &[Expr],
    y: Sym,
    x: Sym,
    target: Target,
    ctx: &Context,
) -> Result<Expr, StepError> {
    let Some(f) = solve_from(eqs, y, 1, ctx) else {
        return lim(format!(
            "the entry gives no equation linear in {} with an invertible coefficient",
            y.name()
        ));
    };
    if f.contains(y) {
        return lim(format!("{} occurs on both sides", y.name()));
    }
    let modulus = ctx.modulus();
    let is_modulus = modulus == Some(x);
    let mp = if is_modulus {
        complementary(ctx, x)
    } else {
        None
    };
    // symbols whose value hides x: roots, logarithms, relations
    let hidden = ctx
        .roots()
        .iter()
        .map(|r| (r.sym, r.radicand.clone()))
        .chain(ctx.logs().iter().cloned())
        .chain(ctx.relations().iter().cloned())
        .filter(|(s, _)| f.contains(*s) && Some(*s) != mp)
        .find_map(|(s, v)| {
            // as m → 1 the expansion is in m′: what hides m′ hides the limit too, except
            // the logarithm ln(4/m′) the expansion itself uses
            let of_mp = target == Target::One
                && mp.is_some_and(|mp| v.contains(mp))
                && !is_four_over(ctx, &v, mp);
            if v.contains(x) {
                Some((s, x))
            } else if of_mp {
                mp.map(|mp| (s, mp))
            } else {
                None
            }
        });
    if let Some((h, by)) = hidden {
        return lim(format!(
            "{} depends on {} through its declaration: write it out before taking the limit",
            h.name(),
            by.name()
        ));
    }
    let num = f.numerator().clone();
    let den = f.denominator_poly();
    let (num, den, small, log) = match (target, is_modulus) {
        (Target::Zero, false) => (num, den, x, None),
        (Target::One, false) => {
            return lim(format!(
                "a limit {} → 1 is taken only for the declared modulus",
                x.name()
            ));
        }
        (Target::Zero, true) => {
            let pi = ctx.pi();
            if !ctx.is_known(pi) {
                return lim(
                    "K(m) and E(m) tend to π/2 as m → 0: declare the constant pi (or name π with `declare pi NAME`)",
                );
            }
            let half_pi = Poly::symbol(pi).scale(&crate::algebra::q(1, 2));
            let (big_k, big_e) = ctx.complete_integrals();
            let mut subs = vec![(big_k, half_pi.clone()), (big_e, half_pi)];
            if let Some(mp) = complementary(ctx, x) {
                subs.push((mp, Poly::int(1)));
            }
            let r = |p: &Poly| check_cancel(p, &subs, x);
            (r(&num)?, r(&den)?, x, None)
        }
        (Target::One, true) => {
            let Some(mp) = complementary(ctx, x) else {
                return lim(format!(
                    "as {m} → 1 the expansion is in the complementary modulus: declare it, as `declare relation mp^2 = 1 - {m}^2`",
                    m = x.name()
                ));
            };
            let l = ctx
                .logs()
                .iter()
                .find(|(_, a)| is_four_over(ctx, a, Some(mp)))
                .map(|(s, _)| *s);
            let (big_k, big_e) = ctx.complete_integrals();
            let uses_k = f.contains(big_k);
            let subs_k = match (l, uses_k) {
                (Some(l), _) => Some(Poly::symbol(l)),
                (None, false) => None,
                (None, true) => {
                    return lim(format!(
                        "K({m}) grows like ln(4/{mp}) as {m} → 1: declare that logarithm, as `declare log L = 4/{mp}`",
                        m = x.name(),
                        mp = mp.name()
                    ));
                }
            };
            let mut subs = vec![(big_e, Poly::int(1)), (x, Poly::int(1))];
            if let Some(k) = subs_k {
                subs.push((big_k, k));
            }
            // in powers of m′: m^k = m^(k mod 2) (1 − m′²)^(k div 2), then the odd m → 1
            let r = |p: &Poly| check_cancel(&in_complementary(p, x, mp), &subs, mp);
            (r(&num)?, r(&den)?, mp, l)
        }
    };
    let (jn, cn) = lowest(&num, small, log);
    let (jd, cd) = lowest(&den, small, log);
    let (Some(cn), Some(cd)) = (cn, cd) else {
        return lim("the quantity vanishes identically at leading order");
    };
    let power = jn as i64 - jd as i64;
    let xs = Expr::symbol(small);
    let scale = if power >= 0 {
        xs.pow(power as u32)
    } else {
        match Expr::int(1).div(&xs.pow(power.unsigned_abs() as u32), &ctx.nonzero) {
            Ok(v) => v,
            Err(_) => {
                return lim(format!(
                    "the leading term divides by {}, which is not declared nonzero",
                    small.name()
                ));
            }
        }
    };
    let ratio = match Expr::from_poly(cn).div(&Expr::from_poly(cd), &ctx.nonzero) {
        Ok(v) => v,
        Err(_) => return lim("the leading coefficient of the denominator is not declared nonzero"),
    };
    Ok(ctx.reduce(&Expr::symbol(y).sub(&ratio.mul(&scale))))
}

/// `p` with every even power of `x` written in `xp` (x² = 1 − xp²).
fn in_complementary(p: &Poly, x: Sym, xp: Sym) -> Poly {
    let one_minus = Poly::int(1).sub(&Poly::symbol(xp).pow(2));
    let mut out = Poly::zero();
    for (k, c) in p.coefficients_in(x).iter().enumerate() {
        let k = k as u32;
        out = out.add(
            &c.mul(&one_minus.pow(k / 2))
                .mul(&Poly::symbol(x).pow(k % 2)),
        );
    }
    out
}

/// Whether `v` is 4/m′ (the argument of K's logarithm as m → 1).
fn is_four_over(ctx: &Context, v: &Expr, mp: Option<Sym>) -> bool {
    let Some(mp) = mp else { return false };
    Expr::int(4)
        .div(&Expr::symbol(mp), &ctx.nonzero)
        .is_ok_and(|fo| ctx.reduce(&v.sub(&fo)).is_zero())
}

/// The complementary modulus: a symbol x′ with the declared relation x′² = 1 − x².
fn complementary(ctx: &Context, x: Sym) -> Option<Sym> {
    let target = Expr::int(1).sub(&Expr::symbol(x).pow(2));
    ctx.relations()
        .iter()
        .find(|(_, rhs)| ctx.reduce(&rhs.sub(&target)).is_zero())
        .map(|(s, _)| *s)
}

/// `p` with the limits substituted, refused where the leading terms cancel to the order of
/// the corrections (2 in `small`).
fn check_cancel(p: &Poly, subs: &[(Sym, Poly)], small: Sym) -> Result<Poly, StepError> {
    let before = low_power(p, small);
    let mut out = p.clone();
    for (s, v) in subs {
        out = out.substitute(*s, v);
    }
    let after = low_power(&out, small);
    match (before, after) {
        (_, None) => lim("the leading terms cancel: more terms of the expansions are needed"),
        (Some(b), Some(a)) if a >= b + 2 => lim(
            "the leading terms cancel to the order of the corrections: more terms of the expansions are needed",
        ),
        _ => Ok(out),
    }
}

/// The lowest power of `x` with a nonzero coefficient.
fn low_power(p: &Poly, x: Sym) -> Option<u32> {
    p.coefficients_in(x)
        .iter()
        .position(|c| !c.is_zero())
        .map(|k| k as u32)
}

/// The lowest power of `x` and its coefficient (in it, the top power of `log` alone).
fn lowest(p: &Poly, x: Sym, log: Option<Sym>) -> (u32, Option<Poly>) {
    let cs = p.coefficients_in(x);
    let Some(j) = cs.iter().position(|c| !c.is_zero()) else {
        return (0, None);
    };
    let c = cs[j].clone();
    let c = match log {
        Some(l) => {
            let by_l = c.coefficients_in(l);
            let top = by_l.len() - 1;
            by_l[top].mul(&Poly::symbol(l).pow(top as u32))
        }
        None => c,
    };
    (j as u32, Some(c))
}
