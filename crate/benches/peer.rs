//! The peer benchmark's workloads W1–W8 (`peer/workloads.rs`; definitions and the
//! python-control/scipy timings in `tests/fixtures/peer/`), timed natively.
//!
//! - `cargo bench -p servodyn --bench peer`: criterion statistics of each workload.
//! - `SERVODYN_PEER_JSON=out.json cargo bench -p servodyn --bench peer`: the peer's own timing
//!   rule instead (3 warm-up calls, one estimate, then `max(20, ⌈3 s / estimate⌉)` calls capped
//!   at 2000, each timed alone; median, min, mean, max), with the CPU use of this process and of
//!   the rest of the machine during the repeats (from `/proc`), written as JSON with the peer's
//!   keys so that `scripts/peer-bench.mjs` (or the peer's `compare.py`) can form ratios.
//!   `SERVODYN_PEER_QUICK=1` makes it a smoke run (5 repeats, 0.3 s target; not for reporting).

#[allow(dead_code)] // shared with tests/peer_workloads.rs, which reads the rest
#[path = "peer/workloads.rs"]
mod workloads;

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use serde_json::{json, Value};
use servodyn::ode::Method;
use workloads::*;

/// The solvers standing in for scipy's `solve_ivp` methods, with the peer's key suffix.
const METHODS: [(&str, Method, &str); 3] = [
    (
        "RK45",
        Method::Dopri5,
        "Dormand–Prince 5(4), the same tableau as RK45",
    ),
    (
        "Radau",
        Method::Rodas4,
        "RODAS4 (Rosenbrock, analytic Jacobian), servodyn's stiff method",
    ),
    (
        "LSODA",
        Method::Auto,
        "Dopri5 switching to RODAS4 on stiffness, servodyn's automatic choice",
    ),
];

/// Everything the workloads need, built once (outside the timed region, as in the peer).
struct Inputs {
    grids: Grids,
    base: PneumaticLoop,
    w3: PoleZeroSystems,
    hydraulic: Hydraulic,
    areas: Vec<f64>,
    measured: Measured,
}

impl Inputs {
    fn new() -> Self {
        let built = || -> servodyn::Result<Self> {
            Ok(Self {
                grids: Grids::new()?,
                base: pneumatic_loop(&BASE)?,
                w3: PoleZeroSystems::load()?,
                hydraulic: Hydraulic::new()?,
                areas: w6_areas(),
                measured: Measured::load()?,
            })
        };
        built().unwrap_or_else(|e| panic!("peer workload inputs: {e}"))
    }
}

/// Panic with the workload's name on an error (a benchmark has no caller to report to).
fn ok<T>(what: &str, r: servodyn::Result<T>) -> T {
    r.unwrap_or_else(|e| panic!("{what}: {e}"))
}

/// The workloads as named closures: (peer key, what servodyn runs, the timed call).
type Workload<'a> = (String, String, Box<dyn Fn() + 'a>);

fn workloads(i: &Inputs) -> Vec<Workload<'_>> {
    let mut list: Vec<Workload> = vec![
        entry("W1", "step_response of Gv and Gz, 10,000 samples", || {
            black_box(ok("W1", w1(&i.base, &i.grids)));
        }),
        entry(
            "W1.control.step_response.PT2",
            "step_response of Gv",
            || {
                black_box(ok(
                    "W1",
                    servodyn::lti::time_response::step_response(&i.base.gv, i.grids.step),
                ));
            },
        ),
        entry(
            "W1.control.step_response.IT2",
            "step_response of Gz",
            || {
                black_box(ok(
                    "W1",
                    servodyn::lti::time_response::step_response(&i.base.gz, i.grids.step),
                ));
            },
        ),
        entry(
            "W2",
            "Bode of T, margins of L, Nyquist of L + count",
            || {
                black_box(ok("W2", w2(&i.base, &i.grids)));
            },
        ),
        entry(
            "W2.frequency_response",
            "frequency_response of T at 1000 w",
            || {
                black_box(ok(
                    "W2",
                    servodyn::lti::frequency_response::frequency_response(
                        &i.base.closed,
                        &i.grids.bode,
                    ),
                ));
            },
        ),
        entry("W2.stability_margins", "margins of L", || {
            black_box(ok("W2", servodyn::lti::margins::margins(&i.base.open)));
        }),
        entry(
            "W2.nyquist_response",
            "nyquist_response of L + encirclements",
            || {
                let r = ok(
                    "W2",
                    servodyn::lti::nyquist::nyquist_response(
                        &i.base.open,
                        &i.grids.nyquist,
                        servodyn::lti::nyquist::DEFAULT_INDENT_RADIUS,
                    ),
                );
                black_box(r.encirclements());
            },
        ),
        entry("W3", "poles and zeros of G10 (via ss), S10, LHMPD7", || {
            black_box(ok("W3", w3(&i.w3)));
        }),
        entry("W3.tf10", "poles and zeros of G10 (realised in ss)", || {
            let s = ok("W3", i.w3.tf10.to_state_space());
            black_box((ok("W3", s.poles()), ok("W3", s.zeros())));
        }),
        entry("W3.ss10", "poles and zeros of S10", || {
            black_box((ok("W3", i.w3.ss10.poles()), ok("W3", i.w3.ss10.zeros())));
        }),
        entry(
            "W3.lhmpd7",
            "poles and zeros of the linearised LHMPD",
            || {
                black_box((ok("W3", i.w3.lhmpd7.poles()), ok("W3", i.w3.lhmpd7.zeros())));
            },
        ),
    ];
    for (key, method, what) in METHODS {
        list.push(entry(&format!("W4.{key}"), what, move || {
            black_box(ok("W4", w4(&i.hydraulic, method)));
        }));
    }
    list.extend([
        entry("W5", "influence table, 9 systems", || {
            black_box(ok("W5", w5(&i.grids)));
        }),
        entry(
            "W6",
            "parametric_locus of feedback(300 Gz(A), 1), 500 A",
            || {
                black_box(ok("W6", w6(&i.areas)));
            },
        ),
        entry(
            "W7",
            "least_squares (Levenberg–Marquardt) fit of A, m, b_m, a_m",
            || {
                black_box(ok("W7", w7(&i.measured)));
            },
        ),
        entry(
            "W8",
            "front-panel refresh: build, W1, W2, poles/zeros of Gv, Gz, T",
            || {
                black_box(ok("W8", w8(&BASE, &i.grids)));
            },
        ),
    ]);
    list
}

fn entry<'a>(key: &str, what: &str, f: impl Fn() + 'a) -> Workload<'a> {
    (key.to_string(), what.to_string(), Box::new(f))
}

/// Criterion statistics of every workload (the slow ones with fewer samples).
fn criterion_benches(c: &mut Criterion) {
    let inputs = Inputs::new();
    let mut group = c.benchmark_group("peer");
    group.sample_size(20);
    for (key, _, run) in workloads(&inputs) {
        group.bench_function(key, |b| b.iter(&run));
    }
    group.finish();
}

/// Busy CPU-seconds of the machine (`/proc/stat`: user, nice, system, irq, softirq) and of this
/// process (`/proc/self/stat`: utime, stime), in clock ticks of 1/100 s (Linux's USER_HZ).
fn cpu_ticks() -> Option<(f64, f64)> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let f: Vec<f64> = stat
        .lines()
        .next()?
        .split_whitespace()
        .skip(1)
        .filter_map(|x| x.parse().ok())
        .collect();
    let own = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name `(…)`: state is field 3, utime 14, stime 15.
    let rest: Vec<f64> = own
        .rsplit_once(')')?
        .1
        .split_whitespace()
        .skip(11)
        .take(2)
        .filter_map(|x| x.parse().ok())
        .collect();
    Some((
        f.first()? + f.get(1)? + f.get(2)? + f.get(5)? + f.get(6)?,
        rest.first()? + rest.get(1)?,
    ))
}

fn loadavg() -> Value {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| {
            s.split_whitespace()
                .take(3)
                .filter_map(|x| x.parse::<f64>().ok())
                .collect::<Vec<_>>()
        })
        .map_or(Value::Null, |v| json!(v))
}

/// The peer's timing rule (PEER.md) for one callable.
fn time_peer(run: &dyn Fn(), quick: bool) -> Value {
    let (min_repeats, target_s, max_repeats, warmup) = if quick {
        (5, 0.3, 50, 2)
    } else {
        (20, 3.0, 2000, 3)
    };
    for _ in 0..warmup {
        run();
    }
    let t0 = Instant::now();
    run();
    let estimate = t0.elapsed().as_secs_f64();
    let n = ((target_s / estimate.max(1e-9)).ceil() as usize).clamp(min_repeats, max_repeats);
    let (wall0, cpu0) = (Instant::now(), cpu_ticks());
    let mut times: Vec<f64> = (0..n)
        .map(|_| {
            let t = Instant::now();
            run();
            t.elapsed().as_secs_f64()
        })
        .collect();
    let wall = wall0.elapsed().as_secs_f64();
    let cpu = match (cpu0, cpu_ticks()) {
        (Some((busy0, own0)), Some((busy1, own1))) => {
            let own = (own1 - own0) / 100.0;
            let other = ((busy1 - busy0) / 100.0 - own).max(0.0);
            json!({"wall_s": wall, "self_cores": own / wall, "other_cores": other / wall})
        }
        _ => Value::Null,
    };
    let mean = times.iter().sum::<f64>() / n as f64;
    times.sort_by(f64::total_cmp);
    let median = if n % 2 == 1 {
        times[n / 2]
    } else {
        0.5 * (times[n / 2 - 1] + times[n / 2])
    };
    json!({
        "median_s": median, "min_s": times[0], "mean_s": mean, "max_s": times[n - 1],
        "repeats": n, "warmup": warmup, "cpu_during_timing": cpu,
    })
}

/// Work counts a reader compares with the peer's (ODE steps and evaluations, fit iterations).
fn counts(key: &str, i: &Inputs) -> Value {
    if let Some((_, method, _)) = METHODS.iter().find(|(k, ..)| key == format!("W4.{k}")) {
        let s = ok("W4", w4(&i.hydraulic, *method)).stats;
        return json!({
            "rhs_evaluations": s.rhs_evaluations, "jacobian_evaluations": s.jacobian_evaluations,
            "lu_decompositions": s.lu_decompositions, "steps_accepted": s.steps_accepted,
            "steps_rejected": s.steps_rejected, "method_used": format!("{:?}", s.method_used),
        });
    }
    if key == "W7" {
        let (fit, calls) = ok("W7", w7(&i.measured));
        return json!({
            "termination": format!("{:?}", fit.termination), "evaluations": fit.evaluations,
            "jacobian_evaluations": fit.jacobian_evaluations, "residual_calls_total": calls,
            "cost": fit.cost, "x": fit.x,
        });
    }
    Value::Null
}

/// Time every workload by the peer's rule and write the JSON to `path`.
fn peer_json(path: &str, quick: bool) {
    let inputs = Inputs::new();
    let started = Instant::now();
    let mut out = serde_json::Map::new();
    let mut meta = json!({
        "implementation": "servodyn (native, release)",
        "version": env!("CARGO_PKG_VERSION"),
        "target": format!("{}-{}", std::env::consts::ARCH, std::env::consts::OS),
        "timer": "std::time::Instant; back-to-back calls after warm-up",
        "repeats_rule": "max(20, ceil(3 s / one-call estimate)), capped at 2000; warmup 3 (PEER.md)",
        "quick": quick,
        "loadavg_start": loadavg(),
    });
    for (key, what, run) in workloads(&inputs) {
        let mut entry = time_peer(&run, quick);
        entry["description"] = json!(what);
        let c = counts(&key, &inputs);
        if key == "W7" {
            let calls = c["residual_calls_total"].as_f64().unwrap_or(f64::NAN);
            entry["time_per_residual_call_s"] =
                json!(entry["median_s"].as_f64().unwrap_or(f64::NAN) / calls);
        }
        if !c.is_null() {
            entry["check"] = c;
        }
        let cores = &entry["cpu_during_timing"];
        eprintln!(
            "{key:34} median {:10.4} ms  min {:10.4} ms  n={:5}  other {:.2} cores",
            entry["median_s"].as_f64().unwrap_or(f64::NAN) * 1e3,
            entry["min_s"].as_f64().unwrap_or(f64::NAN) * 1e3,
            entry["repeats"],
            cores["other_cores"].as_f64().unwrap_or(f64::NAN),
        );
        out.insert(key, entry);
    }
    meta["loadavg_end"] = loadavg();
    meta["total_wall_s"] = json!(started.elapsed().as_secs_f64());
    let mut all = serde_json::Map::new();
    all.insert("_meta".into(), meta);
    all.extend(out);
    let text = serde_json::to_string_pretty(&Value::Object(all)).unwrap_or_default();
    std::fs::write(path, text + "\n").unwrap_or_else(|e| panic!("{path}: {e}"));
}

fn main() {
    if let Ok(path) = std::env::var("SERVODYN_PEER_JSON") {
        peer_json(&path, std::env::var_os("SERVODYN_PEER_QUICK").is_some());
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    criterion_benches(&mut c);
    c.final_summary();
}
