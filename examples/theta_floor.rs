//! What a plain-double theta quotient would cost and how accurate it would be, measured as a
//! bound for the fresh-parameter target of issue 3 (4 sin-equivalents at 2 ulp): the easiest
//! case only — real case m <= 1/2, 0 < u <= K/2 (no reduction), the parameter constants
//! given for free (computed beforehand in double-double, as a table lookup would give them at
//! some cost) — and everything else in double: v = u π/(2K) as a double-double product,
//! sin and cos of v by the kernels of `kernels.rs` (leading part plus tail), the theta series
//! in double (DLMF 20.2.1-4, Chebyshev closed forms in w = cos 2v), and each result formed
//! as lead + (tail + lead ε) with ε = (1 + a)(1 + e)/(1 + e4) - 1 in double.
//!
//! Prints the largest errors against `hp::sn_cn_dn_dd` and the time per call next to
//! `f64::sin` and to `jacobi_sn_cn_dn` on the same points. On the machine of this repository
//! (2026-12-13, 200 000 points): sn 1.15, cn 0.79, dn 1.32 ulp; 30.7 ns = 3.9 sin-equivalents
//! for this part alone (3.3 in a scratch variant with the kernels' polynomials by Estrin's
//! scheme and their sums left unnormalized; sn 1.07, cn 0.85, dn 1.16 ulp), against 17.6
//! for the crate's fresh path on the same points. Constants from a table (about 1.5, as K
//! costs), the reduction by the period and the imaginary case (e^{-2y} of the argument, and
//! ln m1 in the period when reducing) come on top, and the errors of this easiest case
//! already take two thirds of the 2-ulp budget: the method's floor over the bulk is above
//! the target of 4.
//!
//! `cargo run --release --example theta_floor -- 200000`

use kirchhoff_audit::elliptic::dd::{DD, exp_neg, two_prod};
use kirchhoff_audit::elliptic::hp::{complete_k_dd, sn_cn_dn_dd};
use kirchhoff_audit::elliptic::inputs::unit_stream;
use kirchhoff_audit::elliptic::kernels::{cos_dd, sin_dd};
use kirchhoff_audit::elliptic::ulp::ulp_error;
use kirchhoff_audit::elliptic::{complete_k, jacobi_sn_cn_dn};
use std::hint::black_box;

/// The parameter-only constants, as a table would hold them.
#[derive(Clone, Copy)]
struct Consts {
    /// π/(2K) as a double-double.
    omega: DD,
    /// q, q², q⁴, q⁶, q⁹, q¹².
    q: [f64; 6],
    /// θ3(0)/S - 1, θ4(0)/S - 1, θ4(0)/θ3(0) - 1 with S = θ2(0)/(2 q^{1/4}).
    a: [f64; 3],
}

/// The constants in double-double from K(m) and K(1 - m) by the AGM of `hp.rs`.
fn consts(m: f64) -> Consts {
    let k = complete_k_dd(DD::ONE.sub(DD::from_f64(m)));
    let kp = complete_k_dd(DD::from_f64(m));
    let q = exp_neg(DD::PI.mul(kp).div(k)).0;
    let pw = |n: i32| (0..n).fold(DD::ONE, |r, _| r.mul(q));
    let sum = |e: &[(i32, f64)]| e.iter().fold(DD::ONE, |s, &(n, c)| s.add(pw(n).scale(c)));
    let t3 = sum(&[(1, 2.0), (4, 2.0), (9, 2.0), (16, 2.0), (25, 2.0)]);
    let t4 = sum(&[(1, -2.0), (4, 2.0), (9, -2.0), (16, 2.0), (25, -2.0)]);
    let s = sum(&[(2, 1.0), (6, 1.0), (12, 1.0), (20, 1.0), (30, 1.0)]);
    let qd = q.to_f64();
    Consts {
        omega: DD::PI.div(k.scale(2.0)),
        q: [1, 2, 4, 6, 9, 12].map(|n| qd.powi(n)),
        a: [t3.div(s), t4.div(s), t4.div(t3)].map(|x| x.sub(DD::ONE).to_f64()),
    }
}

/// (sn, cn, dn)(u) for 0 < u <= K/2, m <= 1/2, in double but for v and the final sums.
#[inline(always)]
fn plain(u: f64, c: &Consts) -> (f64, f64, f64) {
    let (p, pe) = two_prod(u, c.omega.hi);
    let v = DD::new(p, pe + u * c.omega.lo);
    let (s, co) = (sin_dd(v), cos_dd(v));
    let (sh, ch) = (s.hi + s.lo, co.hi + co.lo);
    let w = 1.0 - 2.0 * sh * sh; // cos 2v, enters multiplied by q
    let (w2, ww) = (2.0 * w, w * w);
    // sin((2n+1)v)/sin v, cos((2n+1)v)/cos v, cos 2nv as polynomials in w
    let (r3, r5, r7) = (
        w2 + 1.0,
        4.0 * ww + (w2 - 1.0),
        (8.0 * ww * w - 1.0) + (4.0 * ww - 2.0 * w2),
    );
    let (c3, c5, c7) = (
        w2 - 1.0,
        4.0 * ww - (w2 + 1.0),
        (8.0 * ww * w + 1.0) - (4.0 * ww + 2.0 * w2),
    );
    let (t2, t3) = (2.0 * ww - 1.0, (4.0 * ww - 3.0) * w);
    let [q, q2, q4, q6, q9, q12] = c.q;
    let e1 = -q2 * r3 + (q6 * r5 - q12 * r7);
    let e2 = q2 * c3 + (q6 * c5 + q12 * c7);
    let (lead, a4, a9) = (2.0 * q * w, 2.0 * q4 * t2, 2.0 * q9 * t3);
    let e3 = lead + (a4 + a9);
    let e4 = (a4 - a9) - lead;
    let inv = 1.0 / (1.0 + e4);
    let eps = |a: f64, e: f64| ((a + e + a * e) - e4) * inv;
    (
        s.hi + (s.lo + sh * eps(c.a[0], e1)),
        co.hi + (co.lo + ch * eps(c.a[1], e2)),
        1.0 + eps(c.a[2], e3),
    )
}

/// ns per call of `f` over `tp`, `reps` rounds (generic, so that `f` is inlined as in a
/// caller's loop).
fn time<F: Fn(&(f64, f64, Consts)) -> f64>(tp: &[(f64, f64, Consts)], reps: usize, f: F) -> f64 {
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for _ in 0..reps {
        acc += black_box(tp).iter().map(&f).sum::<f64>();
    }
    black_box(acc);
    t.elapsed().as_nanos() as f64 / (reps * tp.len()) as f64
}

fn main() {
    let n: usize = match std::env::args().nth(1).map(|s| s.parse()) {
        None => 20000,
        Some(Ok(n)) if n >= 512 => n,
        _ => {
            eprintln!("theta_floor: the argument must be a count of points, at least 512");
            std::process::exit(2);
        }
    };
    let mut next = unit_stream(99);
    let pts: Vec<(f64, f64, Consts)> = (0..n)
        .map(|i| {
            let m = if i % 4 == 0 {
                0.5 * next().powi(3)
            } else {
                0.5 * next()
            };
            let half_k = 0.5 * complete_k(m);
            let u = if i % 3 == 0 {
                10f64.powf(-8.0 * next()) * half_k
            } else {
                next() * half_k
            };
            (u, m, consts(m))
        })
        .collect();
    let mut worst = [(0.0f64, 0.0, 0.0); 3];
    for &(u, m, c) in &pts {
        let (s, cn, d) = plain(u, &c);
        let (ts, tc, td) = sn_cn_dn_dd(u, 1.0 - m);
        for (f, (v, t)) in [(s, ts), (cn, tc), (d, td)].into_iter().enumerate() {
            let e = ulp_error(v, t);
            if e > worst[f].0 {
                worst[f] = (e, u, m);
            }
        }
    }
    for (name, w) in ["sn", "cn", "dn"].iter().zip(worst) {
        println!("{name}: {:.3} ulp at u = {:e}, m = {:e}", w.0, w.1, w.2);
    }
    let tp = &pts[..512];
    for _ in 0..3 {
        let sin = time(tp, 20000, |p| p.0.sin());
        let lean = time(tp, 20000, |p| {
            let (s, c, d) = plain(p.0, &p.2);
            s + c + d
        });
        let fresh = time(tp, 2000, |p| {
            let (s, c, d) = jacobi_sn_cn_dn(p.0, p.1);
            s + c + d
        });
        println!(
            "sin {sin:.2} ns; plain theta {lean:.2} ns = {:.2} sin; jacobi_sn_cn_dn {fresh:.1} ns = {:.1} sin",
            lean / sin,
            fresh / sin
        );
    }
}
