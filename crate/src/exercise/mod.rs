//! Exercises for course pages (issue 14): a teacher's design task, checked live by the core.
//!
//! An exercise is a versioned JSON document ([`document`]): a starting design (a `servodyn
//! loop` request), which parameters the student may change and within which ranges, which are
//! locked or hidden, which controls, tools and views the instrument shows, a title, a statement,
//! hints that unlock after attempts or time, and [`goals`]: figures the core computes with a
//! bound and a tolerance. The document holds no solution.
//!
//! - [`document`]: the format, its validation against the catalogue (one line naming the field
//!   and the allowed range), and the admission of a student's design (locked values unchanged,
//!   free values inside the exercise's ranges).
//! - [`goals`]: the figures a goal can name, their bounds, values and units.
//! - [`evaluation`]: `evaluate(exercise, design) → checklist`, cheap enough for every
//!   animation frame.
//! - [`attainability`]: the teacher's check, by the assisted optimiser over the free
//!   parameters: attainable, not attainable (with the best values reached), already met.
//! - [`records`]: the measured records bundled with the core, which fit-quality goals name.

pub mod attainability;
pub mod document;
pub mod evaluation;
pub mod goals;
pub mod records;

pub use attainability::{
    attainability, attainability_with_progress, Attainability, LawAttempt, Verdict,
};
pub use document::{
    Access, Controls, Exercise, ExerciseSummary, ExerciseView, FreeParameter, FreeRange, Hint, Tool,
};
pub use evaluation::{evaluate, Checklist, EvaluationRequest, GoalStatus};
pub use goals::{Bound, Goal, GoalFigure};
pub use records::RecordKey;
