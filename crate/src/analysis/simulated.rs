//! Step figures of a simulation (a nonlinear drive, a nonlinear loop), read on the integrator's
//! dense output and stated with their achieved accuracy.
//!
//! The figures are those of [`crate::lti::step_metrics::step_analysis`] on the continuous
//! extension of the integrator's steps (DOPRI5: order 4; RODAS4: order 3): crossings and
//! extrema refined on the interpolant, never read off output samples. Their accuracy is a
//! tolerance check: the run is repeated with `rtol` and `atol` divided by [`ACCURACY_CHECK`],
//! the tighter run's figures are reported, each with `±|difference|` — the error of the looser
//! run, an upper estimate of the tighter one's (a 5th-order pair cuts its error about
//! 32^{4/5} ≈ 16 times for a 32 times tighter tolerance). A figure made of two instants, the
//! rise time, gets the sum of both instants' changes: their errors may cancel in the looser
//! run by chance and not in the tighter one.
//!
//! A quantity that is a function of the state rather than a state — the load's acceleration z̈,
//! the velocity state's derivative — is read by [`largest_magnitude`] on the model's right-hand
//! side evaluated on the interpolated state (of the extension's order), never by differencing
//! samples or the interpolant.

use nalgebra::DVector;
use serde::Serialize;

use crate::error::Result;
use crate::lti::crossings::PiecewiseResponse;
use crate::lti::step_metrics::{step_analysis, StepInfo, StepThresholds};
use crate::ode::{DenseOutput, Options};

/// Factor by which the accuracy check tightens both tolerances.
pub const ACCURACY_CHECK: f64 = 32.0;

/// The achieved accuracy (absolute, in each figure's unit) of a simulation's step figures; a
/// figure that exists in one run and not in the other has none (`null`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct StepAccuracy {
    /// Of the rise time (s).
    pub rise_time: Option<f64>,
    /// Of the settling time (s).
    pub settling_time: Option<f64>,
    /// Of the overshoot (percentage points).
    pub overshoot: Option<f64>,
    /// Of the peak (output units).
    pub peak: Option<f64>,
}

/// A simulation's step figures with their accuracy, and the tighter run `R` itself.
#[derive(Debug, Clone)]
pub struct SimulatedStep<R> {
    /// The figures of the tighter run (`None`: the response never reaches the rise limits).
    pub info: Option<StepInfo>,
    /// Their accuracy.
    pub accuracy: StepAccuracy,
    /// The turning points of the tighter run ([`crate::lti::step_metrics::exact_step_analysis`]).
    pub turning: Vec<f64>,
    /// The tighter run's dense output.
    pub dense: DenseOutput,
    /// The check run's dense output (at the options given; empty without the check): any other
    /// figure read on both curves gets its accuracy the same way.
    pub check: DenseOutput,
    /// The tighter run (its samples).
    pub run: R,
    /// The check run (`None` without the check).
    pub check_run: Option<R>,
}

/// The step figures of `y = weights·x` settling to `steady_state` (nonzero), from the run and
/// dense output `simulate` returns for `options` tightened by [`ACCURACY_CHECK`], with their
/// accuracy from a second run at `options` (see the module docs). Without `check`: one run at
/// `options` and every accuracy `None`, for callers that score many runs and show none.
pub fn simulated_step<R>(
    simulate: impl Fn(&Options) -> Result<(R, DenseOutput)>,
    weights: &[f64],
    steady_state: f64,
    thresholds: StepThresholds,
    options: &Options,
    check: bool,
) -> Result<SimulatedStep<R>> {
    let read = |dense: &DenseOutput| step_analysis(&dense.curve(weights), steady_state, thresholds);
    let (check_run, loose_dense) = if check {
        let (run, dense) = simulate(options)?;
        (Some(run), dense)
    } else {
        (None, DenseOutput::default())
    };
    let loose = if check { read(&loose_dense) } else { None };
    let tight_options = Options {
        rtol: (options.rtol / ACCURACY_CHECK).max(crate::ode::MIN_RTOL),
        atol: options.atol / ACCURACY_CHECK,
        state_atol: options
            .state_atol
            .iter()
            .map(|a| a / ACCURACY_CHECK)
            .collect(),
        ..options.clone()
    };
    let (run, dense) = simulate(if check { &tight_options } else { options })?;
    let tight = read(&dense);
    let diff = |f: &dyn Fn(&StepInfo) -> Option<f64>| match (&loose, &tight) {
        (Some((a, _)), Some((b, _))) => Some((f(a)? - f(b)?).abs()),
        _ => None,
    };
    let reach = |dense: &DenseOutput, fraction: f64| {
        dense
            .curve(weights)
            .first_reach(fraction * steady_state, steady_state.signum())
    };
    let instant = |fraction: f64| {
        loose.as_ref()?;
        Some((reach(&loose_dense, fraction)? - reach(&dense, fraction)?).abs())
    };
    let accuracy = StepAccuracy {
        rise_time: tight
            .as_ref()
            .and(instant(thresholds.rise_low))
            .zip(instant(thresholds.rise_high))
            .map(|(a, b)| a + b),
        settling_time: diff(&|i| i.settling_time),
        overshoot: diff(&|i| Some(i.overshoot)),
        peak: diff(&|i| Some(i.peak)),
    };
    let (info, turning) = match tight {
        Some((info, turning)) => (Some(info), turning),
        None => (None, Vec::new()),
    };
    Ok(SimulatedStep {
        info,
        accuracy,
        turning,
        dense,
        check: loose_dense,
        run,
        check_run,
    })
}

/// Golden-section iterations refining the largest magnitude inside one step: the bracket shrinks
/// by 0.618 per iteration, to 10⁻¹⁰ of the step after 48, so the value is exact to about
/// 10⁻²⁰ of its curvature where the quantity is smooth, and to 10⁻¹⁰ of the step times its slope
/// at a kink.
const GOLDEN_ITERATIONS: usize = 48;

/// The largest `|g|` over a run and the first instant it is reached, `(t (s), |g|)`; `None` for
/// an empty run. `g(k, t, x)` is a quantity of the state `x` at time `t` on step `k` (e.g. the
/// load's acceleration: the model's right-hand side at the interpolated state).
///
/// Bracketed on each step's start, middle and end, then refined by golden-section search on
/// `|g|` over the step of the largest sample and its two neighbours (Kiefer 1953; a search on
/// `|g|` rather than a root of `ġ = 0`, because a model's right-hand side may have kinks —
/// `|F_p|`, a spool crossing its centre — where `ġ` jumps). Each step is read on its own
/// closed interval: an integrator ends a step at every event and input edge, so where the
/// quantity jumps between steps (an end stop reached or left) both one-sided limits are
/// candidates and no value across the jump is ever interpolated.
pub fn largest_magnitude(
    dense: &DenseOutput,
    g: impl Fn(usize, f64, &DVector<f64>) -> f64,
) -> Option<(f64, f64)> {
    let at = |k: usize, theta: f64| {
        let s = &dense.steps[k];
        let t = s.t0 + theta * s.h;
        (t, g(k, t, &s.state(theta)).abs())
    };
    let better = |a: (f64, f64), b: (f64, f64)| if b.1 > a.1 { b } else { a };
    let (mut best, mut best_step) = ((f64::NAN, f64::NEG_INFINITY), 0);
    for k in 0..dense.steps.len() {
        for theta in [0.0, 0.5, 1.0] {
            let sample = at(k, theta);
            if sample.1 > best.1 {
                (best, best_step) = (sample, k);
            }
        }
    }
    if dense.steps.is_empty() {
        return None;
    }
    let last = dense.steps.len() - 1;
    for k in best_step.saturating_sub(1)..=(best_step + 1).min(last) {
        best = better(best, golden_maximum(|theta| at(k, theta)));
    }
    Some(best)
}

/// The golden-section search for the largest `f(θ).1` on θ ∈ [0, 1] ([`GOLDEN_ITERATIONS`]).
fn golden_maximum(f: impl Fn(f64) -> (f64, f64)) -> (f64, f64) {
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut lo, mut hi) = (0.0, 1.0);
    let (mut a, mut b) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..GOLDEN_ITERATIONS {
        if fa.1 >= fb.1 {
            (hi, b, fb) = (b, a, fa);
            a = hi - ratio * (hi - lo);
            fa = f(a);
        } else {
            (lo, a, fa) = (a, b, fb);
            b = lo + ratio * (hi - lo);
            fb = f(b);
        }
    }
    if fa.1 >= fb.1 {
        fa
    } else {
        fb
    }
}
