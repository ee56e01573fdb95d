//! The rod model from first principles, with 3-vectors whose entries are exact expressions:
//! the Frenet–Serret frame (t' = κn and b' = −τn define κ, n and τ; n' follows from
//! n = b × t), a material frame given in the Frenet basis, its twist vector
//! k = ½ Σᵢ dᵢ × dᵢ' (valid for any orthonormal frame, whatever its handedness), the torque
//! law, the elastic energy density ½ M·k, and the balance laws F' = 0, M' + d₃ × F = 0 in
//! ambient coordinates projected on the material frame.
//!
//! Nothing here is read from the paper: the ledger's printed forms are compared against it.

// Index loops over the three frame vectors read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

use crate::algebra::{AlgebraError, Context, Expr, Poly, Sym};

/// The names the model uses; a ledger declares the same names.
pub mod names {
    /// Curvature κ(s) and torsion τ(s) of the centre line.
    pub const KAPPA: &str = "kappa";
    /// Torsion of the centre line.
    pub const TAU: &str = "tau";
    /// The twist angle.
    pub const PHI: &str = "phi";
    /// Asymmetry and torsional stiffness.
    pub const A: &str = "a";
    /// Scaled torsional stiffness.
    pub const B: &str = "b";
    /// Force components on the material frame.
    pub const F: [&str; 3] = ["F1", "F2", "F3"];
    /// Twist-vector components as unknown functions (the paper's κ₁, κ₂, κ₃).
    pub const K: [&str; 3] = ["kappa1", "kappa2", "kappa3"];
    /// The Frenet basis vectors as symbols (for vector equations).
    pub const FRENET: [&str; 3] = ["t", "n", "bv"];
    /// What the model's symbols are, for a report's notation table.
    pub const MEANINGS: [(&str, &str); 19] = [
        ("kappa", "curvature of the centre line"),
        ("tau", "torsion of the centre line"),
        ("phi", "twist angle of the material frame about the tangent"),
        (
            "a",
            "ratio of the two bending stiffnesses (a = 1: symmetric cross section)",
        ),
        ("b", "torsional stiffness over the first bending stiffness"),
        ("F1", "force component along the material vector d1"),
        ("F2", "force component along d2"),
        ("F3", "force component along d3, the tangent"),
        ("kappa1", "component of the twist (Darboux) vector along d1"),
        ("kappa2", "component of the twist vector along d2"),
        (
            "kappa3",
            "component of the twist vector along d3: the twist",
        ),
        ("t", "unit tangent of the centre line"),
        ("n", "principal normal"),
        ("bv", "binormal"),
        ("d1", "first material vector"),
        ("d2", "second material vector"),
        ("d3", "third material vector, the tangent"),
        ("F", "internal force"),
        ("M", "internal moment"),
    ];
    /// The model's vectors and how they are typeset: the Frenet basis, the material frame,
    /// the force and the moment (their components `F1`, `kappa1`, … are scalars).
    pub const VECTORS: [(&str, &str); 8] = [
        ("t", "\\mathbf{t}"),
        ("n", "\\mathbf{n}"),
        ("bv", "\\mathbf{b}"),
        ("d1", "\\mathbf{d}_{1}"),
        ("d2", "\\mathbf{d}_{2}"),
        ("d3", "\\mathbf{d}_{3}"),
        ("F", "\\mathbf{F}"),
        ("M", "\\mathbf{M}"),
    ];
}

/// A vector as components on the (right-handed, orthonormal) Frenet basis (t, n, b).
#[derive(Clone, Debug, PartialEq)]
pub struct Vec3(pub [Expr; 3]);

impl Vec3 {
    /// The zero vector.
    pub fn zero() -> Vec3 {
        Vec3([Expr::zero(), Expr::zero(), Expr::zero()])
    }
    /// The i-th Frenet basis vector.
    pub fn basis(i: usize) -> Vec3 {
        let mut v = Vec3::zero();
        v.0[i] = Expr::int(1);
        v
    }
    /// Sum.
    pub fn add(&self, o: &Vec3) -> Vec3 {
        Vec3(std::array::from_fn(|i| self.0[i].add(&o.0[i])))
    }
    /// Scalar multiple.
    pub fn scale(&self, c: &Expr) -> Vec3 {
        Vec3(std::array::from_fn(|i| self.0[i].mul(c)))
    }
    /// Dot product (the Frenet basis is orthonormal).
    pub fn dot(&self, o: &Vec3, ctx: &Context) -> Expr {
        let mut acc = Expr::zero();
        for i in 0..3 {
            acc = acc.add(&self.0[i].mul(&o.0[i]));
        }
        ctx.reduce(&acc)
    }
    /// Cross product in the right-handed Frenet basis: t × n = b, n × b = t, b × t = n.
    pub fn cross(&self, o: &Vec3, ctx: &Context) -> Vec3 {
        let (u, v) = (&self.0, &o.0);
        Vec3([
            ctx.reduce(&u[1].mul(&v[2]).sub(&u[2].mul(&v[1]))),
            ctx.reduce(&u[2].mul(&v[0]).sub(&u[0].mul(&v[2]))),
            ctx.reduce(&u[0].mul(&v[1]).sub(&u[1].mul(&v[0]))),
        ])
    }
    /// Reduce every component.
    pub fn reduce(&self, ctx: &Context) -> Vec3 {
        Vec3(std::array::from_fn(|i| ctx.reduce(&self.0[i])))
    }
    /// Whether every component is zero.
    pub fn is_zero(&self, ctx: &Context) -> bool {
        self.0.iter().all(|c| ctx.reduce(c).is_zero())
    }
    /// `Σ cᵢ eᵢ` written with the basis symbols (t, n, bv), for comparison with a printed
    /// vector equation.
    pub fn as_symbolic(&self) -> Expr {
        let mut acc = Expr::zero();
        for (i, name) in names::FRENET.iter().enumerate() {
            acc = acc.add(&self.0[i].mul(&Expr::symbol(Sym::new(name))));
        }
        acc
    }
}

/// The model's base declarations (κ, τ as functions of s, φ as the angle, F₁…F₃, a, b, the
/// Frenet vectors as symbols), to be extended by a ledger.
pub fn base_context() -> Context {
    for (name, latex) in names::VECTORS {
        crate::algebra::symbol::declare_typeset(name, latex);
    }
    let mut c = Context::new();
    c.function(names::KAPPA, -1);
    c.function(names::TAU, -1);
    c.angle(names::PHI);
    c.constant(names::A, 0);
    c.constant(names::B, 0);
    for f in names::F {
        c.function(f, -2);
    }
    for k in names::K {
        c.function(k, -1);
    }
    for v in names::FRENET {
        c.function(v, 0);
    }
    c.declare_nonzero(&Poly::symbol(Sym::new(names::B)));
    c
}

fn sym(name: &str) -> Expr {
    Expr::symbol(Sym::new(name))
}

/// t', n', b' on the Frenet basis: t' = κ n and b' = −τ n by the definitions of κ, n, τ;
/// n' = (b × t)' = b' × t + b × t'.
pub fn frenet_derivatives(ctx: &Context) -> [Vec3; 3] {
    let (kappa, tau) = (sym(names::KAPPA), sym(names::TAU));
    let t_s = Vec3::basis(1).scale(&kappa);
    let b_s = Vec3::basis(1).scale(&tau.neg());
    let (t, b) = (Vec3::basis(0), Vec3::basis(2));
    let n_s = b_s.cross(&t, ctx).add(&b.cross(&t_s, ctx));
    [t_s, n_s, b_s]
}

/// d/ds of a vector given on the Frenet basis: components differentiate, the basis turns.
pub fn d_ds(v: &Vec3, ctx: &Context) -> Result<Vec3, AlgebraError> {
    let basis_s = frenet_derivatives(ctx);
    let mut out = Vec3::zero();
    for i in 0..3 {
        out.0[i] = ctx.d_ds(&v.0[i])?;
    }
    for (i, e_s) in basis_s.iter().enumerate() {
        out = out.add(&e_s.scale(&v.0[i]));
    }
    Ok(out.reduce(ctx))
}

/// A material frame (d₁, d₂, d₃) on the Frenet basis.
#[derive(Clone, Debug)]
pub struct Frame {
    /// d₁, d₂, d₃.
    pub d: [Vec3; 3],
}

/// What the model says about a frame.
#[derive(Clone, Debug)]
pub struct FrameFacts {
    /// dᵢ·dⱼ = δᵢⱼ.
    pub orthonormal: bool,
    /// (d₁ × d₂)·d₃: +1 right-handed, −1 left-handed.
    pub orientation: Expr,
    /// The twist vector k = ½ Σ dᵢ × dᵢ'.
    pub twist: Vec3,
    /// Its components kᵢ = k·dᵢ.
    pub components: [Expr; 3],
    /// dᵢ' = k × dᵢ for every i.
    pub darboux_ok: bool,
}

impl Frame {
    /// Everything the model computes about this frame.
    pub fn facts(&self, ctx: &Context) -> Result<FrameFacts, AlgebraError> {
        let mut orthonormal = true;
        for i in 0..3 {
            for j in 0..3 {
                let want = if i == j { Expr::int(1) } else { Expr::zero() };
                if !ctx
                    .reduce(&self.d[i].dot(&self.d[j], ctx).sub(&want))
                    .is_zero()
                {
                    orthonormal = false;
                }
            }
        }
        let orientation = self.d[0].cross(&self.d[1], ctx).dot(&self.d[2], ctx);
        let derivs: Vec<Vec3> = self
            .d
            .iter()
            .map(|v| d_ds(v, ctx))
            .collect::<Result<_, _>>()?;
        let mut twist = Vec3::zero();
        for i in 0..3 {
            twist = twist.add(&self.d[i].cross(&derivs[i], ctx));
        }
        let twist = twist
            .scale(&Expr::rational(crate::algebra::q(1, 2)))
            .reduce(ctx);
        let components = std::array::from_fn(|i| twist.dot(&self.d[i], ctx));
        let darboux_ok = (0..3).all(|i| {
            twist
                .cross(&self.d[i], ctx)
                .add(&derivs[i].scale(&Expr::int(-1)))
                .is_zero(ctx)
        });
        Ok(FrameFacts {
            orthonormal,
            orientation,
            twist,
            components,
            darboux_ok,
        })
    }
}

/// The six scalar balance equations of the model on a material frame, as expressions that
/// vanish: `force[j]` = (F')·dⱼ with F = Σ Fᵢ dᵢ, and `moment[j]` = (M' + d₃ × F)·dⱼ with
/// M = k₁d₁ + a k₂d₂ + b k₃d₃ and kᵢ the frame's twist components.
#[derive(Clone, Debug)]
pub struct Balance {
    /// Projections of F' = 0.
    pub force: [Expr; 3],
    /// Projections of M' + d₃ × F = 0.
    pub moment: [Expr; 3],
    /// The energy density ½ M·k.
    pub energy_density: Expr,
}

/// The torque law's stiffnesses (1, a, b) on (d₁, d₂, d₃).
pub fn stiffness() -> [Expr; 3] {
    [Expr::int(1), sym(names::A), sym(names::B)]
}

/// Project the balance laws on `frame`.
pub fn balance(frame: &Frame, ctx: &Context) -> Result<Balance, AlgebraError> {
    let facts = frame.facts(ctx)?;
    let mut force_vec = Vec3::zero();
    for (i, f) in names::F.iter().enumerate() {
        force_vec = force_vec.add(&frame.d[i].scale(&sym(f)));
    }
    let stiff = stiffness();
    let mut m = Vec3::zero();
    for i in 0..3 {
        m = m.add(&frame.d[i].scale(&stiff[i].mul(&facts.components[i])));
    }
    let f_s = d_ds(&force_vec, ctx)?;
    let m_s = d_ds(&m, ctx)?;
    let moment_vec = m_s.add(&frame.d[2].cross(&force_vec, ctx));
    let force = std::array::from_fn(|j| f_s.dot(&frame.d[j], ctx));
    let moment = std::array::from_fn(|j| moment_vec.dot(&frame.d[j], ctx));
    let energy_density = ctx.reduce(&m.dot(&facts.twist, ctx).scale(&crate::algebra::q(1, 2)));
    Ok(Balance {
        force,
        moment,
        energy_density,
    })
}

/// The model's own statements of its laws, written with the symbols a ledger uses for
/// vectors, so that a printed law can be compared with them term by term.
pub mod laws {
    use super::*;

    /// t' − κn, n' − (derived), b' + τn: the Frenet–Serret equations as the model derives
    /// them (each expression vanishes).
    pub fn frenet(ctx: &Context) -> Vec<Expr> {
        let derivs = frenet_derivatives(ctx);
        names::FRENET
            .iter()
            .zip(derivs.iter())
            .map(|(v, d)| ctx.reduce(&sym(&format!("{v}_s")).sub(&d.as_symbolic())))
            .collect()
    }

    /// M − (κ₁d₁ + a κ₂d₂ + b κ₃d₃).
    pub fn torque(ctx: &Context) -> Expr {
        let stiff = stiffness();
        let mut rhs = Expr::zero();
        for i in 0..3 {
            rhs = rhs.add(
                &stiff[i]
                    .mul(&sym(names::K[i]))
                    .mul(&sym(&format!("d{}", i + 1))),
            );
        }
        ctx.reduce(&sym("M").sub(&rhs))
    }

    /// F' = 0 and M' + cross(d3, F) = 0.
    pub fn balance_laws(ctx: &Context) -> Vec<Expr> {
        vec![sym("F_s"), ctx.reduce(&sym("M_s").add(&sym("cross(d3,F)")))]
    }

    /// The energy density ½ M·k written with unknown components κᵢ on an orthonormal
    /// frame: computed from the torque law on the Frenet basis itself.
    pub fn energy_density(ctx: &Context) -> Expr {
        let stiff = stiffness();
        let mut m = Vec3::zero();
        let mut k = Vec3::zero();
        for i in 0..3 {
            let ki = sym(names::K[i]);
            m = m.add(&Vec3::basis(i).scale(&stiff[i].mul(&ki)));
            k = k.add(&Vec3::basis(i).scale(&ki));
        }
        ctx.reduce(&m.dot(&k, ctx).scale(&crate::algebra::q(1, 2)))
    }
}

/// The symbols [`energy_density_at`] gives values to, in its argument order.
const DENSITY_ARGUMENTS: [&str; 5] = [names::A, names::B, names::K[0], names::K[1], names::K[2]];

/// The terms of [`laws::energy_density`] as (coefficient, powers of a, b, κ₁, κ₂, κ₃), read
/// once from the exact polynomial.
fn density_terms() -> &'static [(f64, [i32; 5])] {
    static TERMS: std::sync::OnceLock<Vec<(f64, [i32; 5])>> = std::sync::OnceLock::new();
    TERMS.get_or_init(|| {
        let e = laws::energy_density(&base_context());
        assert!(
            e.denominator().is_empty(),
            "the model's energy density is a polynomial"
        );
        e.numerator()
            .terms()
            .map(|(m, c)| {
                let mut powers = [0i32; 5];
                for &(s, k) in m {
                    let i = DENSITY_ARGUMENTS
                        .iter()
                        .position(|n| Sym::new(n) == s)
                        .expect("the energy density is written in a, b and the κᵢ only");
                    powers[i] = k as i32;
                }
                (crate::algebra::poly::q_to_f64(c), powers)
            })
            .collect()
    })
}

/// The model's energy density ½ M·k ([`laws::energy_density`], the torque law's
/// stiffnesses 1, a, b on the twist components) in floating point: the exact polynomial
/// evaluated at `a`, `b` and `kappa` = (κ₁, κ₂, κ₃). The numerical layer's only density:
/// nothing else writes the formula again.
pub fn energy_density_at(a: f64, b: f64, kappa: [f64; 3]) -> f64 {
    let x = [a, b, kappa[0], kappa[1], kappa[2]];
    density_terms()
        .iter()
        .map(|(c, p)| {
            p.iter()
                .zip(x)
                .fold(*c, |t, (&k, v)| if k == 0 { t } else { t * v.powi(k) })
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame_from(d1: [&str; 3], d2: [&str; 3], d3: [&str; 3], ctx: &Context) -> Frame {
        let v = |c: [&str; 3]| Vec3(c.map(|s| crate::algebra::parse(s, ctx).expect("parses")));
        Frame {
            d: [v(d1), v(d2), v(d3)],
        }
    }

    #[test]
    fn frenet_normal_turns_as_minus_kappa_t_plus_tau_b() {
        let ctx = base_context();
        let [_, n_s, _] = frenet_derivatives(&ctx);
        assert_eq!(n_s, Vec3([sym("kappa").neg(), Expr::zero(), sym("tau")]));
    }

    #[test]
    fn the_frenet_frame_itself_has_the_darboux_vector_tau_t_plus_kappa_b() {
        let ctx = base_context();
        let f = frame_from(["1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"], &ctx);
        let facts = f.facts(&ctx).unwrap();
        assert!(facts.orthonormal && facts.darboux_ok);
        assert_eq!(facts.orientation, Expr::int(1));
        assert_eq!(facts.twist, Vec3([sym("tau"), Expr::zero(), sym("kappa")]));
    }

    #[test]
    fn a_left_handed_frame_is_detected() {
        let ctx = base_context();
        // d1 = -n sin + b cos, d2 = n cos + b sin, d3 = t (the paper's eq:localbas)
        let f = frame_from(
            ["0", "-sin(phi)", "cos(phi)"],
            ["0", "cos(phi)", "sin(phi)"],
            ["1", "0", "0"],
            &ctx,
        );
        let facts = f.facts(&ctx).unwrap();
        assert!(facts.orthonormal && facts.darboux_ok);
        assert_eq!(facts.orientation, Expr::int(-1));
    }

    #[test]
    fn the_numeric_energy_density_is_the_exact_one_evaluated() {
        use crate::algebra::q;
        use crate::tolerances::EXACT_VS_F64_REL;
        // the torque law's ½(κ₁² + a κ₂² + b κ₃²), by hand
        assert_eq!(
            energy_density_at(0.5, 2.0, [1.0, 2.0, 3.0]),
            0.5 * (1.0 + 0.5 * 4.0 + 2.0 * 9.0)
        );
        // and the exact polynomial at rational points, in exact arithmetic
        let e = laws::energy_density(&base_context());
        for (a, b, k) in [
            (q(1, 2), q(13, 10), [q(3, 5), q(-4, 5), q(7, 10)]),
            (q(17, 10), q(1, 20), [q(-2, 1), q(1, 3), q(5, 1)]),
        ] {
            let mut at = std::collections::HashMap::new();
            at.insert(Sym::new(names::A), a.clone());
            at.insert(Sym::new(names::B), b.clone());
            for (n, x) in names::K.iter().zip(&k) {
                at.insert(Sym::new(n), x.clone());
            }
            let exact = crate::algebra::poly::q_to_f64(&e.eval_exact(&at).unwrap());
            let f = |x: &crate::algebra::Q| crate::algebra::poly::q_to_f64(x);
            approx::assert_relative_eq!(
                energy_density_at(f(&a), f(&b), [f(&k[0]), f(&k[1]), f(&k[2])]),
                exact,
                max_relative = EXACT_VS_F64_REL
            );
        }
    }
}
