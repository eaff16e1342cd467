//! The teacher's check: can the goals be met by moving the free parameters within their ranges?
//!
//! For each law the student may choose, the assisted optimiser's engine (the bounded
//! Nelder–Mead of [`crate::optimize`], the one behind `servodyn optimize`) minimises the total
//! violation `Σ max(0, v_i)²` of the goals over the free parameters, each mapped to [0, 1] on its
//! exercise range so that gains of 10³ and time constants of 10⁻³ move alike. It starts from the
//! exercise's design and, should that basin fail, from Halton points of the box; it stops as
//! soon as every goal is met. `v_i` is each goal's violation relative to its bound's size; a
//! design where a goal's figure does not exist is an infeasible point.
//!
//! The verdict: **already met** (the starting design meets every goal: the exercise asks
//! nothing), **attainable** (with the design found), or **not attainable** (with the best values
//! reached, so the teacher sees how far off the goals are). A search can miss a narrow feasible
//! region: "not attainable" means "not found by the search", which the report says.
//!
//! The result holds a solution: it is for the teacher's authoring view and the CLI, never for
//! the student's page.

use serde::Serialize;

use super::document::Exercise;
use super::evaluation::{checklist, readings, Checklist};
use crate::control::design::{design_param_spec, effective_value, with_design_param};
use crate::control::laws::LawKind;
use crate::control::request::LoopRequest;
use crate::error::Result;
use crate::optimize::{nelder_mead, Bounds, Control, NelderMeadOptions, Progress};

/// Extra starts from Halton points of the box after the exercise's own design.
const EXTRA_STARTS: usize = 2;

/// Objective evaluations per parameter and start.
const EVALUATIONS_PER_PARAMETER: usize = 100;

/// The outcome of the check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Some design within the free ranges meets every goal.
    Attainable,
    /// The search found no such design (see `best` for how close it came).
    NotAttainable,
    /// The starting design already meets every goal.
    AlreadyMet,
}

/// The search with one law.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LawAttempt {
    /// The law (`None`: no controller).
    pub law: Option<LawKind>,
    /// The free parameters searched, in order.
    pub keys: Vec<String>,
    /// The best values found (internal units).
    pub x: Vec<f64>,
    /// The goals at `x`.
    pub checklist: Checklist,
    /// `Σ max(0, v_i)²` at `x` (0 when every goal is met).
    pub violation: f64,
    /// Objective evaluations spent.
    pub evaluations: usize,
}

/// The check's report.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Attainability {
    /// The verdict.
    pub verdict: Verdict,
    /// The goals at the starting design.
    pub start: Checklist,
    /// The best attempt (the first that meets every goal, else the least violation).
    pub best: Option<LawAttempt>,
    /// Every law's attempt (empty when already met).
    pub attempts: Vec<LawAttempt>,
}

/// Total violation of a design's goals; an error when a figure does not exist there.
fn total_violation(exercise: &Exercise, design: &LoopRequest) -> Result<f64> {
    readings(exercise, design)
        .into_iter()
        .try_fold(0.0, |sum, r| Ok(sum + r?.violation.max(0.0).powi(2)))
}

/// Check the exercise (see the module docs).
pub fn attainability(exercise: &Exercise) -> Result<Attainability> {
    attainability_with_progress(exercise, crate::optimize::no_progress)
}

/// [`attainability`] with a progress callback (once per optimiser iteration) that may cancel.
pub fn attainability_with_progress(
    exercise: &Exercise,
    mut progress: impl FnMut(&Progress) -> Control,
) -> Result<Attainability> {
    let start = checklist(exercise, &readings(exercise, exercise.design()));
    if start.solved {
        return Ok(Attainability {
            verdict: Verdict::AlreadyMet,
            start,
            best: None,
            attempts: Vec::new(),
        });
    }
    let mut attempts = Vec::new();
    for law in exercise.laws() {
        let attempt = search(exercise, law, &mut progress)?;
        let solved = attempt.checklist.solved;
        attempts.push(attempt);
        if solved {
            break;
        }
    }
    let best = attempts
        .iter()
        .find(|a| a.checklist.solved)
        .or_else(|| {
            attempts
                .iter()
                .min_by(|a, b| a.violation.total_cmp(&b.violation))
        })
        .cloned();
    Ok(Attainability {
        verdict: if best.as_ref().is_some_and(|b| b.checklist.solved) {
            Verdict::Attainable
        } else {
            Verdict::NotAttainable
        },
        start,
        best,
        attempts,
    })
}

/// The search over the free parameters of the exercise's design with `law`.
fn search(
    exercise: &Exercise,
    law: Option<LawKind>,
    progress: &mut impl FnMut(&Progress) -> Control,
) -> Result<LawAttempt> {
    let base = exercise.design_with_law(law);
    let free: Vec<_> = exercise
        .free()
        .iter()
        .filter(|f| design_param_spec(&base, &f.key).is_ok())
        .collect();
    let keys: Vec<String> = free.iter().map(|f| f.key.clone()).collect();
    let design_at = |u: &[f64]| -> Result<LoopRequest> {
        free.iter().zip(u).try_fold(base.clone(), |d, (f, u)| {
            with_design_param(&d, &f.key, f.lower + u * (f.upper - f.lower))
        })
    };
    let mut evaluations = 1;
    let u = if free.is_empty() {
        Vec::new()
    } else {
        let u0: Vec<f64> = free
            .iter()
            .map(|f| {
                let v = effective_value(&base, &f.key).unwrap_or(f.start);
                ((v - f.lower) / (f.upper - f.lower)).clamp(0.0, 1.0)
            })
            .collect();
        let n = free.len();
        let options = NelderMeadOptions {
            xatol: 1e-6,
            fatol: 1e-12,
            max_evaluations: Some(EVALUATIONS_PER_PARAMETER * n * (EXTRA_STARTS + 1)),
            starts: EXTRA_STARTS,
            ..NelderMeadOptions::default()
        };
        let best = nelder_mead(
            |u| total_violation(exercise, &design_at(u)?),
            &u0,
            &Bounds::new(vec![0.0; n], vec![1.0; n])?,
            &options,
            |p| {
                if p.best_value <= 0.0 {
                    Control::Cancel
                } else {
                    progress(p)
                }
            },
        )?;
        evaluations = best.evaluations;
        best.x
    };
    let design = design_at(&u)?;
    let list = checklist(exercise, &readings(exercise, &design));
    Ok(LawAttempt {
        law,
        x: free
            .iter()
            .zip(&u)
            .map(|(f, u)| f.lower + u * (f.upper - f.lower))
            .collect(),
        keys,
        violation: total_violation(exercise, &design).unwrap_or(f64::INFINITY),
        checklist: list,
        evaluations,
    })
}
