//! Shared by the optimiser tests: the scipy fixture (tests/fixtures/optimizer.json, written by
//! tests/reference/gen_optimizer_fixtures.py) and its test problems.

use serde_json::Value;
use servodyn::optimize::Bounds;

/// The parsed fixture file.
pub fn fixture() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/optimizer.json"
    );
    let text = std::fs::read_to_string(path).expect("tests/fixtures/optimizer.json is committed");
    serde_json::from_str(&text).expect("the fixture is valid JSON")
}

/// A list of numbers; `null` entries (JSON has no ±∞) become `missing`.
pub fn floats(v: &Value, missing: f64) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|e| e.as_f64().unwrap_or(missing))
        .collect()
}

/// The bounds of a case (`lower`/`upper`, `null` meaning unbounded).
pub fn bounds(case: &Value, n: usize) -> Bounds {
    if case["lower"].is_null() {
        return Bounds::unbounded(n);
    }
    Bounds::new(
        floats(&case["lower"], f64::NEG_INFINITY),
        floats(&case["upper"], f64::INFINITY),
    )
    .unwrap()
}
