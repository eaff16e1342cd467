//! The drive models and the block catalogue: parameter metadata for building sliders, and the
//! time simulation of a drive (`SimulationRequest`, the CLI's `servodyn simulate` JSON).

use wasm_bindgen::prelude::*;

use super::from_js;
use super::js_error;
use super::records::to_js;
use super::time::arrays;
use crate::models::description::{Simulation, SimulationRequest};

/// Everything the panel builds its controls from ([`crate::catalogue`], the CLI's `servodyn
/// catalogue`): the model profiles, the elementary blocks, the control laws, both drive models'
/// parameter specs (internal daN–cm–s units, study defaults, ranges, descriptions, `assumed`
/// flags) and, for every quantity, its unit in both systems with the SI factor.
#[wasm_bindgen(js_name = catalogue, unchecked_return_type = "Catalogue")]
pub fn catalogue() -> Result<JsValue, JsError> {
    to_js(&crate::catalogue::catalogue())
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
