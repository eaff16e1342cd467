//! The peer benchmark's eight workloads W1–W8 (definitions: `tests/fixtures/peer/PEER.md`) on
//! servodyn's public API, so that the criterion benchmark
//! (`benches/peer.rs`) times them and the check-value test (`tests/peer_workloads.rs`) proves
//! they compute what the peer computes.
//!
//! Units: daN, cm, s (pressure daN/cm², flow cm³/s), frequencies rad/s. Each `wN` function is
//! the timed call; what a slider drag would not repeat (building the systems of W1–W7, reading
//! the data files) is done once by the caller, as in the peer.

use std::path::Path;

use nalgebra::{DMatrix, DVector, RowDVector};
use num_complex::Complex64;
use servodyn::analysis::influence::{influence_cell, FigureValue};
use servodyn::analysis::locus::{parameter_locus, Locus};
use servodyn::lti::frequency_response::{frequency_response, log_frequencies, FrequencyResponse};
use servodyn::lti::margins::{margins, Margins};
use servodyn::lti::nyquist::{nyquist_response, NyquistResponse, DEFAULT_INDENT_RADIUS};
use servodyn::lti::step_metrics::{step_info, StepInfo, StepThresholds};
use servodyn::lti::time_grid::TimeGrid;
use servodyn::lti::time_response::{step_response, TimeResponse};
use servodyn::lti::{feedback, series, FeedbackSign, StateSpace, TransferFunction};
use servodyn::models::hydraulic::{
    rest_state, simulate, state, HydraulicParams, HydraulicResponse, Lhmpd,
};
use servodyn::models::input::InputSignal;
use servodyn::models::pneumatic::Lpm;
use servodyn::ode::{Method, Options};
use servodyn::optimize::{least_squares, no_progress, Bounds, Fit, LeastSquaresOptions};
use servodyn::{Error, Result};

/// The peer benchmark as shipped (PEER.md, peer_bench.py, model/, data/, results/).
pub const PEER_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/peer");
/// The reference run whose check values the workloads reproduce.
pub const REFERENCE: &str = "results/peer-2026-12-12.json";

/// The pneumatic motor's parameters the workloads vary (the peer's `lpm.BASE`); the capacitance
/// is the literal eq. (2) reading `p = 1`, `χ = 1.4`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pneumatic {
    /// A, cm².
    pub area: f64,
    /// V, cm³.
    pub volume: f64,
    /// m, daN·s²/cm.
    pub mass: f64,
    /// b_m, daN·s/cm.
    pub damping: f64,
    /// a_m, cm⁵/(daN·s).
    pub leakage: f64,
}

/// `lpm.BASE`: A = 60, V = 500, m = 0.1, b_m = 1.3, a_m = 0.45.
pub const BASE: Pneumatic = Pneumatic {
    area: 60.0,
    volume: 500.0,
    mass: 0.1,
    damping: 1.3,
    leakage: 0.45,
};

impl Pneumatic {
    /// The core's model with these values, `p = 1`, `χ = 1.4`.
    fn lpm(&self) -> Lpm {
        Lpm {
            area: self.area,
            volume: self.volume,
            mass: self.mass,
            damping: self.damping,
            leakage: self.leakage,
            chi: 1.4,
            pressure: 1.0,
            ..Lpm::default()
        }
    }

    /// `Gv = A/(a2 s² + a1 s + a0)` (velocity per air flow) times `gain`, from the model's
    /// bracket ([`Lpm::characteristic`]). Not [`Lpm::transfer_function`]: that checks the
    /// study's stand ranges (A ≥ 50, m ≥ 0.1), which W6 (A from 40) and the W7 fit (m from 0.08)
    /// leave on purpose.
    pub fn velocity(&self, gain: f64) -> Result<StateSpace> {
        let l = self.lpm();
        TransferFunction::new(&[gain * l.area], &l.characteristic(), 0.0)?.to_state_space()
    }

    /// `Gz = A/(a2 s³ + a1 s² + a0 s)` (displacement per air flow).
    pub fn displacement(&self) -> Result<StateSpace> {
        let l = self.lpm();
        let [a2, a1, a0] = l.characteristic();
        TransferFunction::new(&[l.area], &[a2, a1, a0, 0.0], 0.0)?.to_state_space()
    }
}

/// The PID with a second-order roll-off `C = Kp (Ti Td s² + Ti s + 1)/(Ti s (Tf s + 1)²)`,
/// Kp = 300, Ti = 1, Td = 0.1, Tf = 0.01.
pub fn controller() -> Result<StateSpace> {
    let (kp, ti, td, tf) = (300.0, 1.0, 0.1, 0.01);
    TransferFunction::new(
        &[kp * ti * td, kp * ti, kp],
        &[ti * tf * tf, 2.0 * ti * tf, ti, 0.0],
        0.0,
    )?
    .to_state_space()
}

/// A static gain `k` as a system with no states.
pub fn gain(k: f64) -> Result<StateSpace> {
    StateSpace::new(
        DMatrix::zeros(0, 0),
        DVector::zeros(0),
        RowDVector::zeros(0),
        k,
        0.0,
    )
}

/// The pneumatic systems of one parameter set: plant, loop `L = C·Gz` and closed loop
/// `T = L/(1 + L)` (6th order).
#[derive(Debug, Clone)]
pub struct PneumaticLoop {
    /// Velocity per flow (PT2).
    pub gv: StateSpace,
    /// Displacement per flow (IT2).
    pub gz: StateSpace,
    /// Open loop `C·Gz`.
    pub open: StateSpace,
    /// Unity negative feedback of the open loop.
    pub closed: StateSpace,
}

/// Build every system of [`PneumaticLoop`] from the parameters.
pub fn pneumatic_loop(p: &Pneumatic) -> Result<PneumaticLoop> {
    let gv = p.velocity(1.0)?;
    let gz = p.displacement()?;
    let open = series(&controller()?, &gz)?;
    let closed = feedback(&open, &gain(1.0)?, FeedbackSign::Negative)?;
    Ok(PneumaticLoop {
        gv,
        gz,
        open,
        closed,
    })
}

/// The grids: `T_STEP = linspace(0, 2, 10000)`, `W_BODE = logspace(−2, 3, 1000)` and the
/// Nyquist frequencies. The peer's `W_NYQ = [0] ++ logspace(−2, 3, 999)` starts at ω = 0, which
/// its indentation moves to s = 1e-4; the core's contour takes the positive frequencies
/// `logspace(−2, 3, 999)` and itself starts at s = 1e-4 on the quarter circle around the double
/// pole at the origin (then climbs the axis to ω = 0.01), so both contours begin at the same
/// point and are closed.
#[derive(Debug, Clone)]
pub struct Grids {
    /// 10,000 samples over 2 s.
    pub step: TimeGrid,
    /// 1000 log-spaced frequencies, 0.01–1000 rad/s.
    pub bode: Vec<f64>,
    /// 999 log-spaced frequencies, 0.01–1000 rad/s.
    pub nyquist: Vec<f64>,
}

impl Grids {
    /// The peer's grids.
    pub fn new() -> Result<Self> {
        Ok(Self {
            step: TimeGrid::from_end(2.0, 10_000)?,
            bode: log_frequencies(1e-2, 1e3, 1000)?,
            nyquist: log_frequencies(1e-2, 1e3, 999)?,
        })
    }
}

/// W1: unit-step responses of Gv and Gz on `T_STEP`.
pub fn w1(sys: &PneumaticLoop, grids: &Grids) -> Result<(TimeResponse, TimeResponse)> {
    Ok((
        step_response(&sys.gv, grids.step)?,
        step_response(&sys.gz, grids.step)?,
    ))
}

/// What W2 computes.
#[derive(Debug, Clone)]
pub struct Frequency {
    /// Bode data of the closed loop on `W_BODE`.
    pub bode: FrequencyResponse,
    /// Margins of the open loop.
    pub margins: Margins,
    /// Nyquist contour of the open loop.
    pub nyquist: NyquistResponse,
    /// Net clockwise encirclements of −1.
    pub encirclements: i64,
}

/// W2: Bode of T, margins of L, Nyquist of L with its encirclement count.
pub fn w2(sys: &PneumaticLoop, grids: &Grids) -> Result<Frequency> {
    let nyquist = nyquist_response(&sys.open, &grids.nyquist, DEFAULT_INDENT_RADIUS)?;
    Ok(Frequency {
        bode: frequency_response(&sys.closed, &grids.bode)?,
        margins: margins(&sys.open)?,
        encirclements: nyquist.encirclements(),
        nyquist,
    })
}

/// W3's systems, read from `data/w3_systems.json` (not regenerated).
#[derive(Debug, Clone)]
pub struct PoleZeroSystems {
    /// The 10th-order transfer function `G10`.
    pub tf10: TransferFunction,
    /// Its state-space realisation `S10` (python-control's).
    pub ss10: StateSpace,
    /// The LHMPD linearised at 0.06 A (7 states).
    pub lhmpd7: StateSpace,
}

fn data_error(what: impl std::fmt::Display) -> Error {
    Error::Invalid {
        what: format!("peer data: {what}"),
    }
}

fn read_json(name: &str) -> Result<serde_json::Value> {
    let path = Path::new(PEER_DIR).join(name);
    let text = std::fs::read_to_string(&path).map_err(|e| data_error(format!("{path:?}: {e}")))?;
    serde_json::from_str(&text).map_err(|e| data_error(format!("{name}: {e}")))
}

/// Every number of a JSON (nested) array, flattened row by row.
fn numbers(v: &serde_json::Value) -> Result<Vec<f64>> {
    match v {
        serde_json::Value::Number(n) => Ok(vec![n.as_f64().unwrap_or(f64::NAN)]),
        serde_json::Value::Array(items) => Ok(items
            .iter()
            .map(numbers)
            .collect::<Result<Vec<_>>>()?
            .concat()),
        other => Err(data_error(format!("expected numbers, got {other}"))),
    }
}

fn state_space(v: &serde_json::Value) -> Result<StateSpace> {
    let b = numbers(&v["B"])?;
    let n = b.len();
    let a = numbers(&v["A"])?;
    StateSpace::new(
        DMatrix::from_row_slice(n, a.len() / n.max(1), &a),
        DVector::from_vec(b),
        RowDVector::from_vec(numbers(&v["C"])?),
        numbers(&v["D"])?.first().copied().unwrap_or(0.0),
        0.0,
    )
}

impl PoleZeroSystems {
    /// Read `data/w3_systems.json`.
    pub fn load() -> Result<Self> {
        let v = read_json("data/w3_systems.json")?;
        Ok(Self {
            tf10: TransferFunction::new(
                &numbers(&v["tf10"]["num"])?,
                &numbers(&v["tf10"]["den"])?,
                0.0,
            )?,
            ss10: state_space(&v["ss10"])?,
            lhmpd7: state_space(&v["lhmpd7"])?,
        })
    }
}

/// Poles and zeros of one system.
pub type PolesZeros = (Vec<Complex64>, Vec<Complex64>);

fn poles_zeros(sys: &StateSpace) -> Result<PolesZeros> {
    Ok((sys.poles()?, sys.zeros()?))
}

/// W3: poles and zeros of G10 (realised in state space, as the core's door does with a
/// transfer function), S10 and the linearised LHMPD.
pub fn w3(s: &PoleZeroSystems) -> Result<[PolesZeros; 3]> {
    Ok([
        poles_zeros(&s.tf10.to_state_space()?)?,
        poles_zeros(&s.ss10)?,
        poles_zeros(&s.lhmpd7)?,
    ])
}

/// The peer's per-state absolute tolerances `lhmpd.ATOL` for `[x1, x1', y, y', p_s, z, z']`.
pub const W4_ATOL: [f64; 7] = [1e-8, 1e-5, 1e-8, 1e-5, 1e-5, 1e-6, 1e-5];

/// W4's problem: the LHMPD (core defaults = the peer's `lhmpd.params()`, tanh friction with
/// v_ε = 0.01, the paper's flow force) under i = 0.06 A from t = 0, from the peer's rest state.
#[derive(Debug, Clone)]
pub struct Hydraulic {
    /// The model.
    pub model: Lhmpd,
    /// `lhmpd.x_init`: spools centred, chamber pressure balancing the load,
    /// p_s0 = (F + A₂ p_r)/A₁ = 0.994265 daN/cm² (the core's own rest state has p_s = p_r).
    pub x0: DVector<f64>,
}

impl Hydraulic {
    /// Build the model and the start state.
    pub fn new() -> Result<Self> {
        let p = HydraulicParams::default();
        let mut x0 = rest_state(&p);
        x0[state::P_S] = (p.f + p.area_rod_side() * p.p_r) / p.area_piston();
        let step = InputSignal::Step {
            base: 0.0,
            amplitude: 0.06,
            t_start: 0.0,
        };
        Ok(Self {
            model: Lhmpd::new(p, step)?,
            x0,
        })
    }
}

/// W4: 0 … 0.5 s with `method`, rtol 1e-6, output at 2001 uniform times. The core's tolerance
/// is one absolute value for every state; the peer's per-state `W4_ATOL` is replaced by its
/// smallest entry, 1e-8 (at least as strict for every state).
pub fn w4(h: &Hydraulic, method: Method) -> Result<HydraulicResponse> {
    let options = Options {
        method,
        rtol: 1e-6,
        atol: W4_ATOL.iter().copied().fold(f64::INFINITY, f64::min),
        n_output: 2001,
        ..Options::default()
    };
    simulate(&h.model, &h.x0, 0.5, &options)
}

/// The figures W5 reads per system, in the order of [`W5_FIGURES`].
pub const W5_FIGURES: [&str; 8] = [
    "RiseTime",
    "SettlingTime",
    "Overshoot",
    "Peak",
    "PeakTime",
    "GM",
    "w_pc",
    "w_gc",
];

/// W5's sweeps: each parameter over three values, the others at [`BASE`].
pub const W5_SWEEPS: [(&str, [f64; 3]); 3] = [
    ("A", [60.0, 70.0, 80.0]),
    ("V", [500.0, 700.0, 1000.0]),
    ("m", [0.1, 0.2, 0.3]),
];

/// One row of the W5 table.
#[derive(Debug, Clone)]
pub struct InfluenceRow {
    /// Step metrics of Gv (2 % settling, 10–90 % rise, on the samples).
    pub step: StepInfo,
    /// Margins of Gz.
    pub margins: Margins,
    /// Bode data of Gz on `W_BODE`.
    pub bode: FrequencyResponse,
}

impl InfluenceRow {
    /// The [`W5_FIGURES`] of this row (`None` where a figure does not exist).
    pub fn figures(&self) -> [Option<f64>; 8] {
        let (s, m) = (&self.step, &self.margins);
        [
            Some(s.rise_time),
            s.settling_time,
            Some(s.overshoot),
            Some(s.peak),
            s.peak_time,
            m.gain_margin,
            m.phase_crossover,
            m.gain_crossover,
        ]
    }
}

/// The W5 table: 9 rows (sweep by sweep) and, per sweep, the coefficients first → second and
/// first → last value of each figure.
#[derive(Debug, Clone)]
pub struct InfluenceTable {
    /// Rows in the order of [`W5_SWEEPS`].
    pub rows: Vec<InfluenceRow>,
    /// `coefficients[sweep][0 = to second, 1 = to last][figure]`.
    pub coefficients: Vec<[[Option<f64>; 8]; 2]>,
}

fn with(key: &str, value: f64) -> Pneumatic {
    let mut p = BASE;
    match key {
        "A" => p.area = value,
        "V" => p.volume = value,
        _ => p.mass = value,
    }
    p
}

/// W5: per system step + step_info of Gv, Bode and margins of Gz; then the influence
/// coefficients C = ((x_i − x_j)/x_i)/((p_i − p_j)/p_i).
pub fn w5(grids: &Grids) -> Result<InfluenceTable> {
    let mut rows = Vec::with_capacity(9);
    let mut coefficients = Vec::with_capacity(3);
    for (key, values) in W5_SWEEPS {
        let first = rows.len();
        for v in values {
            let p = with(key, v);
            let (gv, gz) = (p.velocity(1.0)?, p.displacement()?);
            let y = step_response(&gv, grids.step)?;
            let dc = gv
                .dc_gain()?
                .value()
                .ok_or_else(|| data_error("Gv DC gain"))?;
            rows.push(InfluenceRow {
                step: step_info(&y, dc, StepThresholds::default())?
                    .ok_or_else(|| data_error("no step metrics"))?,
                bode: frequency_response(&gz, &grids.bode)?,
                margins: margins(&gz)?,
            });
        }
        let fig = |k: usize| rows[first + k].figures();
        let cell = |j: usize| {
            let (a, b) = (fig(0), fig(j));
            std::array::from_fn(|f| {
                let value = |x: Option<f64>| FigureValue::from_option(x, "missing");
                influence_cell(values[0], values[j], &value(a[f]), &value(b[f])).c
            })
        };
        coefficients.push([cell(1), cell(2)]);
    }
    Ok(InfluenceTable { rows, coefficients })
}

/// W6's values of A: `linspace(40, 100, 500)`.
pub fn w6_areas() -> Vec<f64> {
    (0..500).map(|k| 40.0 + 60.0 * k as f64 / 499.0).collect()
}

/// W6: poles of `feedback(300·Gz(A), 1)` over the areas, by the core's parametric locus (which
/// also matches the branches from one value to the next).
pub fn w6(areas: &[f64]) -> Result<Locus> {
    let build = |a: f64| {
        let p = Pneumatic { area: a, ..BASE };
        let forward = series(&p.displacement()?, &gain(300.0)?)?;
        feedback(&forward, &gain(1.0)?, FeedbackSign::Negative)
    };
    parameter_locus("A", areas, &build)
}

/// W7's data: `t = linspace(0, 2, 1000)` and the noisy velocity `y_meas` (cm/s).
#[derive(Debug, Clone)]
pub struct Measured {
    /// The time grid.
    pub grid: TimeGrid,
    /// Measured velocity.
    pub y: Vec<f64>,
}

impl Measured {
    /// Read `data/w7_measured.csv` (`t_s, y_true_cm_s, noise_cm_s, y_meas_cm_s`).
    pub fn load() -> Result<Self> {
        let path = Path::new(PEER_DIR).join("data/w7_measured.csv");
        let text =
            std::fs::read_to_string(&path).map_err(|e| data_error(format!("{path:?}: {e}")))?;
        let mut t = Vec::new();
        let mut y = Vec::new();
        for line in text.lines().skip(1) {
            let cols: Vec<f64> = line
                .split(',')
                .map(|c| {
                    c.trim()
                        .parse::<f64>()
                        .map_err(|e| data_error(format!("{line}: {e}")))
                })
                .collect::<Result<_>>()?;
            t.push(cols[0]);
            y.push(cols[3]);
        }
        Ok(Self {
            grid: TimeGrid::from_times(&t)?,
            y,
        })
    }
}

/// W7's flow step Q0 (cm³/s).
pub const W7_FLOW: f64 = 100.0;
/// W7's start: the true (A, m, b_m, a_m) times (1.2, 0.8, 1.2, 1.5).
pub const W7_START: [f64; 4] = [72.0, 0.08, 1.56, 0.675];

/// W7: least-squares fit of (A, m, b_m, a_m) ≥ 1e-6 to the measured velocity step with the
/// core's Levenberg–Marquardt (scipy's default tolerances 1e-8, forward differences as '2-point').
/// Returns the fit and the number of residual calls (Jacobian points included).
pub fn w7(data: &Measured) -> Result<(Fit, usize)> {
    let mut calls = 0;
    let residuals = |x: &[f64]| -> Result<Vec<f64>> {
        calls += 1;
        let p = Pneumatic {
            area: x[0],
            mass: x[1],
            damping: x[2],
            leakage: x[3],
            ..BASE
        };
        let y = step_response(&p.velocity(W7_FLOW)?, data.grid)?.y;
        Ok(y.iter().zip(&data.y).map(|(a, b)| a - b).collect())
    };
    let bounds = Bounds::new(vec![1e-6; 4], vec![f64::INFINITY; 4])?;
    let fit = least_squares(
        residuals,
        &W7_START,
        &bounds,
        &LeastSquaresOptions::default(),
        no_progress,
    )?;
    Ok((fit, calls))
}

/// What one front-panel refresh computes.
#[derive(Debug, Clone)]
pub struct Refresh {
    /// Step responses of Gv and Gz.
    pub steps: (TimeResponse, TimeResponse),
    /// Bode of T, margins and Nyquist of L.
    pub frequency: Frequency,
    /// Poles and zeros of Gv, Gz and T.
    pub poles_zeros: [PolesZeros; 3],
}

/// W8: build the systems from the parameters, then W1, W2 and the poles and zeros of Gv, Gz, T.
pub fn w8(p: &Pneumatic, grids: &Grids) -> Result<Refresh> {
    let sys = pneumatic_loop(p)?;
    Ok(Refresh {
        steps: w1(&sys, grids)?,
        frequency: w2(&sys, grids)?,
        poles_zeros: [
            poles_zeros(&sys.gv)?,
            poles_zeros(&sys.gz)?,
            poles_zeros(&sys.closed)?,
        ],
    })
}

/// The peer's reference results ([`REFERENCE`]), for the check values.
pub fn reference() -> Result<serde_json::Value> {
    read_json(REFERENCE)
}
