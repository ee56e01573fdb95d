//! What Fukushima's duplication costs and how accurate it is in plain double, measured as the
//! evidence for the choice of the fast tier's method (issue 13): T. Fukushima, "Precise and
//! fast computation of Jacobian elliptic functions by conditional duplication", Numer. Math.
//! 123 (2013) 585-605. Its easiest part only — 0 <= u <= K/2 (no reduction, no complement
//! K - u), K given — is done here: the Maclaurin series of a = 1 - cn and b = 1 - dn at
//! u0 = u 2^-n <= 1/16 (the coefficients of `gen_series.py`, to u^14), then n doublings on
//! the complements (DLMF 22.8 with s² = a(2 - a), c = 1 - a, d = 1 - b):
//! 1 - cn(2u) = 2 s² d²/(1 - m s⁴), 1 - dn(2u) = 2 m s² c²/(1 - m s⁴), 1 - m s⁴ = d² + m s² c²,
//! and once a or b exceeds 1/2 the values themselves ("conditional"):
//! cn(2u) = (c⁴ - m1 s⁴)/(1 - m s⁴), dn(2u) = (d⁴ + m m1 s⁴)/(1 - m s⁴); finally sn = sqrt(s²).
//!
//! Prints the largest errors against the accurate tier (<= 1 ulp; its rounded value, so the
//! errors come out near whole ulps) on random points and the time per call beside `f64::sin`
//! and the fast tier on the same points. On the machine of this repository (2026-12-18,
//! 100 000 points per parameter range, a loaded 2-core machine): sn 4 ulp at u = 0.25 (three
//! doublings: each adds one to three ulp of relative error to a, which sn carries at half),
//! cn 8 and dn 7 ulp for m1 uniform, cn and dn 103 ulp for m1 near 1e-12 near u = K/2 (the
//! switch to the values comes too late); 96-129 ns per call for this part alone in two runs,
//! 5.7 to 10 sin-equivalents (sin at 10-21 ns), about half the fast tier's time on the same
//! points but before K (about 1.5 more) and the reduction, so close to GSL's whole
//! `gsl_sf_elljac_e` (9 to 13 sin-equivalents in `elliptic-report` runs), and outside the
//! 2-ulp budget without compensated (double-double) steps, which cost more again. The fast
//! tier keeps the theta quotients and takes only the Maclaurin series (no doubling,
//! 0.50 ulp) as its short path for |u| <= 1/16.
//!
//! `cargo run --release --example duplication_floor -- 100000`

use kirchhoff_audit::elliptic::dd::DD;
use kirchhoff_audit::elliptic::inputs::unit_stream;
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::*;
use std::hint::black_box;

/// 1 - cn = y Σ_j A[j](m) y^j (lowest power of m first; 1 - dn takes the rows reversed),
/// from `src/elliptic/gen_series.py`.
const SERIES_A: [[f64; 7]; 7] = [
    [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        -0.041666666666666664,
        -0.16666666666666666,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        0.001388888888888889,
        0.06111111111111111,
        0.022222222222222223,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -2.48015873015873e-05,
        -0.01011904761904762,
        -0.02261904761904762,
        -0.0015873015873015873,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.755731922398589e-07,
        0.0010163139329805997,
        0.008478835978835978,
        0.004356261022927689,
        7.054673721340387e-05,
        0.0,
        0.0,
    ],
    [
        -2.08767569878681e-09,
        -6.933588530810753e-05,
        -0.0018176139703917481,
        -0.0032120143231254344,
        -0.0005413927636149858,
        -2.1377799155576935e-06,
        0.0,
    ],
    [
        1.1470745597729725e-11,
        3.428972923020542e-06,
        0.00026319690010166203,
        0.0012264866233120202,
        0.0007457005076052695,
        4.79590955781432e-05,
        4.698417396830095e-08,
    ],
];

/// Σ_k row[k] m^k for k <= deg (`rev`: the row reversed).
#[inline(always)]
fn in_m(row: &[f64; 7], deg: usize, m: f64, rev: bool) -> f64 {
    let at = |k: usize| if rev { row[deg - k] } else { row[k] };
    let mut r = at(deg);
    for k in (0..deg).rev() {
        r = r * m + at(k);
    }
    r
}

/// (sn, cn, dn)(u | m) for 0 <= u <= K/2 by series and conditional duplication, in double.
#[inline(never)]
fn duplication(u: f64, m: f64, m1: f64) -> (f64, f64, f64) {
    // n halvings bring u below 1/16: n = max(0, floor(log2 u) + 5)
    let e = ((u.to_bits() >> 52) as i64) - 1023;
    let n = (e + 5).max(0);
    let u0 = u * f64::from_bits(((1023 - n) as u64) << 52);
    let y = u0 * u0;
    let (mut pa, mut pb) = (
        in_m(&SERIES_A[6], 6, m, false),
        in_m(&SERIES_A[6], 6, m, true),
    );
    for j in (0..6).rev() {
        pa = pa * y + in_m(&SERIES_A[j], j, m, false);
        pb = pb * y + in_m(&SERIES_A[j], j, m, true);
    }
    let (mut a, mut b) = (y * pa, m * (y * pb));
    let (mut c_val, mut d_val) = (1.0 - a, 1.0 - b);
    for _ in 0..n {
        let s2 = a * (2.0 - a);
        let c = if a <= 0.5 { 1.0 - a } else { c_val };
        let d = if b <= 0.5 { 1.0 - b } else { d_val };
        let (cc, dd) = (c * c, d * d);
        let msc = m * s2 * cc;
        let inv = 1.0 / (dd + msc);
        let s4 = s2 * s2;
        a = 2.0 * s2 * dd * inv;
        b = 2.0 * msc * inv;
        c_val = (cc * cc - m1 * s4) * inv;
        d_val = (dd * dd + m * m1 * s4) * inv;
    }
    let cn = if a <= 0.5 { 1.0 - a } else { c_val };
    let dn = if b <= 0.5 { 1.0 - b } else { d_val };
    ((a * (2.0 - a)).sqrt(), cn, dn)
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let mut next = unit_stream(11);
    for (range, name) in [
        "m1 uniform",
        "m1 log-uniform to 1e-12",
        "m1 log-uniform to 1e-3",
    ]
    .iter()
    .enumerate()
    {
        let mut worst = [(0.0f64, 0.0, 0.0); 3];
        for i in 0..n {
            let m1 = match range {
                0 => next(),
                1 => 10f64.powf(-12.0 * next()),
                _ => 10f64.powf(-3.0 * next()),
            };
            let k = complete_k_from_m1(m1);
            let u = if i % 2 == 0 {
                0.5 * k * next()
            } else {
                0.5 * k * 10f64.powf(-4.0 * next())
            };
            let got = duplication(u, 1.0 - m1, m1);
            let (s, c, d) = jacobi_sn_cn_dn_from_m1_accurate(u, m1);
            for (w, (v, t)) in worst.iter_mut().zip([(got.0, s), (got.1, c), (got.2, d)]) {
                let e = ulp_error(v, DD::from_f64(t));
                if e > w.0 || e.is_nan() {
                    *w = (e, u, m1);
                }
            }
        }
        println!("{name}:");
        for (out, w) in ["sn", "cn", "dn"].iter().zip(worst) {
            println!("  {out}: {:.2} ulp at u = {:e}, m1 = {:e}", w.0, w.1, w.2);
        }
    }
    let pts: Vec<(f64, f64)> = (0..512)
        .map(|_| {
            let m1 = next();
            (0.5 * complete_k_from_m1(m1) * next(), m1)
        })
        .collect();
    let time = |f: &dyn Fn(f64, f64) -> f64, reps: usize| {
        let t = std::time::Instant::now();
        let mut acc = 0.0;
        for _ in 0..reps {
            for &(u, m1) in black_box(&pts) {
                acc += f(u, m1);
            }
        }
        black_box(acc);
        t.elapsed().as_nanos() as f64 / (reps * pts.len()) as f64
    };
    for _ in 0..3 {
        let sin = time(&|u, _| u.sin(), 4000);
        let dup = time(
            &|u, m1| {
                let (a, b, c) = duplication(u, 1.0 - m1, m1);
                a + b + c
            },
            2000,
        );
        let fast = time(
            &|u, m1| {
                let (a, b, c) = jacobi_sn_cn_dn_from_m1(u, m1);
                a + b + c
            },
            500,
        );
        println!(
            "u in [0, K/2]: sin {sin:.1} ns; duplication {dup:.1} ns ({:.1} sin); fast tier {fast:.1} ns ({:.1} sin)",
            dup / sin,
            fast / sin
        );
    }
}
