//! `servodyn catalogue`: print the instrument's vocabulary ([`servodyn::catalogue`]): systems,
//! blocks, control laws, placements, dampers, command signals and figure definitions, each
//! parameter with its symbol, name, quantity, default, range and description, as one JSON object.

use servodyn::catalogue::catalogue;

/// Run the subcommand (no arguments).
pub fn run(args: &[String]) -> Result<String, String> {
    if !args.is_empty() {
        return Err("catalogue takes no arguments".into());
    }
    serde_json::to_string(&catalogue()).map_err(|e| format!("cannot write the catalogue: {e}"))
}
