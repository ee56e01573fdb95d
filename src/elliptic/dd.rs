//! Double-double arithmetic: a value is the unevaluated sum `hi + lo` with
//! `|lo| <= ulp(hi)/2`, about 106 significant bits.
//!
//! Method: the error-free transformations of Knuth (TwoSum), Dekker (FastTwoSum) and the
//! FMA product (TwoProd), as in Hida, Li & Bailey, "Library for double-double and quad-double
//! arithmetic" (2001), and Joldes, Muller & Popescu, ACM TOMS 44 (2017), algorithms 4, 6, 11,
//! 17. Relative error of `add` and `mul` below 2^-104 (ibid., theorems 3.1, 5.1); `div` and
//! `sqrt` below 2^-101.
//!
//! Used by the elliptic routines for the quantities whose rounding would otherwise be
//! amplified: the quarter period in argument reduction, the reduced argument itself, and
//! the final assembly of each result.

/// `a + b` exactly as `(s, e)` (Knuth's TwoSum).
#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// `a + b` exactly as `(s, e)`, valid when `|a| >= |b|` or `a == 0` (Dekker's FastTwoSum).
#[inline(always)]
pub fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let e = b - (s - a);
    (s, e)
}

/// `a * b` exactly as `(p, e)` with one FMA.
#[inline(always)]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let e = a.mul_add(b, -p);
    (p, e)
}

/// A double-double number `hi + lo`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DD {
    /// Leading part (the value rounded to f64).
    pub hi: f64,
    /// Trailing part.
    pub lo: f64,
}

// Named methods rather than operator traits: in the numerical code the cost of each
// operation should be visible at the call site.
#[allow(clippy::should_implement_trait)]
impl DD {
    /// Zero.
    pub const ZERO: DD = DD { hi: 0.0, lo: 0.0 };
    /// One.
    pub const ONE: DD = DD { hi: 1.0, lo: 0.0 };
    /// π = 3.14159265358979323846264338327950288...
    pub const PI: DD = DD {
        hi: std::f64::consts::PI,
        lo: 1.2246467991473532e-16,
    };
    /// π/2 = 1.57079632679489661923132169163975144...
    pub const FRAC_PI_2: DD = DD {
        hi: std::f64::consts::FRAC_PI_2,
        lo: 6.123233995736766e-17,
    };
    /// π/4 = 0.785398163397448309615660845819875721...
    pub const FRAC_PI_4: DD = DD {
        hi: std::f64::consts::FRAC_PI_4,
        lo: 3.061616997868383e-17,
    };
    /// ln 2 = 0.693147180559945309417232121458176568...
    pub const LN_2: DD = DD {
        hi: std::f64::consts::LN_2,
        lo: 2.3190468138462996e-17,
    };

    /// A double as a double-double.
    #[inline(always)]
    pub const fn from_f64(x: f64) -> DD {
        DD { hi: x, lo: 0.0 }
    }

    /// `hi + lo` normalised.
    #[inline(always)]
    pub fn new(hi: f64, lo: f64) -> DD {
        let (h, l) = two_sum(hi, lo);
        DD { hi: h, lo: l }
    }

    /// `hi + lo` normalised, requires `|hi| >= |lo|`.
    #[inline(always)]
    pub fn new_fast(hi: f64, lo: f64) -> DD {
        let (h, l) = fast_two_sum(hi, lo);
        DD { hi: h, lo: l }
    }

    /// The value rounded to f64.
    #[inline(always)]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// `-self`.
    #[inline(always)]
    pub fn neg(self) -> DD {
        DD {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    /// `self + b` (accurate sum, Joldes et al. algorithm 6).
    #[inline(always)]
    pub fn add(self, b: DD) -> DD {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = fast_two_sum(s, e + t);
        let (s, e) = fast_two_sum(s, e + f);
        DD { hi: s, lo: e }
    }

    /// `self - b`.
    #[inline(always)]
    pub fn sub(self, b: DD) -> DD {
        self.add(b.neg())
    }

    /// `self + b` for a double `b` (algorithm 4).
    #[inline(always)]
    pub fn add_f64(self, b: f64) -> DD {
        let (s, e) = two_sum(self.hi, b);
        let (s, e) = fast_two_sum(s, e + self.lo);
        DD { hi: s, lo: e }
    }

    /// `self * b` (algorithm 11 with FMA).
    #[inline(always)]
    pub fn mul(self, b: DD) -> DD {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (p, e) = fast_two_sum(p, e);
        DD { hi: p, lo: e }
    }

    /// `self * b` for a double `b` (algorithm 9).
    #[inline(always)]
    pub fn mul_f64(self, b: f64) -> DD {
        let (p, e) = two_prod(self.hi, b);
        let e = self.lo.mul_add(b, e);
        let (p, e) = fast_two_sum(p, e);
        DD { hi: p, lo: e }
    }

    /// `self * self`.
    #[inline(always)]
    pub fn sqr(self) -> DD {
        let (p, e) = two_prod(self.hi, self.hi);
        let e = e + 2.0 * self.hi * self.lo;
        let (p, e) = fast_two_sum(p, e);
        DD { hi: p, lo: e }
    }

    /// `self / b` (one Newton correction of the double quotient, algorithm 17).
    #[inline(always)]
    pub fn div(self, b: DD) -> DD {
        let q1 = self.hi / b.hi;
        let r = self.sub(b.mul_f64(q1));
        let q2 = r.hi / b.hi;
        let r = r.sub(b.mul_f64(q2));
        let q3 = r.hi / b.hi;
        let (q1, q2) = fast_two_sum(q1, q2);
        DD { hi: q1, lo: q2 }.add_f64(q3)
    }

    /// `1 / self`.
    #[inline(always)]
    pub fn recip(self) -> DD {
        DD::ONE.div(self)
    }

    /// `sqrt(self)` for `self >= 0` (one Newton step from the double square root).
    #[inline(always)]
    pub fn sqrt(self) -> DD {
        if self.hi <= 0.0 {
            return DD::from_f64(self.hi.sqrt());
        }
        let s = self.hi.sqrt();
        let (p, e) = two_prod(s, s);
        let r = ((self.hi - p) - e) + self.lo;
        DD::new_fast(s, r / (2.0 * s))
    }

    /// Nearest integer to `self` (as a double; exact for `|self| < 2^52`).
    #[inline(always)]
    pub fn round(self) -> f64 {
        let r = self.hi.round();
        if r == self.hi {
            // hi is an integer: the tail decides ties and crossings.
            (r + self.lo.round()).round()
        } else if (r - self.hi).abs() == 0.5 {
            (self.hi + self.lo).round()
        } else {
            r
        }
    }

    /// `ln(x)` for a positive normal double, to about 2^-100 relative: `x = 2^e f` with
    /// `f` in `[1/sqrt 2, sqrt 2)`, `ln f = 2 atanh(s)`, `s = (f - 1)/(f + 1)`, the atanh
    /// series summed in double-double (|s| <= 0.172, 21 terms for 2^-106).
    pub fn ln_f64(x: f64) -> DD {
        if x.is_nan() || x <= 0.0 || x.is_infinite() {
            return DD::from_f64(x.ln());
        }
        let (mut f, mut e) = frexp(x);
        // f in [0.5, 1): bring to [1/sqrt 2, sqrt 2)
        if f < std::f64::consts::FRAC_1_SQRT_2 {
            f *= 2.0;
            e -= 1;
        }
        let num = DD::from_f64(f - 1.0); // exact (Sterbenz)
        let den = DD::new(f, 1.0);
        let s = num.div(den);
        let s2 = s.sqr();
        let mut acc = DD::from_f64(1.0 / 43.0);
        let mut k = 41;
        while k >= 1 {
            acc = acc.mul(s2).add(DD::ONE.div(DD::from_f64(k as f64)));
            k -= 2;
        }
        let lnf = acc.mul(s).mul_f64(2.0);
        DD::LN_2.mul_f64(e as f64).add(lnf)
    }
}

/// `x = f 2^e` with `f` in `[0.5, 1)` for a positive normal or subnormal `x`.
pub fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    if exp == 0 {
        // subnormal: scale up by 2^64 first
        let (f, e) = frexp(x * f64::from_bits(0x43f0_0000_0000_0000));
        return (f, e - 64);
    }
    let f = f64::from_bits((bits & !(0x7ffu64 << 52)) | (1022u64 << 52));
    (f, exp - 1022)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pi_halves_are_consistent() {
        let two_halves = DD::FRAC_PI_2.mul_f64(2.0);
        assert_eq!(two_halves, DD::PI);
        assert_eq!(DD::FRAC_PI_4.mul_f64(2.0), DD::FRAC_PI_2);
    }

    #[test]
    fn ln_of_two_is_ln_2() {
        let l = DD::ln_f64(2.0);
        assert!((l.sub(DD::LN_2)).hi.abs() < 1e-31);
        let l = DD::ln_f64(10.0);
        // ln 10 = 2.30258509299404568401799145468436421
        let want = DD::new(std::f64::consts::LN_10, -2.1707562233822494e-16);
        assert!((l.sub(want)).hi.abs() < 1e-30, "{:?}", l.sub(want));
    }

    #[test]
    fn sqrt_and_div_round_trip() {
        let x = DD::new(2.0, 0.0).sqrt();
        let back = x.sqr();
        assert!((back.sub(DD::from_f64(2.0))).hi.abs() < 1e-31);
        let q = DD::ONE.div(DD::from_f64(3.0)).mul_f64(3.0);
        assert!((q.sub(DD::ONE)).hi.abs() < 1e-31);
    }
}
