//! Writes the SYNTHETIC example data sets under www/public/examples/ (see the README there):
//! `cargo run --example gen_examples` from the repository root (or any directory: the output
//! path is fixed relative to this crate).
//!
//! Each record is simulated with servodyn's own models (the pneumatic motor's end-stop
//! simulation, the hydraulic motor's nonlinear simulation), then spoilt the way a test stand
//! spoils it: seeded Gaussian noise (SplitMix64 + Box–Muller, so the files are reproducible
//! without a random-number crate) and one small effect the model does not contain (a sensor
//! lag, a transducer gain error or zero offset, ADC quantisation), then printed as acquisition
//! software writes files.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use servodyn::models::description::{Simulation, SimulationRequest};
use servodyn::models::input::InputSignal;
use servodyn::models::pneumatic::{Lpm, LpmResponse};

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) with Box–Muller normals.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(f64::MIN_POSITIVE);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    fn add(&mut self, y: &[f64], sigma: f64) -> Vec<f64> {
        y.iter().map(|v| v + sigma * self.normal()).collect()
    }
}

/// A first-order sensor lag `τ·ẏ_m + y_m = y` (exact for an input held between samples).
fn lag(y: &[f64], dt: f64, tau: f64) -> Vec<f64> {
    let a = 1.0 - (-dt / tau).exp();
    let mut out = Vec::with_capacity(y.len());
    let mut state = y[0];
    for v in y {
        state += a * (v - state);
        out.push(state);
    }
    out
}

/// Rows of `columns` with `decimals[j]` decimals, separated by `sep`, decimal comma if asked.
fn rows(columns: &[&[f64]], decimals: &[usize], sep: char, comma: bool) -> String {
    let mut s = String::new();
    for i in 0..columns[0].len() {
        let cells: Vec<String> = columns
            .iter()
            .zip(decimals)
            .map(|(c, &d)| {
                let cell = format!("{:.*}", d, c[i]);
                if comma {
                    cell.replace('.', ",")
                } else {
                    cell
                }
            })
            .collect();
        let _ = writeln!(s, "{}", cells.join(&sep.to_string()));
    }
    s
}

fn lpm(values: &[(&str, f64)], input: &InputSignal, t_end: f64, dt: f64) -> LpmResponse {
    let params: BTreeMap<String, f64> = values.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    Lpm::from_values(&params)
        .and_then(|m| m.simulate(input, t_end, dt))
        .expect("the example's parameters are valid")
}

fn write(name: &str, text: &str) {
    let path = format!(
        "{}/../www/public/examples/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::write(&path, text).expect("www/public/examples/ is writable");
    println!("wrote {path}");
}

fn main() {
    const SYNTHETIC: &str =
        "# SYNTHETIC data, simulated by servodyn (crate/examples/gen_examples.rs), not measured";

    // 1. LPM flow step, comma CSV with units in the header; velocity transducer lag 3 ms.
    let step = InputSignal::Step {
        base: 0.0,
        amplitude: 50.0,
        t_start: 0.1,
    };
    let r = lpm(&[("m", 0.35), ("b_m", 1.2)], &step, 1.5, 0.002);
    let mut noise = Noise(1);
    let z = noise.add(&r.displacement, 0.002);
    let v = noise.add(&lag(&r.velocity, 0.002, 0.003), 0.005);
    let q = noise.add(&r.flow, 0.2);
    write(
        "lpm_flow_step.csv",
        &format!(
            "{SYNTHETIC}\n# LPM flow step Q = 50 cm³/s at t = 0.1 s; m = 0.35, b_m = 1.2, other parameters default (F = 10 daN); velocity sensor lag 3 ms\nt [s],z [cm],v [cm/s],Q [cm³/s]\n{}",
            rows(&[&r.t, &z, &v, &q], &[3, 5, 5, 2], ',', false)
        ),
    );

    // 2. LPM movement cycle with end stops, German logger: ';' and decimal comma; displacement
    //    transducer reads 2 % high.
    let cycle = InputSignal::Cycle {
        base: 0.0,
        amplitude: 100.0,
        t_start: 1.0,
        stroke_time: 22.0,
        dwell: 3.0,
        return_time: 22.0,
    };
    let r = lpm(&[], &cycle, 50.0, 0.05);
    let mut noise = Noise(2);
    let gained: Vec<f64> = r.displacement.iter().map(|z| 1.02 * z).collect();
    let z = noise.add(&gained, 0.01);
    let q = noise.add(&r.flow, 0.3);
    write(
        "lpm_cycle_semicolon.csv",
        &format!(
            "{SYNTHETIC}\n# LPM Bewegungszyklus: Q = ±100 cm³/s, Hub 22 s, Pause 3 s, Rückhub 22 s; Endanschläge bei 0 und 30 cm; Wegaufnehmer +2 % Verstärkungsfehler\nZeit [s];Weg [cm];Q [cm³/s]\n{}",
            rows(&[&r.t, &z, &q], &[2, 3, 2], ';', true)
        ),
    );

    // 3. LHMPD current step (nonlinear model), TSV with ISO quotient headers; displacement
    //    transducer zero offset +0.01 cm.
    let request = SimulationRequest {
        model: serde_json::from_value(serde_json::json!({"model": "lhmpd"})).expect("lhmpd"),
        signal: InputSignal::Step {
            base: 0.0,
            amplitude: 0.06,
            t_start: 0.05,
        },
        t_end: 0.5,
        dt: 0.002,
        solver: None,
        x0: None,
    };
    let Ok(Simulation::Lhmpd(h)) = request.run() else {
        panic!("the LHMPD example simulates");
    };
    let mut noise = Noise(3);
    let offset: Vec<f64> = h.displacement.iter().map(|z| z + 0.01).collect();
    let z = noise.add(&offset, 0.003);
    let v = noise.add(&h.velocity, 0.02);
    let i = noise.add(&h.current, 0.0005);
    write(
        "lhmpd_current_step.tsv",
        &format!(
            "{SYNTHETIC}\n# LHMPD spool current step 0.06 A at t = 0.05 s, default parameters; displacement zero offset +0.01 cm\ntime/s\tz/cm\tv/cm/s\ti/A\n{}",
            rows(&[&h.t, &z, &v, &i], &[3, 4, 3, 4], '\t', false)
        ),
    );

    // 4. One velocity column, no time stamps: 1 kHz sample rate given in the README; the ADC
    //    quantises to 0.01 cm/s.
    let step = InputSignal::Step {
        base: 0.0,
        amplitude: 40.0,
        t_start: 0.0,
    };
    let r = lpm(&[("A", 70.0), ("m", 0.2), ("F", 0.0)], &step, 0.8, 0.001);
    let mut noise = Noise(4);
    let v: Vec<f64> = noise
        .add(&r.velocity, 0.004)
        .iter()
        .map(|v| (v / 0.01).round() * 0.01)
        .collect();
    write(
        "lpm_velocity_1kHz.txt",
        &format!(
            "{SYNTHETIC}\n# LPM flow step Q = 40 cm³/s at the first sample; A = 70, m = 0.2, F = 0; 1000 samples/s; ADC step 0.01 cm/s\nv [cm/s]\n{}",
            rows(&[&v], &[2], ',', false)
        ),
    );
}
