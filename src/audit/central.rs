//! The central answer's proof sketch, as data the report renders: the same elimination as
//! [`super::compat::central_answer`], kept step by step and written the way the paper
//! works (not through a resultant): the forces from the moment and force balance, the
//! twist equation α φ_ss + f(φ) = 0 and its first integral α φ_s² = −2∫₀^φ f + C₀ (so
//! C₀ is α φ_s² where φ = 0), φ_ss eliminated from the F₃-free force combination and the
//! result divided by sin 2φ, φ_s² eliminated with the first integral (an equation linear
//! in φ_s, made primitive), then squared and φ_s² eliminated again: a polynomial in
//! cos 2φ. Its leading coefficient decides: if it is a product of declared-nonzero
//! factors, cos 2φ is constant. The constant twists are those of `compat` (φ = nπ/2
//! checked against all residuals), each with its forces.
//!
//! Everything is stored in the ledger's plain syntax (`print::plain`), like the entries'
//! printed and derived forms, so every renderer reads the same text.

use super::compat::{self, Residuals};
use super::step::LabelRef;
use super::value::{Value, Values};
use crate::algebra::{Context, Expr, Sym, print, trig};
use num_traits::Signed;
use std::collections::BTreeMap;

/// One constant twist the residuals allow, with what the balance laws give there.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstantTwist {
    /// The twist, `phi = pi/2` (plain).
    pub angle: String,
    /// Whether all six equations hold there.
    pub holds: bool,
    /// The force components there, (name, value), plain.
    pub forces: Vec<(String, String)>,
    /// The residuals R1, R2, R3 there, plain.
    pub residuals: Vec<String>,
}

/// The steps of the central answer, each in the ledger's plain syntax.
#[derive(Clone, Debug, PartialEq)]
pub struct CentralProof {
    /// The label of the frame the question is asked on.
    pub frame: String,
    /// The assumptions of the question, (symbol, value): `kappa = k0`.
    pub assumptions: Vec<(String, String)>,
    /// The force components in terms of the twist, (name, value), in elimination order
    /// (F1, F2 from the moment balance, F3 from the first two force equations).
    pub forces: Vec<(String, String)>,
    /// R1 = 0: the combination of the first two force equations free of F3.
    pub force_combination: String,
    /// R2 = 0: the third force equation with the forces eliminated.
    pub third_force: String,
    /// R3 = 0: the twist equation.
    pub twist_equation: String,
    /// The first integral of the twist equation, `= 0`, with the constant [`Self::constant`].
    pub first_integral: String,
    /// The name of the integration constant (the ledger's `C0` when it declares one).
    pub constant: String,
    /// R1 with φ_ss from the twist equation, divided by sin 2φ (quadratic in φ_s), `= 0`.
    pub without_phi_ss: String,
    /// The same with φ_s² from the first integral: linear in φ_s, primitive, `= 0`.
    pub linear_in_phi_s: String,
    /// The polynomial in cos 2φ after squaring: coefficients, lowest power first.
    pub eliminant: Vec<String>,
    /// The leading coefficient, factored.
    pub leading: String,
    /// The conditions under which the leading coefficient is nonzero (declared factors).
    pub conditions: Vec<String>,
    /// Whether the leading coefficient is a product of declared-nonzero factors.
    pub leading_nonzero: bool,
    /// How the constant twists were found.
    pub constant_reason: String,
    /// The constant twists checked.
    pub constant_twists: Vec<ConstantTwist>,
}

impl CentralProof {
    /// The answer in one sentence, from the computed facts only (in the paper's
    /// normalisation, as the proof sketch), where the leading coefficient is nonzero.
    pub fn answer(&self) -> Option<String> {
        if !self.leading_nonzero || self.eliminant.is_empty() {
            return None;
        }
        let assumptions: Vec<String> = self
            .assumptions
            .iter()
            .map(|(x, val)| format!("{x} = {val}"))
            .collect();
        let deg = self.eliminant.len() - 1;
        let all_hold =
            !self.constant_twists.is_empty() && self.constant_twists.iter().all(|t| t.holds);
        let tail = if all_hold {
            "; each satisfies all six equations: these are the only compatible twists, and no twist that varies along the rod is an equilibrium"
        } else {
            "; not all of them satisfy the six equations"
        };
        Some(format!(
            "No: with {}, and {} as declared, eliminating the forces, φ_ss and φ_s² leaves a polynomial of degree {deg} in cos 2φ \
             whose leading coefficient {} is nonzero, so cos 2φ is constant along any compatible twist; {}{tail}",
            assumptions.join(", "),
            self.conditions.join(", "),
            self.leading,
            self.constant_reason,
        ))
    }
}

fn plain_pairs(pairs: &[(Sym, Expr)]) -> Vec<(String, String)> {
    pairs
        .iter()
        .map(|(s, v)| (s.name().to_string(), print::plain(v)))
        .collect()
}

/// The numerator made primitive: declared-nonzero factors and the rational content
/// removed (an equation `e = 0` is the same equation).
fn primitive(e: &Expr, ctx: &Context) -> Expr {
    let (rest, _) = ctx.nonzero.strip(e.numerator());
    let c = rest.content();
    Expr::from_poly(rest).scale(&(crate::algebra::Q::from_integer(1.into()) / c))
}

/// The proof sketch of the ledger's compatibility question (`spec` = `FRAME with SUBS`), or
/// why it could not be computed.
pub fn central_proof(
    ctx: &Context,
    values: &BTreeMap<String, Value>,
    angle: Sym,
    (frame_ref, subs): (&LabelRef, &[(Sym, Expr)]),
) -> Result<CentralProof, String> {
    let frame = compat::frame_of(frame_ref, &Values::of(values))?;
    let frame_label = frame_ref.label.clone();
    let Residuals { r1, r2, r3, forces } = compat::residuals(&frame, subs, ctx)?;
    let phi_s = ctx.jet(angle, 1);
    let phi_ss = ctx.jet(angle, 2);
    let (sin, cos) = ctx.sin_cos(angle).ok_or("no angle")?;
    // twist equation α φ_ss + f = 0, α made positive where its sign is known
    let by = r3.coefficients_in(phi_ss);
    let (mut f, mut alpha) = (
        by.first().cloned().unwrap_or_else(Expr::zero),
        by.get(1).cloned().ok_or("the twist equation has no φ_ss")?,
    );
    if by.len() > 2 || alpha.contains(phi_s) || f.contains(phi_s) {
        return Err("the twist equation is not α φ_ss + f(φ) = 0".into());
    }
    if ctx.sign_of(&alpha) == Some(-1) {
        alpha = alpha.neg();
        f = f.neg();
    }
    let tmp = with_integration_constant(ctx);
    let c0 = Sym::new(INTEGRATION_CONSTANT);
    // α φ_s² + 2 (G(φ) − G(0)) − C0 = 0, G = ∫ f dφ
    let g = trig::integrate_dangle(&f, angle, ctx);
    if g.contains(angle) {
        return Err(
            "the twist equation's f(φ) has a constant term: no periodic first integral".into(),
        );
    }
    let g0 = g
        .substitute(sin, &Expr::zero(), &ctx.nonzero)
        .and_then(|x| x.substitute(cos, &Expr::int(1), &ctx.nonzero))
        .map_err(|_| "division".to_string())?;
    let two_g = g.sub(&g0).scale(&crate::algebra::Q::from_integer(2.into()));
    let first_integral = alpha
        .mul(&Expr::symbol(phi_s).pow(2))
        .add(&two_g)
        .sub(&Expr::symbol(c0));
    // φ_s² from the first integral
    let phi_s2 = Expr::symbol(c0)
        .sub(&two_g)
        .div(&alpha, &ctx.nonzero)
        .map_err(|_| "the twist equation's φ_ss coefficient is not declared nonzero")?;
    let pss =
        compat::solve_linear_in(&r3, phi_ss, ctx).ok_or("the twist equation does not give φ_ss")?;
    let q = compat::subst_jets(&r1, phi_ss, &pss, ctx)?;
    let q = ctx
        .divide_exact(&q, &trig::sin_multiple(2, angle, ctx))
        .ok_or("R1 is not a multiple of sin 2φ")?;
    let q = primitive(&tmp.reduce(&q), &tmp);
    let q_coeffs = q.coefficients_in(phi_s);
    if q_coeffs.len() > 3 {
        return Err("R1 / sin 2φ is not quadratic in φ_s".into());
    }
    let p = |i: usize| q_coeffs.get(i).cloned().unwrap_or_else(Expr::zero);
    let (p0, p1, p2) = (p(0), p(1), p(2));
    let r0 = tmp.reduce(&p0.add(&p2.mul(&phi_s2)));
    let linear = primitive(&tmp.reduce(&p1.mul(&Expr::symbol(phi_s)).add(&r0)), &tmp);
    // the primitive linear equation's parts, and its square with φ_s² eliminated again
    let lc = linear.coefficients_in(phi_s);
    let (l0, l1) = (
        lc.first().cloned().unwrap_or_else(Expr::zero),
        lc.get(1).cloned().unwrap_or_else(Expr::zero),
    );
    let all_negative = |e: &Expr| e.numerator().terms().all(|(_, c)| c.is_negative());
    let (l0, l1) = if ctx.sign_of(&l1) == Some(-1) || (!l1.is_zero() && all_negative(&l1)) {
        (l0.neg(), l1.neg())
    } else {
        (l0, l1)
    };
    let linear = tmp.reduce(&l1.mul(&Expr::symbol(phi_s)).add(&l0));
    // l1² φ_s² − l0² with α φ_s² = C0 − 2(G − G0): (l1²/α)(C0 − 2(G − G0)) − l0²
    let weight = l1
        .pow(2)
        .div(&alpha, &ctx.nonzero)
        .map_err(|_| "division by the φ_ss coefficient")?;
    let eliminant = tmp.reduce(&weight.mul(&Expr::symbol(c0).sub(&two_g)).sub(&l0.pow(2)));
    let coeffs = trig::in_cos_2angle(&eliminant, angle, &tmp).map_err(|e| e.to_string())?;
    let lead = coeffs.last().cloned().ok_or("empty eliminant")?;
    let leading_nonzero = coeffs.len() >= 2 && ctx.nonzero.factorize(lead.numerator()).is_some();
    let (_, factors) = ctx.nonzero.strip(lead.numerator());
    let conditions = factors
        .keys()
        .map(|f| compat::nonzero_condition(&f.poly()))
        .collect();
    // the constant twists, each with its forces
    let jets: Vec<Sym> = (1..=3).map(|k| ctx.jet(angle, k)).collect();
    let twists = compat::constant_twists([&r1, &r2, &r3], sin, cos, &jets, ctx)?;
    let at = |e: &Expr, name: &str| -> Result<Expr, String> {
        let (sv, cv) = match name {
            "phi = 0" => (0, 1),
            "phi = pi/2" => (1, 0),
            "phi = pi" => (0, -1),
            "phi = 3*pi/2" => (-1, 0),
            _ => return Err(format!("no values for {name}")),
        };
        let mut x = e.clone();
        for j in &jets {
            x = x
                .substitute(*j, &Expr::zero(), &ctx.nonzero)
                .map_err(|_| "division".to_string())?;
        }
        let x = x
            .substitute(sin, &Expr::int(sv), &ctx.nonzero)
            .and_then(|x| x.substitute(cos, &Expr::int(cv), &ctx.nonzero))
            .map_err(|_| "division".to_string())?;
        Ok(ctx.reduce(&x))
    };
    let mut constant_twists = Vec::new();
    for (name, res) in &twists.candidates {
        let forces_there = if res.is_empty() {
            vec![]
        } else {
            forces
                .iter()
                .map(|(s, v)| Ok((s.name().to_string(), print::plain(&at(v, name)?))))
                .collect::<Result<Vec<_>, String>>()?
        };
        constant_twists.push(ConstantTwist {
            angle: name.to_string(),
            holds: res.iter().all(Expr::is_zero),
            forces: forces_there,
            residuals: res.iter().map(print::plain).collect(),
        });
    }
    Ok(CentralProof {
        frame: frame_label,
        assumptions: plain_pairs(subs),
        forces: plain_pairs(&forces),
        force_combination: print::plain(&r1),
        third_force: print::plain(&r2),
        twist_equation: print::plain(&r3),
        first_integral: print::plain(&tmp.reduce(&first_integral)),
        constant: c0.name().to_string(),
        without_phi_ss: print::plain(&q),
        linear_in_phi_s: print::plain(&linear),
        eliminant: coeffs.iter().map(print::plain).collect(),
        leading: print::factored_plain(&lead, ctx),
        conditions,
        leading_nonzero,
        constant_reason: twists.reason,
        constant_twists,
    })
}

/// The name of the first integral's constant in the proof sketch.
pub const INTEGRATION_CONSTANT: &str = "C0";

/// `ctx` with the integration constant declared (a constant of dimension L⁻², the
/// dimension of b φ_s²) where the ledger does not declare it: the proof's formulas use it,
/// and whoever reads them back (the report's printer) needs the same context.
pub fn with_integration_constant(ctx: &Context) -> Context {
    let mut out = ctx.clone();
    if !out.is_known(Sym::new(INTEGRATION_CONSTANT)) {
        out.constant(INTEGRATION_CONSTANT, -2);
    }
    out
}
