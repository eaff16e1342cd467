//! Every block against its textbook definition (Lutz/Wendt, DIN 19226), evaluated directly at
//! s = jω, both from its transfer function and from its state-space realisation.

mod blocks_support;

use blocks_support::{block, rel, ss_response};
use num_complex::Complex64;
use servodyn::blocks::{BlockKind, Node};

/// Textbook value of each block at complex `s` for the parameters used below.
fn textbook(kind: BlockKind, s: Complex64) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    let (k, t, zeta) = (2.5, 0.4, 0.3);
    match kind {
        BlockKind::P => one * k,
        BlockKind::I => k / s,
        BlockKind::D => k * s / (0.01 * s + 1.0),
        BlockKind::Pt1 => k / (t * s + 1.0),
        BlockKind::Pt2 => k / (t * t * s * s + 2.0 * zeta * t * s + 1.0),
        BlockKind::Pt2TwoLags => k / ((t * s + 1.0) * (0.05 * s + 1.0)),
        BlockKind::It1 => k / (s * (t * s + 1.0)),
        BlockKind::It2 => k / (s * (t * t * s * s + 2.0 * zeta * t * s + 1.0)),
        BlockKind::Dt1 => k * s / (t * s + 1.0),
        BlockKind::Pd => k * (1.0 + t * s) / (0.01 * s + 1.0),
        BlockKind::Pi => k * (1.0 + 1.0 / (t * s)),
        BlockKind::Lead => k * (t * s + 1.0) / (0.2 * t * s + 1.0),
        BlockKind::Lag => k * (t * s + 1.0) / (5.0 * t * s + 1.0),
        BlockKind::DeadTime => (-s * t).exp(),
    }
}

fn instance(kind: BlockKind) -> Node {
    let (k, t, zeta) = (2.5, 0.4, 0.3);
    let p: Vec<(&str, f64)> = match kind {
        BlockKind::P => vec![("K", k)],
        BlockKind::I => vec![("K_I", k)],
        BlockKind::D => vec![("K_D", k), ("T_f", 0.01)],
        BlockKind::Pt1 => vec![("K", k), ("T", t)],
        BlockKind::Pt2 => vec![("K", k), ("T", t), ("zeta", zeta)],
        BlockKind::Pt2TwoLags => vec![("K", k), ("T1", t), ("T2", 0.05)],
        BlockKind::It1 => vec![("K_I", k), ("T", t)],
        BlockKind::It2 => vec![("K_I", k), ("T", t), ("zeta", zeta)],
        BlockKind::Dt1 => vec![("K_D", k), ("T", t)],
        BlockKind::Pd => vec![("K_P", k), ("T_V", t), ("T_f", 0.01)],
        BlockKind::Pi => vec![("K_P", k), ("T_N", t)],
        BlockKind::Lead => vec![("K", k), ("T", t), ("alpha", 0.2)],
        BlockKind::Lag => vec![("K", k), ("T", t), ("beta", 5.0)],
        BlockKind::DeadTime => vec![("T_t", t)],
    };
    block(kind, &p)
}

#[test]
fn every_block_matches_its_textbook_form() {
    for kind in BlockKind::ALL {
        let node = instance(kind);
        let ss = node.to_state_space(4).unwrap();
        for w in [0.01, 0.3, 1.0, 2.5, 7.0, 40.0, 300.0] {
            let want = textbook(kind, Complex64::new(0.0, w));
            // Direct polynomial evaluation: only rounding (a few ulp of |G|).
            let direct = node.frequency_response(w).unwrap();
            assert!(
                rel(direct, want) < 1e-13,
                "{kind:?} tf at {w}: {direct} vs {want}"
            );
            // Canonical realisation solved by LU: conditioning of jωI − A, still ≪ 1e-9.
            let realised = ss_response(&ss, w);
            assert!(
                rel(realised, want) < 1e-9,
                "{kind:?} ss at {w}: {realised} vs {want}"
            );
        }
    }
}

#[test]
fn catalogue_metadata_is_complete_and_defaults_are_valid() {
    for kind in BlockKind::ALL {
        assert!(!kind.params().is_empty());
        assert!(!kind.form().is_empty() && !kind.name().is_empty());
        for spec in kind.params() {
            assert!(
                spec.min <= spec.default && spec.default <= spec.max,
                "{}",
                spec.key
            );
            assert!(!spec.description.is_empty());
        }
        // Defaults alone give a valid block.
        block(kind, &[]).to_state_space(4).unwrap();
    }
    // Dead time stays exact in a lone block: no states, delay carried.
    let dt = instance(BlockKind::DeadTime).to_state_space(3).unwrap();
    assert_eq!((dt.order(), dt.d, dt.delay), (0, 1.0, 0.4));
}

#[test]
fn bad_values_name_block_parameter_value_and_range() {
    let cases = [
        (BlockKind::Pt1, "T", 0.0, "PT1.T", "[1e-6, 10000]"),
        (BlockKind::Pt2, "zeta", -0.5, "PT2.zeta", "[0, 100]"),
        (BlockKind::Lead, "alpha", 2.0, "lead.alpha", "[0.001, 1]"),
        (
            BlockKind::DeadTime,
            "T_t",
            -1.0,
            "dead time.T_t",
            "[0, 1000]",
        ),
    ];
    for (kind, key, value, field, range) in cases {
        let err = block(kind, &[(key, value)])
            .to_state_space(2)
            .unwrap_err()
            .to_string();
        assert!(err.contains(field) && err.contains(range), "{err}");
        assert!(err.contains(&value.to_string()), "{err}");
    }
    let err = block(BlockKind::Pi, &[("T_N", f64::NAN)])
        .to_state_space(2)
        .unwrap_err()
        .to_string();
    assert!(err.contains("PI.T_N") && err.contains("finite"), "{err}");
    let err = block(BlockKind::Pt1, &[("tau", 1.0)])
        .to_state_space(2)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("\"tau\"") && err.contains("allowed: K, T"),
        "{err}"
    );
}

#[test]
fn json_description_round_trips() {
    let json = r#"{"series": [{"block": {"kind": "pt2", "params": {"zeta": 0.2}}},
                              {"block": {"kind": "pt2_t1t2"}}, {"block": {"kind": "dead_time"}}]}"#;
    let node: Node = serde_json::from_str(json).unwrap();
    let again: Node = serde_json::from_str(&serde_json::to_string(&node).unwrap()).unwrap();
    assert_eq!(node, again);
    assert!(serde_json::from_str::<Node>(r#"{"block": {"kind": "pid"}}"#).is_err());
}

#[test]
fn step_responses_follow_the_textbook_formulas() {
    use servodyn::lti::time_grid::TimeGrid;
    use servodyn::lti::time_response::step_response;
    let (k, t, a) = (2.5_f64, 0.4_f64, 0.2_f64);
    let e = |x: f64| (-x).exp();
    // Closed-form unit-step responses h(t) of the standard forms (Lutz/Wendt, ch. 3).
    type Formula = Box<dyn Fn(f64) -> f64>;
    let cases: Vec<(BlockKind, Formula)> = vec![
        (BlockKind::Pt1, Box::new(move |x| k * (1.0 - e(x / t)))),
        (BlockKind::Dt1, Box::new(move |x| k / t * e(x / t))),
        (
            BlockKind::It1,
            Box::new(move |x| k * (x - t * (1.0 - e(x / t)))),
        ),
        (
            BlockKind::Pt2TwoLags,
            Box::new(move |x| {
                let t2 = 0.05;
                k * (1.0 - (t * e(x / t) - t2 * e(x / t2)) / (t - t2))
            }),
        ),
        (BlockKind::Pi, Box::new(move |x| k * (1.0 + x / t))),
        (
            BlockKind::Lead,
            Box::new(move |x| k * (1.0 + (1.0 / a - 1.0) * e(x / (a * t)))),
        ),
        (
            BlockKind::DeadTime,
            Box::new(move |x| if x >= t { 1.0 } else { 0.0 }),
        ),
    ];
    let grid = TimeGrid::from_end(2.0, 201).unwrap();
    for (kind, h) in cases {
        let y = step_response(&instance(kind).to_state_space(4).unwrap(), grid).unwrap();
        for (ti, yi) in y.t.iter().zip(&y.y) {
            // Exact discretisation (matrix exponential) against the closed form: rounding only.
            // The dead-time step is sampled exactly at its edge t = T, where either side is right.
            if kind == BlockKind::DeadTime && (ti - t).abs() < 1e-12 {
                continue;
            }
            assert!(
                (yi - h(*ti)).abs() < 1e-10 * (1.0 + h(*ti).abs()),
                "{kind:?} t={ti}: {yi}"
            );
        }
    }
}
