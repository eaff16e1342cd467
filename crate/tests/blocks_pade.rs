//! Padé approximations against python-control's `pade` and the phase-error scan against a dense
//! numpy evaluation (tests/fixtures/pade.json, from tests/reference/gen_pade_fixtures.py).

mod support;

use support::floats;

use serde_json::Value;
use servodyn::blocks::{pade, pade_error};

fn fixture() -> Value {
    support::fixture("pade.json")
}

#[test]
fn coefficients_match_python_control() {
    for case in fixture()["cases"].as_array().unwrap() {
        let (t, n) = (
            case["delay"].as_f64().unwrap(),
            case["order"].as_u64().unwrap() as usize,
        );
        let tf = pade(t, n).unwrap();
        let lead = tf.den().coeffs()[0];
        // python-control normalises den[0] = 1; same recursion, so agreement to rounding.
        for (mine, theirs) in [(tf.num(), &case["num"]), (tf.den(), &case["den"])] {
            let theirs = floats(theirs);
            assert_eq!(mine.coeffs().len(), theirs.len());
            for (a, b) in mine.coeffs().iter().zip(&theirs) {
                assert!(
                    (a / lead - b).abs() <= 1e-12 * b.abs(),
                    "T={t} n={n}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn phase_error_over_a_band_matches_the_dense_reference() {
    for case in fixture()["cases"].as_array().unwrap() {
        let (t, n) = (
            case["delay"].as_f64().unwrap(),
            case["order"].as_u64().unwrap() as usize,
        );
        for band in case["bands"].as_array().unwrap() {
            let (lo, hi) = (
                band["w_min"].as_f64().unwrap(),
                band["w_max"].as_f64().unwrap(),
            );
            let want = band["max_phase_error_deg"].as_f64().unwrap();
            let got = pade_error(t, n, lo, hi).unwrap();
            // The error grows monotonically with ω, so both grids find it at w_max; they agree
            // to rounding of the polynomial evaluation (≈1e-12 deg absolute for ωT ≤ 30).
            assert!(
                (got.max_phase_error_deg - want).abs() <= 1e-9 * want + 1e-9,
                "T={t} n={n} [{lo}, {hi}]: {} vs {want}",
                got.max_phase_error_deg
            );
            if want > 1e-6 {
                let at = band["at_frequency"].as_f64().unwrap();
                assert!((got.at_frequency - at).abs() <= 1e-9 * at);
            }
            assert!(got.max_magnitude_error < 1e-12);
        }
    }
}

#[test]
fn orders_and_bands_are_checked() {
    assert!(pade(1.0, 0).unwrap_err().to_string().contains("order"));
    assert!(pade(1.0, 11).is_err());
    assert!(pade(f64::NAN, 2).unwrap_err().to_string().contains("delay"));
    assert!(pade_error(1.0, 2, 10.0, 1.0)
        .unwrap_err()
        .to_string()
        .contains("w_max"));
    let zero = pade(0.0, 3).unwrap();
    assert_eq!(
        (zero.num().coeffs(), zero.den().coeffs()),
        (&[1.0][..], &[1.0][..])
    );
}
