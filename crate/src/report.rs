//! The `analyze` report: the standard analyses of one system description, as one serialisable
//! record (what `servodyn analyze` prints and the web page shows).

use num_complex::Complex64;
use serde::Serialize;

use crate::blocks::PadeError;
use crate::description::Description;
use crate::error::{Error, Result};
use crate::lti::frequency_response::frequency_response;
use crate::lti::margins::{bandwidth, margins, resonance, Margins, Resonance};
use crate::lti::step_metrics::{exact_step_info, StepInfo, StepThresholds};
use crate::lti::time_response::{step_response, TimeResponse};
use crate::lti::ComplexPair;
use crate::lti::DcGain;
use crate::lti::Stability;

/// Everything `analyze` computes. Complex numbers are `[re, im]`; `null` (None) where a value
/// does not exist.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Report {
    /// Poles `[re, im]` (rad/s), sorted by real then imaginary part.
    pub poles: Vec<ComplexPair>,
    /// Transmission zeros `[re, im]` (rad/s), sorted likewise.
    pub zeros: Vec<ComplexPair>,
    /// DC gain `G(0)`; `null` when infinite.
    pub dcgain: Option<f64>,
    /// True when the DC gain is infinite (an integrating system).
    pub dcgain_infinite: bool,
    /// True when every pole has a negative real part, by the core's one rule ([`Stability`]).
    pub stable: bool,
    /// Step metrics (python-control `step_info` definitions, 10–90 % rise, 2 % settling) of the
    /// exact response, independent of the `step` grid ([`exact_step_info`]); `null` for unstable
    /// or integrating systems, which have no steady state.
    pub step_info: Option<StepInfo>,
    /// Stability margins of `G` as an open loop under unit negative feedback, and bandwidth.
    pub margins: MarginsReport,
    /// Resonance peak; `null` when |G(jω)| has no interior maximum.
    pub resonance: Option<Resonance>,
    /// Unit-step response.
    pub step: TimeResponse,
    /// Bode data.
    pub bode: Bode,
    /// Error of each Padé approximation a block diagram needed, over the Bode band; omitted
    /// when every dead time stayed exact.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pade: Vec<PadeError>,
    /// Why figures that are `null` or series that are empty do not exist, one line each, where
    /// the reason is not the usual one (today: a system that is identically zero, [`ZERO_GAIN`]);
    /// omitted when there is none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// The note of a system that is identically zero (a zero gain, a set-point weight b = 0, the
/// hydraulic pilot past its stop).
pub const ZERO_GAIN: &str = "G ≡ 0 (zero gain): its magnitude is 0 (−∞ dB) at every frequency, \
    so the Bode plot, the gain and phase margins, their crossovers, the bandwidth and the \
    resonance do not exist, and the step response stays 0 (no step metrics)";

/// Margins plus the −3 dB bandwidth (see [`Margins`] and [`bandwidth`] for the definitions).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct MarginsReport {
    /// Gain, phase and delay margins with their crossovers.
    #[serde(flatten)]
    pub margins: Margins,
    /// −3 dB bandwidth (rad/s).
    pub bandwidth: Option<f64>,
}

/// Bode magnitude and phase at the requested frequencies.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Bode {
    /// Frequencies (rad/s).
    pub w: Vec<f64>,
    /// Magnitude (dB).
    pub mag_db: Vec<f64>,
    /// Phase (degrees), unwrapped, including the dead time.
    pub phase_deg: Vec<f64>,
}

/// Analyse the described system: poles, zeros, DC gain, step response and metrics, Bode data,
/// margins, bandwidth and resonance, on the requested (or automatic) grids.
pub fn analyze(description: &Description) -> Result<Report> {
    let evaluated = description.evaluate()?;
    let sys = evaluated.system.clone();
    let zpk = sys.zpk()?;
    let dc = sys.dc_gain()?;
    let stable = Stability::of(&zpk.poles, zpk.scale()).is_stable();
    let step = step_response(&sys, description.time_grid(&sys)?)?;
    let info = match dc {
        DcGain::Finite(g) if stable => exact_step_info(&sys, g, StepThresholds::default())?,
        _ => None,
    };
    let fr = frequency_response(&sys, &description.frequencies(&sys)?)?;
    let pade = match (fr.w.first(), fr.w.last()) {
        (Some(lo), Some(hi)) => evaluated.pade_errors(*lo, *hi)?,
        _ => Vec::new(),
    };
    let report = Report {
        poles: pairs(&zpk.poles),
        zeros: pairs(&zpk.zeros),
        dcgain: dc.value(),
        dcgain_infinite: dc == DcGain::Infinite,
        stable,
        step_info: info,
        margins: MarginsReport {
            margins: margins(&sys)?,
            bandwidth: bandwidth(&sys)?,
        },
        resonance: resonance(&sys)?,
        step,
        bode: Bode {
            w: fr.w,
            mag_db: fr.mag_db,
            phase_deg: fr.phase_deg,
        },
        pade,
        notes: if zpk.gain == 0.0 {
            vec![ZERO_GAIN.to_string()]
        } else {
            Vec::new()
        },
    };
    let all = report
        .step
        .y
        .iter()
        .chain(&report.bode.mag_db)
        .chain(&report.bode.phase_deg);
    if all.clone().any(|v| !v.is_finite()) {
        return Err(Error::Invalid {
            what: "the analysis produced a non-finite value (overflow); choose a shorter t_end or other frequencies".into(),
        });
    }
    Ok(report)
}

fn pairs(values: &[Complex64]) -> Vec<[f64; 2]> {
    values.iter().map(|z| [z.re, z.im]).collect()
}
