//! The instrument's model profiles: for every kind of design the panel offers, what it is built
//! from and which controls apply, so the panel reads one table instead of asking which model
//! it shows. Sent with the catalogue.

use serde::Serialize;

use crate::models::description::OPERATING_CURRENT;
use crate::models::{hydraulic, pneumatic};
use crate::params::{ParamSpec, Quantity};

/// The command input of a profile.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct InputProfile {
    /// What drives the design (e.g. `"air flow Q"`).
    pub name: &'static str,
    /// Its quantity (fixes the unit; `dimensionless` for a block chain).
    pub quantity: Quantity,
    /// A command amplitude that suits the design (internal units).
    pub amplitude: f64,
}

/// The kinds of design the instrument can hold (the panel's model menu).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// The linear pneumatic motor (LPM).
    Lpm,
    /// The same pneumatic motor simulated with its end stops and resisting force (what a
    /// measured record of the rig holds).
    LpmNonlinear,
    /// The hydraulic motor with proportional distribution, linearised at an operating current.
    Lhmpd,
    /// The same hydraulic motor simulated nonlinearly.
    LhmpdNonlinear,
    /// A chain of catalogue blocks.
    Blocks,
    /// A transfer function typed as coefficients.
    Tf,
}

/// One kind of design on the panel.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ModelProfile {
    /// The panel's key (`lpm`, `lpm_nonlinear`, `lhmpd`, `lhmpd_nonlinear`, `blocks`, `tf`).
    pub kind: ModelKind,
    /// Label of the model menu.
    pub label: &'static str,
    /// The drive model a frame request names (`lpm`, `lhmpd`), or `null` for a block chain or a
    /// typed transfer function.
    pub drive: Option<&'static str>,
    /// The drive's parameter sliders (empty for chains and typed functions).
    pub params: &'static [ParamSpec],
    /// The command input.
    pub input: InputProfile,
    /// Operating current of a linearisation (A), `null` where there is none.
    pub operating_current: Option<f64>,
    /// The time view is the nonlinear model simulated in the worker.
    pub nonlinear: bool,
    /// The design is a chain of catalogue blocks.
    pub blocks: bool,
    /// The design is a transfer function typed as coefficients (its own page).
    pub typed: bool,
    /// The mechanical damper correction applies (drives only).
    pub damper: bool,
    /// Loss gradients the loss-flow correction may move (`a_m`, `b_m`).
    pub loss_flow: &'static [&'static str],
    /// What the views show, where it needs saying.
    pub hint: Option<&'static str>,
}

const NO_INPUT: InputProfile = InputProfile {
    name: "input u",
    quantity: Quantity::Dimensionless,
    amplitude: 1.0,
};

/// Every profile, in the model menu's order.
pub fn model_profiles() -> Vec<ModelProfile> {
    let current = |amplitude| InputProfile {
        name: "spool current i",
        quantity: Quantity::Current,
        amplitude,
    };
    let lpm = ModelProfile {
        kind: ModelKind::Lpm,
        label: "Pneumatic motor (LPM)",
        drive: Some("lpm"),
        params: &pneumatic::PARAMS,
        input: InputProfile {
            name: "air flow Q",
            quantity: pneumatic::FLOW_INPUT.quantity,
            amplitude: pneumatic::FLOW_INPUT.default,
        },
        operating_current: None,
        nonlinear: false,
        blocks: false,
        typed: false,
        damper: true,
        loss_flow: &["a_m", "b_m"],
        hint: None,
    };
    vec![
        lpm.clone(),
        ModelProfile {
            kind: ModelKind::LpmNonlinear,
            label: "Pneumatic motor, simulated with end stops",
            nonlinear: true,
            hint: Some(
                "Time plots, step figures and a_max (± their achieved accuracy): the motor \
                 simulated from rest with its end stops and the resisting force F (in the \
                 background). Frequency plots, root plane and the other figures: the linear \
                 model.",
            ),
            ..lpm
        },
        ModelProfile {
            kind: ModelKind::Lhmpd,
            label: "Hydraulic motor, linearised (LHMPD)",
            drive: Some("lhmpd"),
            params: hydraulic::SPECS,
            // A deviation from the operating current (A).
            input: current(0.01),
            operating_current: Some(OPERATING_CURRENT),
            nonlinear: false,
            blocks: false,
            typed: false,
            damper: true,
            loss_flow: &["a_m"],
            hint: None,
        },
        ModelProfile {
            kind: ModelKind::LhmpdNonlinear,
            label: "Hydraulic motor, nonlinear simulation",
            drive: Some("lhmpd"),
            params: hydraulic::SPECS,
            input: current(OPERATING_CURRENT),
            operating_current: Some(OPERATING_CURRENT),
            nonlinear: true,
            blocks: false,
            typed: false,
            damper: true,
            loss_flow: &["a_m"],
            hint: Some(
                "Time plots, step figures and a_max (± their achieved accuracy): the nonlinear \
                 model simulated from rest (in the background). Frequency plots, root plane and \
                 the other figures: its linearisation at the operating current.",
            ),
        },
        ModelProfile {
            kind: ModelKind::Blocks,
            label: "Chain of elementary blocks",
            drive: None,
            params: &[],
            input: NO_INPUT,
            operating_current: None,
            nonlinear: false,
            blocks: true,
            typed: false,
            damper: false,
            loss_flow: &[],
            hint: None,
        },
        ModelProfile {
            kind: ModelKind::Tf,
            label: "Transfer function (typed)",
            drive: None,
            params: &[],
            input: NO_INPUT,
            operating_current: None,
            nonlinear: false,
            blocks: false,
            typed: true,
            damper: false,
            loss_flow: &[],
            hint: None,
        },
    ]
}
