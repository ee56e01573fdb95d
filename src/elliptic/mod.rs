//! Jacobi elliptic functions and complete elliptic integrals in double precision, with
//! measured error against a high-precision reference.
//!
//! Convention: **parameter m = k²** in every name (DLMF §19.2, §22.1 write the modulus k);
//! `_m1` variants take the complementary parameter m1 = 1 - m exactly, and [`Parameter`]
//! carries both. Modulus constructors: [`Parameter::from_modulus`],
//! [`JacobiFixedM::from_modulus`].
//!
//! One file per function family:
//!
//! | file | contents |
//! |------|----------|
//! | `complete.rs` | K(m), E(m) from m or m1 (piecewise polynomials, logarithmic form near m = 1) |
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
//! | `dd.rs`, `kernels.rs`, `poly.rs`, `tables.rs` | double-double, trig kernels, generated tables |

pub mod amplitude;
pub mod complete;
pub mod complex;
pub mod dd;
pub mod error;
pub mod jacobi;
mod jacobi_fast;
pub mod kernels;
pub mod landen;
pub mod parameter;
mod piecewise;
mod poly;
mod tables;
mod theta;

pub use amplitude::{jacobi_am, jacobi_am_m1, jacobi_am_param};
pub use complete::{complete_e, complete_e_from_m1, complete_k, complete_k_from_m1};
pub use complex::{
    jacobi_am_complex, jacobi_am_complex_m1, jacobi_am_complex_param, jacobi_sn_cn_dn_complex,
    jacobi_sn_cn_dn_complex_param,
};
pub use error::EllipticError;
pub use jacobi::{
    JacobiFixedM, jacobi_sn_cn_dn, jacobi_sn_cn_dn_accurate, jacobi_sn_cn_dn_m1,
    jacobi_sn_cn_dn_m1_accurate, jacobi_sn_cn_dn_param, jacobi_sn_cn_dn_param_accurate,
};
pub use parameter::Parameter;
pub mod budget;
pub mod hp;
#[doc(hidden)]
pub mod inputs;
pub mod reference;
pub mod ulp;
