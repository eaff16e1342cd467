//! Exact frequency figures of the 240 seeded random systems of `exact_step.json`, each as a
//! loop L = K·G with a seeded gain (tests/reference/gen_exact_frequency_fixtures.py: L(jω) by a
//! complex LU solve, every crossing and the resonance refined by brentq to 4 ε), against the
//! core's margins, bandwidth, resonance and the figures' ν_c in each definition.
//!
//! Tolerance [`TOL`] = 1e-10 relative for every frequency (crossovers, bandwidth, ν_r, ν_c), gain
//! margin and resonance peak (issue 12), independent of any plotted grid: the core brackets on
//! its own scan and bisects to 10⁻¹³ (10⁻¹⁵ on the resonance's slope), and a crossing's error is
//! the rounding of `ln|L|` or `Im L` (~10⁻¹⁵·κ of the solve) over the slope there, which the
//! generator requires to be ≥ 10⁻⁴ per unit of ln ω (else the figure is marked ill-posed and
//! skipped). Phase margins (degrees) to 1e-10 of max(|PM|, 1°): a margin near 0° is an angle
//! known to an absolute ~10⁻¹⁴ rad, not to a relative one.

mod support;

use serde_json::Value;
use servodyn::analysis::figures::{figures, CriticalFrequencyDef, FigureDefinitions};
use servodyn::lti::margins::{frequency_figures, Crossing};
use support::{fixture, state_space, FigureCheck};

/// Relative tolerance of every frequency figure (see the module docs).
const TOL: f64 = 1e-10;

/// The core's crossings against the fixture's, matched by frequency: each well-posed exact
/// crossing has its nearest core crossing within [`TOL`] (frequency and margin), and each core
/// crossing is an exact one (ill-posed ones included) to 10⁻⁶: none missing, none extra.
fn crossings(
    check: &mut FigureCheck,
    what: [&'static str; 2],
    name: &str,
    got: &[Crossing],
    exact: &Value,
    floor: f64,
) {
    let exact = exact.as_array().unwrap();
    let freq = |e: &Value| e["frequency"].as_f64().unwrap();
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs());
    for c in got {
        if !exact.iter().any(|e| near(freq(e), c.frequency)) {
            check
                .failures
                .push(format!("{name} {}: extra crossing {c:?}", what[0]));
        }
    }
    for e in exact {
        let ill = &e["ill_posed"];
        let nearest = got.iter().min_by(|a, b| {
            (a.frequency - freq(e))
                .abs()
                .total_cmp(&(b.frequency - freq(e)).abs())
        });
        match nearest {
            Some(c) if near(c.frequency, freq(e)) => {
                check.close(what[0], name, Some(c.frequency), Some(freq(e)), 0.0, ill);
                check.close(
                    what[1],
                    name,
                    Some(c.margin),
                    e["margin"].as_f64(),
                    floor,
                    ill,
                );
            }
            _ if !ill.is_null() => check.skipped += 1,
            _ => check
                .failures
                .push(format!("{name} {}: missing crossing {e}", what[0])),
        }
    }
}

#[test]
fn frequency_figures_agree_with_scipy_to_1e_10() {
    let data = fixture("exact_frequency.json");
    let systems = data["systems"].as_array().unwrap();
    assert!(systems.len() >= 200);
    let mut check = FigureCheck::new(TOL);
    // Every system in an optimised build (`cargo test --release`); in a debug one (the time
    // budget of `npm test`) every third, and `figures` (which also computes the time figures)
    // on every 24th.
    let (every, stride) = if cfg!(debug_assertions) {
        (3, 24)
    } else {
        (1, 1)
    };
    for (i, s) in systems.iter().enumerate().filter(|(i, _)| i % every == 0) {
        let name = s["name"].as_str().unwrap();
        let e = &s["exact"];
        let k = e["k"].as_f64().unwrap();
        let loop_tf = state_space(s, k);
        let plant = state_space(s, 1.0);
        let f = frequency_figures(&loop_tf).unwrap();
        let m = &f.margins;
        crossings(
            &mut check,
            ["gain crossing", "phase margin"],
            name,
            &m.gain_crossings,
            &e["gain_crossings"],
            1.0,
        );
        crossings(
            &mut check,
            ["phase crossing", "gain margin"],
            name,
            &m.phase_crossings,
            &e["phase_crossings"],
            0.0,
        );
        let (pm, gm) = (&e["phase_margin"], &e["gain_margin"]);
        check.figure("selected PM", name, m.phase_margin, pm, "margin", 1.0);
        check.figure("ω_gc", name, m.gain_crossover, pm, "frequency", 0.0);
        check.figure("selected GM", name, m.gain_margin, gm, "margin", 0.0);
        check.figure("ω_pc", name, m.phase_crossover, gm, "frequency", 0.0);
        // Bandwidth and resonance of G (K only scales |L|).
        let g = frequency_figures(&plant).unwrap();
        let (bw, r) = (&e["bandwidth"], &e["resonance"]);
        let (nu_r, peak) = (
            g.resonance.map(|r| r.frequency),
            g.resonance.map(|r| r.peak),
        );
        check.figure("bandwidth", name, g.bandwidth, bw, "frequency", 0.0);
        check.figure("ν_r", name, nu_r, r, "frequency", 0.0);
        check.figure("resonance peak", name, peak, r, "peak", 0.0);
        if i % stride != 0 {
            continue;
        }
        // The figures of L: ν_c in each definition (the displacement settles, so the primary
        // characteristic is the displacement), ν_r and the margins, through `figures`.
        for def in [
            CriticalFrequencyDef::PhaseCrossover,
            CriticalFrequencyDef::Bandwidth,
        ] {
            let defs = FigureDefinitions {
                critical_frequency: def,
                ..FigureDefinitions::default()
            };
            let fig = figures(&loop_tf, &defs).unwrap();
            let nu_c = fig.critical_frequency.value();
            match def {
                // A phase crossover at ω = 0 is no critical frequency.
                CriticalFrequencyDef::PhaseCrossover => {
                    let exact = gm["frequency"].as_f64().filter(|w| *w > 0.0);
                    check.close("figures ν_c", name, nu_c, exact, 0.0, &gm["ill_posed"]);
                }
                CriticalFrequencyDef::Bandwidth => {
                    check.figure("figures ν_c", name, nu_c, bw, "frequency", 0.0);
                }
            }
            let (nu_r, gain, phase) = (
                fig.resonance_frequency.value(),
                fig.gain_margin.value(),
                fig.phase_margin.value(),
            );
            check.figure("figures ν_r", name, nu_r, r, "frequency", 0.0);
            check.figure("figures GM", name, gain, gm, "margin", 0.0);
            check.figure("figures PM", name, phase, pm, "margin", 1.0);
        }
    }
    check.finish("frequency figures");
}
