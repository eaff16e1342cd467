//! The Nyquist criterion's verdict and the compressed curve (crate/src/lti/nyquist.rs) against
//! python-control 0.10.2 (tests/fixtures/nyquist.json, tests/reference/gen_nyquist_fixtures.py)
//! and against the closed-loop poles.

mod support;

use support::{fixture, floats};

use servodyn::lti::interconnect::{feedback, FeedbackSign};
use servodyn::lti::nyquist::{nyquist_response, DEFAULT_INDENT_RADIUS, MAX_CURVE_MAGNITUDE};
use servodyn::lti::{StateSpace, TransferFunction};

fn tf(num: &[f64], den: &[f64]) -> StateSpace {
    TransferFunction::new(num, den, 0.0)
        .unwrap()
        .to_state_space()
        .unwrap()
}

#[test]
fn verdict_and_drawn_curve_match_python_control() {
    for case in fixture("nyquist.json")["loops"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let sys = tf(&floats(&case["num"]), &floats(&case["den"]));
        let r = nyquist_response(&sys, &floats(&case["omega"]), DEFAULT_INDENT_RADIUS).unwrap();
        let c = r.criterion;
        assert_eq!(
            c.encirclements,
            case["count"].as_i64().unwrap(),
            "{name}: N"
        );
        assert_eq!(
            c.open_loop_rhp_poles as i64,
            case["P"].as_i64().unwrap(),
            "{name}: P"
        );
        assert_eq!(
            c.closed_loop_rhp_poles,
            case["Z"].as_i64().unwrap(),
            "{name}: Z"
        );
        // M comes from the crossings of the negative real axis, which servodyn interpolates
        // linearly between grid points (40 per decade) and python-control finds exactly.
        let m = case["M"].as_f64().unwrap();
        assert!(
            (r.curve.max_magnitude - m).abs() <= 2e-3 * m,
            "{name}: M {} vs {m}",
            r.curve.max_magnitude
        );
        let curve = &case["curve"];
        let (w, re, im) = (
            floats(&curve["w"]),
            floats(&curve["re"]),
            floats(&curve["im"]),
        );
        let compressed: Vec<bool> = curve["compressed"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b.as_bool().unwrap())
            .collect();
        for k in 0..w.len() {
            // python-control's contour point s = jω is servodyn's axis point at the same ω.
            let j = (0..r.s_im.len())
                .find(|j| r.s_re[*j] == 0.0 && r.s_im[*j] == w[k])
                .unwrap_or_else(|| panic!("{name}: no contour point at ω = {}", w[k]));
            // Drawn points depend on M only through the blend (|dr/dM| ≤ 1): M's tolerance.
            let tol = 2e-3 * m + 1e-12 * re[k].hypot(im[k]);
            assert!(
                (r.curve.re[j] - re[k]).abs() <= tol && (r.curve.im[j] - im[k]).abs() <= tol,
                "{name}: drawn point at ω = {}: ({}, {}) vs ({}, {})",
                w[k],
                r.curve.re[j],
                r.curve.im[j],
                re[k],
                im[k]
            );
            // Points within M's tolerance of the blend radius may fall on either side of it.
            let b = 0.85 * m;
            let near_blend = (r.re[j].hypot(r.im[j]) - b).abs() <= 2e-3 * m;
            assert!(
                near_blend || r.curve.compressed[j] == compressed[k],
                "{name}: compressed at ω = {}",
                w[k]
            );
        }
    }
}

/// Z = N + P equals the right-half-plane closed-loop poles on loops across the criterion's
/// cases: stable and unstable closed loops, an integrating loop (indentation), an unstable plant.
#[test]
fn verdict_counts_the_closed_loop_poles() {
    let w = servodyn::lti::frequency_response::log_frequencies(1e-3, 1e3, 600).unwrap();
    let unity = tf(&[1.0], &[1.0]);
    let loops: [(&[f64], &[f64]); 6] = [
        (&[4.0], &[1.0, 3.0, 3.0, 1.0]),
        (&[10.0], &[1.0, 3.0, 3.0, 1.0]),
        (&[2.0], &[1.0, -1.0]),
        (&[0.5], &[1.0, -1.0]),
        (&[1.0], &[1.0, 1.0, 0.0]),
        (&[60.0], &[1.0, 6.0, 5.0, 0.0]),
    ];
    for (num, den) in loops {
        let l = tf(num, den);
        let c = nyquist_response(&l, &w, DEFAULT_INDENT_RADIUS)
            .unwrap()
            .criterion;
        let closed = feedback(&l, &unity, FeedbackSign::Negative).unwrap();
        let rhp = closed
            .poles()
            .unwrap()
            .iter()
            .filter(|p| p.re > 0.0)
            .count();
        assert_eq!(
            c.closed_loop_rhp_poles, rhp as i64,
            "{num:?}/{den:?}: {c:?}"
        );
        assert_eq!(
            c.closed_loop_rhp_poles,
            c.encirclements + c.open_loop_rhp_poles as i64
        );
    }
}

/// The drawn curve never leaves the circle of radius M, holds −1 and every negative-real-axis
/// crossing inside it, and is the exact G(s) wherever it is not marked compressed.
#[test]
fn drawn_curve_holds_minus_one_and_the_crossings() {
    let w = servodyn::lti::frequency_response::log_frequencies(1e-3, 1e3, 600).unwrap();
    for (num, den) in [
        (
            &[18000.0][..],
            &[5.952380952380953, 77.4259523809524, 3600.585, 0.0][..],
        ),
        (&[10.0][..], &[1.0, 3.0, 3.0, 1.0][..]),
        (&[1000.0][..], &[1.0, 3.0, 3.0, 1.0][..]),
    ] {
        let r = nyquist_response(&tf(num, den), &w, DEFAULT_INDENT_RADIUS).unwrap();
        let c = &r.curve;
        assert!((2.0..=MAX_CURVE_MAGNITUDE).contains(&c.max_magnitude));
        for k in 0..c.re.len() {
            assert!(c.re[k].hypot(c.im[k]) <= c.max_magnitude * (1.0 + 1e-12));
            if !c.compressed[k] {
                assert_eq!((c.re[k], c.im[k]), (r.re[k], r.im[k]));
            }
            let crosses = k > 0 && r.im[k - 1] * r.im[k] < 0.0 && r.re[k] < 0.0;
            if crosses && c.max_magnitude < MAX_CURVE_MAGNITUDE {
                assert!(
                    r.re[k].abs() < c.max_magnitude,
                    "{num:?}: crossing at {}",
                    r.re[k]
                );
            }
        }
    }
}

/// The nearest approach to −1 is the modulus margin min |1 + L(jω)|: for L = k/(s + 1),
/// |1 + L|² = ((1 + k)² + ω²)/(1 + ω²) decreases towards 1 as ω → ∞, so on a grid ending at
/// ω_max it is at the last sample.
#[test]
fn closest_approach_is_the_modulus_margin() {
    let w = servodyn::lti::frequency_response::log_frequencies(1e-2, 1e2, 401).unwrap();
    let r = nyquist_response(&tf(&[3.0], &[1.0, 1.0]), &w, DEFAULT_INDENT_RADIUS).unwrap();
    let c = r.closest.unwrap();
    assert_eq!(c.index, w.len() - 1);
    let wm = w[w.len() - 1];
    let exact = ((16.0 + wm * wm) / (1.0 + wm * wm)).sqrt();
    assert!((c.distance - exact).abs() < 1e-12 && c.frequency == wm);
}
