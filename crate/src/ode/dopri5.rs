//! Dormand–Prince 5(4) step with dense output and Hairer's stiffness test.
//!
//! Coefficients: Dormand & Prince (1980), as tabulated in HNW I, Table II.5.2; the error
//! coefficients `e = b − b̂` and the dense-output coefficients `d` are those of Hairer's code
//! DOPRI5 (HNW I §II.6, "Dense output for DOPRI5", and the routine CONTD5).

use nalgebra::DVector;

use crate::error::Result;
use crate::ode::controller::{error_norm, Tolerance};
use crate::ode::driver::{Attempt, Counted};
use crate::ode::OdeSystem;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Hairer's stiffness test (HNW I §IV.2, p. 23, and DOPRI5's `NSTIFF` logic): the quotient
/// `h·‖k7 − k6‖ / ‖x̂ − x_6‖` estimates `|hλ|` of the dominant eigenvalue; DOPRI5's stability
/// region reaches about 3.3 along the negative real axis, so a value above 3.25 on 15 accepted
/// steps (not interrupted by 6 steps below it) means the step size is limited by stability.
const STIFF_LIMIT: f64 = 3.25;
const STIFF_COUNT: usize = 15;
const NONSTIFF_RESET: usize = 6;

/// State of the explicit integrator between steps: the stages of the last attempt (for dense
/// output and the stiffness test) and the stiffness counters.
#[derive(Debug, Clone)]
pub(crate) struct Dopri5 {
    k: [DVector<f64>; 7],
    x_stage6: DVector<f64>,
    stiff_hits: usize,
    nonstiff_hits: usize,
}

impl Dopri5 {
    /// Workspace for an `n`-state system.
    pub(crate) fn new(n: usize) -> Self {
        let z = DVector::zeros(n);
        Self {
            k: std::array::from_fn(|_| z.clone()),
            x_stage6: z,
            stiff_hits: 0,
            nonstiff_hits: 0,
        }
    }

    /// One attempted step of size `h` from `(t, x)` with `f0 = f(t, x)`. Stage times are capped
    /// at `t_cap` (just below the next breakpoint) so that no stage sees the far side of a kink.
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
        let ts = |c: f64| (t + c * h).min(t_cap);
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        k1.copy_from(f0);
        sys.rhs(ts(C2), &(x + (h * A21) * &*k1), k2)?;
        sys.rhs(ts(C3), &(x + h * (A31 * &*k1 + A32 * &*k2)), k3)?;
        sys.rhs(
            ts(C4),
            &(x + h * (A41 * &*k1 + A42 * &*k2 + A43 * &*k3)),
            k4,
        )?;
        sys.rhs(
            ts(C5),
            &(x + h * (A51 * &*k1 + A52 * &*k2 + A53 * &*k3 + A54 * &*k4)),
            k5,
        )?;
        self.x_stage6 = x + h * (A61 * &*k1 + A62 * &*k2 + A63 * &*k3 + A64 * &*k4 + A65 * &*k5);
        sys.rhs(ts(1.0), &self.x_stage6, k6)?;
        let x_new = x + h * (A71 * &*k1 + A73 * &*k3 + A74 * &*k4 + A75 * &*k5 + A76 * &*k6);
        sys.rhs(ts(1.0), &x_new, k7)?;
        let e = h * (E1 * &*k1 + E3 * &*k3 + E4 * &*k4 + E5 * &*k5 + E6 * &*k6 + E7 * &*k7);
        let (err, worst) = error_norm(&e, x, &x_new, tol);
        Ok(Attempt {
            f_new: k7.clone(),
            x_new,
            err,
            worst,
        })
    }

    /// Continuous extension of the last accepted step (HNW I §II.6, order 4, in the form of
    /// `CONTD5`): with `Δ = x̂ − x`, `B = h·k1 − Δ`, `C = Δ − h·k7 − B`, `E = h·Σ dᵢkᵢ`,
    /// `x(t + θh) = x + θ(Δ + (1−θ)(B + θ(C + (1−θ)E)))`, for `θ ∈ [0, 1]`
    /// ([`crate::ode::DenseStep`]'s form): `[Δ, B, C, E]`.
    pub(crate) fn extension(
        &self,
        x: &DVector<f64>,
        x_new: &DVector<f64>,
        h: f64,
    ) -> [DVector<f64>; 4] {
        let [k1, _, k3, k4, k5, k6, k7] = &self.k;
        let diff = x_new - x;
        let bspl = h * k1 - &diff;
        let r4 = &diff - h * k7 - &bspl;
        let r5 = h * (D1 * k1 + D3 * k3 + D4 * k4 + D5 * k5 + D6 * k6 + D7 * k7);
        [diff, bspl, r4, r5]
    }

    /// Update the stiffness test after an accepted step to `x_new` of size `h`; true when the
    /// problem has been stiff for [`STIFF_COUNT`] recent steps.
    pub(crate) fn stiffness_detected(&mut self, x_new: &DVector<f64>, h: f64) -> bool {
        let num = (&self.k[6] - &self.k[5]).norm_squared();
        let den = (x_new - &self.x_stage6).norm_squared();
        if den > 0.0 {
            let h_lambda = h * (num / den).sqrt();
            if h_lambda > STIFF_LIMIT {
                self.nonstiff_hits = 0;
                self.stiff_hits += 1;
            } else {
                self.nonstiff_hits += 1;
                if self.nonstiff_hits == NONSTIFF_RESET {
                    self.stiff_hits = 0;
                }
            }
        }
        self.stiff_hits >= STIFF_COUNT
    }
}
