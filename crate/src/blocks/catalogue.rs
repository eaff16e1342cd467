//! The elementary transfer elements ("Übertragungsglieder") and their standard forms.
//!
//! Forms and symbols follow DIN 19226 / IEC 60050-351 as used by Lutz & Wendt, *Taschenbuch der
//! Regelungstechnik* (ch. 3, "Lineare Übertragungsglieder"): gains K, time constants T, damping ζ
//! (DIN: D), reset time T_N, rate time T_V. Every block is a proper transfer function; the ideal
//! D and PD elements are improper and have no state-space realisation, so servodyn realises them
//! with an explicit parasitic lag `1/(T_f·s + 1)` (see [`BlockKind::D`]).

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::lti::TransferFunction;
use crate::params::{ParamSet, ParamSpec, Quantity};

/// One kind of elementary block. `s` is the Laplace variable; times in s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum BlockKind {
    /// Proportional: `G = K`.
    P,
    /// Integrator: `G = K_I/s` (K_I in 1/s; DIN also writes `1/(T_I·s)` with `T_I = 1/K_I`).
    I,
    /// Differentiator, realised: `G = K_D·s/(T_f·s + 1)`. The ideal `K_D·s` is improper; `T_f` is
    /// the parasitic lag every real differentiator has (default 1 ms). For `ω ≤ 0.1/T_f` the
    /// magnitude is within 0.5 % and the phase within 5.7° of the ideal D.
    D,
    /// First-order lag: `G = K/(T·s + 1)`.
    Pt1,
    /// Second-order lag, oscillatory form: `G = K/(T²·s² + 2ζT·s + 1)`, `T = 1/ω₀`.
    Pt2,
    /// Second-order lag, two time constants: `G = K/((T₁·s + 1)(T₂·s + 1))` (ζ ≥ 1).
    #[serde(rename = "pt2_t1t2")]
    Pt2TwoLags,
    /// Integrator with first-order lag: `G = K_I/(s·(T·s + 1))`.
    It1,
    /// Integrator with second-order lag: `G = K_I/(s·(T²·s² + 2ζT·s + 1))` (the LPM's form).
    It2,
    /// Differentiator with first-order lag: `G = K_D·s/(T·s + 1)`; step response
    /// `(K_D/T)·e^{−t/T}`.
    Dt1,
    /// Proportional-derivative, realised: `G = K_P·(T_V·s + 1)/(T_f·s + 1)`, the ideal PD
    /// `K_P·(1 + T_V·s)` times the same parasitic lag as [`BlockKind::D`].
    Pd,
    /// Proportional-integral: `G = K_P·(1 + 1/(T_N·s)) = K_P·(T_N·s + 1)/(T_N·s)`.
    Pi,
    /// Phase lead: `G = K·(T·s + 1)/(α·T·s + 1)` with 0 < α ≤ 1 (maximum phase lead
    /// `asin((1−α)/(1+α))` at `ω = 1/(T·√α)`).
    Lead,
    /// Phase lag: `G = K·(T·s + 1)/(β·T·s + 1)` with β ≥ 1.
    Lag,
    /// Dead time: `G = e^{−T_t·s}`, exact in time and frequency; replaced by a Padé
    /// approximation only where poles are needed (inside parallel branches and loops).
    DeadTime,
}

/// Gains may be negative; times are strictly positive unless a zero is meaningful.
const GAIN: (f64, f64, f64) = (1.0, -1e6, 1e6);
const TIME: (f64, f64, f64) = (1.0, 1e-6, 1e4);

pub(crate) const K: ParamSpec =
    ParamSpec::functional("K", "K", "gain", Quantity::Gain, GAIN, "static gain");
pub(crate) const K_P: ParamSpec = ParamSpec::functional(
    "K_P",
    "K_P",
    "proportional gain",
    Quantity::Gain,
    GAIN,
    "gain of the proportional part",
);
pub(crate) const K_I: ParamSpec = ParamSpec::functional(
    "K_I",
    "K_I",
    "integral gain",
    Quantity::Gain,
    GAIN,
    "integration rate in 1/s (slope of the step response)",
);
pub(crate) const K_D: ParamSpec = ParamSpec::functional(
    "K_D",
    "K_D",
    "derivative gain",
    Quantity::Gain,
    GAIN,
    "derivative gain in s (area under the step response)",
);
const T: ParamSpec = ParamSpec::functional(
    "T",
    "T",
    "time constant",
    Quantity::Time,
    TIME,
    "lag time constant",
);
const T1: ParamSpec = ParamSpec::functional(
    "T1",
    "T₁",
    "first time constant",
    Quantity::Time,
    TIME,
    "first lag",
);
const T2: ParamSpec = ParamSpec::functional(
    "T2",
    "T₂",
    "second time constant",
    Quantity::Time,
    (0.1, 1e-6, 1e4),
    "second lag",
);
const ZETA: ParamSpec = ParamSpec::functional(
    "zeta",
    "ζ",
    "damping ratio",
    Quantity::Dimensionless,
    (0.7, 0.0, 100.0),
    "damping ratio (DIN 19226: D); < 1 oscillates",
);
const T_F: ParamSpec = ParamSpec::functional(
    "T_f",
    "T_f",
    "realisation lag",
    Quantity::Time,
    (1e-3, 1e-6, 1e4),
    "parasitic lag that makes the ideal derivative proper",
);
const T_V: ParamSpec = ParamSpec::functional(
    "T_V",
    "T_V",
    "rate time",
    Quantity::Time,
    (1.0, 0.0, 1e4),
    "derivative (rate) time of the PD",
);
const T_N: ParamSpec = ParamSpec::functional(
    "T_N",
    "T_N",
    "reset time",
    Quantity::Time,
    TIME,
    "integral (reset) time of the PI",
);
pub(crate) const ALPHA: ParamSpec = ParamSpec::functional(
    "alpha",
    "α",
    "lead ratio",
    Quantity::Dimensionless,
    (0.1, 1e-3, 1.0),
    "pole/zero time-constant ratio of the lead (≤ 1)",
);
pub(crate) const BETA: ParamSpec = ParamSpec::functional(
    "beta",
    "β",
    "lag ratio",
    Quantity::Dimensionless,
    (10.0, 1.0, 1e3),
    "pole/zero time-constant ratio of the lag (≥ 1)",
);
const T_T: ParamSpec = ParamSpec::functional(
    "T_t",
    "T_t",
    "dead time",
    Quantity::Time,
    (0.1, 0.0, 1e3),
    "transport delay",
);

impl BlockKind {
    /// Every block kind, in catalogue order.
    pub const ALL: [BlockKind; 14] = [
        BlockKind::P,
        BlockKind::I,
        BlockKind::D,
        BlockKind::Pt1,
        BlockKind::Pt2,
        BlockKind::Pt2TwoLags,
        BlockKind::It1,
        BlockKind::It2,
        BlockKind::Dt1,
        BlockKind::Pd,
        BlockKind::Pi,
        BlockKind::Lead,
        BlockKind::Lag,
        BlockKind::DeadTime,
    ];

    /// Display name as in the literature ("PT1", "IT2", …).
    pub fn name(self) -> &'static str {
        match self {
            BlockKind::P => "P",
            BlockKind::I => "I",
            BlockKind::D => "D",
            BlockKind::Pt1 => "PT1",
            BlockKind::Pt2 => "PT2",
            BlockKind::Pt2TwoLags => "PT2 (T1, T2)",
            BlockKind::It1 => "IT1",
            BlockKind::It2 => "IT2",
            BlockKind::Dt1 => "DT1",
            BlockKind::Pd => "PD",
            BlockKind::Pi => "PI",
            BlockKind::Lead => "lead",
            BlockKind::Lag => "lag",
            BlockKind::DeadTime => "dead time",
        }
    }

    /// The transfer function this block computes, as plain text for the UI.
    pub fn form(self) -> &'static str {
        match self {
            BlockKind::P => "K",
            BlockKind::I => "K_I/s",
            BlockKind::D => "K_D·s/(T_f·s + 1)",
            BlockKind::Pt1 => "K/(T·s + 1)",
            BlockKind::Pt2 => "K/(T²·s² + 2ζT·s + 1)",
            BlockKind::Pt2TwoLags => "K/((T₁·s + 1)(T₂·s + 1))",
            BlockKind::It1 => "K_I/(s·(T·s + 1))",
            BlockKind::It2 => "K_I/(s·(T²·s² + 2ζT·s + 1))",
            BlockKind::Dt1 => "K_D·s/(T·s + 1)",
            BlockKind::Pd => "K_P·(T_V·s + 1)/(T_f·s + 1)",
            BlockKind::Pi => "K_P·(T_N·s + 1)/(T_N·s)",
            BlockKind::Lead => "K·(T·s + 1)/(α·T·s + 1)",
            BlockKind::Lag => "K·(T·s + 1)/(β·T·s + 1)",
            BlockKind::DeadTime => "e^(−T_t·s)",
        }
    }

    /// The block's parameters, in the order the UI shows them.
    pub fn params(self) -> &'static [ParamSpec] {
        match self {
            BlockKind::P => &[K],
            BlockKind::I => &[K_I],
            BlockKind::D => &[K_D, T_F],
            BlockKind::Pt1 => &[K, T],
            BlockKind::Pt2 => &[K, T, ZETA],
            BlockKind::Pt2TwoLags => &[K, T1, T2],
            BlockKind::It1 => &[K_I, T],
            BlockKind::It2 => &[K_I, T, ZETA],
            BlockKind::Dt1 => &[K_D, T],
            BlockKind::Pd => &[K_P, T_V, T_F],
            BlockKind::Pi => &[K_P, T_N],
            BlockKind::Lead => &[K, T, ALPHA],
            BlockKind::Lag => &[K, T, BETA],
            BlockKind::DeadTime => &[T_T],
        }
    }

    /// The block's transfer function for validated values `p` (built from [`Self::params`]).
    pub fn transfer_function(self, p: &ParamSet) -> Result<TransferFunction> {
        let v = |key: &str| p.get(key);
        match self {
            BlockKind::P => TransferFunction::new(&[v("K")?], &[1.0], 0.0),
            BlockKind::I => TransferFunction::new(&[v("K_I")?], &[1.0, 0.0], 0.0),
            BlockKind::D => TransferFunction::new(&[v("K_D")?, 0.0], &[v("T_f")?, 1.0], 0.0),
            BlockKind::Pt1 => TransferFunction::new(&[v("K")?], &[v("T")?, 1.0], 0.0),
            BlockKind::Pt2 => {
                let (t, zeta) = (v("T")?, v("zeta")?);
                TransferFunction::new(&[v("K")?], &[t * t, 2.0 * zeta * t, 1.0], 0.0)
            }
            BlockKind::Pt2TwoLags => {
                let (t1, t2) = (v("T1")?, v("T2")?);
                TransferFunction::new(&[v("K")?], &[t1 * t2, t1 + t2, 1.0], 0.0)
            }
            BlockKind::It1 => TransferFunction::new(&[v("K_I")?], &[v("T")?, 1.0, 0.0], 0.0),
            BlockKind::It2 => {
                let (t, zeta) = (v("T")?, v("zeta")?);
                TransferFunction::new(&[v("K_I")?], &[t * t, 2.0 * zeta * t, 1.0, 0.0], 0.0)
            }
            BlockKind::Dt1 => TransferFunction::new(&[v("K_D")?, 0.0], &[v("T")?, 1.0], 0.0),
            BlockKind::Pd => {
                let k = v("K_P")?;
                TransferFunction::new(&[k * v("T_V")?, k], &[v("T_f")?, 1.0], 0.0)
            }
            BlockKind::Pi => {
                let (k, tn) = (v("K_P")?, v("T_N")?);
                TransferFunction::new(&[k * tn, k], &[tn, 0.0], 0.0)
            }
            BlockKind::Lead | BlockKind::Lag => {
                let ratio = v(if self == BlockKind::Lead {
                    "alpha"
                } else {
                    "beta"
                })?;
                let (k, t) = (v("K")?, v("T")?);
                TransferFunction::new(&[k * t, k], &[ratio * t, 1.0], 0.0)
            }
            BlockKind::DeadTime => TransferFunction::new(&[1.0], &[1.0], v("T_t")?),
        }
    }
}

/// One catalogue entry as the UI and the CLI list it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct BlockInfo {
    /// Key used in descriptions (`"pt1"`, `"dead_time"`, …).
    pub kind: BlockKind,
    /// Display name.
    pub name: &'static str,
    /// The transfer function as text.
    pub form: &'static str,
    /// Parameter metadata.
    pub params: &'static [ParamSpec],
}

/// Every block with its metadata, in catalogue order.
pub fn catalogue() -> Vec<BlockInfo> {
    BlockKind::ALL
        .iter()
        .map(|&kind| BlockInfo {
            kind,
            name: kind.name(),
            form: kind.form(),
            params: kind.params(),
        })
        .collect()
}
