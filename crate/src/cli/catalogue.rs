//! `servodyn catalogue`: print the block catalogue and the drive models' parameter metadata
//! (symbol, name, quantity, default, range, description, kind) as one JSON object.

use servodyn::blocks::catalogue;
use servodyn::models::{hydraulic, pneumatic};

/// Run the subcommand (no arguments).
pub fn run(args: &[String]) -> Result<String, String> {
    if !args.is_empty() {
        return Err("catalogue takes no arguments".into());
    }
    let all = serde_json::json!({
        "blocks": catalogue(),
        "models": {
            "lpm": {"params": pneumatic::PARAMS, "input": pneumatic::FLOW_INPUT},
            "lhmpd": {"params": hydraulic::SPECS},
        },
    });
    serde_json::to_string(&all).map_err(|e| format!("cannot write the catalogue: {e}"))
}
