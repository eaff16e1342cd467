//! The LPM's transfer functions, state space, poles and frequency response against
//! tests/fixtures/lpm.json (python-control 0.10.2 + sympy, tests/reference/gen_lpm_fixtures.py).

mod support;

use support::floats;

mod blocks_support;

use std::collections::BTreeMap;

use blocks_support::{rel, ss_response};
use num_complex::Complex64;
use serde_json::Value;
use servodyn::models::pneumatic::{Lpm, LpmInput, LpmOutput, FLOW_INPUT, PARAMS};

fn fixture() -> Value {
    support::fixture("lpm.json")
}

/// The model of one fixture set (keys are servodyn's, `c` is derived, not given).
fn model(set: &Value) -> Lpm {
    let params: BTreeMap<String, f64> = set["params"]
        .as_object()
        .unwrap()
        .iter()
        .filter(|(k, _)| k.as_str() != "c")
        .map(|(k, v)| (k.clone(), v.as_f64().unwrap()))
        .collect();
    Lpm::from_values(&params).unwrap()
}

fn assert_coeffs(mine: &[f64], theirs: &Value, what: &str) {
    let theirs = floats(theirs);
    assert_eq!(mine.len(), theirs.len(), "{what}");
    let scale = theirs.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    for (a, b) in mine.iter().zip(&theirs) {
        // Same closed form evaluated in another order: a few ulp of the largest coefficient.
        assert!((a - b).abs() <= 1e-14 * scale, "{what}: {a} vs {b}");
    }
}

#[test]
fn transfer_functions_match_the_sympy_derivation() {
    for set in fixture()["sets"].as_array().unwrap() {
        let lpm = model(set);
        let name = set["name"].as_str().unwrap();
        assert!((lpm.capacitance() - set["params"]["c"].as_f64().unwrap()).abs() < 1e-12);
        for (input, output, key) in [
            (LpmInput::Flow, LpmOutput::Displacement, "tf_z_Q"),
            (LpmInput::Flow, LpmOutput::Velocity, "tf_v_Q"),
            (LpmInput::Flow, LpmOutput::Acceleration, "tf_a_Q"),
            (LpmInput::Force, LpmOutput::Displacement, "tf_z_F"),
        ] {
            let tf = lpm.transfer_function(input, output).unwrap();
            assert_coeffs(
                tf.num().coeffs(),
                &set[key]["num"],
                &format!("{name} {key} num"),
            );
            assert_coeffs(
                tf.den().coeffs(),
                &set[key]["den"],
                &format!("{name} {key} den"),
            );
        }
        let (wn, zeta) = (set["wn"].as_f64().unwrap(), set["zeta"].as_f64().unwrap());
        assert!((lpm.natural_frequency() - wn).abs() <= 1e-13 * wn, "{name}");
        assert!((lpm.damping_ratio() - zeta).abs() <= 1e-13 * zeta, "{name}");
    }
}

#[test]
fn state_space_poles_are_the_fixture_poles() {
    for set in fixture()["sets"].as_array().unwrap() {
        let ss = model(set)
            .state_space(LpmInput::Flow, LpmOutput::Displacement)
            .unwrap();
        let mut poles: Vec<Complex64> = ss.a.complex_eigenvalues().iter().copied().collect();
        poles.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        let want = set["poles"].as_array().unwrap();
        for (p, w) in poles.iter().zip(want) {
            let w = Complex64::new(w[0].as_f64().unwrap(), w[1].as_f64().unwrap());
            // Eigenvalues of a 3×3 by QR iteration: backward stable, ≈1e-13 of ‖A‖ (≈600).
            assert!(
                (p - w).norm() <= 1e-11 * ss.a.norm(),
                "{}: {p} vs {w}",
                set["name"]
            );
        }
    }
}

#[test]
fn physical_state_space_has_the_bode_of_z_over_q() {
    for set in fixture()["sets"].as_array().unwrap() {
        let lpm = model(set);
        let z = lpm
            .state_space(LpmInput::Flow, LpmOutput::Displacement)
            .unwrap();
        let v = lpm
            .state_space(LpmInput::Flow, LpmOutput::Velocity)
            .unwrap();
        let a = lpm
            .state_space(LpmInput::Flow, LpmOutput::Acceleration)
            .unwrap();
        let bode = &set["bode_z_Q"];
        let (w, mag, phase) = (
            floats(&bode["w"]),
            floats(&bode["mag"]),
            floats(&bode["phase_deg"]),
        );
        for i in (0..w.len()).step_by(7) {
            let g = ss_response(&z, w[i]);
            // LU solve of (jωI − A): relative error ≈ cond·ε ≪ 1e-9.
            assert!(
                (g.norm() - mag[i]).abs() <= 1e-9 * mag[i],
                "{} w={}",
                set["name"],
                w[i]
            );
            let dphi = (g.arg().to_degrees() - phase[i]).rem_euclid(360.0);
            assert!(
                dphi.min(360.0 - dphi) < 1e-7,
                "{} w={}: phase",
                set["name"],
                w[i]
            );
            // Velocity and acceleration rows are s·z and s²·z exactly.
            let s = Complex64::new(0.0, w[i]);
            assert!(rel(ss_response(&v, w[i]), s * g) < 1e-9);
            assert!(rel(ss_response(&a, w[i]), s * s * g) < 1e-9);
        }
    }
}

#[test]
fn disturbance_and_pressure_channels_agree_with_their_transfer_functions() {
    let lpm = Lpm::default();
    for input in [LpmInput::Flow, LpmInput::Force] {
        for output in [
            LpmOutput::Displacement,
            LpmOutput::Velocity,
            LpmOutput::Acceleration,
            LpmOutput::Pressure,
        ] {
            let ss = lpm.state_space(input, output).unwrap();
            let tf = lpm.transfer_function(input, output).unwrap();
            for w in [0.3, 3.0, 24.6, 300.0] {
                let s = Complex64::new(0.0, w);
                let horner = |c: &[f64]| {
                    c.iter()
                        .fold(Complex64::new(0.0, 0.0), |acc, x| acc * s + x)
                };
                let want = horner(tf.num().coeffs()) / horner(tf.den().coeffs());
                assert!(
                    rel(ss_response(&ss, w), want) < 1e-9,
                    "{input:?} {output:?} {w}"
                );
            }
        }
    }
}

#[test]
fn seed_notes_natural_frequency_and_damping() {
    // SEED-NOTES at A = 60, V = 500, m = 0.1, b_m = 1.3, a_m = 0.45: printed reading (p = 1)
    // ω_n ≈ 10 rad/s, ζ ≈ 0.65; with p = 6: ω_n ≈ 24.6 rad/s, ζ ≈ 0.26 (quoted to 2–3 digits).
    let at = |p: f64| Lpm {
        pressure: p,
        ..Lpm::default()
    };
    let (p1, p6) = (at(1.0), at(6.0));
    assert!((p1.natural_frequency() - 10.0).abs() < 0.05);
    assert!((p1.damping_ratio() - 0.65).abs() < 0.005);
    assert!((p6.natural_frequency() - 24.6).abs() < 0.05);
    assert!((p6.damping_ratio() - 0.26).abs() < 0.005);
    // The approximations ω_n ≈ A/√(c·m), ζ ≈ b_m·√c/(2A·√m) hold to 0.1 % here.
    for lpm in [p1, p6] {
        let (c, a, m) = (lpm.capacitance(), lpm.area, lpm.mass);
        assert!((a / (c * m).sqrt() / lpm.natural_frequency() - 1.0).abs() < 1e-3);
        let zeta = lpm.damping * c.sqrt() / (2.0 * a * m.sqrt());
        assert!((zeta / lpm.damping_ratio() - 1.0).abs() < 1e-3);
    }
    assert_eq!(Lpm::default().pressure, 6.0);
}

#[test]
fn non_physical_parameters_name_the_parameter_and_range() {
    for (key, bad) in [
        ("A", 0.0),
        ("V", -500.0),
        ("m", 0.0),
        ("m", f64::NAN),
        ("b_m", 2.0),
    ] {
        let given = BTreeMap::from([(key.to_string(), bad)]);
        let msg = Lpm::from_values(&given).unwrap_err().to_string();
        assert!(msg.contains(&format!("lpm.{key}")), "{msg}");
        let spec = PARAMS.iter().find(|s| s.key == key).unwrap();
        if bad.is_finite() {
            assert!(
                msg.contains(&format!("[{}, {}]", spec.min, spec.max)),
                "{msg}"
            );
        } else {
            assert!(msg.contains("finite"), "{msg}");
        }
    }
    let msg = Lpm::from_values(&BTreeMap::from([("Dp".to_string(), 5.0)]))
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("allowed: A, V, m, b_m, a_m, chi, p, F, stroke"),
        "{msg}"
    );
    for spec in PARAMS.iter().chain([&FLOW_INPUT]) {
        assert!(
            spec.min <= spec.default && spec.default <= spec.max,
            "{}",
            spec.key
        );
        // Only the load may be zero; areas, volumes, masses, pressures… must be positive.
        assert!(spec.min > 0.0 || spec.key == "F", "{}", spec.key);
    }
}

#[test]
fn state_space_step_responses_match_the_fixture() {
    use servodyn::lti::time_grid::TimeGrid;
    use servodyn::lti::time_response::step_response;
    for set in fixture()["sets"].as_array().unwrap() {
        let lpm = model(set);
        let t = floats(&set["step"]["t"]);
        let grid = TimeGrid::from_times(&t).unwrap();
        let cases = [
            (LpmInput::Flow, LpmOutput::Displacement, "step", "z", "Q0"),
            (LpmInput::Flow, LpmOutput::Velocity, "step", "v", "Q0"),
            (LpmInput::Flow, LpmOutput::Acceleration, "step", "a", "Q0"),
            (
                LpmInput::Force,
                LpmOutput::Displacement,
                "step_F",
                "z",
                "F0",
            ),
        ];
        for (input, output, group, key, amplitude) in cases {
            let ss = lpm.state_space(input, output).unwrap();
            let y = step_response(&ss, grid).unwrap().y;
            let k = set[group][amplitude].as_f64().unwrap();
            let want = floats(&set[group][key]);
            let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (i, (a, b)) in y.iter().zip(&want).enumerate() {
                // Both exact ZOH (matrix exponential) of different realisations: rounding only.
                assert!(
                    (k * a - b).abs() <= 1e-9 * scale,
                    "{} {group}.{key}[{i}]: {} vs {b}",
                    set["name"],
                    k * a
                );
            }
        }
    }
}

#[test]
fn hand_built_models_are_validated_too() {
    let bad = Lpm {
        mass: 0.0,
        ..Lpm::default()
    };
    let msg = bad
        .state_space(LpmInput::Flow, LpmOutput::Displacement)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("lpm.m") && msg.contains("[0.1, 0.6]"), "{msg}");
    let nan = Lpm {
        volume: f64::NAN,
        ..Lpm::default()
    };
    assert!(nan
        .transfer_function(LpmInput::Force, LpmOutput::Velocity)
        .is_err());
}
