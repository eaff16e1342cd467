//! The integrator's continuous extension kept over a whole run, and scalar outputs read on it as
//! piecewise responses ([`crate::lti::crossings`]), so the figures of a simulation are refined
//! on the interpolant of the method's own order instead of read off output samples.

use nalgebra::DVector;

use crate::lti::crossings::PiecewiseResponse;

/// One accepted step's continuous extension in the form both methods share,
/// `x(t0 + θh) = x0 + θ·Δ + θ(1−θ)·b + θ²(1−θ)·c + θ²(1−θ)²·e`, θ ∈ [0, 1]: DOPRI5's `CONTD5`
/// (order 4, HNW I §II.6) and RODAS4's `CONTRO` (order 3, `e = 0`).
#[derive(Debug, Clone)]
pub struct DenseStep {
    /// Start of the step (s).
    pub t0: f64,
    /// Step size (s).
    pub h: f64,
    x0: DVector<f64>,
    delta: DVector<f64>,
    b: DVector<f64>,
    c: DVector<f64>,
    e: DVector<f64>,
}

impl DenseStep {
    /// The step from `(t0, x0)` over `h` with the coefficient vectors of the form above.
    pub(crate) fn new(
        t0: f64,
        h: f64,
        x0: DVector<f64>,
        [delta, b, c, e]: [DVector<f64>; 4],
    ) -> Self {
        Self {
            t0,
            h,
            x0,
            delta,
            b,
            c,
            e,
        }
    }

    /// The state at `t0 + θ·h`.
    pub fn state(&self, theta: f64) -> DVector<f64> {
        let s1 = 1.0 - theta;
        &self.x0 + theta * (&self.delta + s1 * (&self.b + theta * (&self.c + s1 * &self.e)))
    }

    /// `[y, dy/dt, d²y/dt²]` of `y = w·x` at `t0 + θ·h`.
    fn combination(&self, w: &[f64], theta: f64) -> [f64; 3] {
        let dot = |v: &DVector<f64>| v.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
        let (x0, d, b, c, e) = (
            dot(&self.x0),
            dot(&self.delta),
            dot(&self.b),
            dot(&self.c),
            dot(&self.e),
        );
        let (t, s1) = (theta, 1.0 - theta);
        let value = x0 + t * (d + s1 * (b + t * (c + s1 * e)));
        // d/dθ of θΔ + θ(1−θ)b + θ²(1−θ)c + θ²(1−θ)²e, and again.
        let slope =
            d + (1.0 - 2.0 * t) * b + t * (2.0 - 3.0 * t) * c + 2.0 * t * s1 * (1.0 - 2.0 * t) * e;
        let curvature = -2.0 * b + (2.0 - 6.0 * t) * c + (2.0 - 12.0 * t + 12.0 * t * t) * e;
        [value, slope / self.h, curvature / (self.h * self.h)]
    }
}

/// The continuous extension of a whole run, step by step in time order.
#[derive(Debug, Clone, Default)]
pub struct DenseOutput {
    /// The accepted steps.
    pub steps: Vec<DenseStep>,
}

impl DenseOutput {
    /// The output `y = w·x` (`w` one weight per state) as a piecewise response on the steps.
    pub fn curve(&self, w: &[f64]) -> DenseCurve<'_> {
        let mut knots: Vec<f64> = self.steps.iter().map(|s| s.t0).collect();
        let mut values: Vec<f64> = Vec::with_capacity(knots.len() + 1);
        let (mut start, mut end) = (Vec::new(), Vec::new());
        for s in &self.steps {
            let [y0, d0, _] = s.combination(w, 0.0);
            values.push(y0);
            start.push(d0);
            end.push(s.combination(w, 1.0)[1]);
        }
        if let Some(s) = self.steps.last() {
            knots.push(s.t0 + s.h);
            values.push(s.combination(w, 1.0)[0]);
        }
        DenseCurve {
            steps: &self.steps,
            weights: w.to_vec(),
            knots,
            values,
            start,
            end,
        }
    }
}

/// `y = w·x(t)` on a [`DenseOutput`]: knots at the step starts and the last step's end.
#[derive(Debug, Clone)]
pub struct DenseCurve<'a> {
    steps: &'a [DenseStep],
    weights: Vec<f64>,
    knots: Vec<f64>,
    values: Vec<f64>,
    start: Vec<f64>,
    end: Vec<f64>,
}

impl PiecewiseResponse for DenseCurve<'_> {
    fn knots(&self) -> &[f64] {
        &self.knots
    }

    fn eval(&self, k: usize, h: f64) -> [f64; 3] {
        let s = &self.steps[k];
        s.combination(&self.weights, h / s.h)
    }

    fn value(&self, k: usize) -> f64 {
        self.values[k]
    }

    fn slope_start(&self, k: usize) -> f64 {
        self.start[k]
    }

    fn slope_end(&self, k: usize) -> f64 {
        self.end[k]
    }
}
