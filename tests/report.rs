//! The report: the checked-in REPORT.md is what the code generates; the JSON carries the
//! schema the README documents; the command line writes and prints what it says.

use kirchhoff_audit::report::{self, audit_seed};
use std::process::Command;

#[test]
fn checked_in_report_equals_the_generated_one() {
    let audit = audit_seed().expect("seed ledger audits");
    let ledger = kirchhoff_audit::audit::parse_ledger(report::SEED_LEDGER).expect("seed ledger parses");
    let generated = report::markdown::render(&audit, &ledger, &report::numerical_section(true));
    let on_disk =
        std::fs::read_to_string(report::SEED_REPORT_PATH).expect("REPORT.md is checked in");
    assert!(
        generated == on_disk,
        "derivations/dandoloff-grahovski/REPORT.md is stale: run `cargo run --release -- report`"
    );
}

#[test]
fn json_has_the_documented_schema() {
    let audit = audit_seed().expect("seed ledger audits");
    let v = report::json::to_json(&audit, None);
    let entries = v["entries"].as_array().expect("entries is a list");
    assert_eq!(entries.len(), audit.entries.len());
    for e in entries {
        for key in ["label", "local", "global", "printed", "derived", "note"] {
            assert!(e.get(key).is_some(), "entry lacks `{key}`: {e}");
        }
        for key in ["local", "global"] {
            let w = e[key].as_str().expect("verdict is a string");
            assert!(
                ["holds", "convention", "typo", "fails"].contains(&w),
                "bad verdict {w}"
            );
        }
    }
    let labels: Vec<&str> = entries
        .iter()
        .map(|e| e["label"].as_str().unwrap_or(""))
        .collect();
    for required in [
        "eq:fren-ser",
        "eq:localbas",
        "eq:torque",
        "eq:Helast",
        "eq:Kirchhoff-m",
        "eq:kappa_0",
        "eq:Krichhoff-helix-f1s",
        "eq:Krichhoff-helix-f2s",
        "eq:Krichhoff-helix-f3s",
        "eq:Krichhoff-helix-f1",
        "eq:Krichhoff-helix-f2",
        "eq:Krichhoff-helix-f3",
        "eq:Krichhoff-helix-sg",
        "eq:periodic",
        "period-d",
        "eq:comb-1",
        "eq:comb-2",
        "eq:comb-3",
        "eq:comb-4",
        "eq:phi_s",
        "eq:comb-5",
        "eq:comb-poll",
        "eq:comb-coeff",
        "eq:comb-coeff:A",
        "eq:comb-coeff:B",
        "eq:comb-coeff:C",
        "eq:comb-poll2",
        "eq:dens",
        "eq:compat-cond",
        "eq:compat-cond2",
        "eq:compat-cond3",
        "quartic-k0",
        "quartic-k0-positive",
        "kink",
        "kink-s0-first",
        "kink-s0-energy",
        "kink-incompatible",
        "helix1",
        "eq:E-periodic",
        "helix3",
        "energy-inequality",
        "claim-A",
        "claim-B",
        "central-claim",
    ] {
        assert!(labels.contains(&required), "missing entry {required}");
    }
    assert_eq!(
        v["summary"]["global"]["fails"].as_u64(),
        Some(
            audit
                .entries
                .iter()
                .filter(|e| e.global == kirchhoff_audit::audit::Verdict::Fails)
                .count() as u64
        )
    );
}

#[test]
fn the_central_answer_is_the_obstruction() {
    let audit = audit_seed().expect("seed ledger audits");
    assert!(
        audit.central_answer.starts_with("No:"),
        "{}",
        audit.central_answer
    );
    assert!(
        audit.central_answer.contains("(1 - a)^4"),
        "{}",
        audit.central_answer
    );
    let central = audit
        .entries
        .iter()
        .find(|e| e.label == "central-claim")
        .expect("entry");
    assert_eq!(central.global, kirchhoff_audit::audit::Verdict::Fails);
}

#[test]
fn report_command_writes_the_report_and_prints_a_summary() {
    let dir = std::env::temp_dir().join(format!("ka-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out = dir.join("R.md");
    let o = Command::new(env!("CARGO_BIN_EXE_kirchhoff-audit"))
        .args(["report", "--out"])
        .arg(&out)
        .current_dir(&dir)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("Central question: No"), "{stdout}");
    let md = std::fs::read_to_string(&out).expect("written");
    assert!(md.starts_with("# Audit:"));
    let j = Command::new(env!("CARGO_BIN_EXE_kirchhoff-audit"))
        .args(["report", "--json", "--out"])
        .arg(dir.join("J.md"))
        .output()
        .expect("runs");
    let v: serde_json::Value = serde_json::from_slice(&j.stdout).expect("stdout is JSON");
    assert!(v["entries"].as_array().is_some_and(|e| e.len() > 40));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_command_names_a_missing_ledger() {
    let o = Command::new(env!("CARGO_BIN_EXE_kirchhoff-audit"))
        .args(["report", "--ledger", "/nonexistent/dir"])
        .output()
        .expect("runs");
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("/nonexistent/dir/ledger.txt"), "{err}");
}
