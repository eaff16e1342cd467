//! Realisation of a block's transfer function in state space.

use nalgebra::{DMatrix, DVector, RowDVector};

use crate::error::Result;
use crate::lti::{StateSpace, TransferFunction};

/// Controllable canonical form (the form of scipy's `tf2ss`): with the denominator made monic,
/// `den = s^n + a_1 s^{n−1} + … + a_n` and the numerator padded to `b_0 s^n + … + b_n`,
/// `A` has first row `[−a_1 … −a_n]` and ones on the subdiagonal, `B = e_1`,
/// `C_i = b_i − b_0·a_i`, `D = b_0`. The dead time is carried over exactly.
pub(crate) fn realise(tf: &TransferFunction) -> Result<StateSpace> {
    let den = tf.den().coeffs();
    let lead = den[0];
    let n = den.len() - 1;
    let a_coef: Vec<f64> = den.iter().map(|c| c / lead).collect();
    let mut b_coef = vec![0.0; n + 1 - tf.num().coeffs().len()];
    b_coef.extend(tf.num().coeffs().iter().map(|c| c / lead));
    let mut a = DMatrix::zeros(n, n);
    for j in 0..n {
        a[(0, j)] = -a_coef[j + 1];
    }
    for i in 1..n {
        a[(i, i - 1)] = 1.0;
    }
    let mut b = DVector::zeros(n);
    if n > 0 {
        b[0] = 1.0;
    }
    let c = RowDVector::from_iterator(n, (1..=n).map(|i| b_coef[i] - b_coef[0] * a_coef[i]));
    StateSpace::new(a, b, c, b_coef[0], tf.delay())
}
