//! The Nelder–Mead simplex iteration from one start, shared by every public entry point.
//!
//! J. A. Nelder and R. Mead, "A simplex method for function minimization", Comput. J. 7 (1965),
//! with the coefficients and tie rules of J. C. Lagarias, J. A. Reeds, M. H. Wright and
//! P. E. Wright, "Convergence properties of the Nelder–Mead simplex method in low dimensions",
//! SIAM J. Optim. 9 (1998): reflection ρ = 1, expansion χ = 2, contraction ψ = ½, shrink σ = ½.
//! The step order, the initial simplex and the bound handling (every trial point clipped into the
//! box; initial vertices past an upper bound reflected inside first) follow scipy's
//! `_minimize_neldermead` (scipy ≥ 1.7) operation by operation, so both take the same path on the
//! same problem. Values are compared in the feasibility-first order of [`Merit`].

use super::merit::{Evaluation, Merit};
use super::{Bounds, Control, Progress, Termination};
use crate::error::{Error, Result};

const RHO: f64 = 1.0;
const CHI: f64 = 2.0;
const PSI: f64 = 0.5;
const SIGMA: f64 = 0.5;
/// Relative step of the initial simplex along a nonzero coordinate (scipy's `nonzdelt`).
const NONZERO_DELTA: f64 = 0.05;
/// Absolute step of the initial simplex along a zero coordinate (scipy's `zdelt`).
const ZERO_DELTA: f64 = 0.00025;

/// A vertex of the simplex: its point, rank and constraint values.
#[derive(Debug, Clone)]
pub(crate) struct Vertex {
    pub x: Vec<f64>,
    pub merit: Merit,
    pub constraints: Vec<f64>,
}

/// Counts evaluations against a budget and turns failures into [`Merit::FAILED`].
pub(crate) struct Evaluator<F> {
    objective: F,
    /// Evaluations in the current start, and the budget for it.
    pub in_start: usize,
    pub budget: usize,
    pub total: usize,
    pub failures: usize,
    pub last_error: Option<Error>,
    n_constraints: Option<usize>,
}

impl<F: FnMut(&[f64]) -> Result<Evaluation>> Evaluator<F> {
    pub fn new(objective: F, budget: usize) -> Self {
        Evaluator {
            objective,
            in_start: 0,
            budget,
            total: 0,
            failures: 0,
            last_error: None,
            n_constraints: None,
        }
    }

    /// Evaluate at `x`; `Ok(None)` once the budget of this start is spent. An `Err` from the
    /// objective or a non-finite value ranks as a failure; only a change in the number of
    /// constraints between calls (a programming error of the caller) is returned as an error.
    pub fn eval(&mut self, x: Vec<f64>) -> Result<Option<Vertex>> {
        if self.in_start >= self.budget {
            return Ok(None);
        }
        self.in_start += 1;
        self.total += 1;
        let e = match (self.objective)(&x) {
            Ok(e) => e,
            Err(err) => {
                self.failures += 1;
                self.last_error = Some(err);
                return Ok(Some(Vertex {
                    x,
                    merit: Merit::FAILED,
                    constraints: Vec::new(),
                }));
            }
        };
        let expected = *self.n_constraints.get_or_insert(e.constraints.len());
        if e.constraints.len() != expected {
            return Err(Error::Dimension {
                field: "evaluation.constraints".into(),
                expected: format!("{expected} constraint values (as the first evaluation)"),
                got: e.constraints.len().to_string(),
            });
        }
        let merit = Merit::of(&e);
        if merit.failed() {
            self.failures += 1;
        }
        Ok(Some(Vertex {
            x,
            merit,
            constraints: e.constraints,
        }))
    }
}

/// What one local search ended with.
pub(crate) struct LocalResult {
    pub best: Vertex,
    pub termination: Termination,
}

/// Shared state of a (multi-start) run: totals, history and the progress callback.
pub(crate) struct Run<'b, F, P> {
    pub eval: Evaluator<F>,
    pub progress: P,
    pub bounds: &'b Bounds,
    pub xatol: f64,
    pub fatol: f64,
    pub max_iterations: usize,
    pub iterations: usize,
    pub history: Vec<f64>,
    /// Best vertex over all starts so far.
    pub best: Option<Vertex>,
}

impl<F, P> Run<'_, F, P>
where
    F: FnMut(&[f64]) -> Result<Evaluation>,
    P: FnMut(&Progress) -> Control,
{
    /// scipy's initial simplex around `x0`, reflected below any upper bound and clipped.
    fn initial_simplex(&self, x0: &[f64]) -> Vec<Vec<f64>> {
        let mut sim = vec![x0.to_vec()];
        for k in 0..x0.len() {
            let mut y = x0.to_vec();
            y[k] = if y[k] != 0.0 {
                (1.0 + NONZERO_DELTA) * y[k]
            } else {
                ZERO_DELTA
            };
            sim.push(y);
        }
        for v in &mut sim {
            for (c, &hi) in v.iter_mut().zip(self.bounds.upper()) {
                if *c > hi {
                    *c = 2.0 * hi - *c;
                }
            }
            self.bounds.clip(v);
        }
        sim
    }

    fn clipped(&self, mut x: Vec<f64>) -> Vec<f64> {
        self.bounds.clip(&mut x);
        x
    }

    /// A point `a·xbar + b·worst`, clipped into the box.
    fn combine(&self, a: f64, xbar: &[f64], b: f64, worst: &[f64]) -> Vec<f64> {
        self.clipped(xbar.iter().zip(worst).map(|(m, w)| a * m + b * w).collect())
    }

    fn record_best(&mut self, v: &Vertex) {
        if self.best.as_ref().map_or(true, |b| v.merit.lt(&b.merit)) {
            self.best = Some(v.clone());
        }
    }

    /// Run Nelder–Mead from `x0` (inside the box). `Ok(None)` when every vertex of the initial
    /// simplex failed to evaluate.
    pub fn local_search(&mut self, x0: &[f64]) -> Result<Option<LocalResult>> {
        let n = x0.len();
        self.eval.in_start = 0;
        let mut sim = Vec::with_capacity(n + 1);
        for x in self.initial_simplex(x0) {
            match self.eval.eval(x.clone())? {
                Some(v) => sim.push(v),
                None => sim.push(Vertex {
                    x,
                    merit: Merit::FAILED,
                    constraints: Vec::new(),
                }),
            }
        }
        sim.sort_by(|a, b| a.merit.cmp(&b.merit));
        if sim[0].merit.failed() {
            return Ok(None);
        }
        self.record_best(&sim[0]);
        let mut local_iterations = 0;
        let mut termination = Termination::MaxIterations;
        while self.eval.in_start < self.eval.budget && local_iterations < self.max_iterations {
            let size = simplex_size(&sim);
            let spread = sim[1..]
                .iter()
                .map(|v| v.merit.spread_from(&sim[0].merit))
                .fold(0.0, f64::max);
            if size <= self.xatol && spread <= self.fatol {
                termination = Termination::SimplexConverged;
                break;
            }
            if !self.step(&mut sim)? {
                break;
            }
            local_iterations += 1;
            self.iterations += 1;
            sim.sort_by(|a, b| a.merit.cmp(&b.merit));
            self.record_best(&sim[0]);
            if self.report(simplex_size(&sim)) == Control::Cancel {
                return Ok(Some(LocalResult {
                    best: sim.swap_remove(0),
                    termination: Termination::Cancelled,
                }));
            }
        }
        if termination != Termination::SimplexConverged && self.eval.in_start >= self.eval.budget {
            termination = Termination::MaxEvaluations;
        }
        Ok(Some(LocalResult {
            best: sim.swap_remove(0),
            termination,
        }))
    }

    /// Push the history entry for the iteration just done and ask the callback whether to go on.
    fn report(&mut self, size: f64) -> Control {
        let Some(best) = self.best.as_ref() else {
            return Control::Continue;
        };
        self.history.push(best.merit.value);
        (self.progress)(&Progress {
            iteration: self.iterations,
            evaluations: self.eval.total,
            best_x: &best.x,
            best_value: best.merit.value,
            size,
        })
    }

    /// One Nelder–Mead iteration on the sorted simplex; `Ok(false)` when the evaluation budget
    /// ran out before it completed (the simplex then keeps its last evaluated vertices).
    fn step(&mut self, sim: &mut [Vertex]) -> Result<bool> {
        let n = sim.len() - 1;
        let mut xbar = sim[0].x.clone();
        for v in &sim[1..n] {
            xbar.iter_mut().zip(&v.x).for_each(|(s, c)| *s += c);
        }
        xbar.iter_mut().for_each(|s| *s /= n as f64);
        let worst = sim[n].x.clone();
        let Some(r) = self
            .eval
            .eval(self.combine(1.0 + RHO, &xbar, -RHO, &worst))?
        else {
            return Ok(false);
        };
        if r.merit.lt(&sim[0].merit) {
            let Some(e) =
                self.eval
                    .eval(self.combine(1.0 + RHO * CHI, &xbar, -RHO * CHI, &worst))?
            else {
                return Ok(false);
            };
            sim[n] = if e.merit.lt(&r.merit) { e } else { r };
            return Ok(true);
        }
        if r.merit.lt(&sim[n - 1].merit) {
            sim[n] = r;
            return Ok(true);
        }
        let shrink = if r.merit.lt(&sim[n].merit) {
            let Some(c) =
                self.eval
                    .eval(self.combine(1.0 + PSI * RHO, &xbar, -PSI * RHO, &worst))?
            else {
                return Ok(false);
            };
            let accept = !r.merit.lt(&c.merit);
            if accept {
                sim[n] = c;
            }
            !accept
        } else {
            let Some(c) = self
                .eval
                .eval(self.combine(1.0 - PSI, &xbar, PSI, &worst))?
            else {
                return Ok(false);
            };
            let accept = c.merit.lt(&sim[n].merit);
            if accept {
                sim[n] = c;
            }
            !accept
        };
        if shrink {
            for j in 1..=n {
                let x = sim[0]
                    .x
                    .iter()
                    .zip(&sim[j].x)
                    .map(|(b, v)| b + SIGMA * (v - b))
                    .collect();
                let Some(v) = self.eval.eval(self.clipped(x))? else {
                    return Ok(false);
                };
                sim[j] = v;
            }
        }
        Ok(true)
    }
}

/// `max_i ‖v_i − v_0‖_∞` over the vertices of a simplex sorted best first.
fn simplex_size(sim: &[Vertex]) -> f64 {
    sim[1..]
        .iter()
        .flat_map(|v| v.x.iter().zip(&sim[0].x).map(|(a, b)| (a - b).abs()))
        .fold(0.0, f64::max)
}
