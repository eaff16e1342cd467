//! Linearisation of the LHMPD at an operating point into a state-space model.
//!
//! The load position z is a pure integrator (nothing in the model depends on z), so a constant
//! current has no equilibrium with ż ≠ 0; the natural operating point is the **quasi-steady
//! motion**: pilot and spool at rest (ẋ₁ = ẏ = 0, ẍ₁ = ÿ = 0), constant chamber pressure
//! (ṗ_s = 0) and constant load velocity (z̈ = 0), with z = 0 (any z gives the same model).
//! Every derivative except ż = v* vanishes there, so the linear model of the deviations
//! `δx = x − x*`, `δi = i − i₀` is exact to first order along the whole motion, and has one
//! pole at 0 (the integrator z).

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use crate::error::{in_range, Error, Result};
use crate::lti::StateSpace;
use crate::models::hydraulic::rhs::{state, Lhmpd, MAX_CURRENT, N_STATES};
use crate::models::hydraulic::HydraulicParams;
use crate::models::input::InputSignal;
use crate::ode::central_difference_jacobian;
use crate::params::{ParamKind, ParamSpec, Quantity};

/// Output of the linearised model (a deviation from the operating point).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum LinearOutput {
    /// Load displacement δz (cm).
    Displacement,
    /// Load velocity δż (cm/s).
    Velocity,
    /// Load acceleration δz̈ (cm/s²) = the z̈ row of A times δx.
    Acceleration,
    /// Pilot position δx₁ (cm).
    PilotPosition,
    /// Distributor spool position δy (cm).
    SpoolPosition,
    /// Chamber pressure δp_s (daN/cm²).
    Pressure,
}

/// A quasi-steady operating point (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingPoint {
    /// Constant spool current i₀ (A).
    pub current: f64,
    /// State x* (z = 0).
    pub state: DVector<f64>,
}

/// The spool current the motor is linearised at (A; the seed notes' 0.06 A by default).
pub const OPERATING_CURRENT_SPEC: ParamSpec = ParamSpec::new(
    "current",
    "i₀",
    "operating current",
    Quantity::Current,
    (0.06, -MAX_CURRENT, MAX_CURRENT),
    "Constant spool current of the operating point the motor is linearised at.",
    ParamKind::Functional,
);

/// Relative central-difference step, ≈ ε^{1/3} (balances O(δ²) truncation with round-off).
const REL_STEP: f64 = 6e-6;
/// Typical magnitudes of the states, giving each a step sized to its physics even where it is
/// zero at the operating point: positions 0.1 cm, velocities 10 cm/s, pressure p₀, z 1 cm.
fn state_scales(p: &HydraulicParams) -> DVector<f64> {
    DVector::from_vec(vec![0.1, 10.0, 0.1, 10.0, p.p0, 1.0, 10.0])
}

fn constant_current(p: &HydraulicParams, i0: f64) -> Result<Lhmpd> {
    in_range("current", i0, -MAX_CURRENT, MAX_CURRENT)?;
    let input = InputSignal::Step {
        base: i0,
        amplitude: 0.0,
        t_start: 0.0,
    };
    Lhmpd::new(p.clone(), input)
}

/// Indices of the unknowns of the quasi-steady point and of the equations that vanish there.
const UNKNOWNS: [usize; 4] = [state::X1, state::Y, state::P_S, state::Z_DOT];
const EQUATIONS: [usize; 4] = [state::X1_DOT, state::Y_DOT, state::P_S, state::Z_DOT];

/// The quasi-steady motion at constant current `i0` (A), by damped Newton iteration on
/// ẍ₁ = ÿ = ṗ_s = z̈ = 0 for (x₁, y, p_s, ż), started from the rest state. Fails with
/// [`Error::NoConvergence`] where no such motion exists (above about 0.11 A the pilot's static
/// characteristic folds and it snaps to its stop).
pub fn operating_point(p: &HydraulicParams, i0: f64) -> Result<OperatingPoint> {
    let model = constant_current(p, i0)?;
    let scale = state_scales(p);
    let mut x = crate::models::hydraulic::rest_state(p);
    let residual = |x: &DVector<f64>| -> DVector<f64> {
        let f = model.derivatives(x.as_slice(), i0);
        DVector::from_iterator(4, EQUATIONS.iter().map(|&e| f[e]))
    };
    for _ in 0..100 {
        let r = residual(&x);
        let mut jac = DMatrix::zeros(4, 4);
        for (c, &u) in UNKNOWNS.iter().enumerate() {
            let delta = REL_STEP * x[u].abs().max(scale[u]);
            let mut xp = x.clone();
            xp[u] += delta;
            let mut xm = x.clone();
            xm[u] -= delta;
            jac.set_column(c, &((residual(&xp) - residual(&xm)) / (2.0 * delta)));
        }
        let step = jac.lu().solve(&(-&r)).ok_or_else(|| Error::NoConvergence {
            what: format!(
                "LHMPD operating point at current = {} A (singular Jacobian)",
                crate::error::short(i0)
            ),
        })?;
        let mut lambda = 1.0;
        let r0 = r.norm();
        loop {
            let mut trial = x.clone();
            for (c, &u) in UNKNOWNS.iter().enumerate() {
                trial[u] += lambda * step[c];
            }
            if residual(&trial).norm() < r0 || lambda < 1e-4 {
                x = trial;
                break;
            }
            lambda *= 0.5;
        }
        let converged = UNKNOWNS
            .iter()
            .enumerate()
            .all(|(c, &u)| (lambda * step[c]).abs() <= 1e-13 * x[u].abs().max(scale[u]));
        if converged {
            return Ok(OperatingPoint {
                current: i0,
                state: x,
            });
        }
    }
    Err(Error::NoConvergence {
        what: format!(
            "LHMPD operating point at current = {} A",
            crate::error::short(i0)
        ),
    })
}

/// Linearise at current `i0` (A) and state `x_op` into `δẋ = A δx + B δi`, `δy = C δx + D δi`.
/// `A` is the central-difference Jacobian (relative step 6e-6 of each state's magnitude or
/// typical scale); `B = ∂f/∂i` is exact (only ẍ₁ depends on i, with gain k_m/m). Any `x_op` is
/// accepted; only at a quasi-steady point does the model describe deviations along a motion.
pub fn linearise(
    p: &HydraulicParams,
    i0: f64,
    x_op: &DVector<f64>,
    output: LinearOutput,
) -> Result<StateSpace> {
    let model = constant_current(p, i0)?;
    if x_op.len() != N_STATES {
        return Err(Error::Dimension {
            field: "x_op".into(),
            expected: format!("{N_STATES}"),
            got: format!("{}", x_op.len()),
        });
    }
    crate::error::all_finite("x_op", x_op.as_slice())?;
    let mut a = DMatrix::zeros(N_STATES, N_STATES);
    central_difference_jacobian(&model, 0.0, x_op, &state_scales(p), REL_STEP, &mut a)?;
    let b = model.input_column();
    let unit = |k: usize| RowDVector::from_fn(N_STATES, |_, j| if j == k { 1.0 } else { 0.0 });
    let (c, d) = match output {
        LinearOutput::Displacement => (unit(state::Z), 0.0),
        LinearOutput::Velocity => (unit(state::Z_DOT), 0.0),
        LinearOutput::Acceleration => (a.row(state::Z_DOT).into_owned(), b[state::Z_DOT]),
        LinearOutput::PilotPosition => (unit(state::X1), 0.0),
        LinearOutput::SpoolPosition => (unit(state::Y), 0.0),
        LinearOutput::Pressure => (unit(state::P_S), 0.0),
    };
    StateSpace::new(a, b, c, d, 0.0)
}

/// Linearise at the quasi-steady motion for current `i0` (see [`operating_point`]).
pub fn linearise_at_current(
    p: &HydraulicParams,
    i0: f64,
    output: LinearOutput,
) -> Result<(OperatingPoint, StateSpace)> {
    let op = operating_point(p, i0)?;
    let ss = linearise(p, i0, &op.state, output)?;
    Ok((op, ss))
}
