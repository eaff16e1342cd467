//! The step figures of a frame whose time response is the nonlinear hydraulic simulation (the
//! LHMPD with its valve and Coulomb friction, open loop, from rest): read on the integrator's
//! dense output and stated with their achieved accuracy, by the code the nonlinear loop uses
//! ([`crate::analysis::simulated::simulated_step`]: crossings refined on the interpolant, the
//! run repeated at [`crate::analysis::simulated::ACCURACY_CHECK`] times tighter tolerances,
//! each figure ± its change).
//!
//! As the linear figures, they are those of a step of the command's amplitude from rest at
//! t = 0, whatever the command's shape. The figures read on the simulation are those of the
//! primary characteristic (the linearisation's choice: the velocity for the integrating drive)
//! — response time, settling time, overshoot (and, in the record, its steady state and peak)
//! — and the final velocity; the steady state is
//! the simulation's final value on the frame's nonlinear horizon for that step
//! ([`super::time`]). A drive that does not move under the step (the valve's dead band, the
//! friction) keeps the linearisation's figures, stated as such (`source: linear`). The
//! acceleration peak, the other characteristics, the frequency figures and the pole figures
//! are those of the linearisation at the operating current (no accuracy).

use crate::analysis::figure_key::FigureKey;
use crate::analysis::figures::{Characteristic, Figures, ResponseTimeDef};
use crate::analysis::influence::FigureValue;
use crate::analysis::simulated::simulated_step;
use crate::control::plant::PlantDescription;
use crate::error::Result;
use crate::lti::crossings::PiecewiseResponse;
use crate::lti::step_metrics::StepThresholds;
use crate::models::description::{hydraulic_params, DriveModel};
use crate::models::hydraulic::{rest_state, state, Lhmpd};
use crate::models::input::InputSignal;
use crate::ode::{solve_dense, DenseCurve, DenseOutput, Options};

use super::time::{nonlinear_run, NONLINEAR_STEPS};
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

/// The figures of the request, from `figures` (the linearisation's): for a simulated LHMPD
/// with its step figures replaced by the simulation's, the source and the achieved accuracy of
/// each replaced figure (internal units); otherwise `figures` unchanged, from the linear system.
pub(super) fn simulated_figures(
    request: &FrameRequest,
    mut figures: Figures,
) -> Result<FrameFigures> {
    let PlantDescription::Model(DriveModel::Lhmpd { params, .. }) = &request.design.plant else {
        return Ok(FrameFigures::linear(figures));
    };
    if !request.nonlinear {
        return Ok(FrameFigures::linear(figures));
    }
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
    let (t_end, (_, z, v, _, _)) = nonlinear_run(&step_request)?;
    let (weight, last) = match figures.primary {
        Characteristic::Displacement => (state::Z, z.last()),
        _ => (state::Z_DOT, v.last()),
    };
    let steady = last.copied().unwrap_or(0.0);
    if steady == 0.0 {
        return Ok(FrameFigures::linear(figures));
    }
    let model = Lhmpd::new(hydraulic_params(params)?, step_request.command.clone())?;
    let x0 = rest_state(model.params());
    let options = Options {
        n_output: NONLINEAR_STEPS as usize + 1,
        breakpoints: step_request.command.breakpoints(),
        ..Options::default()
    };
    let mut weights = vec![0.0; x0.len()];
    weights[weight] = 1.0;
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
    let run = |o: &Options| -> Result<((), DenseOutput)> {
        let (_, dense) = solve_dense(&model, 0.0, &x0, t_end, o)?;
        Ok(((), dense))
    };
    let mut accuracy = Vec::new();
    let step = simulated_step(run, &weights, steady, thresholds, &options, true)?;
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
    if figures.primary == Characteristic::Velocity {
        let check_last = check.value(check.knots().len().saturating_sub(1));
        let final_v = tight.value(tight.knots().len() - 1);
        figures.steady_state_velocity = FigureValue::Defined { value: final_v };
        accuracy.push((FigureKey::SteadyStateVelocity, (final_v - check_last).abs()));
    }
    Ok(FrameFigures {
        figures,
        source: ResponseSource::Nonlinear,
        accuracy,
    })
}
