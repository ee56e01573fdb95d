//! Special values, IEEE conventions, constructors and the complex argument.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use kirchhoff_audit::elliptic::*;
use kirchhoff_audit::tolerances::{
    COMPLETE_REFERENCE_REL, ELLIPTIC_AM_SIN_COS_ABS, ELLIPTIC_COMPLEX_REL,
    ELLIPTIC_LARGE_ARGUMENT_ABS, ELLIPTIC_LARGE_ARGUMENT_REFERENCE_ABS,
    ELLIPTIC_LIFTED_AMPLITUDE_ABS, ELLIPTIC_RANGE_BOUND_REL, ELLIPTIC_TRANSFORMED_DN_REL,
    ELLIPTIC_TRANSFORMED_IDENTITY_ABS, ELLIPTIC_ZERO_AT_PERIOD_ABS,
};
use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, PI};

#[test]
fn complete_integrals_at_the_ends_of_the_range() {
    assert_eq!(complete_k(0.0), FRAC_PI_2);
    assert_eq!(complete_e(0.0), FRAC_PI_2);
    assert_eq!(complete_k(1.0), f64::INFINITY);
    assert_eq!(complete_e(1.0), 1.0);
    assert_eq!(complete_k_from_m1(0.0), f64::INFINITY);
    assert_eq!(complete_e_from_m1(0.0), 1.0);
    assert_eq!(complete_k(f64::NEG_INFINITY), 0.0);
    assert_eq!(complete_e(f64::NEG_INFINITY), f64::INFINITY);
    for bad in [1.5, f64::INFINITY, f64::NAN] {
        assert!(complete_k(bad).is_nan() && complete_e(bad).is_nan());
    }
    for bad in [-0.5, f64::NAN] {
        assert!(complete_k_from_m1(bad).is_nan() && complete_e_from_m1(bad).is_nan());
    }
}

#[test]
fn jacobi_functions_at_m_zero_and_one() {
    for u in [0.3, 1.7, 25.0, -4.0] {
        assert_eq!(jacobi_sn_cn_dn(u, 0.0).2, 1.0);
        let (s, c, _) = jacobi_sn_cn_dn(u, 0.0);
        assert!((s - u.sin()).abs() <= f64::EPSILON && (c - u.cos()).abs() <= f64::EPSILON);
        let (s, c, d) = jacobi_sn_cn_dn_from_m1(u, 0.0);
        assert!((s - u.tanh()).abs() <= f64::EPSILON);
        assert!((c - 1.0 / u.cosh()).abs() <= 2.0 * f64::EPSILON * c && c == d);
        assert!((jacobi_am(u, 1.0) - u.sinh().atan()).abs() <= 2.0 * f64::EPSILON);
    }
    assert_eq!(jacobi_sn_cn_dn_from_m1(f64::INFINITY, 0.0), (1.0, 0.0, 0.0));
    assert_eq!(jacobi_am(f64::INFINITY, 1.0), FRAC_PI_2);
    assert_eq!(jacobi_am(f64::NEG_INFINITY, 0.5), f64::NEG_INFINITY);
}

#[test]
fn signs_zero_and_tiny_arguments() {
    assert_eq!(jacobi_sn_cn_dn(0.0, 0.5), (0.0, 1.0, 1.0));
    let (s, c, d) = jacobi_sn_cn_dn(-0.0, 0.5);
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0 && d == 1.0);
    assert_eq!(jacobi_sn_cn_dn(1e-300, 0.7).0, 1e-300);
    assert_eq!(jacobi_am(-1e-300, 0.7), -1e-300);
    let (a, b) = (jacobi_sn_cn_dn(2.5, 0.3), jacobi_sn_cn_dn(-2.5, 0.3));
    assert_eq!((a.0, a.1, a.2), (-b.0, b.1, b.2));
}

#[test]
fn nan_in_nan_out_and_infinite_argument() {
    let (s, c, d) = jacobi_sn_cn_dn(f64::NAN, 0.5);
    assert!(s.is_nan() && c.is_nan() && d.is_nan());
    let (s, c, d) = jacobi_sn_cn_dn(1.0, f64::NAN);
    assert!(s.is_nan() && c.is_nan() && d.is_nan());
    let (s, _, _) = jacobi_sn_cn_dn(f64::INFINITY, 0.5);
    assert!(s.is_nan());
    assert!(jacobi_am(f64::NAN, 0.2).is_nan());
}

#[test]
fn checked_constructors_report_what_was_wrong() {
    let e = JacobiFixedM::new(f64::NAN).unwrap_err();
    assert!(matches!(
        e,
        EllipticError::ParameterNotFinite { name: "m", .. }
    ));
    assert!(e.to_string().contains("not a finite number"));
    let e = JacobiFixedM::new(1.5).unwrap_err();
    assert!(matches!(e, EllipticError::ParameterOutOfRange { .. }));
    assert!(e.to_string().contains("0 <= m <= 1"));
    assert!(JacobiFixedM::from_m1(-1e-3).is_err());
    assert!(Parameter::from_m1(f64::INFINITY).is_err());
}

#[test]
fn modulus_constructors_square_the_modulus() {
    let k = 0.6f64;
    let a = JacobiFixedM::from_modulus(k).unwrap();
    let b = JacobiFixedM::new(k * k).unwrap();
    assert_eq!(a.sn_cn_dn(1.3), b.sn_cn_dn(1.3));
    let p = Parameter::from_complementary_modulus(1e-200).unwrap();
    assert_eq!(p.m1(), 1e-400_f64.max(0.0) + 1e-200 * 1e-200);
    assert_eq!(p.m(), 1.0);
}

#[test]
fn m1_keeps_parameters_that_m_cannot_represent() {
    // m = 1 - 1e-300 rounds to 1 as an f64 but not as m1: K is finite, cn(u) is not sech(u)
    // at large u
    let k = complete_k_from_m1(1e-300);
    assert!(k.is_finite() && k > 346.0);
    let j = JacobiFixedM::from_m1(1e-300).unwrap();
    assert_eq!(j.quarter_period(), k);
    let (s, _, _) = j.sn_cn_dn(2.0 * k);
    assert_abs_diff_eq!(s, 0.0, epsilon = ELLIPTIC_ZERO_AT_PERIOD_ABS);
}

#[test]
fn negative_and_large_parameters_by_transformation() {
    // m < 0: dn >= 1, sn² + cn² = 1, dn² + m sn² = 1
    for (u, m) in [(0.7, -0.5), (3.0, -3.0), (10.0, -100.0)] {
        let (s, c, d) = jacobi_sn_cn_dn(u, m);
        assert!(d >= 1.0);
        assert_abs_diff_eq!(
            s * s + c * c,
            1.0,
            epsilon = ELLIPTIC_TRANSFORMED_IDENTITY_ABS
        );
        assert_abs_diff_eq!(
            d * d + m * s * s,
            1.0,
            epsilon = ELLIPTIC_TRANSFORMED_DN_REL * (1.0 - m)
        );
        let a = jacobi_am(u, m);
        assert_abs_diff_eq!(a.sin(), s, epsilon = ELLIPTIC_AM_SIN_COS_ABS);
        assert_abs_diff_eq!(a.cos(), c, epsilon = ELLIPTIC_AM_SIN_COS_ABS);
    }
    // m > 1: |sn| <= 1/k
    for (u, m) in [(0.7, 1.5), (3.0, 4.0), (10.0, 100.0)] {
        let (s, c, d) = jacobi_sn_cn_dn(u, m);
        assert!(s.abs() <= (1.0 + ELLIPTIC_RANGE_BOUND_REL) / m.sqrt());
        assert_abs_diff_eq!(
            s * s + c * c,
            1.0,
            epsilon = ELLIPTIC_TRANSFORMED_IDENTITY_ABS
        );
        assert_abs_diff_eq!(
            d * d + m * s * s,
            1.0,
            epsilon = ELLIPTIC_TRANSFORMED_DN_REL * m
        );
    }
    // K and E for m < 0 through DLMF 19.7.5 (values from mpmath)
    let (k, e) = (complete_k(-3.0), complete_e(-3.0));
    assert_relative_eq!(k, 1.0782578237498217, max_relative = COMPLETE_REFERENCE_REL);
    assert_relative_eq!(e, 2.422112055136919, max_relative = COMPLETE_REFERENCE_REL);
}

#[test]
fn complex_argument_reduces_to_the_real_and_imaginary_axes() {
    let m = 0.6;
    let (s, c, d) = jacobi_sn_cn_dn(0.9, m);
    let (zs, zc, zd) = jacobi_sn_cn_dn_complex(Complex64::new(0.9, 0.0), m);
    assert_eq!((zs.re, zc.re, zd.re), (s, c, d));
    // sn(iy|m) = i sc(y|m1), cn(iy|m) = nc(y|m1), dn(iy|m) = dc(y|m1)   (DLMF 22.6.12)
    let (s1, c1, d1) = jacobi_sn_cn_dn(0.8, 1.0 - m);
    let (zs, zc, zd) = jacobi_sn_cn_dn_complex(Complex64::new(0.0, 0.8), m);
    let rel = |a: f64, b: f64| (a - b).abs() <= ELLIPTIC_COMPLEX_REL * b.abs();
    assert!(rel(zs.im, s1 / c1) && rel(zc.re, 1.0 / c1) && rel(zd.re, d1 / c1));
}

#[test]
fn complex_functions_satisfy_the_quadratic_identities() {
    for (x, y, m) in [
        (0.3, 0.4, 0.2),
        (1.2, -0.7, 0.8),
        (-2.0, 0.5, 0.5),
        (0.1, 1.0, 1e-9),
    ] {
        let (s, c, d) = jacobi_sn_cn_dn_complex(Complex64::new(x, y), m);
        let one = s * s + c * c;
        let two = d * d + s * s * m;
        let scale = (s.norm_sqr() + c.norm_sqr() + d.norm_sqr()).max(1.0);
        assert!((one - 1.0).norm() <= ELLIPTIC_COMPLEX_REL * scale, "{one}");
        assert!((two - 1.0).norm() <= ELLIPTIC_COMPLEX_REL * scale, "{two}");
    }
}

#[test]
fn amplitude_lift_passes_multiples_of_pi_at_multiples_of_2k() {
    let j = JacobiFixedM::new(0.999).unwrap();
    let k = j.quarter_period();
    for n in [1, 2, 10, 1000] {
        let a = j.am(2.0 * n as f64 * k);
        assert!(
            (a - n as f64 * PI).abs() <= 8.0 * f64::EPSILON * a,
            "n={n}: {a}"
        );
    }
}

#[test]
fn huge_arguments_stay_in_range_and_turn_nan_where_the_period_count_is_lost() {
    for m in [0.0, 0.5, 0.9] {
        let j = JacobiFixedM::new(m).unwrap();
        let k = complete_k(m);
        // below 2^52 quarter periods: in range, and the two forms agree (both reduce by K in
        // double-double; the error grows like u 2^-104)
        for u in [1e12, 1e15, 3e15 * k] {
            let (s, c, d) = jacobi_sn_cn_dn(u, m);
            let (s1, c1, d1) = j.sn_cn_dn(u);
            assert!(
                s.abs() <= 1.0 && c.abs() <= 1.0 && (0.0..=1.0).contains(&d),
                "{u} {m}"
            );
            for (a, b) in [(s, s1), (c, c1), (d, d1)] {
                assert_abs_diff_eq!(a, b, epsilon = ELLIPTIC_LARGE_ARGUMENT_ABS);
            }
        }
        // from 2^52 quarter periods on: NaN for sn, cn, dn; am is π u / (2K) to rounding
        for u in [5e15 * k, 1e18, 1e300] {
            let fresh = jacobi_sn_cn_dn(u, m);
            let fixed = j.sn_cn_dn(u);
            for v in [fresh.0, fresh.1, fresh.2, fixed.0, fixed.1, fixed.2] {
                assert!(v.is_nan(), "u = {u}, m = {m}: {v}");
            }
            let am = std::f64::consts::PI * u / (2.0 * k);
            for a in [jacobi_am(u, m), j.am(u)] {
                assert!(
                    (a - am).abs() <= 4.0 * f64::EPSILON * am,
                    "am({u}|{m}) = {a}, not {am}"
                );
            }
        }
    }
    // a point of the review (fixed form off by 4.7e9 ulp before the quotient was corrected):
    // m = 1/2, u = 4.2e15, cn = -0.31584795685723147 (mpmath)
    let u = 4224449656710096.5;
    let truth = -0.3158479568572315;
    let fixed = JacobiFixedM::new(0.5).unwrap().sn_cn_dn(u).1;
    let fresh = jacobi_sn_cn_dn(u, 0.5).1;
    for c in [fixed, fresh] {
        assert_abs_diff_eq!(c, truth, epsilon = ELLIPTIC_LARGE_ARGUMENT_REFERENCE_ABS);
    }
}

/// For m < 0, am is increasing and unbounded as for 0 <= m < 1 (dn > 0): ±inf at u = ±inf, and
/// π u/(2K(m)) from 2^52 quarter periods on, where sn and cn are NaN (the review found NaN
/// there); for m > 1 it is bounded and periodic, so am(±inf) has no value.
#[test]
fn amplitude_for_negative_m_is_unbounded_up_to_infinity() {
    for m in [-1e-300, -0.5, -3.0, -1e6] {
        assert_eq!(jacobi_am(f64::INFINITY, m), f64::INFINITY, "m = {m}");
        assert_eq!(
            jacobi_am(f64::NEG_INFINITY, m),
            f64::NEG_INFINITY,
            "m = {m}"
        );
        let k = complete_k(m);
        for u in [1e16 * k, -1e18, 1e300] {
            let lin = std::f64::consts::PI * u / (2.0 * k);
            let a = jacobi_am(u, m);
            assert!(
                (a - lin).abs() <= 4.0 * f64::EPSILON * lin.abs(),
                "am({u}|{m}) = {a}, not {lin}"
            );
        }
        // and below the limit the lift still meets the linear part at multiples of 2K
        let a = jacobi_am(2e6 * k, m);
        assert_abs_diff_eq!(
            a,
            1e6 * std::f64::consts::PI,
            epsilon = ELLIPTIC_LIFTED_AMPLITUDE_ABS
        );
    }
    for m in [1.5, 4.0] {
        assert!(jacobi_am(f64::INFINITY, m).is_nan());
        assert!(jacobi_am(1e300, m).is_nan());
    }
}
