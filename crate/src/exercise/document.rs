//! The exercise document: its format, its validation against the catalogue, and the admission
//! of a student's design.
//!
//! ```json
//! {"version": 1, "id": "lpm-response-time", "title": "Response time by the piston area",
//!  "statement": "Choose the piston area A so that t_r ≤ 0.12 s.",
//!  "design": {"plant": {"model": "lpm"}, "structure": "open"},
//!  "parameters": [{"key": "plant.A", "lower": 50, "upper": 80}],
//!  "hidden": ["plant.stroke"],
//!  "controls": {"law": "locked"}, "tools": [], "views": ["time", "figures"],
//!  "definitions": {"amplitude": 50},
//!  "goals": [{"figure": {"kind": "study", "key": "response_time"},
//!             "bound": {"max": 0.12}, "tolerance": 0.001}],
//!  "hints": [{"text": "A larger area …", "after_attempts": 2}]}
//! ```
//! - `version`: 1. `id`: 1–64 characters `a–z 0–9 - _` (the key of the student's autosaved
//!   progress and of the host page's records). `title` (1–200 characters), `statement` (1–5000):
//!   plain text with units and symbols, no markup.
//! - `design`: the starting design, a `servodyn loop` request (see
//!   [`crate::control::request`]); every value inside the catalogue's ranges.
//! - `parameters`: the free parameters by design key ([`crate::control::design`]: law, model and
//!   block parameters), each with an optional narrower range `[lower, upper]` inside the
//!   catalogue's; the start value must lie inside it. Every other parameter is locked at its
//!   start value; `hidden` lists locked parameters the instrument does not show.
//! - `controls`: `law`, `placement`, `structure`, `damper`, each `"free"`, `"locked"` (shown,
//!   not changeable; the default) or `"hidden"`; `laws` lists the laws a free `law` may take
//!   (default: every law). A law other than the start's has all its parameters free within the
//!   catalogue's ranges, except those `parameters` narrows.
//! - `tools`: the instrument's helpers the student may use (`optimise`, `loss_flow`,
//!   `identify`); none by default, since each can do the exercise for the student.
//! - `views`: the views shown, in order (`time`, `bode`, `nyquist`, `roots`, `figures`,
//!   `sweep`); default all.
//! - `definitions`: the figure definitions of the study figures (as in `servodyn analyze`);
//!   `t_end`, `n`: the horizon (s) and samples of the loop figures, default the automatic grid
//!   of the starting design, kept fixed so that every design is scored on the same grid.
//! - `goals` (1–20, see [`super::goals`]) and `hints` (at most 20): `text` (1–1000 characters),
//!   unlocked after `after_attempts` checks (0–1000) and/or `after_seconds` (0–86 400) on the
//!   exercise; a hint with neither is shown from the start.
//!
//! Unknown fields are refused (a misspelt key would otherwise silently do nothing).

use serde::{Deserialize, Serialize};

use super::goals::Goal;
use crate::analysis::figures::FigureDefinitions;
use crate::control::design::{design_keys, design_param_spec, effective_value, with_design_param};
use crate::control::laws::{Controller, LawKind};
use crate::control::metrics::comparison_grid;
use crate::control::request::LoopRequest;
use crate::error::{in_range, in_range_with, Error, Result};
use crate::lti::time_grid::TimeGrid;
use crate::params::ParamSpec;

/// The document version this core reads.
pub const VERSION: u32 = 1;

/// Largest number of goals, hints or free parameters of one exercise.
pub const MAX_ITEMS: usize = 20;

/// Relative difference below which a locked value counts as unchanged (JSON round trips).
const LOCKED_TOLERANCE: f64 = 1e-9;

/// Whether the student may change a control.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Access {
    /// Changeable.
    Free,
    /// Shown, not changeable.
    #[default]
    Locked,
    /// Not shown (and not changeable).
    Hidden,
}

/// The controls of the instrument an exercise opens or closes.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(default, deny_unknown_fields)]
pub struct Controls {
    /// The control law.
    pub law: Access,
    /// The laws a free `law` may take (empty: every law).
    pub laws: Vec<LawKind>,
    /// Derivative on the error or on the measurement.
    pub placement: Access,
    /// Open or closed loop.
    pub structure: Access,
    /// The mechanical damper (adding, removing, changing it).
    pub damper: Access,
}

/// An instrument helper the student may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Tool {
    /// The assisted optimisation section.
    Optimise,
    /// The loss-flow correction's proposal.
    LossFlow,
    /// Measured-data import and identification.
    Identify,
}

/// A view of the instrument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum ExerciseView {
    /// z, ż, z̈ against time.
    Time,
    /// Bode magnitude and phase.
    Bode,
    /// Nyquist contour.
    Nyquist,
    /// Poles, zeros, precision field.
    Roots,
    /// The figure table.
    Figures,
    /// Families and the influence table.
    Sweep,
}

impl ExerciseView {
    /// Every view, in the instrument's order.
    pub const ALL: [ExerciseView; 6] = [
        ExerciseView::Time,
        ExerciseView::Bode,
        ExerciseView::Nyquist,
        ExerciseView::Roots,
        ExerciseView::Figures,
        ExerciseView::Sweep,
    ];
}

fn all_views() -> Vec<ExerciseView> {
    ExerciseView::ALL.to_vec()
}

/// A parameter the student may change, with an optional narrower range (internal units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FreeParameter {
    /// Design key, e.g. `plant.A`, `controller.K_P`.
    pub key: String,
    /// Smallest allowed value (default the catalogue's).
    pub lower: Option<f64>,
    /// Largest allowed value (default the catalogue's).
    pub upper: Option<f64>,
}

/// A hint, unlocked after attempts and/or time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Hint {
    /// Plain text.
    pub text: String,
    /// Checks after which it unlocks.
    pub after_attempts: Option<u32>,
    /// Seconds on the exercise after which it unlocks.
    pub after_seconds: Option<f64>,
}

/// The document as written (see the module docs); [`Exercise`] is its validated form.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct Document {
    version: u32,
    id: String,
    title: String,
    statement: String,
    design: LoopRequest,
    #[serde(default)]
    parameters: Vec<FreeParameter>,
    #[serde(default)]
    hidden: Vec<String>,
    #[serde(default)]
    controls: Controls,
    #[serde(default)]
    tools: Vec<Tool>,
    #[serde(default = "all_views")]
    views: Vec<ExerciseView>,
    #[serde(default)]
    definitions: FigureDefinitions,
    t_end: Option<f64>,
    n: Option<usize>,
    goals: Vec<Goal>,
    #[serde(default)]
    hints: Vec<Hint>,
}

/// A free parameter resolved against the catalogue: its key, range and metadata.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct FreeRange {
    /// Design key.
    pub key: String,
    /// The exercise's range (internal units).
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Start value.
    pub start: f64,
    /// The catalogue's metadata (symbol, name, quantity, catalogue range).
    pub spec: ParamSpec,
}

/// A validated exercise: [`Exercise::from_json`], or deserialised from any serde format (the
/// document is validated on the way in, so an `Exercise` value is always a valid one).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "serde_json::Value")]
pub struct Exercise {
    doc: Document,
    free: Vec<FreeRange>,
    grid: TimeGrid,
    fingerprint: String,
}

/// What the instrument and the CLI show of an exercise: everything but the starting design
/// (which the page already holds) — and no solution, since the document has none.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct ExerciseSummary {
    /// Identifier.
    pub id: String,
    /// Title.
    pub title: String,
    /// Statement.
    pub statement: String,
    /// Free parameters with their ranges and metadata.
    pub parameters: Vec<FreeRange>,
    /// Locked parameters not shown.
    pub hidden: Vec<String>,
    /// Controls, every one resolved (the document's defaults applied).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "Required<Controls>"))]
    pub controls: Controls,
    /// Tools.
    pub tools: Vec<Tool>,
    /// Views.
    pub views: Vec<ExerciseView>,
    /// Goals as written.
    pub goals: Vec<Goal>,
    /// Number of hints (their texts come unlocked, see [`Exercise::unlocked_hints`]).
    pub hints: usize,
    /// Horizon (s) and samples of the loop figures.
    pub t_end: f64,
    /// Samples of that grid.
    pub n: usize,
    /// FNV-1a 64-bit digest of the canonical document (hex): a host page compares it with its
    /// own copy's to know the student solved the exercise it set, not an edited one.
    pub fingerprint: String,
}

fn invalid(what: String) -> Error {
    Error::Invalid { what }
}

/// Plain text of 1..=`max` characters without control characters other than newline and tab.
fn check_text(field: &str, text: &str, max: usize) -> Result<()> {
    let n = text.chars().count();
    if n == 0 || n > max || text.trim().is_empty() {
        return Err(invalid(format!(
            "{field}: expected plain text of 1 to {max} characters, got {n}"
        )));
    }
    if let Some(c) = text
        .chars()
        .find(|c| c.is_control() && *c != '\n' && *c != '\t')
    {
        return Err(invalid(format!(
            "{field}: control character U+{:04X} is not allowed",
            c as u32
        )));
    }
    Ok(())
}

fn check_count(field: &str, n: usize, min: usize) -> Result<()> {
    if n < min || n > MAX_ITEMS {
        return Err(invalid(format!(
            "{field}: expected {min} to {MAX_ITEMS} entries, got {n}"
        )));
    }
    Ok(())
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo): a short, stable digest (not a cryptographic signature).
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The law of a design (`None` for no controller).
fn law_of(design: &LoopRequest) -> Option<LawKind> {
    design.controller.as_ref().map(|c| c.law)
}

fn relative_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1.0)
}

impl Exercise {
    /// Parse and validate a document; errors are one line naming the field and what is allowed
    /// (`"exercise: …"` for JSON that does not fit the format).
    pub fn from_json(text: &str) -> Result<Self> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| Error::Parse {
            what: format!("exercise: not JSON ({e})"),
        })?;
        Self::try_from(value)
    }

    fn validate(doc: Document, fingerprint: String) -> Result<Self> {
        if doc.id.is_empty()
            || doc.id.len() > 64
            || !doc
                .id
                .bytes()
                .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-' || b == b'_')
        {
            return Err(invalid(format!(
                "id: expected 1 to 64 characters a–z, 0–9, '-', '_', got \"{}\"",
                doc.id
            )));
        }
        check_text("title", &doc.title, 200)?;
        check_text("statement", &doc.statement, 5000)?;
        let start = doc
            .design
            .systems()
            .map_err(|e| invalid(format!("design: {e}")))?;
        doc.definitions
            .check()
            .map_err(|e| invalid(format!("definitions.{e}")))?;
        let grid = comparison_grid(&start, doc.t_end, doc.n)?;
        if doc.controls.law != Access::Free && !doc.controls.laws.is_empty() {
            return Err(invalid(
                "controls.laws: only with \"law\": \"free\" (the law is locked)".into(),
            ));
        }
        if doc.controls.law == Access::Free && !doc.controls.laws.is_empty() {
            let start_law = law_of(&doc.design);
            if !start_law.is_some_and(|l| doc.controls.laws.contains(&l)) {
                return Err(invalid(format!(
                    "controls.laws: must contain the starting design's law ({})",
                    start_law.map_or("none", LawKind::name)
                )));
            }
        }
        check_count("parameters", doc.parameters.len(), 0)?;
        let mut free = Vec::new();
        for (i, p) in doc.parameters.iter().enumerate() {
            free.push(Self::free_range(&doc, i, p)?);
        }
        let keys = design_keys(&doc.design);
        for (i, key) in doc.hidden.iter().enumerate() {
            if !keys.contains(key) {
                return Err(invalid(format!(
                    "hidden[{i}]: the design has no parameter '{key}'"
                )));
            }
            if free.iter().any(|f| &f.key == key) {
                return Err(invalid(format!(
                    "hidden[{i}]: '{key}' is a free parameter; a hidden parameter is locked"
                )));
            }
        }
        if doc.views.is_empty() {
            return Err(Error::Empty {
                field: "views".into(),
            });
        }
        check_count("goals", doc.goals.len(), 1)?;
        for (i, g) in doc.goals.iter().enumerate() {
            g.check(&doc.design)
                .map_err(|e| invalid(format!("goals[{i}].{e}")))?;
        }
        check_count("hints", doc.hints.len(), 0)?;
        for (i, h) in doc.hints.iter().enumerate() {
            check_text(&format!("hints[{i}].text"), &h.text, 1000)?;
            if let Some(a) = h.after_attempts {
                in_range_with(
                    || format!("hints[{i}].after_attempts"),
                    a.into(),
                    0.0,
                    1000.0,
                )?;
            }
            if let Some(s) = h.after_seconds {
                in_range_with(|| format!("hints[{i}].after_seconds"), s, 0.0, 86_400.0)?;
            }
        }
        Ok(Self {
            doc,
            free,
            grid,
            fingerprint,
        })
    }

    /// Resolve `parameters[i]` against the catalogue: the key exists (in the start's law or,
    /// with a free law, in one of the allowed laws), the range lies inside the catalogue's and
    /// holds the start value.
    fn free_range(doc: &Document, i: usize, p: &FreeParameter) -> Result<FreeRange> {
        let field = format!("parameters[{i}]");
        if doc.parameters[..i].iter().any(|q| q.key == p.key) {
            return Err(invalid(format!("{field}: '{}' is listed twice", p.key)));
        }
        let spec = match design_param_spec(&doc.design, &p.key) {
            Ok(spec) => spec,
            Err(e) => Self::other_law_spec(doc, &p.key)
                .ok_or_else(|| invalid(format!("{field}.key: {e}")))?,
        };
        let lower = p.lower.unwrap_or(spec.min);
        let upper = p.upper.unwrap_or(spec.max);
        in_range_with(|| format!("{field}.lower"), lower, spec.min, spec.max)?;
        in_range_with(|| format!("{field}.upper"), upper, spec.min, spec.max)?;
        if upper <= lower {
            return Err(invalid(format!(
                "{field}: upper = {upper} must exceed lower = {lower}"
            )));
        }
        let start = effective_value(&doc.design, &p.key).unwrap_or(spec.default);
        if !(lower..=upper).contains(&start) {
            return Err(Error::OutOfRange {
                field: format!("design: {} (the start value of {field})", p.key),
                value: start,
                min: lower,
                max: upper,
            });
        }
        Ok(FreeRange {
            key: p.key.clone(),
            lower,
            upper,
            start,
            spec: spec.clone(),
        })
    }

    /// The spec of a `controller.<k>` key in one of the laws a free law may take.
    fn other_law_spec(doc: &Document, key: &str) -> Option<&'static ParamSpec> {
        let name = key.strip_prefix("controller.")?;
        if doc.controls.law != Access::Free {
            return None;
        }
        allowed_laws(&doc.controls)
            .iter()
            .find_map(|l| l.params().iter().find(|s| s.key == name))
    }

    /// Identifier.
    pub fn id(&self) -> &str {
        &self.doc.id
    }

    /// The starting design.
    pub fn design(&self) -> &LoopRequest {
        &self.doc.design
    }

    /// The goals.
    pub fn goals(&self) -> &[Goal] {
        &self.doc.goals
    }

    /// The free parameters, resolved.
    pub fn free(&self) -> &[FreeRange] {
        &self.free
    }

    /// The controls.
    pub fn controls(&self) -> &Controls {
        &self.doc.controls
    }

    /// The figure definitions of the study figures.
    pub fn definitions(&self) -> &FigureDefinitions {
        &self.doc.definitions
    }

    /// The fixed grid of the loop figures.
    pub fn grid(&self) -> TimeGrid {
        self.grid
    }

    /// The document's digest (see [`ExerciseSummary::fingerprint`]).
    pub fn fingerprint(&self) -> &str {
        &self.fingerprint
    }

    /// The summary the instrument and `servodyn exercise check` show.
    pub fn summary(&self) -> ExerciseSummary {
        ExerciseSummary {
            id: self.doc.id.clone(),
            title: self.doc.title.clone(),
            statement: self.doc.statement.clone(),
            parameters: self.free.clone(),
            hidden: self.doc.hidden.clone(),
            controls: self.doc.controls.clone(),
            tools: self.doc.tools.clone(),
            views: self.doc.views.clone(),
            goals: self.doc.goals.clone(),
            hints: self.doc.hints.len(),
            t_end: self.grid.dt * (self.grid.n - 1) as f64,
            n: self.grid.n,
            fingerprint: self.fingerprint.clone(),
        }
    }

    /// The hints unlocked after `attempts` checks and `seconds` on the exercise, in order.
    pub fn unlocked_hints(&self, attempts: u32, seconds: f64) -> Vec<Hint> {
        self.doc
            .hints
            .iter()
            .filter(|h| {
                h.after_attempts.map_or(true, |a| attempts >= a)
                    && h.after_seconds.map_or(true, |s| seconds >= s)
            })
            .cloned()
            .collect()
    }

    /// The laws the student may choose (the start's alone when the law is not free).
    pub fn laws(&self) -> Vec<Option<LawKind>> {
        if self.doc.controls.law != Access::Free {
            return vec![law_of(&self.doc.design)];
        }
        allowed_laws(&self.doc.controls)
            .into_iter()
            .map(Some)
            .collect()
    }

    /// The exercise's range of parameter `key`: the listed one for a free parameter; unbounded
    /// here (the catalogue checks it when the loop is built) for a parameter of a law other than
    /// the start's (`law_switched`); `None` for a locked parameter.
    pub fn range_of(&self, key: &str, law_switched: bool) -> Option<(f64, f64)> {
        if let Some(f) = self.free.iter().find(|f| f.key == key) {
            return Some((f.lower, f.upper));
        }
        (law_switched && key.starts_with("controller."))
            .then_some((f64::NEG_INFINITY, f64::INFINITY))
    }

    /// Check that `design` is the exercise's design with only what the student may change
    /// changed: the same plant, loop and corrections, locked values unchanged, free values inside
    /// the exercise's ranges, the law, placement, structure and damper changed only where free.
    /// The error names the first offending field.
    pub fn admit(&self, design: &LoopRequest) -> Result<()> {
        let start = &self.doc.design;
        let c = &self.doc.controls;
        let law = law_of(design);
        let switched = law != law_of(start);
        if switched && !self.laws().contains(&law) {
            let name = law.map_or("none", LawKind::name);
            return Err(invalid(if c.law == Access::Free {
                let allowed: Vec<&str> = self.laws().iter().flatten().map(|l| l.name()).collect();
                format!(
                    "controller.law: {name} is not allowed by the exercise; allowed: {}",
                    allowed.join(", ")
                )
            } else {
                format!(
                    "controller.law: the exercise locks the law at {}",
                    law_of(start).map_or("none", LawKind::name)
                )
            }));
        }
        for (field, access, same) in [
            (
                "placement",
                c.placement,
                design.placement == start.placement,
            ),
            (
                "structure",
                c.structure,
                design.structure == start.structure,
            ),
            ("damper", c.damper, design.damper == start.damper),
        ] {
            if !same && access != Access::Free {
                return Err(invalid(format!("{field}: locked by the exercise")));
            }
        }
        self.check_structure(design)?;
        for key in &design_keys(design) {
            let value = effective_value(design, key).unwrap_or(f64::NAN);
            match self.range_of(key, switched) {
                Some((lower, upper)) => {
                    if lower.is_finite() {
                        in_range(key, value, lower, upper)?;
                    }
                }
                None => {
                    let locked = effective_value(start, key);
                    if locked.map_or(true, |v| relative_difference(v, value) > LOCKED_TOLERANCE) {
                        return Err(invalid(match locked {
                            Some(v) => format!(
                                "{key}: locked by the exercise at {v} (the design has {value})"
                            ),
                            None => format!("{key}: the exercise's design has no such parameter"),
                        }));
                    }
                }
            }
        }
        Ok(())
    }

    /// Everything but the parameter values and the free controls equal to the start: the
    /// same drive or block chain, sensor and compensators.
    fn check_structure(&self, design: &LoopRequest) -> Result<()> {
        let start = &self.doc.design;
        let keys = non_controller_keys(start);
        if non_controller_keys(design) != keys {
            return Err(invalid(
                "plant: the exercise's drive, block chain and corrections cannot be changed".into(),
            ));
        }
        // Write the start's values into both, so that a value given explicitly and the same
        // value left to its default compare equal.
        let normalise = |d: &LoopRequest| -> Result<LoopRequest> {
            keys.iter()
                .try_fold(d.clone(), |d, key| match effective_value(start, key) {
                    Some(v) => with_design_param(&d, key, v),
                    None => Ok(d),
                })
        };
        let (a, b) = (normalise(start)?, normalise(design)?);
        for (name, same) in [
            ("plant", a.plant == b.plant),
            ("sensor", a.sensor == b.sensor),
            ("prefilter", a.prefilter == b.prefilter),
            ("forward", a.forward == b.forward),
            ("feedback", a.feedback == b.feedback),
            ("pade_order", a.pade_order == b.pade_order),
        ] {
            if !same {
                return Err(invalid(format!(
                    "{name}: cannot be changed in this exercise"
                )));
            }
        }
        Ok(())
    }

    /// The start design with law `law` (its parameters: the start's where the law has the same
    /// key, else the law's defaults).
    pub fn design_with_law(&self, law: Option<LawKind>) -> LoopRequest {
        let mut d = self.doc.design.clone();
        if law != law_of(&d) {
            d.controller = law.map(|l| {
                let old = self.doc.design.controller.as_ref();
                let params = l
                    .params()
                    .iter()
                    .filter_map(|s| {
                        let v = old?.params.get(s.key)?;
                        Some((s.key.to_string(), *v))
                    })
                    .collect();
                Controller { law: l, params }
            });
        }
        d
    }
}

/// The design keys of the plant and the compensators (not the law's).
fn non_controller_keys(design: &LoopRequest) -> Vec<String> {
    let mut keys = design_keys(design);
    keys.retain(|k| !k.starts_with("controller."));
    keys
}

impl TryFrom<serde_json::Value> for Exercise {
    type Error = Error;

    /// Validate a parsed document (see [`Exercise::from_json`]).
    fn try_from(value: serde_json::Value) -> Result<Self> {
        let version = value.get("version").and_then(serde_json::Value::as_u64);
        if version != Some(u64::from(VERSION)) {
            return Err(invalid(format!(
                "version: expected {VERSION}, got {}",
                value
                    .get("version")
                    .map_or("nothing".into(), |v| v.to_string())
            )));
        }
        let fingerprint = format!("{:016x}", fnv1a64(value.to_string().as_bytes()));
        let doc: Document = serde_json::from_value(value).map_err(|e| Error::Parse {
            what: format!("exercise: {e}"),
        })?;
        Self::validate(doc, fingerprint)
    }
}

/// The laws a free law may take.
fn allowed_laws(c: &Controls) -> Vec<LawKind> {
    if c.laws.is_empty() {
        LawKind::ALL.to_vec()
    } else {
        c.laws.clone()
    }
}
