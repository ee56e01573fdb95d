//! Markdown, HTML, JSON and plots of what the audit produced; nothing here computes a verdict.

pub mod equation;
pub mod findings;
pub mod html;
pub mod json;
pub mod markdown;
pub mod numbering;
pub mod numerics;
pub mod plots;
pub mod prose;
pub mod sections;

use crate::audit::{Audit, LedgerError, Verdict, parse_ledger, run};

/// The seed paper's ledger, embedded so that `report` works from any directory.
pub const SEED_LEDGER: &str = include_str!("../../derivations/dandoloff-grahovski/ledger.txt");

/// Where the seed paper's report lives in the repository.
pub const SEED_REPORT_PATH: &str = "derivations/dandoloff-grahovski/REPORT.md";

/// Audit the embedded seed ledger.
pub fn audit_seed() -> Result<Audit, LedgerError> {
    run(&parse_ledger(SEED_LEDGER)?)
}

/// Counts of (local, global) verdicts, in the order of [`Verdict::ALL`].
pub fn counts(audit: &Audit) -> ([usize; 4], [usize; 4]) {
    let mut local = [0; 4];
    let mut global = [0; 4];
    for e in &audit.entries {
        let idx = |v: Verdict| Verdict::ALL.iter().position(|w| *w == v).expect("listed");
        local[idx(e.local)] += 1;
        global[idx(e.global)] += 1;
    }
    (local, global)
}

/// A short plain-text summary for the terminal.
pub fn summary(audit: &Audit) -> String {
    let (l, g) = counts(audit);
    let mut out = format!(
        "{}\n{} entries audited.\n",
        audit.title,
        audit.entries.len()
    );
    out.push_str("verdict      local  global\n");
    for (i, v) in Verdict::ALL.iter().enumerate() {
        out.push_str(&format!("{:<12} {:>5}  {:>6}\n", v.as_str(), l[i], g[i]));
    }
    let mismatched: Vec<&str> = audit
        .entries
        .iter()
        .filter(|e| {
            e.expect
                .is_some_and(|(el, eg)| el != e.local || eg != e.global)
        })
        .map(|e| e.label.as_str())
        .collect();
    if !mismatched.is_empty() {
        out.push_str(&format!(
            "verdicts differing from the ledger's expectations: {}\n",
            mismatched.join(", ")
        ));
    }
    out.push_str(&format!("Central question: {}\n", audit.central_answer));
    out
}

pub use numerics::{numerical_json, numerical_section};
