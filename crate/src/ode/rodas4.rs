//! RODAS4: 6-stage, order 4(3), L-stable, stiffly accurate Rosenbrock method with dense output.
//!
//! Method and coefficients: Hairer & Wanner, *Solving Ordinary Differential Equations II*
//! (2nd ed., 1996), §IV.7 (the method RODAS), in the transformed form (variables `k_i` in state
//! units, matrix `I/(γh) − J`) used by Hairer's Fortran code `rodas.f` (subroutine `ROCOEF`,
//! METH = 1); the same numbers appear in *Numerical Recipes* (3rd ed., §17.5.1, `StepperRoss`).
//! Stiffly accurate: the solution is the last stage plus `k6`, and `k6` itself is the error
//! estimate of the embedded order-3 solution.

use nalgebra::{DMatrix, DVector};

use crate::error::Result;
use crate::ode::controller::{error_norm, Tolerance};
use crate::ode::driver::{Attempt, Counted};
use crate::ode::OdeSystem;

const GAMMA: f64 = 0.25;
const C2: f64 = 0.386;
const C3: f64 = 0.21;
const C4: f64 = 0.63;
const D1: f64 = 0.25;
const D2: f64 = -0.1043;
const D3: f64 = 0.1035;
const D4: f64 = -0.3620000000000023e-01;
const A21: f64 = 1.544;
const A31: f64 = 0.9466785280815826;
const A32: f64 = 0.2557011698983284;
const A41: f64 = 3.314825187068521;
const A42: f64 = 2.896124015972201;
const A43: f64 = 0.9986419139977817;
const A51: f64 = 1.221224509226641;
const A52: f64 = 6.019134481288629;
const A53: f64 = 12.53708332932087;
const A54: f64 = -0.687886036105895;
const C21: f64 = -5.6688;
const C31: f64 = -2.430093356833875;
const C32: f64 = -0.2063599157091915;
const C41: f64 = -0.1073529058151375;
const C42: f64 = -9.594562251023355;
const C43: f64 = -20.47028614809616;
const C51: f64 = 7.496443313967647;
const C52: f64 = -10.24680431464352;
const C53: f64 = -33.99990352819905;
const C54: f64 = 11.7089089320616;
const C61: f64 = 8.083246795921522;
const C62: f64 = -7.981132988064893;
const C63: f64 = -31.52159432874371;
const C64: f64 = 16.31930543123136;
const C65: f64 = -6.058818238834054;
const H21: f64 = 10.12623508344586;
const H22: f64 = -7.487995877610167;
const H23: f64 = -34.80091861555747;
const H24: f64 = -7.992771707568823;
const H25: f64 = 1.025137723295662;
const H31: f64 = -0.6762803392801253;
const H32: f64 = 6.087714651680015;
const H33: f64 = 16.43084320892478;
const H34: f64 = 24.76722511418386;
const H35: f64 = -6.594389125716872;

/// State of the Rosenbrock integrator: the Jacobian and `∂f/∂t` at the current step's start
/// (reused by rejected attempts from the same point) and the stages of the last attempt.
#[derive(Debug, Clone)]
pub(crate) struct Rodas4 {
    jac: DMatrix<f64>,
    dfdt: DVector<f64>,
    jac_time: Option<f64>,
    k: [DVector<f64>; 6],
}

impl Rodas4 {
    /// Workspace for an `n`-state system.
    pub(crate) fn new(n: usize) -> Self {
        let z = DVector::zeros(n);
        Self {
            jac: DMatrix::zeros(n, n),
            dfdt: z.clone(),
            jac_time: None,
            k: std::array::from_fn(|_| z.clone()),
        }
    }

    /// One attempted step of size `h` from `(t, x)` with `f0 = f(t, x)`; stage times are capped
    /// at `t_cap` (just below the next breakpoint). Returns `err = ∞` when `I/(γh) − J` is
    /// singular, so the driver shrinks the step.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &Counted<'_, S>,
        t: f64,
        x: &DVector<f64>,
        f0: &DVector<f64>,
        h: f64,
        t_cap: f64,
        tol: &Tolerance,
    ) -> Result<Attempt> {
        if self.jac_time != Some(t) {
            sys.jacobian(t, x, &mut self.jac)?;
            sys.time_derivative(t, x, &mut self.dfdt)?;
            self.jac_time = Some(t);
        }
        let n = x.len();
        let w = DMatrix::identity(n, n) / (GAMMA * h) - &self.jac;
        sys.lu_decomposition();
        let lu = w.lu();
        let ts = |c: f64| (t + c * h).min(t_cap);
        let ft = &self.dfdt;
        let mut f = DVector::zeros(n);
        let singular = |x_new: DVector<f64>| Attempt {
            f_new: f0.clone(),
            x_new,
            err: f64::INFINITY,
            worst: 0,
        };
        macro_rules! solve {
            ($rhs:expr) => {
                match lu.solve(&$rhs) {
                    Some(k) => k,
                    None => return Ok(singular(x.clone())),
                }
            };
        }
        let k1 = solve!(f0 + (h * D1) * ft);
        sys.rhs(ts(C2), &(x + A21 * &k1), &mut f)?;
        let k2 = solve!(&f + (h * D2) * ft + (C21 / h) * &k1);
        sys.rhs(ts(C3), &(x + A31 * &k1 + A32 * &k2), &mut f)?;
        let k3 = solve!(&f + (h * D3) * ft + (C31 * &k1 + C32 * &k2) / h);
        sys.rhs(ts(C4), &(x + A41 * &k1 + A42 * &k2 + A43 * &k3), &mut f)?;
        let k4 = solve!(&f + (h * D4) * ft + (C41 * &k1 + C42 * &k2 + C43 * &k3) / h);
        let y5 = x + A51 * &k1 + A52 * &k2 + A53 * &k3 + A54 * &k4;
        sys.rhs(ts(1.0), &y5, &mut f)?;
        let k5 = solve!(&f + (C51 * &k1 + C52 * &k2 + C53 * &k3 + C54 * &k4) / h);
        let y6 = y5 + &k5;
        sys.rhs(ts(1.0), &y6, &mut f)?;
        let k6 = solve!(&f + (C61 * &k1 + C62 * &k2 + C63 * &k3 + C64 * &k4 + C65 * &k5) / h);
        let x_new = y6 + &k6;
        let (err, worst) = error_norm(&k6, x, &x_new, tol);
        let mut f_new = DVector::zeros(n);
        if err <= 1.0 {
            sys.rhs(ts(1.0), &x_new, &mut f_new)?;
        }
        self.k = [k1, k2, k3, k4, k5, k6];
        Ok(Attempt {
            f_new,
            x_new,
            err,
            worst,
        })
    }

    /// Continuous extension of the last accepted step (order 3, from `rodas.f`'s `CONTRO`):
    /// `x(t + θh) = (1−θ)x + θ(x̂ + (1−θ)(q₁ + θ q₂))`, with `q₁ = Σ h2j k_j`, `q₂ = Σ h3j k_j`,
    /// that is `[Δ, B, C, E] = [x̂ − x, q₁, q₂, 0]` in [`crate::ode::DenseStep`]'s form.
    pub(crate) fn extension(&self, x: &DVector<f64>, x_new: &DVector<f64>) -> [DVector<f64>; 4] {
        let [k1, k2, k3, k4, k5, _] = &self.k;
        let q1 = H21 * k1 + H22 * k2 + H23 * k3 + H24 * k4 + H25 * k5;
        let q2 = H31 * k1 + H32 * k2 + H33 * k3 + H34 * k4 + H35 * k5;
        [x_new - x, q1, q2, DVector::zeros(x.len())]
    }
}
