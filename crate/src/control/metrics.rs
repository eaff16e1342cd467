//! The performance numbers of a loop: step figures, oscillation, error integrals, bandwidth and
//! margins — what the optimiser minimises or constrains and what the claim check compares.

use serde::Serialize;

use crate::analysis::precision::{is_stable, PrecisionField};
use crate::control::loops::LoopSystems;
use crate::error::{in_range, Result};
use crate::lti::margins::{bandwidth, margins};
use crate::lti::step_metrics::{exact_step_analysis, StepThresholds};
use crate::lti::time_grid::TimeGrid;
use crate::lti::time_response::{step_response, TimeResponse};
use crate::lti::ComplexPair;
use crate::lti::DcGain;

/// Figures of a loop for a unit reference step (definitions on each field). The step figures of a
/// linear loop are exact ([`exact_step_analysis`]: crossings and extrema refined on the
/// closed-form response, whatever the grid); the error integrals are taken on the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LoopMetrics {
    /// Closed-loop poles `[re, im]`.
    pub poles: Vec<ComplexPair>,
    /// Every pole has Re p < 0.
    pub stable: bool,
    /// Every pole lies in the precision field given (true when none was given).
    pub in_field: bool,
    /// `z/r` at s = 0 (1 for a loop with integral action or an integrating plant).
    pub steady_state: Option<f64>,
    /// 10–90 % rise time (s), python-control's `step_info` definition.
    pub rise_time: Option<f64>,
    /// 2 % settling time (s).
    pub settling_time: Option<f64>,
    /// Overshoot (%) beyond the steady state.
    pub overshoot: Option<f64>,
    /// Decay ratio: second peak over first peak above the steady state (see [`decay_ratio`]).
    pub decay_ratio: Option<f64>,
    /// `∫₀^T e² dt`, `e = 1 − z` for the unit step (trapezoidal rule on the grid), T the horizon.
    pub ise: f64,
    /// `∫₀^T t·|e| dt` (trapezoidal rule).
    pub itae: f64,
    /// −3 dB bandwidth of `z/r` (rad/s), python-control's definition.
    pub bandwidth: Option<f64>,
    /// Gain margin (ratio) of L.
    pub gain_margin: Option<f64>,
    /// Phase margin (degrees) of L.
    pub phase_margin: Option<f64>,
    /// Gain-crossover frequency of L (rad/s).
    pub gain_crossover: Option<f64>,
    /// Phase-crossover frequency of L (rad/s).
    pub phase_crossover: Option<f64>,
}

/// Metrics of `sys` on `grid` (the error integrals use the unit reference step); an unstable loop
/// gets its poles and margins, `ise = itae = ∞` is replaced by an error from the response.
pub fn loop_metrics(
    sys: &LoopSystems,
    grid: TimeGrid,
    field: Option<&PrecisionField>,
) -> Result<(LoopMetrics, TimeResponse)> {
    let poles = sys.reference.poles()?;
    let stable = is_stable(&poles);
    let y = step_response(&sys.reference, grid)?;
    let steady = match sys.reference.dc_gain()? {
        DcGain::Finite(g) if g.is_finite() => Some(g),
        _ => None,
    };
    let exact = match steady {
        Some(g) if stable && g != 0.0 => {
            exact_step_analysis(&sys.reference, g, StepThresholds::default())?
        }
        _ => None,
    };
    let info = exact.as_ref().map(|(info, _)| *info);
    let (mut ise, mut itae) = (0.0, 0.0);
    for k in 1..y.t.len() {
        let dt = y.t[k] - y.t[k - 1];
        let (e0, e1) = (1.0 - y.y[k - 1], 1.0 - y.y[k]);
        ise += 0.5 * dt * (e0 * e0 + e1 * e1);
        itae += 0.5 * dt * (y.t[k - 1] * e0.abs() + y.t[k] * e1.abs());
    }
    let m = margins(&sys.loop_tf)?;
    let in_field = match field {
        Some(f) => {
            f.check()?;
            f.contains_all(&poles)
        }
        None => true,
    };
    let metrics = LoopMetrics {
        poles: poles.iter().map(|p| [p.re, p.im]).collect(),
        stable,
        in_field,
        steady_state: steady,
        rise_time: info.map(|i| i.rise_time),
        settling_time: info.and_then(|i| i.settling_time),
        overshoot: info.map(|i| i.overshoot),
        decay_ratio: match (&exact, steady) {
            (Some((_, turning)), Some(g)) => Some(decay_ratio(turning, g)),
            (None, Some(g)) if stable => Some(decay_ratio(&y.y, g)),
            _ => None,
        },
        ise,
        itae,
        bandwidth: if stable {
            bandwidth(&sys.reference)?
        } else {
            None
        },
        gain_margin: m.gain_margin,
        phase_margin: m.phase_margin,
        gain_crossover: m.gain_crossover,
        phase_crossover: m.phase_crossover,
    };
    Ok((metrics, y))
}

/// Decay ratio of a step response settling to `steady`, given by its samples or by its turning
/// points (the same answer, exactly, from the latter): with the first peak the largest
/// excursion `y − steady` (the overshoot peak), the second peak is the largest local maximum of
/// `y − steady` after the response has next fallen below `steady`; their ratio (0 when the
/// response does not overshoot or does not come back above `steady`).
pub fn decay_ratio(y: &[f64], steady: f64) -> f64 {
    let Some((first_at, first)) = y
        .iter()
        .map(|v| v - steady)
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return 0.0;
    };
    if first <= 0.0 {
        return 0.0;
    }
    let Some(below) = y[first_at..].iter().position(|v| *v < steady) else {
        return 0.0;
    };
    let second = y[first_at + below..]
        .iter()
        .map(|v| v - steady)
        .fold(0.0, f64::max);
    second / first
}

/// The grid of a comparison: `t_end` (s) with `n` samples, or the automatic grid of `sys`.
pub fn comparison_grid(
    sys: &LoopSystems,
    t_end: Option<f64>,
    n: Option<usize>,
) -> Result<TimeGrid> {
    match t_end {
        Some(t) => {
            in_range("t_end", t, 1e-9, 1e6)?;
            TimeGrid::from_end(t, n.unwrap_or(2001))
        }
        None => TimeGrid::auto(&sys.reference),
    }
}
