//! `servodyn loop | optimize [FILE]`: closed loops and assisted optimisation on JSON requests
//! (see `servodyn::control::request` and `servodyn::control::optimise` for the formats).

use servodyn::control::optimise::OptimiseRequest;
use servodyn::control::request::LoopRequest;
use servodyn::control::tuning::TuningRequest;

/// `servodyn loop`: a loop around a drive or block tree — responses, L, S, T, margins.
pub fn run_loop(args: &[String]) -> Result<String, String> {
    super::json_command::run("loop", args, LoopRequest::run)
}

/// `servodyn optimize`: bounded, constrained tuning of any design parameters.
pub fn optimize(args: &[String]) -> Result<String, String> {
    super::json_command::run("optimize", args, OptimiseRequest::run)
}

/// `servodyn tune`: PID/PD2 gains for a target crossover and phase margin (a starting point).
pub fn tune(args: &[String]) -> Result<String, String> {
    super::json_command::run("tune", args, TuningRequest::run)
}
