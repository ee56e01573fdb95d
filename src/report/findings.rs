//! The report's findings sections, all read off the audit result: the errata in the paper's
//! own numbering with what each error leads to, what survives, the verdict rules as the
//! engine applies them, and the smooth lift of the lattice angle that the numbers use.
//! Nothing here decides a verdict; the lists are filters of the audit's entries and their
//! references (`AuditedEntry::references`), the numbers come from `rod::profiles`.

use super::markdown::{badge, github_slug, inline_markdown, short_note};
use super::numbering::Numbering;
use super::prose::{Vocabulary, inlines};
use crate::audit::{Audit, AuditedEntry, Ledger, Verdict};
use crate::elliptic::JacobiFixedM;
use crate::rod::profiles::TwistProfile;
use crate::tolerances::LATTICE_PHASE_ULPS;
use std::collections::{BTreeMap, BTreeSet};

/// One row of the errata: an entry whose global verdict is not `holds`, and the later
/// entries that inherit its error.
#[derive(Clone, Debug)]
pub struct Erratum<'a> {
    /// The entry.
    pub entry: &'a AuditedEntry,
    /// Labels of the later entries that inherit the error, in ledger order.
    pub consequences: Vec<&'a str>,
}

/// The labels each entry's steps refer to, keyed by label.
pub(crate) fn reference_map(audit: &Audit) -> BTreeMap<&str, Vec<String>> {
    audit
        .entries
        .iter()
        .map(|a| (a.label.as_str(), a.references.clone()))
        .collect()
}

/// An entry that holds but whose step gives a different result on the printed
/// predecessors than on the true ones (a fitted pattern such as `A cos²2φ + B cos 2φ + C`):
/// it holds as a form, but passes its predecessors' errors on to its successors.
fn passes_errors_on(e: &AuditedEntry) -> bool {
    e.global == Verdict::Holds
        && !e
            .derived_latex
            .as_deref()
            .is_some_and(|d| d.starts_with("\\text{"))
        && e.derived_local_plain.is_some()
        && e.derived_plain.is_some()
        && e.derived_local_plain != e.derived_plain
}

/// The errata: every entry whose global verdict is not `holds`, in ledger order, with its
/// consequences. For an entry that fails: the later entries that fail and use it, directly
/// or through entries that fail or that pass errors on (see [`passes_errors_on`]). For a
/// convention: the later entries read under the same convention. A typo has none by the
/// verdict's definition (the paper's next step uses the right form).
pub fn errata(audit: &Audit) -> Vec<Erratum<'_>> {
    let refs = reference_map(audit);
    let by_label: BTreeMap<&str, &AuditedEntry> = audit
        .entries
        .iter()
        .map(|e| (e.label.as_str(), e))
        .collect();
    audit
        .entries
        .iter()
        .filter(|e| e.global != Verdict::Holds)
        .map(|e| {
            let mut reached: BTreeSet<&str> = BTreeSet::new();
            if e.global == Verdict::Fails {
                let mut frontier = vec![e.label.as_str()];
                while let Some(x) = frontier.pop() {
                    for (y, ys_refs) in &refs {
                        let Some(ye) = by_label.get(y) else { continue };
                        let carries = ye.global == Verdict::Fails || passes_errors_on(ye);
                        if *y != e.label
                            && carries
                            && ys_refs.iter().any(|r| r == x)
                            && reached.insert(y)
                        {
                            frontier.push(y);
                        }
                    }
                }
                reached.retain(|l| by_label[l].global == Verdict::Fails);
            }
            if e.global == Verdict::Convention {
                let later = audit
                    .entries
                    .iter()
                    .skip_while(|x| x.label != e.label)
                    .skip(1);
                for x in later {
                    if x.local_conventions
                        .iter()
                        .chain(&x.global_conventions)
                        .any(|c| e.global_conventions.contains(c))
                    {
                        reached.insert(x.label.as_str());
                    }
                }
            }
            let consequences = audit
                .entries
                .iter()
                .map(|x| x.label.as_str())
                .filter(|l| reached.contains(l))
                .collect();
            Erratum {
                entry: e,
                consequences,
            }
        })
        .collect()
}

/// The first later entry whose step uses `label`: for a typo, the paper's next step.
fn next_user<'a>(audit: &'a Audit, label: &str) -> Option<&'a str> {
    let refs = reference_map(audit);
    audit
        .entries
        .iter()
        .skip_while(|x| x.label != label)
        .skip(1)
        .map(|x| x.label.as_str())
        .find(|x| refs.get(x).is_some_and(|r| r.iter().any(|r| r == label)))
}

/// A group of surviving entries: their local verdict and the operation of their step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurvivorGroup {
    /// Whether the paper's own step gives them (local verdict `holds`).
    pub local_holds: bool,
    /// The step's operation.
    pub step_kind: String,
    /// Labels, in ledger order.
    pub labels: Vec<String>,
}

/// What survives: the entries that hold globally, grouped by whether the paper's step gives
/// them and by the operation of their step, groups in the order of their first entry.
pub fn survivors(audit: &Audit) -> Vec<SurvivorGroup> {
    let mut groups: Vec<SurvivorGroup> = Vec::new();
    for local_holds in [true, false] {
        for e in audit
            .entries
            .iter()
            .filter(|e| e.global == Verdict::Holds && (e.local == Verdict::Holds) == local_holds)
        {
            let kind = e
                .operations
                .first()
                .map_or("", |s| s.1.first.keyword())
                .to_string();
            match groups
                .iter_mut()
                .find(|g| g.local_holds == local_holds && g.step_kind == kind)
            {
                Some(g) => g.labels.push(e.label.clone()),
                None => groups.push(SurvivorGroup {
                    local_holds,
                    step_kind: kind,
                    labels: vec![e.label.clone()],
                }),
            }
        }
    }
    groups
}

/// `(17) [`eq:comb-3`](#eqcomb-3)`: the paper's place and a link to the entry.
pub(crate) fn cited(label: &str, numbering: &Numbering) -> String {
    let link = format!("[`{label}`](#{})", github_slug(label));
    match numbering.place(label) {
        Some(p) if p.starts_with('(') => format!("{p} {link}"),
        Some(p) => format!("{link} ({p})"),
        None => link,
    }
}

/// Inline math as GitHub reads it (see `markdown::inline_markdown`): thin spaces spelled out.
fn math(tex: &str) -> String {
    inline_markdown(&[super::prose::Inline::Math(tex.to_string())], true)
}

fn is_claim(ledger: &Ledger, label: &str) -> bool {
    ledger
        .entries
        .iter()
        .any(|e| e.label == label && e.claim.is_some())
}

/// The errata table.
pub fn errata_section(
    audit: &Audit,
    ledger: &Ledger,
    numbering: &Numbering,
    v: &Vocabulary,
    printer: Option<&super::equation::EquationPrinter>,
) -> String {
    let rows = errata(audit);
    if rows.is_empty() {
        return "## Errata\n\nNone: every entry holds globally.\n\n".to_string();
    }
    let mut out = format!(
        "## Errata\n\nThe {} entries whose global verdict is not holds, in the paper's order and numbering (unnumbered formulas and \
         claims by their place in the text). Correct form: what the step gives on the true predecessors, written as an equation like the paper's (the terms that would carry a minus sign moved to the other side; the printed left side kept where the correct form is solved for it). Consequences of a failure: \
         the later entries that fail and use it, directly or through entries that fail or that hold as a form whose content comes \
         from their predecessors (here: {}). Of a convention: the later \
         entries read under the same convention. A typo has none: the paper's next step uses the right form.\n\n\
         {}| equation | printed | correct form | verdict | consequences |\n|---|---|---|---|---|\n",
        rows.len(),
        {
            let p: Vec<String> = audit
                .entries
                .iter()
                .filter(|e| passes_errors_on(e))
                .map(|e| cited(&e.label, numbering))
                .collect();
            if p.is_empty() {
                "none".to_string()
            } else {
                p.join(", ")
            }
        },
        {
            let texts: Vec<&str> = rows
                .iter()
                .flat_map(|r| {
                    [
                        Some(r.entry.printed_plain.as_str()),
                        r.entry.derived_plain.as_deref(),
                    ]
                })
                .flatten()
                .collect();
            let defs = super::sections::symbol_definitions(ledger, v, &texts);
            if defs.is_empty() {
                String::new()
            } else {
                format!("In the table: {}.\n\n", defs.join("; "))
            }
        }
    );
    for r in &rows {
        let e = r.entry;
        let printed = if is_claim(ledger, &e.label) {
            inline_markdown(&inlines(&e.printed_latex, v), true)
        } else {
            math(&e.printed_latex)
        };
        let correct = match e.derived_latex.as_deref() {
            Some(d) if d.starts_with("\\text{") => format!(
                "computed {}",
                d.trim_start_matches("\\text{").trim_end_matches('}')
            ),
            Some(d) => {
                math(&super::sections::shown_derived(e, printer).unwrap_or_else(|| d.to_string()))
            }
            None => inline_markdown(&short_note(&inlines(&e.note, v), 100), true),
        };
        let verdict = if e.global_conventions.is_empty() {
            badge(e.global).to_string()
        } else {
            let named: Vec<String> = e
                .global_conventions
                .iter()
                .map(|c| format!("`{c}`"))
                .collect();
            format!("{} ({})", badge(e.global), named.join(", "))
        };
        let consequences = if e.global == Verdict::Typo {
            match next_user(audit, &e.label) {
                Some(n) => format!("none: {} uses the corrected form", cited(n, numbering)),
                None => "none".to_string(),
            }
        } else if r.consequences.is_empty() {
            "none".to_string()
        } else {
            r.consequences
                .iter()
                .map(|l| cited(l, numbering))
                .collect::<Vec<_>>()
                .join(", ")
        };
        out.push_str(&format!(
            "| {} | {} | {} | {verdict} | {consequences} |\n",
            cited(&e.label, numbering),
            printed.replace('\n', " "),
            correct.replace('\n', " ")
        ));
    }
    out.push('\n');
    out
}

/// The survival list.
pub fn survival_section(audit: &Audit, numbering: &Numbering) -> String {
    let groups = survivors(audit);
    let total: usize = groups.iter().map(|g| g.labels.len()).sum();
    let mut out = format!(
        "## What survives\n\nThe {total} entries that hold globally, grouped by the operation of the paper's step (the step language's \
         word), in the paper's numbering.\n\n"
    );
    for (local_holds, heading) in [
        (
            true,
            "The paper's own step gives them (local verdict holds):",
        ),
        (
            false,
            "True, although the paper's own step does not give them (local verdict not holds):",
        ),
    ] {
        let mine: Vec<&SurvivorGroup> = groups
            .iter()
            .filter(|g| g.local_holds == local_holds)
            .collect();
        if mine.is_empty() {
            continue;
        }
        out.push_str(&format!("{heading}\n\n"));
        for g in mine {
            let items: Vec<String> = g.labels.iter().map(|l| cited(l, numbering)).collect();
            out.push_str(&format!("- `{}`: {}\n", g.step_kind, items.join(", ")));
        }
        out.push('\n');
    }
    out
}

/// The verdict rules, as `audit::engine` applies them, with the audit's own instances.
pub fn verdict_rules_section(audit: &Audit, numbering: &Numbering) -> String {
    let with = |pred: &dyn Fn(&AuditedEntry) -> bool| -> String {
        let l: Vec<String> = audit
            .entries
            .iter()
            .filter(|e| pred(e))
            .map(|e| cited(&e.label, numbering))
            .collect();
        if l.is_empty() {
            "none".into()
        } else {
            l.join(", ")
        }
    };
    let mut out = String::from(
        "## Verdict rules\n\nEvery entry's step is run twice: locally on the printed predecessors, globally on the true ones \
         (each predecessor rederived from the model). The result is compared with the printed form:\n\n",
    );
    out.push_str(
        "- **holds**: the step's result agrees with the printed form (up to a nonzero factor; for a claim, the claim is computed true).\n",
    );
    out.push_str(&format!(
        "- **convention**: the plain reading does not agree, but the printed form read under a convention the ledger names for the \
         entry (one, or all of them together) does; for several equations, each holds, some only under a convention. Here (locally or globally): {}.\n",
        with(&|e| e.global == Verdict::Convention || e.local == Verdict::Convention)
    ));
    out.push_str(&format!(
        "- **typo**: the printed form does not follow, and the paper's next step (the first later entry that uses it) fails on \
         the printed form but holds on its corrected form (its derivation from the printed predecessors, or its true form); the \
         next step is then judged on the corrected form. A claim cannot reveal a typo. Here (locally or globally): {}.\n",
        with(&|e| e.global == Verdict::Typo || e.local == Verdict::Typo)
    ));
    out.push_str(&format!(
        "- **fails**: none of the above. A step that is impossible on the given predecessors (a divisor that does not divide, no \
         scale solving the equation, one printed equation where the step yields several) is a computed finding: fails, with the \
         reason in its note. Here with such a reason (locally or globally): {}.\n",
        with(&|e| e.impossible.0 || e.impossible.1)
    ));
    out.push_str(
        "- A step the engine cannot carry out is an error at its ledger line, never a verdict: the audit stops and no report is written.\n\n",
    );
    out
}

/// The numbers of the smooth-lift section, from the code's own profiles at one point.
#[derive(Clone, Debug)]
pub struct LiftNumbers {
    /// The quarter period K (in x).
    pub quarter_period: f64,
    /// How many points of each range are compared.
    pub points: usize,
    /// Largest |φ − arccos sn x| over |x| < K.
    pub inside: f64,
    /// Largest |φ + arccos sn x| over K < x < 3K.
    pub beyond: f64,
    /// The allowed disagreement: [`LATTICE_PHASE_ULPS`] ulps of 1 + |φ|.
    pub bound: f64,
    /// |φ(s_K)| and arccos sn K.
    pub at_k: (f64, f64),
    /// dφ/ds of the lifted profile at s_K.
    pub lifted_slope: f64,
    /// One-sided slopes d/ds arccos sn x at s_K (left, right).
    pub arccos_slopes: (f64, f64),
    /// The jump of dφ/ds (hence of κ3) of the printed 2 arccos sn at s_K.
    pub printed_jump: f64,
    /// The reference point (a, b, k0, τ0, modulus).
    pub point: (f64, f64, f64, f64, f64),
}

/// arccos sn x in its well-conditioned form, atan2(|cn x|, sn x) (√(1 − sn²) = |cn|).
fn arccos_sn(j: &JacobiFixedM, x: f64) -> f64 {
    let (sn, cn, _) = j.sn_cn_dn(x);
    cn.abs().atan2(sn)
}

/// Evaluate the lifted lattice of `rod::profiles` (a < 1: φ = π/2 − am x) against the
/// arccos form at the report's reference point.
pub fn lift_numbers() -> Option<LiftNumbers> {
    let params = super::numerics::reference_point();
    let modulus = params.parameter()?;
    let smooth = TwistProfile::smooth_lattice(params).ok()?;
    let j = JacobiFixedM::new(modulus.m()).ok()?;
    let k = j.quarter_period();
    // the lifted angle repeats mod 2π after 4K in x: α = 4K/d
    let alpha = 4.0 * k / smooth.length_scale()?;
    let s_k = k / alpha;
    let n = 2000;
    let mut inside: f64 = 0.0;
    let mut beyond: f64 = 0.0;
    let mut bound: f64 = 0.0;
    for i in 1..n {
        let x = -k + 2.0 * k * i as f64 / n as f64;
        let phi = smooth.state(x / alpha).phi;
        inside = inside.max((phi - arccos_sn(&j, x)).abs());
        let y = x + 2.0 * k;
        let psi = smooth.state(y / alpha).phi;
        beyond = beyond.max((psi + arccos_sn(&j, y)).abs());
        bound = bound.max(LATTICE_PHASE_ULPS * f64::EPSILON * (1.0 + phi.abs().max(psi.abs())));
    }
    let h = 1e-6 * s_k;
    let f = |s: f64| arccos_sn(&j, alpha * s);
    let left = (f(s_k) - f(s_k - h)) / h;
    let right = (f(s_k + h) - f(s_k)) / h;
    let printed_jump =
        (2.0 * f(s_k + h) - 2.0 * f(s_k)) / h - (2.0 * f(s_k) - 2.0 * f(s_k - h)) / h;
    Some(LiftNumbers {
        quarter_period: k,
        points: n - 1,
        inside,
        beyond,
        bound,
        at_k: (smooth.state(s_k).phi.abs(), f(s_k)),
        lifted_slope: smooth.state(s_k).phi_s,
        arccos_slopes: (left, right),
        printed_jump,
        point: (
            params.a(),
            params.b(),
            params.k0(),
            params.tau0(),
            crate::rod::params::modulus(&modulus),
        ),
    })
}

/// A rounding-level number in LaTeX: `0`, or `2.8 \\times 10^{-17}`.
fn small(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let t = format!("{x:.1e}");
    match t.split_once('e') {
        Some((m, e)) => format!("{m} \\times 10^{{{e}}}"),
        None => t,
    }
}

/// The smooth-lift section, for a ledger that prints the lattice with arccos sn.
pub fn smooth_lift_section(audit: &Audit, numbering: &Numbering) -> String {
    let Some(lattice) = audit
        .entries
        .iter()
        .find(|e| e.printed_plain.contains("arccos(sn("))
    else {
        return String::new();
    };
    let Some(n) = lift_numbers() else {
        return String::new();
    };
    let (a, b, k0, tau0, mu) = n.point;
    let ok = |x: f64| if x <= n.bound { "≤" } else { ">" };
    let mut out = String::from("## The smooth lift\n\n");
    out.push_str(&format!(
        "The numbers of this report evaluate the lattice of {} as a smoothly lifted angle: with $x = \\frac{{k_0}}{{m}}\\sqrt{{\\frac{{1-a}}{{b}}}}\\thinspace s$ the \
         elliptic argument, the corrected angle is $\\phi = \\frac{{\\pi}}{{2}} - \\operatorname{{am}}(x)$ (and the printed one twice that, \
         $\\pi - 2\\operatorname{{am}}(x)$), which is smooth for every $x$ ($\\phi_x = -\\mathrm{{dn}}\\,x$).\n\n",
        cited(&lattice.label, numbering)
    ).replace("\\,x", "\\thinspace x"));
    out.push_str(&format!(
        "Checked at the reference point $a = {a}$, $b = {b}$, $k_0 = {k0}$, $\\tau_0 = {tau0}$, $m = {mu}$ ($K = {:.6}$), with \
         $\\arccos \\operatorname{{sn}} x$ evaluated as $\\operatorname{{atan2}}(\\lvert\\mathrm{{cn}}\\thinspace x\\rvert, \\operatorname{{sn}} x)$:\n\n",
        n.quarter_period
    ));
    out.push_str(&format!(
        "- For $\\lvert x\\rvert < K$, $\\arccos \\operatorname{{sn}} x = \\frac{{\\pi}}{{2}} - \\operatorname{{am}}(x)$: the largest difference at {} points is {} {:.0e} ({} ulps of $1 + \\lvert\\phi\\rvert$).\n",
        n.points, ok(n.inside), n.bound, LATTICE_PHASE_ULPS
    ));
    out.push_str(&format!(
        "- For $K < x < 3K$, $\\arccos \\operatorname{{sn}} x = \\operatorname{{am}}(x) - \\frac{{\\pi}}{{2}}$, the negative of the lifted angle (difference {} {:.0e}): the arccos form folds back at $x = K$ where the lift goes on.\n",
        ok(n.beyond), n.bound
    ));
    out.push_str(&format!(
        "- At $x = K$ both are zero ($\\lvert\\phi\\rvert = {}$, $\\arccos \\operatorname{{sn}} K = {}$): the arccos form is continuous there, but only continuous. \
         Its one-sided slopes $d\\phi/ds$ are ${:.4}$ and ${:.4}$ (difference quotients), against the lift's ${:.4} = -\\frac{{k_0}}{{m}}\\sqrt{{\\frac{{1-a}}{{b}}}}\\thinspace m'$; \
         so $\\kappa_3 = \\tau_0 + \\phi_s$ jumps by ${:.4}$ for $\\arccos \\operatorname{{sn}}$ and by ${:.4}$ for the printed $2\\arccos \\operatorname{{sn}}$, and $\\phi_{{ss}}$ is not defined there.\n\n",
        small(n.at_k.0),
        small(n.at_k.1),
        n.arccos_slopes.0,
        n.arccos_slopes.1,
        n.lifted_slope,
        n.arccos_slopes.1 - n.arccos_slopes.0,
        n.printed_jump
    ));
    out
}
