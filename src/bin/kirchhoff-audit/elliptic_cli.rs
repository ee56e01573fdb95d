//! Batch evaluation for the command line: `eval jacobi` and `eval complete`.
//!
//! Input: CSV with a header line naming the columns, then one row per evaluation.
//! `jacobi` takes `u,m` or `u,m1`, `complete` takes `m` or `m1`. Output: CSV `sn,cn,dn,am`
//! (resp. `K,E`), one row per input row, each value with 17 significant digits, and the
//! non-finite values spelled `inf`, `-inf`, `NaN`.
//!
//! All output is built in memory and written only when every row has been read: a
//! malformed row returns `CliError::MalformedRow` naming the row (1-based, header =
//! row 1) and the column, and nothing at all is written, so no partial result can pass for
//! a complete one. Malformed means any of:
//!
//! - a field that is not valid UTF-8 (the column named is the first such field; the
//!   fields are found by splitting the raw bytes on commas);
//! - an empty or whitespace-only line before the last non-blank line: it would break the
//!   pairing of output rows with input rows, so it is an error, not skipped. Blank lines
//!   at the very end of the input (after the last row) are ignored, since editors add
//!   them; they produce no output row;
//! - the wrong number of fields, or a field that is not a number;
//! - a decimal literal whose magnitude is beyond the double range (it would round to
//!   ±inf: from about 1.8e308 on, e.g. `1e400`): an infinity must be written `inf`, `-inf`
//!   or `infinity` (the spellings `parse_field` lists);
//! - a decimal literal with a non-zero digit that rounds to zero (below about 2.5e-324,
//!   e.g. `1e-400`). A literal in the subnormal range (down to 5e-324) is accepted and
//!   rounded to the nearest subnormal, as IEEE 754 parsing does; `0`, `0.0`, `-0`, `0e9`
//!   are zeros.

use std::io::{BufRead, Write};

use kirchhoff_audit::elliptic::parameter::Parameter;
use kirchhoff_audit::elliptic::{complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};
use kirchhoff_audit::elliptic::{
    jacobi_am_param, jacobi_sn_cn_dn_param, jacobi_sn_cn_dn_param_accurate,
};

/// What was wrong with the input of `eval jacobi` or `eval complete`, or with reading it or
/// writing the output (the batch evaluation's errors; the library's are
/// `kirchhoff_audit::elliptic::EllipticError`).
#[derive(Clone, Debug, PartialEq)]
pub enum CliError {
    /// A CSV input row could not be read.
    MalformedRow {
        /// 1-based row number in the input (the header is row 1).
        row: usize,
        /// Column name, or the column number if the header itself is wrong.
        column: String,
        /// What was wrong.
        reason: String,
    },
    /// Reading the input or writing the output failed.
    Io(String),
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::MalformedRow {
                row,
                column,
                reason,
            } => write!(f, "input row {row}, column {column}: {reason}"),
            CliError::Io(e) => write!(f, "input/output error: {e}"),
        }
    }
}

impl std::error::Error for CliError {}

/// A value with 17 significant digits, `inf`, `-inf` or `NaN`.
pub fn format_value(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 {
            "inf".to_string()
        } else {
            "-inf".to_string()
        }
    } else {
        format!("{x:.16e}")
    }
}

/// The longest excerpt of a field an error message quotes, in characters.
pub const EXCERPT_CHARS: usize = 32;

/// A field as an error message quotes it: at most [`EXCERPT_CHARS`] characters, every
/// character outside printable ASCII escaped (`\u{0}` for a NUL byte, `\u{feff}` for a byte-order mark),
/// and, when cut, the total length in bytes after it; a 1 MB field or a NUL byte in the
/// input never reaches the terminal raw.
pub fn excerpt(s: &str) -> String {
    let mut out = String::new();
    for (n, c) in s.chars().enumerate() {
        if n == EXCERPT_CHARS {
            out.push_str(&format!("... ({} bytes in all)", s.len()));
            break;
        }
        if c.is_ascii_graphic() || c == ' ' {
            out.push(c);
        } else {
            out.extend(c.escape_default());
        }
    }
    out
}

/// As [`excerpt`] for raw bytes (not valid UTF-8): each byte outside printable ASCII as
/// `\xNN`.
pub fn excerpt_bytes(b: &[u8]) -> String {
    let shown = &b[..b.len().min(EXCERPT_CHARS)];
    let mut out = shown.escape_ascii().to_string();
    if b.len() > shown.len() {
        out.push_str(&format!("... ({} bytes in all)", b.len()));
    }
    out
}

/// Parses one field: a decimal number, `inf`, `-inf`, `+inf`, `infinity` or `NaN` (any case,
/// and a signed NaN, as Rust's `f64` parser reads them).
///
/// A decimal literal that rounds to ±inf (beyond the double range) or, having a non-zero
/// digit, to zero (below the subnormal range) is an error, not a silent inf or 0.
fn parse_field(s: &str, row: usize, column: &str) -> Result<f64, CliError> {
    let t = s.trim();
    let v = match t.to_ascii_lowercase().as_str() {
        "inf" | "+inf" | "infinity" | "+infinity" => Some(f64::INFINITY),
        "-inf" | "-infinity" => Some(f64::NEG_INFINITY),
        "nan" => Some(f64::NAN),
        _ => t.parse::<f64>().ok(),
    };
    let malformed = |reason: String| CliError::MalformedRow {
        row,
        column: column.to_string(),
        reason,
    };
    let Some(v) = v else {
        return Err(malformed(if t.is_empty() {
            "empty field".to_string()
        } else {
            format!("`{}` is not a number", excerpt(t))
        }));
    };
    // A decimal literal (digits, not one of the spellings of inf or NaN that `parse` also
    // takes): its value must be representable.
    let body = t.strip_prefix(['+', '-']).unwrap_or(t);
    if body.starts_with(|c: char| c.is_ascii_digit() || c == '.') {
        if v.is_infinite() {
            return Err(malformed(format!(
                "`{}` is out of the double range (|x| above about 1.8e308 rounds to \
                 infinity; the largest double is {:e}); write `inf` or `-inf` for an infinity",
                excerpt(t),
                f64::MAX
            )));
        }
        let mantissa = body.split(['e', 'E']).next().unwrap_or(body);
        if v == 0.0 && mantissa.bytes().any(|b| (b'1'..=b'9').contains(&b)) {
            return Err(malformed(format!(
                "`{}` is non-zero but below the double range (0 < |x| below about \
                 2.5e-324 rounds to zero; the smallest non-zero double is {:e}); write `0` \
                 for zero",
                excerpt(t),
                f64::from_bits(1)
            )));
        }
    }
    Ok(v)
}

/// Decodes one field (or the header line) as UTF-8, or says where it is not, with the
/// bytes shown escaped and what was `expected` there.
fn decode<'a>(
    bytes: &'a [u8],
    row: usize,
    column: &str,
    expected: &str,
) -> Result<&'a str, CliError> {
    std::str::from_utf8(bytes).map_err(|e| CliError::MalformedRow {
        row,
        column: column.to_string(),
        reason: format!(
            "`{}` is not valid UTF-8 (invalid byte at offset {}); expected {expected}",
            excerpt_bytes(bytes),
            e.valid_up_to()
        ),
    })
}

/// Reads the next line as raw bytes into `buf`, without its `\n` or `\r\n` (as
/// `BufRead::lines` strips them, but without requiring UTF-8). `false` at the end of input.
fn next_line(input: &mut impl BufRead, buf: &mut Vec<u8>) -> Result<bool, CliError> {
    buf.clear();
    if input.read_until(b'\n', buf).map_err(io_err)? == 0 {
        return Ok(false);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
    }
    Ok(true)
}

fn io_err(e: std::io::Error) -> CliError {
    CliError::Io(e.to_string())
}

/// Reads the header and the rows; returns the header columns and the parsed rows.
fn read_table(
    mut input: impl BufRead,
    allowed: &[&[&str]],
) -> Result<(Vec<String>, Vec<Vec<f64>>), CliError> {
    let mut line = Vec::new();
    if !next_line(&mut input, &mut line)? {
        return Err(CliError::MalformedRow {
            row: 1,
            column: "header".to_string(),
            reason: "empty input: expected a header line".to_string(),
        });
    }
    let want: Vec<String> = allowed.iter().map(|a| a.join(",")).collect();
    let header = decode(&line, 1, "header", &want.join(" or "))?.to_string();
    let cols: Vec<String> = header
        .trim()
        .split(',')
        .map(|c| c.trim().to_string())
        .collect();
    if !allowed
        .iter()
        .any(|a| a.len() == cols.len() && a.iter().zip(&cols).all(|(x, y)| x == y))
    {
        return Err(CliError::MalformedRow {
            row: 1,
            column: "header".to_string(),
            reason: format!(
                "header `{}` is not one of {}",
                excerpt(header.trim()),
                want.join(" or ")
            ),
        });
    }
    let mut rows = Vec::new();
    // The first blank line not yet followed by a row: an error once a row follows it,
    // ignored if only blank lines follow it up to the end of the input.
    let mut blank: Option<usize> = None;
    let mut row = 1;
    while next_line(&mut input, &mut line)? {
        row += 1;
        if std::str::from_utf8(&line).is_ok_and(|l| l.trim().is_empty()) {
            blank.get_or_insert(row);
            continue;
        }
        if let Some(b) = blank {
            return Err(CliError::MalformedRow {
                row: b,
                column: cols[0].clone(),
                reason: format!(
                    "the row is empty; every row needs {} field{} ({}), and blank lines are \
                     allowed only at the end of the input",
                    cols.len(),
                    if cols.len() == 1 { "" } else { "s" },
                    cols.join(",")
                ),
            });
        }
        let fields: Vec<&[u8]> = line.split(|&b| b == b',').collect();
        if fields.len() != cols.len() {
            return Err(CliError::MalformedRow {
                row,
                column: if fields.len() < cols.len() {
                    cols[fields.len()].clone()
                } else {
                    // the first extra field, counted from 1
                    format!("{}", cols.len() + 1)
                },
                reason: format!("expected {} fields, found {}", cols.len(), fields.len()),
            });
        }
        let mut vals = Vec::with_capacity(cols.len());
        for (f, c) in fields.iter().zip(&cols) {
            let text = decode(f, row, c, "a decimal number, `inf`, `-inf` or `NaN`")?;
            vals.push(parse_field(text, row, c)?);
        }
        rows.push(vals);
    }
    Ok((cols, rows))
}

/// Which tier `eval jacobi` evaluates sn, cn, dn with (am has one path, the same in both).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Tier {
    /// [`jacobi_sn_cn_dn_param`](kirchhoff_audit::elliptic::jacobi_sn_cn_dn_param): plain-double theta
    /// quotients, within 2 ulp (3 on the hard cases).
    #[default]
    Fast,
    /// [`jacobi_sn_cn_dn_param_accurate`](kirchhoff_audit::elliptic::jacobi_sn_cn_dn_param_accurate):
    /// double-double throughout, within 1 ulp.
    Accurate,
}

/// `eval jacobi`: CSV `u,m` or `u,m1` in, CSV `sn,cn,dn,am` out (the fast tier). Writes
/// nothing on error. (For the tests; the binary names the tier.)
#[cfg(test)]
pub fn eval_jacobi(input: impl BufRead, output: impl Write) -> Result<usize, CliError> {
    eval_jacobi_tier(input, output, Tier::Fast)
}

/// `eval jacobi --tier`: as [`eval_jacobi`] with sn, cn, dn from the given tier.
pub fn eval_jacobi_tier(
    input: impl BufRead,
    mut output: impl Write,
    tier: Tier,
) -> Result<usize, CliError> {
    let (cols, rows) = read_table(input, &[&["u", "m"], &["u", "m1"]])?;
    let by_m1 = cols[1] == "m1";
    let mut out = String::from("sn,cn,dn,am\n");
    for r in &rows {
        let p = if by_m1 {
            Parameter::from_m1_unchecked(r[1])
        } else {
            Parameter::from_m_unchecked(r[1])
        };
        let (sn, cn, dn) = match tier {
            Tier::Fast => jacobi_sn_cn_dn_param(r[0], p),
            Tier::Accurate => jacobi_sn_cn_dn_param_accurate(r[0], p),
        };
        let am = jacobi_am_param(r[0], p);
        out.push_str(&format!(
            "{},{},{},{}\n",
            format_value(sn),
            format_value(cn),
            format_value(dn),
            format_value(am)
        ));
    }
    output.write_all(out.as_bytes()).map_err(io_err)?;
    output.flush().map_err(io_err)?;
    Ok(rows.len())
}

/// `eval complete`: CSV `m` or `m1` in, CSV `K,E` out. Writes nothing on error.
pub fn eval_complete(input: impl BufRead, mut output: impl Write) -> Result<usize, CliError> {
    let (cols, rows) = read_table(input, &[&["m"], &["m1"]])?;
    let by_m1 = cols[0] == "m1";
    let mut out = String::from("K,E\n");
    for r in &rows {
        let (k, e) = if by_m1 {
            (complete_k_from_m1(r[0]), complete_e_from_m1(r[0]))
        } else {
            (complete_k(r[0]), complete_e(r[0]))
        };
        out.push_str(&format!("{},{}\n", format_value(k), format_value(e)));
    }
    output.write_all(out.as_bytes()).map_err(io_err)?;
    output.flush().map_err(io_err)?;
    Ok(rows.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seventeen_digits_and_ieee_spellings() {
        assert_eq!(format_value(0.1), "1.0000000000000001e-1");
        assert_eq!(format_value(f64::INFINITY), "inf");
        assert_eq!(format_value(f64::NEG_INFINITY), "-inf");
        assert_eq!(format_value(f64::NAN), "NaN");
    }

    #[test]
    fn malformed_row_names_row_and_column_and_writes_nothing() {
        let mut out = Vec::new();
        let err = eval_jacobi("u,m\n1,0.5\n2,abc\n".as_bytes(), &mut out).unwrap_err();
        assert_eq!(
            err,
            CliError::MalformedRow {
                row: 3,
                column: "m".into(),
                reason: "`abc` is not a number".into()
            }
        );
        assert!(out.is_empty());
    }

    #[test]
    fn range_checks_apply_to_decimal_literals_only() {
        let bad = |s: &str| parse_field(s, 2, "u").unwrap_err().to_string();
        assert!(bad("1e400").contains("out of the double range"));
        assert!(bad("-1.7976931348623159e308").contains("out of the double range"));
        assert!(bad("1e-400").contains("below the double range"));
        assert!(bad("-.1e-330").contains("below the double range"));
        let ok = |s: &str| parse_field(s, 2, "u").unwrap();
        assert_eq!(ok("1.7976931348623157e308"), f64::MAX);
        assert_eq!(ok("5e-324"), f64::from_bits(1));
        assert_eq!(ok("0e400"), 0.0);
        assert_eq!(ok("-0.000e-999"), 0.0);
        assert_eq!(ok("+Infinity"), f64::INFINITY);
        assert_eq!(ok("-inf"), f64::NEG_INFINITY);
        assert!(ok("NaN").is_nan());
    }

    #[test]
    fn blank_lines_only_at_the_end_and_utf8_checked_per_field() {
        let mut out = Vec::new();
        let (_, rows) = read_table("m\r\n0.5\r\n\r\n \n".as_bytes(), &[&["m"]]).unwrap();
        assert_eq!(rows, [[0.5]]);
        let err = eval_complete("m\n0.5\n\n0.2\n".as_bytes(), &mut out).unwrap_err();
        assert!(
            matches!(err, CliError::MalformedRow { row: 3, .. }),
            "{err}"
        );
        let err = eval_jacobi(&b"u,m\n1,\xffa\n"[..], &mut out).unwrap_err();
        assert_eq!(
            err,
            CliError::MalformedRow {
                row: 2,
                column: "m".into(),
                reason: "`\\xffa` is not valid UTF-8 (invalid byte at offset 0); expected a \
                         decimal number, `inf`, `-inf` or `NaN`"
                    .into()
            }
        );
        assert!(out.is_empty());
    }
}
