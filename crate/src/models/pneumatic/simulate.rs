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
//!
//! **Continuous extension.** [`Lpm::simulate_dense`] keeps every step as the cubic Hermite
//! interpolant of its end states and slopes (HNW I §II.6, eq. 6.7: order 3, error O(h⁴) inside
//! a step of local error O(h⁵)), with the mode the step was taken in. A step ends at every
//! contact and release, so the interpolant never spans the jump of ż (an impact) or of z̈ (a
//! release, a contact): each step's ends are the one-sided limits there.

use serde::Serialize;

use nalgebra::DVector;

use crate::error::{in_range, Error, Result};
use crate::models::input::InputSignal;
use crate::models::pneumatic::{Lpm, FLOW_INPUT};
use crate::ode::{DenseOutput, DenseStep};

/// Steps per unit of the fastest mode's time constant: `h ≤ STEP_FRACTION/|λ|_max`.
pub const STEP_FRACTION: f64 = 0.02;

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

/// The continuous extension of a simulation from rest ([`Lpm::simulate_dense`]).
#[derive(Debug, Clone, Default)]
pub struct LpmDense {
    /// Every step's cubic Hermite interpolant of `[z, ż, Δp]` (cm, cm/s, daN/cm²), in time
    /// order.
    pub dense: DenseOutput,
    /// Whether the piston moves freely on each step (else it rests on a stop, z̈ = 0).
    pub free: Vec<bool>,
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
        self.simulate_piecewise(&flow, &input.breakpoints(), t_end, dt, STEP_FRACTION, None)
    }

    /// [`Self::simulate`] kept as its continuous extension (see the module docs), at steps
    /// `h ≤ step_fraction/|λ|_max` (in (0, 1]; [`STEP_FRACTION`] as the sampled run), bounded by
    /// nothing else: halving `step_fraction` divides the local error by 2⁵.
    pub fn simulate_dense(
        &self,
        input: &InputSignal,
        t_end: f64,
        step_fraction: f64,
    ) -> Result<LpmDense> {
        self.validate()?;
        input.validate(FLOW_INPUT.max)?;
        in_range("step_fraction", step_fraction, 1e-6, 1.0)?;
        let flow = |t: f64| (input.value(t), input.slope(t));
        let mut dense = LpmDense::default();
        let breaks = input.breakpoints();
        self.simulate_piecewise(
            &flow,
            &breaks,
            t_end,
            t_end,
            step_fraction,
            Some(&mut dense),
        )?;
        Ok(dense)
    }

    /// z̈ (cm/s²) at the state `[z, ż, Δp]`: the force balance while `free`, else 0 (resting on
    /// a stop).
    pub fn acceleration(&self, x: &[f64], free: bool) -> f64 {
        let mode = if free { Mode::Free } else { Mode::AtLower };
        self.rhs(&[x[0], x[1], x[2]], mode, 0.0)[1]
    }

    /// [`Self::simulate`] for any flow `input(t) = (Q, dQ/dt)` that is linear between
    /// consecutive `breakpoints` (s), at steps `h ≤ min(dt, step_fraction/|λ|_max)`, each kept
    /// in `dense` when given.
    fn simulate_piecewise(
        &self,
        input: &dyn Fn(f64) -> (f64, f64),
        breakpoints: &[f64],
        t_end: f64,
        dt: f64,
        step_fraction: f64,
        mut dense: Option<&mut LpmDense>,
    ) -> Result<LpmResponse> {
        in_range("t_end", t_end, 1e-6, MAX_SIM_TIME)?;
        in_range("dt", dt, t_end / (MAX_SAMPLES - 1) as f64, t_end)?;
        let samples = (t_end / dt).round() as usize + 1;
        let h_max = dt.min(step_fraction / self.fastest_mode());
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
                let mut keep = |x_end: &State, h: f64| {
                    if let Some(d) = dense.as_deref_mut() {
                        d.push(self.hermite(t, h, &x, x_end, mode, u, slope), mode);
                    }
                };
                if self.event(&x_new, mode) >= 0.0 {
                    keep(&x_new, h);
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
                let x_hit = step(&x, mode, hi);
                keep(&x_hit, hi);
                x = x_hit;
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

    /// The cubic Hermite interpolant of the step from `(t, x)` to `x_end` over `h` in `mode`,
    /// with the flow `u + slope·τ`: `Δ = x₁ − x₀`, `b = h·f₀ − Δ`, `c = 2Δ − h·(f₀ + f₁)`.
    #[allow(clippy::too_many_arguments)]
    fn hermite(
        &self,
        t: f64,
        h: f64,
        x: &State,
        x_end: &State,
        mode: Mode,
        u: f64,
        slope: f64,
    ) -> DenseStep {
        let (f0, f1) = (self.rhs(x, mode, u), self.rhs(x_end, mode, u + slope * h));
        let v = |f: &dyn Fn(usize) -> f64| DVector::from_fn(3, |i, _| f(i));
        let delta = |i: usize| x_end[i] - x[i];
        DenseStep::new(
            t,
            h,
            v(&|i| x[i]),
            [
                v(&delta),
                v(&|i| h * f0[i] - delta(i)),
                v(&|i| 2.0 * delta(i) - h * (f0[i] + f1[i])),
                DVector::zeros(3),
            ],
        )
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

impl LpmDense {
    fn push(&mut self, step: DenseStep, mode: Mode) {
        self.dense.steps.push(step);
        self.free.push(mode == Mode::Free);
    }
}
