//! The browser's requests are read by `servodyn::parse::tracked` (one deserializer, to keep the
//! WebAssembly module small), the CLI's by serde_path_to_error: both must accept the same
//! requests and refuse the same ones with the same message naming the same path. Checked on
//! real requests of every first-screen door, each mutated at every place it has: a value
//! replaced by a string, a fraction, a negative integer, an empty object or list, null; a key
//! removed; an unknown key added.

use serde::de::DeserializeOwned;
use serde_json::{json, Value};
use servodyn::analysis::requests::{InfluenceRequest, LocusRequest, SweepRequest};
use servodyn::control::request::LoopRequest;
use servodyn::description::Description;
use servodyn::frame::FrameRequest;
use servodyn::models::description::SimulationRequest;

/// Every variant of `value` with one place changed.
fn mutations(value: &Value) -> Vec<Value> {
    let replacements = [
        json!("x"),
        json!(2.5),
        json!(-3),
        json!({}),
        json!([]),
        Value::Null,
    ];
    let mut out: Vec<Value> = replacements.to_vec();
    match value {
        Value::Object(map) => {
            let mut added = map.clone();
            added.insert("zz".into(), json!(1));
            out.push(Value::Object(added));
            for (key, child) in map {
                let mut removed = map.clone();
                removed.remove(key);
                out.push(Value::Object(removed));
                for m in mutations(child) {
                    let mut changed = map.clone();
                    changed.insert(key.clone(), m);
                    out.push(Value::Object(changed));
                }
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                for m in mutations(child) {
                    let mut changed = items.clone();
                    changed[i] = m;
                    out.push(Value::Array(changed));
                }
            }
        }
        _ => {}
    }
    out
}

/// Read every mutation of `request` as a `T` both ways; they must agree. Returns how many were
/// refused (so that a test sees the mutations reach the parser's refusals).
fn agree<T: DeserializeOwned>(request: Value) -> usize {
    let mut refused = 0;
    for value in std::iter::once(request.clone()).chain(mutations(&request)) {
        let tracked = servodyn::parse::from_value::<T>("request", value.clone());
        let reference = servodyn::parse::deserialize::<_, T>("request", value.clone());
        match (tracked, reference) {
            (Ok(_), Ok(_)) => {}
            (Err(a), Err(b)) => {
                assert_eq!(a.to_string(), b.to_string(), "{value}");
                refused += 1;
            }
            (a, b) => panic!(
                "{value}: tracked {:?}, serde_path_to_error {:?}",
                a.err().map(|e| e.to_string()),
                b.err().map(|e| e.to_string())
            ),
        }
    }
    refused
}

const PID_LOOP: &str = r#"{"plant": {"model": "lpm", "params": {"A": 70}}, "structure": "closed",
    "controller": {"law": "pid", "params": {"K_P": 2, "K_I": 1, "K_D": 0.1}}}"#;

fn pid_loop() -> Value {
    serde_json::from_str(PID_LOOP).unwrap()
}

#[test]
fn frame_requests() {
    let request = json!({
        "design": pid_loop(),
        "command": {"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.5},
        "units": "si",
        "views": ["time", "bode", "nyquist", "roots", "figures"],
        "interactive": true,
    });
    assert!(agree::<FrameRequest>(request) > 100);
    let blocks = json!({
        "design": {"plant": {"blocks": {"series": [
            {"block": {"kind": "first_order", "params": {"K": 2, "T": 0.5}}},
            {"block": {"kind": "integrator"}}]}}, "structure": "open"},
        "command": {"kind": "ramp", "slope": 1},
    });
    assert!(agree::<FrameRequest>(blocks) > 50);
}

#[test]
fn descriptions() {
    for d in [
        json!({"tf": {"num": [1], "den": [1, 2, 1], "delay": 0.1}, "t_end": 5, "n": 100}),
        json!({"ss": {"a": [[0, 1], [-2, -3]], "b": [[0], [1]], "c": [[1, 0]], "d": [[0]]},
               "w_min": 0.1, "w_max": 10, "n_w": 50}),
        json!({"model": "lpm", "params": {"A": 70, "m": 0.2}}),
        json!({"model": "lhmpd", "current": 0.06}),
    ] {
        assert!(agree::<Description>(d) > 10);
    }
}

#[test]
fn analysis_and_loop_requests() {
    let system = json!({"tf": {"num": [1], "den": [1, 2, 1]}});
    assert!(
        agree::<SweepRequest>(json!({"system": system, "parameter": "den[1]",
            "values": {"kind": "list", "values": [1, 2, 3]}}))
            > 10
    );
    assert!(
        agree::<InfluenceRequest>(json!({"system": {"model": "lpm"},
            "sweeps": [{"key": "A", "base": 60, "values": [60, 70, 80]}]}))
            > 10
    );
    assert!(
        agree::<LocusRequest>(json!({"system": pid_loop(), "parameter": "K_P",
            "values": {"kind": "list", "values": [1, 2]}, "field": {"zeta_min": 0.5}}))
            > 10
    );
    assert!(agree::<LoopRequest>(pid_loop()) > 10);
    assert!(
        agree::<SimulationRequest>(json!({"model": "lpm", "params": {"A": 70},
            "signal": {"kind": "step", "amplitude": 1}, "t_end": 1, "dt": 0.001}))
            > 10
    );
}
