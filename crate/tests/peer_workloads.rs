//! The peer benchmark's workloads W1–W8 (`benches/peer/workloads.rs`, timed by `benches/peer.rs`)
//! reproduce the check values of the peer's reference run (`tests/fixtures/peer/results/`,
//! python-control 0.10.2 / scipy 1.17.1), so a ratio of times compares the same work.
//! Tolerances are stated per value: relative 1e-9 where both sides compute the same quantity
//! in closed form or by exact discretisation, looser where the algorithms differ (iterative
//! crossover refinement, adaptive ODE steps, a fit whose a_m is nearly unidentifiable).

#[path = "../benches/peer/workloads.rs"]
#[allow(dead_code)]
mod workloads;

use num_complex::Complex64;
use serde_json::Value;
use servodyn::ode::Method;
use servodyn::optimize::Termination;
use workloads::*;

fn num(v: &Value) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("reference value is not a number: {v}"))
}

fn close(what: &str, got: f64, want: f64, rel: f64, abs: f64) {
    assert!(
        (got - want).abs() <= abs + rel * want.abs(),
        "{what}: got {got:.15e}, peer {want:.15e} (rel {rel:e}, abs {abs:e})"
    );
}

/// `numpy.interp` of the samples `y` on `t` at `at`.
fn interp(t: &[f64], y: &[f64], at: f64) -> f64 {
    let k = t.partition_point(|v| *v <= at).clamp(1, t.len() - 1);
    let f = (at - t[k - 1]) / (t[k] - t[k - 1]);
    y[k - 1] + f * (y[k] - y[k - 1])
}

/// Every reference `[re, im]` has a computed root within `rel·max(1, |root|max)`, and the counts
/// agree.
fn same_roots(what: &str, got: &[Complex64], want: &Value, rel: f64) {
    let want: Vec<Complex64> = want
        .as_array()
        .unwrap_or_else(|| panic!("{what}: not a list"))
        .iter()
        .map(|p| Complex64::new(num(&p[0]), num(&p[1])))
        .collect();
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs peer {want:?}");
    let scale = want.iter().map(|p| p.norm()).fold(1.0, f64::max);
    for w in &want {
        let nearest = got
            .iter()
            .map(|g| (g - w).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest <= rel * scale,
            "{what}: peer root {w} is {nearest:e} from the nearest of {got:?}"
        );
    }
}

fn time_samples(check: &Value, t: &[f64], y: &[f64], what: &str) {
    for (at, want) in check.as_object().expect("samples") {
        let at: f64 = at.parse().expect("sample time");
        close(
            &format!("{what}({at})"),
            interp(t, y, at),
            num(want),
            1e-10,
            1e-15,
        );
    }
}

#[test]
fn w1_step_responses_match_the_peer() {
    let r = reference().unwrap();
    let grids = Grids::new().unwrap();
    let (v, z) = w1(&pneumatic_loop(&BASE).unwrap(), &grids).unwrap();
    let check = &r["W1"]["check"];
    time_samples(&check["Gv_y"], &v.t, &v.y, "Gv y");
    time_samples(&check["Gz_y"], &z.t, &z.y, "Gz y");
    let max = v.y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    close("max Gv y", max, num(&check["Gv_max"]), 1e-10, 0.0);
}

#[test]
fn w2_frequency_analysis_matches_the_peer() {
    let r = reference().unwrap();
    let grids = Grids::new().unwrap();
    let sys = pneumatic_loop(&BASE).unwrap();
    assert_eq!(sys.closed.order(), 6);
    let out = w2(&sys, &grids).unwrap();
    let check = &r["W2"]["check"];
    for (w, pair) in check["bode"].as_object().unwrap() {
        let w: f64 = w.parse().unwrap();
        let k = grids
            .bode
            .iter()
            .position(|x| (x / w - 1.0).abs() < 1e-5)
            .unwrap();
        close(
            &format!("|T({w})|"),
            out.bode.mag[k],
            num(&pair[0]),
            1e-9,
            0.0,
        );
        close(
            &format!("∠T({w})"),
            out.bode.phase_deg[k],
            num(&pair[1]),
            0.0,
            1e-7,
        );
    }
    let (m, want) = (&out.margins, &check["margins"]);
    close(
        "GM",
        m.gain_margin.unwrap(),
        num(&want["gain_margin"]),
        1e-7,
        0.0,
    );
    close(
        "PM",
        m.phase_margin.unwrap(),
        num(&want["phase_margin_deg"]),
        0.0,
        1e-6,
    );
    close(
        "w_pc",
        m.phase_crossover.unwrap(),
        num(&want["w_phase_crossover"]),
        1e-7,
        0.0,
    );
    close(
        "w_gc",
        m.gain_crossover.unwrap(),
        num(&want["w_gain_crossover"]),
        1e-7,
        0.0,
    );
    assert_eq!(out.encirclements, check["nyquist_count"].as_i64().unwrap());
    // The contour starts at s = 1e-4, as the peer's indented ω = 0 point does.
    assert_eq!((out.nyquist.s_re[0], out.nyquist.s_im[0]), (1e-4, 0.0));
    same_roots(
        "T poles",
        &sys.closed.poles().unwrap(),
        &check["closed_loop_poles"],
        1e-10,
    );
}

#[test]
fn w3_poles_and_zeros_match_the_peer() {
    let r = reference().unwrap();
    let check = &r["W3"]["check"];
    let [tf10, ss10, lhmpd7] = w3(&PoleZeroSystems::load().unwrap()).unwrap();
    same_roots("G10 poles", &tf10.0, &check["tf10_poles"], 1e-10);
    same_roots("G10 zeros", &tf10.1, &check["tf10_zeros"], 1e-9);
    same_roots("S10 poles", &ss10.0, &check["tf10_poles"], 1e-10);
    same_roots("S10 zeros", &ss10.1, &check["ss10_zeros"], 1e-9);
    same_roots("LHMPD poles", &lhmpd7.0, &check["lhmpd7_poles"], 1e-9);
    same_roots("LHMPD zeros", &lhmpd7.1, &check["lhmpd7_zeros"], 1e-9);
}

#[test]
fn w4_hydraulic_simulation_matches_the_peer() {
    let r = reference().unwrap();
    let h = Hydraulic::new().unwrap();
    close("p_s0", h.x0[4], 0.994265, 1e-6, 0.0);
    for (method, key) in [
        (Method::Dopri5, "W4.RK45"),
        (Method::Rodas4, "W4.Radau"),
        (Method::Auto, "W4.LSODA"),
    ] {
        let out = w4(&h, method).unwrap();
        assert_eq!(out.t.len(), 2001);
        // scipy's RK45, Radau and LSODA differ by up to 1.6e-6 (relative) on z among themselves.
        let check = &r[key]["check"];
        for (at, want) in check["z"].as_object().unwrap() {
            let at: f64 = at.parse().unwrap();
            let z = interp(&out.t, &out.displacement, at);
            close(&format!("{key} z({at})"), z, num(want), 2e-6, 1e-9);
        }
        let end = &check["X_end"];
        close(
            &format!("{key} y end"),
            out.spool_position[2000],
            num(&end["y"]),
            1e-6,
            0.0,
        );
        close(
            &format!("{key} p_s end"),
            out.pressure[2000],
            num(&end["p_s"]),
            1e-4,
            0.0,
        );
        close(
            &format!("{key} ż end"),
            out.velocity[2000],
            num(&end["zdot"]),
            1e-4,
            0.0,
        );
    }
}

#[test]
fn w5_influence_table_matches_the_peer() {
    let r = reference().unwrap();
    let check = &r["W5"]["check"];
    let table = w5(&Grids::new().unwrap()).unwrap();
    let rows = check["rows"].as_array().unwrap();
    assert_eq!(table.rows.len(), rows.len());
    // Step figures are sample times and sample values: exact to round-off.
    let tolerances = [1e-12, 1e-12, 1e-9, 1e-10, 1e-12, 1e-7, 1e-7, 1e-7];
    for (row, want) in table.rows.iter().zip(rows) {
        for ((name, got), rel) in W5_FIGURES.iter().zip(row.figures()).zip(tolerances) {
            let what = format!("{} = {} {name}", want["param"], want["value"]);
            close(&what, got.unwrap(), num(&want[*name]), rel, 1e-12);
        }
        let peak = row.bode.mag.iter().copied().fold(0.0, f64::max);
        close("max |Gz|", peak, num(&want["mag_max"]), 1e-9, 0.0);
        close(
            "phase end",
            row.bode.phase_deg[999],
            num(&want["phase_end"]),
            0.0,
            1e-7,
        );
    }
    for ((key, _), coefficients) in W5_SWEEPS.iter().zip(&table.coefficients) {
        for (label, cells) in ["first_to_second", "first_to_last"]
            .iter()
            .zip(coefficients)
        {
            let want = &check["coefficients"][format!("{key}.{label}")];
            for (name, got) in W5_FIGURES.iter().zip(cells) {
                let what = format!("C {key}.{label} {name}");
                close(&what, got.unwrap(), num(&want[*name]), 1e-6, 1e-9);
            }
        }
    }
}

#[test]
fn w6_parametric_locus_matches_the_peer() {
    let r = reference().unwrap();
    let check = &r["W6"]["check"];
    let areas = w6_areas();
    let locus = w6(&areas).unwrap();
    assert_eq!(locus.values.len(), 500, "no refinement points are needed");
    for (k, key) in [(0, "A=40"), (249, "A=69.9399"), (499, "A=100")] {
        let poles: Vec<Complex64> = locus
            .branches
            .iter()
            .map(|b| Complex64::new(b[k][0], b[k][1]))
            .collect();
        same_roots(key, &poles, &check[key], 1e-10);
    }
    let max_re = locus
        .branches
        .iter()
        .flatten()
        .map(|p| p[0])
        .fold(f64::NEG_INFINITY, f64::max);
    close("max Re", max_re, num(&check["max_real_part"]), 1e-10, 0.0);
}

#[test]
fn w7_fit_matches_the_peer() {
    let r = reference().unwrap();
    let check = &r["W7"]["check"];
    let (fit, calls) = w7(&Measured::load().unwrap()).unwrap();
    assert!(fit.termination.converged(), "{:?}", fit.termination);
    assert_ne!(fit.termination, Termination::Cancelled);
    // Both optimisers stop in the same nearly flat valley (cond(J) ≈ 2e7): a velocity step
    // identifies only K = A/a0, a2/a0 and a1/a0 (PEER.md), so those and the cost must agree;
    // the parameters themselves may slide along the valley.
    close("cost", fit.cost, num(&check["cost"]), 1e-7, 0.0);
    let x = &check["x"];
    let peer = [num(&x["A"]), num(&x["m"]), num(&x["b_m"]), num(&x["a_m"])];
    let combinations = |x: &[f64]| {
        let c = 500.0 / 1.4;
        let a0 = x[0] * x[0] + x[3] * x[2];
        [x[0] / a0, c * x[1] / a0, (c * x[2] + x[1] * x[3]) / a0]
    };
    for (name, (got, want)) in ["A/a0", "a2/a0", "a1/a0"]
        .iter()
        .zip(combinations(&fit.x).into_iter().zip(combinations(&peer)))
    {
        close(name, got, want, 1e-4, 0.0);
    }
    assert!(
        calls >= fit.evaluations + 4,
        "Jacobian points are counted as residual calls"
    );
}

#[test]
fn w8_front_panel_refresh_matches_the_peer() {
    let r = reference().unwrap();
    let check = &r["W8"]["check"];
    let out = w8(&BASE, &Grids::new().unwrap()).unwrap();
    close(
        "Gv end",
        *out.steps.0.y.last().unwrap(),
        num(&check["Gv_end"]),
        1e-10,
        0.0,
    );
    close(
        "Gz end",
        *out.steps.1.y.last().unwrap(),
        num(&check["Gz_end"]),
        1e-10,
        0.0,
    );
    let m = &out.frequency.margins;
    close("gm", m.gain_margin.unwrap(), num(&check["gm"]), 1e-7, 0.0);
    close("pm", m.phase_margin.unwrap(), num(&check["pm"]), 0.0, 1e-6);
    assert_eq!(
        out.frequency.encirclements,
        check["nyquist_count"].as_i64().unwrap()
    );
    same_roots("T poles", &out.poles_zeros[2].0, &check["T_poles"], 1e-10);
    // Gv and Gz have no finite zeros, T has the controller's two.
    assert_eq!(
        out.poles_zeros
            .iter()
            .map(|(p, z)| (p.len(), z.len()))
            .collect::<Vec<_>>(),
        [(2, 0), (3, 0), (6, 2)]
    );
}
