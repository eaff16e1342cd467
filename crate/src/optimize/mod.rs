//! Generic, model-agnostic optimisers: a bounded (optionally constrained) derivative-free
//! minimiser and a bounded nonlinear least-squares solver.
//!
//! Both know nothing of drives or controllers: they see a vector of parameters `x` inside a box
//! ([`Bounds`]) and a closure that may fail. A failing evaluation (an unstable design, a diverging
//! simulation: an `Err` or a non-finite number) is never fatal: the point is treated as infeasible
//! (+∞) and the search goes on elsewhere.
//!
//! - [`nelder_mead()`] / [`nelder_mead_constrained`]: Nelder–Mead simplex, the same iteration as
//!   `scipy.optimize.minimize(method='Nelder-Mead')` (bounds by clipping), constraints
//!   `g_j(x) ≤ 0` by an adaptive exact penalty, optional deterministic multi-start. Used for
//!   controller tuning ("minimise ITAE subject to overshoot ≤ 10 %") and on nonlinear models.
//! - [`least_squares()`]: Levenberg–Marquardt with Moré's scaling and projection onto the bounds,
//!   stopping like `scipy.optimize.least_squares`; parameter standard errors from the Jacobian at
//!   the optimum. Used for parameter identification from measured data.
//!
//! Everything is deterministic: the same inputs give bit-identical results. Both report progress
//! once per iteration through a callback that may cancel the run ([`Control::Cancel`]); the best
//! point found so far is then returned with [`Termination::Cancelled`].
//!
//! ```
//! use servodyn::optimize::{
//!     least_squares, nelder_mead_constrained, no_progress, Bounds, Evaluation,
//!     LeastSquaresOptions, NelderMeadOptions, StandardErrors,
//! };
//! // Tuning: minimise (k − 3)² + (τ − 2)² subject to k + τ ≤ 4 (g = k + τ − 4 ≤ 0), in a box.
//! let bounds = Bounds::new(vec![0.0, 0.0], vec![5.0, 5.0])?;
//! let best = nelder_mead_constrained(
//!     |x| Ok(Evaluation { value: (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2),
//!                         constraints: vec![x[0] + x[1] - 4.0] }),
//!     &[0.5, 0.5], &bounds, &NelderMeadOptions::default(), no_progress)?;
//! assert!(best.feasible && best.constraints[0].holds && (best.x[0] - 2.5).abs() < 1e-3);
//!
//! // Identification: fit y = a·e^(−t/τ) to samples.
//! let t: Vec<f64> = (0..20).map(|i| 0.1 * i as f64).collect();
//! let y: Vec<f64> = t.iter().map(|t| 2.0 * (-t / 0.5).exp() + 0.01 * (7.0 * t).sin()).collect();
//! let fit = least_squares(
//!     |p| Ok(t.iter().zip(&y).map(|(t, y)| p[0] * (-t / p[1]).exp() - y).collect()),
//!     &[1.0, 1.0], &Bounds::unbounded(2), &LeastSquaresOptions::default(), no_progress)?;
//! assert!((fit.x[1] - 0.5).abs() < 0.01);
//! assert!(matches!(fit.standard_errors, StandardErrors::Defined { .. }));
//! # Ok::<(), servodyn::Error>(())
//! ```

pub mod bounds;
pub mod jacobian;
pub mod least_squares;
pub mod merit;
pub mod multistart;
pub mod nelder_mead;
mod simplex;

pub use bounds::Bounds;
pub use jacobian::{Difference, StandardErrors};
pub use least_squares::{least_squares, Fit, LeastSquaresOptions};
pub use merit::{ConstraintStatus, Evaluation};
pub use nelder_mead::{nelder_mead, nelder_mead_constrained, Minimum, NelderMeadOptions};

/// What an optimiser tells its caller once per iteration (e.g. to drive a progress bar in a worker).
#[derive(Debug, Clone, Copy)]
pub struct Progress<'a> {
    /// Iterations completed so far (over all starts of a multi-start run).
    pub iteration: usize,
    /// Objective (or residual) evaluations so far, failed ones included.
    pub evaluations: usize,
    /// Best point found so far.
    pub best_x: &'a [f64],
    /// Objective value at `best_x`; for least squares the cost ½‖r‖².
    pub best_value: f64,
    /// Size of the search region, in the units of `x`: for Nelder–Mead the simplex size
    /// `max_i ‖v_i − v_best‖_∞` (the quantity `xatol` tests), for least squares the Euclidean
    /// norm of the step just accepted.
    pub size: f64,
}

/// The caller's answer to a [`Progress`] report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on iterating.
    Continue,
    /// Stop now and return the best point so far, marked [`Termination::Cancelled`].
    Cancel,
}

/// Why an optimiser stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// Nelder–Mead: the simplex is smaller than `xatol` and its values spread less than `fatol`.
    SimplexConverged,
    /// Least squares: the relative cost reduction of a good step fell below `ftol`.
    CostTolerance,
    /// Least squares: the step fell below `xtol · (xtol + ‖x‖)`.
    StepTolerance,
    /// Least squares: the scaled gradient `‖v ⊙ Jᵀr‖_∞` fell below `gtol`.
    GradientTolerance,
    /// Nelder–Mead: the iteration limit was reached before convergence.
    MaxIterations,
    /// The evaluation limit was reached before convergence.
    MaxEvaluations,
    /// The progress callback answered [`Control::Cancel`].
    Cancelled,
}

impl Termination {
    /// Whether the run stopped because a convergence test was met (not a limit or a cancel).
    pub fn converged(self) -> bool {
        matches!(
            self,
            Termination::SimplexConverged
                | Termination::CostTolerance
                | Termination::StepTolerance
                | Termination::GradientTolerance
        )
    }
}

/// A callback that never cancels, for callers who do not follow progress.
pub fn no_progress(_: &Progress) -> Control {
    Control::Continue
}
