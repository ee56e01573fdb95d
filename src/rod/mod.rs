//! The physical model: rod parameters, the first-principles equations, the twist profiles,
//! residuals along the rod, the ODE witness and parameter maps.

pub mod closed_form;
pub mod first_principles;
