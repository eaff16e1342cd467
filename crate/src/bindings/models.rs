//! The drive models and the block catalogue: parameter metadata for building sliders, and the
//! time simulation of a drive (`SimulationRequest`, the CLI's `servodyn simulate` JSON).

use serde::Serialize;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

use super::from_js;
use super::js_error;
use super::records::to_js;
use super::time::arrays;
use crate::blocks::{catalogue as blocks, BlockInfo};
use crate::control::laws::{law_catalogue, LawInfo};
use crate::models::description::{Simulation, SimulationRequest};
use crate::models::{hydraulic, pneumatic};
use crate::params::{ParamSpec, Quantity};

/// Units of one quantity in both systems and the factor between them.
#[derive(Serialize, Tsify)]
struct UnitInfo {
    quantity: Quantity,
    dancms: &'static str,
    si: &'static str,
    /// `value_si = value_internal · si_factor`.
    si_factor: f64,
}

/// One drive model's metadata.
#[derive(Serialize, Tsify)]
struct ModelInfo {
    params: &'static [ParamSpec],
    /// The input amplitude's metadata (LPM flow Q); `null` where the input has no spec.
    input: Option<ParamSpec>,
}

/// Everything the panel builds its controls from.
#[derive(Serialize, Tsify)]
struct Catalogue {
    blocks: Vec<BlockInfo>,
    laws: Vec<LawInfo>,
    lpm: ModelInfo,
    lhmpd: ModelInfo,
    units: Vec<UnitInfo>,
}

/// Everything the panel builds its controls from: the elementary blocks (kind, name, form,
/// parameter specs), the control laws (law, name, form, parameter specs), the pneumatic (`lpm`) and hydraulic (`lhmpd`) models' parameter specs
/// (internal daN–cm–s units, study defaults, ranges, descriptions, `assumed` flags) and, for
/// every quantity, its unit in both systems with the SI factor.
#[wasm_bindgen(js_name = catalogue, unchecked_return_type = "Catalogue")]
pub fn catalogue() -> Result<JsValue, JsError> {
    to_js(&Catalogue {
        blocks: blocks(),
        laws: law_catalogue(),
        lpm: ModelInfo {
            params: &pneumatic::PARAMS,
            input: Some(pneumatic::FLOW_INPUT),
        },
        lhmpd: ModelInfo {
            params: hydraulic::SPECS,
            input: None,
        },
        units: Quantity::ALL
            .iter()
            .map(|&quantity| UnitInfo {
                quantity,
                dancms: quantity.unit_dancms(),
                si: quantity.unit_si(),
                si_factor: quantity.si_factor(),
            })
            .collect(),
    })
}

/// Simulate a drive from rest (`{model: "lpm" | "lhmpd", params, signal, t_end, dt}`; the LPM
/// with its end stops, the LHMPD nonlinear with the adaptive integrator). Returns `t` (s),
/// `displacement` (cm), `velocity` (cm/s), `acceleration` (cm/s²) and the model's own signals
/// as `Float64Array`s (LPM: `pressure`, `flow`, and the end-stop impacts `stops`; LHMPD:
/// `current`, `pilot_position`, `spool_position`, `pressure`, and the integrator `stats`).
#[wasm_bindgen(js_name = simulate, unchecked_return_type = "Simulation")]
pub fn simulate(
    #[wasm_bindgen(unchecked_param_type = "SimulationRequest")] request: JsValue,
) -> Result<JsValue, JsError> {
    let request: SimulationRequest = from_js(request, "simulation request")?;
    let (object, extra) = match request.run().map_err(js_error)? {
        Simulation::Lpm(r) => (
            arrays(&[
                ("t", &r.t),
                ("displacement", &r.displacement),
                ("velocity", &r.velocity),
                ("acceleration", &r.acceleration),
                ("pressure", &r.pressure),
                ("flow", &r.flow),
            ])?,
            ("stops", to_js(&r.stops)?),
        ),
        Simulation::Lhmpd(r) => (
            arrays(&[
                ("t", &r.t),
                ("displacement", &r.displacement),
                ("velocity", &r.velocity),
                ("acceleration", &r.acceleration),
                ("current", &r.current),
                ("pilot_position", &r.pilot_position),
                ("spool_position", &r.spool_position),
                ("pressure", &r.pressure),
            ])?,
            ("stats", to_js(&r.stats)?),
        ),
    };
    js_sys::Reflect::set(&object, &JsValue::from_str(extra.0), &extra.1)
        .map_err(|_| JsError::new("could not build the result object"))?;
    Ok(object)
}
