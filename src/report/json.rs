//! The report as JSON, for programs. Schema (see README): an object with `paper`,
//! `summary` (`local` and `global` counts per verdict), `central_answer`, `conventions`
//! and `entries`, each entry with `label`, `local`, `global`, `printed`, `derived`, `note`
//! and the rest of what the Markdown shows.

use super::counts;
use crate::audit::{Audit, Verdict};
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
