//! The accuracy promise of the elliptic module, in one table (after libm's `precision.rs`).
//!
//! Errors are in ulps of the true value, or in ulps of 1 where the true value is within
//! 1e-8 of zero (`ulp.rs`). Each budget is checked by `tests/elliptic_reference.rs` on every
//! row of the reference data in `tests/data/` (random bulk and hard cases together); the
//! "measured" column is the maximum found when the budget was set, regenerated in
//! `ELLIPTIC.md` by `kirchhoff-audit elliptic-report`.
//!
//! Between the rows, `tests/elliptic_properties.rs` compares with the independent
//! double-double path (`hp.rs`). Randomized sweeps far beyond its case counts (1.5 million
//! sn, cn, dn points against `hp.rs`, 14000 Jacobi points against mpmath) found no value over
//! budget after the fixes of the two proptest regressions: sn 0.70, cn 0.73, dn 0.58, am 1.25
//! at most. For K and E (piecewise polynomials, `complete.rs`), 30 million points against
//! double-double AGMs (K against `hp.rs`), m1 down to 1e-300 and 2.9 million m < 0 included:
//! K 0.68, E 0.74 at most (both points are now hard cases). Every point a sweep once found
//! over budget is a hard case of the reference data (`tests/data/elliptic_reference.py`).

/// One routine's promise.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    /// Routine name as used in the report.
    pub routine: &'static str,
    /// Maximum error allowed on the reference set, in ulps.
    pub max_ulp: f64,
    /// The target of issue 3.
    pub target_ulp: f64,
}

/// sn(u|m), any of the entry points (`jacobi_sn_cn_dn`, `_m1`, `JacobiFixedM`). Measured 0.56.
pub const SN_ULP: f64 = 2.0;
/// cn(u|m). Measured 0.63.
pub const CN_ULP: f64 = 2.0;
/// dn(u|m). Measured 0.55.
pub const DN_ULP: f64 = 2.0;
/// am(u|m), the smooth lift. Measured 1.06.
pub const AM_ULP: f64 = 2.0;
/// K(m) from m and from m1 (m < 0 rows included). Measured 0.68.
pub const K_ULP: f64 = 1.0;
/// E(m) from m and from m1 (m < 0 rows included). Measured 0.74.
pub const E_ULP: f64 = 1.0;

/// The baselines of `landen.rs` are measured, not promised: these only guard against
/// regressions that would make the comparison meaningless. Descending Landen on the random
/// bulk rows (measured 1.8e6 ulp, in dn near u = K for m near 1; on the hard rows, which it
/// does not reduce, up to 3e22).
pub const BASELINE_SN_CN_DN_ULP: f64 = 4e6;
/// AGM baseline for K and E on 0 <= m <= 1 (measured 61 ulp, in E = K (1 - Σ) near m = 1).
pub const BASELINE_K_E_ULP: f64 = 64.0;

/// The whole table, for the report.
pub const BUDGETS: [Budget; 6] = [
    Budget {
        routine: "sn",
        max_ulp: SN_ULP,
        target_ulp: 2.0,
    },
    Budget {
        routine: "cn",
        max_ulp: CN_ULP,
        target_ulp: 2.0,
    },
    Budget {
        routine: "dn",
        max_ulp: DN_ULP,
        target_ulp: 2.0,
    },
    Budget {
        routine: "am",
        max_ulp: AM_ULP,
        target_ulp: 2.0,
    },
    Budget {
        routine: "K",
        max_ulp: K_ULP,
        target_ulp: 1.0,
    },
    Budget {
        routine: "E",
        max_ulp: E_ULP,
        target_ulp: 1.0,
    },
];
