//! The instrument's design against a measured record: the record overlaid on the frame's time
//! plots (decimated, in display units), the design's response at the measured times, the error
//! figures of each measured characteristic, the dynamic figures of both sides, and the fit of the
//! design's own parameters to the record.
//!
//! The design is a frame's (a [`FrameRequest`]: drive or block chain, law, loop, damper,
//! corrections) and the record was driven by the frame's `command`, from rest at t = 0: a
//! design without a loop is simulated as its plant's description ([`crate::identify::predict`]:
//! the pneumatic motor with its end stops, any other plant linear), a loop as its `z/r`. Only the
//! samples at t ≥ 0 are compared. The record's columns are taken in the model's internal units
//! (cm, cm/s, cm/s²; a file in other units is scaled by the fit's target `scale`).
//!
//! A fit ([`DesignFitProblem`], [`fit_design`]) varies design keys as the optimiser names them
//! ([`crate::control::design::with_design_param`]: `plant.m`, `plant.b0.K`, `controller.K_P`),
//! so the instrument takes the fitted values back into the same design.

use serde::{Deserialize, Serialize};

use crate::control::design::with_design_param;
use crate::control::loops::Structure;
use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::data::compare::MIN_COMPARED_SAMPLES;
use crate::data::interpolate_linear;
use crate::data::measurement::trajectory_figures;
use crate::data::{error_figures, ErrorFigures, MeasuredFigures, Measurement, StepOptions};
use crate::description::DEFAULT_PADE_ORDER;
use crate::error::{Error, Result};
use crate::identify::fit::{check_count, identify_model, FitModel, FitSpec};
use crate::identify::predict::{mean_spacing, predict_linear, uniform_grid, Excitation};
use crate::identify::{Characteristic, FitInput, FitParameter, FitReport, Target};
use crate::lti::StateSpace;
use crate::models::description::{DriveModel, Simulation, SimulationRequest};
use crate::models::input::InputSignal;
use crate::optimize::{Control, LeastSquaresOptions, Progress};

use super::{DisplayUnits, FrameRequest};

/// Most points of each overlaid channel: a record is decimated to this many (min–max pairs per
/// bucket, so noise bands and spikes stay visible) before it crosses to the page.
pub const OVERLAY_POINTS: usize = 2000;

/// The characteristics in the instrument's plot order.
const CHARACTERISTICS: [Characteristic; 3] = [
    Characteristic::Displacement,
    Characteristic::Velocity,
    Characteristic::Acceleration,
];

/// Whether a design is its plant alone (no law, damper, sensor or correction, open).
pub(crate) fn is_bare(d: &LoopRequest) -> bool {
    d.controller.is_none()
        && d.damper.is_none()
        && d.sensor.is_none()
        && d.prefilter.is_none()
        && d.forward.is_none()
        && d.feedback.is_none()
        && d.structure == Structure::Open
}

/// What simulates a design at measured times: what the frame's time view draws.
pub(crate) enum DesignModel {
    /// The linear design (the plant alone, or a loop's `z/r`).
    Linear(StateSpace),
    /// The drive's nonlinear model simulated from rest, open loop (a `nonlinear` frame).
    Simulated(DriveModel),
}

impl DesignModel {
    /// The model of `design` (built once; range errors name the field); `nonlinear` as the
    /// frame request's.
    pub(crate) fn of(design: &LoopRequest, nonlinear: bool) -> Result<Self> {
        if nonlinear {
            let PlantDescription::Model(model) = &design.plant else {
                return Err(Error::Invalid {
                    what: "nonlinear: only a drive model (lpm, lhmpd) has a nonlinear simulation"
                        .into(),
                });
            };
            model.clone().to_state_space()?;
            return Ok(DesignModel::Simulated(model.clone()));
        }
        if !is_bare(design) {
            return Ok(DesignModel::Linear(design.systems()?.reference));
        }
        Ok(DesignModel::Linear(design.plant.state_space(
            design.pade_order.unwrap_or(DEFAULT_PADE_ORDER),
        )?))
    }

    /// The characteristics `which` under `signal` at the times `t` (≥ 0, increasing).
    pub(crate) fn predict(
        &self,
        signal: &InputSignal,
        t: &[f64],
        which: &[Characteristic],
    ) -> Result<Vec<Vec<f64>>> {
        let model = match self {
            DesignModel::Linear(sys) => {
                return predict_linear(sys, &Excitation::Signal(signal.clone()), t, which)
            }
            DesignModel::Simulated(model) => model,
        };
        let grid = uniform_grid(t[t.len() - 1], mean_spacing(t))?;
        let run = SimulationRequest {
            model: model.clone(),
            signal: signal.clone(),
            t_end: grid.dt * (grid.n - 1) as f64,
            dt: grid.dt,
            solver: None,
            x0: None,
        }
        .run()?;
        let (tr, z, v, a) = match &run {
            Simulation::Lpm(r) => (&r.t, &r.displacement, &r.velocity, &r.acceleration),
            Simulation::Lhmpd(r) => (&r.t, &r.displacement, &r.velocity, &r.acceleration),
        };
        which
            .iter()
            .map(|c| {
                let y = match c {
                    Characteristic::Displacement => z,
                    Characteristic::Velocity => v,
                    Characteristic::Acceleration => a,
                };
                interpolate_linear(tr, y, t)
            })
            .collect()
    }
}

/// The measured channels at the overlay's times, in display units (`null`: not in the record).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RecordOverlay {
    /// Times (s), at most 2·[`OVERLAY_POINTS`].
    pub t: Vec<f64>,
    /// z.
    pub displacement: Option<Vec<f64>>,
    /// ż.
    pub velocity: Option<Vec<f64>>,
    /// z̈.
    pub acceleration: Option<Vec<f64>>,
}

/// One measured characteristic against the design.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ChannelComparison {
    /// Which characteristic.
    pub characteristic: Characteristic,
    /// Its unit in the file (the figures' unit), if the header gave one.
    pub unit: Option<String>,
    /// Fit %, maximum error %, RMSE and the study's relative modelling error with its 10 %
    /// criterion, on the samples at t ≥ 0; `null` with `reason` when the design has no such
    /// characteristic (e.g. a velocity with a direct feed-through).
    pub figures: Option<ErrorFigures>,
    /// Why `figures` is `null`.
    pub reason: Option<String>,
}

/// The dynamic figures of one side (the record's definitions: step figures of z, max |z̈|),
/// or why they do not exist.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct SideFigures {
    /// The figures, in the record's (model's) units.
    pub figures: Option<MeasuredFigures>,
    /// Why `figures` is `null`.
    pub reason: Option<String>,
}

impl SideFigures {
    fn of(r: Result<MeasuredFigures>) -> Self {
        match r {
            Ok(f) => Self {
                figures: Some(f),
                reason: None,
            },
            Err(e) => Self {
                figures: None,
                reason: Some(e.to_string()),
            },
        }
    }
}

/// A record against the instrument's design (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct DesignComparison {
    /// The frame's display units (the overlay's).
    pub units: DisplayUnits,
    /// The record for the time plots.
    pub overlay: RecordOverlay,
    /// Last measured time (s): the horizon that shows the whole record.
    pub t_end: f64,
    /// Samples compared (those at t ≥ 0).
    pub samples: usize,
    /// Each measured characteristic, in the order z, ż, z̈.
    pub channels: Vec<ChannelComparison>,
    /// The record's dynamic figures.
    pub measured: SideFigures,
    /// The design's, by the same definitions at the same times.
    pub simulated: SideFigures,
    /// Things the user should know (from the import, the window and the comparison).
    pub notes: Vec<String>,
}

/// The measured column of `c`.
fn channel(m: &Measurement, c: Characteristic) -> Option<&crate::data::Column> {
    match c {
        Characteristic::Displacement => m.displacement.as_ref(),
        Characteristic::Velocity => m.velocity.as_ref(),
        Characteristic::Acceleration => m.acceleration.as_ref(),
    }
}

/// Compare `measurement` with the design of `request` driven by its command (see the module
/// docs). Fails, naming the field, when the design cannot be built or fewer than two samples
/// lie at t ≥ 0; a characteristic the design lacks is reported in its channel.
pub fn compare_design(
    request: &FrameRequest,
    measurement: &Measurement,
) -> Result<DesignComparison> {
    request.command.validate(f64::MAX)?;
    let model = DesignModel::of(&request.design, request.nonlinear)?;
    let units = DisplayUnits::of(request.units, &request.design.plant);
    let first = measurement.t.partition_point(|&t| t < 0.0);
    let t = &measurement.t[first..];
    if t.len() < MIN_COMPARED_SAMPLES {
        return Err(Error::Invalid {
            what: format!(
                "window: {} measured samples at t ≥ 0, where the design runs from rest; the comparison needs at least {MIN_COMPARED_SAMPLES} (lower the time offset)",
                t.len()
            ),
        });
    }
    let mut notes = measurement.notes.clone();
    if first > 0 {
        notes.push(format!(
            "{first} samples before t = 0 are shown, not compared (the design is at rest until t = 0)"
        ));
    }
    let input = &request.command;
    let mut channels = Vec::new();
    for c in CHARACTERISTICS {
        let Some(col) = channel(measurement, c) else {
            continue;
        };
        let outcome = model
            .predict(input, t, &[c])
            .and_then(|y| error_figures(&col.values[first..], &y[0]));
        let (figures, reason) = match outcome {
            Ok(f) => (Some(f), None),
            Err(e) => (None, Some(e.to_string())),
        };
        channels.push(ChannelComparison {
            characteristic: c,
            unit: col.unit.clone(),
            figures,
            reason,
        });
    }
    let options = StepOptions::default();
    let simulated = model
        .predict(
            input,
            t,
            &[Characteristic::Displacement, Characteristic::Acceleration],
        )
        .and_then(|y| trajectory_figures(t, &y[0], &y[1], &options));
    Ok(DesignComparison {
        overlay: overlay(measurement, units.length_factor),
        units,
        t_end: measurement.t.last().copied().unwrap_or(0.0),
        samples: t.len(),
        channels,
        measured: SideFigures::of(measurement.figures(&options)),
        simulated: SideFigures::of(simulated),
        notes,
    })
}

/// The record decimated to at most [`OVERLAY_POINTS`] buckets, each kept as the samples of its
/// smallest and largest displacement (or first channel), in time order, scaled by `factor`.
fn overlay(m: &Measurement, factor: f64) -> RecordOverlay {
    let keep = decimated(
        &m.t,
        CHARACTERISTICS
            .iter()
            .find_map(|c| channel(m, *c))
            .map(|c| &c.values[..]),
    );
    let pick = |c: Characteristic| {
        channel(m, c).map(|col| keep.iter().map(|&i| col.values[i] * factor).collect())
    };
    RecordOverlay {
        t: keep.iter().map(|&i| m.t[i]).collect(),
        displacement: pick(Characteristic::Displacement),
        velocity: pick(Characteristic::Velocity),
        acceleration: pick(Characteristic::Acceleration),
    }
}

/// Indices kept of `t`: all of them up to 2·[`OVERLAY_POINTS`], else per bucket the first and
/// last sample or, with `y`, the samples of its minimum and maximum.
fn decimated(t: &[f64], y: Option<&[f64]>) -> Vec<usize> {
    let n = t.len();
    if n <= 2 * OVERLAY_POINTS {
        return (0..n).collect();
    }
    let mut keep = Vec::with_capacity(2 * OVERLAY_POINTS);
    for b in 0..OVERLAY_POINTS {
        let (lo, hi) = (b * n / OVERLAY_POINTS, (b + 1) * n / OVERLAY_POINTS);
        let (mut a, mut z) = (lo, hi - 1);
        if let Some(y) = y {
            let by = |i: &usize, j: &usize| y[*i].total_cmp(&y[*j]);
            a = (lo..hi).min_by(by).unwrap_or(lo);
            z = (lo..hi).max_by(by).unwrap_or(lo);
        }
        keep.push(a.min(z));
        if a != z {
            keep.push(a.max(z));
        }
    }
    keep
}

/// A fit of the instrument's design to a measured record: which design keys to fit, with start
/// and bounds, and which characteristics to match. The record was driven by `command`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct DesignFitProblem {
    /// The design with the values of every parameter that is not fitted.
    pub design: LoopRequest,
    /// The command that drove the record (the frame's).
    pub command: InputSignal,
    /// Simulate the drive's nonlinear model, as a `nonlinear` frame's time view does.
    #[serde(default)]
    pub nonlinear: bool,
    /// The fitted design keys (`plant.m`, `plant.b0.K`, `controller.K_P`, …).
    pub parameters: Vec<FitParameter>,
    /// The characteristics to match.
    pub fit: Vec<Target>,
    /// Least-squares settings (scipy's defaults).
    #[serde(default)]
    pub options: LeastSquaresOptions,
}

/// A design varied by a fit, simulated as its frame draws it.
struct FittedDesign<'a> {
    design: &'a LoopRequest,
    nonlinear: bool,
}

impl FitModel for FittedDesign<'_> {
    type Set = DesignModel;
    fn with_values(&self, keys: &[FitParameter], x: &[f64]) -> Result<DesignModel> {
        check_count(keys, x)?;
        let mut d = self.design.clone();
        for (p, &v) in keys.iter().zip(x) {
            d = with_design_param(&d, &p.key, v)?;
        }
        DesignModel::of(&d, self.nonlinear)
    }
    fn check(&self, key: &str, value: f64) -> Result<()> {
        DesignModel::of(&with_design_param(self.design, key, value)?, self.nonlinear).map(|_| ())
    }
    fn simulate(
        set: &DesignModel,
        input: &Excitation,
        t: &[f64],
        which: &[Characteristic],
    ) -> Result<Vec<Vec<f64>>> {
        let Excitation::Signal(signal) = input else {
            return Err(Error::Invalid {
                what: "input: a design is fitted to the record of its command".into(),
            });
        };
        set.predict(signal, t, which)
    }
}

/// Fit `problem`'s design keys to `measurement` ([`crate::identify`]'s least squares, standard
/// errors and before/after figures); `progress` may cancel.
pub fn fit_design<P>(
    problem: &DesignFitProblem,
    measurement: &Measurement,
    progress: P,
) -> Result<FitReport>
where
    P: FnMut(&Progress) -> Control,
{
    problem.command.validate(f64::MAX)?;
    let input = FitInput::Signal(problem.command.clone());
    let spec = FitSpec {
        parameters: &problem.parameters,
        input: &input,
        fit: &problem.fit,
        options: &problem.options,
    };
    let model = FittedDesign {
        design: &problem.design,
        nonlinear: problem.nonlinear,
    };
    let mut report = identify_model(&model, &spec, measurement, progress)?;
    // The curves cross to the page: decimated like the overlay.
    for c in &mut report.characteristics {
        let keep = decimated(&c.t, Some(&c.measured));
        if keep.len() < c.t.len() {
            for v in [&mut c.t, &mut c.measured, &mut c.initial, &mut c.fitted] {
                *v = keep.iter().map(|&i| v[i]).collect();
            }
        }
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_in_time_order() {
        let n = 10 * OVERLAY_POINTS + 7;
        let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let y: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64).collect();
        let keep = decimated(&t, Some(&y));
        assert!(keep.len() <= 2 * OVERLAY_POINTS);
        assert!(keep.windows(2).all(|w| w[0] < w[1]));
        let max = y.iter().copied().fold(f64::MIN, f64::max);
        assert!(keep.iter().any(|&i| y[i] == max));
        assert_eq!(decimated(&t[..10], None), (0..10).collect::<Vec<_>>());
    }
}
