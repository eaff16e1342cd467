//! WebAssembly bindings: the core's analyses exported to JavaScript (compiled for `wasm32` only).
//!
//! This layer only converts types; every number comes from the core.
//! - Functions have camelCase JS names (`stepInfo`, `bode`, …).
//! - Every function takes a description in the CLI's JSON format as a plain object (TypeScript
//!   `Description`): `{ tf: { num, den, delay } }` or `{ ss: { a, b, c, d, delay } }`, plus
//!   optional `t_end`, `n`, `dt` (time grid) and `w` or `w_min`, `w_max`, `n_w` (frequencies),
//!   read by [`crate::description::Description`].
//! - Bulk samples come back as `Float64Array`s inside small objects; small records (step metrics,
//!   margins, poles) through serde, with `null` where a value does not exist. Record fields keep
//!   the core's snake_case names, identical to the CLI's JSON output.
//! - Every failure is a JS `Error` whose message is the core's (naming the field and the allowed
//!   range); invalid input never panics. No panic hook is installed, so a panic — which would be
//!   a bug — is not disguised as an ordinary error.
//!
//! TypeScript: every request and record is a Rust type whose declaration is generated from its
//! serde derives by tsify, on the wasm32 target only, and written by wasm-bindgen into
//! `www/pkg/servodyn.d.ts`:
//!
//! ```ignore
//! #[derive(Serialize, Deserialize)]
//! #[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
//! pub struct Controller { … }
//! ```
//!
//! gives `export interface Controller { … }` with the `///` docs as TSDoc; a binding names the
//! type in `unchecked_param_type` / `unchecked_return_type`. Serde attributes are followed:
//! `default` or `skip_serializing_if` make a field optional, `Option` is `T | null`, maps are
//! `Record`. Records whose series cross as `Float64Array`s have a wire form in [`arrays`].
//! No TypeScript is written by hand.

// What the page's first screen calls is compiled into both modules: the frame and a block
// chain's transfer function (`blockTransferFunction`; `transferFunction`, which reads any
// system description, ≈ 6.5 kB gzip more, is in the full module). The catalogue is in the full
// module only (≈ 7 kB gzip of the first): the build calls it in Node and the pages import its
// JSON (scripts/write-catalogue.mjs), so they have it before any module is in. Everything else
// needs the feature `lab` (on by default), which the page's first module is built without; the
// full module, fetched when the page is idle or a job first needs it, has everything (scripts/build-wasm.sh; README, "Weight and load time"):
// - the background families (sweeps, influence tables, root loci; ≈ 46 kB gzip of the first
//   module), which the panel's worker runs on the full module (www/src/instrument/jobs.ts);
// - measured data and identification, the optimiser, exercises;
// - the tuning rule and the loss-flow correction (≈ 12 kB gzip), which the page's controls call
//   on the full module when the user asks;
// - the per-analysis calls the instrument's frame replaced and the benchmark pages use (step,
//   impulse, Bode, Nyquist, step metrics, margins, poles, zeros, figures, motion, the drive
//   simulation, the loop's systems), and the calls that mirror whole CLI commands.
#[cfg(feature = "lab")]
mod analysis;
mod arrays;
mod control;
#[cfg(feature = "lab")]
mod data;
#[cfg(feature = "lab")]
mod exercise;
#[cfg(feature = "lab")]
mod fit;
mod frame;
#[cfg(feature = "lab")]
mod frequency;
mod guard;
#[cfg(feature = "lab")]
mod models;
#[cfg(feature = "lab")]
mod progress;
#[cfg(feature = "lab")]
mod records;
mod system;
#[cfg(feature = "lab")]
mod time;

pub use frame::frame;
#[cfg(feature = "lab")]
pub use models::catalogue;
pub use system::block_transfer_function;
#[cfg(feature = "lab")]
pub use system::transfer_function;

#[cfg(feature = "lab")]
pub use analysis::{figures, influence, locus, motion, sweep};
#[cfg(feature = "lab")]
pub use control::{
    compare_designs, control_laws, control_loop, loop_systems, loss_flow, optimize_design,
    tune_controller,
};
#[cfg(feature = "lab")]
pub use data::{
    compare, csv_import_abort, csv_import_finish, csv_import_keep, csv_import_push,
    csv_import_start, guess_mapping, kept_compare_design, measured_figures, measurement,
    simulated_figures,
};
#[cfg(feature = "lab")]
pub use exercise::{
    exercise_attainability, exercise_close, exercise_evaluate, exercise_open, exercise_summary,
    exercise_unlocked_hints,
};
#[cfg(feature = "lab")]
pub use fit::{fit, kept_fit_design, lpm_parameters};
#[cfg(feature = "lab")]
pub use frequency::{bode, nyquist};
#[cfg(feature = "lab")]
pub use models::simulate;
#[cfg(feature = "lab")]
pub use records::{analyze, margins, poles, step_info, zeros};
#[cfg(feature = "lab")]
pub use time::{impulse, step};

use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsError, JsValue};

/// The core's error as a JS `Error` carrying its message.
fn js_error(err: crate::Error) -> JsError {
    JsError::new(&crate::error::one_line(&err.to_string()))
}

#[wasm_bindgen(inline_js = "export function requestJson(value, plain) {
  return plain ? JSON.stringify(value) : JSON.stringify(value, (_, x) =>
    ArrayBuffer.isView(x) ? Array.from(x)
    : (typeof x === 'number' && !Number.isFinite(x)) || typeof x === 'bigint' ? String(x)
    : x);
}")]
extern "C" {
    /// A request as JSON text: typed arrays as lists, a number JSON cannot write (NaN, ±∞ in a
    /// typed array, a BigInt) as a string, so that the core's message names it and its field.
    /// `plain` (no typed array, no BigInt: [`guard::check`]) writes it without the replacer,
    /// which would be called for every value (twice the time for the frame's request).
    #[wasm_bindgen(catch, js_name = requestJson)]
    fn request_json(value: &JsValue, plain: bool) -> Result<JsValue, JsValue>;
}

/// Read a JS object into a core request type, after [`guard::check`]; a shape error names
/// `what` and the field's path (`plant.params.A`).
///
/// The object crosses as JSON text (`JSON.stringify`), is parsed into a `serde_json::Value` and
/// read from that by [`crate::parse::tracked`], the one deserializer the core's keyed choices
/// ([`crate::parse::by_key`]) use too: every request type's deserialisation is compiled once,
/// not once more for JS values (serde-wasm-bindgen) and again for the path tracking
/// (serde_path_to_error) — ≈ 35 kB gzip of the first module (README, "Weight and load time").
fn from_js<T: DeserializeOwned>(value: JsValue, what: &str) -> Result<T, JsError> {
    let plain = guard::check(&value, what)?;
    let text = request_json(&value, plain)
        .map_err(|_| JsError::new(&format!("invalid {what}: could not be read as JSON")))?
        .as_string()
        .unwrap_or_else(|| "null".into());
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| JsError::new(&format!("invalid {what}: {e}")))?;
    crate::parse::from_value(what, value).map_err(js_error)
}

/// `f` given the JS string of the property name `name`, made once per name and kept: a
/// `JsValue::from_str` decodes the text in JavaScript on every call (≈ 1 µs in Chromium, where
/// setting the property costs a tenth of that), and a frame's reply sets and reads ≈ 45 named
/// properties (serde-wasm-bindgen keeps its field names the same way).
fn with_key<R>(name: &'static str, f: impl FnOnce(&JsValue) -> R) -> R {
    thread_local! {
        static KEYS: std::cell::RefCell<Vec<(&'static str, JsValue)>> =
            const { std::cell::RefCell::new(Vec::new()) };
    }
    KEYS.with(|keys| {
        let mut keys = keys.borrow_mut();
        let at = match keys.iter().position(|(k, _)| std::ptr::eq(*k, name)) {
            Some(at) => at,
            None => {
                keys.push((name, JsValue::from_str(name)));
                keys.len() - 1
            }
        };
        f(&keys[at].1)
    })
}

/// Serialise as plain JS objects and arrays, `None` as `null` (JSON-compatible mode).
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("could not convert the result: {e}")))
}
