//! Derivative jets with running magnitudes: a value and its first derivatives in `s`,
//! each paired with the sum of the absolute values of every product that went into it.
//!
//! Method: forward-mode differentiation by the Leibniz rule
//! `(fg)^(n) = Σ_k C(n,k) f^(k) g^(n−k)` and the chain rule for `sin`, `cos`, truncated at
//! the third derivative; the magnitudes follow the same rules with every sign made
//! positive (a running error bound in the sense of Higham, *Accuracy and Stability of
//! Numerical Algorithms*, 2nd ed., §3.1 and §5.1). If the inputs carry relative errors of a
//! few ulps, the computed value of any derivative differs from the exact one by at most a
//! modest multiple of `f64::EPSILON` times its magnitude; that is what makes a residual
//! divided by its magnitude comparable across equations and points.
//!
//! A jet knows how many derivatives it holds (`len`); differentiating drops the highest.

use std::ops::{Add, Mul, Neg, Sub};

/// Highest number of entries (value plus three derivatives).
pub const JET_LEN: usize = 4;

const BINOMIAL: [[f64; JET_LEN]; JET_LEN] = [
    [1.0, 0.0, 0.0, 0.0],
    [1.0, 1.0, 0.0, 0.0],
    [1.0, 2.0, 1.0, 0.0],
    [1.0, 3.0, 3.0, 1.0],
];

/// `v[n]` is the n-th derivative in `s`, `w[n]` its running magnitude; entries `≥ len`
/// are not defined.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet {
    pub v: [f64; JET_LEN],
    pub w: [f64; JET_LEN],
    pub len: usize,
}

impl Jet {
    /// A jet from exact-to-rounding derivatives; magnitudes are their absolute values.
    pub fn from_derivatives(d: &[f64]) -> Jet {
        assert!(
            !d.is_empty() && d.len() <= JET_LEN,
            "a jet holds 1..=4 entries"
        );
        let mut j = Jet {
            v: [0.0; JET_LEN],
            w: [0.0; JET_LEN],
            len: d.len(),
        };
        for (n, &x) in d.iter().enumerate() {
            j.v[n] = x;
            j.w[n] = x.abs();
        }
        j
    }

    /// A constant, with as many (zero) derivatives as the jet format holds.
    pub fn constant(c: f64) -> Jet {
        let mut j = Jet {
            v: [0.0; JET_LEN],
            w: [0.0; JET_LEN],
            len: JET_LEN,
        };
        j.v[0] = c;
        j.w[0] = c.abs();
        j
    }

    /// The derivative: entry n+1 moves to n, the length drops by one.
    pub fn d(&self) -> Jet {
        assert!(self.len >= 2, "no derivative left in this jet");
        let mut j = Jet {
            v: [0.0; JET_LEN],
            w: [0.0; JET_LEN],
            len: self.len - 1,
        };
        j.v[..j.len].copy_from_slice(&self.v[1..self.len]);
        j.w[..j.len].copy_from_slice(&self.w[1..self.len]);
        j
    }

    /// Multiplication by a constant.
    pub fn scale(&self, c: f64) -> Jet {
        let mut j = *self;
        for n in 0..self.len {
            j.v[n] *= c;
            j.w[n] *= c.abs();
        }
        j
    }

    /// `sin f` and `cos f` of the jet `f`, given `sin f(s)` and `cos f(s)` (which the
    /// profiles compute from the Jacobi functions directly, not from a large angle).
    /// Faà di Bruno to third order: `(sin f)' = C f'`, `(sin f)'' = −S f'² + C f''`,
    /// `(sin f)''' = −C f'³ − 3 S f' f'' + C f'''`, and the same for cos with
    /// `(S, C) → (C, −S)`.
    pub fn sin_cos(&self, sin0: f64, cos0: f64) -> (Jet, Jet) {
        let f = self;
        let chain = |s: f64, c: f64| -> Jet {
            let mut j = Jet {
                v: [0.0; JET_LEN],
                w: [0.0; JET_LEN],
                len: f.len,
            };
            let (sa, ca) = (s.abs(), c.abs());
            j.v[0] = s;
            j.w[0] = sa;
            if f.len > 1 {
                j.v[1] = c * f.v[1];
                j.w[1] = ca * f.w[1];
            }
            if f.len > 2 {
                j.v[2] = -s * f.v[1] * f.v[1] + c * f.v[2];
                j.w[2] = sa * f.w[1] * f.w[1] + ca * f.w[2];
            }
            if f.len > 3 {
                j.v[3] = -c * f.v[1].powi(3) - 3.0 * s * f.v[1] * f.v[2] + c * f.v[3];
                j.w[3] = ca * f.w[1].powi(3) + 3.0 * sa * f.w[1] * f.w[2] + ca * f.w[3];
            }
            j
        };
        (chain(sin0, cos0), chain(cos0, -sin0))
    }
}

impl Add for Jet {
    type Output = Jet;
    fn add(self, o: Jet) -> Jet {
        let len = self.len.min(o.len);
        let mut j = Jet {
            v: [0.0; JET_LEN],
            w: [0.0; JET_LEN],
            len,
        };
        for n in 0..len {
            j.v[n] = self.v[n] + o.v[n];
            j.w[n] = self.w[n] + o.w[n];
        }
        j
    }
}

impl Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Jet {
        let mut j = self;
        for n in 0..self.len {
            j.v[n] = -j.v[n];
        }
        j
    }
}

impl Sub for Jet {
    type Output = Jet;
    fn sub(self, o: Jet) -> Jet {
        self + (-o)
    }
}

impl Mul for Jet {
    type Output = Jet;
    // The Leibniz sum reads best with the indices of the formula.
    #[allow(clippy::needless_range_loop)]
    fn mul(self, o: Jet) -> Jet {
        let len = self.len.min(o.len);
        let mut j = Jet {
            v: [0.0; JET_LEN],
            w: [0.0; JET_LEN],
            len,
        };
        for n in 0..len {
            for k in 0..=n {
                j.v[n] += BINOMIAL[n][k] * self.v[k] * o.v[n - k];
                j.w[n] += BINOMIAL[n][k] * self.w[k] * o.w[n - k];
            }
        }
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_rule_matches_a_polynomial() {
        // f = s², g = s³ at s = 2: fg = s⁵ → 32, 80, 160, 240.
        let s: f64 = 2.0;
        let f = Jet::from_derivatives(&[s * s, 2.0 * s, 2.0, 0.0]);
        let g = Jet::from_derivatives(&[s.powi(3), 3.0 * s * s, 6.0 * s, 6.0]);
        let h = f * g;
        assert_eq!(&h.v[..4], &[32.0, 80.0, 160.0, 240.0]);
        assert_eq!(h.w, h.v.map(f64::abs));
    }

    #[test]
    fn sin_of_a_linear_jet_is_the_sine_series() {
        // f = 3 s at s = 0.4: sin f has derivatives 3^n sin^(n)(1.2).
        let f = Jet::from_derivatives(&[1.2, 3.0, 0.0, 0.0]);
        let (s, c) = f.sin_cos(1.2f64.sin(), 1.2f64.cos());
        let want_s = [
            1.2f64.sin(),
            3.0 * 1.2f64.cos(),
            -9.0 * 1.2f64.sin(),
            -27.0 * 1.2f64.cos(),
        ];
        let want_c = [
            1.2f64.cos(),
            -3.0 * 1.2f64.sin(),
            -9.0 * 1.2f64.cos(),
            27.0 * 1.2f64.sin(),
        ];
        for n in 0..4 {
            assert!((s.v[n] - want_s[n]).abs() < 1e-14);
            assert!((c.v[n] - want_c[n]).abs() < 1e-14);
        }
    }

    #[test]
    fn magnitude_records_cancellation() {
        let x = Jet::from_derivatives(&[1.0, 1.0]);
        let r = x - x;
        assert_eq!(r.v[0], 0.0);
        assert_eq!(r.w[0], 2.0);
    }

    #[test]
    fn derivative_shifts_and_shortens() {
        let x = Jet::from_derivatives(&[1.0, 2.0, 3.0, 4.0]).d();
        assert_eq!((x.len, x.v[0], x.v[2]), (3, 2.0, 4.0));
        assert_eq!((x * Jet::constant(2.0)).len, 3);
    }
}
