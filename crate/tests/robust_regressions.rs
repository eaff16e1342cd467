//! Issue 15, case by case: each request the hostile-user fuzzing found hanging, refused although
//! valid, accepted although invalid, or refused without naming its field, run through the
//! `servodyn` binary with a time limit. A refusal must be one line naming the field.

mod support;

use std::time::Duration;

use num_complex::Complex64;
use serde_json::Value;
use support::{answer, null_in_numbers, roots, Answer};

/// Far above any of these requests' run time (tens of ms in release), far below a hang.
const LIMIT: Duration = Duration::from_secs(20);

fn run(command: &str, request: &str) -> Answer {
    answer(command, request, LIMIT)
}

/// The request is answered, with no NaN or infinity (printed as null) among its numbers.
fn ok(command: &str, request: &str) -> Value {
    let v = run(command, request).unwrap_or_else(|e| panic!("{command} {request}: {e}"));
    assert_eq!(null_in_numbers(&v, ""), None, "{command} {request}");
    v
}

/// The numbers of a JSON array (every element a number).
fn numbers(v: &Value) -> Vec<f64> {
    let items = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    items.iter().map(|x| x.as_f64().unwrap()).collect()
}

/// The request is refused with one line containing each of `words`.
fn refused(command: &str, request: &str, words: &[&str]) -> String {
    let e = run(command, request).expect_err(request);
    assert!(
        !e.starts_with("hang") && !e.starts_with("panic"),
        "{request}: {e}"
    );
    assert!(!e.contains('\n'), "{request}: more than one line: {e}");
    for w in words {
        assert!(e.contains(w), "{request}: «{e}» should mention «{w}»");
    }
    e
}

// --- Hangs ------------------------------------------------------------------------------------

#[test]
fn coefficients_beyond_the_float_range_are_refused_not_balanced_forever() {
    for den in ["[1e-310,1,1]", "[5e-324,0.4,4]"] {
        let e = refused(
            "analyze",
            &format!(r#"{{"tf":{{"num":[1],"den":{den}}}}}"#),
            &["den[1]/den[0]"],
        );
        assert!(e.len() < 200, "short numbers: {e}");
    }
}

#[test]
fn overflowing_balancing_sums_end() {
    // Poles −1e308 and the roots of s² + s + 1 (the 1e308 terms dominate): finite and answered,
    // or refused in one line; never a hang.
    match run(
        "analyze",
        r#"{"tf":{"num":[1],"den":[1,1e308,1e308,1e308]}}"#,
    ) {
        Ok(v) => assert_eq!(null_in_numbers(&v, ""), None),
        Err(e) => assert!(
            !e.starts_with("hang") && !e.contains('\n') && e.len() < 200,
            "{e}"
        ),
    }
    let v = ok(
        "locus",
        r#"{"system":{"tf":{"num":[1],"den":[1,3,2]}},"parameter":"den[0]","values":{"kind":"list","values":[1,-1e308]}}"#,
    );
    assert!(v["locus"]["values"].as_array().unwrap().len() >= 2);
}

/// 1/(1e-308·s + 1): a stable first-order lag with its pole at −1e308 rad/s, i.e. a gain of 1 at
/// every practical frequency and a step that has settled within 1e-307 s. Three overflows made it
/// "|G| is 0 or infinite at w[0]" and "the response overflows (unstable)": the balancing divided
/// the diagonal −1e308 before multiplying it back (−∞), the zero reduction squared the balanced
/// B = 2^512, and nalgebra's matrix exponential formed powers of A·dt = −1e308·dt. The same
/// answers (to rounding) as the ordinary lag 1/(τs + 1) evaluated where ωτ and t/τ are the same.
#[test]
fn a_pole_at_minus_1e308_is_a_first_order_lag() {
    let v = ok(
        "analyze",
        r#"{"tf":{"num":[1],"den":[1e-308,1]},"w":[1,10,1e300],"t_end":2,"n":3}"#,
    );
    assert_eq!(v["poles"][0][0].as_f64(), Some(-1e308));
    assert_eq!(v["stable"], true);
    assert!(
        (v["dcgain"].as_f64().unwrap() - 1.0).abs() < 1e-15,
        "{}",
        v["dcgain"]
    );
    // |G(jω)| = 1/√(1 + (ωτ)²): 0 dB (to rounding) at 1 and 10 rad/s, −10·log10(1 + 1e-16)
    // at 1e300 rad/s (ωτ = 1e-8), phase −atan(ωτ).
    let db: Vec<f64> = numbers(&v["bode"]["mag_db"]);
    assert!(db.iter().all(|x| x.abs() < 1e-12), "{db:?}");
    let phase = v["bode"]["phase_deg"][2].as_f64().unwrap();
    assert!((phase + 1e-8f64.to_degrees()).abs() < 1e-12, "{phase}");
    // The step on [0, 2] s: 0, then 1 (settled after 1e-307 s).
    let y: Vec<f64> = numbers(&v["step"]["y"]);
    assert_eq!(y[0], 0.0);
    assert!(y[1..].iter().all(|x| (x - 1.0).abs() < 1e-15), "{y:?}");
    // No gain crossing (|G| < 1 everywhere): no margins; the notes do not call it G ≡ 0.
    assert!(v["margins"]["gain_crossover"].is_null());
    assert!(v.get("notes").is_none(), "{}", v["notes"]);
    // The automatic grids: the horizon follows the pole (t_end ≈ 7e-308 s, step figures on it),
    // the frequencies end at the core's 1e300 rad/s.
    let auto = ok("analyze", r#"{"tf":{"num":[1],"den":[1e-308,1]}}"#);
    let t_end = auto["step"]["t"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .as_f64()
        .unwrap();
    assert!(t_end > 0.0 && t_end < 1e-306, "{t_end}");
    assert!(auto["step_info"]["settling_time"].as_f64().unwrap() < t_end);
    let w = auto["bode"]["w"].as_array().unwrap();
    assert!(w.last().unwrap().as_f64().unwrap() <= 1e300);
}

/// A stable pole far faster than the step of a given horizon (1/(1e-100·s + 1) on [0, 1] s) is
/// settled at every sample after the first, not an "unstable overflow".
#[test]
fn a_stiff_stable_lag_on_a_long_horizon_is_answered() {
    for d0 in ["1e-100", "1e-200", "1e-300"] {
        let v = ok(
            "analyze",
            &format!(r#"{{"tf":{{"num":[1],"den":[{d0},1]}},"t_end":1,"n":5,"w":[1]}}"#),
        );
        let y: Vec<f64> = numbers(&v["step"]["y"]);
        assert!(
            y[1..].iter().all(|x| (x - 1.0).abs() < 1e-15),
            "{d0}: {y:?}"
        );
    }
}

/// The optimisation of docs/control.md with `starts` extra starts.
fn optimize_request(starts: usize) -> String {
    format!(
        r#"{{"design": {{"plant": {{"model": "lpm", "params": {{"p": 6}}}},
            "controller": {{"law": "pid", "params": {{"K_P": 300, "K_I": 100, "K_D": 5}}}}}},
          "parameters": [{{"key": "controller.K_P", "lower": 10, "upper": 3000}},
                         {{"key": "controller.K_D", "lower": 0, "upper": 50}}],
          "objective": {{"kind": "itae"}},
          "constraints": [{{"kind": "overshoot_max", "value": 5}}, {{"kind": "phase_margin_min", "value": 45}}],
          "t_end": 3, "n": 3001, "options": {{"xatol": 1e-4, "fatol": 1e-6, "starts": {starts}}}}}"#
    )
}

#[test]
fn work_beyond_the_budget_is_refused_naming_the_product() {
    refused(
        "sweep",
        r#"{"system":{"model":"lpm"},"parameter":"A","values":{"kind":"linear","from":50,"to":80,"n":2000},"definitions":{"samples":1000000}}"#,
        &[
            "sweep: values × (definitions.samples",
            "2000 × 1001400 × 3",
            "work budget of 1e8",
        ],
    );
    let values: Vec<String> = (0..100_000)
        .map(|i| format!("{}", 50.0 + 30.0 * f64::from(i) / 99_999.0))
        .collect();
    refused(
        "influence",
        &format!(
            r#"{{"system":{{"model":"lpm"}},"sweeps":[{{"key":"A","base":60,"values":[{}]}}]}}"#,
            values.join(",")
        ),
        &["influence: values × definitions.samples × order = 100003 × 10000 × 3"],
    );
    refused(
        "optimize",
        &optimize_request(1000),
        &["optimize: (options.starts + 1) × evaluations per start × time samples = 1001 × 400 × 3001"],
    );
}

// --- Valid requests ---------------------------------------------------------------------------

#[test]
fn a_log_sweep_over_the_whole_range_keeps_its_end_points() {
    for p in ["A", "p", "V"] {
        let meta = ok("catalogue", "");
        let spec = meta["lpm"]["params"]
            .as_array()
            .and_then(|a| a.iter().find(|s| s["key"] == p))
            .cloned()
            .unwrap_or_else(|| panic!("lpm.{p} in the catalogue: {meta:.200}"));
        let (lo, hi) = (spec["min"].as_f64().unwrap(), spec["max"].as_f64().unwrap());
        let v = ok(
            "sweep",
            &format!(
                r#"{{"system":{{"model":"lpm"}},"parameter":"{p}","values":{{"kind":"log","from":{lo},"to":{hi},"n":5}}}}"#
            ),
        );
        let members = v["members"].as_array().unwrap();
        assert_eq!(members[0]["value"].as_f64(), Some(lo));
        assert_eq!(members[4]["value"].as_f64(), Some(hi));
    }
}

/// The closed-form roots, matched in any order within `tol`.
fn assert_roots(got: &[Complex64], want: &[Complex64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?}");
    let mut left = want.to_vec();
    for g in got {
        let i = (0..left.len())
            .min_by(|&i, &j| (left[i] - g).norm().total_cmp(&(left[j] - g).norm()))
            .unwrap();
        assert!((left[i] - g).norm() <= tol, "{g} vs {:?}", left[i]);
        left.remove(i);
    }
}

#[test]
fn repeated_roots_have_eigenvalues() {
    let zero = Complex64::new(0.0, 0.0);
    let v = ok("analyze", r#"{"tf":{"num":[1],"den":[1,0,0,0]}}"#);
    // Deflated exactly: three poles at 0.
    assert_roots(&roots(&v["poles"]), &[zero; 3], 0.0);
    let v = ok(
        "analyze",
        r#"{"blocks":{"series":[{"block":{"kind":"i"}},{"block":{"kind":"i"}},{"block":{"kind":"i"}}]}}"#,
    );
    assert_roots(&roots(&v["poles"]), &[zero; 3], 1e-12);
    // (s² + 1)^k: ±j each k times. A k-fold root is determined to about ε^(1/k) only.
    for (k, tol) in [(5, 1e-2), (10, 1e-1)] {
        let mut den = vec![1.0];
        for _ in 0..k {
            let mut next = vec![0.0; den.len() + 2];
            for (i, c) in den.iter().enumerate() {
                next[i] += c;
                next[i + 2] += c;
            }
            den = next;
        }
        // The locus at the single gain 0 is the open-loop poles, without analyze's margins
        // (slow in a debug build).
        let v = ok(
            "locus",
            &format!(
                r#"{{"system":{{"tf":{{"num":[1],"den":{den:?}}}}},"gains":{{"kind":"list","values":[0]}}}}"#
            ),
        );
        let poles: Vec<Complex64> = v["locus"]["branches"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| Complex64::new(b[0][0].as_f64().unwrap(), b[0][1].as_f64().unwrap()))
            .collect();
        let j = Complex64::new(0.0, 1.0);
        let want: Vec<Complex64> = (0..2 * k)
            .map(|i| if i % 2 == 0 { j } else { -j })
            .collect();
        assert_roots(&poles, &want, tol);
    }
}

// --- Invalid requests, wrong answers ----------------------------------------------------------

#[test]
fn a_locus_down_to_a_tiny_leading_coefficient_has_no_nan() {
    let v = ok(
        "locus",
        r#"{"system":{"tf":{"num":[1],"den":[1,1,1]}},"parameter":"den[0]","values":{"kind":"list","values":[1,1e-300]}}"#,
    );
    // At den[0] = 1e-300: poles −1 and −1e300 (1e-300·s² + s + 1 = 0), to rounding.
    let branches = v["locus"]["branches"].as_array().unwrap();
    let last: Vec<Complex64> = branches
        .iter()
        .map(|b| {
            let p = b.as_array().unwrap().last().unwrap();
            Complex64::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
        })
        .collect();
    let slow = last
        .iter()
        .map(|p| (p + 1.0).norm())
        .fold(f64::MAX, f64::min);
    let fast = last.iter().map(|p| p.norm()).fold(0.0, f64::max);
    assert!(slow < 1e-9, "{last:?}");
    assert!((fast / 1e300 - 1.0).abs() < 1e-9, "{last:?}");
}

#[test]
fn an_influence_base_outside_its_range_is_refused() {
    refused(
        "influence",
        r#"{"system":{"model":"lpm"},"sweeps":[{"key":"A","base":1000,"values":[60,70,80]}]}"#,
        &["A.base", "1000", "[50, 80]"],
    );
}

// --- Messages ---------------------------------------------------------------------------------

#[test]
fn equal_frequency_bounds_name_w_max() {
    refused(
        "analyze",
        r#"{"tf":{"num":[1],"den":[1,1]},"w_min":1,"w_max":1}"#,
        &["w_max = 1 must be greater than w_min"],
    );
}

#[test]
fn numbers_in_messages_are_short() {
    let e = refused(
        "analyze",
        r#"{"tf":{"num":[1],"den":[1,1]},"w_min":1e-300,"w_max":1e308}"#,
        &["w_max = 1e308", "[1e-300, 1e300]"],
    );
    assert!(e.len() < 120, "{e}");
}

#[test]
fn a_model_index_is_not_a_model_name() {
    let cases = [
        ("analyze", r#"{"model":0}"#, "model"),
        ("analyze", r#"{"model":1}"#, "model"),
        (
            "simulate",
            r#"{"model":0,"signal":{"kind":"step","base":0,"amplitude":1,"t_start":0},"t_end":1,"dt":0.01}"#,
            "model",
        ),
        ("loop", r#"{"plant":{"model":0}}"#, "plant.model"),
        (
            "tune",
            r#"{"plant":{"model":1},"law":"pd2","crossover":30,"phase_margin":45}"#,
            "plant.model",
        ),
        (
            "loss-flow",
            r#"{"model":{"model":0},"gradient":"a_m","field":{"zeta_min":0.3}}"#,
            "model.model",
        ),
    ];
    for (command, request, field) in cases {
        refused(
            command,
            request,
            &[&format!("{field}: "), "is not a model name", "\"lpm\""],
        );
    }
}

#[test]
fn a_malformed_plant_or_system_names_the_key_and_the_path() {
    let cases = [
        (
            "loop",
            r#"{"plant":{"model":"lpm","params":{"A":"x"}}}"#,
            "plant.params.A: expected a number, got a string",
        ),
        (
            "loop",
            r#"{"plant":{"blocks":{"series":[{"block":{"kind":"qq"}}]}}}"#,
            "plant.blocks.series[0].block.kind: unknown variant `qq`",
        ),
        (
            "loop",
            r#"{"plant":{"tf":{"num":[1],"den":[1,"x"]}}}"#,
            "plant.tf.den[1]: invalid type: string \"x\", expected f64",
        ),
        (
            "compare",
            r#"{"plant":{"nothing":1},"designs":[]}"#,
            "plant: a plant needs a \"model\" (lpm, lhmpd), a \"blocks\" or a \"tf\" entry",
        ),
        (
            "sweep",
            r#"{"system":{"tf":{"num":[1],"den":"x"}},"parameter":"den[0]","values":{"kind":"list","values":[1]}}"#,
            "system.tf.den: invalid type: string \"x\", expected a sequence",
        ),
        (
            "locus",
            r#"{"system":{"ss":{"a":[[1]],"b":[1]}},"gains":{"kind":"list","values":[1]}}"#,
            "system.ss: missing field `c`",
        ),
        (
            "analyze",
            r#"{"tf":{"num":[1],"den":[1,"x"]}}"#,
            "tf.den[1]: invalid type: string \"x\", expected f64",
        ),
        (
            "fit",
            r#"{"system":{"model":"lpm"},"parameters":[],"data":null}"#,
            "data: invalid type: null, expected an object with the record",
        ),
    ];
    for (command, request, words) in cases {
        let e = refused(command, request, &[words]);
        assert!(!e.contains("untagged") && !e.contains("struct "), "{e}");
    }
}

#[test]
fn the_operating_current_is_called_current() {
    refused(
        "analyze",
        r#"{"model":"lhmpd","current":5}"#,
        &["current = 5 is outside the allowed range [-1, 1]"],
    );
}

#[test]
fn an_unterminated_quote_in_a_csv_is_one_line_naming_the_quote() {
    for csv in [
        "t,v\n0,1\n0.001,\"2\n0.002,3\n0.003,4\n",
        "t,v\n0,\"1\n2\"\n0.001,3\n",
    ] {
        let request = serde_json::json!({
            "system": {"model": "lpm"},
            "parameters": [{"key": "m", "start": 0.2, "lower": 0.1, "upper": 0.6}],
            "data": {"csv": csv, "mapping": {"time": "t", "velocity": "v"}},
            "input": {"signal": {"kind": "step", "base": 0, "amplitude": 40, "t_start": 0}},
            "fit": ["velocity"]
        });
        refused("fit", &request.to_string(), &["column 2", "quote"]);
    }
}

#[test]
fn a_fast_unstable_loop_is_called_unstable_with_its_poles() {
    for law in [
        r#"{"law":"pd","params":{"K_P":300,"K_D":1e6}}"#,
        r#"{"law":"lead","params":{"K":-1e6}}"#,
    ] {
        let e = refused(
            "loop",
            &format!(r#"{{"plant":{{"model":"lpm"}},"controller":{law}}}"#),
            &["the loop is unstable (poles with positive real part: "],
        );
        assert!(!e.contains("shorten t_end"), "{e}");
    }
}

#[test]
fn the_automatic_horizon_of_a_triple_lag_contains_its_settling() {
    // 1/(s + 1)³ settles into the ±2 % band when e^{−t}(1 + t + t²/2) = 0.02: t = 7.516603875609
    // (scipy brentq); the automatic horizon used to end at 7 s with no settling time.
    let v = ok("analyze", r#"{"tf":{"num":[1],"den":[1,3,3,1]}}"#);
    let settling = v["step_info"]["settling_time"]
        .as_f64()
        .expect("a settling time");
    assert!((settling - 7.516603875609482).abs() < 1e-6, "{settling}");
    let t = v["step"]["t"].as_array().unwrap();
    assert!(t.last().unwrap().as_f64().unwrap() > settling);
}

// --- A zero transfer function is a valid system -----------------------------------------------

/// `analyze` answers G ≡ 0 with its own figures: DC gain 0, a step response that stays 0, no
/// Bode point, no margins, and the note that says why.
fn assert_zero_report(v: &Value, request: &str) {
    assert_eq!(v["dcgain"].as_f64(), Some(0.0), "{request}");
    assert!(v["step_info"].is_null(), "{request}");
    for k in [
        "gain_margin",
        "phase_margin",
        "gain_crossover",
        "phase_crossover",
        "bandwidth",
    ] {
        assert!(v["margins"][k].is_null(), "{request}: {k}");
    }
    assert!(v["resonance"].is_null(), "{request}");
    assert_eq!(
        v["bode"]["w"].as_array().map(Vec::len),
        Some(0),
        "{request}"
    );
    let y = v["step"]["y"].as_array().unwrap();
    assert!(
        y.len() > 1 && y.iter().all(|y| y.as_f64() == Some(0.0)),
        "{request}"
    );
    let note = v["notes"][0].as_str().unwrap_or_default();
    assert!(
        note.starts_with("G ≡ 0") && note.contains("do not exist"),
        "{request}: {note}"
    );
}

#[test]
fn a_zero_transfer_function_has_its_own_figures() {
    for request in [
        r#"{"tf":{"num":[0],"den":[1]}}"#,
        r#"{"tf":{"num":[0,0],"den":[1,2,1]}}"#,
        r#"{"tf":{"num":[0],"den":[1,1]},"w":[1,2]}"#,
        r#"{"blocks":{"block":{"kind":"p","params":{"K":0}}}}"#,
    ] {
        assert_zero_report(&ok("analyze", request), request);
    }
    // A tiny gain is not zero: 1e-300/(s + 1) rises in ln 9 s like 1/(s + 1).
    let v = ok("analyze", r#"{"tf":{"num":[1e-300],"den":[1,1]}}"#);
    assert_eq!(v["dcgain"].as_f64(), Some(1e-300));
    let rise = v["step_info"]["rise_time"].as_f64().unwrap();
    assert!((rise - 9f64.ln()).abs() < 1e-9, "{rise}");
    assert!(v.get("notes").is_none());
}

#[test]
fn a_set_point_weight_of_zero_is_a_loop_with_figures() {
    for law in ["p", "pi", "pd", "pd2"] {
        let request = format!(
            r#"{{"plant":{{"model":"lpm"}},"controller":{{"law":"{law}","params":{{"b":0}}}}}}"#
        );
        let v = ok("loop", &request);
        assert!(v["metrics"]["stable"].as_bool().unwrap(), "{request}");
        let frame = ok(
            "frame",
            &format!(
                r#"{{"design":{{"plant":{{"model":"lpm"}},"controller":{{"law":"{law}","params":{{"b":0}}}}}},"command":{{"kind":"step","base":0,"amplitude":1,"t_start":0}}}}"#
            ),
        );
        assert!(
            frame["figures"]["rows"].as_array().unwrap().len() > 3,
            "{request}"
        );
    }
    // With P and b = 0 the reference reaches nothing: y ≡ 0, and the loop still has margins.
    let v = ok(
        "loop",
        r#"{"plant":{"model":"lpm"},"controller":{"law":"p","params":{"b":0}}}"#,
    );
    assert_eq!(v["metrics"]["steady_state"].as_f64(), Some(0.0));
    assert!(v["metrics"]["rise_time"].is_null());
    assert!(v["metrics"]["gain_margin"].as_f64().unwrap() > 1.0);
    // A near-zero gain: a loop that barely acts, answered.
    ok(
        "loop",
        r#"{"plant":{"model":"lpm"},"controller":{"law":"p","params":{"K_P":1e-300}}}"#,
    );
}

// --- The hydraulic drive's operating point ----------------------------------------------------

#[test]
fn the_hydraulic_drive_is_linearised_over_its_whole_current_range() {
    for current in [0.2, 0.5, 1.0] {
        // Past the pilot's stop: the current no longer reaches the spool, G ≡ 0.
        let request = format!(r#"{{"model":"lhmpd","current":{current}}}"#);
        assert_zero_report(&ok("analyze", &request), &request);
    }
    for current in [-1.0, -0.2, 0.0, 0.11] {
        let request = format!(r#"{{"model":"lhmpd","current":{current}}}"#);
        let v = ok("analyze", &request);
        assert_eq!(v["poles"].as_array().unwrap().len(), 7, "{request}");
        assert!(v["bode"]["w"].as_array().unwrap().len() > 10, "{request}");
    }
}

#[test]
fn the_hydraulic_drive_is_linearised_at_each_documented_edge() {
    let simulate = |params: &str| {
        format!(
            r#"{{"model":"lhmpd","params":{{{params}}},"signal":{{"kind":"step","base":0,"amplitude":0.06,"t_start":0}},"t_end":0.05,"dt":0.01}}"#
        )
    };
    for edge in [
        r#""V":1"#,
        r#""d":0.1"#,
        r#""k_m":100"#,
        r#""x0":0.005"#,
        r#""m":0.01"#,
        r#""m_s":1e-8"#,
        r#""p0":1"#,
        r#""c_d":0.1"#,
    ] {
        ok("simulate", &simulate(edge));
        let v = ok(
            "analyze",
            &format!(r#"{{"model":"lhmpd","params":{{{edge}}}}}"#),
        );
        assert_eq!(v["poles"].as_array().unwrap().len(), 7, "{edge}");
    }
    // Where no steady motion fits the model, the message names the parameters to change.
    refused(
        "analyze",
        r#"{"model":"lhmpd","params":{"k_e":1e-4}}"#,
        &["k_m·current/k_e = 1200 cm", "raise k_e"],
    );
}

#[test]
fn a_bore_below_the_default_rod_names_both() {
    let e = refused(
        "analyze",
        r#"{"model":"lhmpd","params":{"D_m":1}}"#,
        &[
            "d_rod = 3.6 and D_m = 1 conflict",
            "d_rod ≤ 0.99·D_m = 0.99",
        ],
    );
    assert!(!e.contains("[0, 0.99]"), "{e}");
}

// --- Messages that blamed the wrong field ----------------------------------------------------

#[test]
fn a_huge_delay_is_named_not_called_unstable() {
    let e = refused(
        "analyze",
        r#"{"tf":{"num":[1],"den":[1,1],"delay":1e308}}"#,
        &["delay = 1e308 s", "overflows"],
    );
    assert!(!e.contains("unstable"), "{e}");
    // A stable system with a long delay stays stable.
    let v = ok("analyze", r#"{"tf":{"num":[1],"den":[1,1],"delay":1e10}}"#);
    assert_eq!(v["stable"].as_bool(), Some(true));
}

#[test]
fn a_pd2_filter_ratio_of_one_names_n() {
    for plant in ["lpm", "lhmpd"] {
        let e = refused(
            "tune",
            &format!(
                r#"{{"plant":{{"model":"{plant}"}},"law":"pd2","crossover":30,"phase_margin":45,"n":1}}"#
            ),
            &["n = 1", "PD2 rule needs n > 1", "(1, 1e4]"],
        );
        assert!(!e.contains("crossover") && !e.contains("Pd2"), "{e}");
    }
}

// --- Long work reports on stderr ----------------------------------------------------------------

/// `servodyn <command>` on `request` with `SERVODYN_PROGRESS` set to `progress`: (exit code,
/// stdout, stderr).
fn with_progress(command: &str, request: &str, progress: &str) -> (bool, String, String) {
    with_progress_every(command, request, progress, 500)
}

/// [`with_progress`] with progress lines every `ms` milliseconds (`SERVODYN_PROGRESS_MS`).
fn with_progress_every(
    command: &str,
    request: &str,
    progress: &str,
    ms: u64,
) -> (bool, String, String) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_servodyn"))
        .arg(command)
        .env("SERVODYN_PROGRESS", progress)
        .env("SERVODYN_PROGRESS_MS", ms.to_string())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn servodyn");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(request.as_bytes())
        .expect("write the request");
    let out = child.wait_with_output().expect("servodyn ran");
    (
        out.status.success(),
        String::from_utf8(out.stdout).expect("utf-8"),
        String::from_utf8(out.stderr).expect("utf-8"),
    )
}

/// The progress lines of `command` on stderr, each `servodyn <command>: P % (done/total), S s`
/// (after `servodyn <command>: working, S s` lines while the first unit of work runs): checks
/// that every line has that form, that P is ⌊100·done/total⌋, that `total` is `total`, that
/// `done` never goes back and never passes `total`, and that the time grows by at least the
/// 0.5 s period; returns how many fraction lines there were.
fn check_fraction_lines(command: &str, stderr: &str, total: usize) -> usize {
    check_fraction_lines_every(command, stderr, total, 0.5)
}

/// [`check_fraction_lines`] for lines `interval` (s) apart: at least 90 % of it, less the 0.1 s
/// of the printed time's rounding.
fn check_fraction_lines_every(command: &str, stderr: &str, total: usize, interval: f64) -> usize {
    let spacing = (0.9 * interval - 0.1).max(0.0);
    let (mut last_done, mut last_seconds) = (0, 0.0);
    let mut lines = 0;
    for line in stderr.lines() {
        let working = line
            .strip_prefix(&format!("servodyn {command}: working, "))
            .and_then(|rest| rest.strip_suffix(" s"))
            .and_then(|s| s.parse::<f64>().ok());
        if let (Some(seconds), 0) = (working, lines) {
            assert!(seconds >= last_seconds + spacing, "{stderr}");
            last_seconds = seconds;
            continue;
        }
        let parsed = line
            .strip_prefix(&format!("servodyn {command}: "))
            .and_then(|rest| {
                let (percent, rest) = rest.split_once(" % (")?;
                let (done, rest) = rest.split_once('/')?;
                let (of, rest) = rest.split_once("), ")?;
                let seconds = rest.strip_suffix(" s")?;
                Some((
                    percent.parse::<usize>().ok()?,
                    done.parse::<usize>().ok()?,
                    of.parse::<usize>().ok()?,
                    seconds.parse::<f64>().ok()?,
                ))
            });
        let (percent, done, of, seconds) =
            parsed.unwrap_or_else(|| panic!("not a progress line: {line}"));
        assert_eq!(of, total, "{line}");
        assert!(done >= last_done && done <= total, "{stderr}");
        assert_eq!(percent, done * 100 / total, "{line}");
        assert!(seconds >= last_seconds + spacing, "{stderr}");
        (last_done, last_seconds) = (done, seconds);
        lines += 1;
    }
    lines
}

#[test]
fn a_long_optimisation_reports_its_fraction_of_evaluations_and_prints_one_result() {
    // Three starts on 3001 samples: seconds in a debug build (a fraction of one in release, where
    // no line may come at all; the check is that every line is a progress line, and that the
    // result is whole). The work: (3 starts + 1) × 200 evaluations per free parameter × 2.
    let (ok, stdout, stderr) = with_progress("optimize", &optimize_request(3), "1");
    assert!(ok, "{stderr}");
    let v: Value = serde_json::from_str(stdout.trim()).expect("one JSON result on stdout");
    assert!(
        v["x"].as_array().is_some_and(|x| x.len() == 2),
        "{stdout:.200}"
    );
    check_fraction_lines("optimize", &stderr, 4 * 200 * 2);
    // Off unless asked for (or a terminal): scripts reading stderr see only refusals.
    let (ok, _, stderr) = with_progress("optimize", &optimize_request(3), "0");
    assert!(ok && stderr.is_empty(), "{stderr}");
}

#[test]
fn a_progress_interval_outside_its_range_is_refused_in_one_line() {
    let request = r#"{"system": {"model": "lpm"}, "parameter": "A",
        "values": {"kind": "linear", "from": 50, "to": 80, "n": 3}}"#;
    for bad in [0, 5, 60_001] {
        let (ok, _, stderr) = with_progress_every("sweep", request, "1", bad);
        assert!(!ok, "{bad}");
        assert!(
            stderr.contains("SERVODYN_PROGRESS_MS") && stderr.contains("[10, 60000]"),
            "{stderr}"
        );
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    }
}

#[test]
fn a_long_sweep_reports_its_fraction_of_values() {
    // 200 values of the LPM's A: about 3 s of CPU in a debug build, a few tenths in an optimised
    // one, so lines every 20 ms (SERVODYN_PROGRESS_MS) to see several in either.
    let request = r#"{"system": {"model": "lpm"}, "parameter": "A",
        "values": {"kind": "linear", "from": 50, "to": 80, "n": 200}}"#;
    let (ok, stdout, stderr) = with_progress_every("sweep", request, "1", 20);
    assert!(ok, "{stderr}");
    let v: Value = serde_json::from_str(stdout.trim()).expect("one JSON result on stdout");
    assert!(v.is_object());
    let lines = check_fraction_lines_every("sweep", &stderr, 200, 0.02);
    assert!(
        lines >= 1,
        "no progress line in a sweep of 200 values: «{stderr}»"
    );
}

#[test]
fn an_optimisation_start_outside_its_range_names_the_design_key() {
    let request = |start: &str| {
        format!(
            r#"{{"design":{{"controller":{{"law":"pid","params":{{"K_D":5,"K_I":100,"K_P":1000000.0}}}},"plant":{{"model":"lpm","params":{{"p":6}}}}}},"n":101,"objective":{{"kind":"ise"}},"options":{{"max_evaluations":10}},"parameters":[{{"key":"controller.K_P","lower":10,"upper":3000{start}}}],"t_end":1}}"#
        )
    };
    let e = refused(
        "optimize",
        &request(""),
        &["controller.K_P", "parameters[0]", "[10, 3000]"],
    );
    assert!(!e.contains("x0["), "{e}");
    refused(
        "optimize",
        &request(r#","start":5000"#),
        &["parameters[0].start", "[10, 3000]"],
    );
    ok("optimize", &request(r#","start":500"#));
}

#[test]
fn a_response_oscillating_for_tens_of_thousands_of_turns_is_answered_with_its_reason() {
    // ζ ≈ 1.1e-5: about 60 000 turns before it settles, more than the bracketing grid follows.
    let v = ok(
        "influence",
        r#"{"definitions":{"samples":200},"sweeps":[{"base":1,"key":"den[1]","values":[0.8,1,1.2]}],"system":{"tf":{"den":[2147483648,1,1],"num":[1]}}}"#,
    );
    let first = &v["rows"][0]["figure_values"][0][0];
    assert_eq!(first["status"], "undefined", "{first}");
    assert!(
        first["reason"]
            .as_str()
            .unwrap()
            .contains("oscillates too long"),
        "{first}"
    );
    let figures = ok("analyze", r#"{"tf":{"den":[2147483648,1,1],"num":[1]}}"#);
    assert_eq!(figures["step_info"], Value::Null);
}

#[test]
fn a_loop_grid_with_one_frequency_end_is_refused_as_a_description_is() {
    let request = |grid: &str| {
        format!(
            r#"{{"plant":{{"model":"lpm"}},"controller":{{"law":"p","params":{{"K_P":100}}}}{grid}}}"#
        )
    };
    for grid in [r#","w_min":0.1"#, r#","w_max":1000"#] {
        refused("loop", &request(grid), &["w_min", "w_max"]);
    }
    ok("loop", &request(r#","w_min":0.1,"w_max":1000"#));
    ok("loop", &request(""));
}

#[test]
fn a_lag_of_any_time_constant_rises_in_ln_9_tau() {
    // 1/(τ s + 1): t_r (10–90 %) = ln 9·τ, t_s (2 %) = ln 50·τ. The Taylor series of the exact
    // response overflowed its powers A^j·v once |1/τ| passed ≈ 1e17, and every crossing fell
    // on a knot (0.44 % off for τ ≤ 1e-19).
    for tau in [1.0, 1e-10, 1e-19, 1e-20, 1e-100, 1e-300] {
        let v = ok(
            "analyze",
            &format!(r#"{{"tf":{{"num":[1],"den":[{tau:e},1]}}}}"#),
        );
        let info = &v["step_info"];
        let rise = info["rise_time"].as_f64().unwrap();
        let settling = info["settling_time"].as_f64().unwrap();
        let close = |got: f64, want: f64| ((got - want) / want).abs() < 1e-9;
        assert!(close(rise, 9f64.ln() * tau), "τ = {tau:e}: t_r {rise:e}");
        assert!(
            close(settling, 50f64.ln() * tau),
            "τ = {tau:e}: t_s {settling:e}"
        );
    }
}
