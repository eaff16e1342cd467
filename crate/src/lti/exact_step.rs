//! The exact step response at any instant, and its crossings and extrema refined on it.
//!
//! The state of `ẋ = A x + B` from rest is propagated exactly ([`StepMap`]) on a bracketing grid
//! the core chooses from the poles, not from any plot: piecewise uniform, with steps of
//! `0.15/|p|` (≈ 40 samples per period) for as long as a pole's mode is alive (`36/|Re p|`,
//! e^{−36} ≈ 2·10⁻¹⁶), at least [`MIN_SAMPLES`] over the horizon. Between two samples the
//! state is the closed form `x(t_k + h) = x_k + ∫₀ʰ e^{Aτ} dτ·ẋ_k`, `ẋ(t_k + h) = e^{Ah}·ẋ_k`
//! (a Taylor series when `‖A‖₁·h ≤ 1/2`, the matrix exponential otherwise), so `y`, `ẏ` and
//! `ÿ` are exact at any `t`. Crossings `y(t) = L` are bracketed on the samples and refined by
//! Newton's method safeguarded by bisection (rtsafe, Press et al., *Numerical Recipes* §9.4) on
//! `y` and `ẏ`; extrema likewise on `ẏ = 0` with `ÿ`, to a few units of the last place in `t`.
//! An interval that holds an extremum is split at it, so a level touched between two samples is
//! found too.

use nalgebra::DMatrix;

use crate::error::{Error, Result};
use crate::lti::discretisation::StepMap;
use crate::lti::horizon::dynamic_poles;
use crate::lti::linalg::balance;
use crate::lti::StateSpace;

/// Fewest samples of the bracketing grid over the horizon.
pub const MIN_SAMPLES: usize = 400;
/// Most samples of the bracketing grid (steps are widened in proportion beyond it).
pub const MAX_SAMPLES: usize = 200_000;
/// Step of the bracketing grid per pole, as a fraction of `1/|p|`.
const STEP_PER_POLE: f64 = 0.15;
/// A pole's mode is followed on its fine step for `LIFETIME/|Re p|` (e^{−36} ≈ 2·10⁻¹⁶).
const LIFETIME: f64 = 36.0;
/// Largest `‖A‖₁·h` evaluated by the Taylor series (16 terms reach 10⁻¹⁸).
const TAYLOR_RADIUS: f64 = 0.5;
/// Terms of the Taylor series.
const TAYLOR_TERMS: usize = 18;
/// Growth factor of the horizon per failed settling check.
const GROWTH: f64 = 1.25;
/// Most extensions (1.25⁶⁰ ≈ 6·10⁵ times the first guess).
const MAX_EXTENSIONS: usize = 60;
/// The settling check looks at `[TAIL·horizon, horizon]`.
const TAIL: f64 = 0.8;

/// The state trajectory of a unit step from rest, on the bracketing grid (undelayed time).
#[derive(Debug, Clone)]
pub struct StepTrajectory {
    n: usize,
    /// Balanced A (row-major) and as a matrix for the exponential.
    a: Vec<f64>,
    a_matrix: DMatrix<f64>,
    a_norm: f64,
    /// Diagonal state scaling of the balancing (x_original = scale ∘ x).
    scale: Vec<f64>,
    /// Balanced B.
    b: Vec<f64>,
    /// Poles away from the origin (they set the bracketing steps).
    dynamic: Vec<num_complex::Complex64>,
    /// Sample times (s, from 0, without the dead time).
    t: Vec<f64>,
    /// States x_k, n per sample.
    x: Vec<f64>,
    /// Derivatives ẋ_k = A·x_k + B, n per sample.
    v: Vec<f64>,
    /// Dead time (s) added to every reported time.
    pub delay: f64,
}

impl StepTrajectory {
    /// Propagate the step response of `(A, B)` of `sys` over `[0, horizon]` (s, without the
    /// dead time, > 0).
    pub fn new(sys: &StateSpace, horizon: f64) -> Result<Self> {
        crate::error::in_range("horizon", horizon, f64::MIN_POSITIVE, f64::MAX)?;
        let n = sys.order();
        let (a_matrix, scale) = balance(&sys.a);
        let b: Vec<f64> = sys.b.iter().zip(&scale).map(|(x, s)| x / s).collect();
        let a: Vec<f64> = (0..n * n).map(|k| a_matrix[(k / n, k % n)]).collect();
        let a_norm = (0..n)
            .map(|j| (0..n).map(|i| a[i * n + j].abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let mut traj = Self {
            n,
            a,
            a_matrix,
            a_norm,
            scale,
            b: b.clone(),
            dynamic: dynamic_poles(&sys.poles()?),
            t: Vec::new(),
            x: Vec::new(),
            v: Vec::new(),
            delay: sys.delay,
        };
        traj.push(0.0, &vec![0.0; n], &b);
        traj.propagate_to(horizon)?;
        Ok(traj)
    }

    /// Continue the propagation from the last sample up to `horizon` (s).
    fn propagate_to(&mut self, horizon: f64) -> Result<()> {
        let n = self.n;
        let from = self.horizon();
        let count = self.t.len();
        let mut x = self.x[(count - 1) * n..count * n].to_vec();
        let mut next = vec![0.0; n];
        let b = self.b.clone();
        let mut t0 = from;
        for (end, steps) in segments(&self.dynamic, from, horizon, count) {
            let dt = (end - t0) / steps as f64;
            let map = StepMap::new(&self.a_matrix, &b, dt);
            for k in 1..=steps {
                map.apply(&x, 1.0, 0.0, &mut next);
                std::mem::swap(&mut x, &mut next);
                let tk = if k == steps { end } else { t0 + k as f64 * dt };
                self.push(tk, &x, &b);
            }
            t0 = end;
        }
        if x.iter().any(|v| !v.is_finite()) {
            return Err(Error::Invalid {
                what: "the response overflows on this horizon (unstable system); shorten t_end"
                    .into(),
            });
        }
        Ok(())
    }

    /// Extend the horizon by factors of [`GROWTH`] until the output `c·x + d` stays within
    /// `band·|y∞|/2` of `y_inf` over the last fifth of it ([`TAIL`]): the last exit from the
    /// ±band lies then before 0.8·horizon. A check on the exact response, so repeated poles,
    /// large residues and narrow bands all get the horizon they need.
    pub fn extend_until_settled(&mut self, c: &[f64], d: f64, y_inf: f64, band: f64) -> Result<()> {
        let tol = 0.5 * band * y_inf.abs();
        for _ in 0..MAX_EXTENSIONS {
            let horizon = self.horizon();
            let first = self.t.partition_point(|t| *t < TAIL * horizon);
            let worst = {
                let out = self.output_rows(c);
                (first..self.t.len())
                    .map(|k| (out(k) + d - y_inf).abs())
                    .fold(0.0, f64::max)
            };
            if worst <= tol || self.t.len() >= MAX_SAMPLES {
                return Ok(());
            }
            self.propagate_to(horizon * GROWTH)?;
        }
        Ok(())
    }

    /// `k ↦ c·x_k` with `c` in the system's own coordinates.
    fn output_rows<'s>(&'s self, c: &[f64]) -> impl Fn(usize) -> f64 + 's {
        let n = self.n;
        let c: Vec<f64> = c.iter().zip(&self.scale).map(|(c, s)| c * s).collect();
        move |k| {
            self.x[k * n..(k + 1) * n]
                .iter()
                .zip(&c)
                .map(|(x, c)| x * c)
                .sum()
        }
    }

    fn push(&mut self, t: f64, x: &[f64], b: &[f64]) {
        let n = self.n;
        self.t.push(t);
        self.x.extend_from_slice(x);
        for (row, bi) in self.a.chunks_exact(n.max(1)).zip(b) {
            let ax: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum();
            self.v.push(ax + bi);
        }
    }

    /// Last sample time (s, without the dead time).
    pub fn horizon(&self) -> f64 {
        *self.t.last().unwrap_or(&0.0)
    }

    /// The output `y = c·x + d` (`c` in the system's own coordinates) on this trajectory.
    pub fn output(&self, c: &[f64], d: f64) -> ExactResponse<'_> {
        let n = self.n;
        let c: Vec<f64> = c.iter().zip(&self.scale).map(|(c, s)| c * s).collect();
        let ca: Vec<f64> = (0..n)
            .map(|j| (0..n).map(|i| c[i] * self.a[i * n + j]).sum())
            .collect();
        let dot = |w: &[f64], row: &[f64]| row.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
        let count = self.t.len();
        let y = (0..count)
            .map(|k| dot(&self.x[k * n..(k + 1) * n], &c) + d)
            .collect();
        let dy = (0..count)
            .map(|k| dot(&self.v[k * n..(k + 1) * n], &c))
            .collect();
        ExactResponse {
            traj: self,
            c,
            ca,
            d,
            y,
            dy,
        }
    }

    /// `(x(t), ẋ(t))` at `t = t_k + h`, `0 ≤ h ≤ t_{k+1} − t_k`.
    fn state_at(&self, k: usize, h: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.n;
        let xk = &self.x[k * n..(k + 1) * n];
        let vk = &self.v[k * n..(k + 1) * n];
        if self.a_norm * h <= TAYLOR_RADIUS {
            // ẋ = Σ h^j/j!·A^j·v, x = x_k + Σ h^{j+1}/(j+1)!·A^j·v.
            let mut x = xk.to_vec();
            let mut xdot = vec![0.0; n];
            let mut w = vk.to_vec();
            let mut next = vec![0.0; n];
            let mut coef = 1.0;
            for j in 0..TAYLOR_TERMS {
                let int = coef * h / (j + 1) as f64;
                for i in 0..n {
                    xdot[i] += coef * w[i];
                    x[i] += int * w[i];
                }
                coef = int;
                for (i, o) in next.iter_mut().enumerate() {
                    *o = self.a[i * n..(i + 1) * n]
                        .iter()
                        .zip(&w)
                        .map(|(a, b)| a * b)
                        .sum();
                }
                std::mem::swap(&mut w, &mut next);
            }
            (x, xdot)
        } else {
            let map = StepMap::new(&self.a_matrix, vk, h);
            let x = xk.iter().zip(&map.gamma0).map(|(a, b)| a + b).collect();
            let mut xdot = vec![0.0; n];
            map.apply(vk, 0.0, 0.0, &mut xdot);
            (x, xdot)
        }
    }
}

/// Piecewise-uniform segments `(end, steps)` over `[from, to]`: at time t the step is the
/// finest `STEP_PER_POLE/|p|` among the poles still alive, and at most `to/MIN_SAMPLES`; the
/// steps are widened in proportion when `existing` samples plus these would pass [`MAX_SAMPLES`].
fn segments(
    dynamic: &[num_complex::Complex64],
    from: f64,
    to: f64,
    existing: usize,
) -> Vec<(f64, usize)> {
    let coarse = to / MIN_SAMPLES as f64;
    let needs: Vec<(f64, f64)> = dynamic
        .iter()
        .map(|p| {
            let life = if p.re < 0.0 { LIFETIME / -p.re } else { to };
            (life, (STEP_PER_POLE / p.norm()).min(coarse))
        })
        .collect();
    let mut ends: Vec<f64> = needs
        .iter()
        .map(|n| n.0)
        .filter(|e| *e > from && *e < to)
        .collect();
    ends.push(to);
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    let mut out = Vec::with_capacity(ends.len());
    let mut start = from;
    for end in ends {
        let dt = needs
            .iter()
            .filter(|n| n.0 > start)
            .map(|n| n.1)
            .fold(coarse, f64::min);
        out.push((end, ((end - start) / dt).ceil().max(1.0)));
        start = end;
    }
    let total: f64 = out.iter().map(|s| s.1).sum();
    let room = MAX_SAMPLES.saturating_sub(existing).max(out.len()) as f64;
    let shrink = (room / total).min(1.0);
    out.into_iter()
        .map(|(end, steps)| (end, ((steps * shrink).floor() as usize).max(1)))
        .collect()
}

/// One output of a [`StepTrajectory`], with its samples and exact values in between.
#[derive(Debug, Clone)]
pub struct ExactResponse<'a> {
    traj: &'a StepTrajectory,
    /// Output row and `c·A` in balanced coordinates.
    c: Vec<f64>,
    ca: Vec<f64>,
    d: f64,
    /// Output and its derivative at the samples.
    y: Vec<f64>,
    dy: Vec<f64>,
}

/// A refined instant: time (s, including the dead time) and the output there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Time (s).
    pub t: f64,
    /// Output value.
    pub y: f64,
}

impl ExactResponse<'_> {
    /// `(y, ẏ, ÿ)` at `t = t_k + h` (undelayed).
    fn eval(&self, k: usize, h: f64) -> [f64; 3] {
        let (x, xdot) = self.traj.state_at(k, h);
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(a, b)| a * b).sum::<f64>();
        [
            dot(&self.c, &x) + self.d,
            dot(&self.c, &xdot),
            dot(&self.ca, &xdot),
        ]
    }

    /// Root of `f(t) = eval(t)[order] − level` inside `[t_k + lo, t_k + hi]` where `f` changes
    /// sign, by safeguarded Newton; returns the offset `h` from `t_k`.
    fn root(&self, k: usize, order: usize, level: f64, mut lo: f64, mut hi: f64) -> f64 {
        let f = |h: f64| {
            let e = self.eval(k, h);
            (e[order] - level, e[order + 1])
        };
        let (f_lo, _) = f(lo);
        if f_lo == 0.0 {
            return lo;
        }
        let rising = f_lo < 0.0;
        let tk = self.traj.t[k];
        let mut h = 0.5 * (lo + hi);
        for _ in 0..100 {
            let (fh, dfh) = f(h);
            if fh == 0.0 {
                return h;
            }
            if (fh < 0.0) == rising {
                lo = h;
            } else {
                hi = h;
            }
            let newton = h - fh / dfh;
            let next = if newton > lo && newton < hi && newton.is_finite() {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let tol = 2.0 * f64::EPSILON * (tk + next).abs().max(f64::MIN_POSITIVE);
            if (next - h).abs() <= tol || hi - lo <= tol {
                return next;
            }
            h = next;
        }
        h
    }

    /// Interior extremum of interval `k` (ẏ changes sign strictly between its ends), refined.
    fn extremum_in(&self, k: usize) -> Option<(f64, f64)> {
        let (d0, d1) = (self.dy[k], self.dy[k + 1]);
        if d0 == 0.0 || d1 == 0.0 || (d0 < 0.0) == (d1 < 0.0) {
            return None;
        }
        let dt = self.traj.t[k + 1] - self.traj.t[k];
        let h = self.root(k, 1, 0.0, 0.0, dt);
        Some((h, self.eval(k, h)[0]))
    }

    fn at(&self, k: usize, h: f64) -> f64 {
        self.traj.delay + self.traj.t[k] + h
    }

    /// Output at `t = 0⁺` (undelayed), `D` for a step.
    pub fn initial(&self) -> f64 {
        self.y[0]
    }

    /// Time (s) of `y(0⁺)`: the dead time.
    pub fn first_time(&self) -> f64 {
        self.traj.delay
    }

    /// Output at the horizon.
    pub fn last(&self) -> Point {
        let k = self.y.len() - 1;
        Point {
            t: self.at(k, 0.0),
            y: self.y[k],
        }
    }

    /// First time (s) the response reaches `level` from below in the direction `sign`
    /// (`sign·(y − level) ≥ 0`, `sign = ±1`, the sign of the steady state); 0 when the value
    /// before the step (0) already counts; `None` within the horizon.
    pub fn first_reach(&self, level: f64, sign: f64) -> Option<f64> {
        let above = |y: f64| sign * (y - level) >= 0.0;
        if above(0.0) {
            return Some(0.0);
        }
        if above(self.y[0]) {
            return Some(self.at(0, 0.0));
        }
        for k in 0..self.y.len() - 1 {
            let dt = self.traj.t[k + 1] - self.traj.t[k];
            let end = if above(self.y[k + 1]) {
                Some(dt)
            } else {
                self.extremum_in(k)
                    .filter(|(_, ye)| above(*ye))
                    .map(|(h, _)| h)
            };
            if let Some(end) = end {
                return Some(self.at(k, self.root(k, 0, level, 0.0, end)));
            }
        }
        None
    }

    /// Time (s) after which `|y − center| ≤ tol` for good (the last exit from the band);
    /// the dead time when the response is never outside after it; `None` when the response
    /// is outside at the horizon.
    pub fn last_exit(&self, center: f64, tol: f64) -> Option<f64> {
        let outside = |y: f64| (y - center).abs() > tol;
        let edge = |y: f64| {
            if y > center {
                center + tol
            } else {
                center - tol
            }
        };
        let last = self.y.len() - 1;
        if outside(self.y[last]) {
            return None;
        }
        for k in (0..last).rev() {
            let dt = self.traj.t[k + 1] - self.traj.t[k];
            let inner = self.extremum_in(k);
            if let Some((h, ye)) = inner {
                if outside(ye) {
                    return Some(self.at(k, self.root(k, 0, edge(ye), h, dt)));
                }
            }
            if outside(self.y[k]) {
                let end = inner.map_or(dt, |(h, _)| h);
                return Some(self.at(k, self.root(k, 0, edge(self.y[k]), 0.0, end)));
            }
        }
        Some(self.traj.delay)
    }

    /// Every interior local extremum of `y` over the horizon, in time order (refined on ẏ = 0).
    pub fn extrema(&self) -> Vec<Point> {
        (0..self.y.len() - 1)
            .filter_map(|k| {
                self.extremum_in(k).map(|(h, y)| Point {
                    t: self.at(k, h),
                    y,
                })
            })
            .collect()
    }
}
