//! Evaluation of the generated piecewise tables (`tables.rs`) on x in [0, 1/2].
//!
//! Sixteen intervals of width 1/32; on interval i the table holds the polynomial in
//! t = x - (2i+1)/64 (a dyadic centre, so t is exact for i >= 1 by Sterbenz' lemma and
//! within 2^-59 absolute for i = 0). Horner in double precision for t^1 and up, then the
//! constant term added as a double-double and the sum's rounding error kept: the result
//! `(hi, lo)` carries about 2^-56 relative accuracy (truncation error of the fit: 2^-64).

use super::dd::{DD, fast_two_sum};

/// Index of the interval holding x (x in [0, 1/2]; 1/2 itself goes to the last one).
#[inline(always)]
fn locate(x: f64) -> (usize, f64) {
    let i = ((x * 32.0) as usize).min(15);
    let c = (2 * i + 1) as f64 * (1.0 / 64.0);
    (i, x - c)
}

/// Value of table `tab` at `x` in [0, 1/2] as a double-double `hi + lo`.
#[inline(always)]
pub fn eval<const N: usize>(tab: &[[[f64; 2]; N]; 16], x: f64) -> DD {
    let (i, t) = locate(x);
    let c = &tab[i];
    let mut p = c[N - 1][0];
    let mut j = N - 1;
    while j > 1 {
        j -= 1;
        p = p.mul_add(t, c[j][0]);
    }
    let tail = p.mul_add(t, c[0][1]);
    let (hi, lo) = fast_two_sum(c[0][0], tail);
    DD { hi, lo }
}
