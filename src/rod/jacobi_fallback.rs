//! TEMPORARY stand-in for `crate::elliptic` (same API) until the elliptic branch is
//! merged; removed at the merge. Arithmetic–geometric mean method, DLMF 22.20.ii and
//! 19.8.1; not tuned.
#![allow(dead_code)]

use std::f64::consts::{FRAC_PI_2, PI};

fn agm_sequence(m1: f64, m: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut a, mut b, mut c) = (1.0f64, m1.sqrt(), m.sqrt());
    let (mut av, mut cv) = (vec![a], vec![c]);
    for _ in 0..60 {
        if c.abs() <= 1e-17 * a {
            break;
        }
        let an = 0.5 * (a + b);
        c = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = an;
        av.push(a);
        cv.push(c);
    }
    (av, cv)
}

pub fn complete_k_from_m1(m1: f64) -> f64 {
    if m1 == 0.0 {
        return f64::INFINITY;
    }
    let (a, _) = agm_sequence(m1, 1.0 - m1);
    PI / (2.0 * a[a.len() - 1])
}
pub fn complete_k(m: f64) -> f64 {
    complete_k_from_m1(1.0 - m)
}
pub fn complete_e_from_m1(m1: f64) -> f64 {
    if m1 == 0.0 {
        return 1.0;
    }
    let (a, c) = agm_sequence(m1, 1.0 - m1);
    let mut sum = 0.0;
    let mut p = 0.5;
    for cn in &c {
        sum += p * cn * cn;
        p *= 2.0;
    }
    PI / (2.0 * a[a.len() - 1]) * (1.0 - sum)
}
pub fn complete_e(m: f64) -> f64 {
    complete_e_from_m1(1.0 - m)
}

#[derive(Debug, Clone)]
pub struct JacobiFixedM {
    m: f64,
    m1: f64,
    a: Vec<f64>,
    c: Vec<f64>,
}

impl JacobiFixedM {
    pub fn new(m: f64) -> Result<Self, String> {
        Self::from_m1(1.0 - m).map(|mut j| {
            j.m = m;
            j
        })
    }
    pub fn from_m1(m1: f64) -> Result<Self, String> {
        if !(0.0..=1.0).contains(&m1) {
            return Err(format!("m1 = {m1} outside [0, 1]"));
        }
        let (a, c) = agm_sequence(m1, 1.0 - m1);
        Ok(JacobiFixedM {
            m: 1.0 - m1,
            m1,
            a,
            c,
        })
    }
    pub fn quarter_period(&self) -> f64 {
        if self.m1 == 0.0 {
            f64::INFINITY
        } else {
            PI / (2.0 * self.a[self.a.len() - 1])
        }
    }
    fn phis(&self, u: f64) -> (f64, f64) {
        if self.m1 == 0.0 {
            let am = 2.0 * u.exp().atan() - FRAC_PI_2;
            return (am, am);
        }
        let n = self.a.len() - 1;
        let mut phi = 2f64.powi(n as i32) * self.a[n] * u;
        let mut prev = phi;
        for k in (1..=n).rev() {
            prev = phi;
            phi = 0.5 * (phi + (self.c[k] / self.a[k] * phi.sin()).asin());
        }
        (phi, prev)
    }
    pub fn am(&self, u: f64) -> f64 {
        self.phis(u).0
    }
    pub fn sn_cn_dn(&self, u: f64) -> (f64, f64, f64) {
        if self.m1 == 0.0 {
            let s = 1.0 / u.cosh();
            return (u.tanh(), s, s);
        }
        let (p0, _) = self.phis(u);
        let cn = p0.cos();
        // dn² = m1 + m cn² has no cancellation near sn = ±1.
        (p0.sin(), cn, (self.m1 + self.m * cn * cn).sqrt())
    }
}
