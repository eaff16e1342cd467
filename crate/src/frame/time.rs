//! The time view of a frame: the commanded motion of the linear design, or the nonlinear
//! simulation of the drive, on the core's horizon, converted to display units.

use serde::Serialize;

use crate::analysis::motion::{commanded_motion, motion_grid};
use crate::control::plant::PlantDescription;
use crate::description::{Description, System};
use crate::error::{Error, Result};
use crate::lti::StateSpace;
use crate::models::description::{DriveModel, Simulation, SimulationRequest};
use crate::models::hydraulic::LinearOutput;
use crate::models::input::InputSignal;
use crate::models::pneumatic::LpmOutput;
use crate::params::{Quantity, UnitSystem};

use super::FrameRequest;

/// Time (s) a nonlinear simulation runs past the command's last edge when no horizon is given.
pub const NONLINEAR_SETTLE: f64 = 5.0;

/// Output samples of a nonlinear simulation: `dt = t_end / NONLINEAR_STEPS`.
pub const NONLINEAR_STEPS: f64 = 1000.0;

/// Display units of a frame's quantities, and the factors from the internal daN–cm–s values.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct DisplayUnits {
    /// The unit system shown.
    pub system: UnitSystem,
    /// Unit of z (`cm`, `m`; empty for a block chain, whose output has no unit).
    pub length: &'static str,
    /// Unit of ż.
    pub velocity: &'static str,
    /// Unit of z̈.
    pub acceleration: &'static str,
    /// Unit of pressures.
    pub pressure: &'static str,
    /// Factor from internal to display for z, ż and z̈ (`value_display = value · factor`).
    pub length_factor: f64,
    /// Factor for pressures.
    pub pressure_factor: f64,
}

impl DisplayUnits {
    /// The units of a description's output: a drive model's as [`DisplayUnits::of`]; any
    /// other system's output has no unit.
    pub fn of_description(system: UnitSystem, description: &Description) -> Self {
        let plant = match &description.system {
            System::Model(m) => PlantDescription::Model(m.clone()),
            // Any other output has no unit: the same as a typed transfer function's.
            _ => PlantDescription::Tf {
                tf: crate::description::TfSpec {
                    num: vec![1.0],
                    den: vec![1.0],
                    delay: 0.0,
                },
            },
        };
        Self::of(system, &plant)
    }

    /// The units of `plant`'s output in `system`: a drive observed at its displacement is a
    /// length; any other output (a block chain's, or a drive's velocity or pressure) is shown
    /// as computed, without a unit.
    pub fn of(system: UnitSystem, plant: &PlantDescription) -> Self {
        let length = matches!(
            plant,
            PlantDescription::Model(DriveModel::Lpm {
                output: LpmOutput::Displacement,
                ..
            }) | PlantDescription::Model(DriveModel::Lhmpd {
                output: LinearOutput::Displacement,
                ..
            })
        );
        let unit = |q| if length { system.unit(q) } else { "" };
        Self {
            system,
            length: unit(Quantity::Length),
            velocity: unit(Quantity::Velocity),
            acceleration: unit(Quantity::Acceleration),
            pressure: system.unit(Quantity::Pressure),
            length_factor: if length {
                system.from_internal(Quantity::Length, 1.0)
            } else {
                1.0
            },
            pressure_factor: system.from_internal(Quantity::Pressure, 1.0),
        }
    }
}

/// Where the time samples come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum ResponseSource {
    /// The linear design (loop included) under the command, from rest.
    Linear,
    /// The drive's nonlinear model simulated from rest (open loop).
    Nonlinear,
}

/// z, ż, z̈ (and the pressure of a simulated drive) in display units, with the horizon and step
/// the core chose.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct TimeView {
    /// Linear response or nonlinear simulation.
    pub source: ResponseSource,
    /// Horizon (s): the request's `t_end`; else, linear: the design's settling horizon plus the
    /// command's last edge; nonlinear: the last edge plus [`NONLINEAR_SETTLE`].
    pub t_end: f64,
    /// Sample spacing (s).
    pub dt: f64,
    /// Times (s).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Float64Array"))]
    pub t: Vec<f64>,
    /// z.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Float64Array"))]
    pub displacement: Vec<f64>,
    /// ż (absent where improper).
    #[cfg_attr(target_arch = "wasm32", tsify(optional, type = "Float64Array"))]
    pub velocity: Option<Vec<f64>>,
    /// z̈ (absent where improper).
    #[cfg_attr(target_arch = "wasm32", tsify(optional, type = "Float64Array"))]
    pub acceleration: Option<Vec<f64>>,
    /// Pressure of a simulated drive (the LPM's Δp, the LHMPD's load pressure), display units.
    #[cfg_attr(target_arch = "wasm32", tsify(optional, type = "Float64Array"))]
    pub pressure: Option<Vec<f64>>,
}

/// Horizon of a nonlinear simulation (s): `t_end`, or the command's last edge plus
/// [`NONLINEAR_SETTLE`].
pub fn nonlinear_horizon(signal: &InputSignal, t_end: Option<f64>) -> f64 {
    t_end.unwrap_or_else(|| signal.breakpoints().into_iter().fold(0.0, f64::max) + NONLINEAR_SETTLE)
}

fn scaled(values: Vec<f64>, factor: f64) -> Vec<f64> {
    if factor == 1.0 {
        values
    } else {
        values.into_iter().map(|v| v * factor).collect()
    }
}

/// The time view of `request` for the analysed linear system `sys`.
pub(super) fn time_view(
    request: &FrameRequest,
    sys: &StateSpace,
    units: &DisplayUnits,
) -> Result<TimeView> {
    let k = units.length_factor;
    if request.nonlinear {
        return simulated(request, units);
    }
    let grid = motion_grid(sys, &request.command, request.t_end)?;
    let m = commanded_motion(sys, &request.command, grid)?;
    Ok(TimeView {
        source: ResponseSource::Linear,
        t_end: grid.dt * (grid.n - 1) as f64,
        dt: grid.dt,
        t: m.t,
        displacement: scaled(m.displacement, k),
        velocity: m.velocity.map(|v| scaled(v, k)),
        acceleration: m.acceleration.map(|a| scaled(a, k)),
        pressure: None,
    })
}

/// The nonlinear simulation of the request's drive.
fn simulated(request: &FrameRequest, units: &DisplayUnits) -> Result<TimeView> {
    let PlantDescription::Model(model) = &request.design.plant else {
        return Err(Error::Invalid {
            what: "nonlinear: only a drive model (lpm, lhmpd) has a nonlinear simulation".into(),
        });
    };
    let t_end = nonlinear_horizon(&request.command, request.t_end);
    let dt = t_end / NONLINEAR_STEPS;
    let run = SimulationRequest {
        model: model.clone(),
        signal: request.command.clone(),
        t_end,
        dt,
        solver: None,
        x0: None,
    }
    .run()?;
    let (t, z, v, a, p) = match run {
        Simulation::Lpm(r) => (r.t, r.displacement, r.velocity, r.acceleration, r.pressure),
        Simulation::Lhmpd(r) => (r.t, r.displacement, r.velocity, r.acceleration, r.pressure),
    };
    let k = units.length_factor;
    Ok(TimeView {
        source: ResponseSource::Nonlinear,
        t_end,
        dt,
        t,
        displacement: scaled(z, k),
        velocity: Some(scaled(v, k)),
        acceleration: Some(scaled(a, k)),
        pressure: Some(scaled(p, units.pressure_factor)),
    })
}
