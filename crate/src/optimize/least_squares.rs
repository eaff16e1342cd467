//! Bounded nonlinear least squares `min_x ½‖r(x)‖²` by Levenberg–Marquardt.
//!
//! Each step solves the damped Gauss–Newton system `(JᵀJ + μ·D²) p = −Jᵀr` (as the equivalent
//! linear least-squares problem `[J; √μ·D] p ≈ [−r; 0]`, by QR, for accuracy) with the scaling of
//! J. J. Moré, "The Levenberg–Marquardt algorithm: implementation and theory", Lecture Notes in
//! Math. 630 (1978): `D = diag(d_j)`, `d_j` the largest norm column `j` of `J` has had so far
//! (1 for a zero column), which makes the method invariant to the units of the parameters. The
//! damping `μ` (dimensionless thanks to `D`, starting at 10⁻³) follows the gain ratio
//! `ρ = actual / predicted reduction` as in H. B. Nielsen, "Damping parameter in Marquardt's
//! method", IMM-REP-1999-05: on success `μ ← μ·max(⅓, 1 − (2ρ − 1)³)`, on failure `μ ← μ·ν`,
//! `ν ← 2ν`.
//!
//! Bounds, by projection with an active set: a parameter on a bound whose gradient points out of
//! the box is held for the step; the others take the damped step, which is then clipped into the
//! box; the gain ratio uses the clipped step, so a projection that spoils the step is rejected and
//! the damping grows until a short (gradient-like) step succeeds.
//!
//! Stopping follows `scipy.optimize.least_squares(method='trf')`, whose optimum the tests compare
//! against: `gtol` on `‖v ⊙ Jᵀr‖_∞` with Coleman–Li's `v` (distance to the bound the gradient
//! points to, 1 if unbounded); `ftol` when a step with `ρ > ¼` reduces the cost by less than
//! `ftol · cost`; `xtol` when a step is shorter than `xtol · (xtol + ‖x‖)`. A residual evaluation
//! that fails at a trial point (an `Err` or a non-finite value), or at a point of the difference
//! stencil around it, rejects that step; a change in the number of residuals is an error.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::jacobian::{jacobian, residuals_at, standard_errors, Difference, StandardErrors};
use super::{Bounds, Control, Progress, Termination};
use crate::error::{in_range, Error, Result};

/// Initial damping (relative to `D²`), Nielsen's τ.
const INITIAL_DAMPING: f64 = 1e-3;
/// Gain ratio a step needs to count for the `ftol` test (scipy's).
const GOOD_RATIO: f64 = 0.25;

/// Settings of a least-squares fit. Defaults are scipy's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct LeastSquaresOptions {
    /// Relative cost reduction below which a good step ends the fit. Allowed `[0, ∞)`; 1e-8.
    pub ftol: f64,
    /// Relative step length below which the fit ends. Allowed `[0, ∞)`; 1e-8.
    pub xtol: f64,
    /// Scaled gradient norm below which the fit ends. Allowed `[0, ∞)`; 1e-8.
    pub gtol: f64,
    /// Limit on residual evaluations at trial points (the start included, Jacobian evaluations
    /// not, as scipy's `max_nfev`); `None` gives 100·n. Allowed `≥ 1`.
    pub max_evaluations: Option<usize>,
    /// Finite-difference scheme of the Jacobian.
    pub jacobian: Difference,
}

impl Default for LeastSquaresOptions {
    fn default() -> Self {
        LeastSquaresOptions {
            ftol: 1e-8,
            xtol: 1e-8,
            gtol: 1e-8,
            max_evaluations: None,
            jacobian: Difference::Forward,
        }
    }
}

impl LeastSquaresOptions {
    fn validate(&self) -> Result<()> {
        in_range("ftol", self.ftol, 0.0, f64::INFINITY)?;
        in_range("xtol", self.xtol, 0.0, f64::INFINITY)?;
        in_range("gtol", self.gtol, 0.0, f64::INFINITY)?;
        if self.max_evaluations == Some(0) {
            return Err(Error::OutOfRange {
                field: "max_evaluations".into(),
                value: 0.0,
                min: 1.0,
                max: f64::INFINITY,
            });
        }
        Ok(())
    }
}

/// The result of a least-squares fit.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// Fitted parameters.
    pub x: Vec<f64>,
    /// `½‖r(x)‖²` at `x`.
    pub cost: f64,
    /// `½‖r(x0)‖²`, the cost before fitting.
    pub initial_cost: f64,
    /// `‖r(x)‖` (Euclidean).
    pub residual_norm: f64,
    /// `r(x)`.
    pub residuals: Vec<f64>,
    /// Accepted steps.
    pub iterations: usize,
    /// Residual evaluations at trial points, the start included (scipy's `nfev`).
    pub evaluations: usize,
    /// Jacobians computed or attempted (scipy's `njev`).
    pub jacobian_evaluations: usize,
    /// Residual evaluations spent on finite differences: n (forward) or up to 2n (central)
    /// per Jacobian.
    pub difference_evaluations: usize,
    /// The m×n Jacobian `∂r_i/∂x_j` at `x`.
    pub jacobian: DMatrix<f64>,
    /// Parameter standard errors from `jacobian` (see [`standard_errors`]).
    pub standard_errors: StandardErrors,
    /// Why the fit stopped.
    pub termination: Termination,
    /// Cost after each accepted step (for a convergence plot).
    pub history: Vec<f64>,
}

/// Minimise `½‖residuals(x)‖²` over the box `bounds` from `x0` (inside the box).
/// `progress` is called after each accepted step and may cancel (the current point, which is the
/// best so far, is then returned). Errors: invalid options, bounds or start (naming the field and
/// its range); residuals that fail at `x0` or around it (the first Jacobian), or change length.
pub fn least_squares<R, P>(
    mut residuals: R,
    x0: &[f64],
    bounds: &Bounds,
    options: &LeastSquaresOptions,
    mut progress: P,
) -> Result<Fit>
where
    R: FnMut(&[f64]) -> Result<Vec<f64>>,
    P: FnMut(&Progress) -> Control,
{
    bounds.check_start(x0)?;
    options.validate()?;
    let n = x0.len();
    let max_evaluations = options.max_evaluations.unwrap_or(100 * n);
    let mut x = x0.to_vec();
    let mut r = residuals_at(&mut residuals, &x, None)?;
    let m = r.len();
    let (mut evaluations, mut jacobian_evaluations, mut difference_calls) = (1, 1, 0);
    let mut jac = jacobian(
        &mut residuals,
        &x,
        &r,
        bounds,
        options.jacobian,
        &mut difference_calls,
    )?;
    let mut cost = crate::error::finite("cost ½‖r‖² at x0", half_norm2(&r))?;
    let initial_cost = cost;
    let mut scale = vec![0.0; n];
    update_scale(&mut scale, &jac);
    let (mut mu, mut nu) = (INITIAL_DAMPING, 2.0);
    let (mut iterations, mut history) = (0, Vec::new());
    let termination = 'outer: loop {
        let g = jac.transpose() * DVector::from_column_slice(&r);
        if scaled_gradient_norm(&x, g.as_slice(), bounds) < options.gtol {
            break Termination::GradientTolerance;
        }
        let free: Vec<usize> = (0..n).filter(|&j| is_free(x[j], g[j], bounds, j)).collect();
        let (accepted, step_norm, done) = loop {
            if evaluations >= max_evaluations {
                break 'outer Termination::MaxEvaluations;
            }
            let p = damped_step(&jac, &r, &scale, mu, &free, g.as_slice());
            let mut trial: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a + b).collect();
            bounds.clip(&mut trial);
            let s = DVector::from_iterator(n, trial.iter().zip(&x).map(|(t, a)| t - a));
            let predicted = -(g.dot(&s) + 0.5 * (&jac * &s).norm_squared());
            evaluations += 1;
            let trial_r = match residuals_at(&mut residuals, &trial, Some(m)) {
                Err(e @ Error::Dimension { .. }) => return Err(e),
                r => r.ok(),
            };
            let trial_cost = trial_r.as_deref().map_or(f64::INFINITY, half_norm2);
            let actual = cost - trial_cost;
            let ratio = if predicted > 0.0 {
                actual / predicted
            } else {
                f64::NEG_INFINITY
            };
            // A good step is taken only if the Jacobian can be had there too; a point whose
            // neighbourhood fails to evaluate is rejected like a failed trial.
            let new_jac = match &trial_r {
                Some(tr) if actual > 0.0 && ratio > 0.0 => {
                    jacobian_evaluations += 1;
                    let at = jacobian(
                        &mut residuals,
                        &trial,
                        tr,
                        bounds,
                        options.jacobian,
                        &mut difference_calls,
                    );
                    match at {
                        Err(e @ Error::Dimension { .. }) => return Err(e),
                        j => j.ok(),
                    }
                }
                _ => None,
            };
            let accepted = new_jac.is_some();
            if accepted {
                mu *= (1.0 - (2.0 * ratio - 1.0).powi(3)).max(1.0 / 3.0);
                nu = 2.0;
            } else {
                mu *= nu;
                nu *= 2.0;
            }
            let x_norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            let done = if actual < options.ftol * cost && ratio > GOOD_RATIO {
                Some(Termination::CostTolerance)
            } else if s.norm() < options.xtol * (options.xtol + x_norm) {
                Some(Termination::StepTolerance)
            } else {
                None
            };
            if let (Some(j), Some(tr)) = (new_jac, trial_r) {
                (x, r, cost, jac) = (trial, tr, trial_cost, j);
            }
            if accepted || done.is_some() {
                break (accepted, s.norm(), done);
            }
        };
        if accepted {
            iterations += 1;
            update_scale(&mut scale, &jac);
            history.push(cost);
            let report = Progress {
                iteration: iterations,
                evaluations,
                best_x: &x,
                best_value: cost,
                size: step_norm,
            };
            if progress(&report) == Control::Cancel {
                break Termination::Cancelled;
            }
        }
        if let Some(t) = done {
            break t;
        }
    };
    Ok(Fit {
        standard_errors: standard_errors(&jac, &r),
        residual_norm: (2.0 * cost).sqrt(),
        x,
        cost,
        initial_cost,
        residuals: r,
        iterations,
        evaluations,
        jacobian_evaluations,
        difference_evaluations: difference_calls,
        jacobian: jac,
        termination,
        history,
    })
}

fn half_norm2(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// Moré's scaling: `d_j ← max(d_j, ‖J_{:,j}‖)`, and 1 while a column has only been zero.
fn update_scale(scale: &mut [f64], jac: &DMatrix<f64>) {
    for (j, d) in scale.iter_mut().enumerate() {
        *d = d.max(jac.column(j).norm());
    }
    scale
        .iter_mut()
        .filter(|d| **d == 0.0)
        .for_each(|d| *d = 1.0);
}

/// Whether parameter `j` may move in this step: not on a bound that its descent direction `−g`
/// points out of, and not fixed by equal bounds.
fn is_free(x: f64, g: f64, bounds: &Bounds, j: usize) -> bool {
    let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
    !(lo == hi || (x <= lo && g > 0.0) || (x >= hi && g < 0.0))
}

/// `‖v ⊙ g‖_∞` with Coleman–Li's scaling `v` (as scipy's `CL_scaling_vector`): the distance to
/// the bound that `−g` points to, or 1 where that side is unbounded.
fn scaled_gradient_norm(x: &[f64], g: &[f64], bounds: &Bounds) -> f64 {
    (0..x.len())
        .map(|j| {
            let v = if g[j] < 0.0 && bounds.upper()[j].is_finite() {
                bounds.upper()[j] - x[j]
            } else if g[j] > 0.0 && bounds.lower()[j].is_finite() {
                x[j] - bounds.lower()[j]
            } else {
                1.0
            };
            (v * g[j]).abs()
        })
        .fold(0.0, f64::max)
}

/// The damped Gauss–Newton step on the free parameters (zero on the others): the least-squares
/// solution of `[J_F; √μ·D_F] p_F ≈ [−r; 0]`. Falls back to the scaled gradient step
/// `−g_j / (μ d_j²)` if the triangular factor is singular (it cannot be while `μ·d_j² > 0`).
fn damped_step(
    jac: &DMatrix<f64>,
    r: &[f64],
    scale: &[f64],
    mu: f64,
    free: &[usize],
    g: &[f64],
) -> Vec<f64> {
    let (m, k) = (jac.nrows(), free.len());
    let mut p = vec![0.0; jac.ncols()];
    if k == 0 {
        return p;
    }
    let mut a = DMatrix::zeros(m + k, k);
    for (c, &j) in free.iter().enumerate() {
        a.view_mut((0, c), (m, 1)).copy_from(&jac.column(j));
        a[(m + c, c)] = mu.sqrt() * scale[j];
    }
    let mut b = DVector::zeros(m + k);
    b.rows_mut(0, m).copy_from(&-DVector::from_column_slice(r));
    let qr = a.qr();
    let qtb = qr.q().transpose() * b;
    let solved = qr.r().solve_upper_triangular(&qtb);
    for (c, &j) in free.iter().enumerate() {
        p[j] = solved
            .as_ref()
            .map_or(-g[j] / (mu * scale[j] * scale[j]), |s| s[c]);
    }
    p
}
