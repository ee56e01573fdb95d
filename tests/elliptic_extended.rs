//! sn, cn, dn, am beyond 0 <= m <= 1 and real u, against the mpmath reference data of
//! `tests/data/elliptic_extended.py` (`elliptic_jacobi_outside.csv`,
//! `elliptic_jacobi_complex.csv`), within the budgets of `src/elliptic/budget.rs`; and the
//! identities of the complex amplitude.

use approx::assert_abs_diff_eq;
use kirchhoff_audit::elliptic::budget::*;
use kirchhoff_audit::elliptic::reference::{self, ComplexDD, GivenAs, complex_rows, outside_rows};
use kirchhoff_audit::elliptic::ulp::{ulp_error, ulp_error_complex};
use kirchhoff_audit::elliptic::*;
use kirchhoff_audit::tolerances::{
    ELLIPTIC_COMPLEX_AM_REL, ELLIPTIC_COMPLEX_DERIVATIVE_REL, ELLIPTIC_COMPLEX_GD_REL,
    ELLIPTIC_RANGE_BOUND_REL, ELLIPTIC_SERIES_ABS, ELLIPTIC_SERIES_TRUNCATION_REL,
};
use num_complex::Complex64;

/// The binary's `elliptic-report` module (it lives on the binary's side, not in the library).
#[allow(dead_code)]
#[path = "../src/bin/kirchhoff-audit/elliptic_report.rs"]
mod elliptic_report;

fn data_rows(csv: &str) -> usize {
    csv.lines().filter(|l| !l.starts_with('#')).count() - 1
}

#[test]
fn extended_reference_files_have_all_their_rows() {
    assert_eq!(outside_rows().len(), data_rows(reference::OUTSIDE_CSV));
    assert_eq!(complex_rows().len(), data_rows(reference::COMPLEX_CSV));
    assert!(outside_rows().len() > 1500);
    assert!(complex_rows().len() > 1400);
    // the regions are there
    let out = outside_rows();
    assert!(out.iter().filter(|r| r.parameter().m() < 0.0).count() > 600);
    assert!(out.iter().filter(|r| r.parameter().m() > 1.0).count() > 600);
    assert!(out.iter().any(|r| r.given == GivenAs::M1));
    let cx = complex_rows();
    for tag in [
        "bulk",
        "beyond_strip",
        "real_axis",
        "imag_axis",
        "pole",
        "zero",
        "hard",
    ] {
        assert!(cx.iter().any(|r| r.tag == tag), "no {tag} rows");
    }
}

/// Max and median of a list of errors (NaN counts as +inf).
fn stats(e: &[f64]) -> (f64, f64) {
    let mut v: Vec<f64> = e
        .iter()
        .map(|x| if x.is_nan() { f64::INFINITY } else { *x })
        .collect();
    v.sort_by(|a, b| a.total_cmp(b));
    (v.last().copied().unwrap_or(0.0), v[v.len() / 2])
}

#[test]
fn sn_cn_dn_am_outside_unit_range_within_budget() {
    let budget = [
        SN_OUTSIDE_ULP,
        CN_OUTSIDE_ULP,
        DN_OUTSIDE_ULP,
        AM_OUTSIDE_ULP,
    ];
    let names = ["sn", "cn", "dn", "am"];
    let mut errs: [[Vec<f64>; 4]; 2] = Default::default();
    let mut failures = Vec::new();
    for r in outside_rows() {
        let (sn, cn, dn) = match r.given {
            GivenAs::M => jacobi_sn_cn_dn(r.u, r.value),
            GivenAs::M1 => jacobi_sn_cn_dn_from_m1(r.u, r.value),
        };
        let am = match r.given {
            GivenAs::M => jacobi_am(r.u, r.value),
            GivenAs::M1 => jacobi_am_from_m1(r.u, r.value),
        };
        // the parameter-struct entry point gives the same values
        assert_eq!(
            (sn, cn, dn),
            jacobi_sn_cn_dn_param(r.u, r.parameter()),
            "u={:e}",
            r.u
        );
        let e = [
            ulp_error(sn, r.sn),
            ulp_error(cn, r.cn),
            ulp_error(dn, r.dn),
            ulp_error(am, r.am),
        ];
        let region = usize::from(r.parameter().m() > 1.0);
        for k in 0..4 {
            errs[region][k].push(e[k]);
            if e[k].is_nan() || e[k] > budget[k] {
                failures.push(format!(
                    "u={:e} {:?}={:e} ({}): {} {:.3} ulp",
                    r.u, r.given, r.value, r.tag, names[k], e[k]
                ));
            }
        }
    }
    for (region, name) in [(0, "m < 0"), (1, "m > 1")] {
        for k in 0..4 {
            let (max, med) = stats(&errs[region][k]);
            eprintln!(
                "{name}: {} max {max:.3} median {med:.3} ulp ({} rows)",
                names[k],
                errs[region][k].len()
            );
        }
    }
    assert!(
        failures.is_empty(),
        "{} over budget:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn cerr(v: Complex64, t: ComplexDD) -> f64 {
    ulp_error_complex(v, t.re, t.im)
}

#[test]
fn complex_sn_cn_dn_am_within_budget() {
    let budget = [
        SN_COMPLEX_ULP,
        CN_COMPLEX_ULP,
        DN_COMPLEX_ULP,
        AM_COMPLEX_ULP,
    ];
    let names = ["sn", "cn", "dn", "am"];
    let mut errs: [Vec<f64>; 4] = Default::default();
    let mut failures = Vec::new();
    for r in complex_rows() {
        let p = r.parameter();
        let (sn, cn, dn) = jacobi_sn_cn_dn_complex_param(r.z(), p);
        let am = match r.given {
            GivenAs::M => jacobi_am_complex(r.z(), r.value),
            GivenAs::M1 => jacobi_am_complex_from_m1(r.z(), r.value),
        };
        assert_eq!(
            am.re.to_bits(),
            jacobi_am_complex_param(r.z(), p).re.to_bits()
        );
        let e = [
            cerr(sn, r.sn),
            cerr(cn, r.cn),
            cerr(dn, r.dn),
            cerr(am, r.am),
        ];
        for k in 0..4 {
            errs[k].push(e[k]);
            if e[k].is_nan() || e[k] > budget[k] {
                failures.push(format!(
                    "z={:e}{:+e}i {:?}={:e} ({}): {} {:.3} ulp",
                    r.x, r.y, r.given, r.value, r.tag, names[k], e[k]
                ));
            }
        }
    }
    for k in 0..4 {
        let (max, med) = stats(&errs[k]);
        eprintln!(
            "complex: {} max {max:.3} median {med:.3} ulp ({} rows)",
            names[k],
            errs[k].len()
        );
    }
    assert!(
        failures.is_empty(),
        "{} over budget:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Rows strictly inside the strip |Im z| < K', away from the poles.
fn strip_rows() -> Vec<reference::ComplexRow> {
    complex_rows()
        .into_iter()
        .filter(|r| r.tag != "beyond_strip" && r.tag != "pole")
        .collect()
}

#[test]
fn complex_am_satisfies_sin_am_sn_and_cos_am_cn() {
    let mut worst = 0.0f64;
    for r in strip_rows() {
        let p = r.parameter();
        let (sn, cn, _) = jacobi_sn_cn_dn_complex_param(r.z(), p);
        let a = jacobi_am_complex_param(r.z(), p);
        // sin and cos of a carry its error times |a| (and e^|Im a|, in |sn|, |cn|)
        let scale = 1.0 + a.norm();
        let es = (a.sin() - sn).norm() / (scale * sn.norm().max(1.0));
        let ec = (a.cos() - cn).norm() / (scale * cn.norm().max(1.0));
        worst = worst.max(es).max(ec);
        assert!(
            es < ELLIPTIC_COMPLEX_AM_REL && ec < ELLIPTIC_COMPLEX_AM_REL,
            "z={} {:?}={}: {es:e} {ec:e}",
            r.z(),
            r.given,
            r.value
        );
    }
    eprintln!("sin am = sn, cos am = cn: worst relative residual {worst:e}");
}

#[test]
fn complex_am_is_the_real_am_on_the_real_axis() {
    for m in [0.0, 1e-300, 0.3, 0.5, 0.999, 1.0] {
        for x in [0.0, 1e-300, 0.4, 1.7, -2.9, 31.0, 1e3, -1e6] {
            let a = jacobi_am_complex(Complex64::new(x, 0.0), m);
            assert_eq!(a.re.to_bits(), jacobi_am(x, m).to_bits(), "x={x} m={m}");
            assert_eq!(a.im, 0.0);
        }
    }
    for m1 in [1e-300, 1e-12, 0.25] {
        let a = jacobi_am_complex_from_m1(Complex64::new(3.5, 0.0), m1);
        assert_eq!(a.re, jacobi_am_from_m1(3.5, m1));
    }
}

#[test]
fn complex_am_symmetries_quasi_period_and_derivative() {
    for m in [1e-12, 0.2, 0.5, 0.8, 1.0 - 1e-9] {
        let k = complete_k(m);
        let kp = complete_k_from_m1(m);
        for (fx, fy) in [
            (0.3, 0.2),
            (1.1, -0.7),
            (-2.6, 0.95),
            (5.3, -0.4),
            (0.0, 0.5),
        ] {
            let z = Complex64::new(fx * k, fy * kp);
            let a = jacobi_am_complex(z, m);
            // conjugate and odd symmetry: exact
            assert_eq!(jacobi_am_complex(z.conj(), m), a.conj());
            assert_eq!(jacobi_am_complex(-z, m), -a);
            // am(z + 2K) = am(z) + π
            let b = jacobi_am_complex(z + 2.0 * k, m);
            let tol = ELLIPTIC_COMPLEX_AM_REL * (1.0 + a.norm()) * (1.0 + k);
            assert_abs_diff_eq!(b.re - a.re, std::f64::consts::PI, epsilon = tol);
            assert_abs_diff_eq!(b.im, a.im, epsilon = tol);
            // d am/dz = dn, along both directions (analytic: Cauchy-Riemann)
            let (_, _, dn) = jacobi_sn_cn_dn_complex(z, m);
            let h = 1e-5;
            for dir in [Complex64::new(h, 0.0), Complex64::new(0.0, h)] {
                let d =
                    (jacobi_am_complex(z + dir, m) - jacobi_am_complex(z - dir, m)) / (2.0 * dir);
                let tol = ELLIPTIC_COMPLEX_DERIVATIVE_REL * (1.0 + dn.norm());
                assert_abs_diff_eq!(d.re, dn.re, epsilon = tol);
                assert_abs_diff_eq!(d.im, dn.im, epsilon = tol);
            }
        }
    }
}

#[test]
fn complex_am_at_m_zero_and_one() {
    for (x, y) in [(0.3, 0.2), (-4.0, 1.5), (20.0, -0.01), (0.0, 7.0)] {
        let z = Complex64::new(x, y);
        assert_eq!(jacobi_am_complex(z, 0.0), z);
    }
    // m = 1: the Gudermannian gd(z) = 2 atan(tanh(z/2)) in |Im z| < π/2
    for (x, y) in [
        (0.3, 0.2),
        (-1.5, 1.2),
        (4.0, -0.7),
        (0.0, 1.5),
        (1e-3, -1e-3),
    ] {
        let z = Complex64::new(x, y);
        let gd = 2.0 * (z / 2.0).tanh().atan();
        let a = jacobi_am_complex(z, 1.0);
        // (the complex atan and tanh of num-complex lose about 2 ulp themselves)
        let tol = ELLIPTIC_COMPLEX_GD_REL * (1.0 + gd.norm());
        assert_abs_diff_eq!(a.re, gd.re, epsilon = tol);
        assert_abs_diff_eq!(a.im, gd.im, epsilon = tol);
    }
}

#[test]
fn complex_am_bad_input_is_nan_not_a_panic() {
    let nan = |a: Complex64| a.re.is_nan() && a.im.is_nan();
    assert!(nan(jacobi_am_complex(Complex64::new(f64::NAN, 0.5), 0.5)));
    assert!(nan(jacobi_am_complex(Complex64::new(0.5, f64::NAN), 0.5)));
    assert!(nan(jacobi_am_complex(Complex64::new(0.5, 0.5), f64::NAN)));
    assert!(nan(jacobi_am_complex(Complex64::new(0.5, 0.5), -0.5)));
    assert!(nan(jacobi_am_complex(Complex64::new(0.5, 0.5), 1.5)));
    assert!(nan(jacobi_am_complex(
        Complex64::new(f64::INFINITY, 0.5),
        0.5
    )));
    assert!(nan(jacobi_am_complex(
        Complex64::new(0.5, f64::INFINITY),
        0.5
    )));
    // on the real axis: the real am (am(inf | m < 1) = inf)
    assert_eq!(
        jacobi_am_complex(Complex64::new(f64::INFINITY, 0.0), 0.5).re,
        f64::INFINITY
    );
    // at the pole iK' the imaginary part is infinite, not NaN
    let kp = complete_k(0.5);
    let a = jacobi_am_complex(Complex64::new(0.0, kp), 0.5);
    assert!(a.im.is_infinite() || a.im > 30.0, "{a}");
}

#[test]
fn report_section_and_json_key() {
    use elliptic_report::{extended_markdown, measure_extended};
    let ext = measure_extended();
    assert_eq!(ext.outside_reference_rows, outside_rows().len());
    assert_eq!(ext.rows.len(), 2 * 4 + 3 * 4);
    for r in &ext.rows {
        assert!(r.max_ulp <= r.budget_ulp, "{r:?}");
        assert!(r.rows > 0);
    }
    let md = extended_markdown(&ext);
    assert!(md.contains("## Outside 0 <= m <= 1 and complex arguments"));
    assert!(md.contains("| am (jacobi_am_complex) |"));
    let r = elliptic_report::measure_with_peer(1, None);
    let json = elliptic_report::to_json_with_extended(&r, &ext);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["routines"].is_array());
    // every row names its function and tier; both tiers of sn, cn, dn and the baseline are there
    let rows = v["routines"].as_array().unwrap();
    let mut tiers = std::collections::BTreeSet::new();
    for row in rows {
        let f = row["function"].as_str().expect("function");
        let t = row["tier"].as_str().expect("tier");
        assert!(["sn_cn_dn", "am", "K", "E"].contains(&f), "{f}");
        assert!(
            ["fast", "accurate", "fixed_m", "baseline", "peer"].contains(&t),
            "{t}"
        );
        if f == "sn_cn_dn" {
            tiers.insert(t.to_string());
        }
    }
    for t in ["fast", "accurate", "fixed_m", "baseline"] {
        assert!(tiers.contains(t), "no sn_cn_dn row of tier {t}");
    }
    assert_eq!(
        v["extended"]["rows"].as_array().unwrap().len(),
        ext.rows.len()
    );
}

#[test]
fn outside_extremes_are_finite_or_nan_without_panics() {
    let ms = [
        -f64::MAX,
        -1e300,
        -1e200,
        -2f64.powi(60),
        -1e-300,
        -5e-324,
        1.0 + f64::EPSILON,
        2f64.powi(60),
        1e200,
        1e300,
        f64::MAX,
    ];
    for m in ms {
        for u in [0.0, 5e-324, 1e-300, 0.5, 1e3, 1e8, 1e300, f64::MAX] {
            for u in [u, -u] {
                let (sn, cn, dn) = jacobi_sn_cn_dn(u, m);
                for v in [sn, cn, dn] {
                    assert!(v.is_nan() || v.is_finite(), "u={u:e} m={m:e}: {v}");
                }
                if sn.is_finite() && m > 1.0 {
                    assert!(
                        sn.abs() <= 1.0 / m.sqrt() * (1.0 + ELLIPTIC_RANGE_BOUND_REL),
                        "u={u:e} m={m:e}"
                    );
                    assert!(dn.abs() <= 1.0 && cn.abs() <= 1.0, "u={u:e} m={m:e}");
                }
                if cn.is_finite() && m < 0.0 {
                    assert!(cn.abs() <= 1.0 && dn >= 1.0, "u={u:e} m={m:e}: {cn} {dn}");
                }
            }
        }
    }
    // across the double-double limit of the parameter (|m| = 1e290): small u against the
    // series sn = u (1 - (1 + m) u²/6), dn = 1 - m u²/2 + O(u^4 m²)
    for m in [-1e289, -1e291, 1e289, 1e291] {
        let u = 1e-150;
        let (sn, cn, dn) = jacobi_sn_cn_dn(u, m);
        let (ts, td) = (-(1.0 + m) * u * u / 6.0, -m * u * u / 2.0);
        assert_abs_diff_eq!(
            sn / u,
            1.0 + ts,
            epsilon = ELLIPTIC_SERIES_ABS + ELLIPTIC_SERIES_TRUNCATION_REL * ts.abs()
        );
        assert_abs_diff_eq!(
            dn,
            1.0 + td,
            epsilon = ELLIPTIC_SERIES_ABS + ELLIPTIC_SERIES_TRUNCATION_REL * td.abs()
        );
        assert_eq!(cn, 1.0);
    }
    // m = 1 + 2^-52 given as m and as m1 = -2^-52: the same exact parameter
    for u in [0.3, 7.0, 1e3] {
        assert_eq!(
            jacobi_sn_cn_dn(u, 1.0 + f64::EPSILON),
            jacobi_sn_cn_dn_from_m1(u, -f64::EPSILON)
        );
    }
}
