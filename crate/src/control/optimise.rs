//! Assisted optimisation of a loop: any design parameters with bounds, an objective, constraints,
//! by the bounded, constrained Nelder–Mead of [`crate::optimize`] (derivative-free, so the same
//! engine serves the nonlinear simulation), with progress and cancellation.
//!
//! ```json
//! {"design": {"plant": {"model": "lpm", "params": {"p": 6}},
//!             "controller": {"law": "pid", "params": {"K_P": 300, "K_I": 100, "K_D": 5}}},
//!  "parameters": [{"key": "controller.K_P", "lower": 10, "upper": 3000},
//!                 {"key": "controller.K_D", "lower": 0, "upper": 50}],
//!  "objective": {"kind": "itae"},
//!  "constraints": [{"kind": "overshoot_max", "value": 5}, {"kind": "phase_margin_min", "value": 45}],
//!  "t_end": 3, "n": 3001, "options": {"xatol": 1e-4, "fatol": 1e-6}}
//! ```
//! - The start is each parameter's `start`, else its present value in the design, else the
//!   middle of its bounds.
//! - The horizon of the time figures and error integrals is `t_end` (s) with `n` samples (default
//!   2001); without `t_end`, the automatic grid of the **starting** design, kept fixed so every
//!   evaluation is scored on the same grid.
//! - Objectives: `ise`, `itae` (see [`LoopMetrics`]), `rise_time`, `settling_time`, or
//!   `{"kind": "target", "figure": "bandwidth", "value": 50}`: minimise `((f − v)/v)²`.
//! - Constraints (`g ≤ 0`): `overshoot_max` (%), `phase_margin_min` (°), `gain_margin_min`
//!   (ratio), `bandwidth_min` (rad/s), `field` (a [`PrecisionField`]: g is the largest violation
//!   over the non-origin poles of `ζ_min − ζ`, `(Re p + σ_min)/max(|p|, 1)`,
//!   `(ω_min − |p|)/max(ω_min, 1)`, `(|p| − ω_max)/ω_max`).
//! - `"nonlinear": {"amplitude": 0.5}` scores every design by the nonlinear LHMPD simulation
//!   with the controller inside the ODE (time figures only; needs `t_end`).
//! - An unstable design, or a figure that does not exist there (no overshoot defined, no
//!   crossover), is an infeasible point: the search goes on elsewhere.

use serde::{Deserialize, Serialize};

use crate::analysis::figures::{figures, FigureDefinitions, Figures};
use crate::analysis::precision::PrecisionField;
use crate::control::design::{present_value, with_design_param};
use crate::control::metrics::{comparison_grid, loop_metrics, LoopMetrics};
use crate::control::nonlinear::{simulate_loop_unchecked, NonlinearSettings};
use crate::control::request::LoopRequest;
use crate::error::{Error, Result};
use crate::lti::time_grid::TimeGrid;
use crate::lti::time_response::TimeResponse;
use crate::optimize::{
    nelder_mead_constrained, Bounds, ConstraintStatus, Control, Evaluation, NelderMeadOptions,
    Progress, Termination,
};

/// One design parameter to vary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct DesignParameter {
    /// Key (see [`crate::control::design`]).
    pub key: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Starting value (inside the bounds).
    pub start: Option<f64>,
}

/// A figure of [`LoopMetrics`] that a target or constraint can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Figure {
    /// Rise time (s).
    RiseTime,
    /// Settling time (s).
    SettlingTime,
    /// Overshoot (%).
    Overshoot,
    /// Decay ratio.
    DecayRatio,
    /// Bandwidth (rad/s).
    Bandwidth,
    /// Phase margin (°).
    PhaseMargin,
    /// Gain margin (ratio).
    GainMargin,
    /// ISE.
    Ise,
    /// ITAE.
    Itae,
}

impl Figure {
    /// The figure's value in `m`; an error when it does not exist for this design.
    pub fn of(self, m: &LoopMetrics) -> Result<f64> {
        let v = match self {
            Figure::RiseTime => m.rise_time,
            Figure::SettlingTime => m.settling_time,
            Figure::Overshoot => m.overshoot,
            Figure::DecayRatio => m.decay_ratio,
            Figure::Bandwidth => m.bandwidth,
            Figure::PhaseMargin => m.phase_margin,
            Figure::GainMargin => m.gain_margin,
            Figure::Ise => Some(m.ise),
            Figure::Itae => Some(m.itae),
        };
        v.filter(|v| v.is_finite()).ok_or_else(|| Error::Invalid {
            what: format!("{self:?} is not defined for this design"),
        })
    }
}

/// What to minimise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Objective {
    /// ∫e² over the horizon.
    Ise,
    /// ∫t·|e| over the horizon.
    Itae,
    /// 10–90 % rise time.
    RiseTime,
    /// 2 % settling time.
    SettlingTime,
    /// `((figure − value)/value)²`.
    Target {
        /// Which figure.
        figure: Figure,
        /// Its target (≠ 0).
        value: f64,
    },
}

impl Objective {
    /// The objective's value for the metrics `m` (an error when its figure does not exist).
    pub fn value(&self, m: &LoopMetrics) -> Result<f64> {
        Ok(match *self {
            Objective::Ise => m.ise,
            Objective::Itae => m.itae,
            Objective::RiseTime => Figure::RiseTime.of(m)?,
            Objective::SettlingTime => Figure::SettlingTime.of(m)?,
            Objective::Target { figure, value } => {
                crate::error::finite("objective.value", value)?;
                ((figure.of(m)? - value) / value).powi(2)
            }
        })
    }
}

/// A constraint `g ≤ 0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Constraint {
    /// Overshoot ≤ value (%).
    OvershootMax {
        /// Limit.
        value: f64,
    },
    /// Phase margin ≥ value (°).
    PhaseMarginMin {
        /// Limit.
        value: f64,
    },
    /// Gain margin ≥ value (ratio).
    GainMarginMin {
        /// Limit.
        value: f64,
    },
    /// Bandwidth ≥ value (rad/s).
    BandwidthMin {
        /// Limit.
        value: f64,
    },
    /// Every non-origin closed-loop pole inside the field.
    Field {
        /// The field.
        field: PrecisionField,
    },
}

impl Constraint {
    /// `g(x)` for the metrics `m` (see the module docs).
    pub fn value(&self, m: &LoopMetrics) -> Result<f64> {
        Ok(match self {
            Constraint::OvershootMax { value } => Figure::Overshoot.of(m)? - value,
            Constraint::PhaseMarginMin { value } => value - Figure::PhaseMargin.of(m)?,
            Constraint::GainMarginMin { value } => value - Figure::GainMargin.of(m)?,
            Constraint::BandwidthMin { value } => value - Figure::Bandwidth.of(m)?,
            Constraint::Field { field } => field_violation(field, &m.poles),
        })
    }
}

/// The largest violation of `f` over the non-origin poles (see the module docs; ≤ 0 inside,
/// −∞ without such poles).
pub(crate) fn field_violation(f: &PrecisionField, poles: &[[f64; 2]]) -> f64 {
    let scale = poles.iter().map(|p| p[0].hypot(p[1])).fold(1.0, f64::max);
    poles
        .iter()
        .filter(|p| p[0].hypot(p[1]) > 1e-8 * scale)
        .map(|p| {
            let r = p[0].hypot(p[1]);
            let mut v = (f.zeta_min + p[0] / r).max((p[0] + f.sigma_min) / r.max(1.0));
            v = v.max((f.omega_min - r) / f.omega_min.max(1.0));
            if f.omega_max.is_finite() {
                v = v.max((r - f.omega_max) / f.omega_max);
            }
            v
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// An optimisation request (see the module docs).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct OptimiseRequest {
    /// The starting design.
    pub design: LoopRequest,
    /// The parameters to vary.
    pub parameters: Vec<DesignParameter>,
    /// What to minimise.
    pub objective: Objective,
    /// Constraints.
    #[serde(default)]
    pub constraints: Vec<Constraint>,
    /// Horizon (s).
    #[serde(default)]
    pub t_end: Option<f64>,
    /// Samples of the horizon.
    #[serde(default)]
    pub n: Option<usize>,
    /// Optimiser settings (scipy's defaults).
    #[serde(default)]
    pub options: NelderMeadOptions,
    /// Score each design by the nonlinear LHMPD simulation with the controller inside the ODE
    /// ([`crate::control::nonlinear`]) instead of the linear loop; needs `t_end`.
    #[serde(default)]
    pub nonlinear: Option<NonlinearSettings>,
}

/// A design's figures and step response.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct DesignFigures {
    /// Parameter values, in the order of the request.
    pub x: Vec<f64>,
    /// Figures.
    pub metrics: LoopMetrics,
    /// The study's dynamic figures (t_r, a_max, ν_r, ν_c, … with default definitions) of z/r,
    /// for a linear design (`None` for a nonlinear run).
    pub study_figures: Option<Figures>,
    /// Unit reference step response on the fixed grid.
    pub response: TimeResponse,
}

/// The result: best point, constraint status, history, figures before and after.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct OptimiseResult {
    /// Parameter keys, in order.
    pub keys: Vec<String>,
    /// Best point.
    pub x: Vec<f64>,
    /// Objective at `x`.
    pub value: f64,
    /// Each constraint's `g` at `x` and whether it holds.
    pub constraints: Vec<ConstraintStatus>,
    /// All constraints hold.
    pub feasible: bool,
    /// Why the search stopped.
    pub termination: Termination,
    /// Iterations and evaluations.
    pub iterations: usize,
    /// Objective evaluations (failed ones included).
    pub evaluations: usize,
    /// Best objective after each iteration (convergence plot).
    pub history: Vec<f64>,
    /// The starting design.
    pub before: DesignFigures,
    /// The optimised design.
    pub after: DesignFigures,
}

impl OptimiseRequest {
    /// The design at `x`.
    pub fn design_at(&self, x: &[f64]) -> Result<LoopRequest> {
        self.parameters
            .iter()
            .zip(x)
            .try_fold(self.design.clone(), |d, (p, v)| {
                with_design_param(&d, &p.key, *v)
            })
    }

    /// The starting point: each parameter's `start`, else its value in the design, else the
    /// middle of its range. A start outside its parameter's range is refused, naming where it
    /// comes from (`parameters[i].start` or the design's key) and the range.
    fn start(&self) -> Result<Vec<f64>> {
        let start = |(i, p): (usize, &DesignParameter)| {
            let (value, field) = match (p.start, present_value(&self.design, &p.key)) {
                (Some(v), _) => (v, format!("parameters[{i}].start")),
                (None, Some(v)) => (
                    v,
                    format!("design {} (the start of parameters[{i}])", p.key),
                ),
                (None, None) => return Ok(0.5 * (p.lower + p.upper)),
            };
            if !(p.lower..=p.upper).contains(&value) {
                return Err(Error::OutOfRange {
                    field,
                    value,
                    min: p.lower,
                    max: p.upper,
                });
            }
            Ok(value)
        };
        self.parameters.iter().enumerate().map(start).collect()
    }

    fn grid(&self) -> Result<TimeGrid> {
        if self.nonlinear.is_some() && self.t_end.is_none() {
            return Err(Error::Invalid {
                what: "t_end is required with nonlinear (no automatic grid for a simulation)"
                    .into(),
            });
        }
        comparison_grid(
            &self.design_at(&self.start()?)?.systems()?,
            self.t_end,
            self.n,
        )
    }

    /// Metrics and step response of the design at `x` on `grid` (what each evaluation scores).
    fn score(&self, x: &[f64], grid: TimeGrid) -> Result<(LoopMetrics, TimeResponse)> {
        let design = self.design_at(x)?;
        match &self.nonlinear {
            Some(settings) => {
                let run = simulate_loop_unchecked(&design, settings, grid)?;
                let y = run.displacement.iter().map(|z| z / settings.amplitude);
                let response = TimeResponse {
                    y: y.collect(),
                    t: run.t,
                };
                Ok((run.metrics, response))
            }
            None => loop_metrics(&design.systems()?, grid, None),
        }
    }

    /// Figures of the design at `x` on `grid`, with the study's figures for a linear design.
    pub fn figures(&self, x: &[f64], grid: TimeGrid) -> Result<DesignFigures> {
        let (metrics, response) = self.score(x, grid)?;
        let study_figures = match self.nonlinear {
            Some(_) => None,
            None => Some(figures(
                &self.design_at(x)?.systems()?.reference,
                &FigureDefinitions::default(),
            )?),
        };
        Ok(DesignFigures {
            x: x.to_vec(),
            metrics,
            study_figures,
            response,
        })
    }

    /// Objective and constraints at `x` on `grid`.
    pub fn evaluate(&self, x: &[f64], grid: TimeGrid) -> Result<Evaluation> {
        let m = self.score(x, grid)?.0;
        if !m.stable {
            return Err(Error::Invalid {
                what: "unstable closed loop".into(),
            });
        }
        let value = self.objective.value(&m)?;
        let constraints = self
            .constraints
            .iter()
            .map(|c| c.value(&m))
            .collect::<Result<_>>()?;
        Ok(Evaluation { value, constraints })
    }

    /// Run with a progress callback that may cancel.
    pub fn run_with_progress(
        &self,
        progress: impl FnMut(&Progress) -> Control,
    ) -> Result<OptimiseResult> {
        if self.parameters.is_empty() {
            return Err(Error::Empty {
                field: "parameters".into(),
            });
        }
        let bounds = Bounds::new(
            self.parameters.iter().map(|p| p.lower).collect(),
            self.parameters.iter().map(|p| p.upper).collect(),
        )?;
        let x0 = self.start()?;
        let grid = self.grid()?;
        let n = self.parameters.len();
        crate::budget::check(
            "optimize",
            &[
                ("(options.starts + 1)", (self.options.starts + 1) as f64),
                (
                    "evaluations per start",
                    self.options.max_evaluations.unwrap_or(200 * n) as f64,
                ),
                ("time samples", grid.n as f64),
            ],
            crate::budget::OPTIMIZE_BUDGET,
        )?;
        let best = nelder_mead_constrained(
            |x| self.evaluate(x, grid),
            &x0,
            &bounds,
            &self.options,
            progress,
        )?;
        Ok(OptimiseResult {
            keys: self.parameters.iter().map(|p| p.key.clone()).collect(),
            before: self.figures(&x0, grid)?,
            after: self.figures(&best.x, grid)?,
            x: best.x,
            value: best.value,
            constraints: best.constraints,
            feasible: best.feasible,
            termination: best.termination,
            iterations: best.iterations,
            evaluations: best.evaluations,
            history: best.history,
        })
    }

    /// Run without following progress (the CLI).
    pub fn run(&self) -> Result<OptimiseResult> {
        self.run_with_progress(crate::optimize::no_progress)
    }
}
