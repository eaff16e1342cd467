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
    let y = forced_outputs(sys, &[(&sys.c, sys.d)], t, u, hold)?.remove(0);
    Ok(TimeResponse {
        t: TimeGrid::from_times(t)?.times(),
        y,
    })
}

/// [`forced_response`] of several outputs `y_k = c_k·x + d_k·u` of the state equation of `sys`
/// (its `A`, `B` and dead time): one state propagation for all of them, e.g. z, ż = C·A·x +
/// C·B·u and z̈ of a drive.
pub fn forced_outputs(
    sys: &StateSpace,
    outputs: &[(&RowDVector<f64>, f64)],
    t: &[f64],
    u: &[f64],
    hold: InputHold,
) -> Result<Vec<Vec<f64>>> {
    let grid = TimeGrid::from_times(t)?;
    if u.len() != t.len() {
        return Err(Error::Dimension {
            field: "u".into(),
            expected: format!("{} samples (as t)", t.len()),
            got: format!("{}", u.len()),
        });
    }
    all_finite("u", u)?;
    simulate_outputs(sys, outputs, grid, None, u, hold)
}

/// The response of `sys` itself (its `C` and `D`) on `grid`.
fn simulate(
    sys: &StateSpace,
    grid: TimeGrid,
    x0: Option<&DVector<f64>>,
    u: &[f64],
    hold: InputHold,
) -> Result<TimeResponse> {
    let y = simulate_outputs(sys, &[(&sys.c, sys.d)], grid, x0, u, hold)?.remove(0);
    Ok(TimeResponse { t: grid.times(), y })
}

/// Core loop: the undelayed state is advanced on the grid with one precomputed [`StepMap`]; the
/// dead time `T = (m + f)·dt` (integer `m`, fraction `f`) shifts the output by `m` samples, and a
/// fractional `f > 0` is applied exactly through the map over `h = (1 − f)·dt` folded into the
/// output: `y(t_{i+m+1}) = y₀(t_i + h) = C·Φ_h·x_i + (C·Γ₀,h + D)·u_i + (C·Γ₁,h + D·h)·u̇_i`,
/// so every sample costs one state update and one dot product per output.
fn simulate_outputs(
    sys: &StateSpace,
    outputs: &[(&RowDVector<f64>, f64)],
    grid: TimeGrid,
    x0: Option<&DVector<f64>>,
    u: &[f64],
    hold: InputHold,
) -> Result<Vec<Vec<f64>>> {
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
    // Output rows and input/slope weights applied to the state x_i, and the sample they land on.
    let fractional = (frac > 0.0).then(|| {
        let h = (1.0 - frac) * dt;
        (h, StepMap::new(&sys.a, sys.b.as_slice(), h))
    });
    let maps: Vec<OutputMap> = outputs
        .iter()
        .map(|(c, d)| {
            let c = c.as_slice();
            match &fractional {
                None => OutputMap {
                    row: c.to_vec(),
                    e0: *d,
                    e1: 0.0,
                },
                Some((h, fm)) => {
                    let cg = |g: &[f64]| c.iter().zip(g).map(|(a, b)| a * b).sum::<f64>();
                    OutputMap {
                        row: (0..n)
                            .map(|j| (0..n).map(|i| c[i] * fm.phi[i * n + j]).sum())
                            .collect(),
                        e0: cg(&fm.gamma0) + d,
                        e1: cg(&fm.gamma1) + d * h,
                    }
                }
            }
        })
        .collect();
    let offset = if frac == 0.0 { shift } else { shift + 1.0 };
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
    let mut ys = vec![vec![0.0; grid.n]; outputs.len()];
    let x: Vec<f64> = x0.map_or(vec![0.0; n], |v| v.as_slice().to_vec());
    let count = grid.n - offset;
    let mut views: Vec<&mut [f64]> = ys.iter_mut().map(|y| &mut y[offset..]).collect();
    map.run(&maps, &x, &u[..count], &slopes[..count], &mut views);
    if ys.iter().flatten().any(|v| !v.is_finite()) {
        return Err(Error::Invalid {
            what: "the response overflows on this horizon (unstable system); shorten t_end".into(),
        });
    }
    Ok(ys)
}
