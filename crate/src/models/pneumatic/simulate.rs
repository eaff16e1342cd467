//! Time simulation of the LPM between its end stops.
//!
//! **Stop model: inelastic end stops.** The piston travels on `[0, stroke]`. When it reaches a
//! stop, z is clamped to the stop and ż is set to 0 (a perfectly inelastic impact: the stop
//! absorbs the momentum; the impact's force impulse is not part of the acceleration output).
//! While resting on a stop the chamber keeps filling (`c·dΔp/dt = Q − a_m·Δp`) and the piston
//! stays until the pressure force turns away from the stop: it leaves the lower stop when
//! `A·Δp > F`, the upper one when `A·Δp < F`. The run starts at rest on the lower stop with
//! Δp = 0.
//!
//! **Integration.** Between events the model is linear and the input is linear in time (every
//! input kink is a breakpoint), so each piece is integrated with the classical fourth-order
//! Runge–Kutta method (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.1) at a step
//! `h ≤ 0.02/|λ|_max` (local error ≈ (h·|λ|)⁵/120 ≈ 3e-11 relative). Steps never cross an input
//! breakpoint, and a stop contact or release inside a step is located by bisection on the
//! step length to 1e-12 of the step.

use serde::Serialize;

use crate::error::{in_range, Error, Result};
use crate::models::input::InputSignal;
use crate::models::pneumatic::{Lpm, FLOW_INPUT};

/// Longest simulated time (s).
pub const MAX_SIM_TIME: f64 = 1e4;

/// Samples of one simulation, all vectors of equal length, daN–cm–s.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LpmResponse {
    /// Sample times (s), uniform from 0.
    pub t: Vec<f64>,
    /// Piston travel z (cm), always within `[0, stroke]`.
    pub displacement: Vec<f64>,
    /// ż (cm/s).
    pub velocity: Vec<f64>,
    /// z̈ (cm/s²); 0 while resting on a stop.
    pub acceleration: Vec<f64>,
    /// Pressure difference Δp (daN/cm²).
    pub pressure: Vec<f64>,
    /// The input flow Q(t) (cm³/s).
    pub flow: Vec<f64>,
    /// Every impact on an end stop.
    pub stops: Vec<LpmStop>,
}

/// One impact on an end stop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct LpmStop {
    /// Time of contact (s).
    pub time: f64,
    /// The stop reached (cm): 0 or the stroke.
    pub position: f64,
    /// Velocity just before the impact (cm/s), absorbed by the stop.
    pub impact_velocity: f64,
}

/// Where the piston is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Free,
    AtLower,
    AtUpper,
}

/// Largest number of output samples and of internal steps a simulation may take.
const MAX_SAMPLES: usize = 1_000_001;
const MAX_STEPS: usize = 20_000_000;
/// Most stop events (contacts + releases) accepted before reporting chattering.
const MAX_EVENTS: usize = 100_000;

/// `[z, ż, Δp]`.
type State = [f64; 3];

impl Lpm {
    /// Simulate from rest on the lower stop for `t_end` s (≤ 10⁴), sampled every `dt` s, with
    /// the flow `input` in cm³/s (its base and amplitude at most [`FLOW_INPUT`]`.max`). Errors
    /// name the offending field (`input.amplitude`, `t_end`, `dt`) and its range.
    pub fn simulate(&self, input: &InputSignal, t_end: f64, dt: f64) -> Result<LpmResponse> {
        self.validate()?;
        input.validate(FLOW_INPUT.max)?;
        let flow = |t: f64| (input.value(t), input.slope(t));
        self.simulate_piecewise(&flow, &input.breakpoints(), t_end, dt)
    }

    /// [`Self::simulate`] for any flow `input(t) = (Q, dQ/dt)` that is linear between
    /// consecutive `breakpoints` (s).
    fn simulate_piecewise(
        &self,
        input: &dyn Fn(f64) -> (f64, f64),
        breakpoints: &[f64],
        t_end: f64,
        dt: f64,
    ) -> Result<LpmResponse> {
        in_range("t_end", t_end, 1e-6, MAX_SIM_TIME)?;
        in_range("dt", dt, t_end / (MAX_SAMPLES - 1) as f64, t_end)?;
        let samples = (t_end / dt).round() as usize + 1;
        let h_max = dt.min(0.02 / self.fastest_mode());
        if (t_end / h_max) as usize > MAX_STEPS {
            return Err(Error::Invalid {
                what: format!("t_end = {t_end} s needs more than {MAX_STEPS} steps"),
            });
        }
        let mut out = LpmResponse {
            t: Vec::with_capacity(samples),
            displacement: Vec::with_capacity(samples),
            velocity: Vec::with_capacity(samples),
            acceleration: Vec::with_capacity(samples),
            pressure: Vec::with_capacity(samples),
            flow: Vec::with_capacity(samples),
            stops: Vec::new(),
        };
        let mut x: State = [0.0; 3];
        let mut mode = if self.event(&x, Mode::AtLower) >= 0.0 {
            Mode::AtLower
        } else {
            Mode::Free
        };
        let mut t = 0.0;
        let mut events = 0;
        self.record(&mut out, t, &x, mode, input(t).0);
        for k in 1..samples {
            let target = k as f64 * dt;
            while t < target {
                let next_break = breakpoints.iter().copied().find(|b| *b > t);
                let t_next = next_break.map_or(target, |b| b.min(target)).min(t + h_max);
                let (u, slope) = input(t);
                let step = |x: &State, mode, tau| self.rk4(x, mode, tau, u, slope);
                let h = t_next - t;
                let x_new = step(&x, mode, h);
                if self.event(&x_new, mode) >= 0.0 {
                    x = x_new;
                    t = t_next;
                    continue;
                }
                // Bisect for the first step length at which the event function is negative.
                let (mut lo, mut hi) = (0.0, h);
                while hi - lo > 1e-12 * h {
                    let mid = 0.5 * (lo + hi);
                    if self.event(&step(&x, mode, mid), mode) >= 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                x = step(&x, mode, hi);
                t += hi;
                mode = self.transition(&mut x, mode, t, &mut out);
                events += 1;
                if events > MAX_EVENTS {
                    return Err(Error::Simulation {
                        time: t,
                        reason: format!("more than {MAX_EVENTS} end-stop events (chattering)"),
                    });
                }
            }
            t = target;
            if x.iter().any(|v| !v.is_finite()) {
                return Err(Error::Simulation {
                    time: t,
                    reason: "the state is no longer finite".into(),
                });
            }
            self.record(&mut out, t, &x, mode, input(t).0);
        }
        Ok(out)
    }

    /// Largest |eigenvalue| of the free motion: the roots of the eq. (2) bracket (and 0).
    fn fastest_mode(&self) -> f64 {
        let [a2, a1, a0] = self.characteristic();
        let disc = (a1 * a1 - 4.0 * a2 * a0).max(0.0);
        self.natural_frequency()
            .max((a1 + disc.sqrt()) / (2.0 * a2))
    }

    /// `dx/dt` in `mode` at flow `q`.
    fn rhs(&self, x: &State, mode: Mode, q: f64) -> State {
        let [_, v, dp] = *x;
        let c = self.capacitance();
        match mode {
            Mode::Free => [
                v,
                (self.area * dp - self.damping * v - self.force) / self.mass,
                (q - self.area * v - self.leakage * dp) / c,
            ],
            Mode::AtLower | Mode::AtUpper => [0.0, 0.0, (q - self.leakage * dp) / c],
        }
    }

    /// One classical RK4 step of length `h` with the flow `u + slope·τ` over the step.
    fn rk4(&self, x: &State, mode: Mode, h: f64, u: f64, slope: f64) -> State {
        let add =
            |x: &State, k: &State, f: f64| [x[0] + f * k[0], x[1] + f * k[1], x[2] + f * k[2]];
        let k1 = self.rhs(x, mode, u);
        let k2 = self.rhs(&add(x, &k1, h / 2.0), mode, u + slope * h / 2.0);
        let k3 = self.rhs(&add(x, &k2, h / 2.0), mode, u + slope * h / 2.0);
        let k4 = self.rhs(&add(x, &k3, h), mode, u + slope * h);
        std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// Non-negative while `mode` holds: the distance to the nearer stop when free, the force
    /// pressing the piston onto the stop when resting.
    fn event(&self, x: &State, mode: Mode) -> f64 {
        let push = self.area * x[2] - self.force;
        match mode {
            Mode::Free => x[0].min(self.stroke - x[0]),
            Mode::AtLower => -push,
            Mode::AtUpper => push,
        }
    }

    /// Apply a contact (clamp, absorb the velocity, log it) or a release; return the new mode.
    fn transition(&self, x: &mut State, mode: Mode, t: f64, out: &mut LpmResponse) -> Mode {
        match mode {
            Mode::Free => {
                let (position, new_mode) = if x[0] <= 0.5 * self.stroke {
                    (0.0, Mode::AtLower)
                } else {
                    (self.stroke, Mode::AtUpper)
                };
                out.stops.push(LpmStop {
                    time: t,
                    position,
                    impact_velocity: x[1],
                });
                x[0] = position;
                x[1] = 0.0;
                new_mode
            }
            Mode::AtLower | Mode::AtUpper => Mode::Free,
        }
    }

    fn record(&self, out: &mut LpmResponse, t: f64, x: &State, mode: Mode, q: f64) {
        out.t.push(t);
        out.displacement.push(x[0]);
        out.velocity.push(x[1]);
        out.acceleration.push(self.rhs(x, mode, q)[1]);
        out.pressure.push(x[2]);
        out.flow.push(q);
    }
}
