//! `servodyn catalogue`: print the catalogue the browser's panel is built from (model profiles,
//! blocks, control laws, both drive models' parameter metadata, units) as one JSON object.

use servodyn::catalogue::catalogue;

/// Run the subcommand (no arguments).
pub fn run(args: &[String]) -> Result<String, String> {
    if !args.is_empty() {
        return Err("catalogue takes no arguments".into());
    }
    serde_json::to_string(&catalogue()).map_err(|e| format!("cannot write the catalogue: {e}"))
}
