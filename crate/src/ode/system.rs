//! The problem description an integrator needs: dimension, right-hand side, Jacobian.

use nalgebra::{DMatrix, DVector};

use crate::error::Result;
use crate::ode::jacobian::forward_difference_jacobian;

/// A system of first-order ODEs `dx/dt = f(t, x)` with `dim()` states.
pub trait OdeSystem {
    /// Number of states `n`.
    fn dim(&self) -> usize;

    /// Evaluate `dx = f(t, x)`; `dx` has length `n`. May fail (e.g. a model leaves its domain).
    fn rhs(&self, t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()>;

    /// The Jacobian `J = ∂f/∂x` (n×n) at `(t, x)`. The default is the forward-difference
    /// approximation of [`forward_difference_jacobian`] (step `√ε·max(|x_j|, 1)` per column);
    /// override it with an analytic Jacobian where one is available.
    fn jacobian(&self, t: f64, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<()> {
        forward_difference_jacobian(self, t, x, j)
    }

    /// The explicit time derivative `∂f/∂t` at `(t, x)`, needed by Rosenbrock methods for
    /// non-autonomous systems. Default: forward difference with step `√ε·max(|t|, 1)`.
    /// Systems with piecewise inputs should report their kinks as breakpoints (see
    /// [`Options::breakpoints`](crate::ode::Options)) so the difference never straddles one.
    fn time_derivative(&self, t: f64, x: &DVector<f64>, dfdt: &mut DVector<f64>) -> Result<()> {
        let dt = f64::EPSILON.sqrt() * t.abs().max(1.0);
        let mut f0 = DVector::zeros(self.dim());
        self.rhs(t, x, &mut f0)?;
        self.rhs(t + dt, x, dfdt)?;
        *dfdt -= f0;
        *dfdt /= dt;
        Ok(())
    }

    /// Name of state `i` used in error messages (default `x[i]`).
    fn state_name(&self, i: usize) -> String {
        format!("x[{i}]")
    }

    /// Largest allowed magnitude of state `i`; a trajectory past it is reported as diverged.
    /// Default `1e12`.
    fn state_bound(&self, _i: usize) -> f64 {
        1e12
    }
}
