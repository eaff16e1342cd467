//! Exercises from the browser (type conversion only, see [`crate::exercise`]): the document is
//! parsed and validated once into an `Exercise` object, whose `evaluate` the student view calls
//! every animation frame with the panel's design (a `servodyn loop` request).

use js_sys::Function;
use wasm_bindgen::prelude::*;

use super::progress::JsProgress;
use super::to_js;
use super::{from_js, js_error};
use crate::control::request::LoopRequest;
use crate::exercise::{attainability_with_progress, evaluate, Exercise};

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
    #[wasm_bindgen(unchecked_return_type = "Checklist")]
    pub fn evaluate(
        &self,
        #[wasm_bindgen(unchecked_param_type = "LoopRequest")] design: JsValue,
    ) -> Result<JsValue, JsError> {
        let design: LoopRequest = from_js(design, "design")?;
        to_js(&evaluate(&self.0, &design).map_err(js_error)?)
    }

    /// The hints unlocked after `attempts` checks and `seconds` on the exercise.
    #[wasm_bindgen(js_name = unlockedHints, unchecked_return_type = "Hint[]")]
    pub fn unlocked_hints(&self, attempts: u32, seconds: f64) -> Result<JsValue, JsError> {
        to_js(&self.0.unlocked_hints(attempts, seconds))
    }

    /// The teacher's attainability check (it finds a solution: never for the student's view);
    /// `onProgress` as for `optimizeDesign`.
    #[wasm_bindgen(unchecked_return_type = "Attainability")]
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
