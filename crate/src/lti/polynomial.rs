//! Real polynomials, highest power first.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::error::{all_finite, Error, Result};
use crate::lti::linalg::{eigenvalues, sort_complex};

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
        Ok(Self::trimmed(coeffs.to_vec()))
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

impl Polynomial {
    /// The monic polynomial `∏(s − rᵢ)` of a conjugate-symmetric list of roots; imaginary
    /// rounding residue of the product is dropped (the roots of a real system come in exact
    /// conjugate pairs from the real Schur form).
    pub fn from_roots(roots: &[Complex64]) -> Self {
        let mut c = vec![Complex64::new(1.0, 0.0)];
        for r in roots {
            let mut next = vec![Complex64::new(0.0, 0.0); c.len() + 1];
            for (i, ci) in c.iter().enumerate() {
                next[i] += ci;
                next[i + 1] -= ci * r;
            }
            c = next;
        }
        Self {
            coeffs: c.iter().map(|z| z.re).collect(),
        }
    }

    /// The polynomial with every coefficient multiplied by `k` (finite).
    pub fn scaled(&self, k: f64) -> Self {
        if k == 0.0 {
            return Self { coeffs: vec![0.0] };
        }
        Self {
            coeffs: self.coeffs.iter().map(|c| c * k).collect(),
        }
    }

    /// Value at a complex point by Horner's scheme.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        self.coeffs
            .iter()
            .fold(Complex64::new(0.0, 0.0), |acc, c| acc * s + c)
    }

    /// Product of two polynomials.
    pub fn mul(&self, other: &Polynomial) -> Self {
        let mut c = vec![0.0; self.coeffs.len() + other.coeffs.len() - 1];
        for (i, x) in self.coeffs.iter().enumerate() {
            for (j, y) in other.coeffs.iter().enumerate() {
                c[i + j] += x * y;
            }
        }
        Self::trimmed(c)
    }

    /// Sum of two polynomials.
    pub fn add(&self, other: &Polynomial) -> Self {
        let n = self.coeffs.len().max(other.coeffs.len());
        let mut c = vec![0.0; n];
        for (k, x) in self.coeffs.iter().rev().enumerate() {
            c[n - 1 - k] += x;
        }
        for (k, y) in other.coeffs.iter().rev().enumerate() {
            c[n - 1 - k] += y;
        }
        Self::trimmed(c)
    }

    /// Roots (complex, sorted by real then imaginary part) as the eigenvalues of the balanced
    /// companion matrix — the method of numpy's `roots` and MATLAB's `roots`
    /// (Edelman & Murakami, "Polynomial roots from companion matrix eigenvalues", Math. Comp.
    /// 64 (1995)). Trailing zero coefficients give exact roots at the origin.
    /// The zero polynomial and constants have no roots.
    pub fn roots(&self) -> Result<Vec<Complex64>> {
        if self.is_zero() {
            return Ok(Vec::new());
        }
        let trailing = self.coeffs.iter().rev().take_while(|c| **c == 0.0).count();
        let core = &self.coeffs[..self.coeffs.len() - trailing];
        let n = core.len() - 1;
        let mut roots = vec![Complex64::new(0.0, 0.0); trailing];
        if n > 0 {
            let mut companion = DMatrix::zeros(n, n);
            for j in 0..n {
                companion[(0, j)] = -core[j + 1] / core[0];
            }
            for i in 1..n {
                companion[(i, i - 1)] = 1.0;
            }
            roots.extend(eigenvalues(&companion)?);
        }
        sort_complex(&mut roots);
        Ok(roots)
    }

    fn trimmed(c: Vec<f64>) -> Self {
        match c.iter().position(|x| *x != 0.0) {
            Some(i) => Self {
                coeffs: c[i..].to_vec(),
            },
            None => Self { coeffs: vec![0.0] },
        }
    }
}
