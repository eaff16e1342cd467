//! The LHMPD right-hand side `dx/dt = f(x, i)` and its analytic input derivative.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};

use crate::error::Result;
use crate::models::hydraulic::HydraulicParams;
use crate::models::input::InputSignal;
use crate::ode::OdeSystem;

/// Number of states of the model.
pub const N_STATES: usize = 7;

/// Names of the states, in order: pilot position x₁ (cm), pilot velocity ẋ₁ (cm/s), distributor
/// spool position y (cm), its velocity ẏ (cm/s), chamber pressure p_s (daN/cm²), load
/// displacement z (cm), load velocity ż (cm/s).
pub const STATE_NAMES: [&str; N_STATES] = ["x1", "x1_dot", "y", "y_dot", "p_s", "z", "z_dot"];

/// Index of each state in the state vector.
pub mod state {
    /// Pilot position x₁ (cm).
    pub const X1: usize = 0;
    /// Pilot velocity ẋ₁ (cm/s).
    pub const X1_DOT: usize = 1;
    /// Distributor spool position y (cm).
    pub const Y: usize = 2;
    /// Distributor spool velocity ẏ (cm/s).
    pub const Y_DOT: usize = 3;
    /// Chamber pressure p_s (daN/cm²).
    pub const P_S: usize = 4;
    /// Load displacement z (cm).
    pub const Z: usize = 5;
    /// Load velocity ż (cm/s).
    pub const Z_DOT: usize = 6;
}

/// Largest spool current magnitude accepted in an input (A); the pilot saturates near 0.11 A.
pub const MAX_CURRENT: f64 = 1.0;

/// Largest magnitude accepted for each state before a run is declared diverged: positions
/// 1e3 cm, velocities 1e6 cm/s, pressure 1e5 daN/cm² (far outside anything physical).
const STATE_BOUNDS: [f64; N_STATES] = [1e3, 1e6, 1e3, 1e6, 1e5, 1e3, 1e6];

/// The bound of state `k` (see [`state`]) beyond which a run is declared diverged.
pub fn state_bound(k: usize) -> f64 {
    STATE_BOUNDS.get(k).copied().unwrap_or(f64::INFINITY)
}

/// The LHMPD driven by a spool current `i(t)` (A): the [`OdeSystem`] the integrators solve.
/// Constants derived from the parameters are computed once here.
#[derive(Debug, Clone)]
pub struct Lhmpd {
    p: HydraulicParams,
    input: InputSignal,
    /// 2c_d²π·d (cm), pilot flow-force gain.
    pilot_flow_force: f64,
    /// 2c_d²π·D (cm), distributor flow-force gain.
    spool_flow_force: f64,
    /// πD²/4 (cm²), distributor end area.
    spool_area: f64,
    /// 4c_d·tanφ·√(2/ρ), orifice gain (cm³/s per cm² per √(daN/cm²)).
    orifice: f64,
    a1: f64,
    a2: f64,
    /// 2E/V (daN/cm⁵), pressure rise per unit net flow.
    stiffness_oil: f64,
}

impl Lhmpd {
    /// Build the model after validating the parameters and the input (|current| ≤
    /// [`MAX_CURRENT`]).
    pub fn new(p: HydraulicParams, input: InputSignal) -> Result<Self> {
        p.validate()?;
        input.validate(MAX_CURRENT)?;
        let cd2 = p.c_d * p.c_d;
        Ok(Self {
            pilot_flow_force: 2.0 * cd2 * PI * p.d,
            spool_flow_force: 2.0 * cd2 * PI * p.dd,
            spool_area: PI * p.dd * p.dd / 4.0,
            orifice: 4.0 * p.c_d * p.phi.to_radians().tan() * (2.0 / p.rho).sqrt(),
            a1: p.area_piston(),
            a2: p.area_rod_side(),
            stiffness_oil: 2.0 * p.e / p.v,
            p,
            input,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &HydraulicParams {
        &self.p
    }

    /// The input signal.
    pub fn input(&self) -> &InputSignal {
        &self.input
    }

    /// `dx/dt` for state `x` and spool current `i` (A). The equations (see the module docs for
    /// the readings of the study's eq. 3):
    /// - r = clamp(x₁/x₀, −1, 1), Δp = p₁ − p₂ = p₀·2r/(1+r²), p₀ − p₁ = (p₀ − Δp)/2;
    /// - m·ẍ₁ = k_m·i − h·ẋ₁ − k_e·x₁ − 2c_d²π·d·x₁·(p₀ − p₁);
    /// - m_s·ÿ = Δp·πD²/4 − h_s·ẏ − k·y − 2c_d²π·D·y·(p₀ − p₁);
    /// - Q = 4c_d·tanφ·√(2/ρ)·y|y|·sgn(Δ)√|Δ|, Δ = p₀ − p_s (y ≥ 0) or p_s − p_tank (y < 0);
    /// - (V/2E)·ṗ_s = Q − A₁ż − a_m(p_s − p_r);
    /// - M·z̈ = F_p − b_m·ż − c_fu·tanh(ż/v_ε)·|F_p| − F, F_p = A₁p_s − A₂p_r.
    pub fn derivatives(&self, x: &[f64], i: f64) -> [f64; N_STATES] {
        let p = &self.p;
        let [x1, v1, y, vy, ps, _z, vz] = [x[0], x[1], x[2], x[3], x[4], x[5], x[6]];
        let r = (x1 / p.x0).clamp(-1.0, 1.0);
        let dp = p.p0 * 2.0 * r / (1.0 + r * r);
        let p0_minus_p1 = 0.5 * (p.p0 - dp);
        let a1 =
            (p.k_m * i - p.h * v1 - p.k_e * x1 - self.pilot_flow_force * x1 * p0_minus_p1) / p.m;
        let ay =
            (dp * self.spool_area - p.h_s * vy - p.k * y - self.spool_flow_force * y * p0_minus_p1)
                / p.m_s;
        let drop = if y >= 0.0 { p.p0 - ps } else { ps - p.p_tank };
        let q = self.orifice * y * y.abs() * drop.signum() * drop.abs().sqrt();
        let dps = self.stiffness_oil * (q - self.a1 * vz - p.a_m * (ps - p.p_r));
        let fp = self.a1 * ps - self.a2 * p.p_r;
        let friction = p.c_fu * (vz / p.v_eps).tanh() * fp.abs();
        let az = (fp - p.b_m * vz - friction - p.f) / p.mass_load;
        [v1, a1, vy, ay, dps, vz, az]
    }

    /// The analytic Jacobian `∂f/∂x` (7×7) of [`Lhmpd::derivatives`], term by term. Where the
    /// model is not differentiable the one-sided value is used: `∂r/∂x₁ = 0` at the pilot
    /// stop, and the orifice's `d√|Δ|/dΔ` is capped at `1/(2√1e-12)` at a vanishing drop.
    pub fn state_jacobian(&self, x: &[f64], j: &mut DMatrix<f64>) {
        use state::*;
        let p = &self.p;
        let (x1, y, ps, vz) = (x[X1], x[Y], x[P_S], x[Z_DOT]);
        let ratio = x1 / p.x0;
        let r = ratio.clamp(-1.0, 1.0);
        let dr_dx1 = if ratio.abs() < 1.0 { 1.0 / p.x0 } else { 0.0 };
        let dp = p.p0 * 2.0 * r / (1.0 + r * r);
        let ddp_dx1 = p.p0 * 2.0 * (1.0 - r * r) / (1.0 + r * r).powi(2) * dr_dx1;
        let q1 = 0.5 * (p.p0 - dp);
        let dq1_dx1 = -0.5 * ddp_dx1;
        j.fill(0.0);
        j[(X1, X1_DOT)] = 1.0;
        j[(X1_DOT, X1)] = (-p.k_e - self.pilot_flow_force * (q1 + x1 * dq1_dx1)) / p.m;
        j[(X1_DOT, X1_DOT)] = -p.h / p.m;
        j[(Y, Y_DOT)] = 1.0;
        j[(Y_DOT, X1)] = (self.spool_area * ddp_dx1 - self.spool_flow_force * y * dq1_dx1) / p.m_s;
        j[(Y_DOT, Y)] = (-p.k - self.spool_flow_force * q1) / p.m_s;
        j[(Y_DOT, Y_DOT)] = -p.h_s / p.m_s;
        let (drop, ddrop_dps) = if y >= 0.0 {
            (p.p0 - ps, -1.0)
        } else {
            (ps - p.p_tank, 1.0)
        };
        let root = drop.signum() * drop.abs().sqrt();
        let droot = 0.5 / drop.abs().max(1e-12).sqrt();
        j[(P_S, Y)] = self.stiffness_oil * self.orifice * 2.0 * y.abs() * root;
        j[(P_S, P_S)] =
            self.stiffness_oil * (self.orifice * y * y.abs() * droot * ddrop_dps - p.a_m);
        j[(P_S, Z_DOT)] = -self.stiffness_oil * self.a1;
        j[(Z, Z_DOT)] = 1.0;
        let fp = self.a1 * ps - self.a2 * p.p_r;
        let th = (vz / p.v_eps).tanh();
        j[(Z_DOT, P_S)] = self.a1 * (1.0 - p.c_fu * th * fp.signum()) / p.mass_load;
        j[(Z_DOT, Z_DOT)] = (-p.b_m - p.c_fu * fp.abs() * (1.0 - th * th) / p.v_eps) / p.mass_load;
    }

    /// ∂f/∂i: only the pilot acceleration depends on the current, with gain k_m/m.
    pub fn input_column(&self) -> DVector<f64> {
        let mut b = DVector::zeros(N_STATES);
        b[state::X1_DOT] = self.p.k_m / self.p.m;
        b
    }
}

impl OdeSystem for Lhmpd {
    fn dim(&self) -> usize {
        N_STATES
    }

    fn rhs(&self, t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        dx.copy_from_slice(&self.derivatives(x.as_slice(), self.input.value(t)));
        Ok(())
    }

    fn jacobian(&self, _t: f64, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<()> {
        self.state_jacobian(x.as_slice(), j);
        Ok(())
    }

    /// Exact: `∂f/∂t = ∂f/∂i · di/dt` with the input's right derivative.
    fn time_derivative(&self, t: f64, _x: &DVector<f64>, dfdt: &mut DVector<f64>) -> Result<()> {
        *dfdt = self.input_column() * self.input.slope(t);
        Ok(())
    }

    fn state_name(&self, i: usize) -> String {
        STATE_NAMES
            .get(i)
            .map_or_else(|| format!("x[{i}]"), |s| s.to_string())
    }

    fn state_bound(&self, i: usize) -> f64 {
        state_bound(i)
    }
}
