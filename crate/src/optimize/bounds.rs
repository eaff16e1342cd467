//! Box bounds `lower ≤ x ≤ upper` on the parameters of an optimisation, and their checks.

use crate::error::{finite, Error, Result};

/// Lower and upper bounds on each parameter, in the parameter's own unit. An infinite bound
/// (`f64::NEG_INFINITY` / `f64::INFINITY`) means "no bound on that side".
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Bounds {
    /// Bounds from two equally long lists. Errors: a NaN bound (`bounds.lower[i]`), a length
    /// mismatch, or `lower[i] > upper[i]` (the error names `bounds.lower[i]` and its allowed range
    /// `[-∞, upper[i]]`).
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self> {
        if lower.len() != upper.len() {
            return Err(Error::Dimension {
                field: "bounds.upper".into(),
                expected: format!("{} entries (as bounds.lower)", lower.len()),
                got: upper.len().to_string(),
            });
        }
        for (i, (&lo, &hi)) in lower.iter().zip(&upper).enumerate() {
            if lo.is_nan() {
                return Err(Error::NotFinite {
                    field: format!("bounds.lower[{i}]"),
                    value: lo,
                });
            }
            if hi.is_nan() {
                return Err(Error::NotFinite {
                    field: format!("bounds.upper[{i}]"),
                    value: hi,
                });
            }
            if lo > hi || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
                return Err(Error::OutOfRange {
                    field: format!("bounds.lower[{i}]"),
                    value: lo,
                    min: f64::NEG_INFINITY,
                    max: hi,
                });
            }
        }
        Ok(Bounds { lower, upper })
    }

    /// No bound on any of `n` parameters.
    pub fn unbounded(n: usize) -> Self {
        Bounds {
            lower: vec![f64::NEG_INFINITY; n],
            upper: vec![f64::INFINITY; n],
        }
    }

    /// Number of parameters.
    pub fn len(&self) -> usize {
        self.lower.len()
    }

    /// Whether there are no parameters at all.
    pub fn is_empty(&self) -> bool {
        self.lower.is_empty()
    }

    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Whether every bound is finite (required for a multi-start, which samples the box).
    pub fn is_finite(&self) -> bool {
        self.lower.iter().chain(&self.upper).all(|v| v.is_finite())
    }

    /// `x` with each coordinate clipped into `[lower_i, upper_i]` (in place).
    pub fn clip(&self, x: &mut [f64]) {
        for ((v, &lo), &hi) in x.iter_mut().zip(&self.lower).zip(&self.upper) {
            *v = v.clamp(lo, hi);
        }
    }

    /// Check a starting point: the right length, finite, inside the box. Errors name `x0[i]`
    /// and its allowed range.
    pub fn check_start(&self, x0: &[f64]) -> Result<()> {
        if x0.is_empty() {
            return Err(Error::Empty { field: "x0".into() });
        }
        if x0.len() != self.len() {
            return Err(Error::Dimension {
                field: "x0".into(),
                expected: format!("{} entries (as the bounds)", self.len()),
                got: x0.len().to_string(),
            });
        }
        for (i, &v) in x0.iter().enumerate() {
            let field = format!("x0[{i}]");
            finite(&field, v)?;
            let (min, max) = (self.lower[i], self.upper[i]);
            if v < min || v > max {
                return Err(Error::OutOfRange {
                    field,
                    value: v,
                    min,
                    max,
                });
            }
        }
        Ok(())
    }
}
