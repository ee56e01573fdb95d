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

    /// `|self|`.
    #[inline(always)]
    pub fn abs(self) -> DD {
        if self.hi < 0.0 { self.neg() } else { self }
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

    /// `self + b` for `|self| >= |b|` and the same sign, or more generally `|b| <= |self|/2`
    /// (Dekker's add, no cancellation possible; relative error about 2^-105 under these
    /// conditions, at a third of the cost of `add`).
    #[inline(always)]
    pub fn add_same_sign(self, b: DD) -> DD {
        let (s, e) = fast_two_sum(self.hi, b.hi);
        let e = e + self.lo + b.lo;
        DD::new_fast(s, e)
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

    /// `self * s` for a power of two `s` (exact barring overflow and underflow).
    #[inline(always)]
    pub fn scale(self, s: f64) -> DD {
        DD {
            hi: self.hi * s,
            lo: self.lo * s,
        }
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

    /// `self / b` given `inv` = 1/b.hi: one correction step only, relative error about
    /// 2^-100 (enough wherever the quotient is followed by a rounding to double).
    #[inline(always)]
    pub fn div_lite(self, b: DD, inv: f64) -> DD {
        let q1 = self.hi * inv;
        let r = self.sub(b.mul_f64(q1));
        DD::new_fast(q1, r.hi * inv)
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

    /// `ln(x)` for a positive normal double to about 2^-77 times max(1, |ln x|): as
    /// [`DD::ln_f64`] with the series terms beyond the first in double. Used for the quarter period of the reduction without refinement.
    pub fn ln_f64_fine(x: f64) -> DD {
        if x.is_nan() || x <= 0.0 || x.is_infinite() {
            return DD::from_f64(x.ln());
        }
        let (mut f, mut e) = frexp(x);
        if f < std::f64::consts::FRAC_1_SQRT_2 {
            f *= 2.0;
            e -= 1;
        }
        let k = (f * 128.0 + 0.5) as usize;
        let c = k as f64 * (1.0 / 128.0);
        let num = DD::from_f64(f - c);
        let den = DD::new(f, c);
        let s = num.div_lite(den, 1.0 / den.hi).mul_f64(2.0); // 2s
        let s2 = 0.25 * s.hi * s.hi;
        // 2s (s²/3 + s⁴/5 + s⁶/7 + s⁸/9); the next term is below 2^-95
        let r = &ODD_RECIPROCALS;
        let tail = s.hi * s2 * (r[1].hi + s2 * (r[2].hi + s2 * (r[3].hi + s2 * r[4].hi)));
        DD::LN_2
            .mul_f64(e as f64)
            .add(LN_K_OVER_128[k - 90])
            .add(s.add_f64(tail))
    }

    /// `ln(x)` for a positive double (subnormals included), to about 2^-103 relative:
    /// `x = 2^e f` with `f` in `[1/sqrt 2, sqrt 2)`, `f = c (1 + r)` with `c = k/128` the
    /// nearest such fraction, `ln c` from a double-double table (`LN_K_OVER_128`, mpmath), and
    /// `ln(f/c) = 2 atanh(s)`, `s = (f - c)/(f + c)`, `|s| < 2^-8.4`, four terms of the series
    /// (three in double-double). Tang's table-driven method (ACM TOMS 16 (1990) 378).
    pub fn ln_f64(x: f64) -> DD {
        if x.is_nan() || x <= 0.0 || x.is_infinite() {
            return DD::from_f64(x.ln());
        }
        let (mut f, mut e) = frexp(x);
        if f < std::f64::consts::FRAC_1_SQRT_2 {
            f *= 2.0;
            e -= 1;
        }
        let k = (f * 128.0 + 0.5) as usize; // 91..=181
        let c = k as f64 * (1.0 / 128.0);
        let num = DD::from_f64(f - c); // exact (Sterbenz)
        let den = DD::new(f, c);
        let s = num.div_lite(den, 1.0 / den.hi);
        let s2 = s.sqr();
        let tail = s2.hi * (ODD_RECIPROCALS[3].hi + s2.hi * ODD_RECIPROCALS[4].hi);
        let acc = ODD_RECIPROCALS[2].add_f64(tail);
        let acc = acc.mul(s2).add(ODD_RECIPROCALS[1]);
        let acc = acc.mul(s2).add_f64(1.0);
        let lnr = acc.mul(s).mul_f64(2.0);
        DD::LN_2
            .mul_f64(e as f64)
            .add(LN_K_OVER_128[k - 90])
            .add(lnr)
    }
}

/// ln(k/128) for k = 90..=182 in double-double (generated with mpmath at 50 digits).
const LN_K_OVER_128: [DD; 93] = [
    DD {
        hi: -0.3522205935893521,
        lo: -5.7233316949182485e-18,
    }, // ln(90/128)
    DD {
        hi: -0.34117075740276714,
        lo: 1.9366790062602867e-17,
    }, // ln(91/128)
    DD {
        hi: -0.33024168687057687,
        lo: 1.0828321637483858e-17,
    }, // ln(92/128)
    DD {
        hi: -0.3194307707663612,
        lo: -1.354256857264811e-18,
    }, // ln(93/128)
    DD {
        hi: -0.3087354816496133,
        lo: 1.6199186085148102e-17,
    }, // ln(94/128)
    DD {
        hi: -0.29815337231907635,
        lo: 1.720695867445866e-17,
    }, // ln(95/128)
    DD {
        hi: -0.2876820724517809,
        lo: -2.607160616442564e-17,
    }, // ln(96/128)
    DD {
        hi: -0.27731928541623435,
        lo: 7.44528405583513e-18,
    }, // ln(97/128)
    DD {
        hi: -0.26706278524904525,
        lo: 7.32891532732017e-18,
    }, // ln(98/128)
    DD {
        hi: -0.2569104137850272,
        lo: -2.502843296152504e-17,
    }, // ln(99/128)
    DD {
        hi: -0.24686007793152578,
        lo: -1.361743371748368e-17,
    }, // ln(100/128)
    DD {
        hi: -0.2369097470783577,
        lo: -1.9682402978398164e-18,
    }, // ln(101/128)
    DD {
        hi: -0.22705745063534608,
        lo: -9.551415762738488e-18,
    }, // ln(102/128)
    DD {
        hi: -0.2173012756899814,
        lo: -1.6168452453763015e-18,
    }, // ln(103/128)
    DD {
        hi: -0.2076393647782445,
        lo: -1.2053243216686129e-17,
    }, // ln(104/128)
    DD {
        hi: -0.1980699137620938,
        lo: -3.742843482461439e-18,
    }, // ln(105/128)
    DD {
        hi: -0.18859116980755003,
        lo: 7.432164219196925e-18,
    }, // ln(106/128)
    DD {
        hi: -0.179201429457711,
        lo: 1.0785017454858423e-17,
    }, // ln(107/128)
    DD {
        hi: -0.16989903679539747,
        lo: 4.868008764439071e-19,
    }, // ln(108/128)
    DD {
        hi: -0.16068238169047347,
        lo: 3.650183553047837e-18,
    }, // ln(109/128)
    DD {
        hi: -0.15154989812720093,
        lo: -5.1669593684615594e-18,
    }, // ln(110/128)
    DD {
        hi: -0.14250006260728304,
        lo: 9.926388234225749e-18,
    }, // ln(111/128)
    DD {
        hi: -0.13353139262452263,
        lo: 3.664457663660085e-18,
    }, // ln(112/128)
    DD {
        hi: -0.1246424452072766,
        lo: 5.808912678940971e-18,
    }, // ln(113/128)
    DD {
        hi: -0.1158318155251217,
        lo: -4.338484369808096e-18,
    }, // ln(114/128)
    DD {
        hi: -0.1070981355563671,
        lo: 1.73705104015906e-18,
    }, // ln(115/128)
    DD {
        hi: -0.09844007281325252,
        lo: 4.439009633675136e-18,
    }, // ln(116/128)
    DD {
        hi: -0.08985632912186105,
        lo: 6.273760163689594e-19,
    }, // ln(117/128)
    DD {
        hi: -0.0813456394539524,
        lo: -5.07707635593117e-18,
    }, // ln(118/128)
    DD {
        hi: -0.07290677080808779,
        lo: 6.306860257532778e-18,
    }, // ln(119/128)
    DD {
        hi: -0.06453852113757118,
        lo: 6.470486661692933e-18,
    }, // ln(120/128)
    DD {
        hi: -0.05623971832287608,
        lo: 3.2835149805605613e-18,
    }, // ln(121/128)
    DD {
        hi: -0.048009219186360606,
        lo: -1.4390903347292205e-18,
    }, // ln(122/128)
    DD {
        hi: -0.039845908547199674,
        lo: 3.129547680315208e-18,
    }, // ln(123/128)
    DD {
        hi: -0.0317486983145803,
        lo: -3.0382263084680858e-18,
    }, // ln(124/128)
    DD {
        hi: -0.023716526617316044,
        lo: 1.5774243488668215e-18,
    }, // ln(125/128)
    DD {
        hi: -0.015748356968139168,
        lo: -1.0021578630528974e-18,
    }, // ln(126/128)
    DD {
        hi: -0.007843177461025893,
        lo: -2.764708154124904e-19,
    }, // ln(127/128)
    DD { hi: 0.0, lo: 0.0 }, // ln(128/128)
    DD {
        hi: 0.007782140442054949,
        lo: -1.2819179123343845e-20,
    }, // ln(129/128)
    DD {
        hi: 0.015504186535965254,
        lo: -3.278321022892429e-19,
    }, // ln(130/128)
    DD {
        hi: 0.02316705928153438,
        lo: -1.1769544932063305e-18,
    }, // ln(131/128)
    DD {
        hi: 0.030771658666753687,
        lo: 1.0431732029005968e-18,
    }, // ln(132/128)
    DD {
        hi: 0.0383188643021366,
        lo: -2.357996157351286e-18,
    }, // ln(133/128)
    DD {
        hi: 0.0458095360312942,
        lo: 1.902959866474257e-18,
    }, // ln(134/128)
    DD {
        hi: 0.053244514518812285,
        lo: -1.665575816973663e-18,
    }, // ln(135/128)
    DD {
        hi: 0.06062462181643484,
        lo: 2.6424025938726934e-18,
    }, // ln(136/128)
    DD {
        hi: 0.06795066190850775,
        lo: -1.2802141240611733e-18,
    }, // ln(137/128)
    DD {
        hi: 0.07522342123758753,
        lo: -5.930604196293241e-18,
    }, // ln(138/128)
    DD {
        hi: 0.08244366921107459,
        lo: 5.700437773813987e-18,
    }, // ln(139/128)
    DD {
        hi: 0.08961215868968714,
        lo: -5.4268129336647135e-18,
    }, // ln(140/128)
    DD {
        hi: 0.09672962645855111,
        lo: -5.597397486289965e-19,
    }, // ln(141/128)
    DD {
        hi: 0.10379679368164356,
        lo: 5.47772415726659e-18,
    }, // ln(142/128)
    DD {
        hi: 0.11081436634029011,
        lo: 1.183748342825649e-18,
    }, // ln(143/128)
    DD {
        hi: 0.11778303565638346,
        lo: -1.1971685747593677e-18,
    }, // ln(144/128)
    DD {
        hi: 0.12470347850095724,
        lo: -4.6522609636496624e-18,
    }, // ln(145/128)
    DD {
        hi: 0.13157635778871926,
        lo: 1.1123000879729588e-17,
    }, // ln(146/128)
    DD {
        hi: 0.13840232285911913,
        lo: 4.447777301357527e-18,
    }, // ln(147/128)
    DD {
        hi: 0.1451820098444979,
        lo: 8.242418783022475e-18,
    }, // ln(148/128)
    DD {
        hi: 0.15191604202584197,
        lo: 6.4838631244022194e-18,
    }, // ln(149/128)
    DD {
        hi: 0.15860503017663857,
        lo: 1.1257003872182592e-17,
    }, // ln(150/128)
    DD {
        hi: 0.16524957289530717,
        lo: -1.0094935622322628e-17,
    }, // ln(151/128)
    DD {
        hi: 0.17185025692665923,
        lo: -6.0224538210113705e-18,
    }, // ln(152/128)
    DD {
        hi: 0.1784076574728183,
        lo: -1.2432553788701131e-17,
    }, // ln(153/128)
    DD {
        hi: 0.184922338494012,
        lo: 3.0236614153574064e-18,
    }, // ln(154/128)
    DD {
        hi: 0.19139485299962947,
        lo: -1.2129496905792884e-17,
    }, // ln(155/128)
    DD {
        hi: 0.19782574332991987,
        lo: 1.2821194372980142e-17,
    }, // ln(156/128)
    DD {
        hi: 0.2042155414286909,
        lo: 2.7338281018722773e-18,
    }, // ln(157/128)
    DD {
        hi: 0.21056476910734964,
        lo: -4.249405314729895e-18,
    }, // ln(158/128)
    DD {
        hi: 0.21687393830061436,
        lo: 4.551026193234283e-18,
    }, // ln(159/128)
    DD {
        hi: 0.22314355131420976,
        lo: -9.091270597324799e-18,
    }, // ln(160/128)
    DD {
        hi: 0.22937410106484582,
        lo: 9.927671823978025e-18,
    }, // ln(161/128)
    DD {
        hi: 0.2355660713127669,
        lo: -2.3943371495187355e-18,
    }, // ln(162/128)
    DD {
        hi: 0.24171993688714516,
        lo: 8.900990022166643e-18,
    }, // ln(163/128)
    DD {
        hi: 0.24783616390458127,
        lo: -1.2432209578702523e-17,
    }, // ln(164/128)
    DD {
        hi: 0.25391520998096345,
        lo: -8.048097394424201e-18,
    }, // ln(165/128)
    DD {
        hi: 0.25995752443692605,
        lo: 2.069806938978935e-17,
    }, // ln(166/128)
    DD {
        hi: 0.26596354849713794,
        lo: 5.3393802761314314e-18,
    }, // ln(167/128)
    DD {
        hi: 0.27193371548364176,
        lo: 7.83319637697442e-19,
    }, // ln(168/128)
    DD {
        hi: 0.2778684510034563,
        lo: -9.16018294909263e-19,
    }, // ln(169/128)
    DD {
        hi: 0.2837681731306446,
        lo: -2.032665581126656e-17,
    }, // ln(170/128)
    DD {
        hi: 0.28963329258304266,
        lo: 2.0535953219858174e-17,
    }, // ln(171/128)
    DD {
        hi: 0.2954642128938359,
        lo: -2.16461086040599e-17,
    }, // ln(172/128)
    DD {
        hi: 0.3012613305781618,
        lo: -9.048511144048564e-18,
    }, // ln(173/128)
    DD {
        hi: 0.3070250352949119,
        lo: -1.2319916200101964e-17,
    }, // ln(174/128)
    DD {
        hi: 0.3127557100038969,
        lo: -1.451808353098951e-17,
    }, // ln(175/128)
    DD {
        hi: 0.3184537311185346,
        lo: 2.7114779367326236e-17,
    }, // ln(176/128)
    DD {
        hi: 0.324119468654212,
        lo: -7.958214381893813e-18,
    }, // ln(177/128)
    DD {
        hi: 0.329753286372468,
        lo: 2.122020616196946e-18,
    }, // ln(178/128)
    DD {
        hi: 0.3353555419211378,
        lo: 1.834564437059473e-17,
    }, // ln(179/128)
    DD {
        hi: 0.3409265869705932,
        lo: 1.7467136443544747e-17,
    }, // ln(180/128)
    DD {
        hi: 0.34646676734620857,
        lo: 1.028583585496265e-17,
    }, // ln(181/128)
    DD {
        hi: 0.3519764231571782,
        lo: -1.2953893030191963e-17,
    }, // ln(182/128)
];

/// 2^(j/32) for j = 0..32 in double-double (generated with mpmath at 60 digits), for
/// [`exp_neg`].
const EXP2_J_OVER_32: [DD; 32] = [
    DD { hi: 1.0, lo: 0.0 }, // 2^(0/32)
    DD {
        hi: 1.0218971486541166,
        lo: 5.109225028973444e-17,
    }, // 2^(1/32)
    DD {
        hi: 1.0442737824274138,
        lo: 8.551889705537965e-17,
    }, // 2^(2/32)
    DD {
        hi: 1.0671404006768237,
        lo: -7.899853966841582e-17,
    }, // 2^(3/32)
    DD {
        hi: 1.0905077326652577,
        lo: -3.046782079812471e-17,
    }, // 2^(4/32)
    DD {
        hi: 1.1143867425958924,
        lo: 1.0410278456845571e-16,
    }, // 2^(5/32)
    DD {
        hi: 1.1387886347566916,
        lo: 8.912812676025408e-17,
    }, // 2^(6/32)
    DD {
        hi: 1.1637248587775775,
        lo: 3.8292048369240935e-17,
    }, // 2^(7/32)
    DD {
        hi: 1.189207115002721,
        lo: 3.982015231465646e-17,
    }, // 2^(8/32)
    DD {
        hi: 1.215247359980469,
        lo: -7.712630692681488e-17,
    }, // 2^(9/32)
    DD {
        hi: 1.241857812073484,
        lo: 4.658027591836937e-17,
    }, // 2^(10/32)
    DD {
        hi: 1.2690509571917332,
        lo: 2.667932131342186e-18,
    }, // 2^(11/32)
    DD {
        hi: 1.2968395546510096,
        lo: 2.5382502794888315e-17,
    }, // 2^(12/32)
    DD {
        hi: 1.3252366431597413,
        lo: -2.8587312100388614e-17,
    }, // 2^(13/32)
    DD {
        hi: 1.3542555469368927,
        lo: 7.70094837980299e-17,
    }, // 2^(14/32)
    DD {
        hi: 1.383909881963832,
        lo: -6.770511658794786e-17,
    }, // 2^(15/32)
    DD {
        hi: std::f64::consts::SQRT_2,
        lo: -9.667293313452913e-17,
    }, // 2^(16/32)
    DD {
        hi: 1.4451808069770467,
        lo: -3.0237581349939873e-17,
    }, // 2^(17/32)
    DD {
        hi: 1.4768261459394993,
        lo: -3.483994556892796e-17,
    }, // 2^(18/32)
    DD {
        hi: 1.5091644275934228,
        lo: -1.016455327754295e-16,
    }, // 2^(19/32)
    DD {
        hi: 1.5422108254079407,
        lo: 7.949834809697621e-17,
    }, // 2^(20/32)
    DD {
        hi: 1.5759808451078865,
        lo: -1.0136916471278304e-17,
    }, // 2^(21/32)
    DD {
        hi: 1.6104903319492543,
        lo: 2.4707192569797888e-17,
    }, // 2^(22/32)
    DD {
        hi: 1.645755478153965,
        lo: -1.0125679913674773e-16,
    }, // 2^(23/32)
    DD {
        hi: 1.681792830507429,
        lo: 8.199010020581497e-17,
    }, // 2^(24/32)
    DD {
        hi: 1.718619298122478,
        lo: -1.851380418263111e-17,
    }, // 2^(25/32)
    DD {
        hi: 1.7562521603732995,
        lo: 2.960140695448873e-17,
    }, // 2^(26/32)
    DD {
        hi: 1.7947090750031072,
        lo: 1.8227458427912087e-17,
    }, // 2^(27/32)
    DD {
        hi: 1.8340080864093424,
        lo: 3.283107224245627e-17,
    }, // 2^(28/32)
    DD {
        hi: 1.8741676341103,
        lo: -6.122763413004143e-17,
    }, // 2^(29/32)
    DD {
        hi: 1.9152065613971474,
        lo: -1.0619946056195963e-16,
    }, // 2^(30/32)
    DD {
        hi: 1.9571441241754002,
        lo: 8.960767791036668e-17,
    }, // 2^(31/32)
];

/// ln 2 / 32 in three parts: the high part has 24 trailing zero bits (0x3F962E42_FE000000),
/// so n times it is exact for |n| < 2^24.
const LN2_32_HI: f64 = 0.021660849335603416;
const LN2_32_MID: f64 = 5.689487495325457e-11;
const LN2_32_LO: f64 = -1.252705032975053e-27;
/// 32 / ln 2.
const INV_LN2_32: f64 = 46.16624130844683;

/// `(e^-y, e^-y - 1)` for a double-double `y >= 0`, both as double-double with relative
/// error below 2^-59; for y < 1/2 the second is accurate to 2^-59 of itself (so it keeps its
/// accuracy for tiny y), beyond it is formed as e^-y - 1 (absolute error 2^-59).
///
/// Method (Tang, ACM TOMS 15 (1989) 144): -y = n ln2/32 + r with n the nearest integer and
/// |r| <= ln2/64 (r formed in double-double from a three-part ln 2/32), e^r - 1 by its Taylor
/// series to r^9 (r exact, the rest in double: 2^-60 relative at most), and
/// e^-y = 2^(n div 32) 2^((n mod 32)/32) (1 + (e^r - 1)) from a double-double table.
/// For y > 746 (e^-y below half the least subnormal) returns (0, -1); NaN propagates.
#[inline(always)]
pub fn exp_neg(y: DD) -> (DD, DD) {
    if y.hi > 746.0 {
        return (DD::ZERO, DD::from_f64(-1.0));
    }
    if y.hi.is_nan() {
        return (DD::from_f64(f64::NAN), DD::from_f64(f64::NAN));
    }
    const SHIFTER: f64 = 6755399441055744.0; // 1.5 * 2^52
    let z = -y.hi;
    let n = (z * INV_LN2_32 + SHIFTER) - SHIFTER; // in [-34443, 0]
    // z - n HI is exact (n HI is exact and within a factor 2 of z, or n = 0)
    let r_hi = z - n * LN2_32_HI;
    // n MID (below 1.8e-6) rounded costs 2^-72; the sum is kept exactly
    let (s, e) = two_sum(r_hi, -(n * LN2_32_MID));
    let r = DD::new_fast(s, e - n * LN2_32_LO - y.lo);
    // e^r - 1 = r + r²/2 + r³ (1/6 + r/24 + ...); e^(r.hi + r.lo) - 1 ≈ (e^r.hi - 1) + r.lo (1 + r.hi)
    // (r²/2 rounded: 2^-60 of r at most)
    let x = r.hi;
    let x2 = x * x;
    let tail = x
        * x2
        * (1.0 / 6.0
            + x * (1.0 / 24.0
                + x * (1.0 / 120.0
                    + x * (1.0 / 720.0
                        + x * (1.0 / 5040.0 + x * (1.0 / 40320.0 + x * (1.0 / 362880.0)))))));
    let pm1 = DD::new_fast(x, r.lo * (1.0 + x)).add_f64(0.5 * x2 + tail);
    if n == 0.0 {
        return (pm1.add_f64(1.0), pm1);
    }
    let ni = n as i64;
    let j = ni.rem_euclid(32) as usize;
    let k = ni.div_euclid(32); // in [-1077, 0]
    let t = EXP2_J_OVER_32[j];
    // 2^k, in two factors where it would be subnormal (e^-y below 2^-1000: y > 693)
    let (scale, tiny) = if k >= -1000 {
        (f64::from_bits(((k + 1023) as u64) << 52), 1.0)
    } else {
        (
            f64::from_bits(((k + 600 + 1023) as u64) << 52),
            2f64.powi(-600),
        )
    };
    if y.hi < 0.5 {
        // e^-y - 1 = (T/2 - 1) + (T/2) p (here k = -1, T/2 - 1 exact by Sterbenz): the product
        // exactly, since the sum cancels by up to a factor 3 and is wanted to 2^-60 of itself
        let th = t.scale(scale);
        let (tp, tpe) = two_prod(th.hi, pm1.hi);
        let tpe = tpe + (th.lo * pm1.hi + th.hi * pm1.lo);
        let (a, ae) = two_sum(th.hi - 1.0, tp);
        let a = DD::new_fast(a, ae + tpe + th.lo);
        return (a.add_f64(1.0), a);
    }
    // T (1 + p): T.hi p.hi (below 0.011 T) rounded costs 2^-60 of e^-y
    let tp = t.hi * pm1.hi + (t.lo * pm1.hi + t.hi * pm1.lo);
    let (hh, hl) = fast_two_sum(t.hi, tp);
    let h = DD {
        hi: hh * scale,
        lo: (hl + t.lo) * scale,
    };
    let h = if tiny == 1.0 {
        h
    } else {
        DD::from_f64(h.hi * tiny)
    };
    (h, h.add_f64(-1.0))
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
    fn fine_log_agrees_with_full_log_to_77_bits() {
        let mut x = 1e-300;
        while x < 1e3 {
            let full = DD::ln_f64(x);
            let d = full.sub(DD::ln_f64_fine(x)).to_f64().abs();
            assert!(
                d < 2f64.powi(-77) * full.hi.abs().max(1.0),
                "x={x:e}: {d:e}"
            );
            x *= 1.000173;
        }
    }

    #[test]
    fn exp_neg_matches_ln_round_trip() {
        // ln(e^-y) + y must vanish to 2^-58 of min(y, 1): relative accuracy of e^-y, and of
        // e^-y - 1 below y = 1/2 (ln_f64 itself is good to 2^-103)
        let mut y = 1e-12;
        while y < 650.0 {
            for lo in [0.0, y * 1e-17] {
                let yd = DD::new(y, lo);
                let (h, a) = exp_neg(yd);
                let d = DD::ln_f64(h.hi).add_f64(h.lo / h.hi).add(yd).to_f64().abs();
                assert!(d < 2f64.powi(-58) * y.min(1.0), "y={y:e}: {d:e}");
                assert!(a.sub(h.add_f64(-1.0)).to_f64().abs() <= 1e-30);
            }
            y *= 1.0123;
        }
    }

    #[test]
    fn exp_neg_reaches_the_subnormals() {
        for y in [693.0, 700.0, 708.5, 720.25, 740.0, 745.0] {
            let h = exp_neg(DD::from_f64(y)).0.to_f64();
            let want = (-y).exp();
            assert!(
                (h - want).abs() <= want * 2.0 * f64::EPSILON + f64::from_bits(1),
                "y={y}"
            );
        }
        assert_eq!(exp_neg(DD::from_f64(800.0)).0.to_f64(), 0.0);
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
