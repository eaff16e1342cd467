//! Step-response metrics with python-control's `step_info` definitions: exactly, on the
//! closed-form response ([`exact_step_info`]), or on the samples of a given response
//! ([`step_info`], for simulated or measured data).

use serde::Serialize;

use crate::error::{in_range, Result};
use crate::lti::crossings::{PiecewiseResponse, Point};
use crate::lti::exact_step::StepTrajectory;
use crate::lti::horizon::{dynamic_poles, modal_horizon};
use crate::lti::time_response::TimeResponse;
use crate::lti::StateSpace;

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

/// Metrics of a step response relative to its steady state `y∞` (the DC gain), with
/// `σ = sign(y∞)`. From [`exact_step_info`] every time is the exact instant (crossings and
/// extrema refined on the closed-form response, relative error ≲ 10⁻¹²) and "sample" below reads
/// "instant"; from [`step_info`], as in python-control 0.10 `step_info`, all times are sample
/// times of the grid (no interpolation between samples):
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
    /// Peak: the largest `|y|` (exact: the supremum over t ≥ 0, `|y∞|` when the response only
    /// tends to it).
    pub peak: f64,
    /// Time (s) of the first sample reaching the peak; `null` when the supremum is not attained
    /// (exact metrics of a response that approaches `|y∞|` without passing it).
    pub peak_time: Option<f64>,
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
        peak_time: Some(t[peak_index]),
        steady_state: inf,
    }))
}

/// Extreme values of an exact step response over t ≥ 0 (before the step and any dead time the
/// output is 0), from `y(0⁺)`, every refined interior extremum and the limit `y∞` (when the
/// response settles) or the value at the horizon (when it does not).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// `sup |y|` and the first instant it is attained (`None`: only approached as t → ∞).
    pub peak: (f64, Option<f64>),
    /// `max σ·y` (σ = sign of `y∞`, or +1).
    pub max_signed: f64,
    /// The `y` minimising `σ·y`.
    pub min_value: f64,
}

impl Extremes {
    /// Extremes of `response` (its extrema already refined in `extrema`) tending to
    /// `steady_state` (`None`: the horizon's last value closes the search instead).
    pub fn of(
        response: &impl PiecewiseResponse,
        extrema: &[Point],
        steady_state: Option<f64>,
    ) -> Self {
        let sgn = steady_state.map_or(1.0, |v| if v < 0.0 { -1.0 } else { 1.0 });
        let start = Point { t: 0.0, y: 0.0 };
        let first = Point {
            t: response.first_time(),
            y: response.initial(),
        };
        let mut candidates = vec![start, first];
        candidates.extend_from_slice(extrema);
        let end = match steady_state {
            Some(v) => Point {
                t: f64::INFINITY,
                y: v,
            },
            None => response.last(),
        };
        candidates.push(end);
        let mut peak = (f64::NEG_INFINITY, None);
        for p in &candidates {
            if p.y.abs() > peak.0 {
                peak = (p.y.abs(), p.t.is_finite().then_some(p.t));
            }
        }
        let max_signed = candidates
            .iter()
            .map(|p| sgn * p.y)
            .fold(f64::NEG_INFINITY, f64::max);
        let min_value = candidates
            .iter()
            .map(|p| p.y)
            .min_by(|a, b| (sgn * a).total_cmp(&(sgn * b)))
            .unwrap_or(0.0);
        Self {
            peak,
            max_signed,
            min_value,
        }
    }
}

/// Step metrics of `sys` from its exact response (same definitions as [`step_info`], every
/// instant refined; see [`crate::lti::exact_step`]), settling to `steady_state` (finite,
/// nonzero: the caller decides that the system settles). The horizon contains the settling
/// into the band and the rise ([`StepTrajectory::extend_until_settled`]). `None` when the response never reaches
/// the rise limits, or oscillates too long to be followed exactly ([`StepTrajectory::resolved`]).
pub fn exact_step_info(
    sys: &StateSpace,
    steady_state: f64,
    thresholds: StepThresholds,
) -> Result<Option<StepInfo>> {
    Ok(exact_step_analysis(sys, steady_state, thresholds)?.map(|(info, _)| info))
}

/// [`exact_step_info`] with the response's turning points: `y(0⁺)`, every refined interior
/// extremum in time order and `y∞` last (between two of them the response is monotone, so they
/// answer any question about peaks, e.g. [`crate::control::metrics::decay_ratio`]).
pub fn exact_step_analysis(
    sys: &StateSpace,
    steady_state: f64,
    thresholds: StepThresholds,
) -> Result<Option<(StepInfo, Vec<f64>)>> {
    crate::error::finite("steady_state", steady_state)?;
    in_range("settling", thresholds.settling, 0.0, 1.0)?;
    in_range("rise_low", thresholds.rise_low, 0.0, 1.0)?;
    in_range("rise_high", thresholds.rise_high, thresholds.rise_low, 1.0)?;
    if steady_state == 0.0 {
        return Ok(None);
    }
    let band = thresholds.settling.min(1.0 - thresholds.rise_high);
    let band = if band > 0.0 {
        band
    } else {
        thresholds.settling
    };
    let mut traj = StepTrajectory::new(sys, modal_horizon(&dynamic_poles(&sys.poles()?)))?;
    let row = traj.row(sys.c.as_slice(), sys.d);
    traj.extend_until_settled(&row, steady_state, band)?;
    if !traj.resolved() {
        return Ok(None);
    }
    Ok(step_analysis(&traj.output(row), steady_state, thresholds))
}

/// The metrics of [`exact_step_info`] and the turning points of [`exact_step_analysis`] read
/// on any [`PiecewiseResponse`] settling to `steady_state` (nonzero) within its knots: the exact
/// response, or a simulation's continuous extension (whose figures are then those of the
/// interpolant). `None` when the response never reaches the rise limits.
pub fn step_analysis(
    response: &impl PiecewiseResponse,
    steady_state: f64,
    thresholds: StepThresholds,
) -> Option<(StepInfo, Vec<f64>)> {
    let inf = steady_state;
    let sgn = inf.signum();
    let (Some(lo), Some(hi)) = (
        response.first_reach(thresholds.rise_low * inf, sgn),
        response.first_reach(thresholds.rise_high * inf, sgn),
    ) else {
        return None;
    };
    let extrema = response.extrema();
    let ext = Extremes::of(response, &extrema, Some(inf));
    let tail = extrema.iter().filter(|p| p.t >= hi).map(|p| p.y);
    let at_hi = if hi == response.first_time() {
        response.initial()
    } else {
        thresholds.rise_high * inf
    };
    let dy_os = ext.max_signed - inf.abs();
    let turning = std::iter::once(response.initial())
        .chain(extrema.iter().map(|p| p.y))
        .chain(std::iter::once(inf))
        .collect();
    let info = StepInfo {
        rise_time: hi - lo,
        settling_time: response.last_exit(inf, thresholds.settling * inf.abs()),
        settling_min: tail.clone().fold(inf.min(at_hi), f64::min),
        settling_max: tail.fold(inf.max(at_hi), f64::max),
        overshoot: if dy_os > 0.0 {
            (100.0 * dy_os / inf).abs()
        } else {
            0.0
        },
        undershoot: if sgn * ext.min_value < 0.0 {
            -100.0 * ext.min_value / inf
        } else {
            0.0
        },
        peak: ext.peak.0,
        peak_time: ext.peak.1,
        steady_state: inf,
    };
    Some((info, turning))
}
