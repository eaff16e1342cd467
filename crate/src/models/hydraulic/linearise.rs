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
use crate::models::hydraulic::rhs::{state, state_bound, Lhmpd, MAX_CURRENT, N_STATES};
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

/// Sub-intervals of the scan for the pilot's first equilibrium within its stroke: the force
/// balance is smooth there, and 4096 steps resolve its fold to 0.025 % of the stroke.
const PILOT_SCAN: usize = 4096;

/// The quasi-steady motion at constant current `i0` (A), solved stage by stage on the physics,
/// each stage a bracketed one-dimensional root (no Newton iteration that a stiff parameter
/// edge can throw off):
///
/// 1. the pilot, ẍ₁ = 0 at ẋ₁ = 0: g(x₁) = k_m·i₀ − k_e·x₁ − 2c_d²π·d·x₁·(p₀ − p₁(x₁)) depends
///    on x₁ alone. Its flow force folds inside the stroke (above about 0.11 A with the stand's
///    values the near equilibrium disappears and the pilot snaps past its stop, where r = ±1
///    and only the spring holds it: x₁ = k_m·i₀/k_e). The root taken is the **first** one from
///    x₁ = 0 in the direction of the current — the equilibrium a current raised slowly from 0
///    reaches (continuation along the stable branch), found by a scan of the stroke and
///    bisection, or past the stop where g is linear;
/// 2. the spool, ÿ = 0 at ẏ = 0: linear in y (the pilot's pressure difference against the
///    spring and the spool's flow force);
/// 3. the chamber and the load: ṗ_s = 0 is linear in ż, which gives ż(p_s); the load's force
///    balance z̈ = 0 along it is increasing in p_s (the pressure force grows, the velocity and
///    with it damping and friction fall), so its root is bracketed in |p_s| ≤ 10⁵ daN/cm² (the
///    model's own bound) and bisected to the last bit.
///
/// Fails (naming the parameters to change) only where the motion leaves the model's state
/// bounds: a pilot travel or chamber pressure the integrators would also call diverged.
pub fn operating_point(p: &HydraulicParams, i0: f64) -> Result<OperatingPoint> {
    let model = constant_current(p, i0)?;
    let f = |x: &DVector<f64>| model.derivatives(x.as_slice(), i0);
    let mut x = crate::models::hydraulic::rest_state(p);
    let none = |why: String| Error::Invalid {
        what: format!(
            "the LHMPD has no operating point at current = {} A: {why}",
            crate::error::short(i0)
        ),
    };

    // 1. The pilot: G(u) = s·ẍ₁(s·u) > 0 at u = 0 with s the current's sign; the spring alone
    // holds it by u = |k_m·i₀|/k_e (the flow force only ever opposes the travel).
    let s = if i0 < 0.0 { -1.0 } else { 1.0 };
    let pilot = |u: f64| {
        let mut at = x.clone();
        at[state::X1] = s * u;
        s * f(&at)[state::X1_DOT]
    };
    let reach = (p.k_m * i0).abs() / p.k_e;
    if reach > state_bound(state::X1) {
        return Err(none(format!(
            "the pilot would travel k_m·current/k_e = {} cm, beyond the model's bound of {} cm \
             (lower k_m or current, or raise k_e)",
            crate::error::short(reach),
            crate::error::short(state_bound(state::X1))
        )));
    }
    let stroke = reach.min(p.x0);
    let first = (1..=PILOT_SCAN)
        .map(|k| stroke * k as f64 / PILOT_SCAN as f64)
        .find(|&u| pilot(u) <= 0.0);
    let u = match first {
        _ if i0 == 0.0 => 0.0,
        Some(hi) => bisect(pilot, hi - stroke / PILOT_SCAN as f64, hi),
        None => bisect(pilot, stroke, reach),
    };
    x[state::X1] = s * u;

    // 2. The spool: ÿ is affine in y.
    x[state::Y] = affine_root(&mut x, state::Y, |x| f(x)[state::Y_DOT]);

    // 3. ż(p_s) from ṗ_s = 0 (affine in ż), then the load's balance in p_s.
    let load = |ps: f64| {
        let mut at = x.clone();
        at[state::P_S] = ps;
        at[state::Z_DOT] = affine_root(&mut at, state::Z_DOT, |x| f(x)[state::P_S]);
        f(&at)[state::Z_DOT]
    };
    let bound = state_bound(state::P_S);
    if !(load(-bound) < 0.0 && load(bound) > 0.0) {
        return Err(none(format!(
            "no steady chamber pressure within ±{} daN/cm²",
            crate::error::short(bound)
        )));
    }
    x[state::P_S] = bisect(|ps| -load(ps), -bound, bound);
    x[state::Z_DOT] = affine_root(&mut x, state::Z_DOT, |x| f(x)[state::P_S]);
    if !x.iter().all(|v| v.is_finite()) {
        return Err(none("a state is not finite".into()));
    }
    Ok(OperatingPoint {
        current: i0,
        state: x,
    })
}

/// The root of `g`, which is > 0 at `lo` and ≤ 0 at `hi` (either order), by bisection down to
/// adjacent floating-point numbers (at most about 2100 halvings; 60 for a bracket of one sign).
fn bisect(g: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..2200 {
        let mid = lo + 0.5 * (hi - lo);
        if mid == lo || mid == hi {
            break;
        }
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The value of state `k` that zeroes `g`, which is affine in it (its slope from the values at
/// 0 and 1); 0 where `g` does not depend on it.
fn affine_root(x: &mut DVector<f64>, k: usize, g: impl Fn(&DVector<f64>) -> f64) -> f64 {
    x[k] = 0.0;
    let g0 = g(x);
    x[k] = 1.0;
    let slope = g(x) - g0;
    x[k] = 0.0;
    if slope == 0.0 {
        0.0
    } else {
        -g0 / slope
    }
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
