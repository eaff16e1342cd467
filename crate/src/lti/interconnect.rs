//! Block-diagram algebra in state space: series, parallel and feedback connections.
//!
//! Working in state space keeps the conditioning of each block (no polynomial expansion).
//! Dead times are carried exactly where the result can still be written as a delayed output:
//! in series (SISO delays commute, so they add) and in parallel when both branches share the
//! same delay. Anywhere else the caller must first replace the delay by a Padé approximation.

use nalgebra::{DMatrix, DVector, RowDVector};

use crate::error::{Error, Result};
use crate::lti::StateSpace;

/// Sign of the fed-back signal: `Negative` gives `G/(1 + G·H)`, `Positive` gives `G/(1 − G·H)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "lowercase")]
pub enum FeedbackSign {
    /// `G/(1 + G·H)`.
    Negative,
    /// `G/(1 − G·H)`.
    Positive,
}

impl FeedbackSign {
    fn sigma(self) -> f64 {
        match self {
            FeedbackSign::Negative => -1.0,
            FeedbackSign::Positive => 1.0,
        }
    }
}

/// `g2 · g1`: the output of `g1` drives `g2`. States are `[x1; x2]`.
pub fn series(g1: &StateSpace, g2: &StateSpace) -> Result<StateSpace> {
    let (n1, n2) = (g1.order(), g2.order());
    let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
    a.view_mut((0, 0), (n1, n1)).copy_from(&g1.a);
    a.view_mut((n1, n1), (n2, n2)).copy_from(&g2.a);
    a.view_mut((n1, 0), (n2, n1)).copy_from(&(&g2.b * &g1.c));
    let b = stack(&g1.b, &(&g2.b * g1.d));
    let c = concat(&(&g1.c * g2.d), &g2.c);
    StateSpace::new(a, b, c, g2.d * g1.d, g1.delay + g2.delay)
}

/// `g1 + g2`, both fed by the same input. The branches must share the same dead time.
pub fn parallel(g1: &StateSpace, g2: &StateSpace) -> Result<StateSpace> {
    if g1.delay != g2.delay {
        return Err(Error::Invalid {
            what: format!(
                "parallel branches with different dead times ({} s and {} s) need a Padé approximation",
                g1.delay, g2.delay
            ),
        });
    }
    let (n1, n2) = (g1.order(), g2.order());
    let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
    a.view_mut((0, 0), (n1, n1)).copy_from(&g1.a);
    a.view_mut((n1, n1), (n2, n2)).copy_from(&g2.a);
    StateSpace::new(
        a,
        stack(&g1.b, &g2.b),
        concat(&g1.c, &g2.c),
        g1.d + g2.d,
        g1.delay,
    )
}

/// Closed loop of forward path `g` and feedback path `h`: `G/(1 − σ·G·H)` with σ = −1 for
/// negative feedback. Fails on an algebraic loop (`1 − σ·D_g·D_h = 0`) and on any dead time
/// inside the loop (replace it by a Padé approximation first).
pub fn feedback(g: &StateSpace, h: &StateSpace, sign: FeedbackSign) -> Result<StateSpace> {
    if g.delay != 0.0 || h.delay != 0.0 {
        return Err(Error::Invalid {
            what: "a dead time inside a feedback loop needs a Padé approximation".into(),
        });
    }
    let s = sign.sigma();
    let det = 1.0 - s * g.d * h.d;
    if det.abs() < 1e-12 {
        return Err(Error::Invalid {
            what: "feedback forms an algebraic loop (1 − σ·D_G·D_H = 0)".into(),
        });
    }
    let k = 1.0 / det;
    let (n1, n2) = (g.order(), h.order());
    let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
    a.view_mut((0, 0), (n1, n1))
        .copy_from(&(&g.a + &g.b * (k * s * h.d) * &g.c));
    a.view_mut((0, n1), (n1, n2))
        .copy_from(&(&g.b * (k * s) * &h.c));
    a.view_mut((n1, 0), (n2, n1)).copy_from(&(&h.b * k * &g.c));
    a.view_mut((n1, n1), (n2, n2))
        .copy_from(&(&h.a + &h.b * (k * s * g.d) * &h.c));
    let b = stack(&(&g.b * k), &(&h.b * (k * g.d)));
    let c = concat(&(&g.c * k), &(&h.c * (k * s * g.d)));
    StateSpace::new(a, b, c, k * g.d, 0.0)
}

fn stack(top: &DVector<f64>, bottom: &DVector<f64>) -> DVector<f64> {
    DVector::from_iterator(
        top.len() + bottom.len(),
        top.iter().chain(bottom.iter()).copied(),
    )
}

fn concat(left: &RowDVector<f64>, right: &RowDVector<f64>) -> RowDVector<f64> {
    RowDVector::from_iterator(
        left.len() + right.len(),
        left.iter().chain(right.iter()).copied(),
    )
}
