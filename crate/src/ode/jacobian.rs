//! Finite-difference Jacobians of an [`OdeSystem`].

use nalgebra::{DMatrix, DVector};

use crate::error::Result;
use crate::ode::OdeSystem;

/// Forward-difference Jacobian `J[:, j] ≈ (f(t, x + δ_j e_j) − f(t, x)) / δ_j` with
/// `δ_j = √ε · max(|x_j|, 1)` (Dennis & Schnabel, *Numerical Methods for Unconstrained
/// Optimization*, §5.4: the step balancing truncation and round-off for a first-order formula).
/// Costs `n + 1` evaluations of `f`.
pub fn forward_difference_jacobian<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    x: &DVector<f64>,
    j: &mut DMatrix<f64>,
) -> Result<()> {
    let n = sys.dim();
    let mut f0 = DVector::zeros(n);
    sys.rhs(t, x, &mut f0)?;
    let mut xp = x.clone();
    let mut fp = DVector::zeros(n);
    for c in 0..n {
        let delta = f64::EPSILON.sqrt() * x[c].abs().max(1.0);
        xp[c] = x[c] + delta;
        sys.rhs(t, &xp, &mut fp)?;
        xp[c] = x[c];
        j.set_column(c, &((&fp - &f0) / delta));
    }
    Ok(())
}

/// Central-difference Jacobian `J[:, j] ≈ (f(x + δ_j e_j) − f(x − δ_j e_j)) / (2δ_j)` with
/// `δ_j = rel_step · max(|x_j|, scale_j)`. Its truncation error is O(δ²), so a step near
/// `ε^{1/3} ≈ 6e-6` (relative to the state's scale) balances it against round-off.
/// `scale` gives each state's typical magnitude (so a state that is zero at the operating
/// point still gets a step sized to its physics). Costs `2n` evaluations of `f`.
pub fn central_difference_jacobian<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    x: &DVector<f64>,
    scale: &DVector<f64>,
    rel_step: f64,
    j: &mut DMatrix<f64>,
) -> Result<()> {
    let n = sys.dim();
    let mut xp = x.clone();
    let mut fp = DVector::zeros(n);
    let mut fm = DVector::zeros(n);
    for c in 0..n {
        let delta = rel_step * x[c].abs().max(scale[c]);
        xp[c] = x[c] + delta;
        sys.rhs(t, &xp, &mut fp)?;
        xp[c] = x[c] - delta;
        sys.rhs(t, &xp, &mut fm)?;
        xp[c] = x[c];
        j.set_column(c, &((&fp - &fm) / (2.0 * delta)));
    }
    Ok(())
}
