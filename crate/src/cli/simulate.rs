//! `servodyn simulate [FILE]`: read a JSON simulation request
//! (`servodyn::models::description::SimulationRequest`), print the trajectories — time,
//! displacement, velocity, acceleration and the model's own signals — as one JSON object.

use servodyn::models::description::SimulationRequest;

/// Run the subcommand with its arguments (at most one: the file, `-` or none for stdin).
pub fn run(args: &[String]) -> Result<String, String> {
    if args.len() > 1 {
        return Err(format!(
            "simulate takes at most one FILE, got {}",
            args.len()
        ));
    }
    let text = super::read_input(args.first().map(String::as_str))?;
    let request: SimulationRequest =
        serde_json::from_str(&text).map_err(|e| format!("invalid simulation request: {e}"))?;
    let result = request.run().map_err(|e| e.to_string())?;
    serde_json::to_string(&result).map_err(|e| format!("cannot write the result: {e}"))
}
