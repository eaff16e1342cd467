//! Block trees evaluated to state space against hand-multiplied transfer functions, and the
//! handling of dead times (exact in series, Padé elsewhere).

mod blocks_support;

use blocks_support::{block, rel, ss_response};
use num_complex::Complex64;
use servodyn::blocks::{pade_error, BlockKind, Node};
use servodyn::lti::FeedbackSign;

const W: [f64; 6] = [0.05, 0.5, 1.0, 3.0, 10.0, 80.0];

fn jw(w: f64) -> Complex64 {
    Complex64::new(0.0, w)
}

#[test]
fn series_keeps_the_dead_time_exact() {
    // PT1(K=2, T=0.5) · PI(K_P=1.5, T_N=0.8) · e^{−0.2 s}
    let tree = Node::Series(vec![
        block(BlockKind::Pt1, &[("K", 2.0), ("T", 0.5)]),
        block(BlockKind::Pi, &[("K_P", 1.5), ("T_N", 0.8)]),
        block(BlockKind::DeadTime, &[("T_t", 0.2)]),
    ]);
    let eval = tree.evaluate(3).unwrap();
    assert!(eval.approximated_delays.is_empty());
    assert_eq!(eval.system.delay, 0.2);
    assert_eq!(eval.system.order(), 2);
    for w in W {
        let s = jw(w);
        // Hand-multiplied: 3 (0.8 s + 1) / ((0.5 s + 1) 0.8 s) · e^{−0.2 s}
        let want = 3.0 * (0.8 * s + 1.0) / ((0.5 * s + 1.0) * 0.8 * s) * (-0.2 * s).exp();
        assert!(rel(ss_response(&eval.system, w), want) < 1e-10, "w = {w}");
        assert!(rel(tree.frequency_response(w).unwrap(), want) < 1e-13);
    }
}

#[test]
fn unity_feedback_around_an_it1_is_the_textbook_closed_loop() {
    // K/(s(Ts+1)) with unity negative feedback = K/(T s² + s + K); positive: K/(T s² + s − K).
    for (sign, k_sign) in [
        (FeedbackSign::Negative, 1.0),
        (FeedbackSign::Positive, -1.0),
    ] {
        let tree = Node::Feedback {
            forward: Box::new(block(BlockKind::It1, &[("K_I", 4.0), ("T", 0.25)])),
            feedback: Box::new(block(BlockKind::P, &[("K", 1.0)])),
            sign,
        };
        let ss = tree.to_state_space(2).unwrap();
        for w in W {
            let s = jw(w);
            let want = 4.0 / (0.25 * s * s + s + k_sign * 4.0);
            assert!(rel(ss_response(&ss, w), want) < 1e-10, "{sign:?} w = {w}");
            assert!(rel(tree.frequency_response(w).unwrap(), want) < 1e-13);
        }
    }
}

#[test]
fn parallel_keeps_the_common_delay_and_approximates_the_excess() {
    // e^{−0.1 s}·P(2) + e^{−0.3 s}·PT1(1, 0.5): 0.1 s stays exact, 0.2 s becomes Padé(6).
    let branch = |node: Node, delay: f64| {
        Node::Series(vec![node, block(BlockKind::DeadTime, &[("T_t", delay)])])
    };
    let tree = Node::Parallel(vec![
        branch(block(BlockKind::P, &[("K", 2.0)]), 0.1),
        branch(block(BlockKind::Pt1, &[("K", 1.0), ("T", 0.5)]), 0.3),
    ]);
    let eval = tree.evaluate(6).unwrap();
    assert_eq!(eval.system.delay, 0.1);
    assert_eq!(eval.approximated_delays.len(), 1);
    assert!((eval.approximated_delays[0] - 0.2).abs() < 1e-15);
    assert_eq!(eval.system.order(), 1 + 6);
    let band = eval.pade_errors(0.05, 10.0).unwrap();
    let exact_bound = pade_error(0.2, 6, 0.05, 10.0).unwrap();
    assert!((band[0].max_phase_error_deg - exact_bound.max_phase_error_deg).abs() < 1e-9);
    for w in [0.05, 0.5, 1.0, 3.0, 10.0] {
        let s = jw(w);
        let want = (2.0 + (-0.2 * s).exp() / (0.5 * s + 1.0)) * (-0.1 * s).exp();
        assert!(rel(tree.frequency_response(w).unwrap(), want) < 1e-13);
        // The only approximation is the Padé of 0.2 s: its phase error φ_e (≈1e-7° at 10 rad/s)
        // moves the PT1 branch by at most |branch|·φ_e.
        let bound = exact_bound.max_phase_error_deg.to_radians() + 1e-10;
        assert!(
            (ss_response(&eval.system, w) - want).norm() <= bound,
            "w = {w}"
        );
    }
}

#[test]
fn dead_time_inside_a_loop_is_approximated_with_the_chosen_order() {
    let tree = Node::Feedback {
        forward: Box::new(Node::Series(vec![
            block(BlockKind::Pt1, &[("K", 1.0), ("T", 1.0)]),
            block(BlockKind::DeadTime, &[("T_t", 0.5)]),
        ])),
        feedback: Box::new(block(BlockKind::P, &[("K", 0.5)])),
        sign: FeedbackSign::Negative,
    };
    let eval = tree.evaluate(8).unwrap();
    assert_eq!(eval.approximated_delays, vec![0.5]);
    assert_eq!(eval.system.delay, 0.0);
    let phase_err = pade_error(0.5, 8, 0.01, 4.0).unwrap().max_phase_error_deg;
    assert!(phase_err < 1e-6, "{phase_err}");
    for w in [0.01, 0.3, 1.0, 4.0] {
        let exact = tree.frequency_response(w).unwrap();
        // Loop gain |GH| ≤ 0.5 so the closed loop moves by less than 4× the loop's phase error.
        assert!(
            (ss_response(&eval.system, w) - exact).norm() < 4.0 * phase_err.to_radians() + 1e-10
        );
    }
    let err = tree.evaluate(0).unwrap_err().to_string();
    assert!(
        err.contains("pade_order") && err.contains("[1, 10]"),
        "{err}"
    );
}

#[test]
fn structural_errors_are_reported() {
    let err = Node::Series(vec![])
        .to_state_space(2)
        .unwrap_err()
        .to_string();
    assert!(err.contains("series"), "{err}");
    let loop_ = Node::Feedback {
        forward: Box::new(block(BlockKind::P, &[("K", 1.0)])),
        feedback: Box::new(block(BlockKind::P, &[("K", 1.0)])),
        sign: FeedbackSign::Positive,
    };
    let err = loop_.to_state_space(2).unwrap_err().to_string();
    assert!(err.contains("algebraic loop"), "{err}");
    let integrator = block(BlockKind::I, &[]);
    assert!(integrator.frequency_response(0.0).is_err());
}

#[test]
fn feedback_sign_defaults_to_negative_in_json() {
    let json = r#"{"feedback": {"forward": {"block": {"kind": "i", "params": {"K_I": 2}}},
                                "feedback": {"block": {"kind": "p"}}}}"#;
    let tree: Node = serde_json::from_str(json).unwrap();
    let ss = tree.to_state_space(1).unwrap();
    // 2/s closed by unity negative feedback: 2/(s + 2).
    let want = 2.0 / (jw(1.0) + 2.0);
    assert!(rel(ss_response(&ss, 1.0), want) < 1e-12);
}
