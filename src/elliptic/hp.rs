//! Not part of the public API (hidden from the docs), for the crate's tests and sweeps.
//!
//! An independent high-precision path, used only by the tests: no table, no nome, no theta
//! series, nothing shared with the fast routines except double-double arithmetic (`dd.rs`).
//!
//! * K(m) and E(m) by the arithmetic-geometric mean in double-double (DLMF 19.8.1, 19.8.6).
//! * sn, cn, dn: u reduced modulo 2K to [-K, K] (double-double), then to [0, K/2] by the
//!   quarter-period shift (DLMF 22.4.3), halved N times to |t| <= 1/32, the Taylor series at
//!   t of the system sn' = cn dn, cn' = -sn dn, dn' = -m sn cn (DLMF 22.13.1) to order 24,
//!   then N duplications (DLMF 22.8.1–3 at u = v). Error about 2^-90 relative for the
//!   arguments the tests use (|u| <= 200, m1 >= 1e-12); m1 = 0 is not supported (NaN).

use super::dd::DD;

/// K from (m, m1) given as double-double by the AGM; +inf for m1 = 0.
pub fn complete_k_dd(m1: DD) -> DD {
    if m1.hi == 0.0 {
        return DD::from_f64(f64::INFINITY);
    }
    let mut a = DD::ONE;
    let mut b = m1.sqrt();
    for _ in 0..60 {
        let an = a.add(b).mul_f64(0.5);
        b = a.mul(b).sqrt();
        a = an;
        if a.sub(b).hi.abs() <= 1e-32 * a.hi {
            break;
        }
    }
    DD::FRAC_PI_2.div(a)
}

/// E from m1 = 1 - m given as double-double by the same AGM (DLMF 19.8.6: with a0 = 1,
/// b0 = k', c0 = k, c_{n+1} = (a_n - b_n)/2, E = K (1 - Σ_{n>=0} 2^{n-1} c_n²)); 1 for m1 = 0.
pub fn complete_e_dd(m1: DD) -> DD {
    if m1.hi == 0.0 {
        return DD::ONE;
    }
    let mut a = DD::ONE;
    let mut b = m1.sqrt();
    // Σ 2^{n-1} c_n², c_0² = m = 1 - m1
    let mut sum = DD::ONE.sub(m1).scale(0.5);
    let mut pow = 1.0;
    for _ in 0..60 {
        let c = a.sub(b).scale(0.5);
        let an = a.add(b).mul_f64(0.5);
        b = a.mul(b).sqrt();
        a = an;
        sum = sum.add(c.sqr().scale(pow));
        pow *= 2.0;
        if c.hi.abs() <= 1e-33 * a.hi {
            break;
        }
    }
    DD::FRAC_PI_2.div(a).mul(DD::ONE.sub(sum))
}

/// Taylor coefficients (order 0..=ORDER) of sn, cn, dn at 0 for parameter m.
const ORDER: usize = 24;

fn taylor(m: DD) -> ([DD; ORDER + 1], [DD; ORDER + 1], [DD; ORDER + 1]) {
    let mut s = [DD::ZERO; ORDER + 1];
    let mut c = [DD::ZERO; ORDER + 1];
    let mut d = [DD::ZERO; ORDER + 1];
    c[0] = DD::ONE;
    d[0] = DD::ONE;
    for k in 0..ORDER {
        let mut cd = DD::ZERO;
        let mut sd = DD::ZERO;
        let mut sc = DD::ZERO;
        for i in 0..=k {
            cd = cd.add(c[i].mul(d[k - i]));
            sd = sd.add(s[i].mul(d[k - i]));
            sc = sc.add(s[i].mul(c[k - i]));
        }
        let inv = DD::ONE.div(DD::from_f64((k + 1) as f64));
        s[k + 1] = cd.mul(inv);
        c[k + 1] = sd.mul(inv).neg();
        d[k + 1] = sc.mul(m).mul(inv).neg();
    }
    (s, c, d)
}

fn horner(coef: &[DD], t: DD) -> DD {
    let mut acc = DD::ZERO;
    for a in coef.iter().rev() {
        acc = acc.mul(t).add(*a);
    }
    acc
}

/// (sn, cn, dn)(u | m) in double-double for 0 <= m <= 1 with m1 = 1 - m given exactly.
pub fn sn_cn_dn_dd(u: f64, m1: f64) -> (DD, DD, DD) {
    let m1d = DD::from_f64(m1);
    let m = DD::ONE.sub(m1d);
    if m1 == 0.0 {
        // tanh, sech via the same Taylor + duplication machinery is not needed: exp in dd
        // is not available here, so m = 1 is left to the reference files.
        return (
            DD::from_f64(f64::NAN),
            DD::from_f64(f64::NAN),
            DD::from_f64(f64::NAN),
        );
    }
    let k = complete_k_dd(m1d);
    // reduce u modulo 2K to [-K, K]: sn, cn change sign, dn does not
    let two_k = k.mul_f64(2.0);
    let n = DD::from_f64(u).div(two_k).hi.round();
    let r = DD::from_f64(u).sub(two_k.mul_f64(n));
    let flip = if (n as i64) % 2 == 0 { 1.0 } else { -1.0 };
    let neg = r.hi < 0.0;
    let r = if neg { r.neg() } else { r };
    // beyond K/2 use K - r: sn(K - t) = cd t, cn(K - t) = k' sd t, dn(K - t) = k' nd t
    // (DLMF 22.4.3), so the duplications below never run close to the separatrix
    let shifted = r.hi > 0.5 * k.hi;
    let t0 = if shifted { k.sub(r) } else { r };
    let (s, c, d) = small_argument(t0, m);
    let (s, c, d) = if shifted {
        let kp = m1d.sqrt();
        (c.div(d), kp.mul(s).div(d), kp.div(d))
    } else {
        (s, c, d)
    };
    let s = if neg { s.neg() } else { s };
    (s.mul_f64(flip), c.mul_f64(flip), d)
}

/// sn, cn, dn at 0 <= t <= K/2 by Taylor series at t/2^N and N duplications.
fn small_argument(t: DD, m: DD) -> (DD, DD, DD) {
    let mut steps = 0;
    let mut t = t;
    while t.hi.abs() > 1.0 / 32.0 {
        t = t.mul_f64(0.5);
        steps += 1;
    }
    let (cs, cc, cd) = taylor(m);
    let mut s = horner(&cs, t);
    let mut c = horner(&cc, t);
    let mut d = horner(&cd, t);
    for _ in 0..steps {
        let s2 = s.sqr();
        let den = DD::ONE.sub(m.mul(s2.sqr()));
        let ns = s.mul(c).mul(d).mul_f64(2.0).div(den);
        let nc = c.sqr().sub(s2.mul(d.sqr())).div(den);
        let nd = d.sqr().sub(m.mul(s2).mul(c.sqr())).div(den);
        s = ns;
        c = nc;
        d = nd;
    }
    (s, c, d)
}
