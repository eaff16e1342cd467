//! One evaluation of an objective with constraints, and how evaluations are ranked.
//!
//! Constraints are `g_j(x) ≤ 0`; a point's violation is `v = Σ_j max(0, g_j)`. Two rankings:
//! - inside the simplex, the exact ℓ₁ penalty `P = f + Σ_j μ_j·max(0, g_j)` (S.-P. Han and
//!   O. L. Mangasarian, "Exact penalty functions in nonlinear programming", Math. Program. 17,
//!   1979): for weights `μ_j` above the Lagrange multipliers its minimiser is the constrained
//!   optimum itself, and points just across a constraint stay comparable, so the simplex can
//!   slide along an active constraint (an extreme barrier, or ranking every feasible point first,
//!   makes it stall there). One weight per constraint, so constraints in different units are
//!   weighed fairly; the weights are adapted by the caller (see `nelder_mead.rs`);
//! - for the result, feasibility first (K. Deb, "An efficient constraint handling method for
//!   genetic algorithms", Comput. Methods Appl. Mech. Eng. 186, 2000): a feasible point beats an
//!   infeasible one, feasible points compare by `f`, infeasible ones by `v`.
//!
//! A failed evaluation (an `Err`, a NaN or an infinity) ranks below every evaluated point in both.

use std::cmp::Ordering;

/// The value of the objective at a point and the values of the constraint functions `g_j(x)`
/// (each must be `≤ 0` for the point to be feasible; `g_j` is in whatever unit the caller
/// chose, e.g. `overshoot − 10` in %).
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Objective value `f(x)` (to be minimised).
    pub value: f64,
    /// Constraint values `g_j(x)`; feasible when all are `≤ 0`.
    pub constraints: Vec<f64>,
}

impl Evaluation {
    /// An evaluation with no constraints.
    pub fn unconstrained(value: f64) -> Self {
        Evaluation {
            value,
            constraints: Vec::new(),
        }
    }
}

/// Whether one constraint holds at the result.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ConstraintStatus {
    /// `g_j(x)` at the result.
    pub value: f64,
    /// `g_j(x) ≤ 0`.
    pub holds: bool,
}

/// An evaluated point's objective value and total violation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Merit {
    /// Total violation `Σ_j max(0, g_j)`; 0 when feasible, +∞ for a failed evaluation.
    pub violation: f64,
    /// Objective value; +∞ for a failed evaluation.
    pub value: f64,
}

impl Merit {
    /// The rank of a failed evaluation: below every evaluated point.
    pub const FAILED: Merit = Merit {
        violation: f64::INFINITY,
        value: f64::INFINITY,
    };

    /// Rank an evaluation; a NaN or infinite objective or constraint counts as a failure.
    pub fn of(e: &Evaluation) -> Merit {
        if !e.value.is_finite() || e.constraints.iter().any(|g| !g.is_finite()) {
            return Merit::FAILED;
        }
        let violation = e.constraints.iter().map(|g| g.max(0.0)).sum();
        Merit {
            violation,
            value: e.value,
        }
    }

    /// Whether this is the rank of a failed evaluation.
    pub fn failed(&self) -> bool {
        self.violation == f64::INFINITY
    }

    /// The exact penalty `f + Σ_j μ_j·max(0, g_j)` of a point with these constraint values
    /// (+∞ for a failure; exactly `f` when feasible).
    pub fn penalised(&self, constraints: &[f64], weights: &[f64]) -> f64 {
        if self.failed() {
            f64::INFINITY
        } else if self.violation == 0.0 {
            self.value
        } else {
            self.value
                + constraints
                    .iter()
                    .zip(weights)
                    .map(|(g, w)| w * g.max(0.0))
                    .sum::<f64>()
        }
    }

    /// Feasibility-first order: feasible before infeasible, then by `f` (feasible) or `v`.
    pub fn cmp_feasibility_first(&self, other: &Merit) -> Ordering {
        match (self.violation == 0.0, other.violation == 0.0) {
            (true, true) => self.value.total_cmp(&other.value),
            (true, false) => Ordering::Less,
            (false, true) => Ordering::Greater,
            (false, false) => self.violation.total_cmp(&other.violation),
        }
    }
}

/// Initial penalty weights from a simplex (`merits[0]`, `constraints[0]` at its centre): for
/// each constraint the ratio of the objective's variation to that constraint's over the edges,
/// `μ_j = Σ_k |Δf_k| / Σ_k |Δg_jk|` — the size a Lagrange multiplier has in these units — or 1
/// where that ratio is undefined (the constraint does not vary, or evaluations failed).
pub(crate) fn initial_weights(merits: &[Merit], constraints: &[&[f64]]) -> Vec<f64> {
    let ok = |k: usize| !merits[k].failed() && !merits[0].failed();
    let df: f64 = (1..merits.len())
        .filter(|&k| ok(k))
        .map(|k| (merits[k].value - merits[0].value).abs())
        .sum();
    (0..constraints[0].len())
        .map(|j| {
            let dg: f64 = (1..merits.len())
                .filter(|&k| ok(k))
                .map(|k| (constraints[k][j] - constraints[0][j]).abs())
                .sum();
            let w = df / dg;
            if w.is_finite() && w > 0.0 {
                w
            } else {
                1.0
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(value: f64, g: &[f64]) -> Merit {
        Merit::of(&Evaluation {
            value,
            constraints: g.to_vec(),
        })
    }

    #[test]
    fn feasible_beats_infeasible_whatever_the_value() {
        let lt = |a: Merit, b: Merit| a.cmp_feasibility_first(&b) == Ordering::Less;
        assert!(lt(m(100.0, &[-1.0]), m(-100.0, &[0.1])));
        assert!(lt(m(1.0, &[0.0]), m(2.0, &[-5.0])));
        assert!(lt(m(5.0, &[0.1]), m(-5.0, &[0.2])));
        assert!(lt(m(1e300, &[1e300]), Merit::FAILED));
        assert!(m(f64::NAN, &[]).failed());
        assert!(m(1.0, &[f64::NAN]).failed());
    }

    #[test]
    fn penalty_adds_the_weighted_violations() {
        let g = [0.5, -1.0, 0.25];
        assert_eq!(m(2.0, &g).penalised(&g, &[4.0, 100.0, 8.0]), 6.0);
        assert_eq!(m(2.0, &[-0.5]).penalised(&[-0.5], &[f64::INFINITY]), 2.0);
        assert_eq!(Merit::FAILED.penalised(&[], &[]), f64::INFINITY);
    }

    #[test]
    fn initial_weights_are_ratios_of_variations_per_constraint() {
        // f varies by 3 + 1; g_0 by 2 + 1; g_1 (in other units) by 2000 + 1000; g_2 not at all.
        let g: [&[f64]; 3] = [
            &[0.0, 0.0, -1.0],
            &[2.0, 2000.0, -1.0],
            &[1.0, -1000.0, -1.0],
        ];
        let merits = [m(1.0, g[0]), m(4.0, g[1]), m(0.0, g[2])];
        assert_eq!(
            initial_weights(&merits, &g),
            vec![4.0 / 3.0, 4.0 / 3000.0, 1.0]
        );
    }
}
