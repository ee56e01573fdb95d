//! Derived forms written the way the paper writes equations: `lhs = rhs`, not a wall
//! `… = 0`. A printer choice only: the audit's derived form `e = 0` (plain syntax) is read
//! back and split, never changed, so the shown equation is `e = 0` rearranged.
//!
//! - When the printed form's left side is a symbol power `x^k` (`φ_s²`, `C₀`, `A`) and the
//!   derived form is `c·x^k + r` with `c`, `r` free of `x`, the left side stays
//!   `c·x^k` (divided by `c` when `c` is a number) and the right side is `−r`: the
//!   printed `φ_s² = …` is answered by `b φ_s² = … + C₀`.
//! - Otherwise the terms (grouped by their s-dependent factors: jets, sines and cosines,
//!   forces) that would print with a minus sign move to the right.
//! - The trigonometric style follows the printed form: multiple angles (`cos 2φ`) when the
//!   printed form has them, powers (`sin²φ`) otherwise.
//!
//! Anything that does not read back as equations `… = 0` is left to the audit's own LaTeX.

use crate::algebra::{Context, Expr, Kind, Poly, Q, Sym, parse, print, trig};
use crate::audit::Ledger;
use crate::audit::engine::build_context;
use num_traits::One;
use num_traits::Signed;
use std::collections::BTreeMap;

/// Reads the ledger's plain syntax back and prints equations in the paper's style.
pub struct EquationPrinter {
    ctx: Context,
    angle: Sym,
}

/// Split at `sep` outside brackets.
fn split_outside_brackets(s: &str, sep: char) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            c if c == sep && depth == 0 => {
                out.push(&s[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

impl EquationPrinter {
    /// A printer for this ledger's symbols; `None` if its declarations do not build.
    pub fn new(ledger: &Ledger) -> Option<EquationPrinter> {
        let (ctx, angle) = build_context(ledger).ok()?;
        // the central proof's formulas use its integration constant, declared or not
        let ctx = crate::audit::central::with_integration_constant(&ctx);
        Some(EquationPrinter { ctx, angle })
    }

    fn read(&self, plain: &str) -> Option<Expr> {
        parse(plain.trim(), &self.ctx).ok()
    }

    /// LaTeX of an expression in the ledger's syntax, grouped by its s-dependent factors.
    pub fn expr(&self, plain: &str, multiple_angles: bool) -> Option<String> {
        let e = self.read(plain)?;
        Some(self.side(&e, multiple_angles))
    }

    fn side(&self, e: &Expr, multiple_angles: bool) -> String {
        if e.is_zero() {
            "0".into()
        } else if e.numerator().len() == 1 && !e.denominator().is_empty() {
            // one term over a denominator: a plain fraction, its sign in front
            print::latex(e)
        } else if multiple_angles {
            print::latex_multiple_angle(e, &self.ctx, self.angle)
        } else {
            print::latex_grouped(e, &self.ctx)
        }
    }

    /// Whether a symbol varies along the rod (a jet, a sine or cosine, a force).
    fn varies(&self, s: Sym) -> bool {
        !matches!(self.ctx.kind(s), Some(Kind::Constant) | None)
    }

    /// The pieces of `e` that print as one term each: grouped by their s-dependent
    /// monomial (and, with multiple angles, by the harmonic of the angle).
    fn pieces(&self, e: &Expr, multiple_angles: bool) -> Vec<Expr> {
        let den = e.denominator().clone();
        let with_den = |p: Poly| Expr::from_parts(p, den.clone());
        // (an equation's denominator is already gone; an expression keeps its own)
        let group = |p: &Poly| -> Vec<Poly> {
            let mut groups: BTreeMap<Vec<(Sym, u32)>, Poly> = BTreeMap::new();
            for (m, c) in p.terms() {
                let main: Vec<(Sym, u32)> =
                    m.iter().copied().filter(|&(s, _)| self.varies(s)).collect();
                let slot = groups.entry(main).or_default();
                *slot = slot.add(&Poly::monomial(m.clone(), c.clone()));
            }
            groups.into_values().collect()
        };
        if !multiple_angles {
            return group(e.numerator()).into_iter().map(with_den).collect();
        }
        let fourier = trig::to_fourier(e, self.angle, &self.ctx);
        let mut out = Vec::new();
        for (&(n, is_sin), coeff) in &fourier {
            let basis = match (n, is_sin) {
                (0, _) => Expr::int(1),
                (n, true) => trig::sin_multiple(n as i64, self.angle, &self.ctx),
                (n, false) => trig::cos_multiple(n as i64, self.angle, &self.ctx),
            };
            let cden = coeff.denominator().clone();
            for g in group(coeff.numerator()) {
                out.push(
                    self.ctx
                        .reduce(&Expr::from_parts(g, cden.clone()).mul(&basis)),
                );
            }
        }
        out
    }

    fn prints_negative(&self, e: &Expr, multiple_angles: bool) -> bool {
        self.side(e, multiple_angles).starts_with('-')
    }

    /// `e = 0` as `lhs = rhs`, keeping the first of the printed left sides `lhs_candidates`
    /// that it fits.
    fn equation(&self, e: &Expr, lhs_candidates: &[Expr], multiple_angles: bool) -> String {
        let (l, r) = self.sides(e, lhs_candidates, multiple_angles);
        format!(
            "{} = {}",
            self.side(&l, multiple_angles),
            self.side(&r, multiple_angles)
        )
    }

    /// The two sides of [`Self::equation`].
    fn sides(&self, e: &Expr, lhs_candidates: &[Expr], multiple_angles: bool) -> (Expr, Expr) {
        let ma = multiple_angles;
        // an equation's declared-nonzero denominator and rational content do not change it
        let num = e.numerator();
        let c = num.content();
        // the overall sign by the first term in name order (e and −e are the same equation)
        let c = if print::first_term_negative(num) {
            -c.abs()
        } else {
            c.abs()
        };
        let e = Expr::from_poly(num.clone()).scale(&(Q::one() / c));
        // the printed left side's symbol x, kept as x^n where e = c x^n + r
        for l in lhs_candidates {
            if let [(m, c)] = l.numerator().terms().collect::<Vec<_>>().as_slice()
                && l.denominator().is_empty()
                && c.is_one()
                && let [(x, _)] = m.as_slice()
            {
                let cs = e.coefficients_in(*x);
                let n = cs.len() - 1;
                if n >= 1
                    && cs[1..n].iter().all(Expr::is_zero)
                    && !cs[n].symbols().iter().any(|s| self.varies(*s))
                {
                    let (mut c, mut r) = (cs[n].clone(), cs[0].clone());
                    if self.prints_negative(&c, false) {
                        c = c.neg();
                        r = r.neg();
                    }
                    let xn = Expr::symbol(*x).pow(n as u32);
                    let divided = r.neg().div(&c, &self.ctx.nonzero).ok();
                    let (lhs, rhs) = match divided {
                        Some(rhs) => (xn, self.ctx.reduce(&rhs)),
                        None => (c.mul(&xn), r.neg()),
                    };
                    return (lhs, rhs);
                }
            }
        }
        let (mut left, mut right) = (Expr::zero(), Expr::zero());
        for p in self.pieces(&e, ma) {
            if self.prints_negative(&p, ma) {
                right = right.sub(&p);
            } else {
                left = left.add(&p);
            }
        }
        if left.is_zero() {
            std::mem::swap(&mut left, &mut right);
        }
        (self.ctx.reduce(&left), self.ctx.reduce(&right))
    }

    /// The derived form `e₁ = 0; e₂ = 0; …` (plain) as LaTeX equations in the paper's style,
    /// beside the printed form (plain), whose left sides and trigonometric style it keeps.
    /// `None` when the derived form is not equations `… = 0`.
    pub fn derived(&self, derived_plain: &str, printed_plain: &str) -> Option<String> {
        let (sides, ma) = self.derived_expr_sides(derived_plain, printed_plain)?;
        Some(
            sides
                .iter()
                .map(|(l, r)| format!("{} = {}", self.side(l, ma), self.side(r, ma)))
                .collect::<Vec<_>>()
                .join(", \\quad "),
        )
    }

    /// The sides of [`Self::derived`] in the ledger's plain syntax, `(lhs, rhs)` per equation.
    pub fn derived_sides(
        &self,
        derived_plain: &str,
        printed_plain: &str,
    ) -> Option<Vec<(String, String)>> {
        let (sides, _) = self.derived_expr_sides(derived_plain, printed_plain)?;
        Some(
            sides
                .iter()
                .map(|(l, r)| (print::plain(l), print::plain(r)))
                .collect(),
        )
    }

    fn derived_expr_sides(
        &self,
        derived_plain: &str,
        printed_plain: &str,
    ) -> Option<(Vec<(Expr, Expr)>, bool)> {
        let eqs: Vec<Expr> = split_outside_brackets(derived_plain, ';')
            .into_iter()
            .map(|p| {
                let body = p.trim().strip_suffix("= 0")?;
                if split_outside_brackets(body, '=').len() != 1 {
                    return None;
                }
                self.read(body)
            })
            .collect::<Option<_>>()?;
        let printed: Vec<&str> = split_outside_brackets(printed_plain, ';');
        let multiple_angles = ["cos(2*", "sin(2*", "cos(4*", "sin(4*", "sin(u)", "cos(u)"]
            .iter()
            .any(|p| printed_plain.contains(p));
        // the printed left sides: paired with the derived equations when they correspond
        // one to one (a chain `x = y = z` gives its first side to each), else all tried
        let left_of = |p: &str| -> Option<Expr> {
            let sides = split_outside_brackets(p, '=');
            (sides.len() >= 2).then(|| self.read(sides[0])).flatten()
        };
        let chain = split_outside_brackets(printed_plain, '=').len();
        let lhs: Vec<Vec<Expr>> = if printed.len() == eqs.len() {
            printed
                .iter()
                .map(|p| left_of(p).into_iter().collect())
                .collect()
        } else if printed.len() == 1 && chain == eqs.len() + 1 {
            vec![left_of(printed[0]).into_iter().collect(); eqs.len()]
        } else {
            vec![printed.iter().filter_map(|p| left_of(p)).collect(); eqs.len()]
        };
        let sides = eqs
            .iter()
            .zip(lhs)
            .map(|(e, l)| self.sides(e, &l, multiple_angles))
            .collect();
        Some((sides, multiple_angles))
    }

    /// One equation `plain = 0` in the paper's style (no printed form to follow).
    pub fn zero_form(&self, plain: &str, multiple_angles: bool) -> Option<String> {
        let e = self.read(plain)?;
        Some(self.equation(&e, &[], multiple_angles))
    }

    /// Whether two expressions in the ledger's syntax are equal (both read back).
    pub fn same_value(&self, a: &str, b: &str) -> bool {
        match (self.read(a), self.read(b)) {
            (Some(x), Some(y)) => self.ctx.reduce(&x.sub(&y)).is_zero(),
            _ => false,
        }
    }

    /// `name = value` with the value in the ledger's syntax.
    pub fn assignment(&self, name: &str, plain: &str, multiple_angles: bool) -> Option<String> {
        let e = self.read(plain)?;
        Some(format!(
            "{} = {}",
            crate::algebra::symbol::latex_name(name),
            self.side(&self.ctx.reduce(&e), multiple_angles)
        ))
    }
}
