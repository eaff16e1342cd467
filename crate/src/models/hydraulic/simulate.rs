//! Time simulation of the LHMPD: the load's three characteristics plus spools and pressure.

use nalgebra::DVector;
use serde::Serialize;

use crate::error::{in_range, Result};
use crate::models::hydraulic::rhs::{state, Lhmpd, N_STATES};
use crate::models::hydraulic::HydraulicParams;
use crate::ode::{solve, Options, Stats};

/// Longest simulated time (s).
pub const MAX_SIM_TIME: f64 = 100.0;

/// Trajectories on a uniform time grid, internal units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HydraulicResponse {
    /// Time (s).
    pub t: Vec<f64>,
    /// Spool current i(t) (A).
    pub current: Vec<f64>,
    /// Load displacement z (cm).
    pub displacement: Vec<f64>,
    /// Load velocity ż (cm/s).
    pub velocity: Vec<f64>,
    /// Load acceleration z̈ (cm/s²), evaluated from the right-hand side (not differenced).
    pub acceleration: Vec<f64>,
    /// Pilot position x₁ (cm).
    pub pilot_position: Vec<f64>,
    /// Distributor spool position y (cm).
    pub spool_position: Vec<f64>,
    /// Chamber pressure p_s (daN/cm²).
    pub pressure: Vec<f64>,
    /// Solver statistics (steps, evaluations, method used).
    pub stats: Stats,
}

/// The drive at rest with no current: spools centred, load still, chamber at the return
/// pressure p_r (the steady state of the chamber when no oil flows).
pub fn rest_state(p: &HydraulicParams) -> DVector<f64> {
    let mut x = DVector::zeros(N_STATES);
    x[state::P_S] = p.p_r;
    x
}

/// Simulate `model` from `x0` over `[0, t_end]` (t_end in (0, [`MAX_SIM_TIME`]] s). The input's
/// edges are added to `options.breakpoints`; tolerances, method and grid come from `options`.
pub fn simulate(
    model: &Lhmpd,
    x0: &DVector<f64>,
    t_end: f64,
    options: &Options,
) -> Result<HydraulicResponse> {
    in_range("t_end", t_end, 1e-6, MAX_SIM_TIME)?;
    let mut opts = options.clone();
    opts.breakpoints.extend(model.input().breakpoints());
    let sol = solve(model, 0.0, x0, t_end, &opts)?;
    let column = |k: usize| sol.x.iter().map(|x| x[k]).collect::<Vec<_>>();
    let current: Vec<f64> = sol.t.iter().map(|&t| model.input().value(t)).collect();
    let acceleration = sol
        .x
        .iter()
        .zip(&current)
        .map(|(x, &i)| model.derivatives(x.as_slice(), i)[state::Z_DOT])
        .collect();
    Ok(HydraulicResponse {
        displacement: column(state::Z),
        velocity: column(state::Z_DOT),
        pilot_position: column(state::X1),
        spool_position: column(state::Y),
        pressure: column(state::P_S),
        acceleration,
        current,
        t: sol.t,
        stats: sol.stats,
    })
}
