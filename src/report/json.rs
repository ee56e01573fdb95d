//! The report as JSON, for programs. Schema (see README): an object with `paper`,
//! `summary` (`local` and `global` counts per verdict), `central_answer`, `conventions`
//! and `entries`, each entry with `label`, `local`, `global`, `printed`, `derived`, `note`
//! and the rest of what the Markdown shows; [`report_json`] adds `central_proof` (the
//! proof sketch's steps), `errata` (with the paper's `place` and the `consequences`),
//! `survives` and `corrected_derivation`, all formulas in the ledger's plain syntax (and
//! `…_latex` where the Markdown shows a rearranged form).

use super::equation::EquationPrinter;
use super::numbering::Numbering;
use super::{counts, findings, sections};
use crate::audit::{Audit, Ledger, Verdict};
use serde_json::{Value, json};

/// The audit as a JSON value.
pub fn to_json(audit: &Audit, numerics: Option<Value>) -> Value {
    let (l, g) = counts(audit);
    let per = |c: [usize; 4]| {
        let mut m = serde_json::Map::new();
        for (i, v) in Verdict::ALL.iter().enumerate() {
            m.insert(v.as_str().to_string(), json!(c[i]));
        }
        Value::Object(m)
    };
    let entries: Vec<Value> = audit
        .entries
        .iter()
        .map(|e| {
            json!({
                "label": e.label,
                "local": e.local.as_str(),
                "global": e.global.as_str(),
                "printed": e.printed_plain,
                "printed_latex": e.printed_latex,
                "derived": e.derived_plain,
                "derived_latex": e.derived_latex,
                "derived_from_printed": e.derived_local_plain,
                "difference": e.difference_plain,
                "factor": e.factor,
                "note": e.note,
                "local_note": e.local_note,
                "conventions_local": e.local_conventions,
                "conventions_global": e.global_conventions,
                "dimension_issue": e.dimension_issue,
                "step": e.step,
                "remark": e.remark,
                "false_premises": e.false_premises,
                "ledger_line": e.line,
            })
        })
        .collect();
    let mut out = json!({
        "paper": audit.title,
        "summary": {"local": per(l), "global": per(g)},
        "central_answer": audit.central_answer,
        "conventions": audit.conventions.iter().map(|(n, m)| json!({"name": n, "meaning": m})).collect::<Vec<_>>(),
        "entries": entries,
    });
    if let Some(n) = numerics {
        out["numerics"] = n;
    }
    out
}

/// The central answer's proof sketch as JSON (plain syntax), or `{"error": …}`.
pub fn central_proof_json(audit: &Audit) -> Value {
    let p = match &audit.central_proof {
        Ok(p) => p,
        Err(e) => return json!({ "error": e }),
    };
    let pairs = |v: &[(String, String)]| -> Vec<Value> {
        v.iter()
            .map(|(n, x)| json!({"name": n, "value": x}))
            .collect()
    };
    json!({
        "frame": p.frame,
        "assumptions": pairs(&p.assumptions),
        "forces": pairs(&p.forces),
        "reduced_equations": {
            "force_combination": p.force_combination,
            "third_force": p.third_force,
            "twist_equation": p.twist_equation,
        },
        "first_integral": p.first_integral,
        "integration_constant": p.constant,
        "without_phi_ss": p.without_phi_ss,
        "linear_in_phi_s": p.linear_in_phi_s,
        "polynomial_in_cos_2phi": p.eliminant,
        "leading_coefficient": p.leading,
        "leading_coefficient_nonzero": p.leading_nonzero,
        "nonzero_conditions": p.conditions,
        "constant_twists_reason": p.constant_reason,
        "constant_twists": p.constant_twists.iter().map(|t| json!({
            "twist": t.angle,
            "all_equations_hold": t.holds,
            "forces": pairs(&t.forces),
            "residuals": t.residuals,
        })).collect::<Vec<_>>(),
    })
}

/// The findings sections as JSON: the errata in the paper's numbering, what survives and the
/// corrected derivation (the same lists the Markdown renders).
pub fn findings_json(audit: &Audit, ledger: &Ledger, numbering: &Numbering) -> Value {
    let printer = EquationPrinter::new(ledger);
    let place = |l: &str| numbering.place(l).map(str::to_string);
    let errata: Vec<Value> = findings::errata(audit)
        .iter()
        .map(|r| {
            let e = r.entry;
            json!({
                "label": e.label,
                "place": place(&e.label),
                "printed": e.printed_plain,
                "correct": e.derived_plain,
                "correct_latex": sections::shown_derived(e, printer.as_ref()),
                "verdict": e.global.as_str(),
                "conventions": e.global_conventions,
                "consequences": r.consequences,
            })
        })
        .collect();
    let survives: Vec<Value> = findings::survivors(audit)
        .iter()
        .map(|g| {
            json!({
                "step": g.step_kind,
                "papers_step_gives_it": g.local_holds,
                "entries": g.labels.iter().map(|l| json!({"label": l, "place": place(l)})).collect::<Vec<_>>(),
            })
        })
        .collect();
    let derivation: Vec<Value> = sections::corrected_derivation(audit, ledger, printer.as_ref())
        .iter()
        .map(|s| {
            json!({
                "label": s.label,
                "place": place(&s.label),
                "uses": s.uses,
                "printed_verdict": s.printed_verdict.as_str(),
                "claim_truth": s.claim_truth,
                "form": s.plain,
                "form_latex": s.latex,
            })
        })
        .collect();
    json!({
        "errata": errata,
        "survives": survives,
        "corrected_derivation": derivation,
    })
}

/// The whole report as JSON: [`to_json`] with `central_proof`, `errata`, `survives` and
/// `corrected_derivation` beside it.
pub fn report_json(
    audit: &Audit,
    ledger: &Ledger,
    numbering: &Numbering,
    numerics: Option<Value>,
) -> Value {
    let mut out = to_json(audit, numerics);
    out["central_proof"] = central_proof_json(audit);
    if let (Value::Object(o), Value::Object(f)) =
        (&mut out, findings_json(audit, ledger, numbering))
    {
        o.extend(f);
    }
    out
}
