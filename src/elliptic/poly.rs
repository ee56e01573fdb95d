//! Evaluation of the generated piecewise tables (`tables.rs`) on x in [0, 1/2].
//!
//! Sixteen intervals of width 1/32; on interval i the table holds the polynomial in
//! t = x - (2i+1)/64 (a dyadic centre, so t is exact for i >= 1 by Sterbenz' lemma and
//! within 2^-59 absolute for i = 0). Horner in double precision for t^1 and up, then the
//! constant term added as a double-double and the sum's rounding error kept: the result
//! `(hi, lo)` carries about 2^-56 relative accuracy (truncation error of the fit: 2^-64).

use super::dd::{DD, fast_two_sum, mad};

/// Index of the interval holding x (x in [0, 1/2]; 1/2 itself goes to the last one).
#[inline(always)]
fn locate(x: f64) -> (usize, f64) {
    let i = ((x * 32.0) as usize).min(15);
    let c = (2 * i + 1) as f64 * (1.0 / 64.0);
    (i, x - c)
}

/// Value of table `tab` at `x` in [0, 1/2] as a double-double `hi + lo`.
///
/// The part t·P(t) beyond the constant term is evaluated by Estrin's scheme (pairs
/// c_{2i+1} + c_{2i+2} t, then combined with t², t⁴, t⁸), which halves the dependency chain
/// of Horner's rule; with |t| <= 1/64 every level adds terms of decreasing size, so the
/// rounding error stays at Horner's level.
#[inline(always)]
pub fn eval<const N: usize>(tab: &[[[f64; 2]; N]; 16], x: f64) -> DD {
    let (i, t) = locate(x);
    let c = &tab[i];
    let mut a = [0.0f64; 16];
    let n = N - 1;
    for j in 0..n {
        a[j] = c[j + 1][0];
    }
    let mut len = n;
    let mut tp = t;
    while len > 1 {
        let half = len.div_ceil(2);
        for j in 0..half {
            let hi = if 2 * j + 1 < len { a[2 * j + 1] } else { 0.0 };
            a[j] = mad(hi, tp, a[2 * j]);
        }
        len = half;
        tp *= tp;
    }
    let tail = mad(a[0], t, c[0][1]);
    let (hi, lo) = fast_two_sum(c[0][0], tail);
    DD { hi, lo }
}
