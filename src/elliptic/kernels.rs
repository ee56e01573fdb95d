//! Not part of the public API (hidden from the docs), for the crate's examples that measure
//! the fast path's floor.
//!
//! sin and cos on |x| <= π/4 of a double-double argument, returning double-double.
//!
//! Method: the minimax polynomials of FDLIBM's `__kernel_sin` / `__kernel_cos`
//! (Sun Microsystems 1993, as carried by musl and the Rust `libm` crate: k_sin.c, k_cos.c),
//! degree 13 and 14, whose approximation error on |x| <= π/4 is below 2^-58 (sin) and
//! 2^-60 (cos) relative. Unlike FDLIBM we do not round the final sum: the leading term
//! (`x`, resp. `1 - x²/2` split exactly with TwoProd) is returned as the high part and the
//! polynomial tail as the low part, so the caller can finish the computation with a single
//! rounding. Accuracy of `hi + lo`: about 2^-58 relative (measured in the tests below against
//! `f64::sin`/`f64::cos` only to the precision those provide; the elliptic reference data
//! check it to 30 digits through sn and cn at m = 0).

// The constants are written as FDLIBM prints them (20 digits) so they can be checked
// against the source; each rounds to the bit pattern in its comment.
#![allow(clippy::excessive_precision)]

use super::dd::{DD, fast_two_sum, two_prod, two_sum};

const S1: f64 = -1.66666666666666324348e-01; // 0xBFC55555_55555549
const S2: f64 = 8.33333333332248946124e-03; // 0x3F811111_1110F8A6
const S3: f64 = -1.98412698298579493134e-04; // 0xBF2A01A0_19C161D5
const S4: f64 = 2.75573137070700676789e-06; // 0x3EC71DE3_57B1FE7D
const S5: f64 = -2.50507602534068634195e-08; // 0xBE5AE5E6_8A2B9CEB
const S6: f64 = 1.58969099521155010221e-10; // 0x3DE5D93A_5ACFD57C

const C1: f64 = 4.16666666666666019037e-02; // 0x3FA55555_5555554C
const C2: f64 = -1.38888888888741095749e-03; // 0xBF56C16C_16C15177
const C3: f64 = 2.48015872894767294178e-05; // 0x3EFA01A0_19CB1590
const C4: f64 = -2.75573143513906633035e-07; // 0xBE927E4F_809C52AD
const C5: f64 = 2.08757232129817482790e-09; // 0x3E21EE9E_BDB4B1C4
const C6: f64 = -1.13596475577881948265e-11; // 0xBDA8FAE9_BE8838D4

/// `sin(x.hi + x.lo)` for `|x| <= π/4` as a double-double (relative error about 2^-58).
#[inline(always)]
pub fn sin_dd(x: DD) -> DD {
    let z = x.hi * x.hi;
    let v = z * x.hi;
    let r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    // sin(x + y) = x + y cos x + (sin x - x), with cos x ≈ 1 - z/2 for the tiny y
    let tail = v * (S1 + z * r) + x.lo * (1.0 - 0.5 * z);
    let (h, l) = fast_two_sum(x.hi, tail);
    DD { hi: h, lo: l }
}

/// `cos(x.hi + x.lo)` for `|x| <= π/4` as a double-double (absolute error about 2^-60).
#[inline(always)]
pub fn cos_dd(x: DD) -> DD {
    let (z, zl) = two_prod(x.hi, x.hi);
    let r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let (w, we) = two_sum(1.0, -0.5 * z);
    // cos(x + y) = cos x - y sin x, sin x ≈ x for the tiny y
    let tail = we - 0.5 * zl + z * r - x.hi * x.lo;
    let (h, l) = fast_two_sum(w, tail);
    DD { hi: h, lo: l }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_agree_with_std_to_one_ulp() {
        let mut x = -0.785;
        while x < 0.785 {
            let s = sin_dd(DD::from_f64(x)).to_f64();
            let c = cos_dd(DD::from_f64(x)).to_f64();
            assert!(
                (s - x.sin()).abs() <= f64::EPSILON * x.sin().abs(),
                "sin {x}"
            );
            assert!((c - x.cos()).abs() <= f64::EPSILON, "cos {x}");
            x += 0.0137;
        }
    }
}
