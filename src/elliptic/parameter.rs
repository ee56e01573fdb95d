//! The elliptic parameter, carried as both m = k² and m1 = 1 - m exactly as given.
//!
//! Convention: **parameter m = k²** everywhere (DLMF §22.1 writes the modulus k; Abramowitz
//! & Stegun 16.1 and the seed paper write m for the parameter). When a value is given as m1,
//! m = 1 - m1 is derived and m1 is kept, so m within 1e-300 of 1 stays exact; when it is given
//! as m, m1 = 1 - m (exact for m in [1/2, 2] by Sterbenz' lemma).

use super::error::EllipticError;

/// An elliptic parameter: both m = k² and m1 = 1 - m, one of them exactly as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameter {
    m: f64,
    m1: f64,
}

impl Parameter {
    /// From the parameter m = k² (any finite real).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// assert_eq!(Parameter::from_m(0.25)?.m1(), 0.75);
    /// assert!(Parameter::from_m(f64::NAN).is_err());
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    pub fn from_m(m: f64) -> Result<Self, EllipticError> {
        if !m.is_finite() {
            return Err(EllipticError::ParameterNotFinite {
                name: "m",
                value: m,
            });
        }
        Ok(Parameter::from_m_unchecked(m))
    }

    /// From the complementary parameter m1 = 1 - m = k'² (any finite real).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// // m1 is kept exactly: m = 1 - 1e-300 rounds to 1, m1 does not
    /// let p = Parameter::from_m1(1e-300)?;
    /// assert_eq!((p.m(), p.m1()), (1.0, 1e-300));
    /// assert!(Parameter::from_m1(f64::INFINITY).is_err());
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    pub fn from_m1(m1: f64) -> Result<Self, EllipticError> {
        if !m1.is_finite() {
            return Err(EllipticError::ParameterNotFinite {
                name: "m1",
                value: m1,
            });
        }
        Ok(Parameter::from_m1_unchecked(m1))
    }

    /// From the modulus k (m = k², m1 = (1 - k)(1 + k)).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// let p = Parameter::from_modulus(0.5)?;
    /// assert_eq!((p.m(), p.m1()), (0.25, 0.75));
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    pub fn from_modulus(k: f64) -> Result<Self, EllipticError> {
        if !k.is_finite() {
            return Err(EllipticError::ParameterNotFinite {
                name: "k",
                value: k,
            });
        }
        Ok(Parameter {
            m: k * k,
            m1: (1.0 - k) * (1.0 + k),
        })
    }

    /// From the complementary modulus k' (m1 = k'², m = (1 - k')(1 + k')).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// let p = Parameter::from_complementary_modulus(0.5)?;
    /// assert_eq!((p.m(), p.m1()), (0.75, 0.25));
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    pub fn from_complementary_modulus(kp: f64) -> Result<Self, EllipticError> {
        if !kp.is_finite() {
            return Err(EllipticError::ParameterNotFinite {
                name: "k'",
                value: kp,
            });
        }
        Ok(Parameter {
            m: (1.0 - kp) * (1.0 + kp),
            m1: kp * kp,
        })
    }

    /// No validation (NaN propagates).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// assert_eq!(Parameter::from_m_unchecked(0.25), Parameter::from_m(0.25)?);
    /// assert!(Parameter::from_m_unchecked(f64::NAN).m1().is_nan());
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    #[inline(always)]
    pub fn from_m_unchecked(m: f64) -> Self {
        Parameter { m, m1: 1.0 - m }
    }

    /// No validation (NaN propagates).
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// assert_eq!(Parameter::from_m1_unchecked(0.25), Parameter::from_m1(0.25)?);
    /// assert!(Parameter::from_m1_unchecked(f64::NAN).m().is_nan());
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    #[inline(always)]
    pub fn from_m1_unchecked(m1: f64) -> Self {
        Parameter { m: 1.0 - m1, m1 }
    }

    /// m = k².
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// assert_eq!(Parameter::from_m1(0.25)?.m(), 0.75);
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    #[inline(always)]
    pub fn m(&self) -> f64 {
        self.m
    }

    /// m1 = 1 - m.
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::Parameter;
    /// assert_eq!(Parameter::from_m(0.75)?.m1(), 0.25);
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    #[inline(always)]
    pub fn m1(&self) -> f64 {
        self.m1
    }

    /// The complementary parameter (m1, m): the parameter of the imaginary transformation.
    ///
    /// ```
    /// use kirchhoff_audit::elliptic::{Parameter, complete_k, complete_k_from_m1};
    /// let p = Parameter::from_m(0.3)?;
    /// let q = p.complementary();
    /// assert_eq!((q.m(), q.m1()), (p.m1(), p.m()));
    /// assert_eq!(q.complementary(), p);
    /// // K'(m) = K(m1)
    /// assert_eq!(complete_k(q.m()), complete_k_from_m1(p.m()));
    /// # Ok::<(), kirchhoff_audit::elliptic::EllipticError>(())
    /// ```
    #[inline(always)]
    pub fn complementary(&self) -> Parameter {
        Parameter {
            m: self.m1,
            m1: self.m,
        }
    }
}
