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

/// `a * b` exactly as `(p, e)`: one FMA where the target has it, otherwise Dekker's
/// product with Veltkamp's split (Dekker 1971; exact barring overflow of the split for
/// |a|, |b| > 2^996, far outside the values used here).
#[inline(always)]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    #[cfg(target_feature = "fma")]
    {
        (p, a.mul_add(b, -p))
    }
    #[cfg(not(target_feature = "fma"))]
    {
        let (ah, al) = split(a);
        let (bh, bl) = split(b);
        let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
        (p, e)
    }
}

/// Veltkamp's split of `a` into two 26-bit halves.
#[cfg(not(target_feature = "fma"))]
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    const C: f64 = 134217729.0; // 2^27 + 1
    let t = C * a;
    let h = t - (t - a);
    (h, a - h)
}

/// `a * b + c`, fused where the target has an FMA instruction, else two roundings (used only
/// where the extra rounding is harmless: polynomial tails and corrections).
#[inline(always)]
pub fn mad(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(target_feature = "fma")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        a * b + c
    }
}

/// 1/(2k+1) for k = 0..21 in double-double (for the atanh series of `ln_f64`).
const ODD_RECIPROCALS: [DD; 22] = [
    DD { hi: 1.0, lo: 0.0 }, // 1/1
    DD {
        hi: 0.3333333333333333,
        lo: 1.850371707708594e-17,
    }, // 1/3
    DD {
        hi: 0.2,
        lo: -1.1102230246251566e-17,
    }, // 1/5
    DD {
        hi: 0.14285714285714285,
        lo: 7.93016446160826e-18,
    }, // 1/7
    DD {
        hi: 0.1111111111111111,
        lo: 6.1679056923619804e-18,
    }, // 1/9
    DD {
        hi: 0.09090909090909091,
        lo: -2.523234146875356e-18,
    }, // 1/11
    DD {
        hi: 0.07692307692307693,
        lo: -4.270088556250602e-18,
    }, // 1/13
    DD {
        hi: 0.06666666666666667,
        lo: 9.251858538542971e-19,
    }, // 1/15
    DD {
        hi: 0.058823529411764705,
        lo: 8.163404592832033e-19,
    }, // 1/17
    DD {
        hi: 0.05263157894736842,
        lo: 2.921639538487254e-18,
    }, // 1/19
    DD {
        hi: 0.047619047619047616,
        lo: 2.64338815386942e-18,
    }, // 1/21
    DD {
        hi: 0.043478260869565216,
        lo: 1.206764157201257e-18,
    }, // 1/23
    DD {
        hi: 0.04,
        lo: -8.326672684688674e-19,
    }, // 1/25
    DD {
        hi: 0.037037037037037035,
        lo: 2.05596856412066e-18,
    }, // 1/27
    DD {
        hi: 0.034482758620689655,
        lo: 4.785444071660157e-19,
    }, // 1/29
    DD {
        hi: 0.03225806451612903,
        lo: 8.953411488912552e-19,
    }, // 1/31
    DD {
        hi: 0.030303030303030304,
        lo: -8.410780489584519e-19,
    }, // 1/33
    DD {
        hi: 0.02857142857142857,
        lo: 8.921435019309293e-19,
    }, // 1/35
    DD {
        hi: 0.02702702702702703,
        lo: -1.50030138462859e-18,
    }, // 1/37
    DD {
        hi: 0.02564102564102564,
        lo: 8.896017825522087e-19,
    }, // 1/39
    DD {
        hi: 0.024390243902439025,
        lo: -8.46206573647223e-19,
    }, // 1/41
    DD {
        hi: 0.023255813953488372,
        lo: 3.2273925134452225e-19,
    }, // 1/43
];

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
        let e = mad(self.lo, b, e);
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

    /// `self / b`: the quotient of the leading parts and one correction from the exact
    /// remainder (Hida, Li & Bailey's "sloppy" division with one reciprocal), relative error
    /// about 2^-103.
    #[inline(always)]
    pub fn div(self, b: DD) -> DD {
        let inv = 1.0 / b.hi;
        let q1 = self.hi * inv;
        let r = self.sub(b.mul_f64(q1));
        let q2 = r.hi * inv;
        let r = r.sub(b.mul_f64(q2));
        let q3 = r.hi * inv;
        let (q1, q2) = fast_two_sum(q1, q2);
        DD {
            hi: q1,
            lo: q2 + q3,
        }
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
    /// series summed in double-double for the first 11 terms and in double for the next 11
    /// (|s| <= 0.172, 2^-104 overall).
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
        // terms s^(2k+1)/(2k+1): k >= 11 in double (s^22 < 2^-55), k <= 10 in double-double
        let x2 = s2.hi;
        let mut tail = 0.0;
        let mut k = 21;
        while k >= 11 {
            tail = mad(tail, x2, ODD_RECIPROCALS[k].hi);
            k -= 1;
        }
        let mut acc = DD::from_f64(tail);
        loop {
            acc = acc.mul(s2).add(ODD_RECIPROCALS[k]);
            if k == 0 {
                break;
            }
            k -= 1;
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
