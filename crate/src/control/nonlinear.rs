//! The position loop around the **nonlinear** LHMPD: the controller runs inside the ODE
//! simulation (issue 5, "for time simulation … the controller then runs inside the ODE").
//!
//! State `[x_plant (7, see crate::models::hydraulic::STATE_NAMES), x_c (the law's states)]`;
//! reference a step `r(t) = amplitude` (cm) from t = 0, measurement y = z (unity feedback), and
//!
//! ```text
//! u = C·x_c + D_r·r − D_y·z,   ẋ_c = A·x_c + B_r·r − B_y·z        (the law's realisation)
//! i = clamp(i_bias + u, −MAX_CURRENT, MAX_CURRENT)                  (the solenoid's range)
//! ```
//!
//! from the drive at rest (spools centred, chamber at p_r, z = 0). The figures are those of
//! z/amplitude as a unit step ([`LoopMetrics`]), read on the integrator's dense output with
//! their achieved accuracy ([`crate::analysis::simulated`]); the error integrals are integrated
//! on it too (3-point Gauss–Legendre per step). Frequency figures and poles do not exist for a
//! nonlinear run and are left undefined (a constraint on them makes every point infeasible).

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

use crate::analysis::simulated::{simulated_step, StepAccuracy};
use crate::control::loops::{realise, Realisation};
use crate::control::metrics::{decay_ratio, LoopMetrics};
use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::error::{in_range, Error, Result};
use crate::lti::crossings::PiecewiseResponse;
use crate::lti::step_metrics::StepThresholds;
use crate::lti::time_grid::TimeGrid;
use crate::models::description::DriveModel;
use crate::models::hydraulic::{rest_state, HydraulicParams, Lhmpd, MAX_CURRENT, N_STATES};
use crate::models::input::InputSignal;
use crate::ode::{solve_dense, DenseCurve, OdeSystem, Options};

/// Settings of a nonlinear closed-loop run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct NonlinearSettings {
    /// Reference step (cm), in [1e-6, 100]; default 1.
    pub amplitude: f64,
    /// Current added to the law's output (A), in [−1, 1]; default 0.
    pub bias_current: f64,
}

impl Default for NonlinearSettings {
    fn default() -> Self {
        Self {
            amplitude: 1.0,
            bias_current: 0.0,
        }
    }
}

/// The closed loop as an ODE system.
struct ClosedLoop {
    plant: Lhmpd,
    law: Realisation,
    settings: NonlinearSettings,
}

impl ClosedLoop {
    fn current(&self, x: &[f64]) -> f64 {
        let (xc, z) = (&x[N_STATES..], x[crate::models::hydraulic::state::Z]);
        let cx: f64 = self.law.c.iter().zip(xc).map(|(c, x)| c * x).sum();
        let u = cx + self.law.d_r * self.settings.amplitude - self.law.d_y * z;
        (self.settings.bias_current + u).clamp(-MAX_CURRENT, MAX_CURRENT)
    }
}

impl OdeSystem for ClosedLoop {
    fn dim(&self) -> usize {
        N_STATES + self.law.a.nrows()
    }

    fn rhs(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        let xs = x.as_slice();
        let f = self.plant.derivatives(xs, self.current(xs));
        dx.rows_mut(0, N_STATES).copy_from_slice(&f);
        let xc = x.rows(N_STATES, self.law.a.nrows());
        let z = xs[crate::models::hydraulic::state::Z];
        let dxc = &self.law.a * xc + &self.law.b_r * self.settings.amplitude - &self.law.b_y * z;
        dx.rows_mut(N_STATES, self.law.a.nrows()).copy_from(&dxc);
        Ok(())
    }

    fn time_derivative(&self, _t: f64, _x: &DVector<f64>, d: &mut DVector<f64>) -> Result<()> {
        d.fill(0.0);
        Ok(())
    }

    fn state_name(&self, i: usize) -> String {
        self.plant.state_name(i)
    }

    fn state_bound(&self, i: usize) -> f64 {
        if i < N_STATES {
            self.plant.state_bound(i)
        } else {
            1e12
        }
    }
}

/// A nonlinear closed-loop run on `grid`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NonlinearRun {
    /// Figures of z/amplitude as a unit step (frequency figures undefined).
    pub metrics: LoopMetrics,
    /// The achieved accuracy of the step figures in `metrics`
    /// ([`crate::analysis::simulated`]: ± the change under 32 times tighter tolerances).
    pub accuracy: StepAccuracy,
    /// Time (s).
    pub t: Vec<f64>,
    /// Load displacement z (cm).
    pub displacement: Vec<f64>,
    /// Spool current i (A).
    pub current: Vec<f64>,
}

/// Simulate `design` (an LHMPD plant, unity feedback, no damper, no compensators) in closed
/// loop on `grid`, at the integrator's default tolerances.
pub fn simulate_loop(
    design: &LoopRequest,
    settings: &NonlinearSettings,
    grid: TimeGrid,
) -> Result<NonlinearRun> {
    simulate_loop_with(design, settings, grid, &Options::default())
}

/// [`simulate_loop`] with the integrator's `options` (`n_output` is the grid's).
pub fn simulate_loop_with(
    design: &LoopRequest,
    settings: &NonlinearSettings,
    grid: TimeGrid,
    options: &Options,
) -> Result<NonlinearRun> {
    run_loop(design, settings, grid, options, true)
}

/// [`simulate_loop`] without the accuracy check (one run; every `accuracy` is `null`): for the
/// optimiser, which scores many runs and shows none of their accuracies.
pub fn simulate_loop_unchecked(
    design: &LoopRequest,
    settings: &NonlinearSettings,
    grid: TimeGrid,
) -> Result<NonlinearRun> {
    run_loop(design, settings, grid, &Options::default(), false)
}

fn run_loop(
    design: &LoopRequest,
    settings: &NonlinearSettings,
    grid: TimeGrid,
    options: &Options,
    check: bool,
) -> Result<NonlinearRun> {
    in_range("amplitude", settings.amplitude, 1e-6, 100.0)?;
    in_range(
        "bias_current",
        settings.bias_current,
        -MAX_CURRENT,
        MAX_CURRENT,
    )?;
    let PlantDescription::Model(DriveModel::Lhmpd { params, .. }) = &design.plant else {
        return Err(Error::Invalid {
            what: "nonlinear simulation: the plant must be the LHMPD model".into(),
        });
    };
    if design.sensor.is_some() || design.damper.is_some() {
        return Err(Error::Invalid {
            what: "nonlinear simulation: sensor and damper are linear-model corrections only"
                .into(),
        });
    }
    if design.prefilter.is_some() || design.forward.is_some() || design.feedback.is_some() {
        return Err(Error::Invalid {
            what: "nonlinear simulation: prefilter, forward and feedback compensators are \
                   linear-model corrections only"
                .into(),
        });
    }
    let mut p = HydraulicParams::default();
    for (key, value) in params {
        p.set(key, *value)?;
    }
    let idle = InputSignal::Step {
        base: 0.0,
        amplitude: 0.0,
        t_start: 0.0,
    };
    let system = ClosedLoop {
        plant: Lhmpd::new(p.clone(), idle)?,
        law: realise(&design.law()?),
        settings: *settings,
    };
    let mut x0 = DVector::zeros(system.dim());
    x0.rows_mut(0, N_STATES).copy_from(&rest_state(&p));
    let t_end = grid.dt * (grid.n - 1) as f64;
    let options = Options {
        n_output: grid.n,
        ..options.clone()
    };
    let mut weights = vec![0.0; system.dim()];
    weights[crate::models::hydraulic::state::Z] = 1.0 / settings.amplitude;
    let step = simulated_step(
        |o| solve_dense(&system, 0.0, &x0, t_end, o),
        &weights,
        1.0,
        StepThresholds::default(),
        &options,
        check,
    )?;
    let sol = step.run;
    let z: Vec<f64> = sol
        .x
        .iter()
        .map(|x| x[crate::models::hydraulic::state::Z])
        .collect();
    let current = sol.x.iter().map(|x| system.current(x.as_slice())).collect();
    let info = step.info;
    let (ise, itae) = error_integrals(&step.dense.curve(&weights));
    Ok(NonlinearRun {
        metrics: LoopMetrics {
            poles: Vec::new(),
            stable: true,
            in_field: true,
            steady_state: Some(1.0),
            rise_time: info.map(|i| i.rise_time),
            settling_time: info.and_then(|i| i.settling_time),
            overshoot: info.map(|i| i.overshoot),
            decay_ratio: Some(decay_ratio(&step.turning, 1.0)),
            ise,
            itae,
            bandwidth: None,
            gain_margin: None,
            phase_margin: None,
            gain_crossover: None,
            phase_crossover: None,
        },
        accuracy: step.accuracy,
        t: sol.t,
        displacement: z,
        current,
    })
}

/// `∫ e² dt` and `∫ t·|e| dt` of `e = 1 − y` over the run, by 3-point Gauss–Legendre on each
/// step of the dense output (error O(h⁶) per step where e is smooth, far below the interpolant's).
fn error_integrals(y: &DenseCurve<'_>) -> (f64, f64) {
    const NODES: [(f64, f64); 3] = [
        (-0.774_596_669_241_483_4, 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        (0.774_596_669_241_483_4, 5.0 / 9.0),
    ];
    let t = y.knots();
    let (mut ise, mut itae) = (0.0, 0.0);
    for k in 0..t.len().saturating_sub(1) {
        let half = 0.5 * (t[k + 1] - t[k]);
        for (x, w) in NODES {
            let h = half * (1.0 + x);
            let e = 1.0 - y.eval(k, h)[0];
            ise += w * half * e * e;
            itae += w * half * (t[k] + h) * e.abs();
        }
    }
    (ise, itae)
}
