//! Figures change continuously with the parameters: a fine sweep of the piston area A of the
//! pneumatic motor gives a smooth 10–90 % rise time (issue 12). A figure read off a sampled grid
//! moves in steps of the grid (~10⁻⁴ of the horizon); the refined one must follow a smooth curve
//! to the refinement tolerance.

use servodyn::analysis::figures::{figures, FigureDefinitions, ResponseTimeDef};
use servodyn::analysis::parametric::with_param;
use servodyn::description::Description;

#[test]
fn rise_time_is_smooth_in_a() {
    let base = Description::from_json(r#"{"model": "lpm", "params": {"p": 6}}"#).unwrap();
    let defs = FigureDefinitions {
        response_time: ResponseTimeDef::Rise {
            low: 0.1,
            high: 0.9,
        },
        amplitude: 50.0,
        ..FigureDefinitions::default()
    };
    // The whole allowed range of A, 50–80 cm² (the study's), 301 values.
    let values: Vec<f64> = (0..=300).map(|k| 50.0 + 30.0 * k as f64 / 300.0).collect();
    let tr: Vec<f64> = values
        .iter()
        .map(|a| {
            let sys = with_param(&base, "A", *a).unwrap().state_space().unwrap();
            figures(&sys, &defs).unwrap().response_time.value().unwrap()
        })
        .collect();
    // Each value against the cubic through its four neighbours (weights −1/6, 2/3, 2/3, −1/6):
    // for a smooth curve the gap is h⁴·t_r''''/… ≈ 10⁻¹⁰ of t_r here; a grid step would leave
    // ~10⁻⁴.
    let mut worst = 0.0f64;
    for k in 2..tr.len() - 2 {
        let cubic = (-tr[k - 2] + 4.0 * tr[k - 1] + 4.0 * tr[k + 1] - tr[k + 2]) / 6.0;
        worst = worst.max((tr[k] - cubic).abs() / tr[k]);
    }
    assert!(
        worst < 1e-8,
        "largest gap to the local cubic: {worst:e} of t_r"
    );
    // And the curve does move: the figure is not constant over the range.
    assert!((tr[0] - tr[300]).abs() > 1e-3 * tr[0]);
}
