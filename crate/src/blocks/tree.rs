//! A model as a tree of blocks in series, parallel and feedback, evaluated to state space.
//!
//! JSON shape (serde's external tagging), e.g. a PI controller around a PT1 plant:
//! `{"feedback": {"forward": {"series": [{"block": {"kind": "pi", "params": {"K_P": 2}}},
//! {"block": {"kind": "pt1"}}]}, "feedback": {"block": {"kind": "p"}}}}`
//! (`sign` defaults to `"negative"`; missing parameters take their defaults).

use std::collections::BTreeMap;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::blocks::pade::{pade_error, PadeError};
use crate::blocks::BlockKind;
use crate::error::{in_range, Error, Result};
use crate::lti::delay::{pade, MAX_PADE_ORDER};
use crate::lti::{feedback, parallel, series, FeedbackSign, StateSpace, TransferFunction};
use crate::params::ParamSet;

/// One elementary block with its parameter values (internal units, by key).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Block {
    /// Which element.
    pub kind: BlockKind,
    /// Values by key (see [`BlockKind::params`]); missing keys take the defaults.
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
}

impl Block {
    /// Validated parameters; errors name the block, parameter, value and range.
    pub fn param_set(&self) -> Result<ParamSet> {
        ParamSet::from_values(self.kind.name(), self.kind.params(), &self.params)
    }

    /// The block's transfer function (dead time kept exact as `delay`).
    pub fn transfer_function(&self) -> Result<TransferFunction> {
        self.kind.transfer_function(&self.param_set()?)
    }
}

fn negative() -> FeedbackSign {
    FeedbackSign::Negative
}

/// A node of a block diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Node {
    /// A single block.
    Block(Block),
    /// `G = G_n ⋯ G_2·G_1`: each node drives the next.
    Series(Vec<Node>),
    /// `G = G_1 + G_2 + …`, all fed by the same input.
    Parallel(Vec<Node>),
    /// `G = G_f/(1 − σ·G_f·G_b)`, σ = −1 for negative feedback.
    Feedback {
        forward: Box<Node>,
        feedback: Box<Node>,
        #[serde(default = "negative")]
        sign: FeedbackSign,
    },
}

/// A tree evaluated to state space, with the Padé approximations it needed.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluated {
    /// The realisation; a dead time that could stay exact is in `system.delay`.
    pub system: StateSpace,
    /// Padé order used for the approximated dead times.
    pub pade_order: usize,
    /// Dead times (s) that had to be replaced by a Padé approximation (empty if none).
    pub approximated_delays: Vec<f64>,
}

impl Evaluated {
    /// Error of each Padé approximation used, over `[w_min, w_max]` rad/s (the plotted band).
    pub fn pade_errors(&self, w_min: f64, w_max: f64) -> Result<Vec<PadeError>> {
        self.approximated_delays
            .iter()
            .map(|d| pade_error(*d, self.pade_order, w_min, w_max))
            .collect()
    }
}

impl Node {
    /// Realise the tree. Dead times stay exact in series and as the common part of parallel
    /// branches; any other dead time (the excess of a parallel branch, anything inside a
    /// feedback loop) becomes a Padé approximation of order `pade_order` (1..=10, only checked
    /// when one is needed).
    pub fn evaluate(&self, pade_order: usize) -> Result<Evaluated> {
        let mut approximated = Vec::new();
        let system = self.realise(pade_order, &mut approximated)?;
        Ok(Evaluated {
            system,
            pade_order,
            approximated_delays: approximated,
        })
    }

    /// Shorthand for [`Node::evaluate`]`(pade_order)?.system`.
    pub fn to_state_space(&self, pade_order: usize) -> Result<StateSpace> {
        Ok(self.evaluate(pade_order)?.system)
    }

    /// [`Node::to_state_space`] with every dead time, the exact ones too, replaced by its Padé
    /// approximation of order `pade_order`: a realisation without delay, for a tree placed
    /// inside a loop.
    pub fn to_rational_state_space(&self, pade_order: usize) -> Result<StateSpace> {
        let mut approximated = Vec::new();
        let g = self.realise(pade_order, &mut approximated)?;
        approximate_delay(g, 0.0, pade_order, &mut approximated)
    }

    /// The blocks in depth-first order (series and parallel children in turn, a feedback's
    /// forward path before its return path): block `k` of this list is the `b<k>` of the
    /// parameter keys.
    pub fn blocks(&self) -> Vec<&Block> {
        match self {
            Node::Block(b) => vec![b],
            Node::Series(children) | Node::Parallel(children) => {
                children.iter().flat_map(Node::blocks).collect()
            }
            Node::Feedback {
                forward, feedback, ..
            } => forward
                .blocks()
                .into_iter()
                .chain(feedback.blocks())
                .collect(),
        }
    }

    fn realise(&self, order: usize, approximated: &mut Vec<f64>) -> Result<StateSpace> {
        match self {
            Node::Block(block) => block.transfer_function()?.to_state_space(),
            Node::Series(nodes) => {
                let systems = realise_all(nodes, "series", order, approximated)?;
                systems[1..]
                    .iter()
                    .try_fold(systems[0].clone(), |acc, g| series(&acc, g))
            }
            Node::Parallel(nodes) => {
                let systems = realise_all(nodes, "parallel", order, approximated)?;
                let common = systems
                    .iter()
                    .map(|g| g.delay)
                    .fold(f64::INFINITY, f64::min);
                let mut shifted = Vec::with_capacity(systems.len());
                for g in systems {
                    shifted.push(approximate_delay(g, common, order, approximated)?);
                }
                let mut sum = shifted[1..]
                    .iter()
                    .try_fold(shifted[0].clone(), |acc, g| parallel(&acc, g))?;
                sum.delay = common;
                Ok(sum)
            }
            Node::Feedback {
                forward,
                feedback: back,
                sign,
            } => {
                let g = forward.realise(order, approximated)?;
                let h = back.realise(order, approximated)?;
                let g = approximate_delay(g, 0.0, order, approximated)?;
                let h = approximate_delay(h, 0.0, order, approximated)?;
                feedback(&g, &h, *sign)
            }
        }
    }

    /// Exact frequency response `G(jω)` at `w` rad/s, computed from the blocks' transfer
    /// functions by complex algebra with every dead time as `e^{−jωT}` (no Padé anywhere).
    pub fn frequency_response(&self, w: f64) -> Result<Complex64> {
        let s = Complex64::new(0.0, crate::error::finite("w", w)?);
        let value = match self {
            Node::Block(block) => {
                let tf = block.transfer_function()?;
                tf.num().eval(s) / tf.den().eval(s) * (-s * tf.delay()).exp()
            }
            Node::Series(nodes) => nodes.iter().try_fold(Complex64::new(1.0, 0.0), |acc, n| {
                Ok::<_, Error>(acc * n.frequency_response(w)?)
            })?,
            Node::Parallel(nodes) => {
                nodes.iter().try_fold(Complex64::new(0.0, 0.0), |acc, n| {
                    Ok::<_, Error>(acc + n.frequency_response(w)?)
                })?
            }
            Node::Feedback {
                forward,
                feedback: back,
                sign,
            } => {
                let g = forward.frequency_response(w)?;
                let h = back.frequency_response(w)?;
                let sigma = if *sign == FeedbackSign::Negative {
                    -1.0
                } else {
                    1.0
                };
                g / (1.0 - sigma * g * h)
            }
        };
        if value.re.is_finite() && value.im.is_finite() {
            Ok(value)
        } else {
            Err(Error::Invalid {
                what: format!(
                    "the frequency response is infinite at ω = {w} rad/s (a pole on the jω axis)"
                ),
            })
        }
    }
}

fn realise_all(
    nodes: &[Node],
    what: &str,
    order: usize,
    approximated: &mut Vec<f64>,
) -> Result<Vec<StateSpace>> {
    if nodes.is_empty() {
        return Err(Error::Empty { field: what.into() });
    }
    nodes
        .iter()
        .map(|n| n.realise(order, approximated))
        .collect()
}

/// Keep `keep` seconds of `g`'s output dead time exact and replace the rest by a Padé
/// approximation in series.
fn approximate_delay(
    mut g: StateSpace,
    keep: f64,
    order: usize,
    approximated: &mut Vec<f64>,
) -> Result<StateSpace> {
    let amount = g.delay - keep;
    if amount <= 0.0 {
        return Ok(g);
    }
    in_range("pade_order", order as f64, 1.0, MAX_PADE_ORDER as f64)?;
    g.delay = keep;
    approximated.push(amount);
    series(&g, &pade(amount, order)?.to_state_space()?)
}
