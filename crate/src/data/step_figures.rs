//! Dynamic figures of a sampled step-like response: rise time, settling time, overshoot, peak,
//! steady state; and the largest magnitude of a signal (the study's a_max).
//!
//! Works on samples, measured or simulated alike. All times are measured from the first
//! sample `t[0]` (the import's [`TimeWindow`](super::TimeWindow) puts the step there). With
//! `y₀ = y[0]`, `y_ss` the steady state and `Δ = y_ss − y₀`, the figures use the normalised
//! response `r = (y − y₀)/Δ`, which goes from 0 to 1 whether the step is up or down. Threshold
//! crossings are located by linear interpolation between the two samples that bracket them.

use serde::{Deserialize, Serialize};

use super::signal::check_signal;
use crate::error::{in_range, Error, Result};

/// Choices behind the figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct StepOptions {
    /// Settling band as a fraction of |Δ| (default 0.02, the 2 % band); in (0, 1).
    pub settling_band: f64,
    /// Fraction of the samples, at the end of the record, whose mean is the steady state
    /// (default 0.1, the last 10 %); in (0, 1]. At least one sample is used.
    pub steady_state_fraction: f64,
    /// Lower rise-time threshold as a fraction of Δ (default 0.1); in (0, `rise_high`).
    pub rise_low: f64,
    /// Upper rise-time threshold as a fraction of Δ (default 0.9); in (`rise_low`, 1).
    pub rise_high: f64,
}

impl Default for StepOptions {
    fn default() -> Self {
        Self {
            settling_band: 0.02,
            steady_state_fraction: 0.1,
            rise_low: 0.1,
            rise_high: 0.9,
        }
    }
}

/// Figures of a step-like response; see the module doc for `r`, `Δ` and the time origin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct StepFigures {
    /// Value before the step, `y[0]`.
    pub initial_value: f64,
    /// Mean of the last `steady_state_fraction` of the samples.
    pub steady_state: f64,
    /// Time (s) from the first crossing of `r = rise_low` to the first later crossing of
    /// `r = rise_high`.
    pub rise_time: f64,
    /// Time (s) of the crossing of `r = rise_low` that starts the rise.
    pub rise_start: f64,
    /// Time (s) of the crossing of `r = rise_high` that ends the rise.
    pub rise_end: f64,
    /// Time (s) after which `|r − 1| ≤ settling_band` to the end of the record; `None` when
    /// the last sample is still outside the band.
    pub settling_time: Option<f64>,
    /// Extreme sample in the direction of the step: the maximum for a rise, the minimum for a
    /// fall (the sample itself, not interpolated).
    pub peak: f64,
    /// Time (s) of the peak sample.
    pub peak_time: f64,
    /// Overshoot `100 · max(0, r_peak − 1)` (%) of |Δ|.
    pub overshoot_percent: f64,
}

/// The largest magnitude of a signal and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct PeakAbs {
    /// `max |y|` over the samples.
    pub value: f64,
    /// Time (s) of that sample, from `t[0]`.
    pub time: f64,
}

fn check_options(o: &StepOptions) -> Result<()> {
    in_range(
        "settling_band",
        o.settling_band,
        f64::EPSILON,
        1.0 - f64::EPSILON,
    )?;
    in_range(
        "steady_state_fraction",
        o.steady_state_fraction,
        f64::EPSILON,
        1.0,
    )?;
    in_range("rise_low", o.rise_low, f64::EPSILON, 1.0 - f64::EPSILON)?;
    in_range(
        "rise_high",
        o.rise_high,
        o.rise_low + f64::EPSILON,
        1.0 - f64::EPSILON,
    )?;
    Ok(())
}

/// First time at or after sample `from` where `r` reaches `level` (rising through it),
/// linearly interpolated; `None` if it never does.
fn first_crossing(t: &[f64], r: &[f64], level: f64, from: usize) -> Option<(usize, f64)> {
    let k = from + r[from..].iter().position(|&v| v >= level)?;
    if k == from {
        return Some((k, t[k]));
    }
    let w = (level - r[k - 1]) / (r[k] - r[k - 1]);
    Some((k, t[k - 1] + w * (t[k] - t[k - 1])))
}

/// Figures of the step-like response `(t, y)` (at least 3 samples, finite, strictly
/// increasing `t`). Errors when the response has no step (`Δ` zero relative to the signal).
pub fn step_figures(t: &[f64], y: &[f64], options: &StepOptions) -> Result<StepFigures> {
    check_signal("response", t, y, 3)?;
    check_options(options)?;
    let n = y.len();
    let tail = ((options.steady_state_fraction * n as f64).ceil() as usize).clamp(1, n);
    let steady_state = y[n - tail..].iter().sum::<f64>() / tail as f64;
    let initial_value = y[0];
    let delta = steady_state - initial_value;
    let scale = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if delta.abs() <= 1e-9 * scale {
        return Err(Error::Invalid {
            what: format!(
                "no step: the steady state {steady_state} equals the initial value {initial_value}"
            ),
        });
    }
    let r: Vec<f64> = y.iter().map(|v| (v - initial_value) / delta).collect();
    let t0 = t[0];
    // r's tail averages to 1, so a sample at or above every level below 1 exists.
    let no_rise = || Error::Invalid {
        what: "the response never reaches the rise thresholds".to_string(),
    };
    let (k_low, rise_start) = first_crossing(t, &r, options.rise_low, 0).ok_or_else(no_rise)?;
    let (_, rise_end) = first_crossing(t, &r, options.rise_high, k_low).ok_or_else(no_rise)?;
    let band = options.settling_band;
    let settling_time = match r.iter().rposition(|v| (v - 1.0).abs() > band) {
        Some(k) if k + 1 < n => {
            let level = if r[k] > 1.0 { 1.0 + band } else { 1.0 - band };
            let w = (level - r[k]) / (r[k + 1] - r[k]);
            Some(t[k] + w * (t[k + 1] - t[k]) - t0)
        }
        Some(_) => None,
        None => Some(0.0),
    };
    let (k_peak, r_peak) =
        r.iter()
            .copied()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (i, v)| {
                if v > best.1 {
                    (i, v)
                } else {
                    best
                }
            });
    Ok(StepFigures {
        initial_value,
        steady_state,
        rise_time: rise_end - rise_start,
        rise_start: rise_start - t0,
        rise_end: rise_end - t0,
        settling_time,
        peak: y[k_peak],
        peak_time: t[k_peak] - t0,
        overshoot_percent: 100.0 * (r_peak - 1.0).max(0.0),
    })
}

/// The largest `|y|` of `(t, y)` (at least 1 sample, finite, strictly increasing `t`).
pub fn peak_abs(t: &[f64], y: &[f64]) -> Result<PeakAbs> {
    check_signal("signal", t, y, 1)?;
    let (k, value) = y
        .iter()
        .map(|v| v.abs())
        .enumerate()
        .fold(
            (0, -1.0),
            |best, (i, v)| if v > best.1 { (i, v) } else { best },
        );
    Ok(PeakAbs {
        value,
        time: t[k] - t[0],
    })
}
