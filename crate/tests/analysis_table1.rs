//! The study's Table 1 for the pneumatic motor against an independent scipy computation of the
//! same set-up (tests/reference/gen_table1_fixtures.py → tests/fixtures/table1.json), and the
//! conclusions the engine draws from it (pinned; see docs/table1.md).

mod support;

use serde_json::Value;
use servodyn::analysis::figure_key::FigureKey;
use servodyn::analysis::figures::FigureDefinitions;
use servodyn::analysis::study::table1;

fn fixture() -> Value {
    support::fixture("table1.json")
}

#[test]
fn table1_matches_scipy_reference() {
    let fx = fixture();
    let table = table1(&FigureDefinitions::default()).unwrap();
    let names = ["t_r", "a_max", "nu_r", "nu_c"];
    // Tolerances (relative, on the figures): t_r 1e-3 (last exit from the band, interpolated on
    // 10 000 samples vs scipy's 400 001), a_max 1e-5 (grid maximum vs refined maximum),
    // ν_r and ν_c 1e-7 (both refined searches on the exact frequency response).
    let rel_tol = [1e-3, 1e-5, 1e-7, 1e-7];
    // C = R_PCD/R_PCF inherits the figures' error, amplified by 1/|R_PCF| ≤ 3.
    let c_tol = [1e-2, 1e-4, 1e-6, 1e-6];
    for (row, expected) in table.rows.iter().zip(fx["rows"].as_array().unwrap()) {
        assert_eq!(row.key, expected["key"].as_str().unwrap());
        let r_pcf = expected["r_pcf"].as_f64().unwrap();
        for (j, name) in names.iter().enumerate() {
            for (k, fig) in expected["figures"].as_array().unwrap().iter().enumerate() {
                let want = fig[name].as_f64().unwrap();
                let got = row.figure_values[j][k].value().unwrap();
                assert!(
                    (got - want).abs() <= rel_tol[j] * want.abs(),
                    "{} #{k} {name}: {got} vs {want}",
                    row.key
                );
            }
            let cell = &row.overall[j];
            assert!((cell.r_pcf - r_pcf).abs() < 1e-15);
            let want_c = expected["c"][name].as_f64().unwrap();
            let got_c = cell.c.unwrap();
            assert!(
                (got_c - want_c).abs() <= c_tol[j],
                "{} C({name}): {got_c} vs {want_c}",
                row.key
            );
        }
    }
}

#[test]
fn table1_conclusions_are_pinned() {
    let table = table1(&FigureDefinitions::default()).unwrap();
    let col = |f: FigureKey| {
        let j = table.figures.iter().position(|k| *k == f).unwrap();
        table.rows[table.column_max[j].unwrap()].key.clone()
    };
    let row_max = |key: &str| {
        let r = table.rows.iter().find(|r| r.key == key).unwrap();
        table.figures[r.row_max.unwrap()]
    };
    // Columns: m dominates t_r, V dominates a_max, A dominates ν_r and ν_c.
    assert_eq!(col(FigureKey::ResponseTime), "m");
    assert_eq!(col(FigureKey::MaxAcceleration), "V");
    assert_eq!(col(FigureKey::ResonanceFrequency), "A");
    assert_eq!(col(FigureKey::CriticalFrequency), "A");
    // Rows: A moves ν_r most, V moves a_max most, m moves t_r most.
    assert_eq!(row_max("A"), FigureKey::ResonanceFrequency);
    assert_eq!(row_max("V"), FigureKey::MaxAcceleration);
    assert_eq!(row_max("m"), FigureKey::ResponseTime);
    assert!(table
        .reading
        .iter()
        .any(|s| s == "increasing A raises ν_r most (C = 1.140)"));
    assert!(table
        .reading
        .iter()
        .any(|s| s.starts_with("to lower t_r change m first")));
    // Elasticities at the base point: ν_c ∝ √((A² + a_m·b_m)/(c·m)) gives
    // d ln ν_c/d ln A ≈ 1, d ln ν_c/d ln V = −1/2, d ln ν_c/d ln m = −1/2 (central difference,
    // one-sided at the lower range ends V = 500 and m = 0.1: tolerance 1 %).
    let nu_c = 3;
    let el = |i: usize| table.rows[i].elasticity[nu_c].value().unwrap();
    assert!((el(0) - 1.0).abs() < 1e-2, "{}", el(0));
    assert!((el(1) + 0.5).abs() < 1e-2, "{}", el(1));
    assert!((el(2) + 0.5).abs() < 1e-2, "{}", el(2));
}
