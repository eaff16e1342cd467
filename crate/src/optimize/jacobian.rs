//! Finite-difference Jacobians of residual vectors, and parameter standard errors from them.
//!
//! Steps follow scipy's `approx_derivative` (J. Nocedal and S. J. Wright, "Numerical
//! Optimization", 2nd ed., §8.1, for the choice of step): forward differences use
//! `h_i = √ε · max(1, |x_i|)` signed like `x_i` (+ for 0), central differences
//! `h_i = ε^{1/3} · max(1, |x_i|)`, ε the machine epsilon; `h_i` is rounded so that `x_i + h_i` is
//! exact. Near a bound a forward step flips to the side that stays inside the box, or shrinks to the
//! room left; a central step that does not fit falls back to that forward rule.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::Bounds;
use crate::error::{Error, Result};

/// Finite-difference scheme for the Jacobian.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "lowercase")]
pub enum Difference {
    /// One extra residual evaluation per parameter, error O(h) (scipy's '2-point').
    #[default]
    Forward,
    /// Two per parameter, error O(h²) (scipy's '3-point' away from bounds).
    Central,
}

/// Evaluate the residuals at `x`, checking their number (`m`, when known) and finiteness.
pub(crate) fn residuals_at<R>(residuals: &mut R, x: &[f64], m: Option<usize>) -> Result<Vec<f64>>
where
    R: FnMut(&[f64]) -> Result<Vec<f64>>,
{
    let r = residuals(x)?;
    if r.is_empty() {
        return Err(Error::Empty {
            field: "residuals".into(),
        });
    }
    if let Some(m) = m.filter(|&m| m != r.len()) {
        return Err(Error::Dimension {
            field: "residuals".into(),
            expected: format!("{m} values (as at the start)"),
            got: r.len().to_string(),
        });
    }
    crate::error::all_finite("residuals", &r)?;
    Ok(r)
}

/// A forward step for coordinate `x` in `[lo, hi]`: `±h`, whichever fits, else the larger room.
fn one_sided_step(x: f64, lo: f64, hi: f64) -> f64 {
    let h = f64::EPSILON.sqrt() * x.abs().max(1.0) * if x >= 0.0 { 1.0 } else { -1.0 };
    let fits = |s: f64| x + s >= lo && x + s <= hi;
    let step = if fits(h) {
        h
    } else if fits(-h) {
        -h
    } else if hi - x >= x - lo {
        hi - x
    } else {
        lo - x
    };
    (x + step) - x
}

/// The m×n Jacobian `∂r_i/∂x_j` at `x` (where the residuals are `r`). Adds the residual
/// evaluations it makes to `evaluations`. A failing residual evaluation is returned as an error
/// naming the parameter being differenced (a change in the number of residuals as the
/// `Dimension` error itself), and so is a non-finite derivative (an overflow).
/// A parameter whose bounds are equal gets a zero column.
pub(crate) fn jacobian<R>(
    residuals: &mut R,
    x: &[f64],
    r: &[f64],
    bounds: &Bounds,
    scheme: Difference,
    evaluations: &mut usize,
) -> Result<DMatrix<f64>>
where
    R: FnMut(&[f64]) -> Result<Vec<f64>>,
{
    let m = r.len();
    let mut jac = DMatrix::zeros(m, x.len());
    let mut at = |xp: &[f64], j: usize, evaluations: &mut usize| {
        *evaluations += 1;
        residuals_at(residuals, xp, Some(m)).map_err(|e| match e {
            Error::Dimension { .. } => e,
            e => Error::Invalid {
                what: format!(
                    "residuals failed while differencing parameter {j} at x = {xp:?}: {e}"
                ),
            },
        })
    };
    for j in 0..x.len() {
        let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
        if lo == hi {
            continue;
        }
        let hc = f64::EPSILON.cbrt() * x[j].abs().max(1.0);
        let mut xp = x.to_vec();
        if scheme == Difference::Central && x[j] - hc >= lo && x[j] + hc <= hi {
            xp[j] = x[j] + hc;
            let up = at(&xp, j, evaluations)?;
            xp[j] = x[j] - hc;
            let down = at(&xp, j, evaluations)?;
            let dx = (x[j] + hc) - (x[j] - hc);
            for i in 0..m {
                jac[(i, j)] = (up[i] - down[i]) / dx;
            }
        } else {
            let h = one_sided_step(x[j], lo, hi);
            xp[j] = x[j] + h;
            let moved = at(&xp, j, evaluations)?;
            for i in 0..m {
                jac[(i, j)] = (moved[i] - r[i]) / h;
            }
        }
        crate::error::all_finite(&format!("jacobian column {j}"), jac.column(j).as_slice())?;
    }
    Ok(jac)
}

/// Standard errors of fitted parameters, or why they cannot be given.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "status", rename_all = "lowercase")]
pub enum StandardErrors {
    /// `σ_j = √(s² · [(JᵀJ)⁻¹]_jj)`, in the unit of parameter `j`.
    Defined { values: Vec<f64> },
    /// Not defined; `reason` says why (too few residuals, or a singular `JᵀJ`).
    Undefined { reason: String },
}

/// Parameter standard errors from the Jacobian `J` at the optimum and the residuals `r` there:
/// covariance `(JᵀJ)⁻¹ · s²` with `s² = ‖r‖² / (m − n)` (the residual variance, assuming
/// independent errors of equal variance; Bates & Watts, "Nonlinear Regression Analysis", 1988,
/// §2.3). `(JᵀJ)⁻¹ = V Σ⁻² Vᵀ` from the SVD `J = U Σ Vᵀ`. Undefined when `m ≤ n`, or when `JᵀJ` is
/// singular: the smallest singular value of `J` is at most `max(m, n) · ε · σ_max` (numpy's
/// `matrix_rank` tolerance). At a parameter held on a bound the value describes the
/// unconstrained curvature only.
pub fn standard_errors(jacobian: &DMatrix<f64>, residuals: &[f64]) -> StandardErrors {
    let (m, n) = jacobian.shape();
    if m <= n {
        return StandardErrors::Undefined {
            reason: format!("{m} residuals for {n} parameters: s² = ‖r‖²/(m − n) needs m > n"),
        };
    }
    let svd = jacobian.clone().svd(false, true);
    let Some(v_t) = svd.v_t.as_ref() else {
        return StandardErrors::Undefined {
            reason: "the SVD of the Jacobian failed".into(),
        };
    };
    let sigma = &svd.singular_values;
    let (smax, smin) = (sigma.max(), sigma.min());
    if smin <= m.max(n) as f64 * f64::EPSILON * smax {
        return StandardErrors::Undefined {
            reason: format!(
                "JᵀJ is singular (Jacobian singular values from {smax:e} down to {smin:e}): \
                 some parameters are not identifiable from these data"
            ),
        };
    }
    let s2 = residuals.iter().map(|r| r * r).sum::<f64>() / (m - n) as f64;
    let values = (0..n)
        .map(|j| {
            (s2 * (0..n)
                .map(|k| (v_t[(k, j)] / sigma[k]).powi(2))
                .sum::<f64>())
            .sqrt()
        })
        .collect();
    StandardErrors::Defined { values }
}
