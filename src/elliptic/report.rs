//! `kirchhoff-audit elliptic-report`: measures, in one process, the error of every elliptic
//! routine against the embedded reference data and its time per call, for the fast paths
//! and the classic baselines (`landen.rs`), with time also in units of one `f64::sin` call on
//! the same arguments. Writes `ELLIPTIC.md` (tables and a link to `ELLIPTIC.svg`, a plot of
//! time against error) or the same figures as JSON.
//!
//! Timing: each routine runs over the same 1024 bulk-like arguments (`bench_inputs`), in
//! several rounds; the fastest round counts (the least disturbed by other load), and `sin`
//! is timed the same way before and after, its faster figure being the unit.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

use serde::Serialize;

use super::budget::{BUDGETS, Budget};
use super::landen::{agm_complete_k_e, landen_sn_cn_dn_am};
use super::parameter::Parameter;
use super::reference::{GivenAs, complete_rows, jacobi_rows};
use super::ulp::ulp_error;
use super::{JacobiFixedM, jacobi_am_param, jacobi_sn_cn_dn_param};
use super::{complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};

/// One timing/benchmark argument.
#[derive(Clone, Copy, Debug)]
pub struct BenchPoint {
    pub u: f64,
    pub param: Parameter,
}

/// A deterministic stream of doubles uniform in [0, 1) (SplitMix64, 53 bits), from `seed`.
pub fn unit_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut state = 0x9e37_79b9_7f4a_7c15u64.wrapping_add(seed);
    move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` deterministic pseudo-random arguments like the reference bulk: u log-uniform in
/// [1e-3, 30]; m uniform in [0, 1) for even indices, 1 - m log-uniform in [1e-12, 1] for odd
/// (given as m1).
pub fn bench_inputs(n: usize) -> Vec<BenchPoint> {
    let mut next = unit_stream(0);
    (0..n)
        .map(|i| {
            let u = 10f64.powf(-3.0 + next() * (30f64.log10() + 3.0));
            let param = if i % 2 == 0 {
                Parameter::from_m_unchecked(next())
            } else {
                Parameter::from_m1_unchecked(10f64.powf(-12.0 * next()))
            };
            BenchPoint { u, param }
        })
        .collect()
}

/// Error of one output of a routine.
#[derive(Clone, Debug, Serialize)]
pub struct OutputError {
    pub output: String,
    pub max_ulp: f64,
    pub median_ulp: f64,
}

/// One line of the report.
#[derive(Clone, Debug, Serialize)]
pub struct RoutineReport {
    pub routine: String,
    /// `fast` or `baseline`.
    pub path: String,
    pub method: String,
    pub ns_per_call: f64,
    pub sin_equivalents: f64,
    /// Over all outputs and all reference rows.
    pub max_ulp: f64,
    pub median_ulp: f64,
    pub reference_rows: usize,
    pub outputs: Vec<OutputError>,
    /// The budget (`budget.rs`) and target (issue 3) in ulps, where one applies.
    pub budget_ulp: Option<f64>,
    pub target_ulp: Option<f64>,
    /// The speed target of issue 3 in sin-equivalents, where one applies.
    pub target_sin_equivalents: Option<f64>,
}

/// Speed targets of issue 3, by routine name prefix.
fn speed_target(routine: &str) -> Option<f64> {
    if routine.starts_with("jacobi_sn_cn_dn") {
        Some(4.0)
    } else if routine.starts_with("JacobiFixedM::sn_cn_dn") || routine.starts_with("complete_") {
        Some(2.0)
    } else {
        None
    }
}

/// The whole report.
#[derive(Clone, Debug, Serialize)]
pub struct EllipticReport {
    pub sin_ns_per_call: f64,
    pub timing_arguments: usize,
    pub jacobi_reference_rows: usize,
    pub complete_reference_rows: usize,
    pub routines: Vec<RoutineReport>,
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn summarize(name: &str, errs: &mut [f64]) -> OutputError {
    let max = errs.iter().cloned().fold(0.0, f64::max);
    let max = if errs.iter().any(|e| e.is_nan()) {
        f64::INFINITY
    } else {
        max
    };
    OutputError {
        output: name.to_string(),
        max_ulp: max,
        median_ulp: median(errs),
    }
}

/// Fastest of `rounds` timings of `f` over `n` arguments, in ns per call.
fn time_ns(n: usize, rounds: usize, mut f: impl FnMut(usize) -> f64) -> f64 {
    let reps = 8;
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let t = Instant::now();
        let mut acc = 0.0;
        for _ in 0..reps {
            for i in 0..n {
                acc += f(black_box(i));
            }
        }
        black_box(acc);
        let ns = t.elapsed().as_secs_f64() * 1e9 / (reps * n) as f64;
        best = best.min(ns);
    }
    best
}

fn budget_for(name: &str) -> Option<Budget> {
    BUDGETS.iter().copied().find(|b| b.routine == name)
}

/// Runs the measurements. `rounds`: timing rounds per routine (15 is a good default).
pub fn measure(rounds: usize) -> EllipticReport {
    let jac = jacobi_rows();
    let comp = complete_rows();
    let pts = bench_inputs(1024);
    let n = pts.len();
    let fixed = JacobiFixedM::new(0.7).expect("0.7 is in [0, 1]");

    let sin_before = time_ns(n, rounds, |i| pts[i].u.sin());

    // errors of the Jacobi routines
    let jacobi_errors = |f: &dyn Fn(f64, Parameter) -> [f64; 4], outputs: &[usize]| {
        let mut e: Vec<Vec<f64>> = vec![Vec::new(); 4];
        for r in &jac {
            let v = f(r.u, r.parameter());
            let truth = [r.sn, r.cn, r.dn, r.am];
            for &k in outputs {
                e[k].push(ulp_error(v[k], truth[k]));
            }
        }
        e
    };
    let names = ["sn", "cn", "dn", "am"];
    let mut routines = Vec::new();
    let mut push = |routine: &str,
                    path: &str,
                    method: &str,
                    ns: f64,
                    mut errs: Vec<(String, Vec<f64>)>,
                    budget: Option<Budget>| {
        let mut all: Vec<f64> = errs.iter().flat_map(|(_, e)| e.iter().cloned()).collect();
        let outputs: Vec<OutputError> = errs.iter_mut().map(|(n, e)| summarize(n, e)).collect();
        let overall = summarize("all", &mut all);
        routines.push(RoutineReport {
            routine: routine.to_string(),
            path: path.to_string(),
            method: method.to_string(),
            ns_per_call: ns,
            sin_equivalents: f64::NAN,
            max_ulp: overall.max_ulp,
            median_ulp: overall.median_ulp,
            reference_rows: errs.first().map(|(_, e)| e.len()).unwrap_or(0),
            outputs,
            budget_ulp: budget.map(|b| b.max_ulp),
            target_ulp: budget.map(|b| b.target_ulp),
            target_sin_equivalents: speed_target(routine),
        });
    };
    let take = |e: &mut Vec<Vec<f64>>, ks: &[usize]| -> Vec<(String, Vec<f64>)> {
        ks.iter()
            .map(|&k| (names[k].to_string(), std::mem::take(&mut e[k])))
            .collect()
    };
    let snb = budget_for("sn");

    // fast: fresh m
    let mut e = jacobi_errors(
        &|u, p| {
            let (s, c, d) = jacobi_sn_cn_dn_param(u, p);
            [s, c, d, 0.0]
        },
        &[0, 1, 2],
    );
    let ns = time_ns(n, rounds, |i| {
        let (s, c, d) = jacobi_sn_cn_dn_param(pts[i].u, pts[i].param);
        s + c + d
    });
    push(
        "jacobi_sn_cn_dn (fresh m)",
        "fast",
        "nome table + theta quotients, dd reduction",
        ns,
        take(&mut e, &[0, 1, 2]),
        snb,
    );

    // fast: fixed m
    let mut e = jacobi_errors(
        &|u, p| {
            let j = JacobiFixedM::from_parameter(p).expect("reference m in [0,1]");
            let (s, c, d) = j.sn_cn_dn(u);
            [s, c, d, j.am(u)]
        },
        &[0, 1, 2, 3],
    );
    let ns = time_ns(n, rounds, |i| {
        let (s, c, d) = fixed.sn_cn_dn(pts[i].u);
        s + c + d
    });
    push(
        "JacobiFixedM::sn_cn_dn (fixed m = 0.7)",
        "fast",
        "piecewise Taylor tables (degree 7, width 1/128), dd reduction",
        ns,
        take(&mut e, &[0, 1, 2]),
        snb,
    );
    let ns = time_ns(n, rounds, |i| fixed.am(pts[i].u));
    push(
        "JacobiFixedM::am (fixed m = 0.7)",
        "fast",
        "piecewise Taylor table (degree 7, Horner) + n pi (dd)",
        ns,
        take(&mut e, &[3]),
        budget_for("am"),
    );

    // fast: am fresh
    let mut e = jacobi_errors(&|u, p| [0.0, 0.0, 0.0, jacobi_am_param(u, p)], &[3]);
    let ns = time_ns(n, rounds, |i| jacobi_am_param(pts[i].u, pts[i].param));
    push(
        "jacobi_am (fresh m)",
        "fast",
        "atan of one theta quotient + M pi/2 (dd)",
        ns,
        take(&mut e, &[3]),
        budget_for("am"),
    );

    // baseline: descending Landen
    let mut e = jacobi_errors(
        &|u, p| {
            let (s, c, d, a) = landen_sn_cn_dn_am(u, p);
            [s, c, d, a]
        },
        &[0, 1, 2, 3],
    );
    let ns = time_ns(n, rounds, |i| {
        let (s, c, d, a) = landen_sn_cn_dn_am(pts[i].u, pts[i].param);
        s + c + d + a
    });
    push(
        "landen_sn_cn_dn_am",
        "baseline",
        "descending Landen / AGM (A&S 16.4.3, as GSL, Cephes)",
        ns,
        take(&mut e, &[0, 1, 2, 3]),
        None,
    );

    // complete integrals
    let comp_err = |f: &dyn Fn(GivenAs, f64) -> (f64, f64), unit_range_only: bool| {
        let mut ek = Vec::new();
        let mut ee = Vec::new();
        for r in comp
            .iter()
            .filter(|r| !unit_range_only || r.tag != "negative_m")
        {
            let (k, e) = f(r.given, r.value);
            ek.push(ulp_error(k, r.k));
            ee.push(ulp_error(e, r.e));
        }
        (ek, ee)
    };
    let (ek, ee) = comp_err(
        &|g, v| match g {
            GivenAs::M => (complete_k(v), complete_e(v)),
            GivenAs::M1 => (complete_k_from_m1(v), complete_e_from_m1(v)),
        },
        false,
    );
    let ns = time_ns(n, rounds, |i| complete_k(pts[i].param.m()));
    push(
        "complete_k / complete_k_from_m1",
        "fast",
        "piecewise polynomials; DLMF 19.12.1 split near m = 1",
        ns,
        vec![("K".to_string(), ek)],
        budget_for("K"),
    );
    let ns = time_ns(n, rounds, |i| complete_e(pts[i].param.m()));
    push(
        "complete_e / complete_e_from_m1",
        "fast",
        "piecewise polynomials; DLMF 19.12.2 split near m = 1",
        ns,
        vec![("E".to_string(), ee)],
        budget_for("E"),
    );
    let (ek, ee) = comp_err(
        &|g, v| {
            let p = match g {
                GivenAs::M => Parameter::from_m_unchecked(v),
                GivenAs::M1 => Parameter::from_m1_unchecked(v),
            };
            agm_complete_k_e(p)
        },
        true,
    );
    let ns = time_ns(n, rounds, |i| {
        let (k, e) = agm_complete_k_e(pts[i].param);
        k + e
    });
    push(
        "agm_complete_k_e (K and E together)",
        "baseline",
        "arithmetic-geometric mean (DLMF 19.8); rows with 0 <= m <= 1",
        ns,
        vec![("K".to_string(), ek), ("E".to_string(), ee)],
        None,
    );

    let sin_after = time_ns(n, rounds, |i| pts[i].u.sin());
    let sin_ns = sin_before.min(sin_after);
    for r in &mut routines {
        r.sin_equivalents = r.ns_per_call / sin_ns;
    }
    EllipticReport {
        sin_ns_per_call: sin_ns,
        timing_arguments: n,
        jacobi_reference_rows: jac.len(),
        complete_reference_rows: comp.len(),
        routines,
    }
}

fn fmt_ulp(x: f64) -> String {
    if !x.is_finite() {
        "inf".to_string()
    } else if x >= 1e4 {
        format!("{x:.2e}")
    } else {
        format!("{x:.3}")
    }
}

/// The report as Markdown (refers to `ELLIPTIC.svg` for the plot).
pub fn to_markdown(r: &EllipticReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Elliptic routines: error and speed\n");
    let _ = writeln!(
        s,
        "Generated by `kirchhoff-audit elliptic-report` (`src/elliptic/report.rs`); do not edit.\n"
    );
    let _ = writeln!(
        s,
        "Error: ulps of the true value (absolute error in ulps of 1 where the true value is within \
         1e-8 of zero), over every row of the reference data (`tests/data/elliptic_*.csv`, mpmath, \
         36 digits): {} Jacobi rows (random bulk u in [1e-3, 30], m in [0, 1), and hard cases: \
         m1 down to 1e-300, u = 1e-300, u near nK for n = 1..4 and 1000, u up to 1e10, and u \
         within 3e-8 or 1e-6 of a zero of sn or cn up to u = 3e8) and {} \
         complete-integral rows (m < 0 included).\n",
        r.jacobi_reference_rows, r.complete_reference_rows
    );
    let _ = writeln!(
        s,
        "Time: fastest of several rounds over {} bulk-like arguments, in ns per call and in units \
         of one `f64::sin` call on the same arguments ({:.2} ns on this run). The fixed-m form is \
         timed at m = 0.7; its errors are over all reference rows, one precomputed form per \
         row.\n",
        r.timing_arguments, r.sin_ns_per_call
    );
    let _ = writeln!(
        s,
        "| routine | path | method | ns/call | sin-equivalents | max ulp | median ulp | budget / target |"
    );
    let _ = writeln!(s, "|---|---|---|---:|---:|---:|---:|---:|");
    for x in &r.routines {
        let b = match (x.budget_ulp, x.target_ulp) {
            (Some(b), Some(t)) => format!("{b} / {t}"),
            _ => "—".to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.1} | {:.2} | {} | {} | {} |",
            x.routine,
            x.path,
            x.method,
            x.ns_per_call,
            x.sin_equivalents,
            fmt_ulp(x.max_ulp),
            fmt_ulp(x.median_ulp),
            b
        );
    }
    let _ = writeln!(s, "\n## Against the targets of issue 3\n");
    let _ = writeln!(
        s,
        "| routine | error target (ulp) | measured max | met | speed target (sin-eq.) | measured | met |"
    );
    let _ = writeln!(s, "|---|---:|---:|---|---:|---:|---|");
    let yes = |ok: bool| if ok { "yes" } else { "**no**" };
    for x in r.routines.iter().filter(|x| x.path == "fast") {
        let (et, em) = match x.target_ulp {
            Some(t) => (format!("{t}"), yes(x.max_ulp <= t).to_string()),
            None => ("—".to_string(), "—".to_string()),
        };
        let (st, sm) = match x.target_sin_equivalents {
            Some(t) => (format!("{t}"), yes(x.sin_equivalents <= t).to_string()),
            None => ("—".to_string(), "—".to_string()),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {:.2} | {} |",
            x.routine,
            et,
            fmt_ulp(x.max_ulp),
            em,
            st,
            x.sin_equivalents,
            sm
        );
    }
    let _ = writeln!(
        s,
        "\nBuilt for the default x86-64 target (no FMA instruction: double-double products use \
         Dekker's split); a build with `-C target-cpu=native` runs the same code with fused \
         multiply-adds and is faster.\n"
    );
    let _ = writeln!(s, "\n## Error by output\n");
    let _ = writeln!(s, "| routine | output | max ulp | median ulp |");
    let _ = writeln!(s, "|---|---|---:|---:|");
    for x in &r.routines {
        for o in &x.outputs {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                x.routine,
                o.output,
                fmt_ulp(o.max_ulp),
                fmt_ulp(o.median_ulp)
            );
        }
    }
    let _ = writeln!(s, "\n## Time against error\n");
    let _ = writeln!(s, "![time per call against max error](ELLIPTIC.svg)\n");
    s
}

/// Time (sin-equivalents, linear) against max error (ulps, log scale) as a small SVG.
pub fn to_svg(r: &EllipticReport) -> String {
    let (w, h) = (760.0, 420.0);
    let (left, right, top, bottom) = (70.0, 250.0, 20.0, 50.0);
    let pw = w - left - right;
    let ph = h - top - bottom;
    let xmax = r
        .routines
        .iter()
        .map(|x| x.sin_equivalents)
        .filter(|v| v.is_finite())
        .fold(1.0, f64::max)
        * 1.1;
    let ylog = |e: f64| e.clamp(0.1, 1e12).log10();
    let (ymin, ymax) = (-1.0, 12.0);
    let px = |x: f64| left + pw * (x / xmax);
    let py = |e: f64| top + ph * (1.0 - (ylog(e) - ymin) / (ymax - ymin));
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    for k in (-1..=12).step_by(2) {
        let y = py(10f64.powi(k));
        let _ = writeln!(
            s,
            r##"<line x1="{left}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">1e{k}</text>"##,
            left + pw,
            left - 5.0,
            y + 4.0
        );
    }
    let steps = 5;
    for i in 0..=steps {
        let xv = xmax * i as f64 / steps as f64;
        let x = px(xv);
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{:.1}" text-anchor="middle">{xv:.1}</text>"#,
            top + ph + 15.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">time per call (sin-equivalents)</text>"#,
        left + pw / 2.0,
        h - 12.0
    );
    let _ = writeln!(
        s,
        r#"<text x="15" y="{:.1}" transform="rotate(-90 15 {:.1})" text-anchor="middle">max error on the reference set (ulp, log; above 1e12 drawn at 1e12)</text>"#,
        top + ph / 2.0,
        top + ph / 2.0
    );
    for (i, x) in r.routines.iter().enumerate() {
        let colour = if x.path == "fast" {
            "#1f77b4"
        } else {
            "#d62728"
        };
        let (cx, cy) = (px(x.sin_equivalents.min(xmax)), py(x.max_ulp));
        let _ = writeln!(
            s,
            r#"<circle cx="{cx:.1}" cy="{cy:.1}" r="5" fill="{colour}"/><text x="{:.1}" y="{:.1}">{}</text>"#,
            cx + 7.0,
            cy + 4.0,
            i + 1
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" fill="{colour}">{}. {} ({})</text>"#,
            left + pw + 10.0,
            top + 14.0 * (i as f64 + 1.0),
            i + 1,
            xml_escape(&x.routine),
            x.path
        );
    }
    let _ = writeln!(s, "</svg>");
    s
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The report as pretty JSON (non-finite numbers become `null`).
pub fn to_json(r: &EllipticReport) -> String {
    serde_json::to_string_pretty(r).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Measures and writes `ELLIPTIC.md` and `ELLIPTIC.svg` into `dir`, or the JSON to `out`.
pub fn run(
    json: bool,
    dir: &std::path::Path,
    mut out: impl std::io::Write,
) -> Result<EllipticReport, super::EllipticError> {
    let io = |e: std::io::Error| super::EllipticError::Io(e.to_string());
    let r = measure(15);
    let ext = measure_extended();
    if json {
        writeln!(out, "{}", to_json_with_extended(&r, &ext)).map_err(io)?;
    } else {
        let md = to_markdown(&r) + &extended_markdown(&ext);
        std::fs::write(dir.join("ELLIPTIC.md"), md).map_err(io)?;
        std::fs::write(dir.join("ELLIPTIC.svg"), to_svg(&r)).map_err(io)?;
        writeln!(
            out,
            "wrote {} and {}",
            dir.join("ELLIPTIC.md").display(),
            dir.join("ELLIPTIC.svg").display()
        )
        .map_err(io)?;
    }
    Ok(r)
}

// ---------------------------------------------------------------------------------------
// Outside 0 <= m <= 1 and complex arguments (issue 3): errors only, against
// `tests/data/elliptic_jacobi_outside.csv` and `tests/data/elliptic_jacobi_complex.csv`
// (`tests/data/elliptic_extended.py`); complex values in the normwise measure of
// `ulp::ulp_error_complex`.

/// One line of the table "Outside 0 <= m <= 1 and complex arguments".
#[derive(Clone, Debug, Serialize)]
pub struct ExtendedRow {
    /// `sn`, `cn`, `dn` or `am`, with the entry point.
    pub routine: String,
    /// `m < 0`, `m > 1` (real u) or `complex z, 0 <= m <= 1` (and the sub-regions).
    pub region: String,
    pub rows: usize,
    pub max_ulp: f64,
    pub median_ulp: f64,
    /// The budget of `budget.rs` for the routine (the same for all its regions).
    pub budget_ulp: f64,
}

/// The measurements outside 0 <= m <= 1 and for complex arguments.
#[derive(Clone, Debug, Serialize)]
pub struct ExtendedReport {
    pub outside_reference_rows: usize,
    pub complex_reference_rows: usize,
    pub rows: Vec<ExtendedRow>,
}

/// Measures every row of the two extended reference files.
pub fn measure_extended() -> ExtendedReport {
    use super::budget::{
        AM_COMPLEX_ULP, AM_OUTSIDE_ULP, CN_COMPLEX_ULP, CN_OUTSIDE_ULP, DN_COMPLEX_ULP,
        DN_OUTSIDE_ULP, SN_COMPLEX_ULP, SN_OUTSIDE_ULP,
    };
    use super::reference::{complex_rows, outside_rows};
    use super::ulp::ulp_error_complex;
    use super::{jacobi_am_complex_param, jacobi_sn_cn_dn_complex_param};

    let out = outside_rows();
    let cx = complex_rows();
    let mut rows = Vec::new();
    let mut push = |routine: &str, region: &str, errs: &mut Vec<f64>, budget: f64| {
        let s = summarize(routine, errs);
        rows.push(ExtendedRow {
            routine: routine.to_string(),
            region: region.to_string(),
            rows: errs.len(),
            max_ulp: s.max_ulp,
            median_ulp: s.median_ulp,
            budget_ulp: budget,
        });
    };

    // real u: jacobi_sn_cn_dn / _m1 and jacobi_am / _m1, as the rows give the parameter
    let outside_budgets = [
        SN_OUTSIDE_ULP,
        CN_OUTSIDE_ULP,
        DN_OUTSIDE_ULP,
        AM_OUTSIDE_ULP,
    ];
    let real_names = [
        "sn (jacobi_sn_cn_dn)",
        "cn (jacobi_sn_cn_dn)",
        "dn (jacobi_sn_cn_dn)",
        "am (jacobi_am)",
    ];
    type ParameterFilter = fn(f64) -> bool;
    let real_regions: [(&str, ParameterFilter); 2] =
        [("m < 0", |m| m < 0.0), ("m > 1", |m| m > 1.0)];
    for (region, pick) in real_regions {
        let mut e: Vec<Vec<f64>> = vec![Vec::new(); 4];
        for r in out.iter().filter(|r| pick(r.parameter().m())) {
            let p = r.parameter();
            let (sn, cn, dn) = jacobi_sn_cn_dn_param(r.u, p);
            let am = jacobi_am_param(r.u, p);
            for (k, (v, t)) in [(sn, r.sn), (cn, r.cn), (dn, r.dn), (am, r.am)]
                .into_iter()
                .enumerate()
            {
                e[k].push(ulp_error(v, t));
            }
        }
        for k in 0..4 {
            push(real_names[k], region, &mut e[k], outside_budgets[k]);
        }
    }

    // complex z
    let complex_budgets = [
        SN_COMPLEX_ULP,
        CN_COMPLEX_ULP,
        DN_COMPLEX_ULP,
        AM_COMPLEX_ULP,
    ];
    let complex_names = [
        "sn (jacobi_sn_cn_dn_complex)",
        "cn (jacobi_sn_cn_dn_complex)",
        "dn (jacobi_sn_cn_dn_complex)",
        "am (jacobi_am_complex)",
    ];
    type TagFilter = fn(&str) -> bool;
    let regions: [(&str, TagFilter); 3] = [
        ("complex z, 0 <= m <= 1: all rows", |_| true),
        ("complex z: near poles and zeros", |t| {
            t == "pole" || t == "zero"
        }),
        ("complex z: beyond the strip, K' < abs(y) < 3K'", |t| {
            t == "beyond_strip"
        }),
    ];
    for (region, pick) in regions {
        let mut e: Vec<Vec<f64>> = vec![Vec::new(); 4];
        for r in cx.iter().filter(|r| pick(&r.tag)) {
            let p = r.parameter();
            let (sn, cn, dn) = jacobi_sn_cn_dn_complex_param(r.z(), p);
            let am = jacobi_am_complex_param(r.z(), p);
            for (k, (v, t)) in [(sn, r.sn), (cn, r.cn), (dn, r.dn), (am, r.am)]
                .into_iter()
                .enumerate()
            {
                e[k].push(ulp_error_complex(v, t.re, t.im));
            }
        }
        for k in 0..4 {
            push(complex_names[k], region, &mut e[k], complex_budgets[k]);
        }
    }
    ExtendedReport {
        outside_reference_rows: out.len(),
        complex_reference_rows: cx.len(),
        rows,
    }
}

/// The section "Outside 0 <= m <= 1 and complex arguments" of `ELLIPTIC.md`.
pub fn extended_markdown(r: &ExtendedReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\n## Outside 0 <= m <= 1 and complex arguments\n");
    let _ = writeln!(
        s,
        "Against `tests/data/elliptic_jacobi_outside.csv` ({} rows: real u, m from -1e6 to \
         -2^-60 and from 1 + 2^-52 to 1e6, given as m and as m1; random bulk u in [1e-3, 30] \
         and hard cases: u = 1e-300, u near n K for n = 1..4 and 1000, u = ±1e3) and \
         `tests/data/elliptic_jacobi_complex.csv` ({} rows: z = x + iy, m in [0, 1] given as m \
         or m1 down to 1e-300; random bulk in the strip |y| < K', beyond it up to |y| = 3K', \
         both axes, near the poles 2nK + iK' and the zeros of sn, cn, dn, tiny and large \
         arguments), generated by `tests/data/elliptic_extended.py` (mpmath, 36 digits). \
         Complex values: |computed - true| in ulps of |true| (ulps of 1 where |true| < 1e-8). \
         am of a complex argument: the continuation of the real am along the vertical segment \
         from x to x + iy.\n",
        r.outside_reference_rows, r.complex_reference_rows
    );
    let _ = writeln!(
        s,
        "| routine | region | rows | max ulp | median ulp | budget |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|");
    for x in &r.rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            x.routine,
            x.region,
            x.rows,
            fmt_ulp(x.max_ulp),
            fmt_ulp(x.median_ulp),
            x.budget_ulp
        );
    }
    s
}

/// The JSON of [`to_json`] with the extended measurements under the key `extended`.
pub fn to_json_with_extended(r: &EllipticReport, ext: &ExtendedReport) -> String {
    let v = serde_json::to_value(r).and_then(|mut v| {
        let e = serde_json::to_value(ext)?;
        if let Some(o) = v.as_object_mut() {
            o.insert("extended".to_string(), e);
        }
        Ok(v)
    });
    match v {
        Ok(v) => {
            serde_json::to_string_pretty(&v).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
        }
        Err(e) => format!("{{\"error\": \"{e}\"}}"),
    }
}
