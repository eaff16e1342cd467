//! `servodyn simulate [FILE]`: read a JSON simulation request
//! (`servodyn::models::description::SimulationRequest`), print the trajectories — time,
//! displacement, velocity, acceleration and the model's own signals — as one JSON object.

use servodyn::models::description::SimulationRequest;

/// Run the subcommand with its arguments (at most one: the file, `-` or none for stdin).
pub fn run(args: &[String]) -> Result<String, String> {
    super::json_command::run("simulate", args, SimulationRequest::run)
}
