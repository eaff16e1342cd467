//! `servodyn loop | optimize | tune | compare | loss-flow [FILE]` and `servodyn laws`: closed
//! loops, assisted optimisation, tuning, law comparisons and the loss-flow correction on JSON
//! requests (formats in the docs of `servodyn::control::{request, optimise, tuning, claims,
//! loss_flow}`).

use servodyn::control::claims::ComparisonRequest;
use servodyn::control::laws::law_catalogue;
use servodyn::control::loss_flow::LossFlowRequest;
use servodyn::control::optimise::OptimiseRequest;
use servodyn::control::request::LoopRequest;
use servodyn::control::tuning::TuningRequest;
use servodyn::optimize::Control;

/// `servodyn loop`: a loop around a drive or block tree — responses, L, S, T, margins.
pub fn run_loop(args: &[String]) -> Result<String, String> {
    super::json_command::run("loop", args, LoopRequest::run)
}

/// `servodyn optimize`: bounded, constrained tuning of any design parameters; progress counts
/// objective evaluations against the most the request may take.
pub fn optimize(args: &[String]) -> Result<String, String> {
    super::json_command::run_counted("optimize", args, |request: &OptimiseRequest, count| {
        let total = request.max_evaluations();
        count(0, total);
        request.run_with_progress(|p| {
            count(p.evaluations.min(total), total);
            Control::Continue
        })
    })
}

/// `servodyn tune`: PID/PD2 gains for a target crossover and phase margin (a starting point).
pub fn tune(args: &[String]) -> Result<String, String> {
    super::json_command::run("tune", args, TuningRequest::run)
}

/// `servodyn compare`: several laws on one drive, with ratios against a baseline.
pub fn compare(args: &[String]) -> Result<String, String> {
    super::json_command::run("compare", args, ComparisonRequest::run)
}

/// `servodyn loss-flow`: the loss-gradient value that moves the drive's poles into a field.
pub fn loss_flow(args: &[String]) -> Result<String, String> {
    super::json_command::run("loss-flow", args, LossFlowRequest::run)
}

/// `servodyn laws`: the control laws with their parameter metadata.
pub fn laws(args: &[String]) -> Result<String, String> {
    if !args.is_empty() {
        return Err("laws takes no arguments".into());
    }
    serde_json::to_string(&law_catalogue()).map_err(|e| format!("cannot write the laws: {e}"))
}
