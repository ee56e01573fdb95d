//! The `residuals` subcommand, run as a binary.

use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kirchhoff-audit"))
        .args(args)
        .output()
        .expect("binary runs")
}

const SIX: [&str; 6] = [
    "eq:Krichhoff-helix-f1s",
    "eq:Krichhoff-helix-f2s",
    "eq:Krichhoff-helix-f3s",
    "eq:Krichhoff-helix-f1",
    "eq:Krichhoff-helix-f2",
    "eq:Krichhoff-helix-f3",
];

#[test]
fn json_for_the_untwisted_helix_has_six_labels_at_rounding_level() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1.3",
        "--k0",
        "0.8",
        "--tau0",
        "-0.4",
        "--modulus",
        "0.6",
        "--profile",
        "constant",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for label in SIX {
        let r = v[label]
            .as_f64()
            .unwrap_or_else(|| panic!("{label} missing in {v}"));
        assert!(
            r <= kirchhoff_audit::tolerances::RESIDUAL_ROUNDING_BOUND,
            "{label}: {r}"
        );
    }
}

#[test]
fn table_marks_failures_of_the_corrected_kink() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1.3",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--profile",
        "kink-corrected",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.starts_with("eq:Krichhoff-helix-f3s"))
        .unwrap();
    assert!(line.ends_with("FAILS"), "{text}");
    let line = text
        .lines()
        .find(|l| l.starts_with("eq:Krichhoff-helix-f3 "))
        .unwrap();
    assert!(line.ends_with("holds"), "{text}");
}

#[test]
fn bad_value_is_named() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "-1",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--modulus",
        "0.5",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("b = -1") && err.contains("b > 0"), "{err}");
}

#[test]
fn missing_and_unparsable_values_are_reported() {
    let out = run(&["residuals", "--a", "0.5", "--k0", "0.8", "--tau0", "0.4"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--b"));
    let out = run(&[
        "residuals",
        "--a",
        "half",
        "--b",
        "1",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("half"));
}

#[test]
fn modulus_and_parameter_are_exclusive() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--modulus",
        "0.5",
        "--parameter",
        "0.25",
    ]);
    assert!(!out.status.success());
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--modulus",
        "1.5",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("modulus = 1.5"));
}

#[test]
fn smooth_lattice_near_modulus_one_from_the_complementary_parameter() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1.3",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--complementary-parameter",
        "1e-14",
        "--profile",
        "smooth",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bound = kirchhoff_audit::tolerances::RESIDUAL_ROUNDING_BOUND;
    assert!(v["eq:Krichhoff-helix-f3"].as_f64().unwrap() <= bound, "{v}");
    assert!(
        v["eq:Krichhoff-helix-f1s"].as_f64().unwrap()
            >= kirchhoff_audit::tolerances::RESIDUAL_FAILURE_FLOOR,
        "{v}"
    );
}

#[test]
fn lattice_without_modulus_is_a_clear_error() {
    let out = run(&[
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1",
        "--k0",
        "0.8",
        "--tau0",
        "0.4",
        "--profile",
        "printed",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs an elliptic modulus"));
}
