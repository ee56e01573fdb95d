//! The command line on hostile surroundings: a full disk or a closed pipe on standard output
//! ends with a clear message and a non-zero exit, never a panic; negative values are read in
//! every spelling.

use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_kirchhoff-audit");

fn residuals_args(tau0: &str) -> Vec<String> {
    [
        "residuals",
        "--a",
        "0.5",
        "--b",
        "1.3",
        "--k0",
        "0.8",
        "--tau0",
        tau0,
        "--modulus",
        "0.6",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn negative_values_are_read_in_every_spelling() {
    for tau0 in ["-1e-5", "-0.4", "-1", "-.5", "-1E+2"] {
        let out = Command::new(BIN)
            .args(residuals_args(tau0))
            .output()
            .expect("runs");
        assert!(
            out.status.success(),
            "--tau0 {tau0}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(String::from_utf8_lossy(&out.stdout).contains("eq:Krichhoff-helix-f1s"));
    }
}

#[test]
fn a_full_disk_on_standard_output_is_an_error_not_a_panic() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system: nothing to test
    };
    let out = Command::new(BIN)
        .args(residuals_args("0.4"))
        .stdout(Stdio::from(full))
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "exit 0 although nothing could be written"
    );
    assert!(err.contains("cannot write to standard output"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_closed_pipe_on_standard_output_is_an_error_not_a_panic() {
    let mut child = Command::new(BIN)
        .args(residuals_args("0.4"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    drop(child.stdout.take()); // the reader goes away before anything is written
    let out = child.wait_with_output().expect("ends");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        !out.status.success() && err.contains("cannot write to standard output"),
        "status {:?}: {err}",
        out.status
    );
}
