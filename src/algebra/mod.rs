//! Exact expressions: polynomials over ℚ in named symbols, trigonometric forms in φ, d/ds,
//! side relations, resultants, parsing and printing.
