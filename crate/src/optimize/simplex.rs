//! The Nelder–Mead simplex iteration from one start, shared by every public entry point.
//!
//! J. A. Nelder and R. Mead, "A simplex method for function minimization", Comput. J. 7 (1965),
//! with the coefficients and tie rules of J. C. Lagarias, J. A. Reeds, M. H. Wright and
//! P. E. Wright, "Convergence properties of the Nelder–Mead simplex method in low dimensions",
//! SIAM J. Optim. 9 (1998): reflection ρ = 1, expansion χ = 2, contraction ψ = ½, shrink σ = ½.
//! The step order, the initial simplex and the bound handling (every trial point clipped into the
//! box; initial vertices past an upper bound reflected inside first) follow scipy's
//! `_minimize_neldermead` (scipy ≥ 1.7) operation by operation, so both take the same path on the
//! same problem. Vertices are compared by their penalised value `f + μ·v` (`merit.rs`), which is
//! `f` itself on a problem without constraints.

use super::merit::{initial_weights, Evaluation, Merit};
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

/// An evaluated point: where, its merit, its constraint values, and its penalised value under
/// the weight of the local search that evaluated it.
#[derive(Debug, Clone)]
pub(crate) struct Vertex {
    pub x: Vec<f64>,
    pub merit: Merit,
    pub constraints: Vec<f64>,
    pub score: f64,
}

impl Vertex {
    fn failed(x: Vec<f64>) -> Vertex {
        Vertex {
            x,
            merit: Merit::FAILED,
            constraints: Vec::new(),
            score: f64::INFINITY,
        }
    }
}

/// Counts evaluations against a budget and turns failures into [`Merit::FAILED`].
pub(crate) struct Evaluator<F> {
    objective: F,
    /// Evaluations in the current start, and the budget for it.
    pub in_start: usize,
    pub budget: usize,
    /// Evaluations of the whole run, and how many of them failed.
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
    fn eval(&mut self, x: Vec<f64>, weights: &[f64]) -> Result<Option<Vertex>> {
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
                return Ok(Some(Vertex::failed(x)));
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
        let score = merit.penalised(&e.constraints, weights);
        Ok(Some(Vertex {
            x,
            merit,
            constraints: e.constraints,
            score,
        }))
    }
}

/// What one local search ended with: its best vertex by penalised value, why it stopped, and
/// the penalty weights it used.
pub(crate) struct LocalResult {
    pub best: Vertex,
    pub termination: Termination,
    pub weights: Vec<f64>,
}

/// Shared state of a (multi-start) run: totals, history and the progress callback.
pub(crate) struct Run<'b, F, P> {
    pub eval: Evaluator<F>,
    pub progress: P,
    pub bounds: &'b Bounds,
    pub xatol: f64,
    pub fatol: f64,
    pub max_iterations: usize,
    /// Iterations of the current start (its penalty rounds included), and of the whole run.
    pub start_iterations: usize,
    pub iterations: usize,
    pub history: Vec<f64>,
    /// Best point evaluated so far, feasibility first (see `merit.rs`).
    pub best: Option<Vertex>,
    /// Penalty weights of the current local search, one per constraint.
    weights: Vec<f64>,
}

impl<'b, F, P> Run<'b, F, P>
where
    F: FnMut(&[f64]) -> Result<Evaluation>,
    P: FnMut(&Progress) -> Control,
{
    pub fn new(
        eval: Evaluator<F>,
        progress: P,
        bounds: &'b Bounds,
        tolerances: (f64, f64),
        max_iterations: usize,
    ) -> Self {
        Run {
            eval,
            progress,
            bounds,
            xatol: tolerances.0,
            fatol: tolerances.1,
            max_iterations,
            start_iterations: 0,
            iterations: 0,
            history: Vec::new(),
            best: None,
            weights: Vec::new(),
        }
    }

    /// Begin a new start: its evaluation and iteration counts begin again at 0.
    pub fn begin_start(&mut self) {
        self.eval.in_start = 0;
        self.start_iterations = 0;
    }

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

    /// Evaluate `x` clipped into the box, keeping the best point seen.
    fn evaluate(&mut self, mut x: Vec<f64>) -> Result<Option<Vertex>> {
        self.bounds.clip(&mut x);
        let v = self.eval.eval(x, &self.weights)?;
        if let Some(v) = &v {
            let better = |b: &Vertex| v.merit.cmp_feasibility_first(&b.merit).is_lt();
            if !v.merit.failed() && self.best.as_ref().map_or(true, better) {
                self.best = Some(v.clone());
            }
        }
        Ok(v)
    }

    /// The point `a·xbar + b·worst`, clipped and evaluated.
    fn evaluate_combination(
        &mut self,
        a: f64,
        xbar: &[f64],
        b: f64,
        worst: &[f64],
    ) -> Result<Option<Vertex>> {
        self.evaluate(xbar.iter().zip(worst).map(|(m, w)| a * m + b * w).collect())
    }

    /// Run Nelder–Mead from `x0` (inside the box) on the current start's budget, ranking by
    /// the penalty with `weights`; with `None` they are estimated from the initial simplex
    /// ([`initial_weights`]). `Ok(None)` when every vertex of the initial simplex failed.
    pub fn local_search(
        &mut self,
        x0: &[f64],
        weights: Option<Vec<f64>>,
    ) -> Result<Option<LocalResult>> {
        let n = x0.len();
        let estimate = weights.is_none();
        self.weights = weights.unwrap_or_default();
        let mut sim = Vec::with_capacity(n + 1);
        for x in self.initial_simplex(x0) {
            let v = self.evaluate(x.clone())?;
            sim.push(v.unwrap_or_else(|| Vertex::failed(x)));
        }
        if estimate {
            if let Some(m) = sim.iter().map(|v| v.constraints.len()).max() {
                let merits: Vec<Merit> = sim.iter().map(|v| v.merit).collect();
                // Failed vertices carry no constraint values: give them the right length.
                let zeros = vec![0.0; m];
                let constraints: Vec<&[f64]> = sim
                    .iter()
                    .map(|v| {
                        if v.merit.failed() {
                            &zeros[..]
                        } else {
                            &v.constraints[..]
                        }
                    })
                    .collect();
                self.weights = initial_weights(&merits, &constraints);
            }
            let w = &self.weights;
            sim.iter_mut()
                .for_each(|v| v.score = v.merit.penalised(&v.constraints, w));
        }
        sort(&mut sim);
        if sim[0].merit.failed() {
            return Ok(None);
        }
        let mut termination = Termination::MaxIterations;
        while self.eval.in_start < self.eval.budget && self.start_iterations < self.max_iterations {
            let spread = sim[1..]
                .iter()
                .map(|v| (v.score - sim[0].score).abs())
                .fold(0.0, f64::max);
            if simplex_size(&sim) <= self.xatol && spread <= self.fatol {
                termination = Termination::SimplexConverged;
                break;
            }
            if !self.step(&mut sim)? {
                break;
            }
            self.start_iterations += 1;
            self.iterations += 1;
            sort(&mut sim);
            if self.report(simplex_size(&sim)) == Control::Cancel {
                termination = Termination::Cancelled;
                break;
            }
        }
        if termination == Termination::MaxIterations && self.eval.in_start >= self.eval.budget {
            termination = Termination::MaxEvaluations;
        }
        Ok(Some(LocalResult {
            best: sim.swap_remove(0),
            termination,
            weights: self.weights.clone(),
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
        let Some(r) = self.evaluate_combination(1.0 + RHO, &xbar, -RHO, &worst)? else {
            return Ok(false);
        };
        if r.score < sim[0].score {
            let Some(e) = self.evaluate_combination(1.0 + RHO * CHI, &xbar, -RHO * CHI, &worst)?
            else {
                return Ok(false);
            };
            sim[n] = if e.score < r.score { e } else { r };
            return Ok(true);
        }
        if r.score < sim[n - 1].score {
            sim[n] = r;
            return Ok(true);
        }
        // Contraction: outside (toward the reflected point) if it beat the worst, else inside.
        let (contracted, accept) = if r.score < sim[n].score {
            let Some(c) = self.evaluate_combination(1.0 + PSI * RHO, &xbar, -PSI * RHO, &worst)?
            else {
                return Ok(false);
            };
            let accept = c.score <= r.score;
            (c, accept)
        } else {
            let Some(c) = self.evaluate_combination(1.0 - PSI, &xbar, PSI, &worst)? else {
                return Ok(false);
            };
            let accept = c.score < sim[n].score;
            (c, accept)
        };
        if accept {
            sim[n] = contracted;
            return Ok(true);
        }
        for j in 1..=n {
            let x = sim[0]
                .x
                .iter()
                .zip(&sim[j].x)
                .map(|(b, v)| b + SIGMA * (v - b))
                .collect();
            let Some(v) = self.evaluate(x)? else {
                return Ok(false);
            };
            sim[j] = v;
        }
        Ok(true)
    }
}

/// Sort best first by penalised value (stable, as numpy's sort of so few values).
fn sort(sim: &mut [Vertex]) {
    sim.sort_by(|a, b| a.score.total_cmp(&b.score));
}

/// `max_i ‖v_i − v_0‖_∞` over the vertices of a simplex sorted best first.
fn simplex_size(sim: &[Vertex]) -> f64 {
    sim[1..]
        .iter()
        .flat_map(|v| v.x.iter().zip(&sim[0].x).map(|(a, b)| (a - b).abs()))
        .fold(0.0, f64::max)
}
