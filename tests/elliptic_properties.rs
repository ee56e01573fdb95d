//! Randomized checks beyond the data files: the fast routines against the independent
//! double-double path (`elliptic::hp`: AGM, Taylor series and duplication), within the
//! budgets of `budget.rs`, and the identities of the functions (DLMF 22.6, 22.8, 22.13,
//! 19.7.1), with the tolerances named in `tolerances.rs`.

use kirchhoff_audit::elliptic::budget::{
    AM_ULP, CN_ACCURATE_ULP, CN_ULP, DN_ACCURATE_ULP, DN_ULP, E_ULP, FAST_HARD_ULP, K_ULP,
    SN_ACCURATE_ULP, SN_ULP,
};
use kirchhoff_audit::elliptic::dd::DD;
use kirchhoff_audit::elliptic::hp::{complete_e_dd, complete_k_dd, sn_cn_dn_dd};
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;
use kirchhoff_audit::tolerances::*;
use proptest::prelude::*;

/// m1 either uniform in (0, 1] or log-uniform down to 1e-12 (m close to 1).
fn m1_strategy() -> impl Strategy<Value = f64> {
    prop_oneof![(1e-9f64..1.0), (-12.0f64..0.0).prop_map(|e| 10f64.powf(e))]
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(600))]

    #[test]
    fn sn_cn_dn_match_the_double_double_path(u in -60.0f64..60.0, m1 in m1_strategy()) {
        let (s, c, d) = sn_cn_dn_dd(u, m1);
        let (sn, cn, dn) = jacobi_sn_cn_dn_from_m1(u, m1);
        prop_assert!(ulp_error(sn, s) <= SN_ULP, "sn u={u} m1={m1}: {} ulp", ulp_error(sn, s));
        prop_assert!(ulp_error(cn, c) <= CN_ULP, "cn u={u} m1={m1}: {} ulp", ulp_error(cn, c));
        prop_assert!(ulp_error(dn, d) <= DN_ULP, "dn u={u} m1={m1}: {} ulp", ulp_error(dn, d));
        // the same through the parameter m where m is exact
        if m1 >= 0.5 {
            let m = 1.0 - m1;
            prop_assert_eq!(jacobi_sn_cn_dn(u, m), (sn, cn, dn));
        }
    }

    #[test]
    fn accurate_tier_matches_the_double_double_path(u in -200.0f64..200.0, m1 in m1_strategy()) {
        let (s, c, d) = sn_cn_dn_dd(u, m1);
        let (sn, cn, dn) = jacobi_sn_cn_dn_from_m1_accurate(u, m1);
        prop_assert!(ulp_error(sn, s) <= SN_ACCURATE_ULP, "sn u={u} m1={m1}: {} ulp", ulp_error(sn, s));
        prop_assert!(ulp_error(cn, c) <= CN_ACCURATE_ULP, "cn u={u} m1={m1}: {} ulp", ulp_error(cn, c));
        prop_assert!(ulp_error(dn, d) <= DN_ACCURATE_ULP, "dn u={u} m1={m1}: {} ulp", ulp_error(dn, d));
    }

    /// The fast tier at the arguments it hands on or takes near a zero: u within 1e-9 to
    /// 1e-3 (relative) of n K, where the reduction check decides between the tiers.
    #[test]
    fn fast_tier_near_the_zeros_matches_the_double_double_path(
        n in 1i32..40, rel in -9.0f64..-3.0, neg in any::<bool>(), m1 in m1_strategy()
    ) {
        let k = complete_k_from_m1(m1);
        let off = 10f64.powf(rel) * if neg { -1.0 } else { 1.0 };
        let u = n as f64 * k * (1.0 + off);
        let (s, c, d) = sn_cn_dn_dd(u, m1);
        let (sn, cn, dn) = jacobi_sn_cn_dn_from_m1(u, m1);
        prop_assert!(ulp_error(sn, s) <= FAST_HARD_ULP, "sn u={u} m1={m1}: {} ulp", ulp_error(sn, s));
        prop_assert!(ulp_error(cn, c) <= FAST_HARD_ULP, "cn u={u} m1={m1}: {} ulp", ulp_error(cn, c));
        prop_assert!(ulp_error(dn, d) <= FAST_HARD_ULP, "dn u={u} m1={m1}: {} ulp", ulp_error(dn, d));
    }

    #[test]
    fn fixed_m_form_matches_the_double_double_path(u in -200.0f64..200.0, m1 in m1_strategy()) {
        let j = JacobiFixedM::from_m1(m1).unwrap();
        let (s, c, d) = sn_cn_dn_dd(u, m1);
        let (sn, cn, dn) = j.sn_cn_dn(u);
        prop_assert!(ulp_error(sn, s) <= SN_ULP && ulp_error(cn, c) <= CN_ULP && ulp_error(dn, d) <= DN_ULP,
            "u={u} m1={m1}: {} {} {}", ulp_error(sn, s), ulp_error(cn, c), ulp_error(dn, d));
    }

    #[test]
    fn fixed_m_form_keeps_relative_accuracy_near_the_zeros(
        n in 0u32..400, rel in -1e-9f64..1e-9, m1 in m1_strategy()
    ) {
        // u within 1e-9 relative of n K: sn (even n) or cn (odd n) is tiny there; the
        // tables centre a piece on each zero
        let j = JacobiFixedM::from_m1(m1).unwrap();
        let u = n as f64 * j.quarter_period() * (1.0 + rel);
        let (s, c, d) = sn_cn_dn_dd(u, m1);
        let (sn, cn, dn) = j.sn_cn_dn(u);
        prop_assert!(ulp_error(sn, s) <= SN_ULP && ulp_error(cn, c) <= CN_ULP && ulp_error(dn, d) <= DN_ULP,
            "u={u} m1={m1}: {} {} {}", ulp_error(sn, s), ulp_error(cn, c), ulp_error(dn, d));
    }

    #[test]
    fn quarter_period_matches_the_agm_in_double_double(m1 in m1_strategy()) {
        let k = complete_k_dd(DD::from_f64(m1));
        prop_assert!(ulp_error(complete_k_from_m1(m1), k) <= K_ULP);
        prop_assert!(ulp_error(JacobiFixedM::from_m1(m1).unwrap().quarter_period(), k) <= K_ULP);
    }

    #[test]
    fn complete_e_matches_the_agm_in_double_double(m1 in m1_strategy()) {
        let e = complete_e_dd(DD::from_f64(m1));
        let err = ulp_error(complete_e_from_m1(m1), e);
        prop_assert!(err <= E_ULP, "E from m1 = {m1}: {err} ulp");
        // and from m where m is exact
        if m1 >= 0.5 {
            let err = ulp_error(complete_e(1.0 - m1), e);
            prop_assert!(err <= E_ULP, "E from m = {}: {err} ulp", 1.0 - m1);
        }
    }
}

proptest! {
    #![proptest_config(config(2000))]

    #[test]
    fn sn_squared_plus_cn_squared_is_one(u in -1e4f64..1e4, m1 in m1_strategy()) {
        let (sn, cn, dn) = jacobi_sn_cn_dn_from_m1(u, m1);
        let m = 1.0 - m1;
        prop_assert!((sn * sn + cn * cn - 1.0).abs() <= ELLIPTIC_IDENTITY_ABS);
        prop_assert!((dn * dn + m * sn * sn - 1.0).abs() <= ELLIPTIC_IDENTITY_ABS);
    }

    #[test]
    fn addition_theorem_for_sn(a in -4000i64..4000, b in -4000i64..4000, m in 0.0f64..0.999) {
        // u, v multiples of 2^-7, so u + v is exact
        let (u, v) = (a as f64 / 128.0, b as f64 / 128.0);
        let (su, cu, du) = jacobi_sn_cn_dn(u, m);
        let (sv, cv, dv) = jacobi_sn_cn_dn(v, m);
        let rhs = (su * cv * dv + sv * cu * du) / (1.0 - m * su * su * sv * sv);
        let lhs = jacobi_sn_cn_dn(u + v, m).0;
        prop_assert!((lhs - rhs).abs() <= ELLIPTIC_ADDITION_ABS / (1.0 - m), "{lhs} vs {rhs}");
    }

    #[test]
    fn addition_theorems_for_cn_and_dn(a in -4000i64..4000, b in -4000i64..4000, m in 0.0f64..0.999) {
        // DLMF 22.8.2-3; u, v multiples of 2^-7, so u + v is exact
        let (u, v) = (a as f64 / 128.0, b as f64 / 128.0);
        let (su, cu, du) = jacobi_sn_cn_dn(u, m);
        let (sv, cv, dv) = jacobi_sn_cn_dn(v, m);
        let den = 1.0 - m * su * su * sv * sv;
        let cn_rhs = (cu * cv - su * du * sv * dv) / den;
        let dn_rhs = (du * dv - m * su * cu * sv * cv) / den;
        let (_, cn, dn) = jacobi_sn_cn_dn(u + v, m);
        let tol = ELLIPTIC_ADDITION_ABS / (1.0 - m);
        prop_assert!((cn - cn_rhs).abs() <= tol, "cn({u} + {v}|{m}) = {cn} vs {cn_rhs}");
        prop_assert!((dn - dn_rhs).abs() <= tol, "dn({u} + {v}|{m}) = {dn} vs {dn_rhs}");
    }

    #[test]
    fn fresh_routines_are_periodic(u in -1e3f64..1e3, m1 in m1_strategy(), n in -50i32..50) {
        // as am_gains_pi_over_each_half_period, for the fresh-parameter routines: over 2nK
        // sn, cn take the sign (-1)^n, dn is unchanged, am gains nπ (DLMF 22.4.3, 22.16.2)
        let k = complete_k_from_m1(m1);
        let v = u + 2.0 * n as f64 * k;
        let tol = ELLIPTIC_PERIOD_ULPS * f64::EPSILON * (v.abs() + u.abs() + 2.0 * k * n.abs() as f64 + 4.0);
        let (s0, c0, d0) = jacobi_sn_cn_dn_from_m1(u, m1);
        let (s1, c1, d1) = jacobi_sn_cn_dn_from_m1(v, m1);
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        prop_assert!((s1 - sign * s0).abs() <= tol && (c1 - sign * c0).abs() <= tol && (d1 - d0).abs() <= tol,
            "u={u} n={n} m1={m1}: ({s0}, {c0}, {d0}) and ({s1}, {c1}, {d1})");
        let shift = jacobi_am_from_m1(v, m1) - jacobi_am_from_m1(u, m1) - n as f64 * std::f64::consts::PI;
        prop_assert!(shift.abs() <= tol, "am shift {shift}, tol {tol}");
    }

    #[test]
    fn derivative_of_sn_is_cn_dn(u in -20.0f64..20.0, m in 0.0f64..0.99) {
        let h = 2f64.powi(-16);
        let (_, cn, dn) = jacobi_sn_cn_dn(u, m);
        let d = (jacobi_sn_cn_dn(u + h, m).0 - jacobi_sn_cn_dn(u - h, m).0) / (2.0 * h);
        prop_assert!((d - cn * dn).abs() <= ELLIPTIC_DERIVATIVE_ABS);
        // and of am, dn
        let da = (jacobi_am(u + h, m) - jacobi_am(u - h, m)) / (2.0 * h);
        prop_assert!((da - dn).abs() <= ELLIPTIC_DERIVATIVE_ABS);
    }

    #[test]
    fn am_gains_pi_over_each_half_period(u in -1e3f64..1e3, m1 in m1_strategy(), n in -50i32..50) {
        let j = JacobiFixedM::from_m1(m1).unwrap();
        let k = j.quarter_period();
        let v = u + 2.0 * n as f64 * k;
        let tol = ELLIPTIC_PERIOD_ULPS * f64::EPSILON * (v.abs() + u.abs() + 2.0 * k * n.abs() as f64 + 4.0);
        let shift = j.am(v) - j.am(u) - n as f64 * std::f64::consts::PI;
        prop_assert!(shift.abs() <= tol, "shift {shift}, tol {tol}");
        // sn, cn change sign over 2K, dn does not
        let (s0, c0, d0) = j.sn_cn_dn(u);
        let (s1, c1, d1) = j.sn_cn_dn(v);
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        prop_assert!((s1 - sign * s0).abs() <= tol && (c1 - sign * c0).abs() <= tol && (d1 - d0).abs() <= tol);
    }

    #[test]
    fn am_is_smooth_and_increasing(u in 0.0f64..100.0, m1 in m1_strategy()) {
        let h = 1e-3;
        let (a0, a1) = (jacobi_am_from_m1(u, m1), jacobi_am_from_m1(u + h, m1));
        prop_assert!(a1 > a0 && a1 - a0 <= h * (1.0 + 1e-12));
        let (sn, cn, _) = jacobi_sn_cn_dn_from_m1(u, m1);
        prop_assert!((a0.sin() - sn).abs() <= 4.0 * f64::EPSILON * (1.0 + a0.abs()));
        prop_assert!((a0.cos() - cn).abs() <= 4.0 * f64::EPSILON * (1.0 + a0.abs()));
    }

    #[test]
    fn legendre_relation(m in 1e-6f64..0.999999) {
        let (k, e) = (complete_k(m), complete_e(m));
        let (kp, ep) = (complete_k_from_m1(m), complete_e_from_m1(m));
        let lhs = e * kp + ep * k - k * kp;
        prop_assert!((lhs - std::f64::consts::FRAC_PI_2).abs() <= ELLIPTIC_LEGENDRE_REL * k * kp);
    }

    #[test]
    fn no_panics_and_nan_propagates(u in any::<f64>(), m in any::<f64>()) {
        let (s, c, d) = jacobi_sn_cn_dn(u, m);
        let a = jacobi_am(u, m);
        let _ = (complete_k(m), complete_e(m), complete_k_from_m1(m), complete_e_from_m1(m));
        if u.is_nan() || m.is_nan() {
            prop_assert!(s.is_nan() && c.is_nan() && d.is_nan() && a.is_nan());
        }
    }

    #[test]
    fn am_stays_within_budget_against_the_lift_of_the_dd_path(u in 0.0f64..60.0, m1 in m1_strategy()) {
        // am = atan2(sn, cn) + 2πj with the dd values; j from the fast am itself
        let (s, c, _) = sn_cn_dn_dd(u, m1);
        let a = jacobi_am_from_m1(u, m1);
        let base = s.hi.atan2(c.hi);
        let j = ((a - base) / std::f64::consts::TAU).round();
        let truth = base + std::f64::consts::TAU * j;
        prop_assert!((a - truth).abs() <= (AM_ULP + 1.0) * f64::EPSILON * a.abs().max(1e-300) + 1e-300);
    }
}
