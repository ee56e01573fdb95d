//! The batch command line, run as a binary: `eval jacobi`, `eval complete`,
//! `elliptic-report --json`.

use std::io::Write;
use std::process::{Command, Stdio};

/// The binary's batch module, for its constants (it lives on the binary's side, not in the
/// library).
#[allow(dead_code)]
#[path = "../src/bin/kirchhoff-audit/elliptic_cli.rs"]
mod elliptic_cli;

fn run(args: &[&str], stdin: &str) -> (bool, String, String) {
    let (code, out, err) = run_bytes(args, stdin.as_bytes());
    (code == Some(0), out, err)
}

/// As `run`, for input that need not be UTF-8; returns the exit code itself.
fn run_bytes(args: &[&str], stdin: &[u8]) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kirchhoff-audit"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // a command that refuses its input may exit before reading all of it: a broken pipe
    // here is that, and its exit status and messages are what the tests check
    match child.stdin.take().expect("stdin").write_all(stdin) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => panic!("write stdin: {e}"),
        _ => {}
    }
    let out = child.wait_with_output().expect("the binary finishes");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The exit code of a malformed input (`ExitCode::FAILURE`).
const MALFORMED: Option<i32> = Some(1);

#[test]
fn eval_jacobi_writes_one_row_per_input_with_17_digits() {
    let (ok, out, _) = run(
        &["eval", "jacobi"],
        "u,m\n0.5,0.3\n1e-300,0\nnan,0.5\ninf,1\n",
    );
    assert!(ok);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "sn,cn,dn,am");
    assert_eq!(lines.len(), 5);
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    let (sn, cn, dn) = kirchhoff_audit::elliptic::jacobi_sn_cn_dn(0.5, 0.3);
    assert_eq!(first[..3], [sn, cn, dn]);
    // 17 significant digits: d.dddddddddddddddde±x
    let mantissa = lines[1]
        .split(',')
        .next()
        .unwrap()
        .split('e')
        .next()
        .unwrap();
    assert_eq!(mantissa.chars().filter(|c| c.is_ascii_digit()).count(), 17);
    assert_eq!(lines[3], "NaN,NaN,NaN,NaN");
    assert!(lines[4].starts_with("1.0000000000000000e0,0.0000000000000000e0,"));
}

#[test]
fn eval_jacobi_takes_the_complementary_parameter() {
    let (ok, out, _) = run(&["eval", "jacobi"], "u,m1\n2.0,1e-300\n");
    assert!(ok);
    let row: Vec<f64> = out
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let (sn, cn, dn) = kirchhoff_audit::elliptic::jacobi_sn_cn_dn_from_m1(2.0, 1e-300);
    assert_eq!(row[..3], [sn, cn, dn]);
}

#[test]
fn eval_complete_spells_infinity() {
    let (ok, out, _) = run(&["eval", "complete"], "m\n0\n1\n2\n");
    assert!(ok);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "K,E");
    assert_eq!(lines[1], "1.5707963267948966e0,1.5707963267948966e0");
    assert_eq!(lines[2], "inf,1.0000000000000000e0");
    assert_eq!(lines[3], "NaN,NaN");
    let (ok, out, _) = run(&["eval", "complete"], "m1\n1e-300\n");
    assert!(ok && out.lines().nth(1).unwrap().starts_with("3.4677405831022"));
}

#[test]
fn malformed_row_fails_naming_row_and_column_and_writes_nothing() {
    let (ok, out, err) = run(&["eval", "jacobi"], "u,m\n0.5,0.3\n0.7,zero\n0.9,0.1\n");
    assert!(!ok);
    assert!(out.is_empty(), "partial output: {out}");
    assert!(err.contains("row 3") && err.contains("column m"), "{err}");
    let (ok, out, err) = run(&["eval", "complete"], "m\n0.5\n0.2,0.3\n");
    assert!(!ok && out.is_empty());
    assert!(err.contains("row 3, column 2:"), "{err}");
    // too many fields: the first extra one is named, counted from 1
    let (ok, out, err) = run(&["eval", "jacobi"], "u,m\n1,2,3,4\n");
    assert!(!ok && out.is_empty());
    assert!(
        err.contains("row 2, column 3:") && err.contains("found 4"),
        "{err}"
    );
    let (ok, out, err) = run(&["eval", "complete"], "k\n0.5\n");
    assert!(!ok && out.is_empty() && err.contains("header"), "{err}");
}

/// Runs `args` on `input` and checks the malformed-input exit, an empty stdout and that
/// stderr contains every one of `needles`.
fn assert_malformed(args: &[&str], input: &[u8], needles: &[&str]) {
    let (code, out, err) = run_bytes(args, input);
    assert_eq!(code, MALFORMED, "{err}");
    assert!(out.is_empty(), "partial output: {out}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

#[test]
fn non_utf8_row_fails_naming_row_and_column_and_writes_nothing() {
    assert_malformed(
        &["eval", "jacobi"],
        b"u,m\n0.5,0.3\n\xff,0.3\n",
        &["input row 3, column u:", "not valid UTF-8"],
    );
    // The first field that is not UTF-8 is the one named, not the first field.
    assert_malformed(
        &["eval", "jacobi"],
        b"u,m\n0.5,0.3\n0.1,0.\xc3\n",
        &["input row 3, column m:"],
    );
}

#[test]
fn interior_blank_line_fails_naming_the_row_and_trailing_ones_are_ignored() {
    assert_malformed(
        &["eval", "jacobi"],
        b"u,m\n0.5,0.3\n\n0.2,0.1\n",
        &["input row 3,", "the row is empty"],
    );
    // Whitespace only is blank too; the first blank line of a run is named.
    assert_malformed(
        &["eval", "complete"],
        b"m\n0.5\n \t\n\n0.2\n",
        &["input row 3,", "the row is empty"],
    );
    // Blank lines after the last row are ignored: one output row per input row.
    let (ok, out, err) = run(&["eval", "complete"], "m\n0.5\n0.2\n\n \r\n\n");
    assert!(ok, "{err}");
    assert_eq!(out.lines().count(), 3, "{out}");
}

#[test]
fn literal_out_of_the_double_range_fails_naming_row_and_column() {
    assert_malformed(
        &["eval", "jacobi"],
        b"u,m\n0.5,0.3\n1e400,0.3\n",
        &["input row 3, column u:", "out of the double range"],
    );
    assert_malformed(
        &["eval", "complete"],
        b"m\n-1e400\n",
        &["input row 2, column m:"],
    );
    // A non-zero literal that rounds to zero is refused too.
    assert_malformed(
        &["eval", "jacobi"],
        b"u,m\n0.5,1e-400\n",
        &["input row 2, column m:", "below the double range"],
    );
    // The explicit spellings of infinity and NaN, subnormals and zeros still go through.
    let (ok, out, err) = run(
        &["eval", "jacobi"],
        "u,m\ninf,0.3\n-inf,0\ninfinity,NaN\n5e-324,0e400\n-0,0.000\n",
    );
    assert!(ok, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 6, "{out}");
    assert!(lines[4].starts_with("4.9406564584124654e-324,"), "{out}");
}

#[test]
fn elliptic_report_json_has_every_routine_with_its_figures() {
    let (ok, out, _) = run(&["elliptic-report", "--json"], "");
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
    let routines = v["routines"].as_array().expect("routines");
    assert!(routines.len() >= 8);
    let extended = v["extended"]["rows"].as_array().expect("extended rows");
    assert!(extended.len() >= 20);
    // a NaN or an infinity is written as null, which `as_f64` rejects
    let number = |r: &serde_json::Value, key: &str| -> f64 {
        r[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} is not a number in {r}"))
    };
    for (unit, rows) in [
        (number(&v, "sin_ns_per_call"), routines),
        (number(&v["extended"], "sin_ns_per_call"), extended),
    ] {
        assert!(unit.is_finite() && unit > 0.0, "sin unit {unit}");
        for r in rows {
            let (ns, sin_eq) = (number(r, "ns_per_call"), number(r, "sin_equivalents"));
            assert!(ns.is_finite() && ns > 0.0, "ns_per_call in {r}");
            assert!(sin_eq.is_finite() && sin_eq > 0.0, "sin_equivalents in {r}");
            approx::assert_relative_eq!(
                sin_eq * unit,
                ns,
                max_relative = kirchhoff_audit::tolerances::REPORT_PRINTED_RATIO_REL
            );
            let (max, median) = (number(r, "max_ulp"), number(r, "median_ulp"));
            assert!(max.is_finite() && median.is_finite(), "errors in {r}");
            assert!(0.0 <= median && median <= max, "median and max in {r}");
        }
    }
    let fast = routines
        .iter()
        .find(|r| r["routine"] == "jacobi_sn_cn_dn (fresh m)")
        .unwrap();
    assert!(fast["max_ulp"].as_f64().unwrap() <= 2.0);
}

/// An error message quotes at most a short, escaped excerpt of the offending field: a 1 MB
/// field is cut, a NUL byte and a byte-order mark are shown as escapes, never raw.
#[test]
fn eval_errors_quote_a_short_escaped_excerpt() {
    use elliptic_cli::EXCERPT_CHARS;
    let long = format!("u,m\n{},0.5\n", "7".repeat(1 << 20).replacen('7', "x", 1));
    let (code, out, err) = run_bytes(&["eval", "jacobi"], long.as_bytes());
    assert_eq!(code, MALFORMED);
    assert!(out.is_empty());
    assert!(err.len() < 10 * EXCERPT_CHARS + 400, "{} bytes", err.len());
    assert!(err.contains("bytes in all"), "{err}");
    let (code, _, err) = run_bytes(&["eval", "jacobi"], b"u,m\n1\x002,0.5\n");
    assert_eq!(code, MALFORMED);
    assert!(!err.contains('\0') && err.contains("\\u{0}"), "{err:?}");
    let (code, _, err) = run_bytes(&["eval", "jacobi"], "u,m\n\u{feff}1.5,0.5\n".as_bytes());
    assert_eq!(code, MALFORMED);
    assert!(
        !err.contains('\u{feff}') && err.contains("\\u{feff}"),
        "{err:?}"
    );
    let (code, _, err) = run_bytes(&["eval", "jacobi"], "\u{feff}u,m\n1,0.5\n".as_bytes());
    assert_eq!(code, MALFORMED);
    assert!(
        !err.contains('\u{feff}') && err.contains("\\u{feff}"),
        "{err:?}"
    );
    let mut bad = b"u,m\n1,".to_vec();
    bad.extend(std::iter::repeat_n(0xffu8, 1 << 16));
    bad.push(b'\n');
    let (code, _, err) = run_bytes(&["eval", "jacobi"], &bad);
    assert_eq!(code, MALFORMED);
    assert!(err.len() < 10 * EXCERPT_CHARS + 400, "{} bytes", err.len());
}

/// `--tier accurate` gives the accurate tier's values, the default the fast tier's.
#[test]
fn eval_jacobi_tiers() {
    use kirchhoff_audit::elliptic::{jacobi_sn_cn_dn, jacobi_sn_cn_dn_accurate};
    let parse = |out: &str| -> Vec<f64> {
        out.lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect()
    };
    let (ok, fast, _) = run(&["eval", "jacobi"], "u,m\n7.25,0.8\n");
    assert!(ok);
    let (ok, acc, _) = run(&["eval", "jacobi", "--tier", "accurate"], "u,m\n7.25,0.8\n");
    assert!(ok);
    let (s, c, d) = jacobi_sn_cn_dn(7.25, 0.8);
    assert_eq!(parse(&fast)[..3], [s, c, d]);
    let (s, c, d) = jacobi_sn_cn_dn_accurate(7.25, 0.8);
    assert_eq!(parse(&acc)[..3], [s, c, d]);
    let (ok, _, err) = run(&["eval", "jacobi", "--tier", "exact"], "u,m\n1,0.5\n");
    assert!(!ok && err.contains("exact"), "{err}");
}
