//! Numbers as a second witness of the algebra: for every entry whose printed and derived
//! forms are equations, evaluate both in floating point at random points (every symbol
//! random, the side relations respected: sin² + cos² = 1, m'² = 1 − m², w² = (1 − a)/b).
//! Where the algebra says `holds` with factor λ, printed = λ·derived must hold to rounding;
//! where it says `fails`, the ratio printed/derived must not be constant.

use kirchhoff_audit::algebra::{Context, Expr, Pos, Sym, parse, parse_equations};
use kirchhoff_audit::audit::engine::build_context;
use kirchhoff_audit::audit::{Verdict, parse_ledger, run};
use kirchhoff_audit::report::SEED_LEDGER;
use kirchhoff_audit::tolerances::EXACT_VS_F64_REL;
use std::collections::HashMap;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
}

fn random_point(rng: &mut Lcg, symbols: &[Sym]) -> HashMap<Sym, f64> {
    let mut v: HashMap<Sym, f64> = HashMap::new();
    for s in symbols {
        v.insert(*s, 0.3 + 1.4 * rng.next());
    }
    // respect the side relations
    let a = 0.1 + 0.8 * rng.next();
    let b = 0.5 + 1.5 * rng.next();
    let m = 0.1 + 0.8 * rng.next();
    let theta = 6.0 * rng.next();
    v.insert(Sym::new("a"), a);
    v.insert(Sym::new("b"), b);
    v.insert(Sym::new("m"), m);
    v.insert(Sym::new("mp"), (1.0 - m * m).sqrt());
    v.insert(Sym::new("w"), ((1.0 - a) / b).sqrt());
    v.insert(Sym::new("sin(phi)"), theta.sin());
    v.insert(Sym::new("cos(phi)"), theta.cos());
    v
}

fn equations(text: &str, ctx: &Context) -> Option<Vec<Expr>> {
    let mut out = Vec::new();
    for part in text.split(';') {
        let part = part.trim();
        let (_, eqs) = parse_equations(part, Pos { line: 1, col: 1 }, ctx).ok()?;
        out.extend(eqs);
    }
    Some(out)
}

#[test]
fn numbers_and_algebra_agree_on_every_equation_entry() {
    let ledger = parse_ledger(SEED_LEDGER).expect("ledger");
    let (ctx, _) = build_context(&ledger).expect("context");
    let audit = run(&ledger).expect("audit");
    let mut rng = Lcg(0x5eed);
    let mut checked = 0;
    for e in &audit.entries {
        if !matches!(e.global, Verdict::Holds | Verdict::Fails) {
            continue;
        }
        let Some(derived) = &e.derived_plain else {
            continue;
        };
        if derived.contains("arccos")
            || derived.contains("arctan")
            || derived.starts_with("true")
            || derived.starts_with("false")
            || derived.contains("d1 = [")
        {
            continue;
        }
        let (Some(p), Some(d)) = (equations(&e.printed_plain, &ctx), equations(derived, &ctx))
        else {
            continue;
        };
        // projections are compared through the twist components (a reading of κᵢ), which
        // the random point does not reproduce: they are checked along the rod in
        // tests/crosscheck_verdicts.rs instead
        if p.len() != d.len()
            || e.printed_plain.contains("cross(")
            || e.step.starts_with("project")
            || e.step.contains(" then fit ")
        {
            continue;
        }
        let factors: Vec<String> = e
            .factor
            .clone()
            .map(|f| f.split("; ").map(str::to_string).collect())
            .unwrap_or_default();
        let mut symbols: Vec<Sym> = p.iter().chain(d.iter()).flat_map(|x| x.symbols()).collect();
        symbols.sort();
        symbols.dedup();
        for (i, (pe, de)) in p.iter().zip(&d).enumerate() {
            let lambda = factors.get(i).and_then(|f| parse(f, &ctx).ok());
            let squared = factors.get(i).is_some_and(|f| f.starts_with("(one root"));
            let mut ratios = Vec::new();
            // the derived form shown is normalised to the printed one (factor 1); the factor
            // reported relates the printed form to the raw derivation: either must hold
            let (mut worst_lambda, mut worst_one): (f64, f64) = (0.0, 0.0);
            for _ in 0..6 {
                let pt = random_point(&mut rng, &symbols);
                let (Some(pv), Some(dv)) = (pe.eval_f64(&pt), de.eval_f64(&pt)) else {
                    continue;
                };
                match e.global {
                    Verdict::Holds if !squared => {
                        let l = lambda.as_ref().and_then(|l| l.eval_f64(&pt)).unwrap_or(1.0);
                        let rel = |x: f64| (pv - x).abs() / pv.abs().max(x.abs()).max(1e-300);
                        worst_lambda = worst_lambda.max(rel(l * dv));
                        worst_one = worst_one.max(rel(dv));
                    }
                    _ => {
                        if dv.abs() > 1e-12 {
                            ratios.push(pv / dv);
                        }
                    }
                }
            }
            match e.global {
                Verdict::Holds if !squared => {
                    let worst = worst_lambda.min(worst_one);
                    assert!(
                        worst <= EXACT_VS_F64_REL,
                        "{} equation {}: the algebra says it holds (factor {lambda:?}), numbers differ by {worst:e}",
                        e.label,
                        i + 1
                    )
                }
                Verdict::Fails => {
                    let spread = ratios.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                        - ratios.iter().cloned().fold(f64::INFINITY, f64::min);
                    let all_fail_here = e.difference_plain.is_some();
                    if all_fail_here && ratios.len() >= 2 {
                        // a failing equation pair is not proportional: its ratio moves
                        // (only the first failing equation of a list is known to fail)
                        let first_failing = p.iter().zip(&d).position(|(x, y)| {
                            kirchhoff_audit::algebra::proportionality(x, y, &ctx).is_none()
                        });
                        if first_failing == Some(i) {
                            assert!(
                                spread > kirchhoff_audit::tolerances::NONPROPORTIONAL_RATIO_SPREAD,
                                "{} equation {}: the algebra says it fails, yet printed/derived is constant ({ratios:?})",
                                e.label,
                                i + 1
                            );
                        }
                    }
                }
                _ => {}
            }
            checked += 1;
        }
    }
    assert!(
        checked >= 25,
        "only {checked} equations were checked numerically"
    );
}

#[test]
fn ledger_entries_along_the_corrected_lattice_agree_with_the_algebra() {
    use kirchhoff_audit::audit::along::entry_residuals;
    use kirchhoff_audit::rod::params::RodParams;
    use kirchhoff_audit::rod::profiles::TwistProfile;
    use kirchhoff_audit::tolerances::{RESIDUAL_FAILURE_FLOOR, RESIDUAL_ROUNDING_BOUND};
    let ledger = parse_ledger(SEED_LEDGER).expect("ledger");
    let audit = run(&ledger).expect("audit");
    let p = RodParams::new(0.5, 1.3, 0.8, 0.4)
        .and_then(|p| p.with_modulus(0.6))
        .expect("params");
    let lattice = TwistProfile::smooth_lattice(p).expect("profile");
    let rows = entry_residuals(&ledger, &audit, &lattice);
    let get = |l: &str| {
        rows.iter()
            .find(|r| r.label == l)
            .unwrap_or_else(|| panic!("no {l}"))
            .clone()
    };
    // identities of the model and consequences of the twist equation hold along the lattice
    for l in [
        "eq:Helast",
        "eq:kappa_0",
        "helix1",
        "helix1:euler-lagrange",
        "period-d",
        "eq:Krichhoff-helix-f1",
    ] {
        let r = get(l);
        assert!(
            r.printed.is_some_and(|x| x <= RESIDUAL_ROUNDING_BOUND),
            "{l}: {r:?}"
        );
        assert!(
            r.derived.is_some_and(|x| x <= RESIDUAL_ROUNDING_BOUND),
            "{l}: {r:?}"
        );
    }
    // the C0 printed in eq:dens is the constant of eq:phi_s divided by b: its printed value
    // is off along the lattice, the derived one is right
    let r = get("eq:dens:C0");
    assert!(
        r.printed.is_some_and(|x| x >= RESIDUAL_FAILURE_FLOOR),
        "{r:?}"
    );
    assert!(
        r.derived.is_some_and(|x| x <= RESIDUAL_ROUNDING_BOUND),
        "{r:?}"
    );
    // vector equations and claims are not equations along the rod
    assert_eq!(get("eq:fren-ser").printed, None);
    assert_eq!(get("central-claim").printed, None);
}
