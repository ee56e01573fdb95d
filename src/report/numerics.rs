//! The numerical cross-check section of the seed report: residual tables along the rod
//! (from `rod::crosscheck`), hard cases, the two ODE witnesses, and the figures. Only
//! formatting happens here; every number comes from the numerical layer.

use crate::rod::crosscheck::{ResidualRow, WitnessRow, residual_rows, witness_rows};
use crate::rod::params::{EllipticModulus, RodParams};
use crate::tolerances::{RESIDUAL_FAILURE_FLOOR, RESIDUAL_ROUNDING_BOUND};
use serde_json::{Value, json};

/// The reference point of the tables: a = 0.5, b = 1.3, k0 = 0.8, τ0 = 0.4, modulus 0.6.
pub fn reference_point() -> (RodParams, EllipticModulus) {
    (
        RodParams::new(0.5, 1.3, 0.8, 0.4).expect("valid reference parameters"),
        EllipticModulus::from_modulus(0.6).expect("valid modulus"),
    )
}

/// Hard cases: (name, parameters, modulus).
pub fn hard_cases() -> Vec<(&'static str, RodParams, EllipticModulus)> {
    let p = |a, b, k0, tau0| RodParams::new(a, b, k0, tau0).expect("valid hard-case parameters");
    let mu = |x| EllipticModulus::from_modulus(x).expect("valid modulus");
    vec![
        ("reference", p(0.5, 1.3, 0.8, 0.4), mu(0.6)),
        (
            "near the kink: 1 − m² = 1e-10",
            p(0.5, 1.3, 0.8, 0.4),
            EllipticModulus::from_complementary_parameter(1e-10).expect("valid"),
        ),
        ("m → 0: m = 1e-4", p(0.5, 1.3, 0.8, 0.4), mu(1e-4)),
        ("a → 1: a = 0.999", p(0.999, 1.3, 0.8, 0.4), mu(0.6)),
        ("a > 1: a = 1.7", p(1.7, 1.3, 0.8, 0.4), mu(0.6)),
        ("τ0 → 0: τ0 = 1e-8", p(0.5, 1.3, 0.8, 1e-8), mu(0.6)),
        ("k0 → 0: k0 = 1e-6", p(0.5, 1.3, 1e-6, 0.4), mu(0.6)),
        ("b small: b = 0.05", p(0.5, 0.05, 0.8, 0.4), mu(0.6)),
        ("b large: b = 50", p(0.5, 50.0, 0.8, 0.4), mu(0.6)),
    ]
}

/// A residual as the report shows it: at rounding level it is written as the bound, so the
/// report does not depend on the last bits of a rounding error.
pub fn show_residual(x: f64) -> String {
    if x <= RESIDUAL_ROUNDING_BOUND {
        format!("≤ {RESIDUAL_ROUNDING_BOUND:.0e} ✓")
    } else if x >= RESIDUAL_FAILURE_FLOOR {
        format!("{x:.2e} ✗")
    } else {
        format!("{x:.2e} ?")
    }
}

fn residual(rows: &[ResidualRow], profile: &str, label: &str) -> Option<f64> {
    rows.iter()
        .find(|r| r.profile == profile && r.label == label)
        .map(|r| r.max_scaled)
}

const TABLE_LABELS: [&str; 12] = [
    "eq:Krichhoff-helix-f1s",
    "eq:Krichhoff-helix-f2s",
    "eq:Krichhoff-helix-f3s",
    "eq:Krichhoff-helix-f3",
    "eq:Krichhoff-helix-sg",
    "eq:phi_s",
    "eq:dens",
    "eq:comb-1",
    "eq:comb-2",
    "eq:comb-3",
    "eq:comb-4",
    "eq:comb-5",
];

fn profiles(rows: &[ResidualRow]) -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for r in rows {
        if !out.contains(&r.profile) {
            out.push(r.profile);
        }
    }
    out
}

fn witness_table(rows: &[WitnessRow]) -> String {
    let mut out = String::from(
        "| witness | started on | periods | drift | error estimate | verdict |\n|---|---|---:|---:|---:|---|\n",
    );
    for w in rows {
        out.push_str(&format!(
            "| {} | {} | {} | {:.1e} | {:.1e} | {} |\n",
            if w.witness == "reduced" {
                "twist equation (drift of φ)"
            } else {
                "full Kirchhoff system (drift of κ, τ)"
            },
            w.profile,
            w.periods,
            w.drift,
            w.error_estimate,
            w.verdict
        ));
    }
    out
}

/// A link to an entry's section, by the anchor GitHub gives its heading.
fn entry_link(label: &str) -> String {
    format!("[`{label}`](#{})", super::markdown::github_slug(label))
}

/// Witness periods shown in the report.
pub const WITNESS_PERIODS: f64 = 20.0;

/// The Markdown section (empty for ledgers other than the seed paper's).
pub fn numerical_section(seed: bool) -> String {
    if !seed {
        return String::new();
    }
    let (p, mu) = reference_point();
    let rows = residual_rows(&p, &mu);
    let mut out = String::from("## Numerical cross-check\n\n");
    out.push_str(&format!(
        "Each equation is evaluated along the rod for each twist profile, from closed-form derivatives of the Jacobi functions (angle lifted \
         smoothly), and its residual is divided by the sum of the magnitudes of its terms. A form that holds stays at rounding level \
         (≤ {RESIDUAL_ROUNDING_BOUND:.0e}, marked ✓); one that fails shows an O(1) fraction of itself (≥ {RESIDUAL_FAILURE_FLOOR:.0e}, ✗). \
         $F_{{1}}$ and $F_{{2}}$ are defined by {f1} and {f2}, and $F_{{3}}$ by $\\cos\\phi \\cdot (\\text{{f1s}}) - \\sin\\phi \\cdot (\\text{{f2s}})$. \
         Reference point: $a = 0.5$, $b = 1.3$, $k_{{0}} = 0.8$, $\\tau_{{0}} = 0.4$, modulus $0.6$ (parameter $0.36$). Profiles: `printed` is \
         {periodic} as printed, `smooth` the corrected lattice $\\phi = \\arccos \\operatorname{{sn}}\\left(\\frac{{k_{{0}} w}}{{m}} s, m\\right)$, \
         `constant` the untwisted helix $\\phi = 0$, `kink-printed` and `kink-corrected` the kink as printed and as it solves the twist equation.\n\n",
        f1 = entry_link("eq:Krichhoff-helix-f1"),
        f2 = entry_link("eq:Krichhoff-helix-f2"),
        periodic = entry_link("eq:periodic"),
    ));
    let profs = profiles(&rows);
    out.push_str(&format!(
        "| equation | {} |\n|---|{}\n",
        profs.join(" | "),
        "---|".repeat(profs.len())
    ));
    for label in TABLE_LABELS {
        let cells: Vec<String> = profs
            .iter()
            .map(|pr| {
                residual(&rows, pr, label)
                    .map(show_residual)
                    .unwrap_or_else(|| "–".into())
            })
            .collect();
        out.push_str(&format!(
            "| {} | {} |\n",
            entry_link(label),
            cells.join(" | ")
        ));
    }
    out.push_str(
        "\nThe corrected lattice (`smooth`, $\\phi = \\arccos \\operatorname{sn}$) solves the twist equation and its first integral but not the force balance; \
         the lattice as printed fails the twist equation itself; the untwisted helix satisfies everything. This is the algebra's verdict, \
         seen in numbers.\n\n### Hard cases (corrected lattice)\n\n| case | sg | f1s | f2s | f3s |\n|---|---|---|---|---|\n",
    );
    for (name, p, mu) in hard_cases() {
        let r = residual_rows(&p, &mu);
        let cell = |l: &str| {
            residual(&r, "smooth", l)
                .map(show_residual)
                .unwrap_or_else(|| "–".into())
        };
        out.push_str(&format!(
            "| {name} | {} | {} | {} | {} |\n",
            cell("eq:Krichhoff-helix-sg"),
            cell("eq:Krichhoff-helix-f1s"),
            cell("eq:Krichhoff-helix-f2s"),
            cell("eq:Krichhoff-helix-f3s")
        ));
    }
    out.push_str(&ledger_table());
    out.push_str(&map_tables());
    out.push_str(&format!("\n### ODE witnesses ({WITNESS_PERIODS} periods, Dormand–Prince 5(4), error estimated by a second run at a hundredth of the tolerance)\n\n"));
    match witness_rows(&p, &mu, WITNESS_PERIODS) {
        Ok(w) => out.push_str(&witness_table(&w)),
        Err(e) => out.push_str(&format!("The witnesses could not be run: {e}.\n")),
    }
    out.push_str(
        "\nThe twist equation integrated from the corrected lattice's initial data reproduces it within the integrator's own error; the \
         full static Kirchhoff system started on the claimed solution leaves the helix (curvature and torsion drift far beyond the error \
         estimate), while the untwisted helix stays a helix.\n\n### Figures\n\n",
    );
    for (k, f) in super::plots::figure_captions().iter().enumerate() {
        out.push_str(&format!(
            "![{}](figures/{})\n\n**Figure {}.** {}\n\n",
            f.title,
            f.name,
            k + 1,
            f.caption
        ));
    }
    out
}

/// The same numbers as JSON (None for other ledgers).
pub fn numerical_json(seed: bool) -> Option<Value> {
    if !seed {
        return None;
    }
    let (p, mu) = reference_point();
    let rows = residual_rows(&p, &mu);
    let witnesses = witness_rows(&p, &mu, WITNESS_PERIODS).ok();
    Some(json!({
        "reference_point": {"a": 0.5, "b": 1.3, "k0": 0.8, "tau0": 0.4, "modulus": 0.6},
        "rounding_bound": RESIDUAL_ROUNDING_BOUND,
        "failure_floor": RESIDUAL_FAILURE_FLOOR,
        "residuals": rows,
        "witnesses": witnesses,
    }))
}

/// Every other equation entry of the seed ledger along the corrected lattice at the
/// reference point: printed and derived forms.
fn ledger_table() -> String {
    let Ok(ledger) = crate::audit::parse_ledger(super::SEED_LEDGER) else {
        return String::new();
    };
    let Ok(audit) = crate::audit::run(&ledger) else {
        return String::new();
    };
    let (p, mu) = reference_point();
    let Ok(profile) = crate::rod::profiles::TwistProfile::smooth_lattice(p, mu) else {
        return String::new();
    };
    let shown: Vec<&str> = TABLE_LABELS.to_vec();
    let rows: Vec<crate::audit::along::EntryResidual> =
        crate::audit::along::entry_residuals(&ledger, &audit, &profile)
            .into_iter()
            .filter(|e| {
                !shown.contains(&e.label.as_str()) && (e.printed.is_some() || e.derived.is_some())
            })
            .collect();
    let mut out = String::from(
        "\n### Other ledger entries along the corrected lattice\n\nEach equation entry of the ledger, printed and as derived from first principles, with its symbols given \
         their values along the corrected lattice at the reference point ($\\kappa_{i}$ and $F_{i}$ from the constitutive and balance equations, $C_{0}$ the \
         lattice's own constant in the meaning of [`eq:phi_s`](#eqphi_s), $2l = d$ one period). [`eq:compat-cond3`](#eqcompat-cond3) and \
         [`quartic-k0`](#quartic-k0) are conditions on the parameters, not identities: at the reference point they are simply not met.\n\n\
         | entry | printed | derived |\n|---|---|---|\n",
    );
    let show = |x: Option<f64>| x.map(show_residual).unwrap_or_else(|| "–".into());
    for r in rows {
        out.push_str(&format!(
            "| {} | {} | {} |\n",
            entry_link(&r.label),
            show(r.printed),
            show(r.derived)
        ));
    }
    out
}

/// Small tables beside the figures: the energy per period against the modulus (quadrature,
/// the corrected closed form, eq:E-periodic, the untwisted helix, the paper's inequality)
/// and the number of positive roots k0² of the paper's quartic at a few (a, b).
fn map_tables() -> String {
    use crate::rod::maps::{energy_over_modulus, quartic_roots_in_k0};
    let (p, _) = reference_point();
    let moduli = [0.2, 0.4, 0.6, 0.8, 0.95];
    let mut out = String::from(
        "\n### Energy per period of the corrected lattice (reference point)\n\n| modulus | quadrature | corrected closed form | eq:E-periodic | untwisted (helix3) | twisted lower? | paper's inequality |\n|---:|---:|---:|---:|---:|---|---|\n",
    );
    for (mu, e) in energy_over_modulus(&p, &moduli) {
        match e {
            Some(e) => out.push_str(&format!(
                "| {mu} | {:.6} | {:.6} | {} | {:.6} | {} | {} |\n",
                e.quadrature,
                e.corrected,
                e.paper
                    .map(|x| format!("{x:.6}"))
                    .unwrap_or_else(|| "–".into()),
                e.no_twist,
                if e.twist_is_lower() { "yes" } else { "no" },
                match e.paper_inequality_holds() {
                    Some(true) => "holds",
                    Some(false) => "fails",
                    None => "–",
                }
            )),
            None => out.push_str(&format!("| {mu} | – | – | – | – | – | – |\n")),
        }
    }
    out.push_str("\n### Positive roots k0 of the paper's quartic (τ0 = 1)\n\n| a \\ b | 0.05 | 0.5 | 1 | 2 |\n|---|---|---|---|---|\n");
    for a in [0.2, 0.5, 0.8, 0.95] {
        let cells: Vec<String> = [0.05, 0.5, 1.0, 2.0]
            .iter()
            .map(|&b| {
                let r = quartic_roots_in_k0(a, b, 1.0);
                if r.is_empty() {
                    "none".to_string()
                } else {
                    r.iter()
                        .map(|k| format!("{k:.4}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            })
            .collect();
        out.push_str(&format!("| {a} | {} |\n", cells.join(" | ")));
    }
    out
}
