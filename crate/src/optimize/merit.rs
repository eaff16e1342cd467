//! One evaluation of an objective with constraints, and the feasibility-first order on them.
//!
//! Constraints are `g_j(x) ≤ 0`. Points are compared by the rules of K. Deb, "An efficient
//! constraint handling method for genetic algorithms", Comput. Methods Appl. Mech. Eng. 186 (2000):
//! a feasible point beats an infeasible one; two feasible points compare by objective value; two
//! infeasible points compare by total violation `Σ_j max(0, g_j)`. This needs no penalty weight to
//! tune, and Nelder–Mead only ever compares values, so it applies unchanged. A failed evaluation
//! ranks below every evaluated point.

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
pub struct ConstraintStatus {
    /// `g_j(x)` at the result.
    pub value: f64,
    /// `g_j(x) ≤ 0`.
    pub holds: bool,
}

/// A point's rank under the feasibility-first order: `(violation, value)` compared
/// lexicographically, with the value ignored between infeasible points.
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

    /// Total order: feasibility first, then the objective (feasible) or the violation (infeasible).
    pub fn cmp(&self, other: &Merit) -> Ordering {
        let (a_ok, b_ok) = (self.violation == 0.0, other.violation == 0.0);
        match (a_ok, b_ok) {
            (true, true) => self.value.total_cmp(&other.value),
            (true, false) => Ordering::Less,
            (false, true) => Ordering::Greater,
            (false, false) => self.violation.total_cmp(&other.violation),
        }
    }

    /// `self` strictly better than `other`.
    pub fn lt(&self, other: &Merit) -> bool {
        self.cmp(other) == Ordering::Less
    }

    /// Distance used by the `fatol` test between a vertex and the best vertex:
    /// `|f − f_best| + |v − v_best|`. Unconstrained, this is scipy's `|f − f_best|`.
    pub fn spread_from(&self, best: &Merit) -> f64 {
        if self.failed() || best.failed() {
            return f64::INFINITY;
        }
        (self.value - best.value).abs() + (self.violation - best.violation).abs()
    }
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
        assert!(m(100.0, &[-1.0]).lt(&m(-100.0, &[0.1])));
        assert!(m(1.0, &[0.0]).lt(&m(2.0, &[-5.0])));
        assert!(m(5.0, &[0.1]).lt(&m(-5.0, &[0.2])));
        assert!(m(1e300, &[1e300]).lt(&Merit::FAILED));
        assert!(m(f64::NAN, &[]).failed());
        assert!(m(1.0, &[f64::NAN]).failed());
    }
}
