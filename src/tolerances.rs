//! Every numerical tolerance of the crate, by name, in one place (after statrs' `prec.rs`).
//! Tests use these names; no test invents its own epsilon.

/// Exact evaluation of an algebra expression at rationals versus its f64 evaluation:
/// relative agreement required (a few dozen roundings in a polynomial of moderate size).
pub const EXACT_VS_F64_REL: f64 = 1e-9;
