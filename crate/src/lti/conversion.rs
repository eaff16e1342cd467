//! Conversions between transfer functions and state space, and exact derivative outputs.

use nalgebra::{DMatrix, DVector, RowDVector};

use crate::error::{Error, Result};
use crate::lti::linalg::balance;
use crate::lti::{StateSpace, TransferFunction};

impl TransferFunction {
    /// Realise in state space: the controllable canonical form of scipy's `tf2ss`
    /// (`A` companion with first row `−a₁…−aₙ`, `B = e₁`, `C = b − a·D`, `D = b₀/a₀`), then a
    /// diagonal (power-of-two) balancing similarity so that stiff models keep their accuracy.
    /// The dead time is carried over unchanged.
    pub fn to_state_space(&self) -> Result<StateSpace> {
        let den = self.den().coeffs();
        let n = den.len() - 1;
        let a0 = den[0];
        let a: Vec<f64> = den.iter().map(|x| x / a0).collect();
        let mut b = vec![0.0; n + 1];
        let num = self.num().coeffs();
        if !self.num().is_zero() {
            b[n + 1 - num.len()..].copy_from_slice(num);
        }
        for x in &mut b {
            *x /= a0;
        }
        let d = b[0];
        let mut am = DMatrix::zeros(n, n);
        for j in 0..n {
            am[(0, j)] = -a[j + 1];
        }
        for i in 1..n {
            am[(i, i - 1)] = 1.0;
        }
        let c = RowDVector::from_iterator(n, (1..=n).map(|i| b[i] - a[i] * d));
        let (ab, scale) = balance(&am);
        let bb =
            DVector::from_iterator(n, (0..n).map(|i| if i == 0 { 1.0 / scale[0] } else { 0.0 }));
        let cb = RowDVector::from_iterator(n, c.iter().zip(&scale).map(|(x, s)| x * s));
        StateSpace::new(ab, bb, cb, d, self.delay())
    }
}

impl StateSpace {
    /// The transfer function, built from poles (eigenvalues of `A`), transmission zeros and the
    /// high-frequency gain — never from a characteristic-polynomial expansion of `A`.
    pub fn to_transfer_function(&self) -> Result<TransferFunction> {
        self.zpk()?.to_transfer_function()
    }

    /// Minimal realisation in the sense of pole/zero cancellation: the zero-pole-gain form with
    /// common pairs cancelled ([`crate::lti::Zpk::cancel_common`], relative tolerance `tol`),
    /// realised again in controllable canonical form. The dead time is kept.
    pub fn minreal(&self, tol: f64) -> Result<StateSpace> {
        self.zpk()?
            .cancel_common(tol)?
            .to_transfer_function()?
            .to_state_space()
    }

    /// `s·G(s)` realised exactly: the same states with `C' = C·A`, `D' = C·B` (the output
    /// derivative ẏ = C·ẋ). Requires `D = 0`, otherwise `s·G` is improper; apply it twice for
    /// `s²·G` (acceleration from displacement).
    pub fn derivative(&self) -> Result<StateSpace> {
        if self.d != 0.0 {
            return Err(Error::Invalid {
                what: format!(
                    "the derivative s·G of a system with feed-through D = {} is improper",
                    self.d
                ),
            });
        }
        let c = &self.c * &self.a;
        let d = (&self.c * &self.b)[(0, 0)];
        StateSpace::new(self.a.clone(), self.b.clone(), c, d, self.delay)
    }
}
