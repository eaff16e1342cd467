//! The one error type of the core: every failure names the field and the allowed range.

use thiserror::Error;

/// Everything that can go wrong in servodyn's core. Variants carry the offending field so that
/// the UI and the CLI can tell the user exactly what to change.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A numeric input is NaN or infinite.
    #[error("{field} must be a finite number, got {}", short(*.value))]
    NotFinite { field: String, value: f64 },
    /// A numeric input lies outside its allowed range.
    #[error(
        "{field} = {} is outside the allowed range [{}, {}]",
        short(*.value),
        short(*.min),
        short(*.max)
    )]
    OutOfRange {
        field: String,
        value: f64,
        min: f64,
        max: f64,
    },
    /// A list or matrix that must not be empty is empty.
    #[error("{field} must not be empty")]
    Empty { field: String },
    /// The leading coefficient of a denominator is zero (after trimming), or all of it is zero.
    #[error("{field}: the denominator is zero")]
    ZeroDenominator { field: String },
    /// The numerator degree exceeds the denominator degree.
    #[error("{field}: improper transfer function (numerator degree {num_degree} > denominator degree {den_degree})")]
    Improper {
        field: String,
        num_degree: usize,
        den_degree: usize,
    },
    /// A system order past the supported maximum.
    #[error("{field}: order {order} exceeds the maximum of {max}")]
    OrderTooHigh {
        field: String,
        order: usize,
        max: usize,
    },
    /// Matrix shapes that do not fit together.
    #[error("{field}: dimension mismatch, expected {expected}, got {got}")]
    Dimension {
        field: String,
        expected: String,
        got: String,
    },
    /// A request that is well-formed but cannot be answered (e.g. an algebraic loop).
    #[error("{what}")]
    Invalid { what: String },
    /// An ODE integration that cannot continue; says when and why.
    #[error("simulation stopped at t = {} s: {reason}", short(*.time))]
    Simulation { time: f64, reason: String },
    /// An iterative numerical routine that did not converge.
    #[error("{what} did not converge")]
    NoConvergence { what: String },
    /// Malformed input text (JSON, CSV ...), with the position where known.
    #[error("{what}")]
    Parse { what: String },
}

/// Result alias used across the core.
pub type Result<T> = std::result::Result<T, Error>;

/// A number as messages print it: the shortest text that reads back as the same `f64`, in
/// exponent form outside `[1e-4, 1e7)` (so `1e308` and `5e-324` stay short, not 300 digits).
/// Every message of the core formats its numbers through this one function.
pub fn short(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e7).contains(&magnitude) {
        format!("{}", value + 0.0)
    } else {
        format!("{value:e}")
    }
}

/// Check that `value` is finite; the error names `field`.
pub fn finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NotFinite {
            field: field.to_string(),
            value,
        })
    }
}

/// Check that every element of `values` is finite; the error names `field[index]`.
pub fn all_finite(field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(Error::NotFinite {
            field: format!("{field}[{i}]"),
            value: values[i],
        }),
        None => Ok(()),
    }
}

/// [`in_range`] with the field's name made only for a refusal: a check run in every frame
/// (a model's parameters, a command's levels) formats no string when the value is good.
pub fn in_range_with(
    field: impl FnOnce() -> String,
    value: f64,
    min: f64,
    max: f64,
) -> Result<f64> {
    if value.is_finite() && value >= min && value <= max {
        return Ok(value);
    }
    in_range(&field(), value, min, max)
}

/// Check that `value` is finite and inside `[min, max]`; the error names `field` and the range.
pub fn in_range(field: &str, value: f64, min: f64, max: f64) -> Result<f64> {
    finite(field, value)?;
    if value < min || value > max {
        return Err(Error::OutOfRange {
            field: field.to_string(),
            value,
            min,
            max,
        });
    }
    Ok(value)
}

/// A message as every door prints it: on one line, whatever the user typed into it. Control
/// characters (a key with a newline in it, echoed back) are written as escapes (`\n`, `\t`, …).
///
/// ```
/// assert_eq!(servodyn::error::one_line("unknown parameter \"m\n\""), "unknown parameter \"m\\n\"");
/// ```
pub fn one_line(message: &str) -> String {
    message
        .chars()
        .flat_map(|c| -> Box<dyn Iterator<Item = char>> {
            if c.is_control() {
                Box::new(c.escape_default())
            } else {
                Box::new(std::iter::once(c))
            }
        })
        .collect()
}
