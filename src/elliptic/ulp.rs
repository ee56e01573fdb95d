//! Not part of the public API (hidden from the docs), for the crate's tests and reports.
//!
//! The error measure of the elliptic module, as issue 3 states it: error in ulps of the true
//! value, except where the true value is within 1e-8 of zero, where the absolute error is
//! counted in ulps of 1 (2^-52). For complex values (`ulp_error_complex`) the same measure
//! normwise: |computed - true| in ulps of |true|, in ulps of 1 where |true| < 1e-8.

use super::dd::DD;

/// Below this magnitude the true value counts as "at a zero": absolute error in ulps of 1.
pub const NEAR_ZERO: f64 = 1e-8;

/// Unit in the last place of a finite nonzero double (2^(exponent - 52); subnormals 2^-1074).
pub fn ulp_of(x: f64) -> f64 {
    let x = x.abs();
    if x == 0.0 || !x.is_finite() {
        return f64::MIN_POSITIVE * f64::EPSILON;
    }
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32;
    if e == 0 {
        return f64::from_bits(1);
    }
    // 2^(e - 1023 - 52)
    let p = e - 1023 - 52;
    if p >= -1022 {
        f64::from_bits(((p + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (p + 1074))
    }
}

/// Error of `computed` against the true value `truth` (double-double), in the measure above.
/// NaN against NaN and equal infinities count 0; any other mismatch of kind counts +inf.
pub fn ulp_error(computed: f64, truth: DD) -> f64 {
    if truth.hi.is_nan() {
        return if computed.is_nan() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if truth.hi.is_infinite() {
        return if computed == truth.hi {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if !computed.is_finite() {
        return f64::INFINITY;
    }
    let diff = DD::from_f64(computed).sub(truth).to_f64().abs();
    if truth.hi.abs() < NEAR_ZERO {
        diff / f64::EPSILON
    } else {
        diff / ulp_of(truth.hi)
    }
}

/// Error of a complex `computed` against the true value `re + i im` (each double-double),
/// normwise: |computed - truth| in ulps of |truth|, or, where |truth| < [`NEAR_ZERO`], in
/// ulps of 1 (2^-52) — the convention of [`ulp_error`], with the modulus in place of the
/// absolute value. For a real truth and a real computed value (both imaginary parts zero)
/// it is exactly [`ulp_error`]. A small component is thus measured against the modulus, not
/// against itself (the componentwise error of a tiny real part can be large while the
/// normwise error is small). NaN in the truth: 0 if `computed` has a NaN part, +inf
/// otherwise; an infinite truth counts 0 only if `computed` equals it; any other
/// non-finite `computed` counts +inf.
pub fn ulp_error_complex(computed: num_complex::Complex64, re: DD, im: DD) -> f64 {
    if re.hi.is_nan() || im.hi.is_nan() {
        return if computed.re.is_nan() || computed.im.is_nan() {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if re.hi.is_infinite() || im.hi.is_infinite() {
        return if computed.re == re.hi && computed.im == im.hi {
            0.0
        } else {
            f64::INFINITY
        };
    }
    if !computed.re.is_finite() || !computed.im.is_finite() {
        return f64::INFINITY;
    }
    let dre = DD::from_f64(computed.re).sub(re).to_f64();
    let dim = DD::from_f64(computed.im).sub(im).to_f64();
    let diff = dre.hypot(dim);
    let modulus = re.hi.hypot(im.hi);
    if modulus < NEAR_ZERO {
        diff / f64::EPSILON
    } else {
        diff / ulp_of(modulus)
    }
}

/// Parses a decimal number (as written by the reference generator, up to 40 significant
/// digits, `inf`, `-inf`, `NaN`) to double-double; the low part is exact to about 2^-100
/// relative for magnitudes above 1e-250 and zero below.
pub fn parse_dd(s: &str) -> Option<DD> {
    let s = s.trim();
    match s {
        "inf" | "+inf" => return Some(DD::from_f64(f64::INFINITY)),
        "-inf" => return Some(DD::from_f64(f64::NEG_INFINITY)),
        "NaN" | "nan" => return Some(DD::from_f64(f64::NAN)),
        _ => {}
    }
    let hi: f64 = s.parse().ok()?;
    if hi == 0.0 || hi.abs() < 1e-250 || !hi.is_finite() {
        return Some(DD::from_f64(hi));
    }
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s.strip_prefix('+').unwrap_or(s)),
    };
    let (mant, exp) = match body.find(['e', 'E']) {
        Some(i) => (&body[..i], body[i + 1..].parse::<i32>().ok()?),
        None => (body, 0),
    };
    let (int_part, frac_part) = match mant.find('.') {
        Some(i) => (&mant[..i], &mant[i + 1..]),
        None => (mant, ""),
    };
    let digits: String = format!("{int_part}{frac_part}");
    let digits = digits.trim_start_matches('0');
    let exp10 = exp - frac_part.len() as i32;
    // value = digits * 10^exp10, digits as a double-double from 18-digit chunks
    let mut acc = DD::ZERO;
    let mut rest = digits;
    let mut exp10 = exp10;
    if rest.len() > 36 {
        exp10 += (rest.len() - 36) as i32;
        rest = &rest[..36];
    }
    let mut first = true;
    while !rest.is_empty() {
        let n = rest.len().min(18);
        let chunk: u64 = rest[..n].parse().ok()?;
        if !first {
            acc = acc.mul(DD::from_f64(10f64.powi(n as i32)));
        }
        first = false;
        let c = DD::new((chunk >> 32 << 32) as f64, (chunk & 0xffff_ffff) as f64);
        acc = acc.add(c);
        rest = &rest[n..];
    }
    let v = acc.mul(pow10_dd(exp10));
    let lo = v.sub(DD::from_f64(hi.abs())).to_f64();
    let out = DD::new(hi.abs(), lo);
    Some(if neg { out.neg() } else { out })
}

/// 10^e in double-double by binary powering (relative error below 2^-100 for |e| <= 400,
/// scaled to avoid underflow of the low parts).
fn pow10_dd(e: i32) -> DD {
    let base = if e >= 0 {
        DD::from_f64(10.0)
    } else {
        DD::new(0.1, -5.551115123125783e-18)
    };
    let mut n = e.unsigned_abs();
    let mut result = DD::ONE;
    let mut b = base;
    while n > 0 {
        if n & 1 == 1 {
            result = result.mul(b);
        }
        b = b.sqr();
        n >>= 1;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_keeps_digits_beyond_double() {
        // 0.1 = 0.1000000000000000055511151231257827 in binary; the decimal 0.1 is below
        let d = parse_dd("0.1").unwrap();
        assert_eq!(d.hi, 0.1);
        assert!((d.lo + 5.551115123125783e-18).abs() < 1e-33);
        let s = "1.86324970119722457072550548605255329e-2";
        let d = parse_dd(s).unwrap();
        assert_eq!(d.hi, s.parse::<f64>().unwrap());
        assert!(d.lo.abs() <= 0.5 * ulp_of(d.hi) && d.lo != 0.0);
    }

    #[test]
    fn complex_measure_is_normwise_and_reduces_to_the_real_one() {
        use num_complex::Complex64;
        let t = DD::from_f64(1.5);
        let c = 1.5 + 3.0 * f64::EPSILON;
        assert_eq!(
            ulp_error_complex(Complex64::new(c, 0.0), t, DD::ZERO),
            ulp_error(c, t)
        );
        // a tiny imaginary part wrong by 1e-20 costs little against a modulus of 1.5
        let e = ulp_error_complex(Complex64::new(1.5, 1e-20), t, DD::from_f64(2e-20));
        assert!(e < 1e-3);
        // near zero: ulps of 1
        let e = ulp_error_complex(Complex64::new(3e-20, 4e-20), DD::ZERO, DD::ZERO);
        assert_eq!(e, 5e-20 / f64::EPSILON);
        let nan = DD::from_f64(f64::NAN);
        assert_eq!(
            ulp_error_complex(Complex64::new(f64::NAN, 0.0), nan, nan),
            0.0
        );
        assert_eq!(
            ulp_error_complex(Complex64::new(f64::NAN, 0.0), t, t),
            f64::INFINITY
        );
    }

    #[test]
    fn near_zero_counts_absolute() {
        assert_eq!(ulp_error(0.0, DD::from_f64(1e-20)), 1e-20 / f64::EPSILON);
        assert_eq!(ulp_error(1.0 + f64::EPSILON, DD::ONE), 1.0);
    }
}
