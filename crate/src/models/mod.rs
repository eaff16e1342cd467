//! Servo-drive models built from the study's physics, and the input signals that drive them.

pub mod description;
pub mod hydraulic;
pub mod input;
pub mod pneumatic;
