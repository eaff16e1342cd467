//! Prints the JSON of the frames of a list of designs, one per line: the benchmark page's
//! request (`crate/benches/frame_request.json`) at several areas, interactive and not, and the
//! designs of the frame tests (the drive alone, PID and P loops, a block chain, a hydraulic
//! drive linearised, a dead time, a typed transfer function). Two builds agree bit for bit
//! when their outputs are the same bytes (`serde_json` writes each `f64` so that it reads back
//! to the same bits): `cargo run --release --example frame_snapshot > a.json`, change, again
//! into `b.json`, `cmp a.json b.json`.

use servodyn::frame::FrameRequest;

fn main() {
    let bench = include_str!("../benches/frame_request.json");
    let mut requests: Vec<String> = Vec::new();
    for area in ["65", "50", "57.5", "71", "80"] {
        let text = bench.replace(r#""A": 65"#, &format!(r#""A": {area}"#));
        requests.push(text.clone());
        requests.push(text.replace(r#""interactive": true"#, r#""interactive": false"#));
    }
    let step_50 = r#"{"kind": "step", "base": 0, "amplitude": 50, "t_start": 0.5}"#;
    let step_1 = r#"{"kind": "step", "base": 0, "amplitude": 1, "t_start": 0}"#;
    let designs = [
        (
            r#"{"plant": {"model": "lpm"}, "structure": "open"}"#,
            step_50,
        ),
        (
            r#"{"plant": {"model": "lpm"}, "structure": "closed",
            "controller": {"law": "pid", "params": {"K_P": 2, "K_I": 1, "K_D": 0.1}}}"#,
            step_50,
        ),
        (
            r#"{"plant": {"model": "lpm"}, "structure": "closed",
            "controller": {"law": "p", "params": {"K_P": 0.5}}}"#,
            step_50,
        ),
        (
            r#"{"plant": {"blocks": {"block": {"kind": "pt1", "params": {"K": 1, "T": 2}}}},
            "structure": "closed", "controller": {"law": "p", "params": {"K_P": 3}}}"#,
            step_1,
        ),
        (
            r#"{"plant": {"model": "lhmpd", "current": 0.06}, "structure": "open"}"#,
            r#"{"kind": "step", "base": 0, "amplitude": 0.06, "t_start": 0}"#,
        ),
        (
            r#"{"plant": {"model": "lhmpd", "current": 0.06}, "structure": "closed",
            "controller": {"law": "pid", "params": {}}}"#,
            r#"{"kind": "step", "base": 0, "amplitude": 0.06, "t_start": 0}"#,
        ),
        (
            r#"{"plant": {"tf": {"num": [1], "den": [1, 1], "delay": 0.5}}, "structure": "open"}"#,
            step_1,
        ),
        (
            r#"{"plant": {"tf": {"num": [1], "den": [1, 1, 0]}}, "structure": "closed",
            "controller": {"law": "p", "params": {"K_P": 1}}}"#,
            step_1,
        ),
        (
            r#"{"plant": {"tf": {"num": [1, 2], "den": [1, 0.4, 4, 0]}}, "structure": "closed",
            "controller": {"law": "pi", "params": {}}}"#,
            step_1,
        ),
    ];
    for (design, command) in designs {
        for extra in ["", r#", "interactive": true"#] {
            requests.push(format!(
                r#"{{"design": {design}, "command": {command}{extra}}}"#
            ));
        }
    }
    for text in &requests {
        let request: FrameRequest = serde_json::from_str(text).expect("frame request");
        match request.run() {
            Ok(frame) => println!("{}", serde_json::to_string(&frame).expect("frame JSON")),
            Err(e) => println!("error: {e}"),
        }
    }
}
