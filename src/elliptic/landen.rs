//! Not part of the public API (hidden from the docs), for the crate's benchmarks and
//! `elliptic-report`.
//!
//! Classic baselines, kept for comparison in `elliptic-report` and the benchmarks:
//!
//! * K and E by the arithmetic-geometric mean (DLMF 19.8.1, 19.8.2; Abramowitz & Stegun
//!   17.6): a0 = 1, b0 = sqrt(m1), c0 = sqrt(m), K = π/(2 a_N), E = K (1 - Σ 2^{n-1} c_n²),
//!   with c_{n+1} = c_n²/(4 a_{n+1}) to avoid the cancellation in (a_n - b_n)/2.
//! * sn, cn, dn by the descending Landen transformation in Bulirsch's form (R. Bulirsch,
//!   Numer. Math. 7 (1965) 78-90; the method of GSL's `gsl_sf_elljac_e`): the AGM from
//!   (1, k'), one sin and cos of a_N u, then a descent by divisions only (no asin per step,
//!   unlike the angle form A&S 16.4.3 of Cephes' `ellpj`, measured at 2.4 times GSL's
//!   time); am = atan2(sn, cn) lifted to π u/(2K).
//!
//! Domain 0 <= m <= 1 given as (m, m1). No argument reduction: the error grows with |u|
//! (φ_N carries the rounding of 2^N a_N u), which is the behaviour of the libraries the issue
//! compares against. Accuracy: measured in `ELLIPTIC.md`, not promised.

use super::parameter::Parameter;

/// The AGM sequence length needed for double precision (|c_n| < 2^-53 a_n).
const MAX_STEPS: usize = 40;

/// K and E by the AGM, parameter 0 <= m <= 1.
pub fn agm_complete_k_e(p: Parameter) -> (f64, f64) {
    let (m, m1) = (p.m(), p.m1());
    if m.is_nan() || m1.is_nan() || !(0.0..=1.0).contains(&m) || m1 < 0.0 {
        return (f64::NAN, f64::NAN);
    }
    if m1 == 0.0 {
        return (f64::INFINITY, 1.0);
    }
    let mut a = 1.0;
    let mut b = m1.sqrt();
    let mut c2 = m; // c_n², n = 0
    let mut sum = 0.5 * c2; // 2^{-1} c_0²
    let mut pow = 0.5;
    for _ in 0..MAX_STEPS {
        let an = 0.5 * (a + b);
        // c_{n+1} = c_n²/(4 a_{n+1}), so c_{n+1}² = c_n⁴/(16 a_{n+1}²)
        let c_next2 = c2 * c2 / (16.0 * an * an);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        sum += pow * c_next2;
        c2 = c_next2;
        if c2 < 1e-34 * a * a {
            break;
        }
    }
    let k = std::f64::consts::FRAC_PI_2 / a;
    (k, k * (1.0 - sum))
}

/// Longest AGM sequence of the Jacobi baseline: from m1 = 2^-1074 the gap a_n - b_n falls
/// below 4 ε (a_n + b_n) within 11 steps.
const JACOBI_STEPS: usize = 16;

/// sn, cn, dn by the descending Landen transformation in Bulirsch's form, parameter
/// 0 <= m <= 1: the AGM a_{n+1} = (a_n + b_n)/2, b_{n+1} = sqrt(a_n b_n) from (1, k') until
/// |a_N - b_N| <= 4 ε (a_N + b_N); sin and cos of a_N u; then the descent
/// c_{n} = d_{n+1} c_{n+1}, d_n = (c_{n+1}²/a_{n+1} + b_n)/(c_{n+1}²/a_{n+1} + a_n) from
/// c_N = a_N cot(a_N u), d_N = 1, and sn = ±1/sqrt(1 + c_0²), cn = c_0 sn, dn = d_0 — or the
/// same from c_N = a_N tan(a_N u) for sn(K - u) where |sin| < |cos| (R. Bulirsch, Numer.
/// Math. 7 (1965) 78-90, `sncndn`; the method of GSL's `gsl_sf_elljac_e` and Numerical
/// Recipes). One sin, one cos, N square roots and about 2N divisions; no argument
/// reduction. m = 0 and m1 = 0 give sin, cos, 1 and tanh, sech, sech.
pub fn landen_sn_cn_dn(u: f64, p: Parameter) -> (f64, f64, f64) {
    let (m, m1) = (p.m(), p.m1());
    if u.is_nan() || m.is_nan() || m1.is_nan() || !(0.0..=1.0).contains(&m) || m1 < 0.0 {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    if m1 == 0.0 {
        let s = 1.0 / u.cosh();
        return (u.tanh(), s, s);
    }
    if m == 0.0 {
        return (u.sin(), u.cos(), 1.0);
    }
    let kp = m1.sqrt();
    let mut a = [0.0f64; JACOBI_STEPS];
    let mut b = [0.0f64; JACOBI_STEPS];
    a[0] = 1.0;
    b[0] = kp;
    let mut n = 0;
    while n + 1 < JACOBI_STEPS && (a[n] - b[n]).abs() > 4.0 * f64::EPSILON * (a[n] + b[n]) {
        a[n + 1] = 0.5 * (a[n] + b[n]);
        b[n + 1] = (a[n] * b[n]).sqrt();
        n += 1;
    }
    let (s, c) = (u * a[n]).sin_cos();
    let near_zero = s.abs() < c.abs();
    let mut ratio = a[n] * if near_zero { s / c } else { c / s };
    let mut d = 1.0;
    for j in (0..n).rev() {
        let r = ratio * ratio / a[j + 1];
        ratio *= d;
        d = (r + b[j]) / (r + a[j]);
    }
    let h = (1.0 + ratio * ratio).sqrt();
    if near_zero {
        // the descent gave sn, cn, dn at K - u through k' sd, cd, k' nd
        let dn = kp / d;
        let cn = (dn / h).copysign(c);
        (cn * ratio / kp, cn, dn)
    } else {
        let sn = (1.0 / h).copysign(s);
        (sn, ratio * sn, d)
    }
}

/// sn, cn, dn as [`landen_sn_cn_dn`] and am = atan2(sn, cn) lifted to the nearest branch of
/// π u/(2K) (π/(2K) = the AGM's limit), parameter 0 <= m <= 1.
pub fn landen_sn_cn_dn_am(u: f64, p: Parameter) -> (f64, f64, f64, f64) {
    let (sn, cn, dn) = landen_sn_cn_dn(u, p);
    let am = if p.m1() == 0.0 {
        u.sinh().atan()
    } else {
        let (k, _) = agm_complete_k_e(p);
        let lin = std::f64::consts::FRAC_PI_2 * u / k;
        let base = sn.atan2(cn);
        base + std::f64::consts::TAU * ((lin - base) / std::f64::consts::TAU).round()
    };
    (sn, cn, dn, am)
}
