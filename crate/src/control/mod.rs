//! Corrections, control laws and closed loops (issue 5): the study's second way to optimise a
//! drive — add an electrical or mechanical correction, a control law or another loop — and the
//! assisted optimisation of any of their parameters.
//!
//! - [`laws`]: P, PI, PD, PID (parallel/standard), PD2, lead, lag, lead–lag with metadata, as
//!   two-degree-of-freedom laws (set-point weights; derivative terms in the feedback path).
//! - [`plant`]: a drive model (or block tree) with its command and load-force inputs.
//! - [`damper`]: the mechanical correction (viscous, Kelvin–Voigt, Maxwell; frame or series).
//! - [`loss_flow`]: the loss-flow-gradient correction into the precision field.
//! - [`loops`]: open loop, unity feedback, PT1 transducer; L, S, T and the disturbance channel.
//! - [`compensators`]: electrical corrections (gain, lead/lag, any law or block tree) as a
//!   prefilter, in the forward path or on the measurement.
//! - [`request`]: the JSON loop description of `servodyn loop` and its results.
//! - [`tuning`]: a one-click PID/PD2 start from a target bandwidth and phase margin.
//! - [`design`]: design parameters by key (`controller.K_P`, `plant.A`, `sensor.T`, …).
//! - [`metrics`]: step figures, decay ratio, ISE/ITAE, bandwidth, margins of a loop.
//! - [`optimise`]: bounded, constrained, derivative-free tuning of any parameter set.
//! - [`optimise_starts`]: the objectives, example limits, gain ranges and tuning targets a
//!   form starts from (sent with the catalogue).
//! - [`claims`]: the study's PD2 claim, checked.

pub mod claims;
pub mod compensators;
pub mod damper;
pub mod design;
pub mod laws;
pub mod loops;
pub mod loss_flow;
pub mod metrics;
pub mod nonlinear;
pub mod optimise;
pub mod optimise_starts;
pub mod plant;
pub mod request;
pub mod tuning;
