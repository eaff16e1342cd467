//! Helpers shared by the integration tests: reading the committed reference fixtures and running
//! the `servodyn` binary. Each test crate uses a subset.
#![allow(dead_code)]

use std::io::Write;
use std::process::{Command, Stdio};

use num_complex::Complex64;
use serde_json::Value;

/// The committed fixture `tests/fixtures/<name>` (written by a script in tests/reference/).
pub fn fixture(name: &str) -> Value {
    let path = format!("{}/../tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A JSON array of numbers.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("expected an array of numbers, got {v}"))
        .iter()
        .map(|x| {
            x.as_f64()
                .unwrap_or_else(|| panic!("expected a number, got {x}"))
        })
        .collect()
}

/// A JSON array of `[re, im]` pairs.
pub fn roots(v: &Value) -> Vec<Complex64> {
    v.as_array()
        .unwrap_or_else(|| panic!("expected an array of [re, im], got {v}"))
        .iter()
        .map(|p| Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect()
}

/// Every expected root has a distinct computed root within max(`abs`, `rel`·|expected|): greedy
/// nearest matching, each computed root used once; `what` names the set in the message.
pub fn assert_same_roots(
    what: &str,
    got: &[Complex64],
    expected: &[Complex64],
    abs: f64,
    rel: f64,
) {
    assert_eq!(got.len(), expected.len(), "{what}: {got:?} vs {expected:?}");
    let mut free = got.to_vec();
    for e in expected {
        let (i, d) = free
            .iter()
            .enumerate()
            .map(|(i, g)| (i, (g - e).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            d <= abs.max(rel * e.norm()),
            "{what}: root {e} nearest {} at distance {d}",
            free[i]
        );
        free.remove(i);
    }
}

/// Every sample of `got` within `rel` of the largest magnitude of `reference` (a tolerance for a
/// whole response, which may pass through zero); `what` names the series in the message.
pub fn assert_samples_close(what: &str, got: &[f64], reference: &[f64], rel: f64) {
    let peak = reference
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-300);
    for (k, (g, r)) in got.iter().zip(reference).enumerate() {
        assert!(
            (g - r).abs() <= rel * peak,
            "{what}[{k}] = {g}, reference {r} (tolerance {rel:e} of the peak {peak})"
        );
    }
}

/// The closed loop's step responses z/r, u/r and z/d at the fixture case's times `t` against its
/// samples `z_r`, `u_r`, `z_d`, each within `rel` of that response's peak.
pub fn assert_loop_steps(
    name: &str,
    sys: &servodyn::control::loops::LoopSystems,
    case: &Value,
    rel: f64,
) {
    use servodyn::lti::time_response::step_response;
    let grid = servodyn::lti::time_grid::TimeGrid::from_times(&floats(&case["t"])).unwrap();
    for (key, ss) in [
        ("z_r", &sys.reference),
        ("u_r", &sys.command),
        ("z_d", sys.disturbance.as_ref().unwrap()),
    ] {
        let got = step_response(ss, grid).unwrap().y;
        assert_samples_close(&format!("{name} {key}"), &got, &floats(&case[key]), rel);
    }
}

/// The built `servodyn` started with `args` from the repository root, its three streams piped.
fn spawn(args: &[&str]) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_servodyn"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn servodyn")
}

/// Run the built `servodyn` with `args` and `stdin` from the repository root: exit code, stdout,
/// stderr.
pub fn servodyn(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = spawn(args);
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    let out = child.wait_with_output().expect("wait for servodyn");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("utf-8 stdout"),
        String::from_utf8(out.stderr).expect("utf-8 stderr"),
    )
}

/// What one `servodyn` run answered: the parsed JSON result, or the one-line refusal.
pub type Answer = Result<Value, String>;

/// Run `servodyn <command>` on `request` with a wall-clock limit of `limit`; a run still going
/// then is killed and reported as a hang (`Err("hang: …")`). Panics (exit 101, "panicked" on
/// stderr) are reported as `Err("panic: …")`, a refusal as `Err(line)` without the
/// `servodyn: ` prefix.
pub fn answer(command: &str, request: &str, limit: std::time::Duration) -> Answer {
    let mut child = spawn(&[command]);
    let mut stdin = child.stdin.take().expect("stdin");
    let body = request.to_string();
    // Pipes are written and drained from threads: a request or an answer larger than the pipe
    // buffer must not block the timer.
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(body.as_bytes());
    });
    let drain = |mut pipe: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("stdout")));
    let stderr = drain(Box::new(child.stderr.take().expect("stderr")));
    let start = std::time::Instant::now();
    let status = loop {
        match child.try_wait().expect("wait for servodyn") {
            Some(status) => break status,
            None if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("hang: {command} ran longer than {limit:?}"));
            }
            None => std::thread::sleep(std::time::Duration::from_millis(2)),
        }
    };
    let _ = writer.join();
    let stdout = stdout.join().expect("stdout reader");
    let stderr = stderr.join().expect("stderr reader");
    match status.code() {
        Some(0) => serde_json::from_str(&stdout).map_err(|e| format!("bad JSON output: {e}")),
        Some(1) => Err(stderr
            .trim_end_matches('\n')
            .strip_prefix("servodyn: ")
            .unwrap_or(&stderr)
            .to_string()),
        code => Err(format!("panic: exit {code:?}: {stderr}")),
    }
}

/// The first non-finite number (JSON `null` where a number was expected is how serde_json
/// prints NaN and ±∞) inside arrays of `v`, as a JSON path, if any. Only arrays that are
/// samples or complex pairs count — a `null` beside numbers in a pair `[re, im]` or in a list of
/// more than 8 — since short lists of optional values (`column_max`) hold `null` by design.
pub fn null_in_numbers(v: &Value, path: &str) -> Option<String> {
    match v {
        Value::Array(items) => {
            let numeric =
                (items.len() == 2 || items.len() > 8) && items.iter().any(Value::is_number);
            items.iter().enumerate().find_map(|(i, x)| {
                if numeric && x.is_null() {
                    Some(format!("{path}[{i}]"))
                } else {
                    null_in_numbers(x, &format!("{path}[{i}]"))
                }
            })
        }
        Value::Object(map) => map
            .iter()
            .find_map(|(k, x)| null_in_numbers(x, &format!("{path}.{k}"))),
        _ => None,
    }
}

/// The text of the SYNTHETIC example record `www/public/examples/<name>`.
pub fn example(name: &str) -> String {
    let path = format!(
        "{}/../www/public/examples/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `|value − truth| ≤ tol·truth`, not at a bound, for the fitted parameter `key` of `report`.
pub fn near(report: &servodyn::identify::FitReport, key: &str, truth: f64, tol: f64) {
    let p = report.parameters.iter().find(|p| p.key == key).unwrap();
    assert!(
        (p.value - truth).abs() <= tol * truth && !p.at_bound,
        "{key} = {} (σ = {:?}), generated with {truth}",
        p.value,
        p.standard_error
    );
}

/// A fixture's state-space system `{a, b, c, d}` with its output scaled by `k`.
pub fn state_space(s: &Value, k: f64) -> servodyn::lti::StateSpace {
    let rows: Vec<Vec<f64>> = s["a"].as_array().unwrap().iter().map(floats).collect();
    let n = rows.len();
    servodyn::lti::StateSpace::new(
        nalgebra::DMatrix::from_fn(n, n, |i, j| rows[i][j]),
        nalgebra::DVector::from_vec(floats(&s["b"])),
        nalgebra::RowDVector::from_vec(floats(&s["c"])) * k,
        s["d"].as_f64().unwrap() * k,
        0.0,
    )
    .unwrap()
}

/// Figures compared against exact references within a relative tolerance: the failures, the
/// counts, and the worst relative error per figure with where it occurred.
pub struct FigureCheck {
    pub tol: f64,
    pub failures: Vec<String>,
    pub compared: usize,
    pub skipped: usize,
    pub worst: std::collections::BTreeMap<&'static str, (f64, String)>,
}

impl FigureCheck {
    pub fn new(tol: f64) -> Self {
        Self {
            tol,
            failures: Vec::new(),
            compared: 0,
            skipped: 0,
            worst: Default::default(),
        }
    }

    /// `got` against `exact` (None: "does not exist") within `tol`·max(|exact|, `floor`), unless
    /// the generator marked it ill-posed (`ill` not null).
    pub fn close(
        &mut self,
        figure: &'static str,
        name: &str,
        got: Option<f64>,
        exact: Option<f64>,
        floor: f64,
        ill: &Value,
    ) {
        if !ill.is_null() {
            self.skipped += 1;
            return;
        }
        self.compared += 1;
        let rel = match (got, exact) {
            (Some(g), Some(e)) if g == e => 0.0,
            (Some(g), Some(e)) => (g - e).abs() / e.abs().max(floor),
            (None, None) => 0.0,
            _ => f64::INFINITY,
        };
        let worst = self.worst.entry(figure).or_insert((0.0, String::new()));
        if rel > worst.0 {
            *worst = (rel, name.to_string());
        }
        if rel.is_nan() || rel > self.tol {
            self.failures.push(format!(
                "{name} {figure}: {got:?} vs exact {exact:?} (rel {rel:.1e})"
            ));
        }
    }

    /// `got` against the fixture's figure `exact[key]`, skipped where `exact["ill_posed"]` is
    /// set. A figure the generator found absent is `null`, and so are its fields (serde_json
    /// indexes `null` to `null`): the core must then answer "none" too.
    pub fn figure(
        &mut self,
        figure: &'static str,
        name: &str,
        got: Option<f64>,
        exact: &Value,
        key: &str,
        floor: f64,
    ) {
        let ill = &exact["ill_posed"];
        self.close(figure, name, got, exact[key].as_f64(), floor, ill);
    }

    /// Print the counts and the worst error per figure (`what`: "figures", "frequency figures"),
    /// then fail with every figure off.
    pub fn finish(self, what: &str) {
        println!(
            "{} {what} compared, {} skipped as ill-posed; worst relative error per figure:",
            self.compared, self.skipped
        );
        for (figure, (rel, at)) in &self.worst {
            println!("  {figure:16} {rel:.1e} ({at})");
        }
        assert!(
            self.failures.is_empty(),
            "{} of {} figures off:\n{}",
            self.failures.len(),
            self.compared,
            self.failures.join("\n")
        );
    }
}
