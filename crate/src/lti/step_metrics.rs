//! Step-response metrics with python-control's `step_info` definitions.

use serde::Serialize;

use crate::error::{in_range, Result};
use crate::lti::time_response::TimeResponse;

/// Thresholds of the step metrics (python-control's defaults: 2 % settling, 10–90 % rise).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct StepThresholds {
    /// Settling band as a fraction of the steady state (0.02 = ±2 %).
    pub settling: f64,
    /// Lower rise limit as a fraction of the steady state (0.1).
    pub rise_low: f64,
    /// Upper rise limit as a fraction of the steady state (0.9).
    pub rise_high: f64,
}

impl Default for StepThresholds {
    fn default() -> Self {
        Self {
            settling: 0.02,
            rise_low: 0.1,
            rise_high: 0.9,
        }
    }
}

/// Metrics of a step response `y` on its grid `t`, relative to the steady state `y∞` (the DC
/// gain). As in python-control 0.10 `step_info`, all times are sample times of the grid
/// (no interpolation between samples), and with `σ = sign(y∞)`:
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct StepInfo {
    /// Rise time (s): from the first sample with `σ·(y − rise_low·y∞) ≥ 0` to the first sample
    /// with `σ·(y − rise_high·y∞) ≥ 0`.
    pub rise_time: f64,
    /// Settling time (s): the sample after the last one with `|y/y∞ − 1| ≥ settling`
    /// (`None` when the response has not settled by the end of the grid).
    pub settling_time: Option<f64>,
    /// `min(y∞, min y)` from the upper rise time on.
    pub settling_min: f64,
    /// `max(y∞, max y)` from the upper rise time on.
    pub settling_max: f64,
    /// Overshoot (%): `100·(max σ·y − |y∞|)/|y∞|` when positive, else 0.
    pub overshoot: f64,
    /// Undershoot (%): `−100·y_u/y∞` with `y_u` the sample minimising `σ·y`, when `σ·y_u < 0`,
    /// else 0.
    pub undershoot: f64,
    /// Peak: the largest `|y|`.
    pub peak: f64,
    /// Time (s) of the first sample reaching the peak.
    pub peak_time: f64,
    /// Steady-state value `y∞`.
    pub steady_state: f64,
}

/// Step metrics of `response` settling to `steady_state` (finite, nonzero). `None` when the
/// response never reaches the rise limits (it cannot rise toward `y∞`).
pub fn step_info(
    response: &TimeResponse,
    steady_state: f64,
    thresholds: StepThresholds,
) -> Result<Option<StepInfo>> {
    crate::error::finite("steady_state", steady_state)?;
    in_range("settling", thresholds.settling, 0.0, 1.0)?;
    in_range("rise_low", thresholds.rise_low, 0.0, 1.0)?;
    in_range("rise_high", thresholds.rise_high, thresholds.rise_low, 1.0)?;
    let (t, y) = (&response.t, &response.y);
    if steady_state == 0.0 || y.is_empty() {
        return Ok(None);
    }
    let inf = steady_state;
    let sgn = inf.signum();
    let first_at = |frac: f64| y.iter().position(|v| sgn * (v - frac * inf) >= 0.0);
    let (Some(lo), Some(hi)) = (
        first_at(thresholds.rise_low),
        first_at(thresholds.rise_high),
    ) else {
        return Ok(None);
    };
    let settled = y
        .iter()
        .rposition(|v| (v / inf - 1.0).abs() >= thresholds.settling)
        .map_or(0, |k| k + 1);
    let tail = &y[hi..];
    let y_os = y.iter().map(|v| sgn * v).fold(f64::NEG_INFINITY, f64::max);
    let dy_os = y_os.abs() - inf.abs();
    let (us_index, _) = y
        .iter()
        .enumerate()
        .min_by(|a, b| (sgn * a.1).total_cmp(&(sgn * b.1)))
        .unwrap_or((0, &0.0));
    let y_us = y[us_index];
    let (peak_index, peak) =
        y.iter()
            .map(|v| v.abs())
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |acc, (i, v)| if v > acc.1 { (i, v) } else { acc },
            );
    Ok(Some(StepInfo {
        rise_time: t[hi] - t[lo],
        settling_time: (settled < t.len()).then(|| t[settled]),
        settling_min: tail.iter().copied().fold(inf, f64::min),
        settling_max: tail.iter().copied().fold(inf, f64::max),
        overshoot: if dy_os > 0.0 {
            (100.0 * dy_os / inf).abs()
        } else {
            0.0
        },
        undershoot: if sgn * y_us < 0.0 {
            -100.0 * y_us / inf
        } else {
            0.0
        },
        peak,
        peak_time: t[peak_index],
        steady_state: inf,
    }))
}
