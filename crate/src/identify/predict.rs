//! The simulated characteristics of a description at the measured times.
//!
//! - A linear system (any description; a drive model through its linear state space) driven by
//!   a known [`InputSignal`]: the signal is split into shifted steps and ramps
//!   (`u = Σ c_k·H(t − τ_k) + Σ d_k·(t − τ_k)·H(t − τ_k)`, exact for every piecewise-linear
//!   signal of [`InputSignal`]) and each term is the exact step or ramp response of the system
//!   with its dead time increased by `τ_k` ([`step_response`], [`ramp_response`]: exact
//!   discretisation, exact fractional delay), summed on a uniform grid from 0.
//! - A linear system driven by the measured input: the input is resampled linearly onto a
//!   uniform grid from the first sample and simulated with a first-order hold
//!   ([`forced_response`], exact for that piecewise-linear input).
//! - The pneumatic motor driven by a known flow signal: its own [`Lpm::simulate`], which keeps
//!   the end stops and the resisting force F (nonlinear), on a uniform grid from 0.
//!
//! The grid spacing is the mean measured sample period; the simulated samples are linearly
//! interpolated at the measured times (exact at the grid points, so on a uniform record whose
//! times are multiples of its period no interpolation error enters; otherwise the error is
//! at most `dt²/8·max|ÿ|`). The description's output is the displacement;
//! velocity and acceleration are its derivatives `C·A·x (+ C·B·u)` and `C·A²·x + C·A·B·u`, which
//! exist as functions for a step input only when `D = 0` (and `C·B = 0` for the acceleration).

use crate::data::interpolate_linear;
use crate::description::{Description, System};
use crate::error::{Error, Result};
use crate::identify::request::Characteristic;
use crate::lti::time_grid::{TimeGrid, MAX_SAMPLES};
use crate::lti::time_response::{forced_response, ramp_response, step_response, InputHold};
use crate::lti::StateSpace;
use crate::models::description::DriveModel;
use crate::models::input::InputSignal;
use crate::models::pneumatic::{Lpm, LpmInput, LpmOutput};

/// What drives the model, prepared once for all evaluations of a fit.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Excitation {
    /// A known signal; the model starts at rest at t = 0.
    Signal(InputSignal),
    /// The measured input resampled on the grid `k·dt` from `origin` (s).
    Sampled {
        origin: f64,
        grid: TimeGrid,
        u: Vec<f64>,
    },
}

impl Excitation {
    /// The measured input `(t, u)` (checked by the caller) resampled at the mean sample period.
    pub(crate) fn sampled(t: &[f64], u: &[f64]) -> Result<Self> {
        let origin = t[0];
        let grid = uniform_grid(t[t.len() - 1] - origin, mean_spacing(t))?;
        let at: Vec<f64> = grid
            .times()
            .iter()
            .map(|tk| (origin + tk).min(t[t.len() - 1]))
            .collect();
        Ok(Excitation::Sampled {
            origin,
            grid,
            u: interpolate_linear(t, u, &at)?,
        })
    }
}

/// A uniform grid from 0 at the mean spacing `dt` of the measured times (so that a uniform
/// record's samples fall on grid points), covering `t_end` (s) with one sample to spare; past
/// [`MAX_SAMPLES`] the spacing is widened to fit.
pub(crate) fn uniform_grid(t_end: f64, dt: f64) -> Result<TimeGrid> {
    let needed = (t_end / dt - 1e-9).ceil() + 2.0;
    let (n, dt) = if needed <= MAX_SAMPLES as f64 {
        (needed as usize, dt)
    } else {
        (MAX_SAMPLES, t_end / (MAX_SAMPLES - 2) as f64)
    };
    TimeGrid::from_end(dt * (n - 1) as f64, n)
}

/// Mean spacing of strictly increasing times (at least 2).
pub(crate) fn mean_spacing(t: &[f64]) -> f64 {
    (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64
}

/// The characteristics `which` of `system` under `input` at the times `t` (strictly increasing,
/// all ≥ 0 for a signal, starting at the record's first sample for a sampled input).
pub(crate) fn predict(
    system: &Description,
    input: &Excitation,
    t: &[f64],
    which: &[Characteristic],
) -> Result<Vec<Vec<f64>>> {
    if let (
        System::Model(DriveModel::Lpm {
            params,
            input: LpmInput::Flow,
            ..
        }),
        Excitation::Signal(signal),
    ) = (&system.system, input)
    {
        let grid = uniform_grid(t[t.len() - 1], mean_spacing(t))?;
        let run =
            Lpm::from_values(params)?.simulate(signal, grid.dt * (grid.n - 1) as f64, grid.dt)?;
        return which
            .iter()
            .map(|c| {
                let y = match c {
                    Characteristic::Displacement => &run.displacement,
                    Characteristic::Velocity => &run.velocity,
                    Characteristic::Acceleration => &run.acceleration,
                };
                interpolate_linear(&run.t, y, t)
            })
            .collect();
    }
    predict_linear(&system.evaluate()?.system, input, t, which)
}

/// The characteristics `which` of the linear system `sys` (output: the displacement) under
/// `input` at the times `t`, as [`predict`] (a loop's `z/r`, built by the caller).
pub(crate) fn predict_linear(
    sys: &StateSpace,
    input: &Excitation,
    t: &[f64],
    which: &[Characteristic],
) -> Result<Vec<Vec<f64>>> {
    which
        .iter()
        .map(|c| {
            let derived = derivative_system(sys, *c)?;
            match input {
                Excitation::Signal(signal) => {
                    let grid = uniform_grid(t[t.len() - 1], mean_spacing(t))?;
                    let y = signal_response(&derived, signal, grid)?;
                    interpolate_linear(&grid.times(), &y, t)
                }
                Excitation::Sampled { origin, grid, u } => {
                    let times = grid.times();
                    let y = forced_response(&derived, &times, u, InputHold::Linear)?.y;
                    let at: Vec<f64> = t.iter().map(|tk| tk - origin).collect();
                    interpolate_linear(&times, &y, &at)
                }
            }
        })
        .collect()
}

/// A drive model must observe its displacement: the fit derives the other characteristics.
pub(crate) fn check_displacement_output(system: &Description) -> Result<()> {
    let displacement = match &system.system {
        System::Model(DriveModel::Lpm { output, .. }) => *output == LpmOutput::Displacement,
        System::Model(DriveModel::Lhmpd { output, .. }) => {
            *output == crate::models::hydraulic::LinearOutput::Displacement
        }
        _ => true,
    };
    if displacement {
        Ok(())
    } else {
        Err(Error::Invalid {
            what: "system.output: the fit takes the model's displacement and derives velocity and acceleration from it; set \"output\": \"displacement\"".into(),
        })
    }
}

/// The system whose output is the `which` derivative of `sys`'s output.
fn derivative_system(sys: &StateSpace, which: Characteristic) -> Result<StateSpace> {
    let order = match which {
        Characteristic::Displacement => return Ok(sys.clone()),
        Characteristic::Velocity => 1,
        Characteristic::Acceleration => 2,
    };
    let not_a_function = |what: &str| {
        Error::Invalid {
        what: format!(
            "system: {what}, so the {} of a step response is not a function (it holds a Dirac impulse); fit a lower derivative",
            if order == 1 { "velocity" } else { "acceleration" }
        ),
    }
    };
    if sys.d != 0.0 {
        return Err(not_a_function(
            "the displacement has a direct feed-through D ≠ 0",
        ));
    }
    let ca = &sys.c * &sys.a;
    let cb = (&sys.c * &sys.b)[0];
    if order == 1 {
        return StateSpace::new(sys.a.clone(), sys.b.clone(), ca, cb, sys.delay);
    }
    if cb.abs() > 1e-12 * sys.c.norm() * sys.b.norm() {
        return Err(not_a_function(
            "the velocity has a direct feed-through C·B ≠ 0",
        ));
    }
    let cab = (&ca * &sys.b)[0];
    StateSpace::new(sys.a.clone(), sys.b.clone(), &ca * &sys.a, cab, sys.delay)
}

/// A shifted step `H(t − τ)` or ramp `(t − τ)·H(t − τ)` with its weight.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Term {
    Step { at: f64, weight: f64 },
    Ramp { at: f64, weight: f64 },
}

/// `signal` as a sum of shifted steps and ramps.
fn terms(signal: &InputSignal) -> Vec<Term> {
    let step = |at, weight| Term::Step { at, weight };
    match *signal {
        InputSignal::Step {
            base,
            amplitude,
            t_start,
        } => vec![step(0.0, base), step(t_start, amplitude)],
        InputSignal::Ramp {
            base,
            amplitude,
            t_start,
            rise_time,
        } => vec![
            step(0.0, base),
            Term::Ramp {
                at: t_start,
                weight: amplitude / rise_time,
            },
            Term::Ramp {
                at: t_start + rise_time,
                weight: -amplitude / rise_time,
            },
        ],
        InputSignal::Pulse {
            base,
            amplitude,
            t_start,
            width,
        } => vec![
            step(0.0, base),
            step(t_start, amplitude),
            step(t_start + width, -amplitude),
        ],
        InputSignal::Cycle {
            base,
            amplitude,
            t_start,
            stroke_time,
            dwell,
            return_time,
        } => {
            let back = t_start + stroke_time + dwell;
            vec![
                step(0.0, base),
                step(t_start, amplitude),
                step(t_start + stroke_time, -amplitude),
                step(back, -amplitude),
                step(back + return_time, amplitude),
            ]
        }
    }
}

/// The exact response of `sys` to `signal` on `grid`, by superposition of [`terms`].
fn signal_response(sys: &StateSpace, signal: &InputSignal, grid: TimeGrid) -> Result<Vec<f64>> {
    signal.validate(f64::MAX)?;
    let t_last = grid.dt * (grid.n - 1) as f64;
    let mut y = vec![0.0; grid.n];
    for term in terms(signal) {
        let (at, weight) = match term {
            Term::Step { at, weight } | Term::Ramp { at, weight } => (at, weight),
        };
        if weight == 0.0 || at >= t_last {
            continue;
        }
        let shifted = StateSpace::new(
            sys.a.clone(),
            sys.b.clone(),
            sys.c.clone(),
            sys.d,
            sys.delay + at,
        )?;
        let r = match term {
            Term::Step { .. } => step_response(&shifted, grid)?,
            Term::Ramp { .. } => ramp_response(&shifted, grid)?,
        };
        y.iter_mut()
            .zip(&r.y)
            .for_each(|(acc, v)| *acc += weight * v);
    }
    Ok(y)
}
