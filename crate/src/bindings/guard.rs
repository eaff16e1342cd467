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
//!
//! Bulk arguments (sample arrays, file chunks) are read by [`floats`] and [`bytes`] instead of
//! wasm-bindgen's slice conversion, whose allocation of a huge length (`{length: 2³² − 1}`, a
//! `Float64Array` of 2²⁸) aborts the instance: the length is checked against the budget first,
//! and the copy's memory is reserved fallibly.

#[cfg(feature = "lab")]
use js_sys::{Array, Float64Array, Uint8Array};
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

/// Largest chunk of a file pushed into an import at once (bytes, 16 MiB): a browser's file
/// stream hands over 64 KiB at a time.
#[cfg(feature = "lab")]
pub const MAX_CHUNK_BYTES: usize = 1 << 24;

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

/// A `Vec` of `n` zeros of `T`, or the one-line refusal when the memory cannot be had.
#[cfg(feature = "lab")]
fn zeroed<T: Clone + Default>(n: usize, what: &str) -> Result<Vec<T>, JsError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        JsError::new(&format!(
            "invalid {what}: {n} values do not fit in the WebAssembly memory"
        ))
    })?;
    v.resize(n, T::default());
    Ok(v)
}

/// The samples of argument `what`: a `Float64Array` (copied in one block) or an array of
/// finite numbers, after [`check`] (at most [`MAX_TYPED_VALUES`] / [`MAX_VALUES`] values).
#[cfg(feature = "lab")]
pub(super) fn floats(value: &JsValue, what: &str) -> Result<Vec<f64>, JsError> {
    check(value, what)?;
    if let Some(array) = value.dyn_ref::<Float64Array>() {
        let mut v = zeroed(array.length() as usize, what)?;
        array.copy_to(&mut v);
        return Ok(v);
    }
    if !is_array(value).unwrap_or(false) {
        return Err(JsError::new(&format!(
            "invalid {what}: expected a Float64Array or an array of numbers"
        )));
    }
    let array: &Array = value.unchecked_ref();
    let mut v = zeroed(array.length() as usize, what)?;
    for (i, x) in v.iter_mut().enumerate() {
        // Elements were read once by `check`; a getter may answer differently the second time.
        *x = Reflect::get_u32(array, i as u32)
            .ok()
            .and_then(|x| x.as_f64())
            .ok_or_else(|| {
                JsError::new(&format!("invalid {what}: {what}[{i}]: expected a number"))
            })?;
    }
    Ok(v)
}

/// The bytes of argument `what`: a `Uint8Array` of at most [`MAX_CHUNK_BYTES`], after [`check`].
#[cfg(feature = "lab")]
pub(super) fn bytes(value: &JsValue, what: &str) -> Result<Vec<u8>, JsError> {
    check(value, what)?;
    let Some(array) = value.dyn_ref::<Uint8Array>() else {
        return Err(JsError::new(&format!(
            "invalid {what}: expected a Uint8Array (the file's bytes)"
        )));
    };
    let n = array.length() as usize;
    if n > MAX_CHUNK_BYTES {
        return Err(JsError::new(&format!(
            "invalid {what}: {n} bytes is more than {MAX_CHUNK_BYTES} at once; push the file in \
             smaller chunks"
        )));
    }
    let mut v = zeroed(n, what)?;
    array.copy_to(&mut v);
    Ok(v)
}
