//! The resultant of two polynomials with respect to one variable: the determinant of their
//! Sylvester matrix, computed fraction-free by Bareiss elimination (Bareiss 1968; Cohen,
//! *A Course in Computational Algebraic Number Theory*, §2.2.3). It vanishes exactly when
//! the two share a root in that variable (or both leading coefficients vanish).

use super::context::Context;
use super::error::AlgebraError;
use super::expr::Expr;
use super::poly::Poly;
use super::symbol::Sym;

/// Determinant of a square matrix of polynomials by fraction-free elimination.
pub fn determinant(mut m: Vec<Vec<Poly>>) -> Poly {
    let n = m.len();
    if n == 0 {
        return Poly::int(1);
    }
    let mut sign = 1;
    let mut prev = Poly::int(1);
    for k in 0..n - 1 {
        if m[k][k].is_zero() {
            match (k + 1..n).find(|&r| !m[r][k].is_zero()) {
                Some(r) => {
                    m.swap(k, r);
                    sign = -sign;
                }
                None => return Poly::zero(),
            }
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let num = m[i][j].mul(&m[k][k]).sub(&m[i][k].mul(&m[k][j]));
                m[i][j] = num.div_exact(&prev).expect("Bareiss division is exact");
            }
            m[i][k] = Poly::zero();
        }
        prev = m[k][k].clone();
    }
    let d = m[n - 1][n - 1].clone();
    if sign < 0 { d.neg() } else { d }
}

/// Res_x(p, q) of the numerators of `p` and `q` (their denominators, products of nonzero
/// factors, only change it by a nonzero factor), reduced modulo the context's relations.
pub fn resultant(p: &Expr, q: &Expr, x: Sym, ctx: &Context) -> Result<Expr, AlgebraError> {
    for e in [p, q] {
        if e.denominator().keys().any(|f| f.poly().contains(x)) {
            return Err(AlgebraError::WrongShape {
                operation: format!("eliminate {}", x.name()),
                needed: format!("free of {} in its denominator", x.name()),
            });
        }
    }
    let a = p.numerator().coefficients_in(x);
    let b = q.numerator().coefficients_in(x);
    let (m, n) = (a.len() - 1, b.len() - 1);
    if p.numerator().is_zero() || q.numerator().is_zero() {
        return Ok(Expr::zero());
    }
    if m == 0 && n == 0 {
        return Ok(Expr::int(1));
    }
    let size = m + n;
    let mut rows = Vec::with_capacity(size);
    for i in 0..n {
        let mut row = vec![Poly::zero(); size];
        for (k, c) in a.iter().rev().enumerate() {
            row[i + k] = c.clone();
        }
        rows.push(row);
    }
    for i in 0..m {
        let mut row = vec![Poly::zero(); size];
        for (k, c) in b.iter().rev().enumerate() {
            row[i + k] = c.clone();
        }
        rows.push(row);
    }
    Ok(ctx.reduce(&Expr::from_poly(determinant(rows))))
}
