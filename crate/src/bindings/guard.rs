//! The guard at the browser's doors: every JS argument that serde will convert is walked first,
//! without recursion and with every property read through `Reflect` (whose JS exceptions come
//! back as values), so that nothing JS can throw during the conversion unwinds through
//! WebAssembly frames (which leaks the shadow stack and, after a few calls, kills the instance).
//!
//! Refused, with one line naming the argument and the place:
//! - nesting deeper than [`MAX_DEPTH`] (serde-wasm-bindgen has no recursion limit: a block tree
//!   nested 1000 deep overflows the JS stack inside the conversion);
//! - more than [`MAX_VALUES`] plain values in all (array elements, object entries), or more
//!   than [`MAX_TYPED_VALUES`] typed-array elements in all, before anything is allocated for them;
//! - a typed array whose buffer is detached (transferred to a worker) or that no longer fits
//!   its buffer;
//! - a property whose getter or Proxy trap throws, a revoked Proxy;
//! - NaN or ±∞ anywhere outside typed arrays (their contents are checked by the core).

use js_sys::{ArrayBuffer, Reflect};
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsError, JsValue};

/// Deepest nesting of objects and arrays a request may have (a block tree of 30 series levels
/// is far beyond any drawn diagram; serde_json's own limit for the CLI is 128).
pub const MAX_DEPTH: usize = 64;

/// Most values one argument may hold in all: room for the largest frequency list (10⁶, see
/// [`crate::lti::frequency_response::MAX_FREQUENCIES`]) with its companions.
pub const MAX_VALUES: usize = 2_000_000;

/// Most typed-array elements one argument may hold in all (400 MB of `f64`): room for an imported
/// record of 10⁶ rows with a dozen columns. Typed arrays are copied in one step, not walked.
pub const MAX_TYPED_VALUES: usize = 50_000_000;

#[wasm_bindgen]
extern "C" {
    /// `Array.isArray`, which throws on a revoked Proxy: caught.
    #[wasm_bindgen(js_namespace = Array, js_name = isArray, catch)]
    fn is_array(value: &JsValue) -> Result<bool, JsValue>;
}

/// Walk `value` (the argument called `what`) and refuse what the conversion could not survive.
pub(super) fn check(value: &JsValue, what: &str) -> Result<(), JsError> {
    let refuse = |path: &str, reason: &str| {
        let at = if path.is_empty() {
            String::new()
        } else {
            format!("{path}: ")
        };
        JsError::new(&format!("invalid {what}: {at}{reason}"))
    };
    let get = |v: &JsValue, key: &JsValue, path: &str| {
        Reflect::get(v, key).map_err(|_| refuse(path, "reading this property threw an exception"))
    };
    let mut count = 0usize;
    let mut typed = 0usize;
    let mut stack: Vec<(JsValue, usize, String)> = vec![(value.clone(), 0, String::new())];
    while let Some((v, depth, path)) = stack.pop() {
        if let Some(x) = v.as_f64() {
            if !x.is_finite() {
                let reason = format!("expected a finite number, got {}", crate::error::short(x));
                return Err(refuse(&path, &reason));
            }
        }
        if !v.is_object() {
            continue;
        }
        if depth >= MAX_DEPTH {
            return Err(refuse(
                &path,
                &format!("nested deeper than {MAX_DEPTH} levels"),
            ));
        }
        let mut add = |n: usize, path: &str| {
            count = count.saturating_add(n);
            if count > MAX_VALUES {
                Err(refuse(
                    path,
                    &format!("more than {MAX_VALUES} values in all"),
                ))
            } else {
                Ok(())
            }
        };
        if ArrayBuffer::is_view(&v) {
            let buffer = get(&v, &"buffer".into(), &path)?;
            if Reflect::get(&buffer, &"detached".into())
                .ok()
                .and_then(|d| d.as_bool())
                == Some(true)
            {
                return Err(refuse(
                    &path,
                    "the typed array's buffer is detached (transferred)",
                ));
            }
            let length = get(&v, &"length".into(), &path)?.as_f64().unwrap_or(0.0);
            let bytes = get(&v, &"byteLength".into(), &path)?
                .as_f64()
                .unwrap_or(0.0);
            if length > 0.0 && bytes == 0.0 {
                return Err(refuse(&path, "the typed array lies outside its buffer"));
            }
            typed = typed.saturating_add(length as usize);
            if typed > MAX_TYPED_VALUES {
                return Err(refuse(
                    &path,
                    &format!("more than {MAX_TYPED_VALUES} typed-array values in all"),
                ));
            }
            continue;
        }
        let array = is_array(&v).map_err(|_| refuse(&path, "a revoked Proxy"))?;
        if array {
            let length = get(&v, &"length".into(), &path)?.as_f64().unwrap_or(0.0);
            add(length as usize, &path)?;
            for i in 0..length as u32 {
                let item = format!("{path}[{i}]");
                let x = get(&v, &JsValue::from(i), &item)?;
                stack.push((x, depth + 1, item));
            }
        } else if v.is_function() {
            return Err(refuse(&path, "a function where a value belongs"));
        } else {
            let keys = Reflect::own_keys(v.unchecked_ref())
                .map_err(|_| refuse(&path, "listing this object's keys threw an exception"))?;
            add(keys.length() as usize, &path)?;
            for key in keys.iter() {
                let Some(name) = key.as_string() else {
                    continue;
                };
                let item = if path.is_empty() {
                    name
                } else {
                    format!("{path}.{name}")
                };
                let x = get(&v, &key, &item)?;
                stack.push((x, depth + 1, item));
            }
        }
    }
    Ok(())
}
