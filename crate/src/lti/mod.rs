//! Linear time-invariant SISO systems: representations, interconnections and their analyses.
//!
//! Conventions used throughout the core:
//! - time in seconds, angular frequency in rad/s, phase in degrees, magnitude as a ratio unless
//!   a name says `_db`;
//! - polynomial coefficients are stored highest power first (as python-control and numpy do);
//! - a dead time `delay` (s) belongs to the system and is applied exactly (shifts in time,
//!   `e^{-jωT}` in frequency); it is never hidden inside the rational part.

pub mod interconnect;
pub mod polynomial;
pub mod state_space;
pub mod transfer_function;

pub use interconnect::{feedback, parallel, series, FeedbackSign};
pub use polynomial::Polynomial;
pub use state_space::StateSpace;
pub use transfer_function::TransferFunction;

/// Largest number of states (or denominator degree) the core accepts.
pub const MAX_ORDER: usize = 64;
