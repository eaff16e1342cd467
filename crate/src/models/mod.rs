//! Servo-drive models built from the study's physics.

pub mod pneumatic;
