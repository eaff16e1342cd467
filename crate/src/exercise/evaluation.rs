//! `evaluate(exercise, design) → checklist`: each goal met or not, with the current value beside
//! the bound, for the student's live checklist (one call per animation frame).
//!
//! The design is first admitted ([`Exercise::admit`]): a design that changes a locked value or
//! leaves an exercise's range is refused with one line naming the field, never scored. Only what
//! the goals need is computed (the loop's figures on the exercise's fixed grid, the study
//! figures, the poles, a fit), each once.

use serde::{Deserialize, Serialize};

use super::document::Exercise;
use super::goals::{Bound, Goal, Reading, Scoring};
use crate::control::request::LoopRequest;
use crate::error::Result;

/// One line of the checklist.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct GoalStatus {
    /// What the goal is about (the teacher's label or the figure's name).
    pub label: String,
    /// The figure's symbol.
    pub symbol: String,
    /// Unit of `value`, `bound` and `tolerance` (internal daN–cm–s units).
    pub unit: String,
    /// The current value; `None` when the figure does not exist for the design.
    pub value: Option<f64>,
    /// Why the figure does not exist (unstable loop, no overshoot, …).
    pub undefined: Option<String>,
    /// The bound (none for stability and field goals).
    pub bound: Option<Bound>,
    /// Widening of the bound.
    pub tolerance: f64,
    /// Whether the goal is met.
    pub met: bool,
}

/// The checklist of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Checklist {
    /// The exercise's identifier.
    pub id: String,
    /// The exercise's digest (see [`super::document::ExerciseSummary::fingerprint`]).
    pub fingerprint: String,
    /// One entry per goal, in the document's order.
    pub goals: Vec<GoalStatus>,
    /// Every goal met.
    pub solved: bool,
}

/// Score an admitted `design`: each goal's reading, or why its figure does not exist.
pub(crate) fn readings(exercise: &Exercise, design: &LoopRequest) -> Vec<Result<Reading>> {
    let scoring = Scoring::new(design, exercise.grid(), exercise.definitions());
    exercise.goals().iter().map(|g| g.read(&scoring)).collect()
}

/// The checklist of readings of `exercise`'s goals.
pub(crate) fn checklist(exercise: &Exercise, readings: &[Result<Reading>]) -> Checklist {
    let goals: Vec<GoalStatus> = exercise
        .goals()
        .iter()
        .zip(readings)
        .map(|(goal, reading)| status(goal, reading))
        .collect();
    Checklist {
        id: exercise.id().to_string(),
        fingerprint: exercise.fingerprint().to_string(),
        solved: goals.iter().all(|g| g.met),
        goals,
    }
}

fn status(goal: &Goal, reading: &Result<Reading>) -> GoalStatus {
    let (symbol, unit) = goal.symbol_and_unit();
    GoalStatus {
        label: goal.label(),
        symbol,
        unit: unit.to_string(),
        value: reading.as_ref().ok().map(|r| r.value),
        undefined: reading.as_ref().err().map(ToString::to_string),
        bound: goal.bound,
        tolerance: goal.tolerance,
        met: reading.as_ref().is_ok_and(|r| r.met),
    }
}

/// Admit `design` to `exercise` and score it (see the module docs).
pub fn evaluate(exercise: &Exercise, design: &LoopRequest) -> Result<Checklist> {
    exercise.admit(design)?;
    Ok(checklist(exercise, &readings(exercise, design)))
}

/// `servodyn exercise evaluate`: an exercise and a design (default: the exercise's own).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluationRequest {
    /// The exercise document.
    pub exercise: Exercise,
    /// The student's design (a `servodyn loop` request).
    pub design: Option<LoopRequest>,
}

impl EvaluationRequest {
    /// The checklist of the design.
    pub fn run(&self) -> Result<Checklist> {
        evaluate(
            &self.exercise,
            self.design.as_ref().unwrap_or(self.exercise.design()),
        )
    }
}
