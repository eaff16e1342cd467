//! State-space models `ẋ = A x + B u`, `y = C x + D u`, with an optional output dead time.

use nalgebra::{DMatrix, DVector, RowDVector};

use crate::error::{all_finite, Error, Result};
use crate::lti::MAX_ORDER;

/// A single-input single-output state-space model with `n` states.
/// `delay` (s, ≥ 0) delays the output exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// n×n dynamics matrix.
    pub a: DMatrix<f64>,
    /// n input column.
    pub b: DVector<f64>,
    /// n output row.
    pub c: RowDVector<f64>,
    /// Direct feed-through.
    pub d: f64,
    /// Output dead time in seconds.
    pub delay: f64,
}

impl StateSpace {
    /// Build and validate: square A, matching B and C, finite entries, order ≤ [`MAX_ORDER`],
    /// delay finite and ≥ 0.
    pub fn new(
        a: DMatrix<f64>,
        b: DVector<f64>,
        c: RowDVector<f64>,
        d: f64,
        delay: f64,
    ) -> Result<Self> {
        let n = a.nrows();
        if a.ncols() != n {
            return Err(Error::Dimension {
                field: "A".into(),
                expected: format!("{n}×{n}"),
                got: format!("{}×{}", a.nrows(), a.ncols()),
            });
        }
        if n > MAX_ORDER {
            return Err(Error::OrderTooHigh {
                field: "A".into(),
                order: n,
                max: MAX_ORDER,
            });
        }
        if b.len() != n {
            return Err(Error::Dimension {
                field: "B".into(),
                expected: format!("{n}×1"),
                got: format!("{}×1", b.len()),
            });
        }
        if c.len() != n {
            return Err(Error::Dimension {
                field: "C".into(),
                expected: format!("1×{n}"),
                got: format!("1×{}", c.len()),
            });
        }
        all_finite("A", a.as_slice())?;
        all_finite("B", b.as_slice())?;
        all_finite("C", c.as_slice())?;
        all_finite("D", &[d])?;
        crate::error::in_range("delay", delay, 0.0, f64::INFINITY)?;
        Ok(Self { a, b, c, d, delay })
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }
}
