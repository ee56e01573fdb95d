//! Batch evaluation for the command line: `eval jacobi` and `eval complete`.
//!
//! Input: CSV with a header line naming the columns, then one row per evaluation.
//! `jacobi` takes `u,m` or `u,m1`, `complete` takes `m` or `m1`. Output: CSV `sn,cn,dn,am`
//! (resp. `K,E`), one row per input row, each value with 17 significant digits, and the
//! non-finite values spelled `inf`, `-inf`, `NaN`.
//!
//! All output is built in memory and written only when every row has been read: a
//! malformed row returns `EllipticError::MalformedRow` naming the row (1-based, header =
//! row 1) and the column, and nothing at all is written, so no partial result can pass for
//! a complete one.

use std::io::{BufRead, Write};

use super::error::EllipticError;
use super::parameter::Parameter;
use super::{complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};
use super::{jacobi_am_param, jacobi_sn_cn_dn_param};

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

/// Parses one field: a decimal number, `inf`, `-inf`, `+inf` or `NaN` (case-insensitive).
fn parse_field(s: &str, row: usize, column: &str) -> Result<f64, EllipticError> {
    let t = s.trim();
    let v = match t.to_ascii_lowercase().as_str() {
        "inf" | "+inf" | "infinity" | "+infinity" => Some(f64::INFINITY),
        "-inf" | "-infinity" => Some(f64::NEG_INFINITY),
        "nan" => Some(f64::NAN),
        _ => t.parse::<f64>().ok(),
    };
    v.ok_or_else(|| EllipticError::MalformedRow {
        row,
        column: column.to_string(),
        reason: if t.is_empty() {
            "empty field".to_string()
        } else {
            format!("`{t}` is not a number")
        },
    })
}

fn io_err(e: std::io::Error) -> EllipticError {
    EllipticError::Io(e.to_string())
}

/// Reads the header and the rows; returns the header columns and the parsed rows.
fn read_table(
    input: impl BufRead,
    allowed: &[&[&str]],
) -> Result<(Vec<String>, Vec<Vec<f64>>), EllipticError> {
    let mut lines = input.lines();
    let header = match lines.next() {
        Some(l) => l.map_err(io_err)?,
        None => {
            return Err(EllipticError::MalformedRow {
                row: 1,
                column: "header".to_string(),
                reason: "empty input: expected a header line".to_string(),
            });
        }
    };
    let cols: Vec<String> = header
        .trim()
        .split(',')
        .map(|c| c.trim().to_string())
        .collect();
    if !allowed
        .iter()
        .any(|a| a.len() == cols.len() && a.iter().zip(&cols).all(|(x, y)| x == y))
    {
        let want: Vec<String> = allowed.iter().map(|a| a.join(",")).collect();
        return Err(EllipticError::MalformedRow {
            row: 1,
            column: "header".to_string(),
            reason: format!(
                "header `{}` is not one of {}",
                header.trim(),
                want.join(" or ")
            ),
        });
    }
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        let row = i + 2;
        let line = line.map_err(io_err)?;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != cols.len() {
            return Err(EllipticError::MalformedRow {
                row,
                column: if fields.len() < cols.len() {
                    cols[fields.len()].clone()
                } else {
                    format!("{}", fields.len())
                },
                reason: format!("expected {} fields, found {}", cols.len(), fields.len()),
            });
        }
        let mut vals = Vec::with_capacity(cols.len());
        for (f, c) in fields.iter().zip(&cols) {
            vals.push(parse_field(f, row, c)?);
        }
        rows.push(vals);
    }
    Ok((cols, rows))
}

/// `eval jacobi`: CSV `u,m` or `u,m1` in, CSV `sn,cn,dn,am` out. Writes nothing on error.
pub fn eval_jacobi(input: impl BufRead, mut output: impl Write) -> Result<usize, EllipticError> {
    let (cols, rows) = read_table(input, &[&["u", "m"], &["u", "m1"]])?;
    let by_m1 = cols[1] == "m1";
    let mut out = String::from("sn,cn,dn,am\n");
    for r in &rows {
        let p = if by_m1 {
            Parameter::from_m1_unchecked(r[1])
        } else {
            Parameter::from_m_unchecked(r[1])
        };
        let (sn, cn, dn) = jacobi_sn_cn_dn_param(r[0], p);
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
pub fn eval_complete(input: impl BufRead, mut output: impl Write) -> Result<usize, EllipticError> {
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
            EllipticError::MalformedRow {
                row: 3,
                column: "m".into(),
                reason: "`abc` is not a number".into()
            }
        );
        assert!(out.is_empty());
    }
}
