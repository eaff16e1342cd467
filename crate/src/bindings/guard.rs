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
use js_sys::{Array, Float64Array, Reflect, Uint8Array};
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

#[wasm_bindgen(
    inline_js = r#"export function walkValue(value, maxDepth, maxValues, maxTyped) {
  // The walk of `check`, in JavaScript: one call from WebAssembly instead of one per property,
  // and every exception caught here. Answers true (nothing to convert), false (a typed array
  // or a BigInt: JSON needs the replacer) or the refusal [path, code, number].
  let count = 0, typed = 0, plain = true;
  const stack = [[value, 0, '']];
  while (stack.length > 0) {
    const [v, depth, path] = stack.pop();
    if (typeof v === 'number' && !Number.isFinite(v)) return [path, 0, v];
    if (typeof v === 'bigint') plain = false;
    // JSON would leave these out without a word (the core then taking a default).
    if (typeof v === 'function') return [path, 7, 0];
    if (typeof v === 'symbol') return [path, 10, 0];
    if (typeof v !== 'object' || v === null) continue;
    if (depth >= maxDepth) return [path, 1, 0];
    const read = (key) => { try { return [Reflect.get(v, key)]; } catch { return null; } };
    const number = (x) => (typeof x === 'number' ? x : 0);
    if (ArrayBuffer.isView(v)) {
      plain = false;
      const buffer = read('buffer');
      if (buffer === null) return [path, 9, 0];
      let detached;
      try { detached = Reflect.get(buffer[0], 'detached'); } catch { detached = undefined; }
      if (detached === true) return [path, 3, 0];
      const length = read('length');
      if (length === null) return [path, 9, 0];
      const bytes = read('byteLength');
      if (bytes === null) return [path, 9, 0];
      if (number(length[0]) > 0 && number(bytes[0]) === 0) return [path, 4, 0];
      typed += Math.max(0, Math.trunc(number(length[0])) || 0);
      if (typed > maxTyped) return [path, 5, 0];
      continue;
    }
    let array;
    try { array = Array.isArray(v); } catch { return [path, 6, 0]; }
    if (array) {
      const length = read('length');
      if (length === null) return [path, 9, 0];
      const n = Math.max(0, Math.trunc(number(length[0])) || 0);
      count += n;
      if (count > maxValues) return [path, 2, 0];
      for (let i = 0; i < n; i++) {
        const item = `${path}[${i}]`;
        const x = read(i);
        if (x === null) return [item, 9, 0];
        stack.push([x[0], depth + 1, item]);
      }
    } else {
      let keys;
      try { keys = Reflect.ownKeys(v); } catch { return [path, 8, 0]; }
      count += keys.length;
      if (count > maxValues) return [path, 2, 0];
      for (const key of keys) {
        if (typeof key !== 'string') continue;
        const item = path === '' ? key : `${path}.${key}`;
        const x = read(key);
        if (x === null) return [item, 9, 0];
        stack.push([x[0], depth + 1, item]);
      }
    }
  }
  return plain;
}"#
)]
extern "C" {
    /// The walk of [`check`] (see there), done in JavaScript.
    #[wasm_bindgen(js_name = walkValue)]
    fn walk_value(value: &JsValue, max_depth: f64, max_values: f64, max_typed: f64) -> JsValue;
}

#[cfg(feature = "lab")]
#[wasm_bindgen]
extern "C" {
    /// `Array.isArray`, which throws on a revoked Proxy: caught.
    #[wasm_bindgen(js_namespace = Array, js_name = isArray, catch)]
    fn is_array(value: &JsValue) -> Result<bool, JsValue>;
}

/// Walk `value` (the argument called `what`) and refuse what the conversion could not survive.
/// `Ok(true)` when it holds no typed array and no BigInt, so that `JSON.stringify` writes it
/// as the core reads it without a replacer.
///
/// The walk runs in JavaScript in one call (a request of the instrument's frame has 25
/// values; walked from WebAssembly, each was 3–4 crossings and a path string formatted in
/// Rust): depth first, children in reverse order, the same refusals in the same order.
pub(super) fn check(value: &JsValue, what: &str) -> Result<bool, JsError> {
    let answer = walk_value(
        value,
        MAX_DEPTH as f64,
        MAX_VALUES as f64,
        MAX_TYPED_VALUES as f64,
    );
    if let Some(plain) = answer.as_bool() {
        return Ok(plain);
    }
    let refusal: &js_sys::Array = answer.unchecked_ref();
    let path = refusal.get(0).as_string().unwrap_or_default();
    let reason = match refusal.get(1).as_f64().unwrap_or(-1.0) as i32 {
        0 => format!(
            "expected a finite number, got {}",
            crate::error::short(refusal.get(2).as_f64().unwrap_or(f64::NAN))
        ),
        1 => format!("nested deeper than {MAX_DEPTH} levels"),
        2 => format!("more than {MAX_VALUES} values in all"),
        3 => "the typed array's buffer is detached (transferred)".into(),
        4 => "the typed array lies outside its buffer".into(),
        5 => format!("more than {MAX_TYPED_VALUES} typed-array values in all"),
        6 => "a revoked Proxy".into(),
        7 => "a function where a value belongs".into(),
        10 => "a symbol where a value belongs".into(),
        8 => "listing this object's keys threw an exception".into(),
        _ => "reading this property threw an exception".into(),
    };
    let at = if path.is_empty() {
        String::new()
    } else {
        format!("{path}: ")
    };
    Err(JsError::new(&format!("invalid {what}: {at}{reason}")))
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
