//! Van der Pol, μ = 1000 (stiff, with fast relaxation jumps), against scipy Radau at rtol 1e-10
//! (tests/fixtures/ode_vdp.json from tests/reference/gen_ode_fixtures.py).

mod support;

use nalgebra::{DMatrix, DVector};
use servodyn::error::Result;
use servodyn::ode::{solve, Method, OdeSystem, Options};
use support::{fixture, floats};

struct VanDerPol {
    mu: f64,
}

impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) -> Result<()> {
        dy[0] = y[1];
        dy[1] = self.mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
        Ok(())
    }
    fn jacobian(&self, _t: f64, y: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<()> {
        j[(0, 0)] = 0.0;
        j[(0, 1)] = 1.0;
        j[(1, 0)] = -2.0 * self.mu * y[0] * y[1] - 1.0;
        j[(1, 1)] = self.mu * (1.0 - y[0] * y[0]);
        Ok(())
    }
}

/// Largest |y1 − y1_ref| over the fixture's grid (every 100 s on [0, 3000]).
fn worst_deviation(method: Method, rtol: f64) -> (f64, usize) {
    let fx = fixture("ode_vdp.json");
    let t = floats(&fx["t"]);
    let y1 = floats(&fx["y1"]);
    let sys = VanDerPol {
        mu: fx["mu"].as_f64().expect("mu"),
    };
    let o = Options {
        method,
        rtol,
        atol: rtol * 1e-2,
        n_output: t.len(),
        ..Options::default()
    };
    let sol = solve(&sys, 0.0, &DVector::from_vec(vec![2.0, 0.0]), 3000.0, &o).expect("solve");
    let worst = sol
        .x
        .iter()
        .zip(&y1)
        .map(|(x, r)| (x[0] - r).abs())
        .fold(0.0, f64::max);
    (worst, sol.stats.steps_accepted)
}

#[test]
fn rodas4_matches_radau_at_tight_tolerance() {
    // Both at rtol 1e-10: observed 3e-10 (y1 is O(1)). Bound 1e-8: the grid points nearest the
    // jumps (7, 14 and 21 s before them) amplify phase errors, so allow some growth.
    let (worst, _) = worst_deviation(Method::Rodas4, 1e-10);
    assert!(worst < 1e-8, "deviation {worst:e}");
}

#[test]
fn rodas4_and_auto_at_default_tolerance() {
    // rtol 1e-6: observed 5e-6 in ~1400 steps for both; bound 1e-4 and 5000 steps (an explicit
    // method would need millions: |λ| ≈ 3000 s⁻¹ on the slow branch over 3000 s).
    for m in [Method::Rodas4, Method::Auto] {
        let (worst, steps) = worst_deviation(m, 1e-6);
        assert!(worst < 1e-4, "{m:?}: deviation {worst:e}");
        assert!(steps < 5000, "{m:?}: {steps} steps");
    }
}
