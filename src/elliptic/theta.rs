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
//!   m1 = 1e-300 (where y reaches 173 at u = K/2).
//! * Quarter period: v is reduced modulo P = π/2 (real case) or P = ln(1/q)/2 = π K(m)/(2K(m1))
//!   (imaginary case) to |d| <= P/2 in double-double, and the octant selects either
//!   (sn, cn, dn) or the quarter-shifted (cd, k' sd, k' nd) at |d| (DLMF 22.4.3), so no result
//!   is formed by a cancelling subtraction, near the zeros of sn and cn included.
//! * Each result is assembled as c · lead · (1 + a)/(1 + b) with c and lead in double-double
//!   and the small corrections a, b in double: one final rounding.
//!
//! This is the nome/theta route of Fukushima's papers for the constants (T. Fukushima,
//! "Fast computation of Jacobian elliptic functions and incomplete elliptic integrals for
//! constant values of elliptic parameter and elliptic characteristic", Celest. Mech. Dyn.
//! Astron. 105 (2009) 245-260), with his piecewise-polynomial evaluation of the parameter
//! functions; the argument side uses the theta series instead of his conditional
//! duplication, because duplication adds a rounding per doubling and cannot meet 2 ulp.
//!
//! Accuracy (measured, see `ELLIPTIC.md`): within the budgets of `budget.rs`.
//! Largest argument for the bound: the reduced argument carries an absolute error of about
//! |u| 2^-104 / K, so the relative bound holds for |sn|, |cn| >= 1e-8 while |u| <= 2^25
//! (about 3.3e7); beyond that the error near the zeros grows in proportion to |u|.

use super::dd::{DD, frexp};
use super::kernels::{cos_dd, sin_dd};
use super::poly;
use super::tables::QHAT;

/// Which series the parameter uses (see the module comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// x = m <= 1/2: trigonometric theta series.
    Real,
    /// x = m1 < 1/2: hyperbolic series through the imaginary transformation.
    Imag,
}

/// Indices into `Core::consts`.
const SN: usize = 0;
const CN: usize = 1;
const DN: usize = 2;
const CD: usize = 3;
const KSD: usize = 4;
const KND: usize = 5;
const SC: usize = 6;
const KSC: usize = 7;

/// Everything that depends on the parameter only.
#[derive(Clone, Debug)]
pub(crate) struct Core {
    pub kind: Kind,
    /// Table variable: m (real case) or m1 (imaginary case).
    pub x: f64,
    /// The nome q(x) (double-double when refined).
    pub q: DD,
    /// π/(2K(x)) = 1/θ3(0)².
    pub omega: DD,
    /// Quarter period in the working variable: π/2 or ln(1/q)/2 (+inf for q = 0).
    pub period: DD,
    /// θ3(0).
    pub t3: DD,
    /// Result constants, indexed by SN, CN, ...
    consts: [DD; 8],
    /// Whether q was refined to double-double (needed for reduction).
    pub refined: bool,
}

/// Theta constants at zero from q: (θ3(0), θ4(0), Σ_{n>=0} q^{n(n+1)}), in double-double.
fn theta_zero(q: DD) -> (DD, DD, DD) {
    // Terms to q^25 (θ3, θ4) and q^30 (Σ q^{n(n+1)}): at q = e^-π, q^36 < 2^-160.
    let q2 = q.sqr();
    let q4 = q2.sqr();
    let q6 = q4.mul(q2);
    let q9 = q6.mul(q2).mul(q);
    let q12 = q6.sqr();
    let q16 = q12.mul(q4);
    let q20 = q16.mul(q4);
    let q25 = q16.mul(q9);
    let q30 = q20.mul(q9).mul(q);
    let a = q.add(q4).add(q9).add(q16).add(q25).mul_f64(2.0);
    let b = q4.sub(q).sub(q9).add(q16).sub(q25).mul_f64(2.0);
    let t3 = a.add_f64(1.0);
    let t4 = b.add_f64(1.0);
    let s2 = q2.add(q6).add(q12).add(q20).add(q30).add_f64(1.0);
    (t3, t4, s2)
}

/// 16 q(x)/x from the table, optionally refined by one Newton step to double-double.
pub(crate) fn qhat(x: f64, refine: bool) -> DD {
    let mut qh = poly::eval(&QHAT, x);
    if refine && x > 0.0 {
        // F(Q) = Q - (θ3/S2)^4 with q = x Q / 16; F'(Q) = 1 - G'(Q), G' in double.
        let q = qh.mul_f64(x * 0.0625);
        let (t3, _t4, s2) = theta_zero(q);
        let r = t3.div(s2);
        let g = r.sqr().sqr();
        let qd = q.hi;
        let dt3 = 2.0 + 8.0 * qd * qd * qd;
        let ds2 = 2.0 * qd + 6.0 * qd.powi(5);
        let dg = x * 0.0625 * 4.0 * g.hi * (dt3 / t3.hi - ds2 / s2.hi);
        let f = qh.sub(g);
        qh = qh.sub(DD::from_f64(f.hi / (1.0 - dg)));
    }
    qh
}

impl Core {
    /// The parameter-only data for table variable `x` in [0, 1/2] (`x` is m1 for `Imag`).
    /// `refine`: nome and quarter period to double-double (required for reduction).
    pub fn new(kind: Kind, x: f64, refine: bool) -> Core {
        let qh = qhat(x, refine);
        let q = qh.mul_f64(x * 0.0625);
        let (t3, t4, s2) = theta_zero(q);
        let omega = t3.sqr().recip();
        let period = match kind {
            Kind::Real => DD::FRAC_PI_2,
            Kind::Imag => {
                if x == 0.0 {
                    DD::from_f64(f64::INFINITY)
                } else if refine {
                    // ln(1/q)/2 = (4 ln 2 - ln x - ln Q)/2
                    let lx = DD::ln_f64(x);
                    let lq = DD::ln_f64(qh.hi).add_f64(qh.lo / qh.hi);
                    DD::LN_2.mul_f64(4.0).sub(lx).sub(lq).mul_f64(0.5)
                } else {
                    DD::from_f64(0.5 * (4.0 * std::f64::consts::LN_2 - x.ln() - qh.hi.ln()))
                }
            }
        };
        let consts = match kind {
            Kind::Real => {
                let sn = t3.div(s2);
                let cn = t4.div(s2);
                let dn = t4.div(t3);
                [sn, cn, dn, sn, cn, dn, t3.div(t4), dn]
            }
            Kind::Imag => {
                let k1 = DD::from_f64(x).sqrt(); // k' = sqrt(m1)
                let sn = t3.div(t4);
                let cn = s2.div(t4);
                let dn = s2.div(t3);
                let sc = t3.div(s2);
                let ksd = k1.mul(t3).mul(sc).div(t4);
                let knd = k1.mul(sc);
                [sn, cn, dn, sn, ksd, knd, sc, knd]
            }
        };
        Core {
            kind,
            x,
            q,
            omega,
            period,
            t3,
            consts,
            refined: refine,
        }
    }

    /// K(x) in the real case, K(m) = K(1 - x) in the imaginary case, rounded.
    pub fn quarter_period(&self) -> f64 {
        match self.kind {
            Kind::Real => self.t3.sqr().mul(DD::FRAC_PI_2).to_f64(),
            Kind::Imag => {
                if self.x == 0.0 {
                    return f64::INFINITY;
                }
                // K(m) = K(m1) ln(1/q)/π = θ3² ln(1/q)/2
                let l = if self.refined {
                    self.period.mul_f64(2.0)
                } else {
                    ln_inv_q(self.x)
                };
                self.t3.sqr().mul(l).mul_f64(0.5).to_f64()
            }
        }
    }

    /// Working variable v = u ω for u >= 0, and whether it needs reduction.
    #[inline(always)]
    pub fn needs_reduction(&self, v: DD) -> bool {
        v.hi > 0.5 * self.period.hi
    }

    /// (sn, cn, dn) at u >= 0 (double-double u). Requires `refined` if reduction is needed.
    #[inline(always)]
    pub fn sn_cn_dn(&self, u: DD) -> (f64, f64, f64) {
        let v = u.mul(self.omega);
        if !self.needs_reduction(v) {
            return self.direct(v);
        }
        let (j, r) = self.reduce(v);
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

    /// am(u) for u >= 0: the smooth lift (am(u + 2K) = am(u) + π).
    #[inline(always)]
    pub fn am(&self, u: DD) -> f64 {
        let v = u.mul(self.omega);
        if !self.needs_reduction(v) {
            return self.am_part(v, false);
        }
        let m = v.div(self.period).round();
        let d = v.sub(self.period.mul_f64(m));
        let odd = (m as i64) & 1 == 1;
        let part = self.am_part(if d.hi < 0.0 { d.neg() } else { d }, odd);
        let part = if d.hi < 0.0 { -part } else { part };
        DD::FRAC_PI_2.mul_f64(m).add_f64(part).to_f64()
    }

    /// Octant j (0..8) and reduced |d| <= P/2 with v = M P + d.
    #[inline(always)]
    fn reduce(&self, v: DD) -> (u32, DD) {
        let m = v.div(self.period).round();
        let d = v.sub(self.period.mul_f64(m));
        let mm = (m.rem_euclid(4.0)) as u32;
        if d.hi >= 0.0 {
            ((2 * mm) % 8, d)
        } else {
            ((2 * mm + 7) % 8, d.neg())
        }
    }

    /// (sn, cn, dn) at reduced r in [0, P/2].
    #[inline(always)]
    fn direct(&self, r: DD) -> (f64, f64, f64) {
        let c = &self.consts;
        match self.kind {
            Kind::Real => {
                let s = real_sums(r, self.q.hi);
                (
                    finish(c[SN], s.sin, s.e1, s.e4),
                    finish(c[CN], s.cos, s.e2, s.e4),
                    finish(c[DN], DD::ONE, s.e3, s.e4),
                )
            }
            Kind::Imag => {
                let h = imag_sums(r, self.q.hi);
                let inv = h.one_plus_e.recip();
                let tanh = h.one_minus_e.mul(inv);
                let sech = h.h.mul(inv).mul_f64(2.0);
                (
                    finish(c[SN], tanh, h.n1, h.d1),
                    finish(c[CN], sech, h.e4, h.d1),
                    finish(c[DN], sech, h.e3, h.d1),
                )
            }
        }
    }

    /// (cd, k' sd, k' nd) at reduced r in [0, P/2].
    #[inline(always)]
    fn shifted(&self, r: DD) -> (f64, f64, f64) {
        let c = &self.consts;
        match self.kind {
            Kind::Real => {
                let s = real_sums(r, self.q.hi);
                (
                    finish(c[CD], s.cos, s.e2, s.e3),
                    finish(c[KSD], s.sin, s.e1, s.e3),
                    finish(c[KND], DD::ONE, s.e4, s.e3),
                )
            }
            Kind::Imag => {
                let h = imag_sums(r, self.q.hi);
                let inv2h = h.h.mul_f64(2.0).recip();
                let sinh = h.one_minus_e.mul(inv2h);
                let cosh = h.one_plus_e.mul(inv2h);
                (
                    finish(c[CD], DD::ONE, h.e4, h.e3),
                    finish(c[KSD], sinh, h.n1, h.e3),
                    finish(c[KND], cosh, h.d1, h.e3),
                )
            }
        }
    }

    /// atan(sc(r)) (or atan(k' sc(r)) when `shifted`), r in [0, P/2].
    #[inline(always)]
    fn am_part(&self, r: DD, shifted: bool) -> f64 {
        let c = if shifted {
            self.consts[KSC]
        } else {
            self.consts[SC]
        };
        let sc = match self.kind {
            Kind::Real => {
                let s = real_sums(r, self.q.hi);
                let tan = s.sin.div(s.cos);
                finish(c, tan, s.e1, s.e2)
            }
            Kind::Imag => {
                let h = imag_sums(r, self.q.hi);
                if h.h.hi == 0.0 {
                    return std::f64::consts::FRAC_PI_2;
                }
                let sinh = h.one_minus_e.div(h.h.mul_f64(2.0));
                finish(c, sinh, h.n1, h.e4)
            }
        };
        sc.atan()
    }
}

/// ln(1/q(x)) = 4 ln 2 - ln x - ln(16 q/x), to about 2^-56 relative, from the double table.
pub(crate) fn ln_inv_q(x: f64) -> DD {
    let (f, e) = frexp(x);
    let lx = DD::LN_2.mul_f64(e as f64).add_f64(f.ln());
    let qh = poly::eval(&QHAT, x);
    let lq = qh.hi.ln() + qh.lo / qh.hi;
    DD::LN_2.mul_f64(4.0).sub(lx).add_f64(-lq)
}

/// c · lead · (1 + a)/(1 + b), one final rounding.
#[inline(always)]
fn finish(c: DD, lead: DD, a: f64, b: f64) -> f64 {
    let delta = (a - b) / (1.0 + b);
    let cl = c.mul(lead);
    cl.hi + cl.hi.mul_add(delta, cl.lo)
}

/// Trigonometric sums at r in [0, π/4]: sin r, cos r (double-double) and the corrections
/// e1..e4 with θ1 ∝ sin r (1 + e1), θ2 ∝ cos r (1 + e2), θ3 = 1 + e3, θ4 = 1 + e4.
struct RealSums {
    sin: DD,
    cos: DD,
    e1: f64,
    e2: f64,
    e3: f64,
    e4: f64,
}

#[inline(always)]
fn real_sums(r: DD, q: f64) -> RealSums {
    let sin = sin_dd(r);
    let cos = cos_dd(r);
    let w = 1.0 - 2.0 * sin.hi * sin.hi; // cos 2r
    let w2 = 2.0 * w;
    // sin((2n+1)r)/sin r and cos((2n+1)r)/cos r (Chebyshev recurrences)
    let r3 = w2 + 1.0;
    let r5 = w2 * r3 - 1.0;
    let r7 = w2 * r5 - r3;
    let c3 = w2 - 1.0;
    let c5 = w2 * c3 - 1.0;
    let c7 = w2 * c5 - c3;
    // cos(2n r)
    let t1 = w;
    let t2 = w2 * w - 1.0;
    let t3 = w2 * t2 - t1;
    let q2 = q * q;
    let q4 = q2 * q2;
    let q6 = q4 * q2;
    let q9 = q6 * q2 * q;
    let q12 = q6 * q6;
    RealSums {
        sin,
        cos,
        e1: -q2 * r3 + q6 * r5 - q12 * r7,
        e2: q2 * c3 + q6 * c5 + q12 * c7,
        e3: 2.0 * (q * t1 + q4 * t2 + q9 * t3),
        e4: 2.0 * (-q * t1 + q4 * t2 - q9 * t3),
    }
}

/// Hyperbolic sums at y >= 0 (y <= P/2): h = e^{-y}, 1 ∓ E with E = e^{-2y}, and the
/// corrections: N = (1 - E)(1 + n1), D = (1 + E)(1 + d1), θ3(iy) = 1 + e3, θ4(iy) = 1 + e4
/// (N, D scaled by 2e^{-y}).
struct ImagSums {
    h: DD,
    one_minus_e: DD,
    one_plus_e: DD,
    n1: f64,
    d1: f64,
    e3: f64,
    e4: f64,
}

#[inline(always)]
fn imag_sums(y: DD, q: f64) -> ImagSums {
    let (h, one_minus_e, one_plus_e) = if y.hi < 0.5 {
        let a = (-y.hi).exp_m1();
        let a = DD::new_fast(a, -(1.0 + a) * y.lo);
        let h = a.add_f64(1.0);
        let ome = a.mul(a.add_f64(2.0)).neg();
        let ope = h.sqr().add_f64(1.0);
        (h, ome, ope)
    } else {
        let eh = (-y.hi).exp();
        let h = DD::new_fast(eh, -eh * y.lo);
        let e = h.sqr();
        (h, e.neg().add_f64(1.0), e.add_f64(1.0))
    };
    let e = h.hi * h.hi;
    let p = if q == 0.0 { 0.0 } else { q / e };
    let q2 = q * q;
    let q4 = q2 * q2;
    let q6 = q4 * q2;
    let q9 = q6 * q2 * q;
    let q12 = q6 * q6;
    let q16 = q12 * q4;
    let e2 = e * e;
    let e3 = e2 * e;
    let e4 = e2 * e2;
    let qp = q * p;
    let q4p2 = q4 * p * p;
    let q9p3 = q9 * p * p * p;
    let g3 = 1.0 + e + e2;
    let g5 = g3 + e3 + e4;
    let g7 = g5 + e4 * (e + e2);
    let n1 = -qp * g3 + q4p2 * g5 - q9p3 * g7;
    let d1 = (qp * (1.0 + e3) + q4p2 * (1.0 + e4 * e) + q9p3 * (1.0 + e4 * e3)) / (1.0 + e);
    let a1 = p + q * e;
    let a2 = q2 * p * p + q4 * e2;
    let a3 = q6 * p * p * p + q9 * e3;
    let a4 = q12 * (p * p) * (p * p) + q16 * e4;
    ImagSums {
        h,
        one_minus_e,
        one_plus_e,
        n1,
        d1,
        e3: a1 + a2 + a3 + a4,
        e4: -a1 + a2 - a3 + a4,
    }
}
