//! Trigonometric polynomials in one angle φ: multiple angles sin nφ, cos nφ as polynomials in
//! sin φ and cos φ (Chebyshev / de Moivre), the conversion to multiple-angle (Fourier) form
//! and back, rewriting an even form as a polynomial in cos 2φ or in sin²φ, and ∫ … dφ.

use super::context::Context;
use super::error::AlgebraError;
use super::expr::Expr;
use super::poly::{Poly, Q, q};
use super::symbol::Sym;
use num_bigint::BigInt;
use num_traits::One;
use std::collections::BTreeMap;

fn binomial(n: u32, k: u32) -> BigInt {
    let mut r = BigInt::one();
    for i in 0..k {
        r = r * BigInt::from(n - i) / BigInt::from(i + 1);
    }
    r
}

/// `Some((n, φ))` if `e` is `n·φ` for an integer `n` and a declared angle `φ`.
pub fn as_angle_multiple(e: &Expr, ctx: &Context) -> Option<(i64, Sym)> {
    if !e.denominator().is_empty() || e.numerator().len() != 1 {
        return None;
    }
    let (m, c) = e.numerator().terms().next()?;
    if m.len() != 1 || m[0].1 != 1 || !c.is_integer() {
        return None;
    }
    let angle = m[0].0;
    ctx.sin_cos(angle)?;
    let n: i64 = c.to_integer().try_into().ok()?;
    Some((n, angle))
}

fn de_moivre(n: u32, angle: Sym, ctx: &Context, want_sin: bool) -> Expr {
    let (s, c) = ctx.sin_cos(angle).expect("declared angle");
    de_moivre_in(n, s, c, ctx, want_sin)
}

/// sin nθ (`want_sin`) or cos nθ as a polynomial in the symbols `s` = sin θ, `c` = cos θ
/// (n ≥ 0), reduced modulo the context's relations.
pub fn de_moivre_in(n: u32, s: Sym, c: Sym, ctx: &Context, want_sin: bool) -> Expr {
    let mut p = Poly::zero();
    for k in 0..=n {
        let odd = k % 2 == 1;
        if odd != want_sin {
            continue;
        }
        let sign = if (k / 2) % 2 == 0 { 1 } else { -1 };
        let coeff = Q::from_integer(binomial(n, k) * BigInt::from(sign));
        let mut mono = Vec::new();
        // monomials are sorted by symbol handle
        let mut pairs = vec![(s, k), (c, n - k)];
        pairs.retain(|&(_, e)| e > 0);
        pairs.sort();
        mono.extend(pairs);
        p = p.add(&Poly::monomial(mono, coeff));
    }
    ctx.reduce(&Expr::from_poly(p))
}

/// sin(nφ) as a reduced polynomial in sin φ, cos φ.
pub fn sin_multiple(n: i64, angle: Sym, ctx: &Context) -> Expr {
    let e = de_moivre(n.unsigned_abs() as u32, angle, ctx, true);
    if n < 0 { e.neg() } else { e }
}

/// cos(nφ) as a reduced polynomial in sin φ, cos φ.
pub fn cos_multiple(n: i64, angle: Sym, ctx: &Context) -> Expr {
    de_moivre(n.unsigned_abs() as u32, angle, ctx, false)
}

/// A trigonometric form in multiple angles: `(n, true)` ↦ coefficient of sin nφ,
/// `(n, false)` ↦ coefficient of cos nφ (n = 0 is the constant term).
pub type Fourier = BTreeMap<(u32, bool), Expr>;

fn fourier_add(f: &mut Fourier, key: (u32, bool), c: Expr) {
    if key == (0, true) || c.is_zero() {
        return;
    }
    let slot = f.entry(key).or_insert_with(Expr::zero);
    *slot = slot.add(&c);
    if slot.is_zero() {
        f.remove(&key);
    }
}

/// Multiply a Fourier form by sin φ (`by_sin`) or cos φ, with the product formulas.
fn times_sin_or_cos(f: &Fourier, by_sin: bool) -> Fourier {
    let half = Q::new(1.into(), 2.into());
    let mut out = Fourier::new();
    for (&(n, is_sin), c) in f {
        let c = c.scale(&half);
        // sin nφ with negative n is −sin |n|φ; cos is even.
        let mut put = |k: i64, want_sin: bool, sign: i64| {
            let (kk, s) = if k < 0 {
                (k.unsigned_abs() as u32, if want_sin { -sign } else { sign })
            } else {
                (k as u32, sign)
            };
            fourier_add(&mut out, (kk, want_sin), c.scale(&q(s, 1)));
        };
        let n = n as i64;
        match (by_sin, is_sin) {
            // sinφ cos nφ = [sin(n+1)φ − sin(n−1)φ]/2
            (true, false) => {
                put(n + 1, true, 1);
                put(n - 1, true, -1);
            }
            // sinφ sin nφ = [cos(n−1)φ − cos(n+1)φ]/2
            (true, true) => {
                put(n - 1, false, 1);
                put(n + 1, false, -1);
            }
            // cosφ cos nφ = [cos(n+1)φ + cos(n−1)φ]/2
            (false, false) => {
                put(n + 1, false, 1);
                put(n - 1, false, 1);
            }
            // cosφ sin nφ = [sin(n+1)φ + sin(n−1)φ]/2
            (false, true) => {
                put(n + 1, true, 1);
                put(n - 1, true, 1);
            }
        }
    }
    out
}

/// The multiple-angle form of `e` in the angle `angle` (coefficients free of φ).
pub fn to_fourier(e: &Expr, angle: Sym, ctx: &Context) -> Fourier {
    let (s, c) = ctx.sin_cos(angle).expect("declared angle");
    let e = ctx.reduce(e);
    let mut cache: BTreeMap<(u32, u32), Fourier> = BTreeMap::new();
    let mut out = Fourier::new();
    let by_s = e.coefficients_in(s);
    for (j, cs) in by_s.iter().enumerate() {
        for (k, coeff) in cs.coefficients_in(c).iter().enumerate() {
            if coeff.is_zero() {
                continue;
            }
            let key = (j as u32, k as u32);
            let basis = cache.entry(key).or_insert_with(|| {
                let mut f = Fourier::new();
                f.insert((0, false), Expr::int(1));
                for _ in 0..j {
                    f = times_sin_or_cos(&f, true);
                }
                for _ in 0..k {
                    f = times_sin_or_cos(&f, false);
                }
                f
            });
            for (&fk, fc) in basis.iter() {
                fourier_add(&mut out, fk, fc.mul(coeff));
            }
        }
    }
    out
}

/// Back from multiple angles to a reduced polynomial in sin φ, cos φ.
pub fn from_fourier(f: &Fourier, angle: Sym, ctx: &Context) -> Expr {
    let mut acc = Expr::zero();
    for (&(n, is_sin), c) in f {
        let basis = if is_sin {
            sin_multiple(n as i64, angle, ctx)
        } else {
            cos_multiple(n as i64, angle, ctx)
        };
        acc = acc.add(&basis.mul(c));
    }
    ctx.reduce(&acc)
}

/// An antiderivative ∫ e dφ (other symbols held fixed); a constant term c gives c·φ.
pub fn integrate_dangle(e: &Expr, angle: Sym, ctx: &Context) -> Expr {
    let f = to_fourier(e, angle, ctx);
    let mut out = Fourier::new();
    let mut secular = Expr::zero();
    for (&(n, is_sin), c) in &f {
        if n == 0 {
            secular = c.clone();
            continue;
        }
        let inv_n = Q::new(1.into(), BigInt::from(n));
        if is_sin {
            fourier_add(&mut out, (n, false), c.scale(&(-inv_n)));
        } else {
            fourier_add(&mut out, (n, true), c.scale(&inv_n));
        }
    }
    from_fourier(&out, angle, ctx).add(&secular.mul(&Expr::symbol(angle)))
}

fn even_in_sin(
    e: &Expr,
    angle: Sym,
    ctx: &Context,
    operation: &str,
) -> Result<Vec<Expr>, AlgebraError> {
    let (s, c) = ctx.sin_cos(angle).expect("declared angle");
    let e = ctx.reduce(e);
    let shape = || AlgebraError::WrongShape {
        operation: operation.to_string(),
        needed: format!(
            "even in {0} and free of cos({0}) after reduction (invariant under φ → −φ and φ → φ + π)",
            angle.name()
        ),
    };
    if e.contains(c) {
        return Err(shape());
    }
    let by_s = e.coefficients_in(s);
    let mut out = Vec::new();
    for (j, coeff) in by_s.iter().enumerate() {
        if j % 2 == 1 {
            if !coeff.is_zero() {
                return Err(shape());
            }
            continue;
        }
        out.push(coeff.clone());
    }
    Ok(out)
}

/// Coefficients of `e` as a polynomial in sin²φ (element j multiplies sin^{2j} φ).
pub fn in_sin_squared(e: &Expr, angle: Sym, ctx: &Context) -> Result<Vec<Expr>, AlgebraError> {
    even_in_sin(e, angle, ctx, "rewrite as a polynomial in sin²φ")
}

/// Coefficients of `e` as a polynomial in cos 2φ (element j multiplies cos^j 2φ), using
/// sin²φ = (1 − cos 2φ)/2.
pub fn in_cos_2angle(e: &Expr, angle: Sym, ctx: &Context) -> Result<Vec<Expr>, AlgebraError> {
    let by_s2 = even_in_sin(e, angle, ctx, "rewrite as a polynomial in cos 2φ")?;
    let mut out = vec![Expr::zero(); by_s2.len().max(1)];
    for (j, coeff) in by_s2.iter().enumerate() {
        let j = j as u32;
        // ((1 − x)/2)^j = Σ_i C(j,i) (−1)^i x^i / 2^j
        for i in 0..=j {
            let sign = if i % 2 == 0 { 1 } else { -1 };
            let c = Q::new(
                binomial(j, i) * BigInt::from(sign),
                num_traits::pow(BigInt::from(2), j as usize),
            );
            out[i as usize] = out[i as usize].add(&coeff.scale(&c));
        }
    }
    while out.len() > 1 && out.last().is_some_and(|c| c.is_zero()) {
        out.pop();
    }
    Ok(out)
}
