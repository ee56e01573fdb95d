//! Every routine against the mpmath reference data (tests/data/elliptic_*.csv), within the
//! ulp budgets of `src/elliptic/budget.rs`.

use kirchhoff_audit::elliptic::budget::*;
use kirchhoff_audit::elliptic::reference::{GivenAs, complete_rows, jacobi_rows};
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;

#[test]
fn reference_files_have_all_their_rows() {
    let data_rows = |csv: &str| csv.lines().filter(|l| !l.starts_with('#')).count() - 1;
    assert_eq!(jacobi_rows().len(), data_rows(reference::JACOBI_CSV));
    assert_eq!(complete_rows().len(), data_rows(reference::COMPLETE_CSV));
    assert!(jacobi_rows().len() > 1500);
}

/// The budgets of a row for sn, cn, dn, am.
type Budgets = fn(&reference::JacobiRow) -> [f64; 4];

/// One budget for every row (the fixed-parameter form).
fn every_row(_: &reference::JacobiRow) -> [f64; 4] {
    [SN_ULP, CN_ULP, DN_ULP, AM_ULP]
}

/// The fast tier: the bulk budgets on the random rows, `FAST_HARD_ULP` on the hard ones.
fn fast_tier(r: &reference::JacobiRow) -> [f64; 4] {
    if r.tag == "bulk" {
        [SN_ULP, CN_ULP, DN_ULP, AM_ULP]
    } else {
        [FAST_HARD_ULP, FAST_HARD_ULP, FAST_HARD_ULP, AM_ULP]
    }
}

/// The accurate tier.
fn accurate_tier(_: &reference::JacobiRow) -> [f64; 4] {
    [SN_ACCURATE_ULP, CN_ACCURATE_ULP, DN_ACCURATE_ULP, AM_ULP]
}

fn check_jacobi(
    name: &str,
    budgets: Budgets,
    f: impl Fn(&reference::JacobiRow) -> (f64, f64, f64, f64),
) {
    let mut worst = [0.0f64; 4];
    let mut failures = Vec::new();
    for r in jacobi_rows() {
        let (sn, cn, dn, am) = f(&r);
        let e = [
            ulp_error(sn, r.sn),
            ulp_error(cn, r.cn),
            ulp_error(dn, r.dn),
            ulp_error(am, r.am),
        ];
        let budget = budgets(&r);
        for k in 0..4 {
            worst[k] = worst[k].max(e[k]);
            if e[k].is_nan() || e[k] > budget[k] {
                failures.push(format!(
                    "{name} u={:e} {:?}={:e}: errors {:?}",
                    r.u, r.given, r.value, e
                ));
            }
        }
    }
    eprintln!(
        "{name}: max ulp sn {:.3} cn {:.3} dn {:.3} am {:.3}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(
        failures.is_empty(),
        "{} rows over budget:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn sn_cn_dn_am_within_budget_on_reference_set() {
    check_jacobi("fast tier", fast_tier, |r| {
        let (sn, cn, dn) = match r.given {
            GivenAs::M => jacobi_sn_cn_dn(r.u, r.value),
            GivenAs::M1 => jacobi_sn_cn_dn_from_m1(r.u, r.value),
        };
        let am = match r.given {
            GivenAs::M => jacobi_am(r.u, r.value),
            GivenAs::M1 => jacobi_am_from_m1(r.u, r.value),
        };
        (sn, cn, dn, am)
    });
}

#[test]
fn accurate_tier_within_budget_on_reference_set() {
    check_jacobi("accurate tier", accurate_tier, |r| {
        let (sn, cn, dn) = match r.given {
            GivenAs::M => jacobi_sn_cn_dn_accurate(r.u, r.value),
            GivenAs::M1 => jacobi_sn_cn_dn_from_m1_accurate(r.u, r.value),
        };
        (sn, cn, dn, jacobi_am_param(r.u, r.parameter()))
    });
}

#[test]
fn fixed_m_form_within_budget_on_reference_set() {
    check_jacobi("fixed-m", every_row, |r| {
        let j = match r.given {
            GivenAs::M => JacobiFixedM::new(r.value),
            GivenAs::M1 => JacobiFixedM::from_m1(r.value),
        }
        .expect("reference parameters are in [0, 1]");
        let (sn, cn, dn) = j.sn_cn_dn(r.u);
        (sn, cn, dn, j.am(r.u))
    });
}

#[test]
fn complete_k_and_e_within_budget_from_m_and_from_m1() {
    let mut worst = (0.0f64, 0.0f64);
    let mut failures = Vec::new();
    for r in complete_rows() {
        let (k, e) = match r.given {
            GivenAs::M => (complete_k(r.value), complete_e(r.value)),
            GivenAs::M1 => (complete_k_from_m1(r.value), complete_e_from_m1(r.value)),
        };
        let (ek, ee) = (ulp_error(k, r.k), ulp_error(e, r.e));
        worst = (worst.0.max(ek), worst.1.max(ee));
        if ek.is_nan() || ee.is_nan() || ek > K_ULP || ee > E_ULP {
            failures.push(format!("{:?}={:e}: K {ek} E {ee}", r.given, r.value));
        }
    }
    eprintln!("K max {:.3} ulp, E max {:.3} ulp", worst.0, worst.1);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn baselines_stay_comparable_on_their_domain() {
    use kirchhoff_audit::elliptic::landen::{agm_complete_k_e, landen_sn_cn_dn_am};
    let mut worst_k_e = 0.0f64;
    for r in complete_rows().iter().filter(|r| r.tag != "negative_m") {
        let p = match r.given {
            GivenAs::M => Parameter::from_m_unchecked(r.value),
            GivenAs::M1 => Parameter::from_m1_unchecked(r.value),
        };
        let (k, e) = agm_complete_k_e(p);
        worst_k_e = worst_k_e.max(ulp_error(k, r.k)).max(ulp_error(e, r.e));
    }
    let mut worst_jac = 0.0f64;
    for r in jacobi_rows().iter().filter(|r| r.tag == "bulk") {
        let (sn, cn, dn, _) = landen_sn_cn_dn_am(r.u, r.parameter());
        for (v, t) in [(sn, r.sn), (cn, r.cn), (dn, r.dn)] {
            worst_jac = worst_jac.max(ulp_error(v, t));
        }
    }
    eprintln!(
        "baselines: AGM K, E max {worst_k_e:.2} ulp; Landen sn, cn, dn on the bulk max {worst_jac:.3e} ulp"
    );
    assert!(worst_k_e <= BASELINE_K_E_ULP);
    assert!(worst_jac <= BASELINE_SN_CN_DN_ULP);
}
