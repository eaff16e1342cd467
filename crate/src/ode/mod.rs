//! Adaptive integrators for `dx/dt = f(t, x)`: an explicit Dormand–Prince 5(4) pair, an L-stable
//! Rosenbrock method (RODAS4) for stiff problems, and an automatic choice between them.
//!
//! Every solver controls the local error in the weighted RMS norm of Hairer, Nørsett & Wanner,
//! *Solving Ordinary Differential Equations I* (2nd ed., 1993), eq. II.4.11:
//! `‖e‖ = sqrt(1/n · Σ (e_i / (atol + rtol·max(|x_i|, |x̂_i|)))²)`, and a step is accepted when
//! `‖e‖ ≤ 1`. Output is produced on a uniform grid from each method's continuous (dense) output,
//! never by taking step points. A simulation that cannot continue returns
//! [`Error::Simulation`](crate::error::Error::Simulation) with the time and the offending state.

mod controller;
mod dense;
mod dopri5;
mod driver;
mod jacobian;
mod rodas4;
mod system;

pub use dense::{DenseCurve, DenseOutput, DenseStep};
pub use driver::{solve, solve_dense};
pub use jacobian::{central_difference_jacobian, forward_difference_jacobian};
pub use system::OdeSystem;

/// Smallest relative tolerance a run accepts.
pub const MIN_RTOL: f64 = 1e-13;

/// Which integration method to use.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Dormand–Prince 5(4) explicit Runge–Kutta pair (HNW I, §II.5, Table 5.2) with PI step
    /// control and Hairer's stiffness test; best for non-stiff problems.
    Dopri5,
    /// RODAS4, the 6-stage L-stable stiffly accurate Rosenbrock method of order 4(3)
    /// (Hairer & Wanner, *Solving ODEs II*, §IV.7), using the Jacobian and an LU factorisation.
    Rodas4,
    /// Start with [`Method::Dopri5`]; switch to [`Method::Rodas4`] for the rest of the run
    /// when the stiffness test fires (the steps are limited by stability, not accuracy).
    #[default]
    Auto,
}

/// Solver settings.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Options {
    /// The method (default [`Method::Auto`]).
    pub method: Method,
    /// Relative tolerance (default 1e-6), allowed range [1e-13, 1].
    pub rtol: f64,
    /// Absolute tolerance in state units (default 1e-9), allowed range [1e-300, 1e6].
    pub atol: f64,
    /// Absolute tolerance of each state (state units), replacing `atol` when not empty (default
    /// empty): one per state, each in [1e-300, 1e6], for states of very different scales (e.g.
    /// positions in cm next to pressures in daN/cm²).
    #[serde(default)]
    pub state_atol: Vec<f64>,
    /// Largest number of attempted steps (accepted + rejected) before giving up (default 100 000).
    pub max_steps: usize,
    /// Smallest step size in s; a step that must shrink below it stops the run (default 1e-14).
    pub h_min: f64,
    /// Largest step size in s (default: unlimited, `f64::INFINITY`).
    pub h_max: f64,
    /// Number of points of the uniform output grid, including both ends (default 501, ≥ 2).
    pub n_output: usize,
    /// Times inside the interval where `f` is not smooth (e.g. the edges of an input pulse). The
    /// integrator ends a step exactly at each and restarts there, so no step straddles a kink.
    pub breakpoints: Vec<f64>,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            method: Method::Auto,
            rtol: 1e-6,
            atol: 1e-9,
            state_atol: Vec::new(),
            max_steps: 100_000,
            h_min: 1e-14,
            h_max: f64::INFINITY,
            n_output: 501,
            breakpoints: Vec::new(),
        }
    }
}

/// Work done by a run.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Stats {
    /// Accepted steps.
    pub steps_accepted: usize,
    /// Rejected steps (error test failed or a stage was not finite).
    pub steps_rejected: usize,
    /// Right-hand-side evaluations made by the integrator itself (those inside a
    /// finite-difference Jacobian or time derivative are not counted here; see
    /// `jacobian_evaluations`).
    pub rhs_evaluations: usize,
    /// Jacobian evaluations (analytic or finite-difference).
    pub jacobian_evaluations: usize,
    /// LU factorisations of `I/(γh) − J`.
    pub lu_decompositions: usize,
    /// The method that produced the result: `Dopri5`, `Rodas4`, or `Auto` when the run switched.
    pub method_used: Method,
    /// For [`Method::Auto`]: the time in s at which the stiffness test switched to RODAS4, if it did.
    pub switched_to_stiff_at: Option<f64>,
}

/// A trajectory on a uniform time grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Output times in s, uniform from `t0` to `t_end`.
    pub t: Vec<f64>,
    /// States at the output times (`x[k]` belongs to `t[k]`).
    pub x: Vec<nalgebra::DVector<f64>>,
    /// Work statistics.
    pub stats: Stats,
}
