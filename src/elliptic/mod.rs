#![warn(missing_docs)]
//! Jacobi elliptic functions and complete elliptic integrals in double precision, with
//! measured error against a high-precision reference.
//!
//! Convention: **parameter m = k²** in every name (DLMF §19.2, §22.1 write the modulus k);
//! the `_from_m1` forms ([`complete_k_from_m1`], [`jacobi_sn_cn_dn_from_m1`], …) take the
//! complementary parameter m1 = 1 - m exactly, as the constructors [`Parameter::from_m1`]
//! and [`JacobiFixedM::from_m1`] do, and the `_param` forms take a [`Parameter`], which
//! carries both. Modulus constructors: [`Parameter::from_modulus`],
//! [`JacobiFixedM::from_modulus`].
//!
//! One file per function family:
//!
//! | file | contents |
//! |------|----------|
//! | `complete.rs` | K(m), E(m) from m or m1 (piecewise polynomials indexed by the bits of m1) |
//! | `jacobi.rs` | sn, cn, dn for all real m; [`JacobiFixedM`] |
//! | `piecewise.rs` | the tables behind [`JacobiFixedM`] (Taylor pieces over a quarter period) |
//! | `amplitude.rs` | am, the smooth lift |
//! | `complex.rs` | sn, cn, dn and am of a complex argument |
//! | `theta.rs` | the theta-quotient engine and the argument reduction |
//! | `landen.rs` | classic baselines: AGM for K, E; descending Landen for sn, cn, dn |
//! | `budget.rs` | the ulp budgets, one table |
//! | `ulp.rs` | the error measure |
//! | `reference.rs` | the embedded reference data |
//! | `hp.rs` | an independent double-double path, for tests |
//! | `inputs.rs` | the deterministic arguments of the timing runs, benchmarks and sweeps |
//! | `dd.rs`, `kernels.rs`, `poly.rs`, `tables.rs`, `complete_tables.rs` | double-double, trig kernels, generated tables |
//!
//! The public API is the functions and types re-exported here and the modules `amplitude`,
//! `budget`, `complete`, `complex`, `error`, `jacobi`, `parameter`. `dd`, `hp`, `inputs`,
//! `kernels`, `landen`, `reference` and `ulp` are reachable (for the crate's tests,
//! benchmarks, examples and the binary's `elliptic-report`) but hidden from the
//! documentation and not part of the API; the rest is private. The report and the batch
//! evaluation (`eval jacobi`, `eval complete`) are the binary's (`src/bin/kirchhoff-audit/`).

// The public API: the functions re-exported below, their modules, the budgets.
pub mod amplitude;
pub mod budget;
pub mod complete;
pub mod complex;
pub mod error;
pub mod jacobi;
pub mod parameter;

// Not part of the public API (hidden from the docs, no stability promise): for the crate's
// tests, benchmarks, examples and reports (`elliptic-report` in the binary). dd: double-double
// arithmetic, the values of hp, ulp, reference; hp: the independent double-double path;
// inputs: the deterministic arguments of timing runs, benchmarks and sweeps; kernels: the
// double-double sin and cos of the fast path, for the examples that measure its floor;
// landen: the classic baselines the benchmarks and the report measure against; reference:
// the embedded reference data; ulp: the error measure.
#[doc(hidden)]
pub mod dd;
#[doc(hidden)]
pub mod hp;
#[doc(hidden)]
pub mod inputs;
#[doc(hidden)]
pub mod kernels;
#[doc(hidden)]
pub mod landen;
#[doc(hidden)]
pub mod reference;
#[doc(hidden)]
pub mod ulp;

// Internals.
mod complete_tables;
mod fast_arith;
mod fast_tables;
mod jacobi_fast;
mod piecewise;
mod poly;
mod tables;
mod theta;

pub use amplitude::{jacobi_am, jacobi_am_from_m1, jacobi_am_param};
pub use complete::{complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};
pub use complex::{
    jacobi_am_complex, jacobi_am_complex_from_m1, jacobi_am_complex_param, jacobi_sn_cn_dn_complex,
    jacobi_sn_cn_dn_complex_param,
};
pub use error::EllipticError;
pub use jacobi::{
    JacobiFixedM, jacobi_sn_cn_dn, jacobi_sn_cn_dn_accurate, jacobi_sn_cn_dn_from_m1,
    jacobi_sn_cn_dn_from_m1_accurate, jacobi_sn_cn_dn_param, jacobi_sn_cn_dn_param_accurate,
};
pub use parameter::Parameter;
