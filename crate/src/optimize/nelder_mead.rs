//! Bounded, optionally constrained, derivative-free minimisation by the Nelder–Mead simplex.
//!
//! The iteration (see `simplex.rs`) reproduces `scipy.optimize.minimize(method='Nelder-Mead',
//! bounds=…)`: same coefficients, same initial simplex (5 % of each nonzero coordinate of `x0`,
//! 0.00025 along zero coordinates), same clipping of trial points into the box, same `xatol` /
//! `fatol` test. Differences, on purpose: a start outside the box is an error (scipy clips it with a
//! warning); `iterations` counts completed iterations (scipy's `nit` is one more); failed
//! evaluations rank last instead of raising; constraints `g_j(x) ≤ 0` by an adaptive exact
//! penalty (see [`nelder_mead_constrained`] and `merit.rs`). Without constraints the penalty is
//! zero and the path is scipy's.
//!
//! Multi-start: with `starts = k > 0` the search is run again from the first `k` Halton points of
//! the box (see `multistart.rs`) after the run from `x0`, and the best result of all is returned.
//! The iteration and evaluation limits apply to each start; the history and the progress reports
//! run on across starts and always show the best point found so far.

use serde::{Deserialize, Serialize};

use super::merit::{ConstraintStatus, Evaluation};
use super::multistart::{halton_points, MAX_DIMENSION};
use super::simplex::{Evaluator, LocalResult, Run};
use super::{Bounds, Control, Progress, Termination};
use crate::error::{in_range, Error, Result};

/// Largest number of extra starts of a multi-start run.
pub const MAX_STARTS: usize = 1000;

/// Local searches per start at most (the first and its penalty rounds), and the factor by which
/// each round raises the penalty weight.
const PENALTY_ROUNDS: usize = 8;
const PENALTY_GROWTH: f64 = 10.0;

/// Settings of a Nelder–Mead run. Defaults are scipy's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default)]
pub struct NelderMeadOptions {
    /// Convergence when every vertex lies within `xatol` (units of `x`, per coordinate) of the
    /// best one… Allowed `[0, ∞)`; default 1e-4.
    pub xatol: f64,
    /// … and every vertex's value lies within `fatol` of the best one (units of `f`; with
    /// constraints, the penalised value). Allowed `[0, ∞)`; default 1e-4.
    pub fatol: f64,
    /// Iteration limit per start; `None` gives 200·n. Allowed `≥ 1`.
    pub max_iterations: Option<usize>,
    /// Evaluation limit per start, failed evaluations included; `None` gives 200·n.
    /// Allowed `≥ n + 1` (the initial simplex).
    pub max_evaluations: Option<usize>,
    /// Extra starts from Halton points of the box (needs finite bounds and n ≤ 16);
    /// 0 = only `x0`. Allowed `[0, 1000]`; default 0.
    pub starts: usize,
}

impl Default for NelderMeadOptions {
    fn default() -> Self {
        NelderMeadOptions {
            xatol: 1e-4,
            fatol: 1e-4,
            max_iterations: None,
            max_evaluations: None,
            starts: 0,
        }
    }
}

/// The result of a Nelder–Mead run.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Minimum {
    /// Best point found (feasible if any feasible point was evaluated).
    pub x: Vec<f64>,
    /// Objective value at `x`.
    pub value: f64,
    /// Each constraint `g_j` at `x` and whether it holds.
    pub constraints: Vec<ConstraintStatus>,
    /// Whether every constraint holds at `x`.
    pub feasible: bool,
    /// Iterations completed, all starts together.
    pub iterations: usize,
    /// Objective evaluations, all starts together, failed ones included.
    pub evaluations: usize,
    /// Evaluations that failed (an `Err` or a non-finite value).
    pub failed_evaluations: usize,
    /// Why the run stopped: that of the start that found `x`, or `Cancelled`.
    pub termination: Termination,
    /// Which start found `x`: 0 for `x0`, k for the k-th Halton point.
    pub best_start: usize,
    /// Objective value of the best point so far after each iteration (for a convergence plot).
    pub history: Vec<f64>,
}

impl NelderMeadOptions {
    /// Check the options for `n` parameters in `bounds`; errors name the field and its range.
    fn validate(&self, n: usize, bounds: &Bounds) -> Result<()> {
        in_range("xatol", self.xatol, 0.0, f64::INFINITY)?;
        in_range("fatol", self.fatol, 0.0, f64::INFINITY)?;
        let limit = |field: &str, v: Option<usize>, min: usize| match v {
            Some(v) if v < min => Err(Error::OutOfRange {
                field: field.into(),
                value: v as f64,
                min: min as f64,
                max: f64::INFINITY,
            }),
            _ => Ok(()),
        };
        limit("max_iterations", self.max_iterations, 1)?;
        limit("max_evaluations", self.max_evaluations, n + 1)?;
        if self.starts > 0 {
            in_range("starts", self.starts as f64, 0.0, MAX_STARTS as f64)?;
            if !bounds.is_finite() {
                return Err(Error::Invalid {
                    what:
                        "starts > 0 needs finite bounds.lower and bounds.upper on every parameter"
                            .into(),
                });
            }
            in_range(
                "number of parameters with starts > 0",
                n as f64,
                1.0,
                MAX_DIMENSION as f64,
            )?;
        }
        Ok(())
    }
}

/// Minimise `objective(x)` over the box `bounds`, starting from `x0` (inside the box).
/// A failing objective (an `Err`, NaN or ±∞) marks that point infeasible; the search goes on.
/// `progress` is called after each iteration and may cancel. Errors: invalid options, bounds or
/// start (naming the field and its range), or every vertex of every initial simplex failing.
pub fn nelder_mead<F, P>(
    mut objective: F,
    x0: &[f64],
    bounds: &Bounds,
    options: &NelderMeadOptions,
    progress: P,
) -> Result<Minimum>
where
    F: FnMut(&[f64]) -> Result<f64>,
    P: FnMut(&Progress) -> Control,
{
    nelder_mead_constrained(
        |x| objective(x).map(Evaluation::unconstrained),
        x0,
        bounds,
        options,
        progress,
    )
}

/// Minimise `problem(x).value` subject to `problem(x).constraints[j] ≤ 0` over the box `bounds`.
/// Inside the simplex points are ranked by the exact penalty `f + Σ_j μ_j·max(0, g_j)`, with
/// `μ_j` first estimated from the initial simplex (the variation of `f` over that of `g_j`, so
/// the units of each `g_j` do not matter). A search that converges to an infeasible point (with
/// no feasible point known within `fatol` of it) had weights below the multipliers: it is
/// repeated from there with weights ten times larger, at most 7 times, within the same
/// evaluation budget. The result is the best point evaluated, feasibility first (see
/// `merit.rs`): feasible whenever a feasible point was found. Otherwise as [`nelder_mead`];
/// every call must return the same number of constraint values.
pub fn nelder_mead_constrained<F, P>(
    problem: F,
    x0: &[f64],
    bounds: &Bounds,
    options: &NelderMeadOptions,
    progress: P,
) -> Result<Minimum>
where
    F: FnMut(&[f64]) -> Result<Evaluation>,
    P: FnMut(&Progress) -> Control,
{
    bounds.check_start(x0)?;
    let n = x0.len();
    options.validate(n, bounds)?;
    let evaluator = Evaluator::new(problem, options.max_evaluations.unwrap_or(200 * n));
    let max_iterations = options.max_iterations.unwrap_or(200 * n);
    let mut run = Run::new(
        evaluator,
        progress,
        bounds,
        (options.xatol, options.fatol),
        max_iterations,
    );
    let mut starts = vec![x0.to_vec()];
    starts.extend(halton_points(bounds, options.starts));
    let mut found: Option<(usize, Termination)> = None;
    for (k, start) in starts.iter().enumerate() {
        let before = run.best.as_ref().map(|b| b.merit);
        let Some(local) = search_from(&mut run, start)? else {
            continue;
        };
        let after = run.best.as_ref().map(|b| b.merit);
        let improved = match (before, after) {
            (Some(b), Some(a)) => a.cmp_feasibility_first(&b).is_lt(),
            (None, a) => a.is_some(),
            (Some(_), None) => false,
        };
        if improved || local.termination == Termination::Cancelled {
            let best_start = if improved {
                k
            } else {
                found.map_or(k, |f| f.0)
            };
            found = Some((best_start, local.termination));
        }
        if local.termination == Termination::Cancelled {
            break;
        }
    }
    let (Some(best), Some((best_start, termination))) = (run.best, found) else {
        let reason = run
            .eval
            .last_error
            .map_or("a non-finite value".to_string(), |e| e.to_string());
        return Err(Error::Invalid {
            what: format!("the objective failed at every vertex of every initial simplex (last failure: {reason})"),
        });
    };
    let constraints: Vec<ConstraintStatus> = best
        .constraints
        .iter()
        .map(|&g| ConstraintStatus {
            value: g,
            holds: g <= 0.0,
        })
        .collect();
    Ok(Minimum {
        feasible: constraints.iter().all(|c| c.holds),
        x: best.x,
        value: best.merit.value,
        constraints,
        iterations: run.iterations,
        evaluations: run.eval.total,
        failed_evaluations: run.eval.failures,
        termination,
        best_start,
        history: run.history,
    })
}

/// One start: a local search, then penalty rounds while it converges to an infeasible point that
/// no known feasible point matches within `fatol` (the weight was below the multiplier).
fn search_from<F, P>(run: &mut Run<'_, F, P>, start: &[f64]) -> Result<Option<LocalResult>>
where
    F: FnMut(&[f64]) -> Result<Evaluation>,
    P: FnMut(&Progress) -> Control,
{
    run.begin_start();
    let Some(mut local) = run.local_search(start, None)? else {
        return Ok(None);
    };
    for _ in 1..PENALTY_ROUNDS {
        let matched = run.best.as_ref().is_some_and(|b| {
            b.merit.violation == 0.0 && b.merit.value <= local.best.score + run.fatol
        });
        if local.termination != Termination::SimplexConverged
            || local.best.merit.violation == 0.0
            || matched
        {
            break;
        }
        let weights = local.weights.iter().map(|w| w * PENALTY_GROWTH).collect();
        let Some(next) = run.local_search(&local.best.x, Some(weights))? else {
            break;
        };
        local = next;
    }
    Ok(Some(local))
}
