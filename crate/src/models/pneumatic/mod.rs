//! The linear pneumatic motor (LPM) of the study, eq. (1)–(2), in daN–cm–s units.
//!
//! Physics (study eq. 1): flow balance and piston force balance,
//!
//! ```text
//! Q = A·ż + a_m·Δp + c·dΔp/dt,      c = V/(χ·p)      (pneumatic capacitance, cm⁵/daN)
//! m·z̈ + b_m·ż + F = A·Δp
//! ```
//!
//! with z the piston travel (cm), Q the supplied air flow (cm³/s), Δp the pressure difference
//! across the piston (daN/cm²) and F the resisting force (daN). Eliminating Δp gives
//!
//! ```text
//! z/Q = A / (s·[c·m·s² + (c·b_m + m·a_m)·s + (A² + a_m·b_m)])          (an IT2)
//! z/F = −(c·s + a_m) / (s·[c·m·s² + (c·b_m + m·a_m)·s + (A² + a_m·b_m)])
//! ```
//!
//! (z/F from both equations with Q = 0: the flow balance gives Δp = −A·s·z/(c·s + a_m); a
//! positive F pushes the piston back, hence the minus sign.)
//!
//! **Reading of the printed equations.** Eq. (1) has the capacitance `V/(χ·p)`; the printed eq.
//! (2) has `V/χ`. Only `V/(χ·p)` is dimensionally consistent (`c·s` must have the unit of a_m,
//! cm⁵/(daN·s)), so p — the absolute working pressure of the air (adiabatic law p·V^χ = const,
//! printed "p·V^z = ct") — is a parameter. `p = 1 daN/cm²` (atmospheric) reproduces the printed
//! eq. (2) (ω_n ≈ 10 rad/s, ζ ≈ 0.65 at the other defaults) but is the capacitance of air at
//! ambient pressure. The default `p = 6 daN/cm²` is the usual shop-air supply level and of the
//! same size as the pressure differences of 4–6 daN/cm² the stand works with: a chamber that
//! builds such a Δp holds air at several daN/cm², not at 1 (ω_n ≈ 24.6 rad/s, ζ ≈ 0.26). The
//! linear model takes p as the working-point pressure, constant during a motion. The printed
//! volume ΔV is used as V, the printed F_ax and F_r are the same F, and A is the study's A₁.
//!
//! **Δp is a state, not a parameter.** The study lists "Δp 4–6 daN/cm²" among the stand values;
//! in eq. (1) Δp is the pressure difference the motor builds, so servodyn returns it as an output
//! of the simulation (compare it with 4–6 daN/cm²) rather than offering a slider that would not
//! enter the model.

mod simulate;

pub use simulate::{LpmDense, LpmResponse, LpmStop, MAX_SIM_TIME, STEP_FRACTION};

use std::collections::BTreeMap;

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use crate::error::{in_range_with, Result};
use crate::lti::{StateSpace, TransferFunction};
use crate::params::{ParamKind, ParamSet, ParamSpec, Quantity};

use ParamKind::{Constructive, Functional};

/// The LPM's parameters with the study's stand ranges (daN–cm–s).
pub const PARAMS: [ParamSpec; 9] = [
    ParamSpec::new(
        "A",
        "A",
        "active piston area",
        Quantity::Area,
        (60.0, 50.0, 80.0),
        "piston area the pressure difference acts on (study A₁)",
        Constructive,
    ),
    ParamSpec::new(
        "V",
        "V",
        "air volume",
        Quantity::Volume,
        (500.0, 500.0, 1000.0),
        "air volume of the motor chamber (study ΔV)",
        Constructive,
    ),
    ParamSpec::new(
        "m",
        "m",
        "reduced mass",
        Quantity::Mass,
        (0.1, 0.1, 0.6),
        "mass reduced to the motor axis",
        Constructive,
    ),
    ParamSpec::new(
        "b_m",
        "b_m",
        "viscous loss gradient",
        Quantity::Damping,
        (1.3, 0.8, 1.8),
        "loss force per unit velocity",
        Constructive,
    ),
    ParamSpec::new(
        "a_m",
        "a_m",
        "leakage gradient",
        Quantity::FlowPerPressure,
        (0.45, 0.2, 0.7),
        "loss flow per unit pressure difference",
        Constructive,
    ),
    ParamSpec::new(
        "chi",
        "χ",
        "adiabatic exponent",
        Quantity::Dimensionless,
        (1.4, 1.0, 1.67),
        "polytropic exponent of the air (1 isothermal, 1.4 adiabatic)",
        Functional,
    ),
    ParamSpec::new(
        "p",
        "p",
        "working pressure",
        Quantity::Pressure,
        (6.0, 1.0, 10.0),
        "absolute air pressure in the capacitance V/(χp); 1 reproduces the printed eq. (2)",
        Functional,
    ),
    ParamSpec::new(
        "F",
        "F",
        "resisting force",
        Quantity::Force,
        (10.0, 0.0, 30.0),
        "constant load against +z in time simulation (stand: 10–30 daN; 0 = unloaded)",
        Functional,
    ),
    ParamSpec::new(
        "stroke",
        "z_max",
        "stroke",
        Quantity::Length,
        (30.0, 30.0, 40.0),
        "travel between the end stops at z = 0 and z = stroke",
        Constructive,
    ),
];

/// Metadata of the flow input's amplitude (the study's Q 20–100 cm³/s): the UI builds the input
/// slider from it and simulations reject flows beyond `max`.
pub const FLOW_INPUT: ParamSpec = ParamSpec::new(
    "Q",
    "Q",
    "air flow",
    Quantity::Flow,
    (50.0, 20.0, 100.0),
    "supplied air flow (input amplitude)",
    Functional,
);

/// Which signal drives the motor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum LpmInput {
    /// Air flow Q (cm³/s).
    Flow,
    /// Resisting force F (daN), the disturbance.
    Force,
}

/// Which signal is observed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum LpmOutput {
    /// Piston travel z (cm).
    Displacement,
    /// ż (cm/s).
    Velocity,
    /// z̈ (cm/s²).
    Acceleration,
    /// Pressure difference Δp (daN/cm²).
    Pressure,
}

/// A validated LPM (all values in daN–cm–s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Lpm {
    /// A, cm².
    pub area: f64,
    /// V, cm³.
    pub volume: f64,
    /// m, daN·s²/cm.
    pub mass: f64,
    /// b_m, daN·s/cm.
    pub damping: f64,
    /// a_m, cm⁵/(daN·s).
    pub leakage: f64,
    /// χ.
    pub chi: f64,
    /// p, daN/cm².
    pub pressure: f64,
    /// F, daN.
    pub force: f64,
    /// Stroke, cm.
    pub stroke: f64,
}

impl Default for Lpm {
    fn default() -> Self {
        let d = |i: usize| PARAMS[i].default;
        Self {
            area: d(0),
            volume: d(1),
            mass: d(2),
            damping: d(3),
            leakage: d(4),
            chi: d(5),
            pressure: d(6),
            force: d(7),
            stroke: d(8),
        }
    }
}

impl Lpm {
    /// Build from values by key (missing keys take the defaults). Errors name `lpm.<key>`, the
    /// value and the range; unknown keys list the allowed ones.
    pub fn from_values(given: &BTreeMap<String, f64>) -> Result<Self> {
        Self::from_set(&ParamSet::from_values("lpm", &PARAMS, given)?)
    }

    /// Build from a validated set.
    pub fn from_set(p: &ParamSet) -> Result<Self> {
        Ok(Self {
            area: p.get("A")?,
            volume: p.get("V")?,
            mass: p.get("m")?,
            damping: p.get("b_m")?,
            leakage: p.get("a_m")?,
            chi: p.get("chi")?,
            pressure: p.get("p")?,
            force: p.get("F")?,
            stroke: p.get("stroke")?,
        })
    }

    /// Check every field against [`PARAMS`] (the fields are public, so a hand-built value may
    /// be out of range); errors name `lpm.<key>`, the value and the range.
    pub fn validate(&self) -> Result<()> {
        let values = [
            self.area,
            self.volume,
            self.mass,
            self.damping,
            self.leakage,
            self.chi,
            self.pressure,
            self.force,
            self.stroke,
        ];
        for (spec, value) in PARAMS.iter().zip(values) {
            in_range_with(|| format!("lpm.{}", spec.key), value, spec.min, spec.max)?;
        }
        Ok(())
    }

    /// Pneumatic capacitance `c = V/(χ·p)` in cm⁵/daN.
    pub fn capacitance(&self) -> f64 {
        self.volume / (self.chi * self.pressure)
    }

    /// The bracket `[c·m, c·b_m + m·a_m, A² + a_m·b_m]` of eq. (2), highest power first.
    pub fn characteristic(&self) -> [f64; 3] {
        let c = self.capacitance();
        [
            c * self.mass,
            c * self.damping + self.mass * self.leakage,
            self.area * self.area + self.leakage * self.damping,
        ]
    }

    /// Undamped natural frequency of the bracket, `ω_n = √((A² + a_m·b_m)/(c·m))` rad/s
    /// (≈ A/√(c·m) since a_m·b_m ≪ A²).
    pub fn natural_frequency(&self) -> f64 {
        let [a2, _, a0] = self.characteristic();
        (a0 / a2).sqrt()
    }

    /// Damping ratio of the bracket, `ζ = (c·b_m + m·a_m)/(2·√(c·m·(A² + a_m·b_m)))`
    /// (≈ b_m·√c/(2A·√m)).
    pub fn damping_ratio(&self) -> f64 {
        let [a2, a1, a0] = self.characteristic();
        a1 / (2.0 * (a2 * a0).sqrt())
    }

    /// Exact transfer function from `input` to `output` (velocity and acceleration are s·z and
    /// s²·z; Δp/Q = (m·s + b_m)/[…], Δp/F = A/[…]).
    pub fn transfer_function(
        &self,
        input: LpmInput,
        output: LpmOutput,
    ) -> Result<TransferFunction> {
        self.validate()?;
        let [a2, a1, a0] = self.characteristic();
        let (c, a) = (self.capacitance(), self.area);
        // z/u numerator; z/u = num/(s·bracket).
        let z_num: Vec<f64> = match input {
            LpmInput::Flow => vec![a],
            LpmInput::Force => vec![-c, -self.leakage],
        };
        let with_s = |powers: usize| {
            let mut n = z_num.clone();
            n.extend(std::iter::repeat(0.0).take(powers));
            n
        };
        match output {
            LpmOutput::Displacement => TransferFunction::new(&z_num, &[a2, a1, a0, 0.0], 0.0),
            LpmOutput::Velocity => TransferFunction::new(&z_num, &[a2, a1, a0], 0.0),
            LpmOutput::Acceleration => TransferFunction::new(&with_s(1), &[a2, a1, a0], 0.0),
            LpmOutput::Pressure => {
                let num = match input {
                    LpmInput::Flow => vec![self.mass, self.damping],
                    LpmInput::Force => vec![a],
                };
                TransferFunction::new(&num, &[a2, a1, a0], 0.0)
            }
        }
    }

    /// Physical state-space model with states `x = [z, ż, Δp]`:
    /// `A = [[0, 1, 0], [0, −b_m/m, A/m], [0, −A/c, −a_m/c]]`, `B = [0, 0, 1/c]` for the flow
    /// input and `[0, −1/m, 0]` for the force; `C` picks z, ż, Δp or forms
    /// `z̈ = (A·Δp − b_m·ż − F)/m` (so `D = −1/m` for acceleration per force).
    pub fn state_space(&self, input: LpmInput, output: LpmOutput) -> Result<StateSpace> {
        self.validate()?;
        let (a_mat, b) = self.dynamics(input);
        let (m, bm, a) = (self.mass, self.damping, self.area);
        let (c, d) = match output {
            LpmOutput::Displacement => ([1.0, 0.0, 0.0], 0.0),
            LpmOutput::Velocity => ([0.0, 1.0, 0.0], 0.0),
            LpmOutput::Pressure => ([0.0, 0.0, 1.0], 0.0),
            LpmOutput::Acceleration => (
                [0.0, -bm / m, a / m],
                if input == LpmInput::Force {
                    -1.0 / m
                } else {
                    0.0
                },
            ),
        };
        StateSpace::new(a_mat, b, RowDVector::from_row_slice(&c), d, 0.0)
    }

    /// `(A, B)` of [`Self::state_space`].
    fn dynamics(&self, input: LpmInput) -> (DMatrix<f64>, DVector<f64>) {
        let (m, bm, a, am, c) = (
            self.mass,
            self.damping,
            self.area,
            self.leakage,
            self.capacitance(),
        );
        #[rustfmt::skip]
        let a_mat = DMatrix::from_row_slice(3, 3, &[
            0.0, 1.0, 0.0,
            0.0, -bm / m, a / m,
            0.0, -a / c, -am / c,
        ]);
        let b = match input {
            LpmInput::Flow => DVector::from_row_slice(&[0.0, 0.0, 1.0 / c]),
            LpmInput::Force => DVector::from_row_slice(&[0.0, -1.0 / m, 0.0]),
        };
        (a_mat, b)
    }
}
