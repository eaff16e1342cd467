//! Speed of the LTI core on the three workloads (targets: each < 1 ms in WebAssembly):
//! a 10,000-sample step response of a 3-state system, Bode data at 1,000 frequencies of a
//! 6-state loop, and the poles of a 10-state system.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use servodyn::lti::frequency_response::{frequency_response, log_frequencies};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::time_response::step_response;
use servodyn::lti::{series, StateSpace, TransferFunction};

fn tf(num: &[f64], den: &[f64]) -> StateSpace {
    TransferFunction::new(num, den, 0.0)
        .and_then(|g| g.to_state_space())
        .expect("benchmark system")
}

fn benches(c: &mut Criterion) {
    let plant3 = tf(&[60.0], &[35.7, 464.3, 3600.6, 100.0]);
    let grid = TimeGrid::from_end(2.0, 10_000).expect("grid");
    c.bench_function("step_3_states_10000_samples", |b| {
        b.iter(|| step_response(black_box(&plant3), grid).expect("step"))
    });

    // PID-like controller (2 states) in series with a 4-state plant: a 6-state loop.
    let controller = tf(&[2.4, 8.2, 4.0], &[0.05, 1.0, 0.0]);
    let plant4 = tf(&[1.0], &[1.0, 1.06, 3.8, 12.2, 4.0]);
    let loop6 = series(&controller, &plant4).expect("loop");
    let w = log_frequencies(1e-2, 1e3, 1000).expect("w");
    c.bench_function("bode_6_states_1000_frequencies", |b| {
        b.iter(|| frequency_response(black_box(&loop6), black_box(&w)).expect("bode"))
    });

    let den10: Vec<f64> = (0..=10).map(|k| 1.0 + k as f64 * 0.5).collect();
    let sys10 = tf(&[1.0], &den10);
    c.bench_function("poles_10_states", |b| {
        b.iter(|| black_box(&sys10).poles().expect("poles"))
    });
}

criterion_group!(lti, benches);
criterion_main!(lti);
