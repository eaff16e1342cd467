//! Time responses on a uniform grid by exact discretisation: step, impulse, ramp and a sampled
//! input, with the dead time applied as an exact shift of the continuous output.

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::Serialize;

use crate::error::{all_finite, Error, Result};
use crate::lti::discretisation::{OutputMap, StepMap};
use crate::lti::time_grid::TimeGrid;
use crate::lti::{series, StateSpace};

/// Output samples `y` (output units) at times `t` (s).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct TimeResponse {
    /// Sample times (s), uniform from 0.
    pub t: Vec<f64>,
    /// Output at each sample time.
    pub y: Vec<f64>,
}

/// How a sampled input continues between its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "lowercase")]
pub enum InputHold {
    /// Zero-order hold: `u(t) = u_k` on `[t_k, t_{k+1})`.
    Zero,
    /// First-order hold: linear interpolation between samples (python-control's
    /// `forced_response` convention).
    Linear,
}

/// Unit-step response `y(t)` for `u(t) = 1, t ≥ 0` (exact: the input is constant).
pub fn step_response(sys: &StateSpace, grid: TimeGrid) -> Result<TimeResponse> {
    simulate(sys, grid, None, &vec![1.0; grid.n], InputHold::Zero)
}

/// Unit-impulse response `y(t) = C·e^{A(t−T)}·B` for `t ≥ T` (the dead time), 0 before.
/// The Dirac part `D·δ(t − T)` of a system with feed-through is not a function and is left out,
/// as python-control's `impulse_response` does.
pub fn impulse_response(sys: &StateSpace, grid: TimeGrid) -> Result<TimeResponse> {
    let free = StateSpace::new(sys.a.clone(), sys.b.clone(), sys.c.clone(), 0.0, sys.delay)?;
    simulate(
        &free,
        grid,
        Some(&sys.b),
        &vec![0.0; grid.n],
        InputHold::Zero,
    )
}

/// Unit-ramp response for `u(t) = t, t ≥ 0`: the exact step response of `G(s)/s`.
pub fn ramp_response(sys: &StateSpace, grid: TimeGrid) -> Result<TimeResponse> {
    let integrator = StateSpace::new(
        DMatrix::zeros(1, 1),
        DVector::from_element(1, 1.0),
        RowDVector::from_element(1, 1.0),
        0.0,
        0.0,
    )?;
    step_response(&series(&integrator, sys)?, grid)
}

/// Response to the input samples `u` on the grid `t` (uniform from 0, same length), held between
/// samples as `hold` says, from rest. Exact for inputs that are piecewise constant (`Zero`) or
/// piecewise linear (`Linear`) between the samples.
pub fn forced_response(
    sys: &StateSpace,
    t: &[f64],
    u: &[f64],
    hold: InputHold,
) -> Result<TimeResponse> {
    let grid = TimeGrid::from_times(t)?;
    if u.len() != t.len() {
        return Err(Error::Dimension {
            field: "u".into(),
            expected: format!("{} samples (as t)", t.len()),
            got: format!("{}", u.len()),
        });
    }
    all_finite("u", u)?;
    simulate(sys, grid, None, u, hold)
}

/// Core loop: the undelayed state is advanced on the grid with one precomputed [`StepMap`]; the
/// dead time `T = (m + f)·dt` (integer `m`, fraction `f`) shifts the output by `m` samples, and a
/// fractional `f > 0` is applied exactly through the map over `h = (1 − f)·dt` folded into the
/// output: `y(t_{i+m+1}) = y₀(t_i + h) = C·Φ_h·x_i + (C·Γ₀,h + D)·u_i + (C·Γ₁,h + D·h)·u̇_i`,
/// so every sample costs one state update and one dot product.
fn simulate(
    sys: &StateSpace,
    grid: TimeGrid,
    x0: Option<&DVector<f64>>,
    u: &[f64],
    hold: InputHold,
) -> Result<TimeResponse> {
    let n = sys.order();
    let dt = grid.dt;
    let map = StepMap::new(&sys.a, sys.b.as_slice(), dt);
    let ratio = sys.delay / dt;
    let mut shift = ratio.floor();
    let mut frac = ratio - shift;
    if frac < 1e-9 {
        frac = 0.0;
    } else if frac > 1.0 - 1e-9 {
        shift += 1.0;
        frac = 0.0;
    }
    // Output row and input/slope weights applied to the state x_i, and the sample they land on.
    let c = sys.c.as_slice();
    let (row, e0, e1, offset) = if frac == 0.0 {
        (c.to_vec(), sys.d, 0.0, shift)
    } else {
        let h = (1.0 - frac) * dt;
        let fm = StepMap::new(&sys.a, sys.b.as_slice(), h);
        let row = (0..n)
            .map(|j| (0..n).map(|i| c[i] * fm.phi[i * n + j]).sum())
            .collect();
        let cg = |g: &[f64]| c.iter().zip(g).map(|(a, b)| a * b).sum::<f64>();
        (
            row,
            cg(&fm.gamma0) + sys.d,
            cg(&fm.gamma1) + sys.d * h,
            shift + 1.0,
        )
    };
    let offset = offset.min(grid.n as f64) as usize;
    let slopes: Vec<f64> = match hold {
        InputHold::Zero => vec![0.0; grid.n],
        InputHold::Linear => (0..grid.n)
            .map(|k| {
                if k + 1 < grid.n {
                    (u[k + 1] - u[k]) / dt
                } else {
                    0.0
                }
            })
            .collect(),
    };
    let mut y = vec![0.0; grid.n];
    let x: Vec<f64> = x0.map_or(vec![0.0; n], |v| v.as_slice().to_vec());
    let count = grid.n - offset;
    map.run(
        &OutputMap { row, e0, e1 },
        &x,
        &u[..count],
        &slopes[..count],
        &mut y[offset..],
    );
    if y.iter().any(|v| !v.is_finite()) {
        return Err(Error::Invalid {
            what: "the response overflows on this horizon (unstable system); shorten t_end".into(),
        });
    }
    Ok(TimeResponse { t: grid.times(), y })
}
