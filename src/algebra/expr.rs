//! Exact rational expressions whose denominators are products of quantities declared
//! nonzero (b, k0, 1 − a, m, …): the form in which the paper writes (1 − a)/b and 1/m.
//!
//! An `Expr` is `numerator / Π fᵢ^eᵢ` where each `fᵢ` is an interned primitive polynomial
//! (a [`Factor`]). After every operation, factors that divide the numerator are cancelled,
//! so with irreducible, pairwise coprime factors the representation is unique.

use super::poly::{Poly, Q};
use super::symbol::Sym;
use num_traits::{One, Zero};
use std::collections::{BTreeMap, HashMap};
use std::sync::{OnceLock, RwLock};

/// An interned nonzero polynomial factor (primitive, positive leading coefficient).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Factor(u32);

struct FactorTable {
    polys: Vec<Poly>,
    ids: HashMap<Poly, u32>,
}

fn table() -> &'static RwLock<FactorTable> {
    static TABLE: OnceLock<RwLock<FactorTable>> = OnceLock::new();
    TABLE.get_or_init(|| {
        RwLock::new(FactorTable {
            polys: Vec::new(),
            ids: HashMap::new(),
        })
    })
}

impl Factor {
    /// Intern `p` as a factor: returns `(c, f)` with `p = c·f`. `None` for constants.
    pub fn intern(p: &Poly) -> Option<(Q, Factor)> {
        if p.as_constant().is_some() {
            return None;
        }
        let c = p.content();
        let prim = p.scale(&(Q::one() / &c));
        if let Some(&id) = table()
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .ids
            .get(&prim)
        {
            return Some((c, Factor(id)));
        }
        let mut w = table().write().unwrap_or_else(|e| e.into_inner());
        let id = match w.ids.get(&prim) {
            Some(&id) => id,
            None => {
                let id = w.polys.len() as u32;
                w.polys.push(prim.clone());
                w.ids.insert(prim, id);
                id
            }
        };
        Some((c, Factor(id)))
    }

    /// The factor's polynomial.
    pub fn poly(self) -> Poly {
        table().read().unwrap_or_else(|e| e.into_inner()).polys[self.0 as usize].clone()
    }
}

/// A set of factors declared nonzero: the only things an `Expr` may be divided by.
#[derive(Clone, Debug, Default)]
pub struct NonZero {
    factors: Vec<Factor>,
}

impl NonZero {
    /// Declare `p` nonzero (it should be irreducible). Constants need no declaration.
    pub fn declare(&mut self, p: &Poly) {
        if let Some((_, f)) = Factor::intern(p)
            && !self.factors.contains(&f)
        {
            self.factors.push(f);
        }
    }

    /// The declared factors.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// Write `p = c · Π fᵢ^eᵢ · rest` by dividing out declared factors as often as they
    /// divide; returns `(rest, exponents)`.
    pub fn strip(&self, p: &Poly) -> (Poly, BTreeMap<Factor, u32>) {
        let mut rest = p.clone();
        let mut exps = BTreeMap::new();
        if rest.is_zero() {
            return (rest, exps);
        }
        for &f in &self.factors {
            let fp = f.poly();
            while let Some(qt) = rest.div_exact(&fp) {
                rest = qt;
                *exps.entry(f).or_insert(0) += 1;
            }
        }
        (rest, exps)
    }

    /// If `p` is a nonzero rational times a product of declared factors, that product.
    pub fn factorize(&self, p: &Poly) -> Option<(Q, BTreeMap<Factor, u32>)> {
        let (rest, exps) = self.strip(p);
        let c = rest.as_constant()?;
        if c.is_zero() {
            return None;
        }
        Some((c, exps))
    }
}

/// A rational expression with a denominator made of declared-nonzero factors.
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Expr {
    num: Poly,
    den: BTreeMap<Factor, u32>,
}

/// Why an expression could not be divided by another.
#[derive(Clone, Debug, PartialEq)]
pub struct NotInvertible(pub Poly);

impl Expr {
    /// Zero.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// An integer.
    pub fn int(n: i64) -> Expr {
        Expr::from_poly(Poly::int(n))
    }

    /// A rational.
    pub fn rational(c: Q) -> Expr {
        Expr::from_poly(Poly::constant(c))
    }

    /// A symbol.
    pub fn symbol(s: Sym) -> Expr {
        Expr::from_poly(Poly::symbol(s))
    }

    /// A polynomial.
    pub fn from_poly(p: Poly) -> Expr {
        Expr {
            num: p,
            den: BTreeMap::new(),
        }
    }

    /// Build from parts, cancelling what cancels.
    pub fn from_parts(num: Poly, den: BTreeMap<Factor, u32>) -> Expr {
        let mut e = Expr { num, den };
        e.cancel();
        e
    }

    /// The numerator.
    pub fn numerator(&self) -> &Poly {
        &self.num
    }

    /// The denominator's factors and exponents.
    pub fn denominator(&self) -> &BTreeMap<Factor, u32> {
        &self.den
    }

    /// The denominator as a polynomial.
    pub fn denominator_poly(&self) -> Poly {
        Expr::factor_power(&self.den)
    }

    /// Whether the expression is zero.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// The value if the expression is a rational constant.
    pub fn as_constant(&self) -> Option<Q> {
        if self.den.is_empty() {
            self.num.as_constant()
        } else {
            None
        }
    }

    fn cancel(&mut self) {
        if self.num.is_zero() {
            self.den.clear();
            return;
        }
        let keys: Vec<Factor> = self.den.keys().copied().collect();
        for f in keys {
            let fp = f.poly();
            loop {
                let e = self.den[&f];
                if e == 0 {
                    break;
                }
                match self.num.div_exact(&fp) {
                    Some(qt) => {
                        self.num = qt;
                        *self.den.get_mut(&f).expect("key") -= 1;
                    }
                    None => break,
                }
            }
        }
        self.den.retain(|_, e| *e > 0);
    }

    fn factor_power(den: &BTreeMap<Factor, u32>) -> Poly {
        let mut d = Poly::int(1);
        for (f, e) in den {
            d = d.mul(&f.poly().pow(*e));
        }
        d
    }

    /// `self + other`.
    pub fn add(&self, other: &Expr) -> Expr {
        if self.den == other.den {
            return Expr::from_parts(self.num.add(&other.num), self.den.clone());
        }
        let mut lcm = self.den.clone();
        for (f, e) in &other.den {
            let slot = lcm.entry(*f).or_insert(0);
            *slot = (*slot).max(*e);
        }
        let missing = |den: &BTreeMap<Factor, u32>| {
            let mut m = BTreeMap::new();
            for (f, e) in &lcm {
                let have = den.get(f).copied().unwrap_or(0);
                if *e > have {
                    m.insert(*f, e - have);
                }
            }
            Expr::factor_power(&m)
        };
        let a = self.num.mul(&missing(&self.den));
        let b = other.num.mul(&missing(&other.den));
        Expr::from_parts(a.add(&b), lcm)
    }

    /// `−self`.
    pub fn neg(&self) -> Expr {
        Expr {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }

    /// `self − other`.
    pub fn sub(&self, other: &Expr) -> Expr {
        self.add(&other.neg())
    }

    /// `self · other`.
    pub fn mul(&self, other: &Expr) -> Expr {
        let mut den = self.den.clone();
        for (f, e) in &other.den {
            *den.entry(*f).or_insert(0) += e;
        }
        Expr::from_parts(self.num.mul(&other.num), den)
    }

    /// `c · self`.
    pub fn scale(&self, c: &Q) -> Expr {
        Expr::from_parts(self.num.scale(c), self.den.clone())
    }

    /// `self^n`.
    pub fn pow(&self, n: u32) -> Expr {
        Expr {
            num: self.num.pow(n),
            den: self.den.iter().map(|(f, e)| (*f, e * n)).collect(),
        }
    }

    /// The inverse, if the numerator is a rational times declared factors.
    pub fn inverse(&self, nonzero: &NonZero) -> Result<Expr, NotInvertible> {
        let (c, exps) = nonzero
            .factorize(&self.num)
            .ok_or_else(|| NotInvertible(self.num.clone()))?;
        let num = Expr::factor_power(&self.den).scale(&(Q::one() / c));
        Ok(Expr::from_parts(num, exps))
    }

    /// `self / other`, allowed only when `other` is a product of declared-nonzero factors.
    pub fn div(&self, other: &Expr, nonzero: &NonZero) -> Result<Expr, NotInvertible> {
        Ok(self.mul(&other.inverse(nonzero)?))
    }

    /// Every symbol that occurs, numerator and denominator.
    pub fn symbols(&self) -> std::collections::BTreeSet<Sym> {
        let mut s = self.num.symbols();
        for f in self.den.keys() {
            s.extend(f.poly().symbols());
        }
        s
    }

    /// Whether `s` occurs.
    pub fn contains(&self, s: Sym) -> bool {
        self.num.contains(s) || self.den.keys().any(|f| f.poly().contains(s))
    }

    /// Replace symbol `s` by `value`. Where `s` occurs in the denominator the substituted
    /// factor must again be invertible (a product of declared-nonzero factors).
    pub fn substitute(
        &self,
        s: Sym,
        value: &Expr,
        nonzero: &NonZero,
    ) -> Result<Expr, NotInvertible> {
        if !self.contains(s) {
            return Ok(self.clone());
        }
        // numerator: Σ c_k value^k with value = vn / vd, Horner over Exprs.
        let coeffs = self.num.coefficients_in(s);
        let mut acc = Expr::zero();
        for c in coeffs.iter().rev() {
            acc = acc.mul(value).add(&Expr::from_poly(c.clone()));
        }
        let mut den_keep = BTreeMap::new();
        let mut result = acc;
        for (f, e) in &self.den {
            let fp = f.poly();
            if fp.contains(s) {
                let fe = Expr::from_poly(fp).substitute(s, value, nonzero)?;
                result = result.mul(&fe.inverse(nonzero)?.pow(*e));
            } else {
                den_keep.insert(*f, *e);
            }
        }
        Ok(result.mul(&Expr::from_parts(Poly::int(1), den_keep)))
    }

    /// Replace `s^power` by `value` wherever at least that power occurs
    /// (`s^(k·power + r)` → `value^k · s^r`); used to eliminate φ_s² by a first integral.
    pub fn substitute_power(&self, s: Sym, power: u32, value: &Expr) -> Expr {
        let coeffs = self.num.coefficients_in(s);
        let mut acc = Expr::zero();
        for (k, c) in coeffs.iter().enumerate() {
            let k = k as u32;
            let (whole, rest) = (k / power, k % power);
            let term = Expr::from_poly(c.mul(&Poly::symbol(s).pow(rest))).mul(&value.pow(whole));
            acc = acc.add(&term);
        }
        acc.mul(&Expr::from_parts(Poly::int(1), self.den.clone()))
    }

    /// Exact value at rational points; `None` if a symbol has no value or a denominator
    /// vanishes there.
    pub fn eval_exact(&self, values: &HashMap<Sym, Q>) -> Option<Q> {
        let n = self.num.eval_exact(values)?;
        let d = Expr::factor_power(&self.den).eval_exact(values)?;
        if d.is_zero() { None } else { Some(n / d) }
    }

    /// Floating-point value; `None` if a symbol has no value.
    pub fn eval_f64(&self, values: &HashMap<Sym, f64>) -> Option<f64> {
        let n = self.num.eval_f64(values)?;
        let d = Expr::factor_power(&self.den).eval_f64(values)?;
        Some(n / d)
    }

    /// Map the numerator polynomial, keeping the denominator (the map must be linear over
    /// the denominator's symbols, e.g. a reduction modulo relations in other symbols).
    pub fn map_numerator(&self, f: impl FnOnce(&Poly) -> Expr) -> Expr {
        f(&self.num).mul(&Expr::from_parts(Poly::int(1), self.den.clone()))
    }

    /// Coefficients as a polynomial in symbol `s` (which must not occur in the
    /// denominator): element `k` multiplies `s^k`.
    pub fn coefficients_in(&self, s: Sym) -> Vec<Expr> {
        self.num
            .coefficients_in(s)
            .into_iter()
            .map(|c| Expr::from_parts(c, self.den.clone()))
            .collect()
    }

    /// Degree in `s` of the numerator.
    pub fn degree_in(&self, s: Sym) -> u32 {
        self.num.degree_in(s)
    }
}

impl std::fmt::Debug for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", super::print::plain(self))
    }
}

impl From<Poly> for Expr {
    fn from(p: Poly) -> Expr {
        Expr::from_poly(p)
    }
}
