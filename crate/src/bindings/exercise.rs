//! Exercises from the browser (type conversion only, see [`crate::exercise`]): the document is
//! parsed and validated once by [`exercise_open`] into an exercise held here by handle, whose
//! [`exercise_evaluate`] the student view calls every animation frame with the panel's design (a
//! `servodyn loop` request); [`exercise_close`] drops it.
//!
//! An exercise is a handle, not a class, like an import ([`super::data`]): a class's method
//! called on a freed object throws from inside WebAssembly (wasm-bindgen's null check), which
//! leaks the shadow stack until the instance dies; a stale handle is an ordinary one-line error.

use js_sys::Function;
use wasm_bindgen::prelude::*;

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use super::progress::JsProgress;
use super::to_js;
use super::{from_js, js_error};
use crate::control::request::LoopRequest;
use crate::exercise::{attainability_with_progress, evaluate, Exercise};

thread_local! {
    /// The open exercises by handle (the wasm instance is single-threaded), and the next handle.
    /// Each is an `Rc` so that a call holds its exercise without holding the map: a progress
    /// callback may open or close exercises while the attainability search runs.
    static EXERCISES: RefCell<(u32, HashMap<u32, Rc<Exercise>>)> =
        RefCell::new((1, HashMap::new()));
}

/// The open exercise `handle`, or the one-line refusal of a stale one.
fn exercise(handle: u32) -> Result<Rc<Exercise>, JsError> {
    EXERCISES
        .with_borrow(|(_, open)| open.get(&handle).cloned())
        .ok_or_else(|| {
            JsError::new(&format!(
                "exercise {handle}: no such exercise (it was closed or never opened); open it \
                 with exerciseOpen"
            ))
        })
}

/// Parse and validate the document's JSON text (a string) and return the exercise's handle
/// (≥ 1); the error is one line naming the field and the allowed range (a tampered document is
/// refused here). The exercise stays open until [`exercise_close`].
#[wasm_bindgen(js_name = exerciseOpen)]
pub fn exercise_open(
    #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
) -> Result<u32, JsError> {
    let text = text
        .as_string()
        .ok_or_else(|| JsError::new("exercise: expected the document's JSON text (a string)"))?;
    let parsed = Rc::new(Exercise::from_json(&text).map_err(js_error)?);
    Ok(EXERCISES.with_borrow_mut(|(next, open)| {
        let handle = *next;
        *next = next.wrapping_add(1).max(1);
        open.insert(handle, parsed);
        handle
    }))
}

/// Exercise `handle`'s title, statement, free parameters with their ranges, controls, tools,
/// views, goals.
#[wasm_bindgen(js_name = exerciseSummary, unchecked_return_type = "ExerciseSummary")]
pub fn exercise_summary(handle: u32) -> Result<JsValue, JsError> {
    to_js(&exercise(handle)?.summary())
}

/// The checklist of `design` on exercise `handle`; an error (one line) when the design leaves
/// the exercise.
#[wasm_bindgen(js_name = exerciseEvaluate, unchecked_return_type = "Checklist")]
pub fn exercise_evaluate(
    handle: u32,
    #[wasm_bindgen(unchecked_param_type = "LoopRequest")] design: JsValue,
) -> Result<JsValue, JsError> {
    let exercise = exercise(handle)?;
    let design: LoopRequest = from_js(design, "design")?;
    to_js(&evaluate(&exercise, &design).map_err(js_error)?)
}

/// The hints of exercise `handle` unlocked after `attempts` checks and `seconds` on it.
#[wasm_bindgen(js_name = exerciseUnlockedHints, unchecked_return_type = "Hint[]")]
pub fn exercise_unlocked_hints(
    handle: u32,
    attempts: u32,
    seconds: f64,
) -> Result<JsValue, JsError> {
    to_js(&exercise(handle)?.unlocked_hints(attempts, seconds))
}

/// The teacher's attainability check of exercise `handle` (it finds a solution: never for the
/// student's view); `onProgress` as for `optimizeDesign`.
#[wasm_bindgen(js_name = exerciseAttainability, unchecked_return_type = "Attainability")]
pub fn exercise_attainability(
    handle: u32,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: FitProgress) => boolean")]
    on_progress: Option<Function>,
) -> Result<JsValue, JsError> {
    let exercise = exercise(handle)?;
    let mut progress = JsProgress::new(on_progress);
    let result = attainability_with_progress(&exercise, |p| progress.report(p));
    progress.finish()?;
    to_js(&result.map_err(js_error)?)
}

/// Close exercise `handle` (its memory is freed); a stale handle is ignored.
#[wasm_bindgen(js_name = exerciseClose)]
pub fn exercise_close(handle: u32) {
    EXERCISES.with_borrow_mut(|(_, open)| open.remove(&handle));
}
