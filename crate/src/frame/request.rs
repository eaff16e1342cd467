//! The frame request: the panel's whole design, the command, units, views and definitions.

use serde::{Deserialize, Serialize};

use crate::analysis::figures::FigureDefinitions;
use crate::control::request::LoopRequest;
use crate::models::input::InputSignal;
use crate::params::UnitSystem;

/// A view a frame can fill.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum FrameView {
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

impl FrameView {
    /// Every view, in the panel's order.
    pub const ALL: [FrameView; 5] = [
        FrameView::Time,
        FrameView::Bode,
        FrameView::Nyquist,
        FrameView::Roots,
        FrameView::Figures,
    ];
}

fn all_views() -> Vec<FrameView> {
    FrameView::ALL.to_vec()
}

fn study_units() -> UnitSystem {
    UnitSystem::Dancms
}

/// One frame's question (see [`crate::frame`]).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FrameRequest {
    /// The design as a `servodyn loop` request. Without controller, damper, sensor or
    /// corrections and with `structure: "open"` it is the plant alone, analysed as is.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "LoopRequest"))]
    pub design: LoopRequest,
    /// The command signal (the plant's input unit: flow cm³/s for the LPM, current A for the
    /// LHMPD); for a loop, the reference in the output's unit.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "InputSignal"))]
    pub command: InputSignal,
    /// Horizon of the time view (s); absent: chosen by the core (see [`super::TimeView`]).
    #[cfg_attr(target_arch = "wasm32", tsify(optional))]
    pub t_end: Option<f64>,
    /// Simulate the drive's nonlinear model (the LHMPD, or the LPM with its end stops) for the
    /// time view and the step figures and a_max (± their achieved accuracy), from rest, open
    /// loop; the other views and figures show the linear model.
    #[serde(default)]
    pub nonlinear: bool,
    /// Display units (default the study's daN–cm–s).
    #[serde(default = "study_units")]
    pub units: UnitSystem,
    /// Views wanted (default all).
    #[serde(default = "all_views")]
    pub views: Vec<FrameView>,
    /// Figure definitions, field by field over the defaults; `amplitude` is always the
    /// command's (1 when the command's is 0).
    #[serde(default)]
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Partial<FigureDefinitions>"))]
    pub definitions: FigureDefinitions,
    /// Leave the views too heavy for an animation frame to a worker (listed in `deferred`).
    #[serde(default)]
    pub interactive: bool,
}
