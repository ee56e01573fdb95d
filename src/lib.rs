//! kirchhoff-audit: rederives a published derivation of an exact solution of the static
//! Kirchhoff rod equations with exact arithmetic, judges every printed step twice (from the
//! paper's printed predecessor and from first principles), cross-checks the claimed closed
//! form numerically with Jacobi elliptic functions, and reports equation by equation.
//!
//! Dependencies point one way: `report → audit → rod → {algebra, elliptic}`.

pub mod algebra;
pub mod elliptic;
pub mod report;
pub mod rod;
pub mod tolerances;
