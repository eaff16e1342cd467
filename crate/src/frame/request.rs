//! The frame request: the panel's whole design, the command, units, views and definitions.

use serde::{Deserialize, Serialize};

use crate::analysis::figures::FigureDefinitions;
use crate::control::request::LoopRequest;
use crate::models::input::InputSignal;
use crate::params::UnitSystem;

/// A view a frame can fill.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum View {
    /// z, ż, z̈ under the command.
    Time,
    /// Bode magnitude and phase.
    Bode,
    /// Nyquist contour.
    Nyquist,
    /// Poles, zeros, precision field.
    Roots,
    /// Dynamic figures with their definitions.
    Figures,
}

impl View {
    /// Every view, in the panel's order.
    pub const ALL: [View; 5] = [
        View::Time,
        View::Bode,
        View::Nyquist,
        View::Roots,
        View::Figures,
    ];
}

fn all_views() -> Vec<View> {
    View::ALL.to_vec()
}

fn study_units() -> UnitSystem {
    UnitSystem::Dancms
}

/// One frame's question (see [`crate::frame`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameRequest {
    /// The design as a `servodyn loop` request. Without controller, damper, sensor or
    /// corrections and with `structure: "open"` it is the plant alone, analysed as is.
    pub design: LoopRequest,
    /// The command signal (the plant's input unit: flow cm³/s for the LPM, current A for the
    /// LHMPD); for a loop, the reference in the output's unit.
    pub command: InputSignal,
    /// Horizon of the time view (s); absent: chosen by the core (see [`super::TimeView`]).
    pub t_end: Option<f64>,
    /// Simulate the drive's nonlinear model (the LHMPD, or the LPM with its end stops) for the
    /// time view, from rest, open loop; the other views show the linear model.
    #[serde(default)]
    pub nonlinear: bool,
    /// Display units (default the study's daN–cm–s).
    #[serde(default = "study_units")]
    pub units: UnitSystem,
    /// Views wanted (default all).
    #[serde(default = "all_views")]
    pub views: Vec<View>,
    /// Figure definitions, field by field over the defaults; `amplitude` is always the
    /// command's (1 when the command's is 0).
    #[serde(default)]
    pub definitions: FigureDefinitions,
    /// Leave the views too heavy for an animation frame to a worker (listed in `deferred`).
    #[serde(default)]
    pub interactive: bool,
}
