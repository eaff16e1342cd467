//! The influence request holds every other swept parameter at its `base` (issue 12's request).

use servodyn::analysis::figure_key::FigureKey;
use servodyn::analysis::figures::{figures, FigureDefinitions};
use servodyn::analysis::influence::FigureValue;
use servodyn::analysis::requests::InfluenceRequest;
use servodyn::description::Description;

const REQUEST: &str = r#"{"system": {"model": "lpm", "params": {"p": 1.0}},
  "sweeps": [{"key": "A", "base": 50.0, "values": [50.0, 65.0, 80.0]},
             {"key": "b_m", "base": 1.3, "values": [0.8, 1.3, 1.8]}],
  "figures": ["critical_frequency", "resonance_frequency", "damping_ratio"]}"#;

fn figure_row(params: &str) -> Vec<FigureValue> {
    let d = Description::from_json(&format!(r#"{{"model": "lpm", "params": {params}}}"#)).unwrap();
    let f = figures(&d.state_space().unwrap(), &FigureDefinitions::default()).unwrap();
    [
        FigureKey::CriticalFrequency,
        FigureKey::ResonanceFrequency,
        FigureKey::DampingRatio,
    ]
    .iter()
    .map(|k| k.of(&f))
    .collect()
}

#[test]
fn other_sweeps_hold_their_base() {
    let request: InfluenceRequest = serde_json::from_str(REQUEST).unwrap();
    let table = request.run().unwrap();
    let b_m = &table.rows[1];
    assert_eq!(b_m.key, "b_m");
    for (k, v) in b_m.values.iter().enumerate() {
        // The b_m row is computed at A = 50 (its base), not at the model's default A.
        let expected = figure_row(&format!(r#"{{"p": 1.0, "A": 50.0, "b_m": {v}}}"#));
        let default_a = figure_row(&format!(r#"{{"p": 1.0, "b_m": {v}}}"#));
        for (j, e) in expected.iter().enumerate() {
            let got = &b_m.figure_values[j][k];
            assert_eq!(got, e, "figure {j} at b_m = {v}");
            if got.value().is_some() {
                assert_ne!(got, &default_a[j], "figure {j} must not use the default A");
            }
        }
    }
    // And the A row at b_m's base.
    let a = &table.rows[0];
    for (k, v) in a.values.iter().enumerate() {
        let expected = figure_row(&format!(r#"{{"p": 1.0, "A": {v}, "b_m": 1.3}}"#));
        for (j, e) in expected.iter().enumerate() {
            assert_eq!(&a.figure_values[j][k], e);
        }
    }
}
