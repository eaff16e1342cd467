//! Issue 15 at the browser's doors (`wasm-pack test --headless --chrome crate --test
//! web_robust`): hostile arguments — nested 1000 deep, throwing getters and Proxies, detached
//! typed arrays, NaN inside arrays, frequencies near f64::MAX, a variant index for a model —
//! each end in a JS `Error` with a one-line message, and the instance keeps working: every bad
//! call is followed by a good one whose answer is checked, and the shadow stack is where it was
//! after hundreds of refusals. Bulk arguments (import chunks, sample arrays) are refused beyond
//! their budget before anything is allocated; a spent import handle is an ordinary error.
//! `web_robust/fuzz.rs` runs seeded mutants through every export for 15 s.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Function, JSON};
use servodyn::bindings;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The seeded fuzz of every export.
#[path = "web_robust/fuzz.rs"]
mod fuzz;

fn js(json: &str) -> JsValue {
    JSON::parse(json).expect("test JSON is valid")
}

/// The value a JS expression builds (for getters, Proxies and transferred buffers).
fn eval(expression: &str) -> JsValue {
    Function::new_no_args(&format!("return ({expression});"))
        .call0(&JsValue::NULL)
        .expect("the test expression runs")
}

/// The call failed with a JS `Error` whose one-line message contains `words`.
fn refused(result: Result<JsValue, wasm_bindgen::JsError>, words: &[&str]) {
    let err = JsValue::from(result.expect_err("the call must fail"));
    let err = err.dyn_into::<js_sys::Error>().expect("a JS Error");
    let message = String::from(err.message());
    assert!(!message.contains('\n'), "one line: {message}");
    for w in words {
        assert!(message.contains(w), "«{message}» should mention «{w}»");
    }
}

/// The instance still works: the pole of 1/(2s + 1) is −0.5.
fn still_works() {
    let poles = bindings::poles(js(r#"{"tf": {"num": [1], "den": [2, 1]}}"#)).expect("poles");
    let pole = Array::from(&Array::from(&poles).get(0));
    assert_eq!(pole.get(0).as_f64(), Some(-0.5));
    assert_eq!(pole.get(1).as_f64(), Some(0.0));
}

#[wasm_bindgen_test]
fn a_block_tree_nested_1000_deep_is_refused_before_conversion() {
    let mut tree = String::from(r#"{"block": {"kind": "p"}}"#);
    for _ in 0..1000 {
        tree = format!(r#"{{"series": [{tree}]}}"#);
    }
    // JSON.parse has no depth limit of its own worth noting; the guard has.
    let deep = js(&format!(r#"{{"blocks": {tree}}}"#));
    for _ in 0..20 {
        refused(
            bindings::poles(deep.clone()),
            &["nested deeper than 64 levels"],
        );
        still_works();
    }
}

#[wasm_bindgen_test]
fn throwing_getters_and_proxies_are_refused() {
    let getter = eval(r#"{ get tf() { throw new Error("boom"); } }"#);
    refused(bindings::poles(getter), &["tf", "threw"]);
    still_works();
    let proxy = eval(r#"new Proxy({}, { ownKeys() { throw new Error("trap"); } })"#);
    refused(bindings::bode(proxy), &["threw"]);
    still_works();
    let revoked = eval(
        r#"(() => { const r = Proxy.revocable([], {}); r.revoke(); return { tf: { num: r.proxy, den: [1, 1] } }; })()"#,
    );
    refused(bindings::poles(revoked), &["tf.num"]);
    still_works();
}

#[wasm_bindgen_test]
fn functions_and_symbols_where_values_belong_are_refused() {
    // JSON.stringify would drop them, and the core would take the field's default.
    let function = eval(r#"{ tf: { num: [1], den: [1, 1] }, w: [1, 2], extra: () => 1 }"#);
    refused(
        bindings::bode(function),
        &["extra: a function where a value belongs"],
    );
    still_works();
    let symbol = eval(r#"{ tf: { num: [1, Symbol("x")], den: [1, 1] } }"#);
    refused(
        bindings::poles(symbol),
        &["tf.num[1]: a symbol where a value belongs"],
    );
    still_works();
}

#[wasm_bindgen_test]
fn a_detached_frequency_array_is_refused() {
    let detached = eval(
        r#"(() => { const w = new Float64Array([1, 2]); structuredClone(w.buffer, { transfer: [w.buffer] }); return { tf: { num: [1], den: [1, 1] }, w }; })()"#,
    );
    refused(bindings::bode(detached), &["w", "detached"]);
    still_works();
}

#[wasm_bindgen_test]
fn nan_inside_arrays_and_model_indices_are_js_errors() {
    let nan = eval(r#"{ tf: { num: [1], den: [1, NaN] } }"#);
    refused(
        bindings::poles(nan),
        &["tf.den[1]: expected a finite number, got NaN"],
    );
    still_works();
    refused(bindings::analyze(js(r#"{"model": 0}"#)), &["model", "lpm"]);
    still_works();
}

#[wasm_bindgen_test]
fn a_huge_frequency_with_an_integrator_does_not_trap() {
    let integrator = r#"{"tf": {"num": [1], "den": [1, 0]}, "w": [1e308]}"#;
    refused(bindings::nyquist(js(integrator)), &["w[0]", "1e300"]);
    still_works();
    refused(bindings::bode(js(integrator)), &["w[0]"]);
    still_works();
    let ok = bindings::nyquist(js(r#"{"tf": {"num": [1], "den": [1, 0]}, "w": [1e299]}"#));
    assert!(ok.is_ok());
}

#[wasm_bindgen_test]
fn the_balancing_loop_of_a_subnormal_leading_coefficient_ends() {
    refused(
        bindings::poles(js(r#"{"tf": {"num": [1], "den": [1e-310, 1, 1]}}"#)),
        &["den[1]/den[0]"],
    );
    still_works();
    // d = 5e-324 is a valid (tiny) feed-through: answered or refused, it must end.
    let _ = bindings::zeros(js(
        r#"{"ss": {"a": [[0, 1], [-2, -3]], "b": [0, 1], "c": [1, 0], "d": 5e-324}}"#,
    ));
    still_works();
}

/// The shadow stack's position here: the address of a local (a local whose address is taken
/// lives on WebAssembly's shadow stack). Equal before and after a run of refused calls when no
/// call left a frame behind (a JS exception unwinding through WebAssembly frames does).
#[inline(never)]
fn shadow_stack() -> usize {
    let here = 0u8;
    std::hint::black_box(&here) as *const u8 as usize
}

/// `bad` is refused with `words` 200 times, the instance answers after each time, and the
/// shadow stack is where it was.
fn refused_without_leaking(
    bad: impl Fn() -> Result<JsValue, wasm_bindgen::JsError>,
    words: &[&str],
) {
    let before = shadow_stack();
    for _ in 0..200 {
        refused(bad(), words);
        still_works();
    }
    assert_eq!(shadow_stack(), before, "the shadow stack moved: {words:?}");
}

/// A table of two columns from a small import.
fn small_table() -> JsValue {
    let import = bindings::csv_import_start(None).expect("start");
    let chunk = js_sys::Uint8Array::from(&b"t,z\n0,0\n0.1,1\n0.2,2\n"[..]);
    bindings::csv_import_push(import, chunk.into()).expect("push");
    bindings::csv_import_finish(import).expect("finish")
}

#[wasm_bindgen_test]
fn import_chunks_of_any_shape_are_refused_before_allocating() {
    let import = bindings::csv_import_start(None).expect("start");
    // The wasm-bindgen slice conversion would allocate 4 GiB and abort the instance.
    refused_without_leaking(
        || bindings::csv_import_push(import, eval("{ length: 4294967295 }")),
        &["chunk", "expected a Uint8Array"],
    );
    refused_without_leaking(
        || {
            bindings::csv_import_push(
                import,
                eval("new Proxy(new Uint8Array(4), { get() { throw new Error('x'); } })"),
            )
        },
        &["chunk"],
    );
    let detached = eval(
        "(() => { const b = new Uint8Array(8); structuredClone(b.buffer, { transfer: [b.buffer] }); return b; })()",
    );
    refused(
        bindings::csv_import_push(import, detached),
        &["chunk", "detached"],
    );
    // 32 MiB at once: beyond the chunk budget (a file stream hands over 64 KiB).
    refused(
        bindings::csv_import_push(import, eval("new Uint8Array(2 ** 25)")),
        &["chunk", "33554432 bytes is more than 16777216"],
    );
    still_works();
    // The import is unharmed by the refusals.
    let ok = bindings::csv_import_push(import, js_sys::Uint8Array::from(&b"t,z\n0,1\n"[..]).into());
    assert!(ok.is_ok());
}

#[wasm_bindgen_test]
fn a_spent_or_unknown_import_is_an_ordinary_error() {
    let import = bindings::csv_import_start(None).expect("start");
    bindings::csv_import_abort(import);
    for handle in [import, 0, u32::MAX] {
        refused_without_leaking(
            || bindings::csv_import_push(handle, js_sys::Uint8Array::new_with_length(4).into()),
            &["no such import"],
        );
        refused(bindings::csv_import_finish(handle), &["no such import"]);
    }
    bindings::csv_import_abort(import); // twice: ignored
    small_table();
}

#[wasm_bindgen_test]
fn huge_or_hostile_sample_arrays_are_refused_before_allocating() {
    // 2²⁸ samples (2 GiB): the slice conversion's allocation aborted the instance.
    if let Ok(huge) = js_sys::eval("new Float64Array(2 ** 28)") {
        let small = eval("new Float64Array([0, 1])");
        refused(
            bindings::compare(huge, small.clone(), small.clone(), small),
            &["tMeasured", "more than 50000000 typed-array values"],
        );
        still_works();
    }
    let small = || eval("new Float64Array([0, 0.5, 1])");
    refused_without_leaking(
        || bindings::compare(eval("{ length: 3 }"), small(), small(), small()),
        &[
            "tMeasured",
            "expected a Float64Array or an array of numbers",
        ],
    );
    refused_without_leaking(
        || bindings::compare(small(), eval("[0, NaN, 1]"), small(), small()),
        &["invalid yMeasured: [1]: expected a finite number, got NaN"],
    );
    refused_without_leaking(
        || {
            bindings::compare(
                small(),
                small(),
                eval("new Proxy([0, 1], { get() { throw 1; } })"),
                small(),
            )
        },
        &["tSim", "threw"],
    );
    let ok = bindings::compare(small(), small(), eval("[0, 0.5, 1]"), small()).expect("compare");
    let figures = js_sys::Reflect::get(&ok, &"figures".into()).unwrap();
    let fit = js_sys::Reflect::get(&figures, &"fit_percent".into()).unwrap();
    assert_eq!(fit.as_f64(), Some(100.0));
}

#[wasm_bindgen_test]
fn detached_columns_and_frequencies_are_refused() {
    let table = small_table();
    js_sys::Function::new_with_args(
        "table",
        "const v = table.columns[1].values; structuredClone(v.buffer, { transfer: [v.buffer] });",
    )
    .call1(&JsValue::NULL, &table)
    .expect("detach");
    refused_without_leaking(
        || bindings::guess_mapping(table.clone()),
        &["table", "detached"],
    );
    let mapping = bindings::guess_mapping(small_table()).expect("a fresh table maps");
    assert_eq!(
        js_sys::Reflect::get(&mapping, &"displacement".into())
            .unwrap()
            .as_f64(),
        Some(1.0)
    );
    let detached_w = || {
        eval(
            r#"(() => { const w = new Float64Array([1, 2]); structuredClone(w.buffer, { transfer: [w.buffer] }); return { tf: { num: [1], den: [1, 1] }, w }; })()"#,
        )
    };
    refused_without_leaking(|| bindings::analyze(detached_w()), &["w", "detached"]);
    refused_without_leaking(|| bindings::bode(detached_w()), &["w", "detached"]);
}

#[wasm_bindgen_test]
fn step_thresholds_go_through_the_guard() {
    let d = || js(r#"{"tf": {"num": [1], "den": [1, 1]}}"#);
    refused_without_leaking(
        || {
            bindings::step_info(
                d(),
                Some(eval("{ get settling() { throw new Error('boom'); } }")),
            )
        },
        &["thresholds", "settling", "threw"],
    );
    refused_without_leaking(
        || {
            bindings::step_info(
                d(),
                Some(eval("{ settling: NaN, rise_low: 0.1, rise_high: 0.9 }")),
            )
        },
        &["thresholds", "settling: expected a finite number, got NaN"],
    );
    refused(
        bindings::step_info(
            d(),
            Some(js(
                r#"{"settling": "x", "rise_low": 0.1, "rise_high": 0.9}"#,
            )),
        ),
        &["thresholds", "settling"],
    );
    // 1/(s + 1): rise 10–90 % = ln 9 s; with 5–95 %, ln 19 s.
    let info = bindings::step_info(
        d(),
        Some(js(
            r#"{"settling": 0.02, "rise_low": 0.05, "rise_high": 0.95}"#,
        )),
    )
    .expect("step info");
    let rise = js_sys::Reflect::get(&info, &"rise_time".into())
        .unwrap()
        .as_f64()
        .unwrap();
    assert!((rise - 19f64.ln()).abs() < 1e-9, "{rise}");
}

#[wasm_bindgen_test]
fn a_zero_transfer_function_answers_at_every_door() {
    let zero = || js(r#"{"tf": {"num": [0], "den": [1, 1]}}"#);
    let bode = bindings::bode(zero()).expect("bode of G ≡ 0");
    let w = js_sys::Reflect::get(&bode, &"w".into()).unwrap();
    assert_eq!(
        js_sys::Reflect::get(&w, &"length".into()).unwrap().as_f64(),
        Some(0.0)
    );
    let report = bindings::analyze(zero()).expect("analyze of G ≡ 0");
    assert_eq!(
        js_sys::Reflect::get(&report, &"dcgain".into())
            .unwrap()
            .as_f64(),
        Some(0.0)
    );
    let notes = Array::from(&js_sys::Reflect::get(&report, &"notes".into()).unwrap());
    assert!(notes.get(0).as_string().unwrap().starts_with("G ≡ 0"));
    assert!(bindings::margins(zero()).is_ok());
    assert!(bindings::step_info(zero(), None).unwrap().is_null());
    assert!(bindings::analyze(js(r#"{"model": "lhmpd", "current": 0.5}"#)).is_ok());
}

#[wasm_bindgen_test]
fn a_pole_at_minus_1e308_is_a_first_order_lag_at_every_door() {
    // 1/(1e-308·s + 1): gain 1 at practical frequencies (crate/tests/robust_regressions.rs).
    let lag = || js(r#"{"tf": {"num": [1], "den": [1e-308, 1]}, "w": [1, 10]}"#);
    let bode = bindings::bode(lag()).expect("bode");
    let mag = js_sys::Float64Array::from(js_sys::Reflect::get(&bode, &"mag".into()).unwrap());
    assert!(
        mag.to_vec().iter().all(|m| (m - 1.0).abs() < 1e-15),
        "{:?}",
        mag.to_vec()
    );
    let poles = Array::from(&bindings::poles(lag()).expect("poles"));
    assert_eq!(Array::from(&poles.get(0)).get(0).as_f64(), Some(-1e308));
    assert!(bindings::margins(lag()).is_ok());
    let info = bindings::step_info(lag(), None).expect("step info");
    let steady = js_sys::Reflect::get(&info, &"steady_state".into()).unwrap();
    assert!((steady.as_f64().unwrap() - 1.0).abs() < 1e-15);
    assert!(bindings::step(lag()).is_ok());
}

/// xorshift64*, seeded: the browser fuzz is reproducible.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) % n as u64) as usize
    }
}
