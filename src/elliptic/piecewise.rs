//! Piecewise Taylor tables of sn, cn, dn and am over one quarter period, built once for a
//! fixed parameter 0 <= m < 1: the fast path of [`JacobiFixedM`](super::JacobiFixedM).
//!
//! # Method
//!
//! * Reduction: u >= 0 is reduced by the half period, r = u - n 2K with |r| <= K (1 + 2^-50),
//!   in double-double (Cody–Waite: for n < 2^11, 2K split into two 42-bit parts and a
//!   remainder, the leading part of r one error-free subtraction after n; up to n < 2^28 three
//!   25-bit parts and a remainder, so that only the product with the remainder rounds;
//!   beyond, the exact product n 2K_hi and one correction of n, whose quotient is then off
//!   by up to n 2^-52). From
//!   2^52 quarter periods on (as in `theta.rs`) sn, cn, dn are NaN and am is π u/(2K). Then
//!   sn(u) = (-1)^n sn(r), cn(u) = (-1)^n cn(r), dn(u) = dn(r), am(u) = n π + am(r)
//!   (DLMF 22.4.3, 22.16.2), and sn, am are odd, cn, dn even, so only x = |r| in [0, K] is
//!   tabulated.
//! * Two tables, each over [0, K/2] on the grid c_j = 2 j h (h = 2^-8): the lower one holds
//!   (sn, cn, dn, am)(x) for x <= K/2, the upper one the same functions at x = K - y,
//!   y <= K/2, i.e. (cd, k' sd, k' nd)(y) and π/2 - atan(k' sc y) (DLMF 22.4.3). y = K - x
//!   is formed exactly in its leading part (Sterbenz), so the zero of sn (x = 0) and the zero
//!   of cn (x = K) are each the centre of a piece, where the constant term is exactly zero:
//!   sn keeps its relative accuracy down to the smallest arguments in the first half period;
//!   elsewhere a zero is known only as well as K (about 2^-104 relative), so very close to
//!   it the error is absolute (the ulps-of-1 measure below 1e-8 of `ulp.rs`).
//! * Each piece is the Taylor polynomial of degree [`DEG`] at its centre, evaluated at
//!   t = x - c_j (exact: the centre comes from the 1.5·2^52 shifter, and Sterbenz) as
//!   a0_hi + ((a1_hi t + lo) + t² Q(t)), lo = a0_lo + a1_lo t + a1 t_lo, Q = a2 + ... + a7 t^5
//!   by Estrin's scheme on four lanes at once (the compiler pairs them into SSE2
//!   operations; am alone uses Horner's rule); t_lo is the low part of the reduced argument.
//!   a1 t + lo is formed while Q is still being evaluated (the call is latency-bound): near a
//!   zero (a0 = 0) the product a1 t and three sums round, sn 1.19 and cn 1.47 ulp at most on
//!   the sweep below; adding t² Q into lo first (one level more on the critical path) gave
//!   0.996 and 0.999 at 4 % more time, which left no margin to the 2-sin target. (With a1
//!   inside Estrin's first level, its roundings cost up to 2.57 ulp in cn near u = 7K.) The
//!   Taylor coefficients follow from the differential equations sn' = cn dn,
//!   cn' = -sn dn, dn' = -m sn cn, am' = dn by the Cauchy-product recurrence; a0 and a1 in
//!   double-double, the rest in double.
//! * The values at the centres come from marching the addition theorem (DLMF 22.8.1–3) in
//!   double-double from x = 0 by the step 2h, whose values come from the degree-24 Taylor
//!   series at 0 (relative error below 2^-100); am at the centres is marched by its own
//!   Taylor polynomial over each step. The upper table's values follow from the lower ones
//!   by DLMF 22.4.3 (double-double quotients).
//! * Truncation: the nearest singularities of sn, cn, dn off the real axis are at distance
//!   K'(m) >= π/2 (DLMF 22.4.1, poles at 2jK + (2l+1) i K'), so the Taylor terms at |t| <= h
//!   fall like (h/K')^n <= (0.0025)^n; degree [`DEG`] = 7 leaves a largest dropped term of
//!   2^-66.3 of the piece's scale over 0 <= m <= 1 - 1e-32 (computed at construction from
//!   four further coefficients; above 2^-60 the tables are refused, and the unit test sweeps
//!   m).
//!
//! This is the fixed-parameter strategy of Fukushima (2009, Celest. Mech. Dyn. Astron. 105,
//! 245-260: precompute once per m, evaluate by short polynomials), with Taylor pieces
//! instead of his duplication so that no per-call doubling error accumulates.
//!
//! Size: 2 (floor(K/4h) + 3) pieces of 320 bytes: 66 KB at m = 0, 86 KB at m = 0.7, 1.6 MB
//! at K = [`MAX_K`] = 40 (m1 ≈ 3e-34); beyond (and at m = 1) no table is built and the
//! caller keeps the theta engine. Construction (criterion, release): about 0.12 ms at
//! m = 0.7, 0.8 ms at m1 = 1e-12 (the tables grow with K). (Degree 8 on pieces twice as
//! wide took half the memory and was 5 % slower per call; degree 6 on pieces half as wide
//! misses the 2^-60 tail.)
//!
//! Accuracy (reference set, hard cases included): sn 1.22, cn 0.79, dn 0.50, am 0.81 ulp at
//! most; against the double-double path of `hp.rs` on two million points
//! (`examples/fixed_m_sweep.rs -- 1500`: m1 down to 1e-12, u up to 1e4 and within 5e-11
//! relative of the zeros n K for n up to 2000; a third million with m1 down to 1e-32 is
//! compared with the fresh routines) sn 1.19, cn 1.47, dn 0.53. Largest
//! argument: the reduced argument carries an absolute error of about |u| 2^-104 (from 2K),
//! so a result of size y keeps the budget while |u| 2^-104 <~ y 2^-53: near the zeros (y
//! just above 1e-8) up to |u| of about 1e7 to 1e8 whatever K (the reference set has such rows
//! up to u = 3.4e8), away from
//! them much further (u = 1e10 rows). The short reduction (n < 2^11) was reviewed on 355 000
//! points per parameter (u within 1e-15 to 1e-9 of every zero n K up to n = 4094, at the
//! table split, around the limit 2047.5 2K; m = 0, 0.3, m1 = 0.5 down to 1e-12): sn 1.04,
//! cn 1.47, dn 0.52, am 0.50 ulp against `hp.rs`, and not one of 8.5 million values
//! differs from the Cody–Waite split it replaced there.

use super::dd::{DD, fast_two_sum, two_sum};
use super::theta::nearest_integer;

/// Polynomial degree of each piece.
pub const DEG: usize = 7;
/// Half-width of a piece.
const H: f64 = 1.0 / 256.0;
/// Largest quarter period for which the tables are built (1.6 MB at most).
pub const MAX_K: f64 = 40.0;
/// Largest dropped Taylor term, relative to its piece, for which the tables are used
/// (measured at most 2^-66.3 over 0 <= m <= 1 - 1e-32, `tests`).
const MAX_TAIL: f64 = 1.0 / 1152921504606846976.0; // 2^-60
/// 1.5 * 2^52: (z + SHIFTER) - SHIFTER rounds z to an integer for |z| < 2^51.
const SHIFTER: f64 = 6755399441055744.0;
/// Leading bits of 2K in the short reduction, and its limit on the quotient (2^11: n 2K_1
/// exact in 53 bits).
const SHORT_BITS: u32 = 42;
const SHORT_LIMIT: f64 = 2047.5;
/// Coefficients computed for the truncation check beyond [`DEG`].
const CHECK: usize = 4;

/// One piece: Taylor coefficients of (sn, cn, dn, am) at the centre, lane-interleaved.
#[derive(Clone, Copy, Debug)]
struct Piece {
    /// c[i][f]: coefficient of t^i of function f (sn, cn, dn, am); c[0], c[1] rounded.
    c: [[f64; 4]; DEG + 1],
    /// Low parts of a0 and a1.
    lo0: [f64; 4],
    lo1: [f64; 4],
}

/// The tables for one parameter.
#[derive(Clone, Debug)]
pub(crate) struct Tables {
    /// 2K split for the short reduction (n < 2^11): two 42-bit parts and the rest.
    short1: f64,
    short2: f64,
    short3: f64,
    /// 2K split for Cody–Waite: three 25-bit parts and the rest (double-double).
    two_k1: f64,
    two_k2: f64,
    two_k3: f64,
    two_k4: f64,
    /// 2K in double-double (for n >= 2^28).
    two_k: DD,
    inv_two_k: f64,
    /// K in double-double.
    k: DD,
    /// K/2 rounded: the split between the tables.
    half_k: f64,
    /// Pieces per table.
    per_table: usize,
    /// The lower table, then the upper one.
    pieces: Vec<Piece>,
    /// The largest tail |a_n| h^n (n > DEG) relative to the scale of its piece.
    #[cfg_attr(not(test), allow(dead_code))]
    tail: f64,
}

/// Taylor coefficients of (s, c, d, a) at a point with values (s0, c0, d0, a0), in double,
/// to degree `n`, for the system s' = sgn c d, c' = -sgn s d, d' = -sgn m s c, a' = sgn d
/// (sgn = 1 for the lower table; -1 for the upper one, whose variable runs backwards).
fn taylor_f64(v: [f64; 4], m: f64, sgn: f64, n: usize) -> Vec<[f64; 4]> {
    let mut t = vec![[0.0; 4]; n + 1];
    t[0] = v;
    for k in 0..n {
        let (mut cd, mut sd, mut sc) = (0.0, 0.0, 0.0);
        for i in 0..=k {
            cd += t[i][1] * t[k - i][2];
            sd += t[i][0] * t[k - i][2];
            sc += t[i][0] * t[k - i][1];
        }
        let inv = sgn / (k as f64 + 1.0);
        t[k + 1] = [cd * inv, -sd * inv, -m * sc * inv, t[k][2] * inv];
    }
    t
}

/// The same recurrence in double-double, for (s, c, d) only.
fn taylor_dd(v: [DD; 3], m: DD, n: usize) -> Vec<[DD; 3]> {
    let mut t = vec![[DD::ZERO; 3]; n + 1];
    t[0] = v;
    for k in 0..n {
        let (mut cd, mut sd, mut sc) = (DD::ZERO, DD::ZERO, DD::ZERO);
        for i in 0..=k {
            cd = cd.add(t[i][1].mul(t[k - i][2]));
            sd = sd.add(t[i][0].mul(t[k - i][2]));
            sc = sc.add(t[i][0].mul(t[k - i][1]));
        }
        let inv = DD::ONE.div(DD::from_f64(k as f64 + 1.0));
        t[k + 1] = [cd.mul(inv), sd.mul(inv).neg(), m.mul(sc).mul(inv).neg()];
    }
    t
}

/// Horner in double-double.
fn horner_dd(c: &[DD], t: f64) -> DD {
    c.iter()
        .rev()
        .fold(DD::ZERO, |acc, &a| acc.mul_f64(t).add(a))
}

/// The pieces of one table from the values (s, c, d) at its centres, the amplitude at the
/// first centre and the direction of its variable (sgn = 1 lower, -1 upper), with the
/// largest dropped Taylor term relative to its piece's scale.
fn pieces_of(vals: &[[DD; 3]], a_start: DD, sgn: f64, m: DD) -> (Vec<Piece>, f64) {
    let step = 2.0 * H;
    let mut tail: f64 = 0.0;
    let mut am = a_start;
    let mut out = Vec::with_capacity(vals.len());
    for &[s, c, d] in vals {
        // a1 in double-double: (c d, -s d, -m s c, d) times sgn
        let a1 = [c.mul(d), s.mul(d).neg(), m.mul(s).mul(c).neg(), d]
            .map(|x| if sgn < 0.0 { x.neg() } else { x });
        let tf = taylor_f64([s.hi, c.hi, d.hi, am.hi], m.hi, sgn, DEG + CHECK);
        let mut piece = Piece {
            c: [[0.0; 4]; DEG + 1],
            lo0: [s.lo, c.lo, d.lo, am.lo],
            lo1: [0.0; 4],
        };
        piece.c.copy_from_slice(&tf[..=DEG]);
        for (f, a) in a1.iter().enumerate() {
            piece.c[1][f] = a.hi;
            piece.lo1[f] = a.lo;
        }
        // truncation: the largest dropped term |a_n| h^n against the piece's scale
        for f in 0..4 {
            let scale = tf[0][f].abs().max(tf[1][f].abs() * H);
            for (n, row) in tf.iter().enumerate().skip(DEG + 1) {
                tail = tail.max(row[f].abs() * H.powi(n as i32) / scale);
            }
        }
        // am at the next centre: its Taylor polynomial at t = step (a0, a1 in
        // double-double; first dropped term (2h/K')^13 < 2^-86)
        let mut next = am.add(a1[3].mul_f64(step));
        let mut pw = step * step;
        for row in &tf[2..] {
            next = next.add_f64(row[3] * pw);
            pw *= step;
        }
        am = next;
        out.push(piece);
    }
    (out, tail)
}

impl Tables {
    /// Tables for the parameter m (double-double) with quarter period `k`; `None` when K is
    /// not finite or above [`MAX_K`], or when a dropped Taylor term exceeds 2^-60 of its
    /// piece (never seen: the guard keeps the theta engine for any parameter the analysis
    /// above does not cover).
    pub fn new(m: DD, k: DD) -> Option<Tables> {
        if !(k.hi.is_finite() && k.hi <= MAX_K) {
            return None;
        }
        // k' = sqrt(1 - m); exact 1 - m when m was formed as 1 - m1
        let kp = DD::ONE.sub(m).sqrt();
        let half_k = 0.5 * k.hi;
        let n = (half_k / (2.0 * H)).floor() as usize + 3;
        // values at the grid points x_j = 2 j h, marched by the addition theorem
        let at0 = taylor_dd([DD::ZERO, DD::ONE, DD::ONE], m, 24);
        let (s2, c2, d2) = (
            horner_dd(&at0.iter().map(|v| v[0]).collect::<Vec<_>>(), 2.0 * H),
            horner_dd(&at0.iter().map(|v| v[1]).collect::<Vec<_>>(), 2.0 * H),
            horner_dd(&at0.iter().map(|v| v[2]).collect::<Vec<_>>(), 2.0 * H),
        );
        let mut grid: Vec<[DD; 3]> = Vec::with_capacity(n);
        let (mut s, mut c, mut d) = (DD::ZERO, DD::ONE, DD::ONE);
        for _ in 0..n {
            grid.push([s, c, d]);
            let den = DD::ONE.sub(m.mul(s.sqr()).mul(s2.sqr()));
            let ns = s.mul(c2).mul(d2).add(s2.mul(c).mul(d)).div(den);
            let nc = c.mul(c2).sub(s.mul(d).mul(s2).mul(d2)).div(den);
            let nd = d.mul(d2).sub(m.mul(s).mul(c).mul(s2).mul(c2)).div(den);
            (s, c, d) = (ns, nc, nd);
        }
        // upper: (sn, cn, dn)(K - y) = (c/d, k' s/d, k'/d)(y)
        let upper: Vec<[DD; 3]> = grid
            .iter()
            .map(|&[s, c, d]| {
                let inv = DD::ONE.div(d);
                [c.mul(inv), kp.mul(s).mul(inv), kp.mul(inv)]
            })
            .collect();
        let (mut pieces, tail_lower) = pieces_of(&grid, DD::ZERO, 1.0, m);
        let (upper_pieces, tail_upper) = pieces_of(&upper, DD::FRAC_PI_2, -1.0, m);
        pieces.extend(upper_pieces);
        let tail = tail_lower.max(tail_upper);
        let two_k = k.scale(2.0);
        // 2K = k1 + k2 + k3 + k4, three 25-bit parts and the rest (|k4| < 2K 2^-72)
        let two_k1 = truncate_bits(two_k.hi, 25);
        let rest = two_k.sub(DD::from_f64(two_k1));
        let two_k2 = truncate_bits(rest.hi, 25);
        let rest = rest.sub(DD::from_f64(two_k2));
        let two_k3 = truncate_bits(rest.hi, 25);
        let two_k4 = rest.sub(DD::from_f64(two_k3)).to_f64();
        // 2K = s1 + s2 + s3: two 42-bit parts and the rest rounded (|s3| < 2K 2^-82)
        let short1 = truncate_bits(two_k.hi, SHORT_BITS);
        let rest = two_k.sub(DD::from_f64(short1));
        let short2 = truncate_bits(rest.hi, SHORT_BITS);
        let short3 = rest.sub(DD::from_f64(short2)).to_f64();
        if tail.is_nan() || tail > MAX_TAIL {
            return None;
        }
        Some(Tables {
            short1,
            short2,
            short3,
            two_k1,
            two_k2,
            two_k3,
            two_k4,
            two_k,
            inv_two_k: 1.0 / two_k.hi,
            k,
            half_k,
            per_table: n,
            pieces,
            tail,
        })
    }

    /// The largest dropped Taylor term relative to its piece's scale.
    #[cfg(test)]
    pub fn tail_bound(&self) -> f64 {
        self.tail
    }

    /// Reduction of u >= 0 (finite): (n, odd, r) with u = n 2K + r, |r| <= K (1 + 2^-50),
    /// r in double-double to about |u| 2^-104 (the accuracy of 2K itself), odd the parity
    /// of n as a sign bit; `None` from 2^52 quarter periods on (as `theta.rs`: the parity
    /// of the period count is no longer safe in a double).
    #[inline(always)]
    fn reduce(&self, u: f64) -> Option<(f64, u64, DD)> {
        // within the first quarter period nothing to reduce (the common case: tested on u
        // itself, so that it does not wait for the quotient)
        if u <= self.k.hi {
            return Some((0.0, 0, DD::from_f64(u)));
        }
        let z = u * self.inv_two_k;
        if z < SHORT_LIMIT {
            return Some(self.reduce_short(u, z));
        }
        if z < 268435456.0 {
            return Some(self.reduce_cody_waite(u, z));
        }
        if z >= 2251799813685248.0 {
            // 2^51 half periods = 2^52 quarter periods, the limit of the theta engine too
            return None;
        }
        // n >= 2^28: the exact product n 2K_hi, and one correction of n (z is off by up to
        // z 2^-52 periods)
        let mut n = nearest_integer(z);
        let mut r = DD::from_f64(u).sub(self.two_k.mul_f64(n));
        let c = nearest_integer(r.hi * self.inv_two_k);
        if c != 0.0 {
            n += c;
            r = r.sub(self.two_k.mul_f64(c));
        }
        Some((n, (n as u64) << 63, r))
    }

    /// The reduction for a quotient z = u/2K below 2^11 (the common case, kept short: the
    /// leading part of r is ready two operations after n). n s1 and n s2 are exact (42-bit
    /// parts, n < 2^11), u - n s1 too (Sterbenz), the subtraction of n s2 is error-free, and
    /// n s3 (below |u| 2^-82) enters only the low part, rounded: r carries |u| 2^-134 from
    /// the split plus the accuracy of 2K itself (the longer split rounds its low parts, about
    /// |r| 2^-106; a review found this one equal to u - n 2K, 2K the double-double, in exact
    /// rationals on every sample). Its low part is not renormalized: it is within two ulps
    /// of the leading one (|lo| <= ulp/2 + |u| 2^-82) except where |r| < |u| 2^-30, i.e. next
    /// to the zero of sn at r = 0, where the second-order terms in t that an unnormalized
    /// t_lo would miss are below t t_lo (sn, am odd; cn, dn at their maximum).
    #[inline(always)]
    fn reduce_short(&self, u: f64, z: f64) -> (f64, u64, DD) {
        let (n, odd) = round_with_parity(z);
        let r1 = u - n * self.short1;
        let (hi, e) = two_sum(r1, -n * self.short2);
        (
            n,
            odd,
            DD {
                hi,
                lo: e - n * self.short3,
            },
        )
    }

    /// The reduction for 2^11 <= z < 2^28 (see [`Tables::reduce_short`] below 2^11).
    #[inline(always)]
    fn reduce_cody_waite(&self, u: f64, z: f64) -> (f64, u64, DD) {
        let (n, odd) = round_with_parity(z);
        // Cody–Waite: n k1, n k2, n k3 exact (25-bit parts, n < 2^28), u - n k1 exact
        // (Sterbenz), the two subtractions after it error-free; n k4 rounds (below
        // |u| 2^-125) and so does the sum of the low parts (about |r| 2^-106; measured
        // against exact rationals at most |u| 2^-118.6)
        let r1 = u - n * self.two_k1;
        let (s, e) = two_sum(r1, -n * self.two_k2);
        let (s, e2) = two_sum(s, -n * self.two_k3);
        let (hi, lo) = two_sum(s, (e + e2) - n * self.two_k4);
        (n, odd, DD { hi, lo })
    }

    /// The piece for x = |r| in [0, K], and (t, t_lo) = x - centre (or K - x - centre).
    #[inline(always)]
    fn locate(&self, x: DD) -> (&Piece, f64, f64) {
        // y = K - x for the upper table: the leading parts subtract exactly (Sterbenz,
        // K/2 <= x <= K), the low parts enter only the first-order correction
        let (offset, y, y_lo) = if x.hi <= self.half_k {
            (0, x.hi, x.lo)
        } else {
            (self.per_table, self.k.hi - x.hi, self.k.lo - x.lo)
        };
        // j = round(y / 2h) by the shifter: the integer is in the low bits of s and the
        // centre j 2h is exact, so t = y - j 2h is exact (Sterbenz); the clamp only guards
        // the index (y <= K/2 + ulp always)
        let s = y.max(0.0) * (0.5 / H) + SHIFTER;
        let j = ((s.to_bits() & 0xffff_ffff) as usize).min(self.per_table - 1);
        let t = y - (s - SHIFTER) * (2.0 * H);
        (&self.pieces[offset + j], t, y_lo)
    }

    /// (sn, cn, dn)(u) for finite u >= 0.
    #[inline(always)]
    pub fn sn_cn_dn(&self, u: f64) -> (f64, f64, f64) {
        let Some((_, odd, r)) = self.reduce(u) else {
            return (f64::NAN, f64::NAN, f64::NAN);
        };
        let neg = r.hi < 0.0;
        let (p, t, tl) = self.locate(r.abs());
        let v = eval4(p, t, tl);
        // sn flips with r < 0 and with odd n, cn with odd n (xor of the sign bit)
        let sn = if neg { -v[0] } else { v[0] };
        let flip = |v: f64| f64::from_bits(v.to_bits() ^ odd);
        (flip(sn), flip(v[1]), v[2])
    }

    /// am(u) for finite u >= 0 (the smooth lift).
    #[inline(always)]
    pub fn am(&self, u: f64) -> f64 {
        let Some((n, _, r)) = self.reduce(u) else {
            // am(u) = n π + am(r), |am(r)| <= π/2: π u/(2K) to relative 2^-53
            return DD::PI.mul_f64(u).div(self.two_k).to_f64();
        };
        let neg = r.hi < 0.0;
        let (p, t, tl) = self.locate(if neg { r.neg() } else { r });
        let a = eval_dd(p, 3, t, tl);
        let a = if neg { a.neg() } else { a };
        if n == 0.0 {
            return a.to_f64();
        }
        DD::PI.mul_f64(n).add(a).to_f64()
    }
}

/// n = round(z) for 0 <= z < 2^51 by the shifter, and its parity as a sign bit (the low bit
/// of the shifted sum), so that n = 0 just above K needs no case of its own.
#[inline(always)]
fn round_with_parity(z: f64) -> (f64, u64) {
    let sh = z + SHIFTER;
    (sh - SHIFTER, sh.to_bits() << 63)
}

/// Lane-wise a + b t on four lanes (written on arrays so that the compiler's SLP
/// vectorizer pairs the lanes into SSE2 operations).
#[inline(always)]
fn lin(a: &[f64; 4], b: &[f64; 4], t: [f64; 4]) -> [f64; 4] {
    [
        a[0] + b[0] * t[0],
        a[1] + b[1] * t[1],
        a[2] + b[2] * t[2],
        a[3] + b[3] * t[3],
    ]
}

/// The tails Q(t) = a2 + a3 t + ... + a7 t^5 of the four lanes by Estrin's scheme.
#[inline(always)]
fn tails(p: &Piece, t: f64, t2: f64) -> [f64; 4] {
    const _: () = assert!(DEG == 7, "tails() is written for degree 7");
    let c = &p.c;
    let (t1, t2v, t4) = ([t; 4], [t2; 4], [t2 * t2; 4]);
    let p23 = lin(&c[2], &c[3], t1);
    let p45 = lin(&c[4], &c[5], t1);
    let p67 = lin(&c[6], &c[7], t1);
    let q0 = lin(&p23, &p45, t2v);
    lin(&q0, &p67, t4)
}

/// The four functions of a piece at t (+ t_lo), as a0 + ((a1 t + lo) + t² Q(t)) with
/// lo = a0_lo + a1_lo t + a1 t_lo (see the module header for the order of the sums).
#[inline(always)]
fn eval4(p: &Piece, t: f64, tl: f64) -> [f64; 4] {
    let t2 = t * t;
    let q = tails(p, t, t2);
    let lo = lin(&p.lo0, &p.lo1, [t; 4]);
    let lo = lin(&lo, &p.c[1], [tl; 4]);
    // a1 t + lo does not wait for Q: one level less on the critical path
    let lin1 = lin(&lo, &p.c[1], [t; 4]);
    let first = lin(&lin1, &q, [t2; 4]);
    [
        p.c[0][0] + first[0],
        p.c[0][1] + first[1],
        p.c[0][2] + first[2],
        p.c[0][3] + first[3],
    ]
}

/// Function `f` of a piece at t (+ t_lo), unrounded, as [`eval4`] with Q by Horner's rule
/// (one lane: am, where Horner's smaller rounding error is worth its longer chain).
#[inline(always)]
fn eval_dd(p: &Piece, f: usize, t: f64, tl: f64) -> DD {
    let mut acc = p.c[DEG][f];
    for i in (2..DEG).rev() {
        acc = acc * t + p.c[i][f];
    }
    let lo = p.lo0[f] + (p.lo1[f] * t + p.c[1][f] * tl) + (t * t) * acc;
    let first = lo + p.c[1][f] * t;
    let (hi, lo2) = fast_two_sum(p.c[0][f], first);
    DD { hi, lo: lo2 }
}

/// `x` with all but its leading `bits` significant bits cleared.
fn truncate_bits(x: f64, bits: u32) -> f64 {
    let b = x.to_bits();
    let mask = !((1u64 << (52 - (bits - 1))) - 1);
    f64::from_bits(b & mask)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elliptic::theta::{Core, Kind};

    fn tables(kind: Kind, x: f64) -> Tables {
        let core = Core::new(kind, x);
        Tables::new(core.parameter_dd(), core.quarter_period_dd()).expect("K <= MAX_K")
    }

    #[test]
    fn dropped_taylor_terms_are_below_2_pow_minus_60_of_each_piece() {
        let mut worst: f64 = 0.0;
        for i in 0..=50 {
            let x = 0.5 * i as f64 / 50.0;
            worst = worst.max(tables(Kind::Real, x).tail_bound());
            if x > 0.0 {
                worst = worst.max(tables(Kind::Imag, x).tail_bound());
            }
        }
        for e in 1..=32 {
            worst = worst.max(tables(Kind::Imag, 10f64.powi(-e)).tail_bound());
        }
        eprintln!("largest dropped term: 2^{:.1}", worst.log2());
        assert!(worst < 2f64.powi(-60), "tail 2^{}", worst.log2());
    }

    /// The short reduction (quotient below 2^11) gives the period count of the Cody–Waite
    /// one and the same reduced argument to within both splits' remainders, near the zeros
    /// (u = n K (1 ± 1e-15)) included.
    #[test]
    fn short_reduction_agrees_with_cody_waite() {
        let mut next = crate::elliptic::inputs::unit_stream(7);
        for (kind, x) in [
            (Kind::Real, 0.0),
            (Kind::Real, 0.3),
            (Kind::Imag, 0.3),
            (Kind::Imag, 1e-6),
            (Kind::Imag, 1e-30),
        ] {
            let t = tables(kind, x);
            for i in 0..20000 {
                let z_max = SHORT_LIMIT * next();
                let u = if i % 2 == 0 {
                    z_max * t.two_k.hi
                } else {
                    let n = (2.0 * z_max).floor().max(1.0);
                    n * t.k.hi * (1.0 + 1e-15 * (2.0 * next() - 1.0))
                };
                let z = u * t.inv_two_k;
                if z >= SHORT_LIMIT {
                    continue;
                }
                let (n1, odd1, r1) = t.reduce_short(u, z);
                let (n2, odd2, r2) = t.reduce_cody_waite(u, z);
                assert_eq!((n1, odd1), (n2, odd2), "u = {u:e}");
                let d = r1.sub(r2).to_f64().abs();
                let bound = u * 2f64.powi(-120) + r2.hi.abs() * 2f64.powi(-104);
                assert!(d <= bound, "u = {u:e}, x = {x}: |dr| = {d:e} > {bound:e}");
                assert!(
                    r1.lo.abs() <= r1.hi.abs() * 2f64.powi(-51) || r1.hi.abs() < u * 2f64.powi(-30),
                    "low part not within two ulps at u = {u:e}"
                );
            }
        }
    }
}
