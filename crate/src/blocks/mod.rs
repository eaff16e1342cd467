//! The elementary block catalogue and block diagrams built from it.
//!
//! [`BlockKind`] lists the elements with their standard forms and parameter metadata;
//! [`Node`] is a tree of blocks in series, parallel and feedback that evaluates to a
//! [`StateSpace`](crate::lti::StateSpace); [`pade_error`] reports how far the Padé
//! approximation of a dead time (used where poles are needed) is from the exact delay over a
//! band.

pub mod catalogue;
pub mod pade;
pub mod tree;

pub use crate::lti::delay::{pade, MAX_PADE_ORDER};
pub use catalogue::{catalogue, BlockInfo, BlockKind};
pub use pade::{pade_error, PadeError};
pub use tree::{Block, Evaluated, Node};
