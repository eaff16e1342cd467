//! The `LtiSystem` argument: a JS object describing a transfer function or a state-space model,
//! validated by the core's constructors.

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::Deserialize;
use wasm_bindgen::{JsError, JsValue};

use super::js_error;
use crate::error::Error;
use crate::lti::{StateSpace, TransferFunction};

/// `{ tf: { num, den, delay? } }` or `{ ss: { a, b, c, d?, delay? } }`.
#[derive(Deserialize)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
enum LtiSystem {
    Tf {
        num: Vec<f64>,
        den: Vec<f64>,
        #[serde(default)]
        delay: f64,
    },
    Ss {
        a: Vec<Vec<f64>>,
        b: Vec<f64>,
        c: Vec<f64>,
        #[serde(default)]
        d: f64,
        #[serde(default)]
        delay: f64,
    },
}

/// Read a JS `LtiSystem` and realise it in state space (the form every analysis works in).
pub(super) fn state_space(system: JsValue) -> Result<StateSpace, JsError> {
    let description: LtiSystem = serde_wasm_bindgen::from_value(system).map_err(|e| {
        js_error(Error::Parse {
            what: format!("system: {e} (expected {{tf: {{num, den, delay}}}} or {{ss: {{a, b, c, d, delay}}}})"),
        })
    })?;
    let built = match description {
        LtiSystem::Tf { num, den, delay } => {
            TransferFunction::new(&num, &den, delay).and_then(|tf| tf.to_state_space())
        }
        LtiSystem::Ss { a, b, c, d, delay } => matrix("A", &a).and_then(|a| {
            StateSpace::new(
                a,
                DVector::from_vec(b),
                RowDVector::from_vec(c),
                d,
                delay,
            )
        }),
    };
    built.map_err(js_error)
}

/// A row-major list of rows as a matrix; every row must have the same length.
fn matrix(field: &str, rows: &[Vec<f64>]) -> crate::Result<DMatrix<f64>> {
    let ncols = rows.first().map_or(0, Vec::len);
    if let Some((i, row)) = rows.iter().enumerate().find(|(_, r)| r.len() != ncols) {
        return Err(Error::Dimension {
            field: format!("{field}[{i}]"),
            expected: format!("{ncols} columns"),
            got: format!("{} columns", row.len()),
        });
    }
    Ok(DMatrix::from_fn(rows.len(), ncols, |i, j| rows[i][j]))
}
