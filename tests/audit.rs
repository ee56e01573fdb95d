//! `cargo test` is the audit: one test per entry of every derivation under `derivations/`
//! (each `derivations/NAME/ledger.txt`), named `NAME::LABEL [local V, global V]` after the
//! verdicts its ledger expects, asserting that the verdicts the engine computes are exactly
//! those. A change that flips a verdict fails here and must be justified in the ledger. A
//! ledger that cannot be read or audited is one failing test naming the file and line.

use kirchhoff_audit::audit::{parse_ledger_bytes, run};
use libtest_mimic::{Arguments, Failed, Trial};
use std::path::Path;

fn trials_for(name: &str, path: &Path) -> Vec<Trial> {
    let audit = std::fs::read(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))
        .and_then(|bytes| {
            parse_ledger_bytes(&bytes)
                .and_then(|l| run(&l))
                .map_err(|e| format!("{}: {e}", path.display()))
        });
    match audit {
        Err(e) => vec![Trial::test(format!("{name}: ledger reads and audits"), move || {
            Err(Failed::from(e))
        })],
        Ok(audit) => audit
            .entries
            .into_iter()
            .map(|e| {
                let test_name = match e.expect {
                    Some((l, g)) => format!("{name}::{} [local {l}, global {g}]", e.label),
                    None => format!("{name}::{} [no expectation]", e.label),
                };
                Trial::test(test_name, move || match e.expect {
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
    }
}

fn main() {
    let args = Arguments::from_args();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("derivations");
    let mut dirs: Vec<_> = std::fs::read_dir(&root)
        .map(|rd| {
            rd.filter_map(Result::ok)
                .map(|d| d.path())
                .filter(|p| p.join("ledger.txt").is_file())
                .collect()
        })
        .unwrap_or_default();
    dirs.sort();
    let mut trials = Vec::new();
    if dirs.is_empty() {
        trials.push(Trial::test("derivations are found", move || {
            Err(Failed::from(format!(
                "no derivations/NAME/ledger.txt under {}",
                root.display()
            )))
        }));
    }
    for dir in dirs {
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        trials.extend(trials_for(&name, &dir.join("ledger.txt")));
    }
    libtest_mimic::run(&args, trials).exit();
}
