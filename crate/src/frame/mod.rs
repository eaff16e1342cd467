//! One frame of the instrument: the panel's whole design in, everything one frame draws out.
//!
//! A [`FrameRequest`] holds the design (drive or block chain, damper, law, placement, open or
//! closed loop, corrections: a `servodyn loop` request), the command signal, the display units,
//! the views wanted and the figure definitions. [`FrameRequest::run`] parses nothing twice and
//! builds the model once, then answers a [`Frame`]: z, ż, z̈ (and pressures where a simulated
//! model has them) in display units, Bode, Nyquist, poles and zeros, the figures with their
//! definitions, and the stability by the core's one rule. The core chooses every horizon, grid
//! and default, and says what it chose (`time.t_end`, `time.dt`, `roots.zeta_min`).
//!
//! ```json
//! {"design": {"plant": {"model": "lpm"}, "structure": "closed",
//!             "controller": {"law": "pid", "params": {"K_P": 2, "K_I": 1, "K_D": 0.1}}},
//!  "command": {"kind": "step", "base": 0, "amplitude": 50, "t_start": 0},
//!  "units": "si", "views": ["time", "bode", "nyquist", "roots", "figures"],
//!  "definitions": {"settling_band": 0.05}, "interactive": true}
//! ```
//! With `interactive: true` the views too heavy for an animation frame (the figures on their
//! dense grids, a nonlinear simulation) are left out and listed in `deferred`: the panel sends
//! the same request with `views: deferred` to its worker. The CLI's `servodyn frame` and the
//! browser's `frame` take this request unchanged.

mod families;
mod figure_table;
pub mod measured;
mod profiles;
mod request;
mod simulated_figures;
mod time;

pub use families::{FrameInfluenceRequest, FrameSweepRequest};
pub use figure_table::{figure_table, FigureRow, FigureTable};
pub use measured::{compare_design, fit_design, DesignComparison, DesignFitProblem};
pub use profiles::{model_profiles, InputProfile, ModelKind, ModelProfile};
pub use request::{FrameRequest, FrameView};
pub use time::{nonlinear_horizon, DisplayUnits, ResponseSource, TimeView, NONLINEAR_EXTENSIONS};

use serde::Serialize;

use crate::analysis::figures::figures;
use crate::analysis::precision::PrecisionField;
use crate::control::loops::Structure;
use crate::description::DEFAULT_PADE_ORDER;
use crate::error::Result;
use crate::lti::frequency_response::{
    auto_frequency_range, frequency_response_of, log_frequencies, FrequencyResponse,
};
use crate::lti::margins::{frequency_figures_of, FrequencyFigures};
use crate::lti::modes::PoleMode;
use crate::lti::nyquist::{nyquist_response_of, NyquistResponse, DEFAULT_INDENT_RADIUS};
use crate::lti::stability::right_half_plane_poles;
use crate::lti::{Stability, StateSpace, SystemForms};

/// Frequencies of a frame's Bode and Nyquist views, log-spaced over the automatic range of the
/// system shown ([`auto_frequency_range`]): about 70 per decade over the usual 7 decades, smooth
/// on any plot width while a slider moves; the figures use their own refined crossings.
pub const FRAME_FREQUENCIES: usize = 500;

/// The frame's frequencies for a system.
fn frame_frequencies(forms: &SystemForms) -> Result<Vec<f64>> {
    let (lo, hi) = auto_frequency_range(forms.zpk()?);
    log_frequencies(lo, hi, FRAME_FREQUENCIES)
}

/// Which system the Nyquist view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub enum NyquistOf {
    /// The loop transfer function L of a closed loop (its −1 point decides closed-loop stability).
    Loop,
    /// The analysed system itself (open loop or the plant alone).
    System,
}

/// The Nyquist view: the contour image and what it is the image of.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct NyquistView {
    /// `loop` or `system`.
    pub of: NyquistOf,
    /// The frequencies (rad/s) the contour was evaluated at.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Float64Array"))]
    pub w: Vec<f64>,
    /// Contour points and G(s) there ([`nyquist_response`]).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "NyquistResponseArrays"))]
    pub response: NyquistResponse,
}

/// The root plane: poles and zeros of the analysed system and the precision field drawn there.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct RootsView {
    /// Poles as `[re, im]` (1/s, rad/s).
    pub poles: Vec<[f64; 2]>,
    /// Transmission zeros as `[re, im]`.
    pub zeros: Vec<[f64; 2]>,
    /// Damping ratio bounding the precision field shaded on the plane (the study's ζ ≥ 0.5).
    pub zeta_min: f64,
    /// Each pole's ζ, ω_n and τ, in the order of `poles` (read out on the plane).
    pub modes: Vec<PoleMode>,
    /// How many poles lie right of the imaginary axis, by the rule that gives the frame's
    /// `stability` (`lti::stability`).
    pub unstable_poles: usize,
}

/// What the Bode view marks (MATLAB's `margin` plot, plus bandwidth and resonance).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct BodeMarks {
    /// Margins, bandwidth and resonance of the system the Bode view shows.
    pub shown: FrequencyFigures,
    /// Those of the loop transfer function L of a closed loop (`null` without a loop): the
    /// margins that decide closed-loop stability belong to L, not to the curve shown.
    pub loop_tf: Option<FrequencyFigures>,
}

/// Everything one frame draws (see the module docs); a view not asked for, or deferred, is
/// `null`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct Frame {
    /// Display units of the plotted and tabulated quantities.
    pub units: DisplayUnits,
    /// z, ż, z̈ under the command, in display units.
    pub time: Option<TimeView>,
    /// Frequency response of the analysed system (z/r for a loop) at [`FRAME_FREQUENCIES`]
    /// frequencies over its automatic range.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "FrequencyResponseArrays | null"))]
    pub bode: Option<FrequencyResponse>,
    /// Margins, bandwidth and resonance marked on the Bode view (with it).
    pub bode_marks: Option<BodeMarks>,
    /// Nyquist contour of L (closed loop) or of the system.
    pub nyquist: Option<NyquistView>,
    /// Poles, zeros and the precision field.
    pub roots: Option<RootsView>,
    /// The dynamic figures with their definitions, in display units.
    pub figures: Option<FigureTable>,
    /// Stability of the analysed system by the core's one rule.
    pub stability: Stability,
    /// Views asked for but left to a worker (`interactive` requests only).
    pub deferred: Vec<FrameView>,
}

/// The analysed system of a design and the loop transfer function of a closed loop.
struct Analysed {
    system: StateSpace,
    loop_tf: Option<StateSpace>,
}

impl FrameRequest {
    /// The design alone when it has no loop, damper, sensor or correction; else the core's loop
    /// (`z/r` and L). Built once per frame.
    fn analysed(&self) -> Result<Analysed> {
        let d = &self.design;
        if measured::is_bare(d) {
            let system = d
                .plant
                .state_space(d.pade_order.unwrap_or(DEFAULT_PADE_ORDER))?;
            return Ok(Analysed {
                system,
                loop_tf: None,
            });
        }
        let systems = d.systems()?;
        Ok(Analysed {
            loop_tf: (d.structure == Structure::Closed).then_some(systems.loop_tf),
            system: systems.reference,
        })
    }

    /// Answer the frame (see the module docs).
    pub fn run(&self) -> Result<Frame> {
        self.run_with(&mut time::NonlinearRuns::default())
    }

    /// [`Self::run`], every nonlinear run from `runs`.
    fn run_with(&self, runs: &mut time::NonlinearRuns) -> Result<Frame> {
        self.command.validate(f64::MAX)?;
        let analysed = self.analysed()?;
        let sys = &analysed.system;
        // Each system's poles, zero-pole-gain form and frequency evaluator, shared by its views.
        let shown = SystemForms::new(sys)?;
        let loop_forms = analysed
            .loop_tf
            .as_ref()
            .map(SystemForms::new)
            .transpose()?;
        let units = DisplayUnits::of(self.units, &self.design.plant);
        let mut deferred = Vec::new();
        let mut wants = |view: FrameView, heavy: bool| {
            let asked = self.views.contains(&view);
            if asked && heavy && self.interactive {
                deferred.push(view);
            }
            asked && !(heavy && self.interactive)
        };
        let time = if wants(FrameView::Time, self.nonlinear) {
            Some(time::time_view(self, &shown, &units, runs)?)
        } else {
            None
        };
        let (bode, bode_marks) = if wants(FrameView::Bode, false) {
            let marks = BodeMarks {
                shown: frequency_figures_of(&shown)?,
                loop_tf: loop_forms.as_ref().map(frequency_figures_of).transpose()?,
            };
            (
                Some(frequency_response_of(&shown, &frame_frequencies(&shown)?)?),
                Some(marks),
            )
        } else {
            (None, None)
        };
        let nyquist = if wants(FrameView::Nyquist, false) {
            let (of, l) = match &loop_forms {
                Some(l) => (NyquistOf::Loop, l),
                None => (NyquistOf::System, &shown),
            };
            let w = frame_frequencies(l)?;
            let response = nyquist_response_of(l, &w, DEFAULT_INDENT_RADIUS)?;
            Some(NyquistView { of, w, response })
        } else {
            None
        };
        let poles = &shown.poles;
        let roots = if wants(FrameView::Roots, false) {
            let pairs = |v: &[num_complex::Complex64]| v.iter().map(|z| [z.re, z.im]).collect();
            Some(RootsView {
                poles: pairs(poles),
                zeros: pairs(&shown.zpk()?.zeros),
                zeta_min: PrecisionField::default().zeta_min,
                modes: poles.iter().copied().map(PoleMode::of).collect(),
                unstable_poles: right_half_plane_poles(poles),
            })
        } else {
            None
        };
        let figures = if wants(FrameView::Figures, true) {
            let mut defs = self.definitions;
            defs.amplitude = self.command_amplitude();
            let f = simulated_figures::simulated_figures(self, figures(sys, &defs)?, runs)?;
            Some(figure_table(f.figures, &units, f.source, &f.accuracy))
        } else {
            None
        };
        Ok(Frame {
            units,
            time,
            bode,
            bode_marks,
            nyquist,
            roots,
            figures,
            stability: Stability::of_poles(poles),
            deferred,
        })
    }

    /// The step amplitude of the figures: the command's amplitude, or 1 when it is 0 (input
    /// units).
    fn command_amplitude(&self) -> f64 {
        match self.command.amplitude() {
            a if a != 0.0 => a,
            _ => 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A worker's request for both deferred views of a simulated drive under a step from rest
    /// (the panel's command) runs one horizon search, shared by the time view and the figures;
    /// a command of another shape needs a second one, for the figures' step.
    #[test]
    fn the_time_view_and_the_figures_share_one_horizon_search() {
        let cases = [
            ("lhmpd", 0.06, 0.0, 1),
            ("lhmpd", 0.06, 0.01, 2),
            ("lpm", 50.0, 0.0, 1),
        ];
        for (model, amplitude, t_start, searches) in cases {
            let request: FrameRequest = serde_json::from_str(&format!(
                r#"{{"design": {{"plant": {{"model": "{model}"}}, "structure": "open"}},
                    "nonlinear": true, "views": ["time", "figures"],
                    "command": {{"kind": "step", "base": 0, "amplitude": {amplitude},
                                 "t_start": {t_start}}}}}"#
            ))
            .unwrap();
            let mut runs = time::NonlinearRuns::default();
            let frame = request.run_with(&mut runs).unwrap();
            assert_eq!(frame.figures.unwrap().source, ResponseSource::Nonlinear);
            assert!(frame.time.is_some());
            assert_eq!(runs.searches, searches, "{model}, step at {t_start} s");
        }
    }
}
