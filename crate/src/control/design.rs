//! Design parameters of a loop by key: what the assisted optimisation varies.
//!
//! Keys: `controller.<key>` (a law parameter, e.g. `controller.K_P`), `plant.<key>` (a drive
//! model's parameter, e.g. `plant.A`, `plant.a_m`; for a block tree `plant.b<k>.<param>` as in
//! [`crate::analysis::parametric`]), `sensor.K`, `sensor.T`, `damper.damping`,
//! `damper.stiffness`, `damper.load_mass`, and a compensator's block parameter
//! `prefilter.b<k>.<param>`, `forward.b<k>.<param>`, `feedback.b<k>.<param>` (e.g.
//! `forward.b0.T`, the same block keys).

use crate::analysis::parametric::set_block_param;
use crate::control::laws::{Controller, LawKind};
use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::error::{Error, Result};

fn unknown(key: &str, what: &str) -> Error {
    Error::Invalid {
        what: format!("unknown design parameter '{key}': {what}"),
    }
}

/// A copy of `design` with parameter `key` set to `value` (range-checked when the loop is built).
pub fn with_design_param(design: &LoopRequest, key: &str, value: f64) -> Result<LoopRequest> {
    let mut out = design.clone();
    let (group, name) = key.split_once('.').ok_or_else(|| {
        unknown(
            key,
            "keys are controller.<k>, plant.<k>, sensor.<K|T>, damper.<field> or \
             prefilter|forward|feedback.b<k>.<param>",
        )
    })?;
    match group {
        "controller" => {
            let c = out
                .controller
                .get_or_insert_with(|| Controller::new(LawKind::P, &[("K_P", 1.0)]));
            if !c.law.params().iter().any(|s| s.key == name) {
                let keys: Vec<&str> = c.law.params().iter().map(|s| s.key).collect();
                return Err(unknown(key, &format!("the law has {}", keys.join(", "))));
            }
            c.params.insert(name.to_string(), value);
        }
        "plant" => {
            out.plant = match &out.plant {
                PlantDescription::Model(m) => {
                    let mut m = m.clone();
                    m.params_mut().insert(name.to_string(), value);
                    PlantDescription::Model(m)
                }
                PlantDescription::Blocks { blocks } => {
                    let mut blocks = blocks.clone();
                    set_block_param(&mut blocks, name, value)?;
                    PlantDescription::Blocks { blocks }
                }
            }
        }
        "prefilter" | "forward" | "feedback" => {
            let node = match group {
                "prefilter" => &mut out.prefilter,
                "forward" => &mut out.forward,
                _ => &mut out.feedback,
            };
            let node = node
                .as_mut()
                .ok_or_else(|| unknown(key, &format!("the loop has no {group} compensator")))?;
            set_block_param(node, name, value)?;
        }
        "sensor" => {
            let s = out
                .sensor
                .as_mut()
                .ok_or_else(|| unknown(key, "the loop has no sensor"))?;
            match name {
                "K" => s.gain = value,
                "T" => s.time_constant = value,
                _ => return Err(unknown(key, "a sensor has K and T")),
            }
        }
        "damper" => {
            let d = out
                .damper
                .as_mut()
                .ok_or_else(|| unknown(key, "the loop has no damper"))?;
            match name {
                "damping" => d.damping = value,
                "stiffness" => d.stiffness = value,
                "load_mass" => d.load_mass = value,
                _ => return Err(unknown(key, "a damper has damping, stiffness, load_mass")),
            }
        }
        _ => {
            return Err(unknown(
                key,
                "groups are controller, plant, sensor, damper, prefilter, forward, feedback",
            ))
        }
    }
    Ok(out)
}
