//! DC gain of a state-space model.

use nalgebra::DVector;

use crate::error::Result;
use crate::lti::linalg::balance;
use crate::lti::{DcGain, StateSpace};

impl StateSpace {
    /// Zero-frequency gain `G(0) = D − C·A⁻¹·B`; [`DcGain::Infinite`] when `G` has more poles
    /// than zeros at the origin (see [`crate::lti::zpk::ORIGIN_TOL`]). Without a pole at the
    /// origin the value comes from an LU solve with the balanced `A` (more accurate than the
    /// pole/zero product); with cancelling origin poles and zeros, from the pole/zero product.
    pub fn dc_gain(&self) -> Result<DcGain> {
        if self.order() == 0 {
            return Ok(DcGain::Finite(self.d));
        }
        let zpk = self.zpk()?;
        if zpk.gain == 0.0 {
            return Ok(DcGain::Finite(0.0)); // G ≡ 0
        }
        let lf = zpk.low_frequency();
        let origin_poles = zpk
            .poles
            .iter()
            .any(|p| p.norm() <= crate::lti::zpk::ORIGIN_TOL * zpk.scale());
        if origin_poles || lf.integrators != 0 {
            return Ok(zpk.dc_gain());
        }
        let (a, scale) = balance(&self.a);
        let b = DVector::from_iterator(self.order(), self.b.iter().zip(&scale).map(|(x, s)| x / s));
        match a.lu().solve(&b) {
            Some(x) => {
                let cx: f64 = self
                    .c
                    .iter()
                    .zip(&scale)
                    .zip(x.iter())
                    .map(|((c, s), x)| c * s * x)
                    .sum();
                let g = self.d - cx;
                Ok(if g.is_finite() {
                    DcGain::Finite(g)
                } else {
                    zpk.dc_gain()
                })
            }
            None => Ok(zpk.dc_gain()),
        }
    }
}
