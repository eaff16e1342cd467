//! LHMPD: 0.5 s simulation of a 0.06 A current step from rest, rtol 1e-6, atol 1e-9 — the same
//! problem scipy's solve_ivp RK45 and Radau are timed on in tests/fixtures/hydraulic.json
//! (written by tests/reference/gen_hydraulic_fixtures.py). Prints the ratio of the median
//! wall-clock times next to criterion's own statistics.

use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use servodyn::models::hydraulic::{rest_state, simulate, HydraulicParams, Lhmpd};
use servodyn::models::input::InputSignal;
use servodyn::ode::{Method, Options};

const METHODS: [Method; 3] = [Method::Dopri5, Method::Rodas4, Method::Auto];

fn run(model: &Lhmpd, p: &HydraulicParams, method: Method) -> f64 {
    let o = Options {
        method,
        rtol: 1e-6,
        atol: 1e-9,
        n_output: 501,
        ..Options::default()
    };
    match simulate(model, &rest_state(p), 0.5, &o) {
        Ok(r) => r.velocity[500],
        Err(e) => panic!("benchmark simulation failed: {e}"),
    }
}

/// scipy's median times (s) from the fixture: (RK45, Radau).
fn scipy_times() -> Option<(f64, f64)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/hydraulic.json"
    );
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    let t = &v["timing"];
    Some((
        t["rk45"]["median_s"].as_f64()?,
        t["radau"]["median_s"].as_f64()?,
    ))
}

fn bench(c: &mut Criterion) {
    let p = HydraulicParams::default();
    let step = InputSignal::Step {
        base: 0.0,
        amplitude: 0.06,
        t_start: 0.0,
    };
    let model = match Lhmpd::new(p.clone(), step) {
        Ok(m) => m,
        Err(e) => panic!("model: {e}"),
    };
    let mut group = c.benchmark_group("lhmpd_step_0.5s_rtol1e-6");
    for m in METHODS {
        group.bench_function(format!("{m:?}"), |b| b.iter(|| run(&model, &p, m)));
    }
    group.finish();

    if let Some((rk45, radau)) = scipy_times() {
        println!(
            "\nratio to scipy solve_ivp (median of 21 runs here; scipy medians from the fixture)"
        );
        for m in METHODS {
            let mut times: Vec<f64> = (0..21)
                .map(|_| {
                    let t0 = Instant::now();
                    std::hint::black_box(run(&model, &p, m));
                    t0.elapsed().as_secs_f64()
                })
                .collect();
            times.sort_by(f64::total_cmp);
            let ours = times[10];
            println!(
                "{m:?}: {:.3} ms; scipy RK45 {:.1} ms is {:.0}× slower, Radau {:.1} ms is {:.0}× slower",
                ours * 1e3,
                rk45 * 1e3,
                rk45 / ours,
                radau * 1e3,
                radau / ours
            );
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
