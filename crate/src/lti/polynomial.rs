//! Real polynomials, highest power first.

use crate::error::{all_finite, Error, Result};

/// A polynomial with real coefficients, `coeffs[0]·s^n + … + coeffs[n]`.
/// Invariant: finite coefficients, no leading zeros (the zero polynomial is `[0.0]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Polynomial {
    coeffs: Vec<f64>,
}

impl Polynomial {
    /// Build from coefficients (highest power first); leading zeros are trimmed.
    /// `field` names the input in errors.
    pub fn new(field: &str, coeffs: &[f64]) -> Result<Self> {
        if coeffs.is_empty() {
            return Err(Error::Empty {
                field: field.to_string(),
            });
        }
        all_finite(field, coeffs)?;
        let first = coeffs.iter().position(|c| *c != 0.0);
        let coeffs = match first {
            Some(i) => coeffs[i..].to_vec(),
            None => vec![0.0],
        };
        Ok(Self { coeffs })
    }

    /// Coefficients, highest power first.
    pub fn coeffs(&self) -> &[f64] {
        &self.coeffs
    }

    /// Degree (0 for constants, including the zero polynomial).
    pub fn degree(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.len() == 1 && self.coeffs[0] == 0.0
    }
}
