//! Exercises from the browser (type conversion only, see [`crate::exercise`]): the document is
//! parsed and validated once into an `Exercise` object, whose `evaluate` the student view calls
//! every animation frame with the panel's design (a `servodyn loop` request).

use js_sys::Function;
use wasm_bindgen::prelude::*;

use super::progress::JsProgress;
use super::records::to_js;
use super::{from_js, js_error};
use crate::control::request::LoopRequest;
use crate::exercise::{attainability_with_progress, evaluate, Exercise};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** A goal's bound: `{max}`, `{min}` or `{between: [a, b]}` (the figure's unit). */
export type ExerciseBound = { max: number } | { min: number } | { between: [number, number] };

/** One line of an exercise's checklist. */
export interface ExerciseGoalStatus {
  label: string; symbol: string; unit: string; value: number | null; undefined: string | null;
  bound: ExerciseBound | null; tolerance: number; met: boolean;
}

/** The checklist of a design: every goal, and whether all are met. */
export interface ExerciseChecklist { id: string; fingerprint: string; goals: ExerciseGoalStatus[]; solved: boolean }

/** A free parameter of an exercise with its range (internal units) and catalogue metadata. */
export interface ExerciseFreeRange { key: string; lower: number; upper: number; start: number; spec: ParamSpec }

/** How a control is offered to the student. */
export type ExerciseAccess = 'free' | 'locked' | 'hidden';

/** What the instrument shows of an exercise (no design, no solution). */
export interface ExerciseSummary {
  id: string; title: string; statement: string; parameters: ExerciseFreeRange[]; hidden: string[];
  controls: { law: ExerciseAccess; laws: string[]; placement: ExerciseAccess; structure: ExerciseAccess; damper: ExerciseAccess };
  tools: ('optimise' | 'loss_flow' | 'identify')[];
  views: ('time' | 'bode' | 'nyquist' | 'roots' | 'figures' | 'sweep')[];
  goals: object[]; hints: number; t_end: number; n: number; fingerprint: string;
}

/** A hint and when it unlocks. */
export interface ExerciseHint { text: string; after_attempts: number | null; after_seconds: number | null }

/** The teacher's attainability check. */
export interface ExerciseAttainability {
  verdict: 'attainable' | 'not_attainable' | 'already_met';
  start: ExerciseChecklist;
  best: { law: string | null; keys: string[]; x: number[]; checklist: ExerciseChecklist; violation: number; evaluations: number } | null;
  attempts: { law: string | null; keys: string[]; x: number[]; checklist: ExerciseChecklist; violation: number; evaluations: number }[];
}
"#;

/// A validated exercise.
#[wasm_bindgen(js_name = Exercise)]
pub struct JsExercise(Exercise);

#[wasm_bindgen(js_class = Exercise)]
impl JsExercise {
    /// Parse and validate the document's JSON text; the error is one line naming the field and
    /// the allowed range (a tampered document is refused here).
    #[wasm_bindgen(constructor)]
    pub fn new(text: &str) -> Result<JsExercise, JsError> {
        Exercise::from_json(text).map(JsExercise).map_err(js_error)
    }

    /// Title, statement, free parameters with their ranges, controls, tools, views, goals.
    #[wasm_bindgen(unchecked_return_type = "ExerciseSummary")]
    pub fn summary(&self) -> Result<JsValue, JsError> {
        to_js(&self.0.summary())
    }

    /// The checklist of `design`; an error (one line) when the design leaves the exercise.
    #[wasm_bindgen(unchecked_return_type = "ExerciseChecklist")]
    pub fn evaluate(
        &self,
        #[wasm_bindgen(unchecked_param_type = "LoopRequest")] design: JsValue,
    ) -> Result<JsValue, JsError> {
        let design: LoopRequest = from_js(design, "design")?;
        to_js(&evaluate(&self.0, &design).map_err(js_error)?)
    }

    /// The hints unlocked after `attempts` checks and `seconds` on the exercise.
    #[wasm_bindgen(js_name = unlockedHints, unchecked_return_type = "ExerciseHint[]")]
    pub fn unlocked_hints(&self, attempts: u32, seconds: f64) -> Result<JsValue, JsError> {
        to_js(&self.0.unlocked_hints(attempts, seconds))
    }

    /// The teacher's attainability check (it finds a solution: never for the student's view);
    /// `onProgress` as for `optimizeDesign`.
    #[wasm_bindgen(unchecked_return_type = "ExerciseAttainability")]
    pub fn attainability(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
        on_progress: Option<Function>,
    ) -> Result<JsValue, JsError> {
        let mut progress = JsProgress::new(on_progress);
        let result = attainability_with_progress(&self.0, |p| progress.report(p));
        progress.finish()?;
        to_js(&result.map_err(js_error)?)
    }
}
