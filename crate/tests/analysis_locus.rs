//! Root loci and precision-field intervals against python-control's root_locus_map
//! (tests/fixtures/loops.json) and analytic PT2 results.

mod support;

use support::{assert_same_roots, floats, roots};

use num_complex::Complex64;
use serde_json::Value;
use servodyn::analysis::locus::{gain_locus, parameter_locus, MAX_RELATIVE_MOVE};
use servodyn::analysis::precision::{field_intervals, PrecisionField};
use servodyn::lti::TransferFunction;

fn fixture() -> Value {
    support::fixture("loops.json")
}

#[test]
fn gain_loci_match_python_control() {
    let fx = fixture();
    for l in fx["loops"].as_array().unwrap() {
        let name = l["name"].as_str().unwrap();
        let lp = TransferFunction::new(&floats(&l["loop"]["num"]), &floats(&l["loop"]["den"]), 0.0)
            .unwrap()
            .to_state_space()
            .unwrap();
        let k = floats(&l["root_locus"]["k"]);
        let locus = gain_locus(&lp, &k).unwrap();
        assert!(locus.values.len() >= k.len());
        for (kk, expected) in k
            .iter()
            .zip(l["root_locus"]["pole_sets"].as_array().unwrap())
        {
            let idx = locus.values.iter().position(|v| v == kk).unwrap();
            let got: Vec<Complex64> = locus
                .branches
                .iter()
                .map(|b| Complex64::new(b[idx][0], b[idx][1]))
                .collect();
            let expected = roots(expected);
            let scale = expected.iter().map(|p| p.norm()).fold(1.0, f64::max);
            // Tolerance: 1e-6 of the pole scale, plus √ε·scale where k = 0 leaves the double
            // pole at the origin of PI/PID loops (a double eigenvalue is only √ε-conditioned).
            let tol = 1e-6 * scale + if *kk == 0.0 { 1e-7 * scale } else { 0.0 };
            assert_same_roots(&format!("{name} at k = {kk}"), &got, &expected, tol, 0.0);
        }
        // Continuity: after refinement no branch jumps more than the refinement threshold,
        // except across the few steps where the depth limit stopped the bisection (meeting points).
        let scale = locus
            .branches
            .iter()
            .flatten()
            .map(|p| p[0].hypot(p[1]))
            .fold(1.0, f64::max);
        let jumps = (1..locus.values.len())
            .filter(|&i| {
                locus.branches.iter().any(|b| {
                    (b[i][0] - b[i - 1][0]).hypot(b[i][1] - b[i - 1][1])
                        > 2.0 * MAX_RELATIVE_MOVE * scale
                })
            })
            .count();
        assert!(jumps <= 4, "{name}: {jumps} discontinuous steps");
    }
}

#[test]
fn parameter_locus_and_precision_intervals_of_a_pt2() {
    // PT2 with ω_n = 2 and ζ swept: poles −ζω_n ± jω_n√(1 − ζ²) for ζ < 1.
    let build =
        |zeta: f64| TransferFunction::new(&[4.0], &[1.0, 4.0 * zeta, 4.0], 0.0)?.to_state_space();
    let values: Vec<f64> = (1..=30).map(|k| 0.05 * k as f64).collect();
    let locus = parameter_locus("zeta", &values, &build).unwrap();
    assert_eq!(locus.branches.len(), 2);
    let i = locus
        .values
        .iter()
        .position(|v| (*v - 0.3).abs() < 1e-12)
        .unwrap();
    let im: Vec<f64> = locus.branches.iter().map(|b| b[i][1].abs()).collect();
    assert!((im[0] - 2.0 * (1.0f64 - 0.09).sqrt()).abs() < 1e-9);
    // The field ζ ≥ 0.5 holds exactly for ζ ≥ 0.5 (bisection-refined end, ≤ 1e-9).
    let field = PrecisionField {
        zeta_min: 0.5,
        ..PrecisionField::default()
    };
    let intervals = field_intervals(&values, &field, &build).unwrap();
    assert_eq!(intervals.len(), 1);
    assert!((intervals[0].from - 0.5).abs() < 1e-9, "{:?}", intervals);
    assert!((intervals[0].to - 1.5).abs() < 1e-12);
    // σ ≥ 1.2 (Re p ≤ −1.2): −ζ·2 ≤ −1.2 for ζ ∈ [0.6, 1]; beyond ζ = 1 the slow real pole
    // −2(ζ − √(ζ² − 1)) rises above −1.2 again at ζ = (1.2² + 4)/(2·1.2·2) = 1.1333….
    let field = PrecisionField {
        zeta_min: 0.0,
        sigma_min: 1.2,
        ..PrecisionField::default()
    };
    let intervals = field_intervals(&values, &field, &build).unwrap();
    assert_eq!(intervals.len(), 1, "{intervals:?}");
    assert!((intervals[0].from - 0.6).abs() < 1e-9);
    assert!(
        (intervals[0].to - (1.44 + 4.0) / 4.8).abs() < 1e-9,
        "{intervals:?}"
    );
    // Bad bounds are named.
    let bad = PrecisionField {
        zeta_min: 1.5,
        ..PrecisionField::default()
    };
    let err = field_intervals(&values, &bad, &build)
        .unwrap_err()
        .to_string();
    assert!(err.contains("zeta_min"), "{err}");
}
