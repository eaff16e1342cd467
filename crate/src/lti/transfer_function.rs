//! Rational transfer functions `G(s) = num(s)/den(s) · e^{-s·delay}`.

use crate::error::{in_range, short, Error, Result};
use crate::lti::{Polynomial, MAX_ORDER};

/// A proper SISO transfer function with optional dead time `delay` (s).
/// Invariant: den ≠ 0, deg num ≤ deg den ≤ [`MAX_ORDER`], delay finite and ≥ 0.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    num: Polynomial,
    den: Polynomial,
    delay: f64,
}

impl TransferFunction {
    /// Build from coefficients (highest power first) and a dead time in seconds.
    pub fn new(num: &[f64], den: &[f64], delay: f64) -> Result<Self> {
        if den.first() == Some(&0.0) && den.iter().any(|x| *x != 0.0) {
            return Err(Error::Invalid {
                what: "den[0], the leading denominator coefficient, must not be zero".into(),
            });
        }
        let num = Polynomial::new("num", num)?;
        let den = Polynomial::new("den", den)?;
        if den.is_zero() {
            return Err(Error::ZeroDenominator {
                field: "den".into(),
            });
        }
        if den.degree() > MAX_ORDER {
            return Err(Error::OrderTooHigh {
                field: "den".into(),
                order: den.degree(),
                max: MAX_ORDER,
            });
        }
        if !num.is_zero() && num.degree() > den.degree() {
            return Err(Error::Improper {
                field: "num".into(),
                num_degree: num.degree(),
                den_degree: den.degree(),
            });
        }
        in_range("delay", delay, 0.0, f64::INFINITY)?;
        check_ratios(&num, &den)?;
        Ok(Self { num, den, delay })
    }

    /// Numerator polynomial.
    pub fn num(&self) -> &Polynomial {
        &self.num
    }

    /// Denominator polynomial.
    pub fn den(&self) -> &Polynomial {
        &self.den
    }

    /// Dead time in seconds.
    pub fn delay(&self) -> f64 {
        self.delay
    }
}

/// The realisation divides every coefficient by `den[0]`: refuse coefficient lists whose ratios
/// to it overflow (e.g. `den = [1e-310, 1, 1]`, a pole beyond 1e308), naming the coefficient.
fn check_ratios(num: &Polynomial, den: &Polynomial) -> Result<()> {
    let lead = den.coeffs()[0];
    let overflow =
        |name: &str, coeffs: &[f64]| match coeffs.iter().position(|c| !(c / lead).is_finite()) {
            Some(i) => Err(Error::Invalid {
                what: format!(
                "{name}[{i}]/den[0] = {}/{} overflows: the coefficients' ratios to the leading \
                 denominator coefficient must stay within ±{}",
                short(coeffs[i]),
                short(lead),
                short(f64::MAX)
            ),
            }),
            None => Ok(()),
        };
    overflow("den", den.coeffs())?;
    overflow("num", num.coeffs())
}
