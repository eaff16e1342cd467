//! Time simulation of the LPM: the free response against the python-control step samples of
//! tests/fixtures/lpm.json, and the inelastic end stops.

mod support;

use support::floats;

use serde_json::Value;
use servodyn::models::input::InputSignal;
use servodyn::models::pneumatic::Lpm;

fn fixture() -> Value {
    support::fixture("lpm.json")
}

fn model(set: &Value, force: f64) -> Lpm {
    let p = |k: &str| set["params"][k].as_f64().unwrap();
    Lpm {
        area: p("A"),
        volume: p("V"),
        mass: p("m"),
        damping: p("b_m"),
        leakage: p("a_m"),
        chi: p("chi"),
        pressure: p("p"),
        force,
        stroke: 40.0,
    }
}

fn step(q: f64) -> InputSignal {
    InputSignal::Step {
        base: 0.0,
        amplitude: q,
        t_start: 0.0,
    }
}

#[test]
fn free_flow_step_matches_the_linear_step_response() {
    // With F = 0 the piston leaves the lower stop at once and never returns within the fixture's
    // horizon, so the run is the linear step response of z/Q, v/Q, a/Q to Q0 = 50 cm³/s.
    for set in fixture()["sets"].as_array().unwrap() {
        let step_data = &set["step"];
        let t = floats(&step_data["t"]);
        let dt = t[1] - t[0];
        let lpm = model(set, 0.0);
        let r = lpm
            .simulate(&step(step_data["Q0"].as_f64().unwrap()), t[t.len() - 1], dt)
            .unwrap();
        assert_eq!(r.t.len(), t.len());
        for (key, got) in [
            ("z", &r.displacement),
            ("v", &r.velocity),
            ("a", &r.acceleration),
        ] {
            let want = floats(&step_data[key]);
            let scale = want.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
            for i in 0..t.len() {
                // RK4 at h ≤ 0.02/|λ|: observed ≤ 2e-9 of the scale (acceleration; z ≈ 2e-12).
                assert!(
                    (got[i] - want[i]).abs() <= 1e-8 * scale,
                    "{} {key} at t={}: {} vs {}",
                    set["name"],
                    t[i],
                    got[i],
                    want[i]
                );
            }
        }
        assert!(r.stops.is_empty());
    }
}

#[test]
fn steady_velocity_and_breakaway_under_load() {
    let lpm = Lpm {
        force: 30.0,
        ..Lpm::default()
    };
    let q = 100.0;
    let r = lpm.simulate(&step(q), 10.0, 0.001).unwrap();
    // Resting on the stop, c·Δp' = Q − a_m·Δp: the piston breaks away when A·Δp = F, at
    // t* = −(c/a_m)·ln(1 − a_m·F/(A·Q)).
    let c = lpm.capacitance();
    let t_star = -(c / lpm.leakage) * (1.0 - lpm.leakage * lpm.force / (lpm.area * q)).ln();
    for (i, t) in r.t.iter().enumerate() {
        if *t <= t_star {
            assert_eq!(
                (r.displacement[i], r.velocity[i], r.acceleration[i]),
                (0.0, 0.0, 0.0),
                "t={t}"
            );
        } else if *t > t_star + 0.01 {
            assert!(r.displacement[i] > 0.0, "t={t}");
        }
    }
    // Free steady state: v = (Q − a_m·F/A)/(A + a_m·b_m/A).
    let (a, am, bm) = (lpm.area, lpm.leakage, lpm.damping);
    let v_inf = (q - am * lpm.force / a) / (a + am * bm / a);
    let v_end = *r.velocity.last().unwrap();
    assert!((v_end - v_inf).abs() < 1e-6 * v_inf, "{v_end} vs {v_inf}");
}

#[test]
fn end_stops_hold_the_piston_in_the_stroke() {
    let lpm = Lpm::default(); // stroke 30 cm, F = 10 daN
                              // Movement cycle without dwell: out-stroke at 100 cm³/s for 25 s (reaches the upper stop
                              // after ≈ 18 s), at once the return at −100 cm³/s for 25 s (back on the lower stop), rest.
    let cycle = InputSignal::Cycle {
        base: 0.0,
        amplitude: 100.0,
        t_start: 0.0,
        stroke_time: 25.0,
        dwell: 0.0,
        return_time: 25.0,
    };
    let r = lpm.simulate(&cycle, 60.0, 0.01).unwrap();
    for i in 0..r.t.len() {
        assert!(
            (0.0..=lpm.stroke).contains(&r.displacement[i]),
            "z = {} at {}",
            r.displacement[i],
            r.t[i]
        );
        assert!(r.pressure[i].is_finite() && r.acceleration[i].is_finite());
    }
    assert_eq!(r.stops.len(), 2, "{:?}", r.stops);
    let (up, down) = (r.stops[0], r.stops[1]);
    assert_eq!(up.position, lpm.stroke);
    assert!(up.time > 15.0 && up.time < 25.0 && up.impact_velocity > 1.0);
    assert_eq!(down.position, 0.0);
    assert!(down.time > 25.0 && down.time < 50.0 && down.impact_velocity < -1.0);
    // Resting on the upper stop between the impact and the reversal: z = stroke, ż = z̈ = 0.
    for i in 0..r.t.len() {
        if r.t[i] > up.time + 0.01 && r.t[i] < 25.0 {
            assert_eq!(
                (r.displacement[i], r.velocity[i], r.acceleration[i]),
                (lpm.stroke, 0.0, 0.0)
            );
        }
        if r.t[i] > down.time + 0.01 {
            assert_eq!(r.displacement[i], 0.0);
        }
    }
    // The chamber keeps filling on the stop: Δp tends to Q/a_m ≈ 222 daN/cm² (leakage only).
    let k = r.t.iter().position(|t| *t >= 24.99).unwrap();
    assert!(r.pressure[k] > 10.0);
}

#[test]
fn bad_horizons_are_rejected() {
    let lpm = Lpm::default();
    let err = lpm.simulate(&step(50.0), 0.0, 0.01).unwrap_err();
    assert!(err.to_string().contains("t_end"), "{err}");
    let err = lpm.simulate(&step(50.0), 1.0, 2.0).unwrap_err();
    assert!(err.to_string().contains("dt"), "{err}");
    let err = lpm.simulate(&step(50.0), 1.0, f64::NAN).unwrap_err();
    assert!(err.to_string().contains("dt"), "{err}");
    let err = lpm.simulate(&step(150.0), 1.0, 0.01).unwrap_err();
    assert!(err.to_string().contains("input.amplitude") && err.to_string().contains("100"));
}

#[test]
fn ramp_and_pulse_inputs_are_followed() {
    let lpm = Lpm {
        force: 0.0,
        ..Lpm::default()
    };
    // A pulse of 100 cm³/s for 2 s: the piston moves out, then creeps to rest (the leakage
    // a_m empties the chamber); it never leaves [0, stroke].
    let pulse = InputSignal::Pulse {
        base: 0.0,
        amplitude: 100.0,
        t_start: 0.5,
        width: 2.0,
    };
    let r = lpm.simulate(&pulse, 20.0, 0.005).unwrap();
    let at = |t: f64| r.t.iter().position(|x| *x >= t - 1e-9).unwrap();
    assert_eq!(r.displacement[at(0.5)], 0.0);
    assert!(r.displacement[at(2.5)] > 2.0 && r.displacement[at(2.5)] < 100.0 * 2.0 / lpm.area);
    assert!(r.velocity[at(20.0)].abs() < 1e-3 && r.flow[at(10.0)] == 0.0);
    // A ramp to 60 cm³/s over 4 s: the velocity follows with the IT2's lag and ends at the
    // steady value Q·A/(A² + a_m·b_m).
    let ramp = InputSignal::Ramp {
        base: 0.0,
        amplitude: 60.0,
        t_start: 0.0,
        rise_time: 4.0,
    };
    let r = lpm.simulate(&ramp, 8.0, 0.01).unwrap();
    let v_inf = 60.0 * lpm.area / (lpm.area * lpm.area + lpm.leakage * lpm.damping);
    assert!((r.velocity.last().unwrap() - v_inf).abs() < 1e-6 * v_inf);
    assert!((r.flow[200] - 30.0).abs() < 1e-12 && r.t[200] == 2.0);
}
