//! Jacobi elliptic functions and complete elliptic integrals in double precision, with
//! measured error against a high-precision reference.
