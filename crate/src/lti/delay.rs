//! Rational (Padé) approximation of a dead time, for places that need a finite-order model
//! (feedback loops, pole/zero analysis of a delayed loop).

use crate::error::{in_range, Result};
use crate::lti::TransferFunction;

/// Highest Padé order offered (beyond ~10 the coefficients span more than 10¹⁶).
pub const MAX_PADE_ORDER: usize = 10;

/// The `[n/n]` Padé approximant of `e^{−sT}`: `P(−sT)/P(sT)` with
/// `P(x) = Σₖ cₖ·xᵏ`, `cₖ = (2n−k)!·n! / ((2n)!·k!·(n−k)!)` — the same as python-control's
/// `pade(T, n)` (Golub & Van Loan, "Matrix Computations", §11.3). `delay` in seconds (≥ 0),
/// `order` in [1, [`MAX_PADE_ORDER`]]. A zero delay gives the constant 1.
pub fn pade(delay: f64, order: usize) -> Result<TransferFunction> {
    in_range("delay", delay, 0.0, f64::INFINITY)?;
    in_range("order", order as f64, 1.0, MAX_PADE_ORDER as f64)?;
    if delay == 0.0 {
        return TransferFunction::new(&[1.0], &[1.0], 0.0);
    }
    let n = order;
    let mut c = vec![1.0; n + 1];
    for k in 1..=n {
        c[k] = c[k - 1] * (n - k + 1) as f64 / (k * (2 * n - k + 1)) as f64;
    }
    // Highest power first: coefficient of s^k is cₖ·(±T)^k.
    let num: Vec<f64> = (0..=n)
        .rev()
        .map(|k| c[k] * (-delay).powi(k as i32))
        .collect();
    let den: Vec<f64> = (0..=n).rev().map(|k| c[k] * delay.powi(k as i32)).collect();
    TransferFunction::new(&num, &den, 0.0)
}
