//! `cargo test` is the audit: one test per entry of the seed paper's ledger, named after
//! its label and the verdicts the ledger expects, asserting that the verdicts the engine
//! computes are exactly those. A change that flips a verdict fails here and must be
//! justified in the ledger.

use kirchhoff_audit::report::audit_seed;
use libtest_mimic::{Arguments, Failed, Trial};

fn main() {
    let args = Arguments::from_args();
    let trials = match audit_seed() {
        Err(e) => vec![Trial::test("ledger reads and audits", move || Err(Failed::from(e.to_string())))],
        Ok(audit) => audit
            .entries
            .into_iter()
            .map(|e| {
                let name = match e.expect {
                    Some((l, g)) => format!("{} [local {l}, global {g}]", e.label),
                    None => format!("{} [no expectation]", e.label),
                };
                Trial::test(name, move || match e.expect {
                    None => Err(Failed::from(format!(
                        "{}: the ledger records no expected verdicts (computed local {}, global {})",
                        e.label, e.local, e.global
                    ))),
                    Some((l, g)) if l == e.local && g == e.global => Ok(()),
                    Some((l, g)) => Err(Failed::from(format!(
                        "{}: expected local {l}, global {g}; computed local {}, global {}.\nglobal: {}\nlocal: {}",
                        e.label, e.local, e.global, e.note, e.local_note
                    ))),
                })
            })
            .collect(),
    };
    libtest_mimic::run(&args, trials).exit();
}
