//! Not part of the public API: the deterministic arguments of the crate's timing runs
//! (`elliptic-report`), benchmarks, sweeps and tests, one stream shared by all of them so
//! that their figures refer to the same points.
//!
//! The bulk arguments ([`bench_inputs`]) are like the reference bulk; the extended ones
//! ([`extended_bench_inputs`]) like the extended reference data, one set per region.

use num_complex::Complex64;

use super::complete_k_from_m1;
use super::parameter::Parameter;

/// One timing/benchmark argument.
#[derive(Clone, Copy, Debug)]
pub struct BenchPoint {
    pub u: f64,
    pub param: Parameter,
}

/// A deterministic stream of doubles uniform in [0, 1) (SplitMix64, 53 bits), from `seed`.
pub fn unit_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut state = 0x9e37_79b9_7f4a_7c15u64.wrapping_add(seed);
    move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` deterministic pseudo-random arguments like the reference bulk: u log-uniform in
/// [1e-3, 30]; m uniform in [0, 1) for even indices, 1 - m log-uniform in [1e-12, 1] for odd
/// (given as m1).
pub fn bench_inputs(n: usize) -> Vec<BenchPoint> {
    let mut next = unit_stream(0);
    (0..n)
        .map(|i| {
            let u = 10f64.powf(-3.0 + next() * (30f64.log10() + 3.0));
            let param = if i % 2 == 0 {
                Parameter::from_m_unchecked(next())
            } else {
                Parameter::from_m1_unchecked(10f64.powf(-12.0 * next()))
            };
            BenchPoint { u, param }
        })
        .collect()
}

/// The regions of the extended timing arguments, one per region of the extended table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExtendedRegion {
    /// Real u, m < 0.
    NegativeM,
    /// Real u, m > 1.
    AboveOne,
    /// Complex z in the strip |y| < K', 0 <= m <= 1.
    Strip,
    /// Complex z near the poles 2nK + iK' and the zeros of sn, cn, dn, 0 <= m <= 1.
    PolesAndZeros,
    /// Complex z with K' < |y| < 3K', 0 <= m <= 1.
    BeyondStrip,
}

/// One extended timing/benchmark argument: z = x + iy (y = 0 for real u) and the parameter.
#[derive(Clone, Copy, Debug)]
pub struct ExtendedPoint {
    pub z: Complex64,
    pub param: Parameter,
}

/// The value at `r` in [0, 1) of the log-uniform map onto [lo, hi].
fn log_uniform(r: f64, lo: f64, hi: f64) -> f64 {
    (lo.ln() + r * (hi.ln() - lo.ln())).exp()
}

/// `n` deterministic pseudo-random arguments in `region`, like the extended reference data
/// (`tests/data/elliptic_extended.py`), half of them (odd indices) with the parameter given
/// as m1.
///
/// Real u ([`ExtendedRegion::NegativeM`], [`ExtendedRegion::AboveOne`]): u as in
/// [`bench_inputs`]; m = -t or 1 + t with t log-uniform in [1e-3, 1e6] (given as m1: 1 + t
/// or -t). Complex z, m as in [`bench_inputs`]: in the strip, x as u and y uniform in
/// (-0.98 K', 0.98 K'); near poles and zeros, in turn near iK', 2K + iK' and the zeros 2K
/// (sn), K (cn), K + iK' (dn), offsets log-uniform in [1e-12, 1e-3] of either sign; beyond
/// the strip, as the reference rows: m uniform in [0.05, 1) or m1 log-uniform in [1e-8, 1],
/// x uniform in (-4K, 4K) at least K/8 from the lines x = 2nK, |y| uniform in
/// (1.02 K', 2.98 K').
pub fn extended_bench_inputs(region: ExtendedRegion, n: usize) -> Vec<ExtendedPoint> {
    use ExtendedRegion::*;
    let mut next = unit_stream(11 + region as u64);
    let bulk_param = |i: usize, r: f64| {
        if i.is_multiple_of(2) {
            Parameter::from_m_unchecked(r)
        } else {
            Parameter::from_m1_unchecked(log_uniform(r, 1e-12, 1.0))
        }
    };
    (0..n)
        .map(|i| {
            let (x, y, param) = match region {
                NegativeM | AboveOne => {
                    let u = log_uniform(next(), 1e-3, 30.0);
                    let t = log_uniform(next(), 1e-3, 1e6);
                    let param = match (region == NegativeM, i.is_multiple_of(2)) {
                        (true, true) => Parameter::from_m_unchecked(-t),
                        (true, false) => Parameter::from_m1_unchecked(1.0 + t),
                        (false, true) => Parameter::from_m_unchecked(1.0 + t),
                        (false, false) => Parameter::from_m1_unchecked(-t),
                    };
                    (u, 0.0, param)
                }
                Strip => {
                    let u = log_uniform(next(), 1e-3, 30.0);
                    let param = bulk_param(i, next());
                    let kp = complete_k_from_m1(param.m());
                    (u, (2.0 * next() - 1.0) * 0.98 * kp, param)
                }
                PolesAndZeros => {
                    let param = bulk_param(i, next());
                    let (k, kp) = (
                        complete_k_from_m1(param.m1()),
                        complete_k_from_m1(param.m()),
                    );
                    let e = log_uniform(next(), 1e-12, 1e-3);
                    let se = if next() < 0.5 { -e } else { e };
                    let (x, y) = match i % 5 {
                        0 => (se, kp * (1.0 - e)),
                        1 => (2.0 * k + se, kp * (1.0 - e)),
                        2 => (2.0 * k * (1.0 + se), se),
                        3 => (k * (1.0 + se), e),
                        _ => (k + se, kp - e),
                    };
                    (x, y, param)
                }
                BeyondStrip => {
                    let param = if i.is_multiple_of(2) {
                        Parameter::from_m_unchecked(0.05 + 0.95 * next())
                    } else {
                        Parameter::from_m1_unchecked(log_uniform(next(), 1e-8, 1.0))
                    };
                    let (k, kp) = (
                        complete_k_from_m1(param.m1()),
                        complete_k_from_m1(param.m()),
                    );
                    let x = loop {
                        let x = (8.0 * next() - 4.0) * k;
                        let t = x / (2.0 * k);
                        if (t - t.round()).abs() >= 1.0 / 16.0 {
                            break x;
                        }
                    };
                    let sign = if next() < 0.5 { -1.0 } else { 1.0 };
                    (x, sign * (1.02 + 1.96 * next()) * kp, param)
                }
            };
            ExtendedPoint {
                z: Complex64::new(x, y),
                param,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extended_inputs_are_finite_and_in_their_regions() {
        use ExtendedRegion::*;
        for region in [NegativeM, AboveOne, Strip, PolesAndZeros, BeyondStrip] {
            let pts = extended_bench_inputs(region, 1024);
            assert_eq!(pts.len(), 1024);
            for p in &pts {
                let (m, m1) = (p.param.m(), p.param.m1());
                assert!(p.z.re.is_finite() && p.z.im.is_finite(), "{region:?} {p:?}");
                let kp = complete_k_from_m1(m);
                match region {
                    NegativeM => assert!(m < 0.0 && p.z.im == 0.0, "{p:?}"),
                    AboveOne => assert!(m > 1.0 && p.z.im == 0.0, "{p:?}"),
                    Strip => assert!((0.0..1.0).contains(&m) && p.z.im.abs() < kp, "{p:?}"),
                    PolesAndZeros => assert!((0.0..1.0).contains(&m) && m1 > 0.0, "{p:?}"),
                    BeyondStrip => {
                        let y = p.z.im.abs();
                        assert!(y > kp && y < 3.0 * kp, "{p:?}");
                    }
                }
            }
        }
        // the poles and zeros are approached to within 1e-3 (relative)
        let pz = extended_bench_inputs(PolesAndZeros, 5);
        let p = pz[0].param;
        let kp = complete_k_from_m1(p.m());
        assert!(pz[0].z.re.abs() <= 1e-3 && (pz[0].z.im / kp - 1.0).abs() <= 1e-3);
    }
}
