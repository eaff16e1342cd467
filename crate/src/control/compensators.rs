//! Electrical corrections anywhere in the loop: block trees ([`Node`], the same JSON as a
//! `{"blocks": …}` plant) placed as a prefilter F on the reference, a forward correction K_f
//! between the control law and the plant, or a correction H_c on the measurement in series with
//! the sensor. Where they act and which transfer functions they change is in
//! [`crate::control::loops`].
//!
//! Inside a loop every dead time of a compensator becomes a Padé approximation of the request's
//! `pade_order` (default [`DEFAULT_PADE_ORDER`](crate::description::DEFAULT_PADE_ORDER)).

use crate::blocks::Node;
use crate::error::{Error, Result};
use crate::lti::StateSpace;

/// The realised compensators; `None` is a unit gain (no correction).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Compensators {
    /// F: reference r → set point of the summing point.
    pub prefilter: Option<StateSpace>,
    /// K_f: law output → drive command u.
    pub forward: Option<StateSpace>,
    /// H_c: sensor output → measurement fed back to the law.
    pub feedback: Option<StateSpace>,
}

/// Realise the compensator `node` found in field `field` (`"prefilter"`, `"forward"` or
/// `"feedback"`) without dead time. A bad block parameter is reported as `<field>.b<k>.<param>`
/// (e.g. `forward.b0.T`), `k` being the block's depth-first index as in the design keys.
pub fn realise_compensator(field: &str, node: &Node, pade_order: usize) -> Result<StateSpace> {
    for (k, block) in node.blocks().into_iter().enumerate() {
        block
            .param_set()
            .map_err(|e| rename(e, &format!("{field}.b{k}")))?;
    }
    node.to_rational_state_space(pade_order)
        .map_err(|e| rename(e, field))
}

/// `e` with its field under `prefix`: a block's `"<kind>.<param>"` becomes `"<prefix>.<param>"`,
/// any other field `"<prefix>: <field>"`.
fn rename(e: Error, prefix: &str) -> Error {
    let field_of = |field: &str| match field.split_once('.') {
        Some((_, param)) => format!("{prefix}.{param}"),
        None => format!("{prefix}: {field}"),
    };
    match e {
        Error::OutOfRange {
            field,
            value,
            min,
            max,
        } => Error::OutOfRange {
            field: field_of(&field),
            value,
            min,
            max,
        },
        Error::NotFinite { field, value } => Error::NotFinite {
            field: field_of(&field),
            value,
        },
        Error::Empty { field } => Error::Empty {
            field: format!("{prefix}: {field}"),
        },
        Error::Invalid { what } => Error::Invalid {
            what: format!("{prefix}: {what}"),
        },
        other => other,
    }
}
