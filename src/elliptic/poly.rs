//! Evaluation of the generated piecewise tables (`tables.rs`) on x in [0, 1/2].
//!
//! Sixteen intervals of width 1/32; on interval i the table holds the polynomial in
//! t = x - (2i+1)/64 (a dyadic centre, so t is exact for i >= 1 by Sterbenz' lemma and
//! within 2^-59 absolute for i = 0). Horner in double precision for t^1 and up, then the
//! constant term added as a double-double and the sum's rounding error kept: the result
//! `(hi, lo)` carries about 2^-56 relative accuracy (truncation error of the fit: 2^-64).

use super::dd::{DD, fast_two_sum, mad, two_sum};

/// Index of the interval holding x (x in [0, 1/2]; 1/2 itself goes to the last one).
#[inline(always)]
fn locate(x: f64) -> (usize, f64) {
    let i = ((x * 32.0) as usize).min(15);
    let c = (2 * i + 1) as f64 * (1.0 / 64.0);
    (i, x - c)
}

/// a[0] + a[1] t + ... + a[n-1] t^(n-1) by Estrin's scheme (pairs a_{2j} + a_{2j+1} t, then
/// combined with t², t⁴, t⁸, …), in place on the buffer; with |t| <= 1/64 every level adds
/// terms of decreasing size, so the rounding error stays at Horner's level while the
/// dependency chain is halved.
#[inline(always)]
pub fn estrin(a: &mut [f64; 16], n: usize, t: f64) -> f64 {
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
    a[0]
}

/// Value of table `tab` at `x` in [0, 1/2] as a double-double `hi + lo`.
///
/// The part t·P(t) beyond the constant term is evaluated by Estrin's scheme ([`estrin`]).
#[inline(always)]
pub fn eval<const N: usize>(tab: &[[[f64; 2]; N]; 16], x: f64) -> DD {
    let (i, t) = locate(x);
    let c = &tab[i];
    let mut a = [0.0f64; 16];
    let n = N - 1;
    for j in 0..n {
        a[j] = c[j + 1][0];
    }
    let tail = mad(estrin(&mut a, n, t), t, c[0][1]);
    let (hi, lo) = fast_two_sum(c[0][0], tail);
    DD { hi, lo }
}

/// Value of table `tab` at `x` in [0, 1/2] to about 2^-76 relative (as far as the fit
/// allows): the terms of degree 0 to 3 by Horner in double-double, the rest (below 2^-24
/// relative, so its double rounding stays below 2^-77) by Estrin in double.
#[inline(always)]
pub fn eval_fine<const N: usize>(tab: &[[[f64; 2]; N]; 16], x: f64) -> DD {
    let (i, t) = locate(x);
    let c = &tab[i];
    // t = x - c_i is exact except on the first interval (no Sterbenz there): keep its error
    let t_err = if i == 0 {
        two_sum(x, -(1.0 / 64.0)).1
    } else {
        0.0
    };
    let mut a = [0.0f64; 16];
    let n = N - 4;
    for j in 0..n {
        a[j] = c[j + 4][0];
    }
    let a0 = estrin(&mut a, n, t);
    let dd = |j: usize| DD {
        hi: c[j][0],
        lo: c[j][1],
    };
    // |t c_{j+1}| <= |c_j|/2 for these tables (|t| <= 1/64, coefficient ratios below 16):
    // no cancellation, Dekker's add is exact enough
    let mut acc = dd(3).add_f64(t * a0);
    acc = dd(2).add_same_sign(acc.mul_f64(t));
    acc = dd(1).add_same_sign(acc.mul_f64(t));
    // first-order correction P'(t) t_err
    let slope = c[1][0] + t * (2.0 * c[2][0] + t * (3.0 * c[3][0] + 4.0 * t * c[4][0]));
    dd(0).add_same_sign(acc.mul_f64(t)).add_f64(slope * t_err)
}
