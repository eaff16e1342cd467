//! The integration loop: validation, step acceptance, breakpoints, uniform output, divergence.

use std::cell::Cell;

use nalgebra::{DMatrix, DVector};

use crate::error::{all_finite, in_range, in_range_with, Error, Result};
use crate::ode::controller::{
    error_norm, starting_step, trial_step, PiController, PredictiveController, Tolerance,
};
use crate::ode::dopri5::Dopri5;
use crate::ode::rodas4::Rodas4;
use crate::ode::{DenseOutput, DenseStep, Method, OdeSystem, Options, Solution, Stats};

/// Outcome of one attempted step.
pub(crate) struct Attempt {
    /// Proposed state at `t + h`.
    pub(crate) x_new: DVector<f64>,
    /// `f(t + h, x_new)` (valid when the step is accepted).
    pub(crate) f_new: DVector<f64>,
    /// Weighted RMS norm of the local error estimate (∞ when a stage failed).
    pub(crate) err: f64,
    /// Component with the largest weighted error.
    pub(crate) worst: usize,
}

/// The system seen through evaluation counters.
pub(crate) struct Counted<'a, S: ?Sized> {
    sys: &'a S,
    rhs: Cell<usize>,
    jac: Cell<usize>,
    lu: Cell<usize>,
}

impl<S: OdeSystem + ?Sized> Counted<'_, S> {
    pub(crate) fn rhs(&self, t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) -> Result<()> {
        self.rhs.set(self.rhs.get() + 1);
        self.sys.rhs(t, x, dx)
    }
    pub(crate) fn jacobian(&self, t: f64, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<()> {
        self.jac.set(self.jac.get() + 1);
        self.sys.jacobian(t, x, j)
    }
    pub(crate) fn time_derivative(
        &self,
        t: f64,
        x: &DVector<f64>,
        d: &mut DVector<f64>,
    ) -> Result<()> {
        self.sys.time_derivative(t, x, d)
    }
    pub(crate) fn lu_decomposition(&self) {
        self.lu.set(self.lu.get() + 1);
    }
}

enum Stepper {
    Explicit(Dopri5),
    Stiff(Rodas4),
}

/// Orders of the error estimates plus one (the `k` of the controllers): DOPRI5 uses the PI
/// controller with β = 0.04 as in Hairer's `dopri5.f`; RODAS4 the predictive controller of
/// Hairer's `rodas.f`.
const DOPRI_K: f64 = 5.0;
const DOPRI_BETA: f64 = 0.04;
const RODAS_K: f64 = 4.0;

/// Largest float strictly below `b`: stage times of a step ending at a breakpoint stay on the
/// near side of it.
fn just_below(b: f64) -> f64 {
    if b > 0.0 {
        f64::from_bits(b.to_bits() - 1)
    } else if b < 0.0 {
        f64::from_bits(b.to_bits() + 1)
    } else {
        -f64::MIN_POSITIVE
    }
}

fn validate(n: usize, t0: f64, x0: &DVector<f64>, t_end: f64, o: &Options) -> Result<()> {
    if x0.len() != n {
        return Err(Error::Dimension {
            field: "x0".into(),
            expected: format!("{n}"),
            got: format!("{}", x0.len()),
        });
    }
    all_finite("x0", x0.as_slice())?;
    in_range("t0", t0, -1e12, 1e12)?;
    in_range("t_end", t_end, t0, 1e12)?;
    if t_end <= t0 {
        return Err(Error::OutOfRange {
            field: "t_end".into(),
            value: t_end,
            min: t0,
            max: 1e12,
        });
    }
    in_range("rtol", o.rtol, crate::ode::MIN_RTOL, 1.0)?;
    in_range("atol", o.atol, 1e-300, 1e6)?;
    if !o.state_atol.is_empty() {
        if o.state_atol.len() != n {
            return Err(Error::Dimension {
                field: "state_atol".into(),
                expected: format!("{n} (one per state)"),
                got: format!("{}", o.state_atol.len()),
            });
        }
        for (i, a) in o.state_atol.iter().enumerate() {
            in_range_with(|| format!("state_atol[{i}]"), *a, 1e-300, 1e6)?;
        }
    }
    in_range("h_min", o.h_min, 1e-300, t_end - t0)?;
    if o.h_max.is_nan() || o.h_max < o.h_min {
        return Err(Error::OutOfRange {
            field: "h_max".into(),
            value: o.h_max,
            min: o.h_min,
            max: f64::INFINITY,
        });
    }
    in_range("n_output", o.n_output as f64, 2.0, 1e6)?;
    in_range("max_steps", o.max_steps as f64, 1.0, 1e9)?;
    all_finite("breakpoints", &o.breakpoints)
}

/// Integrate `dx/dt = f(t, x)` from `x(t0) = x0` to `t_end` and return the states on the uniform
/// grid of `opts.n_output` points. Fails with [`Error::Simulation`] (time, state and reason) when
/// a state leaves [`OdeSystem::state_bound`] or stops being finite, the step size would fall
/// below `h_min`, or `max_steps` is exceeded; the trajectory is never returned with a NaN.
pub fn solve<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    x0: &DVector<f64>,
    t_end: f64,
    opts: &Options,
) -> Result<Solution> {
    Ok(integrate(sys, t0, x0, t_end, opts, false)?.0)
}

/// [`solve`], keeping every accepted step's continuous extension as well (the figures of a
/// simulation are refined on it).
pub fn solve_dense<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    x0: &DVector<f64>,
    t_end: f64,
    opts: &Options,
) -> Result<(Solution, DenseOutput)> {
    integrate(sys, t0, x0, t_end, opts, true)
}

fn integrate<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    x0: &DVector<f64>,
    t_end: f64,
    opts: &Options,
    keep: bool,
) -> Result<(Solution, DenseOutput)> {
    let mut dense = DenseOutput::default();
    let n = sys.dim();
    validate(n, t0, x0, t_end, opts)?;
    let sys = Counted {
        sys,
        rhs: Cell::new(0),
        jac: Cell::new(0),
        lu: Cell::new(0),
    };
    let tol = Tolerance::new(opts, n);
    let mut stats = Stats {
        method_used: opts.method,
        ..Stats::default()
    };
    let mut stepper = match opts.method {
        Method::Rodas4 => Stepper::Stiff(Rodas4::new(n)),
        Method::Dopri5 | Method::Auto => Stepper::Explicit(Dopri5::new(n)),
    };
    let mut dopri_ctrl = PiController::new(DOPRI_K, DOPRI_BETA);
    let mut rodas_ctrl = PredictiveController::new(RODAS_K);

    let n_out = opts.n_output;
    let dt_out = (t_end - t0) / (n_out - 1) as f64;
    let grid = |k: usize| {
        if k + 1 == n_out {
            t_end
        } else {
            t0 + k as f64 * dt_out
        }
    };
    let mut out_t = Vec::with_capacity(n_out);
    let mut out_x = Vec::with_capacity(n_out);
    out_t.push(t0);
    out_x.push(x0.clone());

    let mut stops: Vec<f64> = opts
        .breakpoints
        .iter()
        .copied()
        .filter(|&b| b > t0 && b < t_end)
        .collect();
    crate::total_order::sort_f64(&mut stops);
    stops.push(t_end);

    let mut t = t0;
    let mut x = x0.clone();
    let mut f = DVector::zeros(n);
    sys.rhs(t, &x, &mut f)?;
    let order = if matches!(stepper, Stepper::Stiff(_)) {
        4.0
    } else {
        5.0
    };
    let mut h = initial_step(&sys, t, &x, &f, order, opts, &tol)?;
    let mut last_rejected = false;
    let mut attempts = 0usize;

    for &stop in &stops {
        let t_cap = just_below(stop);
        while t < stop {
            if attempts >= opts.max_steps {
                return Err(Error::Simulation {
                    time: t,
                    reason: format!("more than max_steps = {} steps were needed", opts.max_steps),
                });
            }
            attempts += 1;
            h = h.min(opts.h_max).max(opts.h_min);
            if t + 1.01 * h >= stop {
                h = stop - t;
            }
            let a = match &mut stepper {
                Stepper::Explicit(s) => s.attempt(&sys, t, &x, &f, h, t_cap, &tol)?,
                Stepper::Stiff(s) => s.attempt(&sys, t, &x, &f, h, t_cap, &tol)?,
            };
            let accepted = a.err <= 1.0; // false for NaN or ∞ too
            if !accepted {
                stats.steps_rejected += 1;
                last_rejected = true;
                let h_new = match stepper {
                    Stepper::Explicit(_) => dopri_ctrl.rejected(a.err, h),
                    Stepper::Stiff(_) => rodas_ctrl.rejected(a.err, h),
                };
                if h_new < opts.h_min {
                    let what = if a.err.is_finite() {
                        "has the largest error estimate"
                    } else {
                        "is not finite in a stage"
                    };
                    return Err(Error::Simulation {
                        time: t,
                        reason: format!(
                            "step size {h_new:.3e} s fell below h_min = {:.3e} s; state `{}` {what}",
                            opts.h_min,
                            sys.sys.state_name(a.worst)
                        ),
                    });
                }
                h = h_new;
                continue;
            }
            check_state(&sys, t + h, &a.x_new)?;
            let t_new = if h == stop - t { stop } else { t + h };
            let step = DenseStep::new(
                t,
                h,
                x.clone(),
                match &stepper {
                    Stepper::Explicit(s) => s.extension(&x, &a.x_new, h),
                    Stepper::Stiff(s) => s.extension(&x, &a.x_new),
                },
            );
            while out_t.len() < n_out && grid(out_t.len()) <= t_new {
                let tk = grid(out_t.len());
                out_t.push(tk);
                out_x.push(step.state(((tk - t) / h).clamp(0.0, 1.0)));
            }
            if keep {
                dense.steps.push(step);
            }
            stats.steps_accepted += 1;
            let h_next = match stepper {
                Stepper::Explicit(_) => dopri_ctrl.accepted(a.err, h, last_rejected),
                Stepper::Stiff(_) => rodas_ctrl.accepted(a.err, h, last_rejected),
            };
            last_rejected = false;
            let switch = match &mut stepper {
                Stepper::Explicit(s) if opts.method == Method::Auto => {
                    s.stiffness_detected(&a.x_new, h)
                }
                _ => false,
            };
            t = t_new;
            x = a.x_new;
            f = a.f_new;
            h = h_next;
            if switch {
                stepper = Stepper::Stiff(Rodas4::new(n));
                stats.switched_to_stiff_at = Some(t);
            }
        }
        // Restart at the breakpoint: the derivative from the far side of the kink.
        sys.rhs(t, &x, &mut f)?;
    }
    stats.rhs_evaluations = sys.rhs.get();
    stats.jacobian_evaluations = sys.jac.get();
    stats.lu_decompositions = sys.lu.get();
    if opts.method == Method::Auto && stats.switched_to_stiff_at.is_none() {
        stats.method_used = Method::Dopri5;
    }
    Ok((
        Solution {
            t: out_t,
            x: out_x,
            stats,
        },
        dense,
    ))
}

/// Starting step of HNW I §II.4 for a method of the given order.
fn initial_step<S: OdeSystem + ?Sized>(
    sys: &Counted<'_, S>,
    t: f64,
    x: &DVector<f64>,
    f: &DVector<f64>,
    order: f64,
    o: &Options,
    tol: &Tolerance,
) -> Result<f64> {
    let (d0, _) = error_norm(x, x, x, tol);
    let (d1, _) = error_norm(f, x, x, tol);
    let h0 = trial_step(d0, d1, o.h_max);
    let x1 = x + h0 * f;
    let mut f1 = DVector::zeros(x.len());
    sys.rhs(t + h0, &x1, &mut f1)?;
    let (d2, _) = error_norm(&((&f1 - f) / h0), x, x, tol);
    let h = starting_step(
        d1,
        if d2.is_finite() { d2 } else { 1e15 },
        h0,
        order,
        o.h_max,
    );
    Ok(h.max(o.h_min))
}

/// An accepted state must be finite and inside the system's bounds.
fn check_state<S: OdeSystem + ?Sized>(
    sys: &Counted<'_, S>,
    t: f64,
    x: &DVector<f64>,
) -> Result<()> {
    for (i, v) in x.iter().enumerate() {
        let bound = sys.sys.state_bound(i);
        if !v.is_finite() || v.abs() > bound {
            return Err(Error::Simulation {
                time: t,
                reason: format!(
                    "state `{}` diverged (value {v:e}, allowed magnitude {bound:e})",
                    sys.sys.state_name(i)
                ),
            });
        }
    }
    Ok(())
}
