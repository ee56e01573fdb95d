//! The common engine of sn, cn, dn, am and K: Jacobi's theta-function quotients in the
//! nome q, with the argument reduced by the quarter period in double-double.
//!
//! # Method
//!
//! For a parameter 0 <= m <= 1 let x = m if m <= 1/2 ("real" case) and x = m1 = 1 - m
//! otherwise ("imaginary" case), so that x <= 1/2 and the nome q = q(x) <= e^-π ≈ 0.0432.
//! q is read from the generated table `QHAT` = 16 q(x)/x (`gen_tables.py`), and refined
//! when the argument must be reduced by one Newton step on the exact relation
//! 16 q / x = (θ3(0,q) / Σ q^{n(n+1)})^4 (DLMF 20.9.1, k = θ2²/θ3²), in double-double.
//! Everything else follows from q:
//!
//! * π/(2K(x)) = 1/θ3(0,q)² (DLMF 20.9.2), so the working variable v = π u /(2 K(x)) needs
//!   no separate K.
//! * Real case (DLMF 22.2.4-6): sn = (θ3/θ2) θ1(v)/θ4(v), cn = (θ4/θ2) θ2(v)/θ4(v),
//!   dn = (θ4/θ3) θ3(v)/θ4(v), with θ1(v) = 2q^{1/4} sin v (1 - q²U₂ + q⁶U₄ - q¹²U₆)
//!   (Chebyshev U in cos 2v) and so on; four terms of each series reach 2^-60 for q <= 0.0432.
//! * Imaginary case: Jacobi's imaginary transformation (DLMF 22.6.12) sn(u|m) =
//!   -i sn(iu|m1)/cn(iu|m1) turns the same series into hyperbolic ones in y = π u/(2K(m1)),
//!   rewritten in E = e^{-2y} and p = q e^{2y} <= q^{1/2} so that no term overflows even at
//!   m1 = 1e-300 (where y reaches 173 at u = K/2). e^{-y} (and e^{-y} - 1 for y < 1/2) comes
//!   from the double-double `dd::exp_neg`, not libm: an exp correct to 2^-53 is amplified by
//!   coth y in sinh y = (1/h - h)/2 and by 2/sinh 2y in tanh y (cn 2.03 ulp at m1 = 0.0121,
//!   u = -155.4, y = 0.54, with libm).
//! * Quarter period: v is reduced modulo P = π/2 (real case) or P = ln(1/q)/2 = π K(m)/(2K(m1))
//!   (imaginary case) to |d| <= P/2 in double-double, and the octant selects either
//!   (sn, cn, dn) or the quarter-shifted (cd, k' sd, k' nd) at |d| (DLMF 22.4.3), so no result
//!   is formed by a cancelling subtraction, near the zeros of sn and cn included.
//! * Each result is assembled as lead · (1 + γ)(1 + δ): lead (sin, cos, tanh, sech, ... of the
//!   reduced argument) in double-double, γ the parameter constant (a ratio of θ3(0), θ4(0),
//!   Σ q^{n(n+1)}) and δ the ratio of the series corrections, one final rounding. γ and δ are
//!   not small near x = 1/2 (γ up to 0.19, δ up to 0.35: θ3(iy) - 1 ≈ p reaches q^{1/2}), so
//!   both carry double-double (leading terms 2q cos 2r and p + qE formed exactly, the higher
//!   ones in double), and lead · (1 + γ + δ + γδ) is formed with an exact product; in double
//!   their roundings alone cost up to 1.6 ulp (sn 2.08 ulp at m1 = 0.4949, u = -136.4).
//!
//! Three paths, by how much of the above an argument needs:
//!
//! 1. `fast_sn_cn_dn` / `fast_am` (fresh parameter, |u| <= K/2): no reduction; q, γ and
//!    π/(2K) from the coarse table `QHAT` (fit 2^-64, evaluated to 2^-56).
//! 2. `Core::cheap` (fresh parameter, reduction needed): q from the finer table `QHAT_FINE`
//!    (2^-76), so π/(2K) carries 2^-72, and P in the imaginary case from the fast tier's
//!    table of ln(1/q) + ln x and its division-free ln x (`jacobi_fast.rs`,
//!    `imag_period_table`, 2^-77; from q itself for x below `TINY_X`); accepted when the
//!    reduced |d| >= v 2^-16, i.e. when the error of d (below v 2^-72) is under 2^-56 of d.
//! 3. `Core::new` (fixed-parameter form, and path 2's fallback near the zeros): q refined by
//!    one Newton step on 16q/x = (θ3/Σ q^{n(n+1)})^4 (DLMF 20.9.1, k = θ2²/θ3²) to
//!    double-double; π/(2K) and P to about 2^-103.
//!
//! This is the nome/theta route of Fukushima's papers for the constants (T. Fukushima,
//! "Fast computation of Jacobian elliptic functions and incomplete elliptic integrals for
//! constant values of elliptic parameter and elliptic characteristic", Celest. Mech. Dyn.
//! Astron. 105 (2009) 245-260), with his piecewise-polynomial evaluation of the parameter
//! functions; the argument side uses the theta series instead of his conditional
//! duplication, because duplication adds a rounding per doubling and cannot meet 2 ulp.
//!
//! Accuracy (measured on the reference set, `budget.rs`, `ELLIPTIC.md`): sn 0.56, cn 0.63,
//! dn 0.55, am 1.06 ulp at most; against the double-double path of `hp.rs` on 1.2 million
//! random points (|u| <= 200, m1 uniform in (0, 1] or log-uniform down to 1e-12, fresh and
//! fixed-parameter forms) sn 0.70, cn 0.73, dn 0.58; against mpmath on 14000 points with
//! |u| up to 1e4 and m1 down to 1e-300, sn 0.58, cn 0.68, dn 0.57, am 1.25. Largest
//! argument for the bound: the reduced argument carries an absolute error of about
//! |v| 2^-104 (path 3), so near a zero (|sn| or |cn| just above 1e-8, where the relative
//! measure starts) the bound needs |v| <~ 2^26. The reference set checks it there up to
//! n = 1e7 quarter-period pairs (u ≈ 3.7e7 at m = 1/2, 3e8 at m1 = 1e-12); at u = 3.7e8,
//! m = 1/2, sn ≈ 1.5e-8 has 3.5 ulp. Away from the zeros the bound holds much further
//! (u = 1e10 is in the reference set). The quotient v/P is corrected once (above about 2^51
//! its rounding is off by a period or more); from 2^52 quarter periods on the parity that
//! picks the octant is no longer exact in a double, and sn, cn, dn are NaN (am is
//! (π/2) v/P, right to rounding).

use super::dd::{DD, exp_neg, fast_two_sum, mad, two_prod, two_sum};
use super::fast_arith::Dekker;
use super::jacobi_fast::imag_period_table;
use super::kernels::{cos_dd, sin_dd};
use super::poly;
use super::tables::{QHAT, QHAT_FINE};

/// Which series the parameter uses (see the module comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// x = m <= 1/2: trigonometric theta series.
    Real,
    /// x = m1 < 1/2: hyperbolic series through the imaginary transformation.
    Imag,
}

/// Indices into `Core::gamma`.
const SN: usize = 0;
const CN: usize = 1;
const DN: usize = 2;
const CD: usize = 3;
const KSD: usize = 4;
const KND: usize = 5;
const SC: usize = 6;
const KSC: usize = 7;

/// Everything that depends on the parameter only, for arguments that need reduction.
#[derive(Clone, Debug)]
pub(crate) struct Core {
    pub kind: Kind,
    /// Table variable: m (real case) or m1 (imaginary case).
    pub x: f64,
    /// The nome q(x), refined to double-double.
    pub q: DD,
    /// π/(2K(x)) = 1/θ3(0)².
    pub omega: DD,
    /// Quarter period in the working variable: π/2 or ln(1/q)/2 (+inf for q = 0).
    pub period: DD,
    /// 1/period (0 for an infinite period).
    inv_period: f64,
    /// θ3(0).
    pub t3: DD,
    /// k' = sqrt(m1) (imaginary case; 1 otherwise).
    k1: DD,
    /// Result constants as c = 1 + γ (each a ratio of θ3(0), θ4(0), Σ q^{n(n+1)}; the factor
    /// k' of KSD, KND, KSC in the imaginary case is applied to the lead), indexed SN, CN, ...;
    /// γ in double-double (it reaches 0.19 near x = 1/2, where its rounding in double alone
    /// would cost a tenth of an ulp).
    gamma: [DD; 8],
}

/// Theta constants at zero from q: (θ3(0), θ4(0), Σ_{n>=0} q^{n(n+1)}), in double-double.
/// Terms to q^25 (θ3, θ4) and q^30 (Σ q^{n(n+1)}); at q = e^-π, q^36 < 2^-160. Powers up to
/// q^9 are carried in double-double, the higher ones (below 2^-54 relative) in double.
fn theta_zero(q: DD) -> (DD, DD, DD) {
    let q2 = q.sqr();
    let q4 = q2.sqr();
    let q6 = q4.mul(q2);
    let q9 = q6.mul(q2).mul(q);
    let qd = q.hi;
    let q12 = q6.hi * q6.hi;
    let q16 = q12 * q4.hi;
    let q20 = q16 * q4.hi;
    let q25 = q16 * q9.hi;
    let q30 = q20 * q9.hi * qd;
    // sums of terms of decreasing size, each of one sign: Dekker's add suffices
    let small = q9.add_f64(q16 + q25);
    let a = q.add_same_sign(q4.add_same_sign(small)).scale(2.0);
    let b = q
        .add_same_sign(q9.add_f64(q25))
        .neg()
        .add(q4.add_f64(q16))
        .scale(2.0);
    let t3 = DD::new_fast(1.0, a.hi).add_f64(a.lo);
    let t4 = DD::new_fast(1.0, b.hi).add_f64(b.lo);
    let sq = q2.add_same_sign(q6.add_f64(q12 + q20 + q30));
    let s2 = DD::new_fast(1.0, sq.hi).add_f64(sq.lo);
    (t3, t4, s2)
}

/// Nearest integer to x (ties away from zero not guaranteed; any near integer will do for
/// the reduction), without a libm call.
#[inline(always)]
pub(crate) fn nearest_integer(x: f64) -> f64 {
    const SHIFTER: f64 = 6755399441055744.0; // 1.5 * 2^52
    if x.abs() < 4.0e15 {
        (x + SHIFTER) - SHIFTER
    } else {
        x.round()
    }
}

/// 16 q(x)/x from the table, optionally refined by one Newton step to double-double.
pub(crate) fn qhat(x: f64, refine: bool) -> DD {
    let qh = poly::eval(&QHAT, x);
    if refine { refine_qhat(x, qh).0 } else { qh }
}

/// One Newton step on F(Q) = Q - (θ3/S2)^4, q = x Q/16 (F' = 1 - G' with G' in double):
/// from the table's 2^-56 to about 2^-104. Also returns θ3, θ4, S2 at the refined q
/// (updated to first order in the Newton correction, whose square is below 2^-110).
fn refine_qhat(x: f64, qh: DD) -> (DD, (DD, DD, DD)) {
    let q = qh.mul_f64(x * 0.0625);
    let (t3, t4, s2) = theta_zero(q);
    if x <= 0.0 {
        return (qh, (t3, t4, s2));
    }
    let r = t3.div(s2);
    let g = r.sqr().sqr();
    // derivatives in q to the terms that matter at 2^-60 relative (q^8 is 1e-11 at
    // q = e^-π: without it the step converges only linearly)
    let qd = q.hi;
    let q3 = qd * qd * qd;
    let q8 = (q3 * q3) * (qd * qd);
    let q11 = q8 * q3;
    let dt3 = 2.0 + 8.0 * q3 + 18.0 * q8 + 32.0 * q8 * q3 * q3 * qd;
    let dt4 = -2.0 + 8.0 * q3 - 18.0 * q8 + 32.0 * q8 * q3 * q3 * qd;
    let ds2 = 2.0 * qd + 6.0 * q3 * qd * qd + 12.0 * q11;
    let dg = x * 0.0625 * 4.0 * g.hi * (dt3 / t3.hi - ds2 / s2.hi);
    let f = qh.sub(g);
    let dqh = -f.hi / (1.0 - dg);
    let dq = dqh * x * 0.0625;
    (
        qh.add_f64(dqh),
        (
            t3.add_f64(dt3 * dq),
            t4.add_f64(dt4 * dq),
            s2.add_f64(ds2 * dq),
        ),
    )
}

/// The quarter period ln(1/q)/2 of the imaginary case (+inf at x = 0), q = x Q/16, in
/// double-double; x is scaled by 2^600 where q would be subnormal.
fn imag_period(x: f64, qh: DD) -> DD {
    if x == 0.0 {
        return DD::from_f64(f64::INFINITY);
    }
    let (scale, shift) = if x < 1e-290 {
        (2f64.powi(600), 600.0)
    } else {
        (1.0, 0.0)
    };
    let qs = qh.mul_f64(x * scale * 0.0625);
    let lq = DD::ln_f64(qs.hi).add_f64(qs.lo / qs.hi);
    lq.sub(DD::LN_2.mul_f64(shift)).scale(-0.5)
}

/// As [`imag_period`] to about 2^-76 relative (for [`Core::cheap`]).
pub(crate) fn imag_period_fine(x: f64, qh: DD) -> DD {
    if x == 0.0 {
        return DD::from_f64(f64::INFINITY);
    }
    let (scale, shift) = if x < 1e-290 {
        (2f64.powi(600), 600.0)
    } else {
        (1.0, 0.0)
    };
    let qs = qh.mul_f64(x * scale * 0.0625);
    let lq = DD::ln_f64_fine(qs.hi).add_f64(qs.lo / qs.hi);
    lq.sub(DD::LN_2.mul_f64(shift)).scale(-0.5)
}

/// The result constants as 1 + γ from θ3(0) - 1, θ4(0) - 1, Σ q^{n(n+1)} - 1, and k'.
fn gammas(kind: Kind, x: f64, tau3: DD, tau4: DD, sig: DD) -> ([DD; 8], DD) {
    // once per parameter: the full double-double operations
    let ratio = |a: DD, b: DD| {
        let den = b.add_f64(1.0);
        a.sub(b).div_lite(den, 1.0 / den.hi)
    };
    match kind {
        Kind::Real => {
            let sn = ratio(tau3, sig);
            let cn = ratio(tau4, sig);
            let dn = ratio(tau4, tau3);
            ([sn, cn, dn, sn, cn, dn, ratio(tau3, tau4), dn], DD::ONE)
        }
        Kind::Imag => {
            let sn = ratio(tau3, tau4);
            let cn = ratio(sig, tau4);
            let dn = ratio(sig, tau3);
            let sc = ratio(tau3, sig);
            let ksd = sc.add(sn).add(sc.mul(sn));
            ([sn, cn, dn, sn, ksd, sc, sc, sc], DD::from_f64(x).sqrt())
        }
    }
}

impl Core {
    /// The parameter-only data for table variable `x` in [0, 1/2] (`x` is m1 for `Imag`),
    /// nome and quarter period refined to double-double (path 3 of the module comment).
    pub fn new(kind: Kind, x: f64) -> Core {
        Core::with_qhat(kind, x, qhat(x, false))
    }

    /// A core for moderate reductions, without the Newton refinement: the nome from the
    /// finer table (`QHAT_FINE`, 2^-76), so π/(2K) and the quarter period carry about 2^-72;
    /// enough when the reduced argument is not within v 2^-16 of a zero (checked by the
    /// caller, see `reduced_is_safe`).
    #[inline(always)]
    pub fn cheap(kind: Kind, x: f64) -> Core {
        let qh = poly::eval_fine(&QHAT_FINE, x);
        let q = qh.mul_f64(x * 0.0625);
        let qd = q.hi;
        // θ3(0) = 1 + 2q + 2q^4 + 2q^9 + 2q^16 (+ 2q^25 < 2^-110): q and q^4 (up to 3.5e-6)
        // in double-double, q^9 (below 5e-13) and q^16 in double
        let q4dd = q.sqr().sqr();
        let q4 = q4dd.hi;
        let q9 = q4 * q4 * qd;
        let a = q.add_same_sign(q4dd.add_f64(q9 + q4 * q4 * q4 * q4));
        let t3 = DD::new_fast(1.0, 2.0 * a.hi).add_f64(2.0 * a.lo);
        let tau3 = DD::new_fast(t3.hi - 1.0, t3.lo);
        let tau4 = q.add_f64(q9 - q4).scale(-2.0);
        let sig = q.sqr().add_f64(q4 * qd * qd + q4 * q4 * q4);
        let omega = t3.sqr().recip();
        let period = match kind {
            Kind::Real => DD::FRAC_PI_2,
            // the table-driven period of the fast tier (no double-double division or
            // product in the logarithm) where x is normal enough, else from q itself
            Kind::Imag if x >= TINY_X => imag_period_table::<Dekker>(x),
            Kind::Imag => imag_period_fine(x, qh),
        };
        let (gamma, k1) = gammas(kind, x, tau3, tau4, sig);
        Core {
            kind,
            x,
            q,
            omega,
            period,
            inv_period: 1.0 / period.hi,
            t3,
            k1,
            gamma,
        }
    }

    /// Whether the reduction of `v` to `d` by a [`Core::cheap`] keeps the result within
    /// budget: the error of d is below v 2^-72, so |d| >= v 2^-16 bounds the relative error
    /// of the result by 2^-56 (a sixteenth of an ulp).
    #[inline(always)]
    pub fn reduced_is_safe(v: DD, d: DD) -> bool {
        d.hi.abs() >= v.hi * (1.0 / 65536.0) && v.hi < 1e12
    }

    /// As [`Core::new`] with the table value 16q/x already read: Newton-refined nome,
    /// θ constants, π/(2K) and the quarter period in double-double (about 2^-103).
    #[inline(always)]
    pub fn with_qhat(kind: Kind, x: f64, qh: DD) -> Core {
        let (qh, (t3, t4, s2)) = refine_qhat(x, qh);
        let q = qh.mul_f64(x * 0.0625);
        let omega = t3.sqr().recip();
        let period = match kind {
            Kind::Real => DD::FRAC_PI_2,
            Kind::Imag => imag_period(x, qh),
        };
        // θ - 1 exactly (θ in [0.9, 1.1], Sterbenz)
        let tau3 = DD::new_fast(t3.hi - 1.0, t3.lo);
        let tau4 = DD::new_fast(t4.hi - 1.0, t4.lo);
        let sig = DD::new_fast(s2.hi - 1.0, s2.lo);
        let (gamma, k1) = gammas(kind, x, tau3, tau4, sig);
        Core {
            kind,
            x,
            q,
            omega,
            period,
            inv_period: 1.0 / period.hi,
            t3,
            k1,
            gamma,
        }
    }

    /// The parameter m as this core reads it: x itself, or 1 - x exactly (double-double).
    pub fn parameter_dd(&self) -> DD {
        match self.kind {
            Kind::Real => DD::from_f64(self.x),
            Kind::Imag => DD::ONE.sub(DD::from_f64(self.x)),
        }
    }

    /// K(x) in the real case, K(m) = K(1 - x) in the imaginary case, in double-double
    /// (about 2^-102).
    pub fn quarter_period_dd(&self) -> DD {
        match self.kind {
            Kind::Real => self.t3.sqr().mul(DD::FRAC_PI_2),
            Kind::Imag => {
                if self.x == 0.0 {
                    return DD::from_f64(f64::INFINITY);
                }
                // K(m) = K(m1) ln(1/q)/π = θ3² ln(1/q)/2 = θ3² P
                self.t3.sqr().mul(self.period)
            }
        }
    }

    /// Working variable v = u ω for u >= 0, and whether it needs reduction.
    #[inline(always)]
    pub fn needs_reduction(&self, v: DD) -> bool {
        v.hi > 0.5 * self.period.hi
    }

    /// (sn, cn, dn) at u >= 0 (double-double u).
    #[inline(always)]
    pub fn sn_cn_dn(&self, u: DD) -> (f64, f64, f64) {
        let v = u.mul(self.omega);
        if !self.needs_reduction(v) {
            return self.direct(v);
        }
        match self.reduce(v) {
            Some((j, r)) => self.at_octant(j, r),
            None => (f64::NAN, f64::NAN, f64::NAN),
        }
    }

    /// (sn, cn, dn) from the octant j and reduced r of [`Core::reduce`].
    #[inline(always)]
    pub fn at_octant(&self, j: u32, r: DD) -> (f64, f64, f64) {
        let (a, b, c) = if matches!(j, 1 | 2 | 5 | 6) {
            self.shifted(r)
        } else {
            self.direct(r)
        };
        match j {
            0 => (a, b, c),
            1 => (a, b, c),
            2 => (a, -b, c),
            3 => (a, -b, c),
            4 => (-a, -b, c),
            5 => (-a, -b, c),
            6 => (-a, b, c),
            _ => (-a, b, c),
        }
    }

    /// (sn, cn, dn) at u >= 0 if the reduction is safe for a [`Core::cheap`].
    #[inline(always)]
    pub fn sn_cn_dn_if_safe(&self, u: DD) -> Option<(f64, f64, f64)> {
        let v = u.mul(self.omega);
        if !self.needs_reduction(v) {
            return Some(self.direct(v));
        }
        let (j, r) = self.reduce(v)?;
        if !Core::reduced_is_safe(v, r) {
            return None;
        }
        Some(self.at_octant(j, r))
    }

    /// am(u) for u >= 0: the smooth lift (am(u + 2K) = am(u) + π).
    #[inline(always)]
    pub fn am(&self, u: DD) -> f64 {
        self.am_checked(u, false).unwrap_or(f64::NAN)
    }

    /// am(u), or `None` if `cheap` and the reduction is not safe for a [`Core::cheap`].
    #[inline(always)]
    pub fn am_checked(&self, u: DD, cheap: bool) -> Option<f64> {
        let v = u.mul(self.omega);
        if !self.needs_reduction(v) {
            return Some(self.am_part(v, false));
        }
        let Some((m, d)) = self.quotient(v) else {
            // beyond 2^52 quarter periods: am = M π/2 + O(π/2) = (π/2) v/P to 2^-53
            return Some(DD::FRAC_PI_2.mul(v).div(self.period).to_f64());
        };
        if cheap && !Core::reduced_is_safe(v, d.abs()) {
            return None;
        }
        let odd = (m as i64) & 1 == 1;
        let part = self.am_part(if d.hi < 0.0 { d.neg() } else { d }, odd);
        let part = if d.hi < 0.0 { -part } else { part };
        Some(DD::FRAC_PI_2.mul_f64(m).add_f64(part).to_f64())
    }

    /// (M, d) with v = M P + d, |d| <= P/2 (1 + 2^-50): M from v/P, then one correction
    /// (for v/P above about 2^51 the rounded quotient is off by one or more); `None` from
    /// 2^52 quarter periods on, where M is no longer an exact double and the parity that
    /// picks the octant is lost.
    #[inline(always)]
    fn quotient(&self, v: DD) -> Option<(f64, DD)> {
        let mut m = nearest_integer(v.hi * self.inv_period);
        if m >= 4503599627370496.0 {
            return None;
        }
        let mut d = v.sub(self.period.mul_f64(m));
        let c = nearest_integer(d.hi * self.inv_period);
        if c != 0.0 {
            m += c;
            d = d.sub(self.period.mul_f64(c));
        }
        Some((m, d))
    }

    /// Octant j (0..8) and reduced |d| <= P/2 with v = M P + d (`None`: see `quotient`).
    #[inline(always)]
    pub fn reduce(&self, v: DD) -> Option<(u32, DD)> {
        let (m, d) = self.quotient(v)?;
        let mm = ((m as i64).rem_euclid(4)) as u32;
        Some(if d.hi >= 0.0 {
            ((2 * mm) % 8, d)
        } else {
            ((2 * mm + 7) % 8, d.neg())
        })
    }

    /// (sn, cn, dn) at reduced r in [0, P/2].
    #[inline(always)]
    fn direct(&self, r: DD) -> (f64, f64, f64) {
        let g = [self.gamma[SN], self.gamma[CN], self.gamma[DN]];
        match self.kind {
            Kind::Real => real_sn_cn_dn(&real_sums(r, self.q), g),
            Kind::Imag => imag_sn_cn_dn(&imag_sums(r, self.q), g),
        }
    }

    /// (cd, k' sd, k' nd) at reduced r in [0, P/2].
    #[inline(always)]
    fn shifted(&self, r: DD) -> (f64, f64, f64) {
        let g = &self.gamma;
        match self.kind {
            Kind::Real => {
                let s = real_sums(r, self.q);
                let (d3, i3) = one_plus_recip(s.e3);
                (
                    fin(s.cos, g[CD], rel_by_f64(s.e2, s.e3, d3, i3)),
                    fin(s.sin, g[KSD], rel_by_f64(s.e1, s.e3, d3, i3)),
                    fin1(g[KND], rel_by(s.e4, s.e3, d3, i3)),
                )
            }
            Kind::Imag => {
                let h = imag_sums(r, self.q);
                // k' sinh y, k' cosh y: (1 ∓ E) k'/(2h)
                let two_h = h.h.scale(2.0);
                let inv = 1.0 / two_h.hi;
                let ksinh = self.k1.mul(h.one_minus_e).div_lite(two_h, inv);
                let kcosh = self.k1.mul(h.one_plus_e).div_lite(two_h, inv);
                let (d3, i3) = one_plus_recip(h.e3);
                (
                    fin1(g[CD], rel_by(h.e4, h.e3, d3, i3)),
                    fin(ksinh, g[KSD], rel_by_f64(h.n1, h.e3, d3, i3)),
                    fin(kcosh, g[KND], rel_by_f64(h.d1, h.e3, d3, i3)),
                )
            }
        }
    }

    /// atan(sc(r)) (or atan(k' sc(r)) when `shifted`), r in [0, P/2].
    #[inline(always)]
    fn am_part(&self, r: DD, shifted: bool) -> f64 {
        let g = if shifted {
            self.gamma[KSC]
        } else {
            self.gamma[SC]
        };
        let sc = match self.kind {
            Kind::Real => {
                let s = real_sums(r, self.q);
                let tan = s.sin.div_lite(s.cos, 1.0 / s.cos.hi);
                fin(tan, g, DD::from_f64((s.e1 - s.e2) / (1.0 + s.e2)))
            }
            Kind::Imag => {
                let h = imag_sums(r, self.q);
                if h.h.hi == 0.0 {
                    return std::f64::consts::FRAC_PI_2;
                }
                let two_h = h.h.scale(2.0);
                let num = if shifted {
                    self.k1.mul(h.one_minus_e)
                } else {
                    h.one_minus_e
                };
                let sinh = num.div_lite(two_h, 1.0 / two_h.hi);
                fin(sinh, g, rel(DD::from_f64(h.n1), h.e4))
            }
        };
        sc.atan()
    }
}

/// Trigonometric sums at r in [0, π/4]: sin r, cos r (double-double) and the corrections
/// e1..e4 with θ1 ∝ sin r (1 + e1), θ2 ∝ cos r (1 + e2), θ3 = 1 + e3, θ4 = 1 + e4. e3 and e4
/// (up to 2q = 0.086) are led by 2q cos 2r in double-double; e1, e2 (below 0.006) in double.
struct RealSums {
    sin: DD,
    cos: DD,
    e1: f64,
    e2: f64,
    e3: DD,
    e4: DD,
}

#[inline(always)]
fn real_sums(r: DD, q: DD) -> RealSums {
    let sin = sin_dd(r);
    let cos = cos_dd(r);
    // cos 2r = 1 - 2 sin² r, in double-double for the leading terms ±2q cos 2r
    let (s2, s2e) = two_prod(sin.hi, sin.hi);
    let (wh, we) = two_sum(1.0, -2.0 * s2);
    let wd = DD::new_fast(wh, we - 2.0 * s2e - 4.0 * sin.hi * sin.lo);
    let w = wd.hi;
    let w2 = 2.0 * w;
    // sin((2n+1)r)/sin r and cos((2n+1)r)/cos r (Chebyshev recurrences)
    let r3 = w2 + 1.0;
    let r5 = w2 * r3 - 1.0;
    let r7 = w2 * r5 - r3;
    let c3 = w2 - 1.0;
    let c5 = w2 * c3 - 1.0;
    let c7 = w2 * c5 - c3;
    // cos(2n r)
    let t2 = w2 * w - 1.0;
    let t3 = w2 * t2 - w;
    let qd = q.hi;
    let q2 = qd * qd;
    let q4 = q2 * q2;
    let q6 = q4 * q2;
    let q9 = q6 * q2 * qd;
    let q12 = q6 * q6;
    let lead = q.mul(wd).scale(2.0); // 2q cos 2r
    RealSums {
        sin,
        cos,
        e1: -q2 * r3 + q6 * r5 - q12 * r7,
        e2: q2 * c3 + q6 * c5 + q12 * c7,
        e3: lead.add_f64(2.0 * (q4 * t2 + q9 * t3)),
        e4: lead.neg().add_f64(2.0 * (q4 * t2 - q9 * t3)),
    }
}

/// Hyperbolic sums at y >= 0 (y <= P/2): h = e^{-y}, 1 ∓ E with E = e^{-2y}, and the
/// corrections: N = (1 - E)(1 + n1), D = (1 + E)(1 + d1), θ3(iy) = 1 + e3, θ4(iy) = 1 + e4
/// (N, D scaled by 2e^{-y}). e3 and e4 (up to q^{1/2} = 0.21) are led by p + qE, p = q/E,
/// in double-double; n1, d1 (below 3 q^{3/2} = 0.027) in double.
struct ImagSums {
    h: DD,
    one_minus_e: DD,
    one_plus_e: DD,
    n1: f64,
    d1: f64,
    e3: DD,
    e4: DD,
}

#[inline(always)]
fn imag_sums(y: DD, q: DD) -> ImagSums {
    // e^-y in double-double (a libm exp here, correct to only 2^-53, would be amplified by
    // coth y in sinh = (1/h - h)/2 and by 2/sinh 2y in tanh: 1.7 ulp at y = 0.54)
    let (h, a) = exp_neg(y);
    let big_e = h.sqr();
    let (one_minus_e, one_plus_e) = if y.hi < 0.5 {
        // 1 - E = -a (2 + a) without cancellation
        (a.mul(a.add_f64(2.0)).neg(), big_e.add_f64(1.0))
    } else {
        (big_e.neg().add_f64(1.0), big_e.add_f64(1.0))
    };
    let e = big_e.hi;
    let qd = q.hi;
    let pd = if qd == 0.0 {
        DD::ZERO
    } else {
        quot(q, big_e, 1.0 / e)
    };
    let p = pd.hi;
    let q2 = qd * qd;
    let q4 = q2 * q2;
    let q6 = q4 * q2;
    let q9 = q6 * q2 * qd;
    let q12 = q6 * q6;
    let q16 = q12 * q4;
    let e2 = e * e;
    let e3 = e2 * e;
    let e4 = e2 * e2;
    let (n1, d1) = imag_n1_d1(qd, q4, q9, p, e);
    // p + qE (qE <= q rounded in double: 2^-58)
    let a1 = pd.add_f64(qd * e + (q.lo * e + qd * big_e.lo));
    let a2 = q2 * p * p + q4 * e2;
    let a3 = q6 * p * p * p + q9 * e3;
    let a4 = q12 * (p * p) * (p * p) + q16 * e4;
    ImagSums {
        h,
        one_minus_e,
        one_plus_e,
        n1,
        d1,
        e3: a1.add_f64(a2 + a3 + a4),
        e4: a1.neg().add_f64(a2 - a3 + a4),
    }
}

/// The corrections n1, d1 of the hyperbolic sums (N = (1 - E)(1 + n1), D = (1 + E)(1 + d1),
/// see [`ImagSums`]) from q, q^4, q^9, p = q/E and E, in double (below 3 q^{3/2} = 0.027);
/// shared by the accurate path and the fast tier (`jacobi_fast.rs`).
#[inline(always)]
pub(crate) fn imag_n1_d1(qd: f64, q4: f64, q9: f64, p: f64, e: f64) -> (f64, f64) {
    let e2 = e * e;
    let e3 = e2 * e;
    let e4 = e2 * e2;
    let qp = qd * p;
    let q4p2 = q4 * p * p;
    let q9p3 = q9 * p * p * p;
    let g3 = 1.0 + e + e2;
    let g5 = g3 + e3 + e4;
    let g7 = g5 + e4 * (e + e2);
    let n1 = -qp * g3 + q4p2 * g5 - q9p3 * g7;
    let d1 = (qp * (1.0 + e3) + q4p2 * (1.0 + e4 * e) + q9p3 * (1.0 + e4 * e3)) / (1.0 + e);
    (n1, d1)
}

/// 1 + b for a correction |b| < 1 (unnormalised double-double: the low part may reach an
/// ulp of the high part).
#[inline(always)]
fn one_plus(b: DD) -> DD {
    let (s, e) = fast_two_sum(1.0, b.hi);
    DD {
        hi: s,
        lo: e + b.lo,
    }
}

/// 1 + b (as [`one_plus`]) and the reciprocal of its high part, for the divisions by it.
#[inline(always)]
fn one_plus_recip(b: DD) -> (DD, f64) {
    let d = one_plus(b);
    (d, 1.0 / d.hi)
}

/// a - b, unnormalised.
#[inline(always)]
fn diff(a: DD, b: DD) -> DD {
    let (s, e) = two_sum(a.hi, -b.hi);
    DD {
        hi: s,
        lo: e + (a.lo - b.lo),
    }
}

/// `num / den` given `inv` = 1/den.hi: the quotient of the high parts and one correction
/// from the exact remainder (relative error about 2^-100 plus the inputs' own), unnormalised.
#[inline(always)]
fn quot(num: DD, den: DD, inv: f64) -> DD {
    let q = num.hi * inv;
    let (p, pe) = two_prod(q, den.hi);
    let r = ((num.hi - p) - pe) + (num.lo - q * den.lo);
    DD { hi: q, lo: r * inv }
}

/// (a - b)/(1 + b) = (1 + a)/(1 + b) - 1 for corrections a, b (|b| < 1/2), double-double.
#[inline(always)]
fn rel(a: DD, b: DD) -> DD {
    let den = one_plus(b);
    quot(diff(a, b), den, 1.0 / den.hi)
}

/// (a - b)/den given `inv` = 1/den.hi (a correction ratio with a shared denominator 1 + b).
#[inline(always)]
fn rel_by(a: DD, b: DD, den: DD, inv: f64) -> DD {
    quot(diff(a, b), den, inv)
}

/// As [`rel_by`] for a double `a`.
#[inline(always)]
fn rel_by_f64(a: f64, b: DD, den: DD, inv: f64) -> DD {
    rel_by(DD::from_f64(a), b, den, inv)
}

/// The parameter-only quantities of the fast (unreduced) path: the nome and the theta
/// constants as 1 + small, in double-double from the coarse table (2^-56).
struct Lite {
    q: DD,
    /// θ3(0) - 1, θ4(0) - 1, Σ q^{n(n+1)} - 1.
    tau3: DD,
    tau4: DD,
    sig: DD,
}

#[inline(always)]
fn lite(x: f64) -> Lite {
    let q = poly::eval(&QHAT, x).mul_f64(x * 0.0625);
    let qd = q.hi;
    let q2 = qd * qd;
    let q4 = q2 * q2;
    let q9 = q4 * q4 * qd;
    Lite {
        q,
        tau3: q.add_f64(q4 + q9).scale(2.0),
        tau4: q.add_f64(q9 - q4).scale(-2.0),
        sig: DD::from_f64(q2 + q4 * q2 + q4 * q4 * q4),
    }
}

impl Lite {
    /// v = u π/(2K) = u/θ3(0)² as a double-double (relative error about 2^-100 of the
    /// table's q: the factor (1 + τ)^-2 - 1 reaches -0.16, so it is formed in double-double).
    #[inline(always)]
    fn working_variable(&self, u: f64) -> DD {
        let t = self.tau3;
        let w = t.scale(2.0).add_f64(t.hi * t.hi); // (1 + τ)² - 1
        let den = one_plus(w);
        let eps = quot(w, den, 1.0 / den.hi); // 1 - (1 + τ)^-2
        let (p, pe) = two_prod(u, eps.hi);
        let (h, l) = fast_two_sum(u, -p);
        DD::new_fast(h, l - pe - u * eps.lo)
    }
}

/// (1 + γ)(1 + δ) rounded once (as [`fin`] with lead 1).
#[inline(always)]
fn fin1(gamma: DD, delta: DD) -> f64 {
    let (s, e) = two_sum(gamma.hi, delta.hi);
    let (eh, e2) = two_sum(s, gamma.hi * delta.hi);
    let el = e + e2 + gamma.lo + delta.lo;
    let (r, re) = fast_two_sum(1.0, eh);
    r + (re + el)
}

/// lead · (1 + γ)(1 + δ) rounded once (γ, δ up to about 0.35 in magnitude: η = γ + δ + γδ
/// is carried in double-double, and lead · η is formed exactly).
#[inline(always)]
fn fin(lead: DD, gamma: DD, delta: DD) -> f64 {
    let (s, e) = two_sum(gamma.hi, delta.hi);
    let (eh, e2) = two_sum(s, gamma.hi * delta.hi);
    let el = e + e2 + gamma.lo + delta.lo;
    let (p, pe) = two_prod(lead.hi, eh);
    let (r, re) = fast_two_sum(lead.hi, p);
    r + (re + (pe + mad(lead.hi, el, lead.lo)))
}

/// (sn, cn, dn) from the trigonometric sums at the reduced argument and the constants
/// g = (γ_sn, γ_cn, γ_dn) (real case, DLMF 22.2.4-6).
#[inline(always)]
fn real_sn_cn_dn(s: &RealSums, g: [DD; 3]) -> (f64, f64, f64) {
    let (d4, i4) = one_plus_recip(s.e4);
    (
        fin(s.sin, g[0], rel_by_f64(s.e1, s.e4, d4, i4)),
        fin(s.cos, g[1], rel_by_f64(s.e2, s.e4, d4, i4)),
        fin1(g[2], rel_by(s.e3, s.e4, d4, i4)),
    )
}

/// (sn, cn, dn) from the hyperbolic sums at the reduced argument and the constants
/// g = (γ_sn, γ_cn, γ_dn) (imaginary case, DLMF 22.6.12).
#[inline(always)]
fn imag_sn_cn_dn(h: &ImagSums, g: [DD; 3]) -> (f64, f64, f64) {
    let inv = 1.0 / h.one_plus_e.hi;
    let tanh = h.one_minus_e.div_lite(h.one_plus_e, inv);
    let sech = h.h.scale(2.0).div_lite(h.one_plus_e, inv);
    let (dd1, id) = one_plus_recip(DD::from_f64(h.d1));
    (
        fin(tanh, g[0], DD::from_f64((h.n1 - h.d1) * id)),
        fin(sech, g[1], rel_by(h.e4, DD::from_f64(h.d1), dd1, id)),
        fin(sech, g[2], rel_by(h.e3, DD::from_f64(h.d1), dd1, id)),
    )
}

/// Below this table variable the nome q = x Q/16 is subnormal or zero (at x <= 4e-323 it
/// rounds to 0), so the unreduced paths cannot test u <= K/2 by p = q e^{2y} <= q^{1/2}:
/// they decline and the reducing paths (whose period is formed from x scaled by 2^600) take
/// the argument. (Before, m1 = 5e-324, u = 400 > K = 373.6 was taken as m = 1: cn = +3.8e-174
/// where cn < 0.)
pub(crate) const TINY_X: f64 = 1e-290;

/// (sn, cn, dn)(u) for 0 <= u within the first half quarter-period, from a fresh parameter
/// (table variable x), with the constants from the coarse table; `None` if u needs
/// reduction.
#[inline(always)]
pub(crate) fn fast_sn_cn_dn(kind: Kind, x: f64, u: f64) -> Option<(f64, f64, f64)> {
    let l = lite(x);
    let v = l.working_variable(u);
    match kind {
        Kind::Real => {
            if v.hi > 0.25 * std::f64::consts::PI {
                return None;
            }
            let s = real_sums(v, l.q);
            let (ds, is) = one_plus_recip(l.sig);
            let g_sn = rel_by(l.tau3, l.sig, ds, is); // θ3/S2 - 1
            let g_cn = rel_by(l.tau4, l.sig, ds, is); // θ4/S2 - 1
            let g_dn = rel(l.tau4, l.tau3); // θ4/θ3 - 1
            Some(real_sn_cn_dn(&s, [g_sn, g_cn, g_dn]))
        }
        Kind::Imag => {
            if x < TINY_X {
                return None; // q underflows: the test below could not see K/2
            }
            let h = imag_sums(v, l.q);
            let e = h.h.hi * h.h.hi;
            if e * e < l.q.hi {
                return None; // beyond K/2: p = q e^{2y} > q^{1/2}
            }
            let (d4, i4) = one_plus_recip(l.tau4);
            let g_sn = rel_by(l.tau3, l.tau4, d4, i4); // θ3/θ4 - 1
            let g_cn = rel_by(l.sig, l.tau4, d4, i4); // S2/θ4 - 1
            let g_dn = rel(l.sig, l.tau3); // S2/θ3 - 1
            Some(imag_sn_cn_dn(&h, [g_sn, g_cn, g_dn]))
        }
    }
}

/// am(u) for 0 <= u within the first half quarter-period from a fresh parameter; `None`
/// if u needs reduction.
#[inline(always)]
pub(crate) fn fast_am(kind: Kind, x: f64, u: f64) -> Option<f64> {
    let l = lite(x);
    let v = l.working_variable(u);
    let sc = match kind {
        Kind::Real => {
            if v.hi > 0.25 * std::f64::consts::PI {
                return None;
            }
            let s = real_sums(v, l.q);
            let tan = s.sin.div_lite(s.cos, 1.0 / s.cos.hi);
            let g = rel(l.tau3, l.tau4); // θ3/θ4 - 1
            fin(tan, g, DD::from_f64((s.e1 - s.e2) / (1.0 + s.e2)))
        }
        Kind::Imag => {
            if x < TINY_X {
                return None;
            }
            let h = imag_sums(v, l.q);
            let e = h.h.hi * h.h.hi;
            if e * e < l.q.hi {
                return None;
            }
            if h.h.hi == 0.0 {
                return Some(std::f64::consts::FRAC_PI_2);
            }
            let two_h = h.h.scale(2.0);
            let sinh = h.one_minus_e.div_lite(two_h, 1.0 / two_h.hi);
            let g = rel(l.tau3, l.sig); // θ3/S2 - 1
            fin(sinh, g, rel(DD::from_f64(h.n1), h.e4))
        }
    };
    Some(sc.atan())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reduction without refinement relies on π/(2K) and the quarter period to 2^-72.
    #[test]
    fn cheap_core_carries_72_bits_of_omega_and_period() {
        for kind in [Kind::Real, Kind::Imag] {
            for i in 0..=200 {
                let x = if i == 0 {
                    0.0
                } else {
                    0.5 * (i as f64 / 200.0).powi(3)
                };
                let x = if kind == Kind::Imag && i % 7 == 3 {
                    10f64.powi(-i)
                } else {
                    x
                };
                let (c, f) = (Core::cheap(kind, x), Core::new(kind, x));
                let dw = c.omega.sub(f.omega).to_f64().abs() / f.omega.hi;
                assert!(dw < 2f64.powi(-72), "omega x={x}: {dw:e}");
                if f.period.hi.is_finite() {
                    let dp = c.period.sub(f.period).to_f64().abs() / f.period.hi;
                    assert!(dp < 2f64.powi(-72), "period x={x}: {dp:e}");
                }
            }
        }
    }

    /// The Newton refinement lands on the fixed point of 16q/x = (θ3/S2)^4 to double-double.
    #[test]
    fn refined_nome_satisfies_its_defining_relation() {
        for i in 1..=50 {
            let x = 0.5 * i as f64 / 50.0;
            let (qh, (t3, _, s2)) = refine_qhat(x, qhat(x, false));
            let g = t3.div(s2).sqr().sqr();
            assert!(qh.sub(g).to_f64().abs() < 2f64.powi(-100), "x={x}");
            // and the θ values returned are those of the refined q, not only consistent
            let (r3, _, r2) = theta_zero(qh.mul_f64(x * 0.0625));
            assert!(r3.sub(t3).to_f64().abs() < 2f64.powi(-104), "θ3 x={x}");
            assert!(r2.sub(s2).to_f64().abs() < 2f64.powi(-104), "S2 x={x}");
        }
    }
}
