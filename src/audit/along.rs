//! Every ledger entry evaluated along the rod: the printed and the derived (true) form of
//! each equation entry, with the symbols given their values on a numerical twist profile
//! (φ and its jets from the closed form, κᵢ and Fᵢ with their jets from the constitutive
//! and balance equations, C0 as the profile's own first-integral constant, K and E of the
//! profile's modulus). The residual is |Σ terms| / Σ |terms| of the numerator, maximised
//! over sample points: rounding level where the form holds along this profile.

use super::engine::{Audit, build_context};
use super::ledger::Ledger;
use crate::algebra::{Context, Expr, Pos, Sym, parse_equations, poly::q_to_f64};
use crate::rod::profiles::TwistProfile;
use crate::rod::residuals::{forces, sample_points};
use std::collections::HashMap;

/// One entry's largest scaled residuals along the rod (None: not evaluable there — a
/// vector equation, a claim, or a symbol with no value along a profile).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EntryResidual {
    /// The ledger label.
    pub label: String,
    /// Of the printed form.
    pub printed: Option<f64>,
    /// Of the derived (true) form.
    pub derived: Option<f64>,
}

fn equations(text: &str, ctx: &Context) -> Option<Vec<Expr>> {
    let mut out = Vec::new();
    for part in text.split(';') {
        let (_, eqs) = parse_equations(part.trim(), Pos { line: 1, col: 1 }, ctx).ok()?;
        out.extend(eqs);
    }
    Some(out)
}

fn scaled(e: &Expr, values: &HashMap<Sym, f64>) -> Option<f64> {
    let mut sum = 0.0;
    let mut mag = 0.0;
    for (m, c) in e.numerator().terms() {
        let mut t = q_to_f64(c);
        for &(s, k) in m {
            t *= values.get(&s)?.powi(k as i32);
        }
        sum += t;
        mag += t.abs();
    }
    Some(if mag == 0.0 { 0.0 } else { sum.abs() / mag })
}

fn point_values(profile: &TwistProfile, s: f64) -> HashMap<Sym, f64> {
    let p = profile.params();
    let (a, b, k0, tau0) = (p.a(), p.b(), p.k0(), p.tau0());
    let st = profile.state(s);
    let f = forces(p, &st);
    let mut v: HashMap<Sym, f64> = HashMap::new();
    let mut put = |n: &str, x: f64| {
        v.insert(Sym::new(n), x);
    };
    for (n, x) in [
        ("a", a),
        ("b", b),
        ("k0", k0),
        ("tau0", tau0),
        ("kappa", k0),
        ("tau", tau0),
        ("kappa_s", 0.0),
        ("tau_s", 0.0),
        ("pi", std::f64::consts::PI),
    ] {
        put(n, x);
    }
    put("sin(phi)", st.sin_phi);
    put("cos(phi)", st.cos_phi);
    for (n, x) in [
        ("phi_s", st.phi_s),
        ("phi_ss", st.phi_ss),
        ("phi_sss", st.phi_sss),
    ] {
        put(n, x);
    }
    for (name, jet) in [
        ("F1", f.f1),
        ("F2", f.f2),
        ("F3", f.f3),
        ("kappa1", f.k1),
        ("kappa2", f.k2),
        ("kappa3", f.k3),
    ] {
        for k in 0..jet.len {
            let n = if k == 0 {
                name.to_string()
            } else {
                format!("{name}_{}", "s".repeat(k))
            };
            put(&n, jet.v[k]);
        }
    }
    if a < 1.0 {
        put("w", ((1.0 - a) / b).sqrt());
    }
    if let Some(mu) = profile.modulus() {
        let m = mu.modulus();
        put("m", m);
        put("mp", mu.complementary_modulus());
        put(
            "K",
            crate::elliptic::complete_k_from_m1(mu.complementary_parameter()),
        );
        put(
            "E",
            crate::elliptic::complete_e_from_m1(mu.complementary_parameter()),
        );
    }
    // one period of the twist (2l = d) and the advance of φ over it; a kink's width
    if let Some(d) = profile.length_scale() {
        match profile.modulus() {
            Some(_) => {
                put("d", d);
                put("l", d / 2.0);
                put(
                    "dphi",
                    profile.state(d / 2.0).phi - profile.state(-d / 2.0).phi,
                );
            }
            None => put("s0", d),
        }
    }
    // the profile's own first-integral constant, in the meaning of eq:phi_s
    let st0 = profile.state(0.0);
    put(
        "C0",
        b * st0.phi_s * st0.phi_s - (1.0 - a) * k0 * k0 * st0.sin_phi * st0.sin_phi,
    );
    // the energy density along the rod
    let h = 0.5
        * (b * (tau0 + st.phi_s).powi(2) + (1.0 - a) * k0 * k0 * st.sin_phi.powi(2) + a * k0 * k0);
    put("h", h);
    put("H_s", h);
    v
}

/// Residuals of every equation entry along `profile` (several lengths of it).
pub fn entry_residuals(
    ledger: &Ledger,
    audit: &Audit,
    profile: &TwistProfile,
) -> Vec<EntryResidual> {
    let Ok(ctx) = build_context(ledger) else {
        return Vec::new();
    };
    let points: Vec<HashMap<Sym, f64>> = sample_points(profile, 3.0, 24)
        .iter()
        .map(|&s| point_values(profile, s))
        .collect();
    let worst = |eqs: &Option<Vec<Expr>>| -> Option<f64> {
        let eqs = eqs.as_ref()?;
        let mut w: f64 = 0.0;
        for e in eqs {
            for p in &points {
                w = w.max(scaled(e, p)?);
            }
        }
        Some(w)
    };
    audit
        .entries
        .iter()
        .map(|e| {
            let evaluable = |t: &str| {
                !t.contains("cross(")
                    && !t.contains("arccos")
                    && !t.contains("arctan")
                    && !t.contains("<=")
            };
            let printed = if e.printed_plain.is_empty() || !evaluable(&e.printed_plain) {
                None
            } else {
                equations(&e.printed_plain, &ctx)
            };
            let derived = e
                .derived_plain
                .as_deref()
                .filter(|t| {
                    evaluable(t)
                        && !t.contains("d1 = [")
                        && !t.contains("const")
                        && !t.starts_with("true")
                        && !t.starts_with("false")
                })
                .and_then(|t| equations(t, &ctx));
            EntryResidual {
                label: e.label.clone(),
                printed: worst(&printed),
                derived: worst(&derived),
            }
        })
        .collect()
}
