//! Design parameters of a loop by key: what the assisted optimisation varies.
//!
//! Keys: `controller.<key>` (a law parameter, e.g. `controller.K_P`), `plant.<key>` (a drive
//! model's parameter, e.g. `plant.A`, `plant.a_m`; for a block tree `plant.b<k>.<param>` as in
//! [`crate::analysis::parametric`]), `sensor.K`, `sensor.T`, `damper.damping`,
//! `damper.stiffness`, `damper.load_mass`.

use crate::analysis::parametric::with_param;
use crate::control::laws::{Controller, LawKind};
use crate::control::plant::PlantDescription;
use crate::control::request::LoopRequest;
use crate::description::{Description, System};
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
            "keys are controller.<k>, plant.<k>, sensor.<K|T> or damper.<field>",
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
                    let d = Description {
                        system: System::Blocks(blocks.clone()),
                        t_end: None,
                        dt: None,
                        n: None,
                        w: None,
                        w_min: None,
                        w_max: None,
                        n_w: None,
                        pade_order: None,
                    };
                    match with_param(&d, name, value)?.system {
                        System::Blocks(blocks) => PlantDescription::Blocks { blocks },
                        _ => return Err(unknown(key, "not a block parameter")),
                    }
                }
            }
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
        _ => return Err(unknown(key, "groups are controller, plant, sensor, damper")),
    }
    Ok(out)
}
