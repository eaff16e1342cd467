//! The fit: checks, residuals, the least-squares run and its report.

use serde::{Deserialize, Serialize};

use crate::analysis::parametric::with_param;
use crate::data::compare::MIN_COMPARED_SAMPLES;
use crate::data::{check_finite, error_figures, ErrorFigures, Measurement};
use crate::description::Description;
use crate::error::{finite, Error, Result};
use crate::identify::predict::{check_displacement_output, predict, Excitation};
use crate::identify::request::{Characteristic, FitInput, FitParameter, Target, WeightedTarget};
use crate::optimize::{
    least_squares, Bounds, Control, LeastSquaresOptions, Progress, StandardErrors, Termination,
};

/// What to fit: the model, its free parameters, the input and the characteristics (the JSON of
/// `servodyn fit` without `data`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct FitProblem {
    /// The model with the values of every parameter that is not fitted.
    pub system: Description,
    /// The fitted parameters (at least one, distinct keys).
    pub parameters: Vec<FitParameter>,
    /// What drove the measurement.
    pub input: FitInput,
    /// The characteristics to match (at least one, distinct).
    pub fit: Vec<Target>,
    /// Least-squares settings (scipy's defaults).
    #[serde(default)]
    pub options: LeastSquaresOptions,
}

/// One fitted parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FittedParameter {
    /// Parameter key.
    pub key: String,
    /// Start value.
    pub start: f64,
    /// Fitted value.
    pub value: f64,
    /// Standard error (parameter unit) when defined (see [`FitReport::standard_errors`]).
    pub standard_error: Option<f64>,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Whether the value ended on a bound (its standard error then describes the unconstrained
    /// curvature only, and the data may ask for a value outside the box).
    pub at_bound: bool,
}

/// One characteristic before and after the fit, on the fitted samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct CharacteristicFit {
    /// Which characteristic.
    pub characteristic: Characteristic,
    /// Its residual weight.
    pub weight: f64,
    /// Error figures with the start values.
    pub before: ErrorFigures,
    /// Error figures with the fitted values.
    pub after: ErrorFigures,
    /// Fitted sample times (s).
    pub t: Vec<f64>,
    /// Measured values (times the target's scale: model units).
    pub measured: Vec<f64>,
    /// Simulated with the start values.
    pub initial: Vec<f64>,
    /// Simulated with the fitted values.
    pub fitted: Vec<f64>,
}

/// The outcome of a fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FitReport {
    /// Fitted parameters, in the order requested.
    pub parameters: Vec<FittedParameter>,
    /// Standard errors from the Jacobian at the optimum, or why they are undefined.
    pub standard_errors: StandardErrors,
    /// Per characteristic: figures before/after and the curves (overlay, residual plot).
    pub characteristics: Vec<CharacteristicFit>,
    /// Cost ½‖r‖² at the start and after each accepted step (convergence plot).
    pub history: Vec<f64>,
    /// Why the fit stopped.
    pub termination: Termination,
    /// Whether a convergence test was met.
    pub converged: bool,
    /// Accepted steps.
    pub iterations: usize,
    /// Residual evaluations (trial points, the start included; scipy's `nfev`).
    pub evaluations: usize,
    /// ½‖r‖² at the start.
    pub initial_cost: f64,
    /// ½‖r‖² at the optimum.
    pub cost: f64,
    /// Measured samples fitted per characteristic.
    pub samples: usize,
    /// Things the user should know (from the import and the fit).
    pub notes: Vec<String>,
}

/// A fit's checked inputs.
struct Prepared {
    targets: Vec<WeightedTarget>,
    which: Vec<Characteristic>,
    t: Vec<f64>,
    /// Measured values of each target (scaled), at `t`.
    measured: Vec<Vec<f64>>,
    excitation: Excitation,
    bounds: Bounds,
}

/// Fit `problem` to `measurement`. `progress` is called after every accepted step and may
/// cancel (the best point so far is then reported, [`Termination::Cancelled`]).
///
/// Errors name the field: `parameters[i].start` outside its bounds, a bound outside the model's
/// range (the model's own message, e.g. `lpm.m`), repeated keys, a characteristic the
/// measurement lacks, no measured samples where the model runs (t ≥ 0 for a signal), fewer
/// samples than parameters.
pub fn identify<P>(
    problem: &FitProblem,
    measurement: &Measurement,
    progress: P,
) -> Result<FitReport>
where
    P: FnMut(&Progress) -> Control,
{
    check_displacement_output(&problem.system)?;
    let spec = FitSpec {
        parameters: &problem.parameters,
        input: &problem.input,
        fit: &problem.fit,
        options: &problem.options,
    };
    identify_model(&problem.system, &spec, measurement, progress)
}

/// A model a fit varies (a description, or a design of the instrument,
/// [`crate::frame::measured`]).
pub(crate) trait FitModel {
    /// The model with every parameter of `keys` set to its value in `x`, checked (`Ok` means a
    /// valid model).
    type Set;
    /// Set the parameters (their ranges are checked when the model is built or simulated).
    fn with_values(&self, keys: &[FitParameter], x: &[f64]) -> Result<Self::Set>;
    /// Whether `key` = `value` alone is a valid value of the model.
    fn check(&self, key: &str, value: f64) -> Result<()>;
    /// The characteristics `which` of the set model under `input` at the times `t`.
    fn simulate(
        set: &Self::Set,
        input: &Excitation,
        t: &[f64],
        which: &[Characteristic],
    ) -> Result<Vec<Vec<f64>>>;
}

impl FitModel for Description {
    type Set = Description;
    fn with_values(&self, keys: &[FitParameter], x: &[f64]) -> Result<Description> {
        system_with(self, keys, x)
    }
    fn check(&self, key: &str, value: f64) -> Result<()> {
        with_param(self, key, value)?.evaluate().map(|_| ())
    }
    fn simulate(
        set: &Description,
        input: &Excitation,
        t: &[f64],
        which: &[Characteristic],
    ) -> Result<Vec<Vec<f64>>> {
        predict(set, input, t, which)
    }
}

/// The parts of a fit besides the model.
pub(crate) struct FitSpec<'a> {
    /// The fitted parameters.
    pub parameters: &'a [FitParameter],
    /// What drove the measurement.
    pub input: &'a FitInput,
    /// The characteristics to match.
    pub fit: &'a [Target],
    /// Least-squares settings.
    pub options: &'a LeastSquaresOptions,
}

/// Fit the parameters of `spec` of `model` to `measurement` (the mechanism of [`identify`]).
pub(crate) fn identify_model<M, P>(
    model: &M,
    spec: &FitSpec<'_>,
    measurement: &Measurement,
    progress: P,
) -> Result<FitReport>
where
    M: FitModel,
    P: FnMut(&Progress) -> Control,
{
    let prep = prepare(model, spec, measurement)?;
    let x0: Vec<f64> = spec.parameters.iter().map(|p| p.start).collect();
    let simulate = |x: &[f64]| -> Result<Vec<Vec<f64>>> {
        M::simulate(
            &model.with_values(spec.parameters, x)?,
            &prep.excitation,
            &prep.t,
            &prep.which,
        )
    };
    let residuals = |x: &[f64]| -> Result<Vec<f64>> {
        let sim = simulate(x)?;
        Ok(prep
            .targets
            .iter()
            .zip(&sim)
            .zip(&prep.measured)
            .flat_map(|((target, s), m)| s.iter().zip(m).map(move |(s, m)| target.weight * (s - m)))
            .collect())
    };
    let fit = least_squares(residuals, &x0, &prep.bounds, spec.options, progress)?;
    let (initial, fitted) = (simulate(&x0)?, simulate(&fit.x)?);
    let mut characteristics = Vec::new();
    for (k, target) in prep.targets.iter().enumerate() {
        let measured = &prep.measured[k];
        characteristics.push(CharacteristicFit {
            characteristic: target.characteristic,
            weight: target.weight,
            before: error_figures(measured, &initial[k])?,
            after: error_figures(measured, &fitted[k])?,
            t: prep.t.clone(),
            measured: measured.clone(),
            initial: initial[k].clone(),
            fitted: fitted[k].clone(),
        });
    }
    let errors = match &fit.standard_errors {
        StandardErrors::Defined { values } => values.iter().map(|v| Some(*v)).collect(),
        StandardErrors::Undefined { .. } => vec![None; x0.len()],
    };
    let parameters = spec
        .parameters
        .iter()
        .zip(&fit.x)
        .zip(errors)
        .map(|((p, &value), standard_error)| FittedParameter {
            key: p.key.clone(),
            start: p.start,
            value,
            standard_error,
            lower: p.lower,
            upper: p.upper,
            at_bound: value <= p.lower || value >= p.upper,
        })
        .collect();
    let mut notes = measurement.notes.clone();
    if prep.t.len() < measurement.t.len() {
        notes.push(format!(
            "{} samples before t = 0 are not fitted (the model is at rest until t = 0)",
            measurement.t.len() - prep.t.len()
        ));
    }
    let mut history = vec![fit.initial_cost];
    history.extend(&fit.history);
    Ok(FitReport {
        parameters,
        standard_errors: fit.standard_errors,
        characteristics,
        history,
        converged: fit.termination.converged(),
        termination: fit.termination,
        iterations: fit.iterations,
        evaluations: fit.evaluations,
        initial_cost: fit.initial_cost,
        cost: fit.cost,
        samples: prep.t.len(),
        notes,
    })
}

impl FitProblem {
    /// The system with the fitted parameters set to `values` (in the order of
    /// [`FitProblem::parameters`]): applying a fit is `system_with(&values of the report)`.
    pub fn system_with(&self, values: &[f64]) -> Result<Description> {
        system_with(&self.system, &self.parameters, values)
    }
}

/// `system` with each parameter of `keys` set to its value in `values`.
fn system_with(system: &Description, keys: &[FitParameter], values: &[f64]) -> Result<Description> {
    check_count(keys, values)?;
    let mut d = system.clone();
    for (p, &v) in keys.iter().zip(values) {
        d = with_param(&d, &p.key, v)?;
    }
    Ok(d)
}

/// One value per fitted parameter.
pub(crate) fn check_count(keys: &[FitParameter], values: &[f64]) -> Result<()> {
    if values.len() == keys.len() {
        return Ok(());
    }
    Err(Error::Dimension {
        field: "values".into(),
        expected: format!("{} (one per fitted parameter)", keys.len()),
        got: values.len().to_string(),
    })
}

fn prepare<M: FitModel>(
    model: &M,
    spec: &FitSpec<'_>,
    measurement: &Measurement,
) -> Result<Prepared> {
    check_parameters(model, spec.parameters)?;
    if spec.fit.is_empty() {
        return Err(Error::Empty {
            field: "fit".into(),
        });
    }
    let targets: Vec<WeightedTarget> = spec.fit.iter().map(Target::weighted).collect();
    for (i, t) in targets.iter().enumerate() {
        crate::error::in_range(
            &format!("fit[{i}].weight"),
            t.weight,
            f64::MIN_POSITIVE,
            f64::MAX,
        )?;
        if finite(&format!("fit[{i}].scale"), t.scale)? == 0.0 {
            return Err(Error::Invalid {
                what: format!("fit[{i}].scale must not be 0"),
            });
        }
        if targets[..i]
            .iter()
            .any(|o| o.characteristic == t.characteristic)
        {
            return Err(Error::Invalid {
                what: format!("fit[{i}]: {} is listed twice", t.characteristic.name()),
            });
        }
    }
    let first = match spec.input {
        FitInput::Signal(_) => measurement.t.partition_point(|&t| t < 0.0),
        FitInput::Measured(_) => 0,
    };
    let t = measurement.t[first..].to_vec();
    let needed = (spec.parameters.len() + 1).max(MIN_COMPARED_SAMPLES);
    if t.len() < needed {
        return Err(Error::Invalid {
            what: format!(
                "{} measured samples at t ≥ 0 (where the model runs from rest); the fit of {} parameters needs at least {needed}; shift the record with data.offset",
                t.len(),
                spec.parameters.len()
            ),
        });
    }
    let mut measured = Vec::new();
    for (i, target) in targets.iter().enumerate() {
        let column = match target.characteristic {
            Characteristic::Displacement => &measurement.displacement,
            Characteristic::Velocity => &measurement.velocity,
            Characteristic::Acceleration => &measurement.acceleration,
        };
        let name = target.characteristic.name();
        let column = column.as_ref().ok_or_else(|| Error::Invalid {
            what: format!(
                "fit[{i}]: the measurement has no {name} column (set data.mapping.{name})"
            ),
        })?;
        let values: Vec<f64> = column.values[first..]
            .iter()
            .map(|v| v * target.scale)
            .collect();
        check_finite(&format!("measured {name}"), &values)?;
        measured.push(values);
    }
    let excitation = match spec.input {
        FitInput::Signal(signal) => Excitation::Signal(signal.clone()),
        FitInput::Measured(m) => {
            let column = measurement.input.as_ref().ok_or_else(|| Error::Invalid {
                what:
                    "input.measured: the measurement has no input column (set data.mapping.input)"
                        .into(),
            })?;
            let scale = finite("input.measured.scale", m.scale)?;
            let u: Vec<f64> = column.values.iter().map(|v| v * scale).collect();
            check_finite("measured input", &u)?;
            Excitation::sampled(&t, &u)?
        }
    };
    let bounds = Bounds::new(
        spec.parameters.iter().map(|p| p.lower).collect(),
        spec.parameters.iter().map(|p| p.upper).collect(),
    )?;
    Ok(Prepared {
        which: targets.iter().map(|t| t.characteristic).collect(),
        targets,
        t,
        measured,
        excitation,
        bounds,
    })
}

/// Distinct keys; finite `lower ≤ start ≤ upper`; the start and both bounds valid values of the
/// model (each set alone in the description and evaluated).
fn check_parameters<M: FitModel>(model: &M, parameters: &[FitParameter]) -> Result<()> {
    if parameters.is_empty() {
        return Err(Error::Empty {
            field: "parameters".into(),
        });
    }
    for (i, p) in parameters.iter().enumerate() {
        if parameters[..i].iter().any(|o| o.key == p.key) {
            return Err(Error::Invalid {
                what: format!("parameters[{i}]: '{}' is listed twice", p.key),
            });
        }
        let field = |f: &str| format!("parameters[{i}].{f} ('{}')", p.key);
        let (lower, upper) = (
            finite(&field("lower"), p.lower)?,
            finite(&field("upper"), p.upper)?,
        );
        if lower > upper {
            return Err(Error::OutOfRange {
                field: field("lower"),
                value: lower,
                min: f64::NEG_INFINITY,
                max: upper,
            });
        }
        let start = finite(&field("start"), p.start)?;
        if !(lower..=upper).contains(&start) {
            return Err(Error::OutOfRange {
                field: field("start"),
                value: start,
                min: lower,
                max: upper,
            });
        }
        for (name, v) in [("start", start), ("lower", lower), ("upper", upper)] {
            model.check(&p.key, v).map_err(|e| Error::Invalid {
                what: format!("{}: {e}", field(name)),
            })?;
        }
    }
    Ok(())
}
