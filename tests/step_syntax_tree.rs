//! The step language is read once, at load, into a typed syntax tree: every step of every
//! derivation under `derivations/` has its operations, what a form's slots say is checked
//! then (with the ledger's line and column), and the engine carries out the tree.

use kirchhoff_audit::audit::step::{First, Subst, Then};
use kirchhoff_audit::audit::{ErrorKind, Verdict, parse_ledger, run};

fn ledgers() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/derivations");
    for d in std::fs::read_dir(dir).expect("derivations/") {
        let path = d.expect("entry").path().join("ledger.txt");
        if let Ok(text) = std::fs::read_to_string(&path) {
            out.push((path.display().to_string(), text));
        }
    }
    assert!(
        out.len() >= 3,
        "the seed, its control and a second derivation"
    );
    out
}

/// The operation word a step starts with, past `on NAME:` and `not`.
fn first_word(step: &str) -> &str {
    let body = match step.strip_prefix("on ") {
        Some(rest) => rest.split_once(':').map_or(rest, |x| x.1),
        None => step,
    };
    let body = body.trim_start();
    let body = body.strip_prefix("not ").unwrap_or(body);
    body.split_whitespace().next().unwrap_or("")
}

#[test]
fn every_step_of_every_derivation_is_read_into_typed_operations() {
    for (path, text) in ledgers() {
        let ledger = parse_ledger(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        let audit = run(&ledger).unwrap_or_else(|e| panic!("{path}: {e}"));
        for (entry, audited) in ledger.entries.iter().zip(&audit.entries) {
            assert_eq!(
                audited.operations.len(),
                entry.steps.len(),
                "{path} {}",
                entry.label
            );
            for ((k, step), (k_text, text, _)) in audited.operations.iter().zip(&entry.steps) {
                assert_eq!(k, k_text, "{path} {}", entry.label);
                assert_eq!(step.text, text.trim());
                assert_eq!(
                    step.first.keyword(),
                    first_word(text),
                    "{path} {}",
                    entry.label
                );
                for (t, word) in step.then.iter().zip(text.split(" then ").skip(1)) {
                    assert_eq!(t.keyword(), first_word(word), "{path} {}", entry.label);
                }
                assert_eq!(step.then.len(), text.split(" then ").count() - 1);
                assert_eq!(step.negated, text.contains("not "));
            }
        }
    }
}

const TOY: &str = "\
title: toy
declare constant c 0
declare nonzero c
entry e1
printed: phi_ss = c*sin(phi)*cos(phi)
step: given
entry e2
printed: phi_ss/(2*c) = sin(phi)*cos(phi)/2
step: from e1 then divide by 2 * c
";

#[test]
fn a_divisor_is_a_whole_expression_read_at_load() {
    let ledger = parse_ledger(TOY).expect("ledger");
    let audit = run(&ledger).expect("audit");
    let e2 = &audit.entries[1];
    assert_eq!((e2.local, e2.global), (Verdict::Holds, Verdict::Holds));
    assert!(matches!(e2.operations[0].1.then[..], [Then::DivideBy(_)]));
}

fn load_error(text: &str) -> kirchhoff_audit::audit::LedgerError {
    let ledger = parse_ledger(text).expect("the ledger's lines are well formed");
    match run(&ledger) {
        Err(e) => e,
        Ok(_) => panic!("expected a load error"),
    }
}

#[test]
fn what_a_slot_says_is_checked_at_load_with_its_column() {
    // a limit to 2: the column of `2`
    let text = format!("{TOY}entry lim\nprinted: c = 0\nstep: leading c of e1 as c -> 2\n");
    let e = load_error(&text);
    assert_eq!(e.kind, ErrorKind::Step);
    assert!(e.message.contains("a limit is taken to 0 or to 1"), "{e}");
    let line = text.lines().nth(e.line - 1).expect("line");
    assert_eq!(&line[e.column - 1..], "2", "{e}");
    // an angle that is not a multiple of pi/2: the column of its value
    let text = format!("{TOY}entry q\nprinted: phi_ss = 0\nstep: substitute phi = pi/4 into e1\n");
    let e = load_error(&text);
    assert!(e.message.contains("multiple of pi/2"), "{e}");
    let line = text.lines().nth(e.line - 1).expect("line");
    assert!(line[e.column - 1..].starts_with("pi/4"), "{e}: {line}");
    // a coefficient that does not parse, in a combination
    let text = format!("{TOY}entry comb\nprinted: phi_ss = 0\nstep: combine (2 e1\n");
    let e = load_error(&text);
    assert_eq!(e.kind, ErrorKind::Step, "{e}");
    // `not` on an operation that gives no claim
    let text = format!("{TOY}entry neg\nclaim: no\nstep: not from e1\n");
    let e = load_error(&text);
    assert!(e.message.contains("`not` negates a claim"), "{e}");
}

#[test]
fn a_compatibility_claims_assumptions_are_values() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/derivations/helical-equilibria/ledger.txt"
    );
    let text = std::fs::read_to_string(path).expect("ledger");
    let ledger = parse_ledger(&text).expect("ledger");
    let audit = run(&ledger).expect("audit");
    // the constant-angle substitution is typed as such
    let across = audit
        .entries
        .iter()
        .flat_map(|e| e.operations.iter())
        .any(|(_, s)| {
            matches!(&s.first, First::Substitute { subs, .. }
                if subs.iter().any(|x| matches!(x, Subst::ConstantAngle { text, .. } if text == "pi/2")))
        });
    let on_across = audit
        .entries
        .iter()
        .flat_map(|e| e.operations.iter())
        .any(|(_, s)| s.on.as_deref() == Some("across"));
    assert!(
        across || on_across,
        "phi = pi/2 is read as a constant angle"
    );
    let bad = text.replacen(
        "step: compatible constant on frame with kappa = k0, tau = tau0",
        "step: compatible constant on frame with kappa from frame-twist, tau = tau0",
        1,
    );
    assert_ne!(bad, text);
    let e = load_error(&bad);
    assert!(e.message.contains("assumptions are values"), "{e}");
}
