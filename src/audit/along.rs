//! Every ledger entry evaluated along the rod: the printed and the derived (true) form of
//! each equation entry, with the symbols given their values on a numerical twist profile
//! (φ and its jets from the closed form, κᵢ and Fᵢ with their jets from the constitutive
//! and balance equations, C0 as the profile's own first-integral constant, K and E of the
//! profile's modulus, the lengths under the names the ledger's steps give them, and what the
//! declarations imply: substitution sets, square roots, side relations; the modulus under
//! the name of the printed sn(…, M); what the true equations define: the integration
//! constant of a first integral at s = 0, a density pointwise). The residual is |Σ terms| / Σ |terms| of the numerator, maximised
//! over sample points: rounding level where the form holds along this profile.

use super::engine::{Audit, build_context};
use super::ledger::Ledger;
use super::step::First;
use super::verdict::Verdict;
use crate::algebra::{Context, Expr, Kind, Pos, Sym, parse_equations, poly::q_to_f64};
use crate::rod::profiles::TwistProfile;
use crate::rod::residuals::{forces, sample_points};
use crate::tolerances::RESIDUAL_ROUNDING_BOUND;
use std::collections::HashMap;

/// The values of the symbols at one point along the rod.
type Values = HashMap<Sym, f64>;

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
    /// Where along the rod (arc length) the printed form's residual is largest.
    pub printed_at: Option<f64>,
    /// Where the derived form's residual is largest.
    pub derived_at: Option<f64>,
    /// Of the printed form read as the ledger says: with the constants another entry's
    /// printed form defines, where the numerics block's `table:` reads the row so
    /// (`eq:dens with eq:dens:C0`); else as the audit's global verdict reads it, under the
    /// conventions that verdict names, where the verdict is `convention` and each of them
    /// substitutes values (`substitute C0 = C0/b`); None otherwise.
    pub printed_read: Option<f64>,
    /// Where that residual is largest.
    pub printed_read_at: Option<f64>,
}

/// The value substitutions of the named conventions, where every one of them is a
/// `substitute X = E, …` action whose right sides read in `ctx`; None otherwise (no
/// convention, or one that rewrites the profile or the frame).
fn convention_substitutions(
    names: &[String],
    ledger: &Ledger,
    ctx: &Context,
) -> Option<Vec<(Sym, Expr)>> {
    if names.is_empty() {
        return None;
    }
    let mut out = Vec::new();
    for n in names {
        let c = ledger.conventions.iter().find(|c| &c.name == n)?;
        let items = c.action.trim().strip_prefix("substitute ")?;
        for item in items.split(',') {
            let (x, e) = item.split_once('=')?;
            let e = crate::algebra::parse(e.trim(), ctx).ok()?;
            out.push((Sym::new(x.trim()), e));
        }
    }
    Some(out)
}

/// The definitions of constants a printed form makes: each part `X = E` (parts separated by
/// `;`) whose left side is a declared constant X, as (X, E): what a printed value such as
/// `C0 = (1 - a)/b*k0^2*(mp/m)^2` gives X.
fn printed_definitions(text: &str, ctx: &Context) -> Vec<(Sym, Expr)> {
    text.split(';')
        .filter_map(|part| {
            let (x, e) = part.split_once('=')?;
            let x = Sym::new(x.trim());
            if ctx.kind(x) != Some(Kind::Constant) || e.contains('=') {
                return None;
            }
            Some((x, crate::algebra::parse(e.trim(), ctx).ok()?))
        })
        .collect()
}

/// The values of a point with each substituted symbol given its substitute's value there
/// (all right sides evaluated on the original values, as a simultaneous substitution).
fn substituted(v: &HashMap<Sym, f64>, subs: &[(Sym, Expr)]) -> Option<HashMap<Sym, f64>> {
    let mut out = v.clone();
    for (x, e) in subs {
        out.insert(*x, e.eval_f64(v)?);
    }
    Some(out)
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

/// Values that the ledger's declarations imply, once the model's are known: the constant a
/// substitution set names for a model quantity (`kappa = k0` gives k0 the curvature), each
/// declared square root (`declare sqrt w = …`) and the positive root of each side relation
/// x² = r (`mp^2 = 1 - m^2`), whenever the right side evaluates and is not negative.
fn implied_values(v: &mut HashMap<Sym, f64>, ledger: &Ledger, ctx: &Context) {
    for (_, spec, _) in &ledger.definitions {
        for part in spec.split(',') {
            let Some((lhs, rhs)) = part.split_once('=') else {
                continue;
            };
            let (lhs, rhs) = (Sym::new(lhs.trim()), Sym::new(rhs.trim()));
            if ctx.kind(rhs).is_some()
                && !v.contains_key(&rhs)
                && let Some(&x) = v.get(&lhs)
            {
                v.insert(rhs, x);
            }
        }
    }
    // roots of roots: as many passes as there are roots and relations
    for _ in 0..(ctx.roots().len() + ctx.relations().len()) {
        let pending: Vec<(Sym, &Expr)> = ctx
            .roots()
            .iter()
            .map(|r| (r.sym, &r.radicand))
            .chain(ctx.relations().iter().map(|(x, r)| (*x, r)))
            .filter(|(x, _)| !v.contains_key(x))
            .collect();
        let mut progress = false;
        for (x, r) in pending {
            if let Some(r) = r.eval_f64(v)
                && r >= 0.0
            {
                v.insert(x, r.sqrt());
                progress = true;
            }
        }
        if !progress {
            break;
        }
    }
}

/// The names the ledger gives to the profile's constants: `period of P as D`,
/// `… with half-length L and twist-change T`, `solve X^2 of … along …` (the kink's width),
/// and the modulus M of each printed `sn(…, M)`.
#[derive(Default)]
struct LedgerNames {
    period: Vec<String>,
    half_length: Vec<String>,
    twist_change: Vec<String>,
    kink_width: Vec<String>,
    modulus: Vec<String>,
    /// The names of K, E (the declared modulus's complete integrals) and π.
    complete: (String, String),
    pi: String,
}

/// The last argument of each `sn(…, M)` in a printed text, when it is a plain name.
fn sn_moduli(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices("sn(") {
        if i > 0 && text[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
            continue; // part of a longer name
        }
        let mut depth = 0usize;
        let mut last_comma = None;
        for (j, ch) in text[i + 2..].char_indices() {
            match ch {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        if let Some(k) = last_comma {
                            let arg = text[i + 2 + k + 1..i + 2 + j].trim();
                            if !arg.is_empty()
                                && arg.chars().all(|c| c.is_alphanumeric() || c == '_')
                            {
                                out.push(arg.to_string());
                            }
                        }
                        break;
                    }
                }
                ',' if depth == 1 => last_comma = Some(j),
                _ => {}
            }
        }
    }
    out
}

impl LedgerNames {
    /// The names the ledger's steps give (periods, half-lengths, twist changes, kink
    /// widths, read from the typed steps) and its declarations (moduli, K, E, π).
    fn of(ledger: &Ledger, audit: &Audit, ctx: &Context) -> LedgerNames {
        let (k, e) = ctx.complete_integrals();
        let mut n = LedgerNames {
            complete: (k.name().to_string(), e.name().to_string()),
            pi: ctx.pi().name().to_string(),
            ..LedgerNames::default()
        };
        for e in &ledger.entries {
            if let Some((text, _)) = &e.printed {
                for m in sn_moduli(text) {
                    if !n.modulus.contains(&m) {
                        n.modulus.push(m);
                    }
                }
            }
        }
        for (_, step) in audit.entries.iter().flat_map(|e| e.operations.iter()) {
            match &step.first {
                First::Period { name, .. } => n.period.push(name.name().to_string()),
                First::IntegratePeriod {
                    half_length,
                    twist_change,
                    ..
                } => {
                    n.half_length.push(half_length.name().to_string());
                    n.twist_change.push(twist_change.name().to_string());
                }
                First::SolveSquare { scale, .. } => n.kink_width.push(scale.name().to_string()),
                _ => {}
            }
        }
        n
    }
}

/// Values the audit's own true equations define at a point: each symbol of the given kind
/// still without a value that one of the equations determines linearly, all its other
/// symbols known (the integration constant of a first integral; a density h = …). Returns
/// the values it added.
fn defined_values(
    v: &mut HashMap<Sym, f64>,
    eqs: &[&Vec<Expr>],
    ctx: &Context,
    kind: Kind,
) -> Vec<(Sym, f64)> {
    let mut added = Vec::new();
    for e in eqs.iter().flat_map(|set| set.iter()) {
        let unknown: Vec<Sym> = e
            .symbols()
            .into_iter()
            .filter(|s| !v.contains_key(s))
            .collect();
        let [x] = unknown.as_slice() else {
            continue;
        };
        if ctx.kind(*x) != Some(kind.clone()) {
            continue;
        }
        let c = e.coefficients_in(*x);
        let [a0, a1] = c.as_slice() else {
            continue;
        };
        if let (Some(p), Some(q)) = (a0.eval_f64(v), a1.eval_f64(v))
            && q != 0.0
        {
            v.insert(*x, -p / q);
            added.push((*x, -p / q));
        }
    }
    added
}

/// A value with the sum of the magnitudes of its numerator's terms (how much rounding it can
/// carry); `None` if a symbol has no value.
fn with_magnitude(e: &Expr, v: &HashMap<Sym, f64>) -> Option<(f64, f64)> {
    let value = e.eval_f64(v)?;
    let mut mag = 0.0;
    for (m, c) in e.numerator().terms() {
        let mut t = q_to_f64(c);
        for &(s, k) in m {
            t *= v.get(&s)?.powi(k as i32);
        }
        mag += t.abs();
    }
    let den = e.denominator_poly().eval_f64(v)?;
    Some((value, mag / den.abs()))
}

/// The integration constants the holding first integrals define (each constant symbol still
/// without a value that one of them determines linearly), from the candidate points (the
/// first is s = 0). Where the value is the same at every candidate to rounding (relative to
/// the size of the terms it is computed from, [`RESIDUAL_ROUNDING_BOUND`]), the profile has
/// that constant and it is taken where it is computed with the least cancellation (near
/// m = 1 a lattice's C0 is a small difference of large terms at s = 0, and exact where
/// sin φ = 0); along a profile that has no such constant, its value at s = 0.
fn integration_constants(
    candidates: &[HashMap<Sym, f64>],
    integrals: &[&Vec<Expr>],
    ctx: &Context,
) -> Vec<(Sym, f64)> {
    let mut out: Vec<(Sym, f64)> = Vec::new();
    for e in integrals.iter().flat_map(|set| set.iter()) {
        // (symbol, value, size of the terms it is computed from) at each candidate
        let mut at: Vec<(Sym, f64, f64)> = Vec::new();
        for v in candidates {
            let unknown: Vec<Sym> = e
                .symbols()
                .into_iter()
                .filter(|s| !v.contains_key(s) && !out.iter().any(|(x, _)| x == s))
                .collect();
            let [x] = unknown.as_slice() else {
                continue;
            };
            if ctx.kind(*x) != Some(Kind::Constant) {
                continue;
            }
            let mut v = v.clone();
            v.extend(out.iter().copied());
            let c = e.coefficients_in(*x);
            let [a0, a1] = c.as_slice() else {
                continue;
            };
            if let (Some((p, mag)), Some(q)) = (with_magnitude(a0, &v), a1.eval_f64(&v))
                && q != 0.0
                && (-p / q).is_finite()
            {
                at.push((*x, -p / q, mag / q.abs()));
            }
        }
        let Some(&(x, first, _)) = at.first() else {
            continue;
        };
        let best = at
            .iter()
            .filter(|(y, _, _)| *y == x)
            .min_by(|p, q| p.2.total_cmp(&q.2))
            .copied()
            .unwrap_or((x, first, 0.0));
        let constant = at.iter().all(|&(y, value, size)| {
            y == x && (value - best.1).abs() <= RESIDUAL_ROUNDING_BOUND * (size + best.2)
        });
        out.push((x, if constant { best.1 } else { first }));
    }
    out
}

fn point_values(profile: &TwistProfile, s: f64, names: &LedgerNames) -> HashMap<Sym, f64> {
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
        ("kappa", k0),
        ("tau", tau0),
        ("kappa_s", 0.0),
        ("tau_s", 0.0),
    ] {
        put(n, x);
    }
    put(&names.pi, std::f64::consts::PI);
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
    if let Some(q) = profile.parameter() {
        for n in &names.modulus {
            put(n, crate::rod::params::modulus(&q));
        }
        put(
            &names.complete.0,
            crate::elliptic::complete_k_from_m1(q.m1()),
        );
        put(
            &names.complete.1,
            crate::elliptic::complete_e_from_m1(q.m1()),
        );
    }
    // one period of the twist, its half (the half-length of the integrals) and the advance
    // of φ over it; a kink's width (named by the ledger's steps, `LedgerNames`)
    if let Some(len) = profile.length_scale() {
        match profile.parameter() {
            Some(_) => {
                for n in &names.period {
                    put(n, len);
                }
                for n in &names.half_length {
                    put(n, len / 2.0);
                }
                let turn = profile.state(len / 2.0).phi - profile.state(-len / 2.0).phi;
                for n in &names.twist_change {
                    put(n, turn);
                }
            }
            None => {
                for n in &names.kink_width {
                    put(n, len);
                }
            }
        }
    }
    // the model's energy density along the rod (the ledger's own density symbol, such as h,
    // is defined by its equations: `defined_values`)
    put("H_s", crate::rod::energy::energy_density(p, &st));
    v
}

/// Residuals of every equation entry along `profile` (several lengths of it).
pub fn entry_residuals(
    ledger: &Ledger,
    audit: &Audit,
    profile: &TwistProfile,
) -> Vec<EntryResidual> {
    let Ok((ctx, _)) = build_context(ledger) else {
        return Vec::new();
    };
    let names = LedgerNames::of(ledger, audit, &ctx);
    let evaluable = |t: &str| {
        !t.contains("cross(") && !t.contains("arccos") && !t.contains("arctan") && !t.contains("<=")
    };
    let derived: Vec<Option<Vec<Expr>>> = audit
        .entries
        .iter()
        .map(|e| {
            e.derived_plain
                .as_deref()
                .filter(|t| {
                    evaluable(t)
                        && !t.contains("d1 = [")
                        && !t.contains("const")
                        && !t.starts_with("true")
                        && !t.starts_with("false")
                })
                .and_then(|t| equations(t, &ctx))
        })
        .collect();
    let at = |s: f64| {
        let mut v = point_values(profile, s, &names);
        implied_values(&mut v, ledger, &ctx);
        v
    };
    // integration constants: the true first integral reads "… = const", so the constant's
    // name comes from a printed first integral the audit found to hold globally; its value
    // at s = 0 or a sample point, wherever it is computed most accurately (constant along
    // the profile, so the other points test it)
    let integrals: Vec<Vec<Expr>> = audit
        .entries
        .iter()
        .filter(|e| e.global == Verdict::Holds && e.step.contains("first-integral"))
        .filter_map(|e| equations(&e.printed_plain, &ctx))
        .collect();
    let integrals: Vec<&Vec<Expr>> = integrals.iter().collect();
    let all: Vec<&Vec<Expr>> = derived.iter().flatten().collect();
    let arcs = sample_points(profile, 3.0, 24);
    let candidates: Vec<HashMap<Sym, f64>> = std::iter::once(0.0)
        .chain(arcs.iter().copied())
        .map(&at)
        .collect();
    let constants = integration_constants(&candidates, &integrals, &ctx);
    let points: Vec<HashMap<Sym, f64>> = arcs
        .iter()
        .map(|&s| {
            let mut v = at(s);
            v.extend(constants.iter().copied());
            defined_values(&mut v, &all, &ctx, Kind::Function);
            v
        })
        .collect();
    // the largest residual and its arc length (a NaN is kept, so that it cannot hide),
    // with the point's values substituted as a convention reads them
    let worst_by =
        |eqs: &Option<Vec<Expr>>, read: &dyn Fn(&Values) -> Option<Values>| -> Option<(f64, f64)> {
            let eqs = eqs.as_ref()?;
            let mut w: (f64, f64) = (0.0, arcs.first().copied().unwrap_or(0.0));
            for e in eqs {
                for (p, &s) in points.iter().zip(&arcs) {
                    let r = scaled(e, &read(p)?)?;
                    if r > w.0 || r.is_nan() {
                        w = (r, s);
                    }
                }
            }
            Some(w)
        };
    let worst = |eqs: &Option<Vec<Expr>>| worst_by(eqs, &|p| Some(p.clone()));
    let printed_text = |label: &str| {
        audit
            .entries
            .iter()
            .find(|e| e.label == label)
            .map(|e| e.printed_plain.as_str())
    };
    audit
        .entries
        .iter()
        .zip(&derived)
        .map(|(e, derived)| {
            let printed = if e.printed_plain.is_empty() || !evaluable(&e.printed_plain) {
                None
            } else {
                equations(&e.printed_plain, &ctx)
            };
            let (p, d) = (worst(&printed), worst(derived));
            let with = ledger
                .numerics
                .as_ref()
                .and_then(|n| n.readings.iter().find(|(l, _)| *l == e.label));
            let read = if let Some((_, def)) = with {
                let defs =
                    printed_text(def).map_or_else(Vec::new, |t| printed_definitions(t, &ctx));
                (!defs.is_empty())
                    .then(|| worst_by(&printed, &|p| substituted(p, &defs)))
                    .flatten()
            } else if e.global == Verdict::Convention {
                convention_substitutions(&e.global_conventions, ledger, &ctx)
                    .and_then(|subs| worst_by(&printed, &|p| substituted(p, &subs)))
            } else {
                None
            };
            EntryResidual {
                label: e.label.clone(),
                printed: p.map(|x| x.0),
                derived: d.map(|x| x.0),
                printed_at: p.map(|x| x.1),
                derived_at: d.map(|x| x.1),
                printed_read: read.map(|x| x.0),
                printed_read_at: read.map(|x| x.1),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::sn_moduli;

    #[test]
    fn the_modulus_is_the_last_argument_of_each_sn() {
        assert_eq!(
            sn_moduli("phi = 2*arccos(sn(kappa0/m*sqrt((1 - a)/b)*s, m))"),
            vec!["m".to_string()]
        );
        assert_eq!(sn_moduli("x = sn(s, k1) + sn(2*s, k2)"), vec!["k1", "k2"]);
        // not a plain name, not sn itself, no modulus at all
        assert!(sn_moduli("x = sn(s, 1 - q)").is_empty());
        assert!(sn_moduli("x = asn(s, m) + sn(s)").is_empty());
    }
}
