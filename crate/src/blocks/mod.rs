//! The elementary block catalogue and block diagrams built from it.
//!
//! [`BlockKind`] lists the elements with their standard forms and parameter metadata;
//! [`Node`] is a tree of blocks in series, parallel and feedback that evaluates to a
//! [`StateSpace`](crate::lti::StateSpace); [`pade`] approximates dead times where poles are needed.

pub mod catalogue;
pub mod pade;
mod realisation;
pub mod tree;

pub use catalogue::BlockKind;
pub use pade::{pade, pade_error, PadeError, MAX_PADE_ORDER};
pub use tree::{Block, Evaluated, Node};
