//! Error norm, starting step and the PI step-size controller shared by the integrators.

use nalgebra::DVector;

/// The tolerances of a run: one relative tolerance and an absolute one per state.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Tolerance {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance of each state (state units).
    pub atol: Vec<f64>,
}

impl Tolerance {
    /// From the options: `state_atol` when given, else `atol` for each of the `n` states.
    pub(crate) fn new(o: &super::Options, n: usize) -> Self {
        let atol = if o.state_atol.is_empty() {
            vec![o.atol; n]
        } else {
            o.state_atol.clone()
        };
        Self { rtol: o.rtol, atol }
    }
}

/// Weighted RMS norm of a local error estimate, HNW I eq. II.4.11:
/// `sqrt(1/n Σ (e_i / sk_i)²)` with `sk_i = atol_i + rtol·max(|x_i|, |x̂_i|)`.
/// Returns the norm and the index of the component with the largest weighted error.
pub(crate) fn error_norm(
    e: &DVector<f64>,
    x: &DVector<f64>,
    x_new: &DVector<f64>,
    tol: &Tolerance,
) -> (f64, usize) {
    let mut sum = 0.0;
    let mut worst = (0, -1.0);
    for i in 0..e.len() {
        let sk = tol.atol[i] + tol.rtol * x[i].abs().max(x_new[i].abs());
        let r = e[i] / sk;
        let r2 = if r.is_finite() { r * r } else { f64::INFINITY };
        if r2 > worst.1 {
            worst = (i, r2);
        }
        sum += r2;
    }
    ((sum / e.len() as f64).sqrt(), worst.0)
}

/// Starting step size by the algorithm of HNW I §II.4 ("Starting step size", p. 169),
/// for a method of order `order`: a step whose Euler error is about 1% of the tolerance.
/// `f1` is `f(t0 + h0, x0 + h0 f0)` computed by the caller for the trial `h0` returned by
/// [`trial_step`].
/// `d1 = ‖f0‖`, `d2 = ‖f1 − f0‖/h0` (weighted norms).
pub(crate) fn starting_step(d1: f64, d2: f64, h0: f64, order: f64, h_max: f64) -> f64 {
    let dmax = d1.max(d2);
    let h1 = if dmax <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / dmax).powf(1.0 / order)
    };
    (100.0 * h0).min(h1).min(h_max)
}

/// The trial step `h0 = 0.01·‖x0‖/‖f0‖` of the starting-step algorithm (1e-6 when either norm
/// is negligible), capped at `h_max`.
pub(crate) fn trial_step(d0: f64, d1: f64, h_max: f64) -> f64 {
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0.min(h_max)
}

/// Proportional–integral step-size controller (Gustafsson 1991; the form used in Hairer's
/// DOPRI5, HNW I §IV.2 eq. 2.43c): `h_new = h · safety · err^{-(1/k − 0.75β)} · err_old^{β}`,
/// with the factor clamped to `[fac_min, fac_max]`. `k` is the order of the error estimate
/// plus one; `β = 0` gives the classical elementary controller.
#[derive(Debug, Clone)]
pub(crate) struct PiController {
    k: f64,
    beta: f64,
    err_old: f64,
}

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;

impl PiController {
    /// A controller for an error estimate of order `k − 1`, with integral gain `beta`.
    pub(crate) fn new(k: f64, beta: f64) -> Self {
        Self {
            k,
            beta,
            err_old: 1e-4,
        }
    }

    /// Next step size after an accepted step with error norm `err ≤ 1`. After a rejection
    /// (`last_rejected`) the step is not allowed to grow (HNW I p. 168).
    pub(crate) fn accepted(&mut self, err: f64, h: f64, last_rejected: bool) -> f64 {
        let expo = 1.0 / self.k - 0.75 * self.beta;
        let fac = err.max(1e-10).powf(expo) / self.err_old.powf(self.beta) / SAFETY;
        let mut h_new = h / fac.clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
        if last_rejected {
            h_new = h_new.min(h);
        }
        self.err_old = err.max(1e-4);
        h_new
    }

    /// Smaller step after a rejection with error norm `err > 1` (or not finite).
    pub(crate) fn rejected(&self, err: f64, h: f64) -> f64 {
        if !err.is_finite() {
            return h * FAC_MIN;
        }
        let fac = err.powf(1.0 / self.k) / SAFETY;
        h / fac.min(1.0 / FAC_MIN)
    }
}

/// Gustafsson's predictive step-size controller (Gustafsson 1994; HNW II §IV.8, eq. 8.21, as in
/// Hairer's `rodas.f`): besides the elementary factor `err^{-1/k}`, predict from the last two
/// accepted steps `h_new = h · (h/h_old) · (err_old/err²)^{1/k}` and take the smaller step.
/// It cuts rejections when the error grows steadily, which is common for Rosenbrock methods
/// near non-smooth parts of a model.
#[derive(Debug, Clone)]
pub(crate) struct PredictiveController {
    k: f64,
    last: Option<(f64, f64)>,
}

impl PredictiveController {
    /// A controller for an error estimate of order `k − 1`.
    pub(crate) fn new(k: f64) -> Self {
        Self { k, last: None }
    }

    /// Next step size after an accepted step with error norm `err ≤ 1`.
    pub(crate) fn accepted(&mut self, err: f64, h: f64, last_rejected: bool) -> f64 {
        let elementary =
            (err.max(1e-10).powf(1.0 / self.k) / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
        let mut fac = elementary;
        if let Some((h_old, err_old)) = self.last {
            let predicted =
                (h_old / h) * (err * err / err_old).max(1e-20).powf(1.0 / self.k) / SAFETY;
            fac = fac.max(predicted.clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN));
        }
        self.last = Some((h, err.max(1e-2)));
        let h_new = h / fac;
        if last_rejected {
            h_new.min(h)
        } else {
            h_new
        }
    }

    /// Smaller step after a rejection with error norm `err > 1` (or not finite).
    pub(crate) fn rejected(&self, err: f64, h: f64) -> f64 {
        if !err.is_finite() {
            return h * FAC_MIN;
        }
        h / (err.powf(1.0 / self.k) / SAFETY).min(1.0 / FAC_MIN)
    }
}
