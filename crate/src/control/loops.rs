//! Loops around a plant: open loop, unity feedback, feedback through a PT1 transducer, with the
//! load-force disturbance as a second input and electrical corrections
//! ([`Compensators`]) anywhere in the loop.
//!
//! Signals: reference r, disturbance d (load force), plant output z, measurement y = H·z with
//! H = H_c·H_s (the correction on the measurement in series with the sensor), law output
//! v = C_r·F·r − C_y·y (a two-degree-of-freedom law, [`TwoDof`], behind the prefilter F), drive
//! command u = K_f·v (the forward correction):
//!
//! ```text
//!                         d ──► P_d ──┐
//!  r ─► F ─► (+) ─► C ─► K_f ─u─► P ─(+)─► z
//!             ▲−                         │
//!             └──── H_c ◄── H_s ◄────────┘        (C: C_r on the set point, C_y on y)
//! ```
//!
//! Realised in one state space `[x_plant, x_forward, x_sensor, x_feedback, x_controller]`, so
//! every channel shares the closed-loop poles (the prefilter's poles are added to z/r and u/r
//! only; the reported closed-loop poles are those of z/r):
//!
//! ```text
//! closed:  z/r = F·P·K_f·C_r/(1 + L),   z/d = P_d/(1 + L),   u/r = F·K_f·C_r/(1 + L),
//!          L = C_y·K_f·P·H_c·H_s (loop broken at the law's output),
//!          S = 1/(1 + L),  T = L/(1 + L)
//! open:    z/r = F·P·K_f·C_r,    z/d = P_d,    u/r = F·K_f·C_r
//! ```
//!
//! The controller's two paths share one observable canonical realisation (Kailath, *Linear
//! Systems*, 1980, §2.1), so the integrator of a PI is one state, not two. States nothing reads
//! (the position of a drive observed by its velocity) are left out of every channel.

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use crate::control::compensators::Compensators;
use crate::control::laws::TwoDof;
use crate::control::plant::{read_states, Plant};
use crate::error::{in_range, Result};
use crate::lti::{feedback, series, FeedbackSign, StateSpace, TransferFunction};

/// A first-order measuring transducer `H = K_s/(T_s·s + 1)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Sensor {
    /// Static gain K_s (measurement units per output unit), in [1e-6, 1e6].
    #[serde(rename = "K")]
    pub gain: f64,
    /// Time constant T_s (s), in [0, 1e4]; 0 is an ideal (static) sensor.
    #[serde(rename = "T")]
    pub time_constant: f64,
}

impl Sensor {
    /// `H(s)` in state space (order 0 when `T_s = 0`).
    pub fn state_space(&self) -> Result<StateSpace> {
        in_range("sensor.K", self.gain, 1e-6, 1e6)?;
        in_range("sensor.T", self.time_constant, 0.0, 1e4)?;
        if self.time_constant == 0.0 {
            return static_gain(self.gain);
        }
        TransferFunction::new(&[self.gain], &[self.time_constant, 1.0], 0.0)?.to_state_space()
    }
}

/// Open or closed loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Structure {
    /// No feedback: the reference drives the plant through `C_r`.
    Open,
    /// Negative feedback of the (sensed) output.
    Closed,
}

/// The realised loop: each channel as a SISO state space over the same closed-loop states.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopSystems {
    /// `z/r`.
    pub reference: StateSpace,
    /// `z/d` (the load force), when the plant has that input.
    pub disturbance: Option<StateSpace>,
    /// `u/r`, the command the drive receives for a reference step.
    pub command: StateSpace,
    /// The loop transfer function `L = C_y·H·P`.
    pub loop_tf: StateSpace,
    /// Sensitivity `S = 1/(1 + L)`.
    pub sensitivity: StateSpace,
    /// Complementary sensitivity `T = L/(1 + L)`.
    pub complementary: StateSpace,
}

fn static_gain(k: f64) -> Result<StateSpace> {
    StateSpace::new(
        DMatrix::zeros(0, 0),
        DVector::zeros(0),
        RowDVector::zeros(0),
        k,
        0.0,
    )
}

/// Observable canonical form of `C_r` and `C_y` over their common monic denominator:
/// `(A, B_r, B_y, C, D_r, D_y)` with `u = C·x_c + D_r·r − D_y·y`, `ẋ_c = A·x_c + B_r·r − B_y·y`.
pub(crate) struct Realisation {
    pub a: DMatrix<f64>,
    pub b_r: DVector<f64>,
    pub b_y: DVector<f64>,
    pub c: RowDVector<f64>,
    pub d_r: f64,
    pub d_y: f64,
}

pub(crate) fn realise(law: &TwoDof) -> Realisation {
    let den = law.measurement.den().coeffs();
    let a0 = den[0];
    let n = den.len() - 1;
    let column = |tf: &TransferFunction| -> (DVector<f64>, f64) {
        let mut b = vec![0.0; n + 1];
        let num = tf.num().coeffs();
        if !tf.num().is_zero() {
            b[n + 1 - num.len()..].copy_from_slice(num);
        }
        let d = b[0] / a0;
        (
            DVector::from_fn(n, |i, _| b[i + 1] / a0 - den[i + 1] / a0 * d),
            d,
        )
    };
    let mut a = DMatrix::zeros(n, n);
    for i in 0..n {
        a[(i, 0)] = -den[i + 1] / a0;
        if i + 1 < n {
            a[(i, i + 1)] = 1.0;
        }
    }
    let (b_r, d_r) = column(&law.reference);
    let (b_y, d_y) = column(&law.measurement);
    let c = RowDVector::from_fn(n, |_, j| if j == 0 { 1.0 } else { 0.0 });
    Realisation {
        a,
        b_r,
        b_y,
        c,
        d_r,
        d_y,
    }
}

/// Realise every channel of the loop without compensators (see the module docs).
/// `sensor = None` is unity feedback.
pub fn build_loop(
    plant: &Plant,
    law: &TwoDof,
    structure: Structure,
    sensor: Option<&Sensor>,
) -> Result<LoopSystems> {
    build_compensated_loop(plant, law, structure, sensor, &Compensators::default())
}

/// Realise every channel of the loop with its electrical corrections (see the module docs).
/// `sensor = None` is unity feedback; a compensator must have no dead time left (see
/// [`crate::control::compensators::realise_compensator`]).
pub fn build_compensated_loop(
    plant: &Plant,
    law: &TwoDof,
    structure: Structure,
    sensor: Option<&Sensor>,
    compensators: &Compensators,
) -> Result<LoopSystems> {
    let mut h = match sensor {
        Some(s) => s.state_space()?,
        None => static_gain(1.0)?,
    };
    if let Some(h_c) = &compensators.feedback {
        h = series(&h, h_c)?;
    }
    let one = static_gain(1.0)?;
    let k_f = compensators.forward.as_ref().unwrap_or(&one);
    let plant = &with_forward(plant, k_f);
    let k = realise(law);
    let (np, nh, nc) = (plant.order(), h.order(), k.a.nrows());
    let closed = if structure == Structure::Closed {
        1.0
    } else {
        0.0
    };
    let n = np + nh + nc;
    let (ip, ih, ic) = (0, np, np + nh);
    // y = C_h·x_h + D_h·(C_p·x_p + D_d·d): the measurement as a row over the states.
    let mut y_row = RowDVector::zeros(n);
    y_row.columns_mut(ih, nh).copy_from(&h.c);
    y_row.columns_mut(ip, np).copy_from(&(&plant.c * h.d));
    let y_d = h.d * plant.d_d;
    // u = C_c·x_c + D_r·r − closed·D_y·y.
    let mut u_row = RowDVector::zeros(n);
    u_row.columns_mut(ic, nc).copy_from(&k.c);
    let u_row = u_row - &y_row * (closed * k.d_y);
    let (u_r, u_d) = (k.d_r, -closed * k.d_y * y_d);
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((ip, ip), (np, np)).copy_from(&plant.a);
    a.view_mut((ih, ih), (nh, nh)).copy_from(&h.a);
    a.view_mut((ih, ip), (nh, np)).copy_from(&(&h.b * &plant.c));
    a.view_mut((ic, ic), (nc, nc)).copy_from(&k.a);
    let ctrl_y = &k.b_y * (-closed);
    let a = a + embed(&plant.b_u, ip, n) * &u_row + embed(&ctrl_y, ic, n) * &y_row;
    let mut b_r = embed(&plant.b_u, ip, n) * u_r;
    b_r += embed(&k.b_r, ic, n);
    let b_d = plant.b_d.as_ref().map(|bd| {
        embed(bd, ip, n)
            + embed(&plant.b_u, ip, n) * u_d
            + embed(&h.b, ih, n) * plant.d_d
            + embed(&ctrl_y, ic, n) * y_d
    });
    let mut z_row = RowDVector::zeros(n);
    z_row.columns_mut(ip, np).copy_from(&plant.c);
    // The drive command u = C_f·x_f + D_f·v behind the forward correction (v = the law's output).
    let nf = k_f.order();
    let mut cmd_row = &u_row * k_f.d;
    let mut x_f = cmd_row.columns_mut(np - nf, nf);
    x_f += &k_f.c;
    let cmd_r = k_f.d * u_r;
    crate::error::all_finite("closed-loop A", a.as_slice())?;
    let keep = read_states(&a, &[&z_row, &cmd_row]);
    let a = a.select_rows(&keep).select_columns(&keep);
    let (z_row, cmd_row) = (z_row.select_columns(&keep), cmd_row.select_columns(&keep));
    let reference = StateSpace::new(a.clone(), b_r.select_rows(&keep), z_row.clone(), 0.0, 0.0)?;
    let command = StateSpace::new(a.clone(), b_r.select_rows(&keep), cmd_row, cmd_r, 0.0)?;
    let (reference, command) = match &compensators.prefilter {
        Some(f) => (series(f, &reference)?, series(f, &command)?),
        None => (reference, command),
    };
    let disturbance = b_d
        .map(|b| StateSpace::new(a.clone(), b.select_rows(&keep), z_row, plant.d_d, 0.0))
        .transpose()?;
    let c_y = law.measurement.to_state_space()?;
    // Signal order u → P → H → C_y would put the controller's large feed-through after the
    // plant's states and cost ~1e-7 relative accuracy at high frequency; C_y → P → H keeps the
    // exact response to ~1e-13 (same SISO product).
    let loop_tf = series(&series(&c_y, &plant.command()?)?, &h)?;
    Ok(LoopSystems {
        reference,
        disturbance,
        command,
        sensitivity: feedback(&one, &loop_tf, FeedbackSign::Negative)?,
        complementary: feedback(&loop_tf, &one, FeedbackSign::Negative)?,
        loop_tf,
    })
}

/// The plant behind the forward correction `K_f`: states `[x_plant, x_forward]`, input the
/// law's output, the same disturbance input, output and mechanical port.
fn with_forward(plant: &Plant, k_f: &StateSpace) -> Plant {
    let (np, nf) = (plant.order(), k_f.order());
    let n = np + nf;
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((0, 0), (np, np)).copy_from(&plant.a);
    a.view_mut((0, np), (np, nf))
        .copy_from(&(&plant.b_u * &k_f.c));
    a.view_mut((np, np), (nf, nf)).copy_from(&k_f.a);
    let mut b_u = embed(&(&plant.b_u * k_f.d), 0, n);
    b_u.rows_mut(np, nf).copy_from(&k_f.b);
    let mut c = RowDVector::zeros(n);
    c.columns_mut(0, np).copy_from(&plant.c);
    Plant {
        a,
        b_u,
        b_d: plant.b_d.as_ref().map(|b| embed(b, 0, n)),
        c,
        d_d: plant.d_d,
        port: plant.port,
    }
}

/// `v` placed at rows `at..at+len` of an n-vector.
fn embed(v: &DVector<f64>, at: usize, n: usize) -> DVector<f64> {
    let mut out = DVector::zeros(n);
    out.rows_mut(at, v.len()).copy_from(v);
    out
}
