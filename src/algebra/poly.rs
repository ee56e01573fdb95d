//! Sparse multivariate polynomials over ℚ in named symbols, with exact `BigRational`
//! coefficients (no overflow, ever).
//!
//! A monomial is a list of `(symbol, exponent)` pairs sorted by symbol handle; a polynomial
//! is a map from monomials to non-zero coefficients. Exact division uses the lexicographic
//! order in which the symbol with the smaller handle is the more significant variable.

use super::symbol::Sym;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// An exact rational number.
pub type Q = BigRational;

/// The rational `n/d` (d ≠ 0).
pub fn q(n: i64, d: i64) -> Q {
    Q::new(BigInt::from(n), BigInt::from(d))
}

/// A monomial: `(symbol, exponent ≥ 1)` pairs sorted by symbol.
pub type Monomial = Vec<(Sym, u32)>;

/// A polynomial with rational coefficients.
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Poly {
    terms: BTreeMap<Monomial, Q>,
}

fn mono_mul(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            Ordering::Equal => {
                out.push((a[i].0, a[i].1 + b[j].1));
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

/// `a / b` if `b` divides `a`.
fn mono_div(a: &Monomial, b: &Monomial) -> Option<Monomial> {
    let mut out = a.clone();
    for &(s, e) in b {
        let pos = out.iter().position(|&(t, _)| t == s)?;
        if out[pos].1 < e {
            return None;
        }
        out[pos].1 -= e;
        if out[pos].1 == 0 {
            out.remove(pos);
        }
    }
    Some(out)
}

/// Lexicographic monomial order, smaller symbol handle most significant.
fn lex_cmp(a: &Monomial, b: &Monomial) -> Ordering {
    let (mut i, mut j) = (0, 0);
    loop {
        match (a.get(i), b.get(j)) {
            (None, None) => return Ordering::Equal,
            (Some(_), None) => return Ordering::Greater,
            (None, Some(_)) => return Ordering::Less,
            (Some(&(sa, ea)), Some(&(sb, eb))) => match sa.cmp(&sb) {
                Ordering::Less => return Ordering::Greater,
                Ordering::Greater => return Ordering::Less,
                Ordering::Equal => match ea.cmp(&eb) {
                    Ordering::Equal => {
                        i += 1;
                        j += 1;
                    }
                    other => return other,
                },
            },
        }
    }
}

/// Exponent of `s` in monomial `m`.
pub fn exponent(m: &Monomial, s: Sym) -> u32 {
    m.iter()
        .find(|&&(t, _)| t == s)
        .map(|&(_, e)| e)
        .unwrap_or(0)
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly::default()
    }

    /// The constant `c`.
    pub fn constant(c: Q) -> Poly {
        let mut p = Poly::zero();
        if !c.is_zero() {
            p.terms.insert(Vec::new(), c);
        }
        p
    }

    /// The constant integer `n`.
    pub fn int(n: i64) -> Poly {
        Poly::constant(Q::from_integer(BigInt::from(n)))
    }

    /// The polynomial `s`.
    pub fn symbol(s: Sym) -> Poly {
        Poly::monomial(vec![(s, 1)], Q::one())
    }

    /// The single term `c·m` (m must be sorted, exponents ≥ 1).
    pub fn monomial(m: Monomial, c: Q) -> Poly {
        let mut p = Poly::zero();
        if !c.is_zero() {
            p.terms.insert(m, c);
        }
        p
    }

    /// Terms in internal order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Q)> {
        self.terms.iter()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether this is the empty polynomial (same as `is_zero`).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value if the polynomial is a constant.
    pub fn as_constant(&self) -> Option<Q> {
        match self.terms.len() {
            0 => Some(Q::zero()),
            1 => self.terms.get(&Vec::new()).cloned(),
            _ => None,
        }
    }

    fn add_term(&mut self, m: Monomial, c: Q) {
        if c.is_zero() {
            return;
        }
        match self.terms.entry(m) {
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut o) => {
                *o.get_mut() += c;
                if o.get().is_zero() {
                    o.remove();
                }
            }
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &Poly) -> Poly {
        let mut out = self.clone();
        for (m, c) in &other.terms {
            out.add_term(m.clone(), c.clone());
        }
        out
    }

    /// `self − other`.
    pub fn sub(&self, other: &Poly) -> Poly {
        let mut out = self.clone();
        for (m, c) in &other.terms {
            out.add_term(m.clone(), -c.clone());
        }
        out
    }

    /// `−self`.
    pub fn neg(&self) -> Poly {
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), -c.clone()))
                .collect(),
        }
    }

    /// `c·self`.
    pub fn scale(&self, c: &Q) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(m, k)| (m.clone(), k * c)).collect(),
        }
    }

    /// `self·other`.
    pub fn mul(&self, other: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (ma, ca) in &self.terms {
            for (mb, cb) in &other.terms {
                out.add_term(mono_mul(ma, mb), ca * cb);
            }
        }
        out
    }

    /// `self^n` by repeated squaring.
    pub fn pow(&self, n: u32) -> Poly {
        let mut result = Poly::int(1);
        let mut base = self.clone();
        let mut n = n;
        while n > 0 {
            if n & 1 == 1 {
                result = result.mul(&base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(&base);
            }
        }
        result
    }

    /// Every symbol that occurs.
    pub fn symbols(&self) -> BTreeSet<Sym> {
        self.terms
            .keys()
            .flat_map(|m| m.iter().map(|&(s, _)| s))
            .collect()
    }

    /// Whether `s` occurs.
    pub fn contains(&self, s: Sym) -> bool {
        self.terms.keys().any(|m| exponent(m, s) > 0)
    }

    /// Degree in `s` (0 for the zero polynomial).
    pub fn degree_in(&self, s: Sym) -> u32 {
        self.terms.keys().map(|m| exponent(m, s)).max().unwrap_or(0)
    }

    /// Coefficients as a polynomial in `s`: element `k` multiplies `s^k`.
    pub fn coefficients_in(&self, s: Sym) -> Vec<Poly> {
        let mut out = vec![Poly::zero(); self.degree_in(s) as usize + 1];
        for (m, c) in &self.terms {
            let e = exponent(m, s);
            let rest: Monomial = m.iter().copied().filter(|&(t, _)| t != s).collect();
            out[e as usize].add_term(rest, c.clone());
        }
        out
    }

    /// Partial derivative with respect to `s`.
    pub fn partial(&self, s: Sym) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let e = exponent(m, s);
            if e == 0 {
                continue;
            }
            let mut mm = m.clone();
            let pos = mm.iter().position(|&(t, _)| t == s).expect("exponent > 0");
            if e == 1 {
                mm.remove(pos);
            } else {
                mm[pos].1 -= 1;
            }
            out.add_term(mm, c * Q::from_integer(BigInt::from(e)));
        }
        out
    }

    /// Replace `s` by `value` (Horner in `s`).
    pub fn substitute(&self, s: Sym, value: &Poly) -> Poly {
        if !self.contains(s) {
            return self.clone();
        }
        let coeffs = self.coefficients_in(s);
        let mut acc = Poly::zero();
        for c in coeffs.iter().rev() {
            acc = acc.mul(value).add(c);
        }
        acc
    }

    /// Exact value at rational points; `None` if a symbol has no value.
    pub fn eval_exact(&self, values: &HashMap<Sym, Q>) -> Option<Q> {
        let mut total = Q::zero();
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for &(s, e) in m {
                let v = values.get(&s)?;
                t *= num_traits::pow(v.clone(), e as usize);
            }
            total += t;
        }
        Some(total)
    }

    /// Floating-point value; `None` if a symbol has no value.
    pub fn eval_f64(&self, values: &HashMap<Sym, f64>) -> Option<f64> {
        let mut total = 0.0;
        for (m, c) in &self.terms {
            let mut t = q_to_f64(c);
            for &(s, e) in m {
                t *= values.get(&s)?.powi(e as i32);
            }
            total += t;
        }
        Some(total)
    }

    /// The leading term in lexicographic order.
    pub fn leading_term(&self) -> Option<(&Monomial, &Q)> {
        self.terms.iter().max_by(|a, b| lex_cmp(a.0, b.0))
    }

    /// `self / d` if `d` divides `self` exactly as polynomials; `None` otherwise.
    pub fn div_exact(&self, d: &Poly) -> Option<Poly> {
        let (dm, dc) = d.leading_term()?;
        let (dm, dc) = (dm.clone(), dc.clone());
        let mut r = self.clone();
        let mut quotient = Poly::zero();
        while let Some((rm, rc)) = r.leading_term() {
            let m = mono_div(rm, &dm)?;
            let c = rc / &dc;
            let t = Poly::monomial(m, c);
            r = r.sub(&t.mul(d));
            quotient = quotient.add(&t);
        }
        Some(quotient)
    }

    /// The positive rational `c` with `self / c` having coprime integer coefficients,
    /// signed so that the leading coefficient of `self / c` is positive.
    pub fn content(&self) -> Q {
        let mut num = BigInt::zero();
        let mut den = BigInt::one();
        for c in self.terms.values() {
            num = num.gcd(c.numer());
            den = den.lcm(c.denom());
        }
        if num.is_zero() {
            return Q::one();
        }
        let mut content = Q::new(num, den);
        if let Some((_, lc)) = self.leading_term()
            && lc.is_negative()
        {
            content = -content;
        }
        content
    }

    /// `self / content()`: integer coefficients, coprime, positive leading coefficient.
    pub fn primitive(&self) -> Poly {
        let c = self.content();
        self.scale(&(Q::one() / c))
    }

    /// Total degree of the largest term.
    pub fn total_degree(&self) -> u32 {
        self.terms
            .keys()
            .map(|m| m.iter().map(|&(_, e)| e).sum())
            .max()
            .unwrap_or(0)
    }
}

/// The nearest f64 of a rational (exact ratio of big integers, then one rounding for
/// moderate sizes).
pub fn q_to_f64(c: &Q) -> f64 {
    match (c.numer().to_f64(), c.denom().to_f64()) {
        (Some(n), Some(d)) if n.is_finite() && d.is_finite() => n / d,
        _ => {
            // Very large parts: scale both down by the same power of two.
            let shift = c.numer().bits().max(c.denom().bits()).saturating_sub(1000);
            let n = (c.numer() >> shift).to_f64().unwrap_or(f64::NAN);
            let d = (c.denom() >> shift).to_f64().unwrap_or(f64::NAN);
            n / d
        }
    }
}

impl std::fmt::Debug for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", super::print::poly_plain(self))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn x() -> Poly {
        Poly::symbol(Sym::new("x"))
    }
    fn y() -> Poly {
        Poly::symbol(Sym::new("y"))
    }

    #[test]
    fn exact_division_recovers_a_factor() {
        let f = x().add(&y().scale(&q(2, 3))).add(&Poly::int(1));
        let g = x().mul(&x()).sub(&y());
        let p = f.mul(&g);
        assert_eq!(p.div_exact(&g), Some(f.clone()));
        assert_eq!(p.div_exact(&f), Some(g));
        assert_eq!(f.div_exact(&x()), None);
    }

    #[test]
    fn binomial_square_has_three_terms() {
        let p = x().add(&y()).pow(2);
        assert_eq!(p.len(), 3);
        assert_eq!(p.degree_in(Sym::new("x")), 2);
        let c = p.coefficients_in(Sym::new("x"));
        assert_eq!(c[1], y().scale(&q(2, 1)));
    }

    #[test]
    fn primitive_part_has_coprime_integers_and_positive_lead() {
        let p = x().scale(&q(-2, 3)).add(&Poly::constant(q(4, 9)));
        let pp = p.primitive();
        assert_eq!(pp, x().scale(&q(3, 1)).sub(&Poly::int(2)));
    }
}
