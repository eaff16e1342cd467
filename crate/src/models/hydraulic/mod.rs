//! The nonlinear linear hydraulic motor with proportional distribution (LHMPD) of the study
//! (eq. 3): a solenoid-driven pilot valve, a distributor spool, a metering orifice, the motor
//! chamber and the load.
//!
//! # State, input, units
//! State `[x₁, ẋ₁, y, ẏ, p_s, z, ż]` (see [`STATE_NAMES`]), input the spool current `i` (A).
//! Internal units daN–cm–s: lengths cm (the study's mm values are converted: d = 1 cm,
//! x₀ = 0.07 cm, D = 1.6 cm, D_m = 6.3 cm), pressure daN/cm², mass daN·s²/cm, flow cm³/s.
//!
//! # Readings of the garbled equations (following the shared seed notes; each checked here)
//! - **Pilot**: the printed `k_m·i̇` is `k_m·i` (a force balance; the derivative of the current
//!   would give the wrong units). The flow-force term `2c_d²π·l·x₁(p₀ − p₁)` uses the
//!   undefined `l`; we read `l = d`, the pilot diameter, which the study lists but otherwise
//!   never uses, and which makes the pilot's term the same form as the distributor's
//!   `2c_d²π·D·y(p₀ − p₁)`. So there is no separate `l` parameter.
//! - **Pressure split**: `p₁ − p₂ = p₀·2r/(1 + r²)` with `r = x₁/x₀` **clipped to ±1** (the
//!   pilot's stop at its full travel x₀) and `p₁ + p₂ = p₀`, so `p₀ − p₁ = (p₀ − Δp)/2`.
//! - **Distributor flow force**: the printed `2c_d²πD(p₀ − p₁)` is not a force (missing a
//!   length); we multiply by `y`, as in the pilot.
//! - **Orifice**: `y²` would lose the direction of the spool; we use `y|y|`, with the drop
//!   `p₀ − p_s` when `y ≥ 0` (supply to chamber) and `p_s − p_tank` when `y < 0` (chamber to
//!   tank). The root is taken as `sgn(Δ)√|Δ|` so reversed drops give reversed flow instead
//!   of a NaN.
//! - **Chamber and load**: the printed `p₀` in `a_m(p₀ − p_r)` and `A₁p₀ − A₂p_r` must be the
//!   chamber pressure `p_s` (with p₀ the motor force would be constant and the chamber
//!   equation would not couple to the load). The friction uses the magnitude `|A₁p_s − A₂p_r|`.
//! - **Load damping**: the study's value list gives `b_m` ("linear loss gradient of the force
//!   proportional with the LHM velocity", 0.3 daN·s/cm) while its equation writes `H`; they are
//!   the same coefficient, so the model has one parameter `b_m` and **H ≡ b_m**. With it the
//!   linearisation at i = 0.06 A reproduces the poles stated in the seed notes.
//!
//! # Coulomb friction
//! `sgn(ż)` is replaced by `tanh(ż/v_ε)`, `v_ε` = 0.01 cm/s by default (editable parameter
//! `v_eps`): below v_ε the friction acts as a stiff viscous term `c_fu|F_p|/v_ε`, so the
//! right-hand side stays smooth and implicit or explicit solvers do not chatter at reversals.
//! The price is creep instead of true sticking: a load held by friction against a net force
//! `F_n < c_fu|F_p|` drifts at `ż = v_ε·artanh(F_n / (c_fu|F_p|))` (5.5e-5 cm/s at rest with
//! the defaults), and each velocity reversal costs a few small steps to cross the band.
//!
//! # Assumed values
//! The study omits E, c_d, k, h_s, c_fu, ρ, F, the rod diameter, p_r and p_tank; the defaults
//! (marked `assumed` in [`SPECS`]) are E = 14000 daN/cm², c_d = 0.62, k = 50 daN/cm,
//! h_s = 0.2 daN·s/cm, c_fu = 0.03, ρ = 8.7e-7 daN·s²/cm⁴, F = 10 daN, rod 36 mm (A₂ ≈ 21 cm²),
//! p_r = 1 daN/cm², p_tank = 0.

mod linearise;
mod params;
mod rhs;
mod simulate;

pub use linearise::{
    linearise, linearise_at_current, operating_point, LinearOutput, OperatingPoint,
    OPERATING_CURRENT_SPEC,
};
pub use params::{HydraulicParams, SPECS};
pub use rhs::{state, Lhmpd, MAX_CURRENT, N_STATES, STATE_NAMES};
pub use simulate::{rest_state, simulate, HydraulicResponse, MAX_SIM_TIME};
