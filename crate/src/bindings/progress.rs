//! A JS progress callback for the core's iterative routines (fits, optimisations): called with
//! `{iteration, evaluations, best_x, best_value, size}` after every iteration; returning `true`
//! cancels (the routine then returns its best point so far); a throw stops it with that error.
//! The analysis routines (sweeps, influence tables, loci) call it with `(done, total)` after each
//! swept value instead ([`JsProgress::count`]); a throw there is reported when they finish.

use js_sys::{Function, Reflect};
use wasm_bindgen::{JsError, JsValue};

use super::arrays::FitProgress;
use super::to_js;
use crate::optimize::{Control, Progress};

/// Adapts an optional JS callback to the core's `FnMut(&Progress) -> Control` (and to the
/// analysis routines' [`crate::analysis::Counter`]), remembering a throw so that [`JsProgress::finish`] can report it.
pub(super) struct JsProgress {
    callback: Option<Function>,
    thrown: Option<JsValue>,
}

impl JsProgress {
    pub(super) fn new(callback: Option<Function>) -> Self {
        Self {
            callback,
            thrown: None,
        }
    }

    /// Forward one progress record; cancel when the callback answers truthy or throws.
    pub(super) fn report(&mut self, progress: &Progress) -> Control {
        let Some(callback) = &self.callback else {
            return Control::Continue;
        };
        let record = match to_js(&FitProgress::from(progress)) {
            Ok(record) => record,
            Err(e) => {
                self.thrown = Some(e.into());
                return Control::Cancel;
            }
        };
        match callback.call1(&JsValue::NULL, &record) {
            Ok(answer) if answer.is_truthy() => Control::Cancel,
            Ok(_) => Control::Continue,
            Err(e) => {
                self.thrown = Some(e);
                Control::Cancel
            }
        }
    }

    /// Forward `(done, total)` of an analysis routine; after a throw the callback is not called
    /// again and [`JsProgress::finish`] reports the throw.
    pub(super) fn count(&mut self, done: usize, total: usize) {
        let (Some(callback), None) = (&self.callback, &self.thrown) else {
            return;
        };
        let args = (JsValue::from(done as f64), JsValue::from(total as f64));
        if let Err(e) = callback.call2(&JsValue::NULL, &args.0, &args.1) {
            self.thrown = Some(e);
        }
    }

    /// `Err` with the callback's exception if it threw.
    pub(super) fn finish(self) -> Result<(), JsError> {
        match self.thrown {
            None => Ok(()),
            Some(e) => Err(JsError::new(&format!(
                "the progress callback threw: {}",
                e.as_string()
                    .or_else(|| Reflect::get(&e, &JsValue::from_str("message"))
                        .ok()
                        .and_then(|m| m.as_string()))
                    .unwrap_or_else(|| "an exception".into())
            ))),
        }
    }
}
