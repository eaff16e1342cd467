//! The step figures of a frame whose time response is a drive's nonlinear simulation, open
//! loop, from rest: the hydraulic drive (LHMPD with its valve and Coulomb friction, DOPRI5/
//! RODAS4) and the pneumatic motor between its end stops (RK4 with located contacts). Read on
//! the integrator's dense output and stated with their achieved accuracy, by the code the
//! nonlinear loop uses ([`crate::analysis::simulated::simulated_step`]: crossings refined on the
//! interpolant, the run repeated at [`crate::analysis::simulated::ACCURACY_CHECK`] times tighter
//! tolerances, each figure ± its change; for the pneumatic motor's fixed-step RK4, whose local
//! error is O(h⁵), that is a run at half the step).
//!
//! As the linear figures, they are those of a step of the command's amplitude from rest at
//! t = 0, whatever the command's shape. The figures read on the simulation are those of the
//! primary characteristic (the linearisation's choice: the velocity for the integrating drives)
//! — response time, settling time, overshoot (and, in the record, its steady state and peak)
//! —, the final velocity and the maximum acceleration a_max; the steady state is the
//! simulation's final value once it has settled to [`STEADY_SPREAD`] (the frame's nonlinear
//! horizon for that step, [`super::time`], doubled while it moves more), and the final
//! velocity's accuracy includes that spread.
//! a_max is the largest |z̈| of the model's right-hand side on the interpolated state
//! ([`largest_magnitude`]): continuous for the hydraulic drive (its friction is smoothed,
//! `tanh(ż/v_ε)`), and for the pneumatic motor the one-sided limits on either side of each
//! contact and release (the impact's impulse is not an acceleration; z̈ = 0 on a stop). A drive
//! that does not move under the step (the valve's dead band, the friction, a resisting force the
//! flow cannot overcome, a piston that ends on a stop) keeps the linearisation's figures, stated
//! as such (`source: linear`). The other characteristics, the frequency figures and the pole
//! figures are those of the linear model (the linearisation at the operating current for the
//! hydraulic drive), with no accuracy.

use crate::analysis::figure_key::FigureKey;
use crate::analysis::figures::{Characteristic, Figures, ResponseTimeDef};
use crate::analysis::influence::FigureValue;
use crate::analysis::simulated::{largest_magnitude, simulated_step};
use crate::control::plant::PlantDescription;
use crate::error::Result;
use crate::lti::crossings::PiecewiseResponse;
use crate::lti::step_metrics::StepThresholds;
use crate::models::description::{hydraulic_params, DriveModel};
use crate::models::hydraulic::{rest_state, state, Lhmpd, LinearOutput};
use crate::models::input::InputSignal;
use crate::models::pneumatic::{Lpm, LpmInput, LpmOutput, STEP_FRACTION};
use crate::ode::{solve_dense, DenseCurve, DenseOutput, Options};

use super::time::{NonlinearRuns, NONLINEAR_EXTENSIONS, NONLINEAR_STEPS};
use super::{FrameRequest, ResponseSource};

/// A frame's figures (internal units), the response their step figures are read on, and the
/// achieved accuracy of each figure read on a simulation.
pub(super) struct FrameFigures {
    /// Every figure, the simulation's where it has them.
    pub figures: Figures,
    /// The linear response, or the nonlinear simulation.
    pub source: ResponseSource,
    /// `(figure, ± its change under the accuracy check)`, internal units.
    pub accuracy: Vec<(FigureKey, f64)>,
}

impl FrameFigures {
    fn linear(figures: Figures) -> Self {
        Self {
            figures,
            source: ResponseSource::Linear,
            accuracy: Vec::new(),
        }
    }
}

/// Largest change of the primary characteristic over the last fifth of the figures' run,
/// relative to its final value, below which that final value is its steady state: far inside
/// any band a figure is read in (the narrowest offered is 0.1 %), and above the integrator's
/// error at the frame's rtol 10⁻⁶.
const STEADY_SPREAD: f64 = 1e-6;

/// The final value of `curve` and its largest distance from it over the last fifth of the run
/// (on the knots).
fn tail_spread(curve: &DenseCurve<'_>) -> (f64, f64) {
    let knots = curve.knots();
    let (Some(&end), Some(&start)) = (knots.last(), knots.first()) else {
        return (0.0, 0.0);
    };
    let last = curve.value(knots.len() - 1);
    let from = start + 0.8 * (end - start);
    let spread = (0..knots.len())
        .filter(|&k| knots[k] >= from)
        .map(|k| (curve.value(k) - last).abs())
        .fold(0.0, f64::max);
    (last, spread)
}

/// A drive simulated for the figures' step, and how its dense runs are taken.
enum SimulatedDrive {
    /// The LHMPD from rest (its adaptive integrator; the options' tolerances).
    Hydraulic(Lhmpd),
    /// The LPM from rest on its lower stop (RK4 with the step scaled to the tolerance: a 32
    /// times tighter `rtol` halves the step, which divides RK4's O(h⁵) local error by 32).
    Pneumatic(Lpm, InputSignal),
}

impl SimulatedDrive {
    /// The drive of a nonlinear frame request whose linear figures are those of the drive alone,
    /// command → displacement (`None`: a loop, a damper or a correction, whose figures the
    /// open-loop simulation does not describe; another input or output; another design).
    fn of(request: &FrameRequest, step: &InputSignal) -> Result<Option<Self>> {
        if !request.nonlinear || !super::measured::is_bare(&request.design) {
            return Ok(None);
        }
        Ok(match &request.design.plant {
            PlantDescription::Model(DriveModel::Lhmpd {
                params,
                output: LinearOutput::Displacement,
                ..
            }) => Some(Self::Hydraulic(Lhmpd::new(
                hydraulic_params(params)?,
                step.clone(),
            )?)),
            PlantDescription::Model(DriveModel::Lpm {
                params,
                input: LpmInput::Flow,
                output: LpmOutput::Displacement,
            }) => Some(Self::Pneumatic(Lpm::from_values(params)?, step.clone())),
            _ => None,
        })
    }

    /// The model's longest simulation (s).
    fn longest(&self) -> f64 {
        match self {
            Self::Hydraulic(_) => crate::models::hydraulic::MAX_SIM_TIME,
            Self::Pneumatic(..) => crate::models::pneumatic::MAX_SIM_TIME,
        }
    }

    /// The index of z and of ż in the state.
    fn states(&self) -> (usize, usize) {
        match self {
            Self::Hydraulic(_) => (state::Z, state::Z_DOT),
            Self::Pneumatic(..) => (0, 1),
        }
    }

    /// The dense run to `t_end` at `options` (`base`: the loose run's), and for the pneumatic
    /// motor whether the piston is free on each step.
    fn run(
        &self,
        t_end: f64,
        options: &Options,
        base: &Options,
    ) -> Result<(Vec<bool>, DenseOutput)> {
        match self {
            Self::Hydraulic(model) => {
                let x0 = rest_state(model.params());
                Ok((Vec::new(), solve_dense(model, 0.0, &x0, t_end, options)?.1))
            }
            Self::Pneumatic(lpm, step) => {
                let refine = (base.rtol / options.rtol).powf(0.2);
                let d = lpm.simulate_dense(step, t_end, STEP_FRACTION / refine)?;
                Ok((d.free, d.dense))
            }
        }
    }

    /// z̈ (cm/s²) at time `t` on step `k` of a run, state `x`: the model's right-hand side.
    fn acceleration(&self, free: &[bool], k: usize, t: f64, x: &[f64]) -> f64 {
        match self {
            Self::Hydraulic(model) => model.derivatives(x, model.input().value(t))[state::Z_DOT],
            Self::Pneumatic(lpm, _) => lpm.acceleration(x, free.get(k).copied().unwrap_or(true)),
        }
    }

    /// a_max of a run and of its check run: the tighter one's, ± the change.
    fn max_acceleration(
        &self,
        (free, dense): (&[bool], &DenseOutput),
        (check_free, check): (&[bool], &DenseOutput),
    ) -> Option<(f64, f64)> {
        let peak = |free: &[bool], dense: &DenseOutput| {
            largest_magnitude(dense, |k, t, x| self.acceleration(free, k, t, x.as_slice()))
                .map(|(_, a)| a)
        };
        let a = peak(free, dense)?;
        Some((
            a,
            peak(check_free, check).map_or(f64::NAN, |b| (a - b).abs()),
        ))
    }
}

/// The figures of the request, from `figures` (the linear model's): for a simulated drive with
/// its step figures and a_max replaced by the simulation's, the source and the achieved accuracy
/// of each replaced figure (internal units); otherwise `figures` unchanged, from the linear
/// system. `runs` holds the frame's nonlinear runs (the time view's may be the figures' step).
pub(super) fn simulated_figures(
    request: &FrameRequest,
    mut figures: Figures,
    runs: &mut NonlinearRuns,
) -> Result<FrameFigures> {
    // The figures' step (as the linear figures': the command's amplitude from rest at t = 0),
    // simulated on the frame's nonlinear horizon for it.
    let step_request = FrameRequest {
        command: InputSignal::Step {
            base: 0.0,
            amplitude: figures.definitions.amplitude,
            t_start: 0.0,
        },
        ..request.clone()
    };
    let Some(drive) = SimulatedDrive::of(request, &step_request.command)? else {
        return Ok(FrameFigures::linear(figures));
    };
    let (mut t_end, (_, z, v, _, _)) = runs.get(&step_request)?;
    let (z_state, v_state) = drive.states();
    let (weight, last) = match figures.primary {
        Characteristic::Displacement => (z_state, z.last()),
        _ => (v_state, v.last()),
    };
    if last.copied().unwrap_or(0.0) == 0.0 {
        return Ok(FrameFigures::linear(figures));
    }
    let options = Options {
        n_output: NONLINEAR_STEPS as usize + 1,
        breakpoints: step_request.command.breakpoints(),
        ..Options::default()
    };
    let dim = match drive {
        SimulatedDrive::Hydraulic(_) => crate::models::hydraulic::N_STATES,
        SimulatedDrive::Pneumatic(..) => 3,
    };
    let mut weights = vec![0.0; dim];
    weights[weight] = 1.0;
    // The steady state is the final value once it has settled far inside any band: from the
    // time view's horizon, doubled while the primary still moves (see STEADY_SPREAD).
    let mut first = drive.run(t_end, &options, &options)?;
    let mut tail = tail_spread(&first.1.curve(&weights));
    for _ in 0..NONLINEAR_EXTENSIONS {
        if tail.1 <= STEADY_SPREAD * tail.0.abs() || 2.0 * t_end > drive.longest() {
            break;
        }
        t_end *= 2.0;
        first = drive.run(t_end, &options, &options)?;
        tail = tail_spread(&first.1.curve(&weights));
    }
    let (steady, spread) = tail;
    if steady == 0.0 {
        return Ok(FrameFigures::linear(figures));
    }
    let defs = figures.definitions;
    let (rise_low, rise_high) = match defs.response_time {
        ResponseTimeDef::Rise { low, high } => (low, high),
        _ => {
            let d = StepThresholds::default();
            (d.rise_low, d.rise_high)
        }
    };
    let thresholds = StepThresholds {
        settling: defs.settling_band,
        rise_low,
        rise_high,
    };
    // The check run at `options` is the last run of the search above.
    let kept = std::cell::Cell::new(Some(first));
    let run = |o: &Options| match kept.take() {
        Some(first) if o == &options => Ok(first),
        _ => drive.run(t_end, o, &options),
    };
    let mut accuracy = Vec::new();
    let step = simulated_step(run, &weights, steady, thresholds, &options, true)?;
    let check_free = step.check_run.as_deref().unwrap_or_default();
    let a_max = drive.max_acceleration((&step.run, &step.dense), (check_free, &step.check));
    let (tight, check) = (step.dense.curve(&weights), step.check.curve(&weights));
    // An instant read on both runs: the tighter one's value, ± the change.
    let instant = |f: &dyn Fn(&DenseCurve<'_>) -> Option<f64>| -> Option<(f64, f64)> {
        let a = f(&tight)?;
        Some((a, f(&check).map_or(f64::NAN, |b| (a - b).abs())))
    };
    let settle = |band: f64| instant(&|c| c.last_exit(steady, band * steady.abs()));
    let reach = |fraction: f64| instant(&|c| c.first_reach(fraction * steady, steady.signum()));
    let response = match defs.response_time {
        ResponseTimeDef::Settling { band } => settle(band),
        ResponseTimeDef::Reach { fraction } => reach(fraction),
        ResponseTimeDef::Rise { .. } => step
            .info
            .map(|i| i.rise_time)
            .zip(step.accuracy.rise_time.or(Some(f64::NAN))),
    };
    let settling = settle(defs.settling_band);
    let overshoot = step
        .info
        .map(|i| i.overshoot)
        .zip(step.accuracy.overshoot.or(Some(f64::NAN)));
    let mut set = |key: FigureKey, value: &mut FigureValue, figure: Option<(f64, f64)>, why| {
        *value = FigureValue::from_option(figure.map(|f| f.0), why);
        if let Some((_, a)) = figure.filter(|f| f.1.is_finite()) {
            accuracy.push((key, a));
        }
    };
    let primary = figures
        .characteristics
        .iter_mut()
        .find(|c| c.characteristic == figures.primary);
    if let Some(c) = primary {
        let why = "not reached within the simulated horizon";
        set(FigureKey::ResponseTime, &mut c.response_time, response, why);
        set(FigureKey::SettlingTime, &mut c.settling_time, settling, why);
        set(FigureKey::Overshoot, &mut c.overshoot, overshoot, why);
        c.steady_state = FigureValue::Defined { value: steady };
        c.peak = FigureValue::from_option(step.info.map(|i| i.peak), why);
        figures.response_time = c.response_time.clone();
    }
    figures.max_acceleration = FigureValue::from_option(
        a_max.map(|a| a.0),
        "not reached within the simulated horizon",
    );
    if let Some((_, a)) = a_max.filter(|a| a.1.is_finite()) {
        accuracy.push((FigureKey::MaxAcceleration, a));
    }
    if figures.primary == Characteristic::Velocity {
        let check_last = check.value(check.knots().len().saturating_sub(1));
        let final_v = tight.value(tight.knots().len() - 1);
        figures.steady_state_velocity = FigureValue::Defined { value: final_v };
        let change = (final_v - check_last).abs();
        accuracy.push((FigureKey::SteadyStateVelocity, change.max(spread)));
    }
    Ok(FrameFigures {
        figures,
        source: ResponseSource::Nonlinear,
        accuracy,
    })
}
