//! Influence coefficients of the study (eq. 4–5): which constructive or functional parameter
//! moves which dynamic figure, and by how much.
//!
//! For a parameter changed from `PCF_i` to `PCF_f` and a figure moving from `PCD_i` to `PCD_f`:
//! `R_PCF = (PCF_i − PCF_f)/PCF_i`, `R_PCD = (PCD_i − PCD_f)/PCD_i`, `C = R_PCD / R_PCF`.
//! `C > 0` means the figure moves in the same direction as the parameter (increasing the
//! parameter increases the figure); `|C|` is the relative sensitivity over that finite step.

use serde::Serialize;

/// A dynamic figure's value, or the reason it does not exist at this design point.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(tag = "status", rename_all = "lowercase")]
pub enum FigureValue {
    /// The figure exists and has this (finite) value.
    Defined { value: f64 },
    /// The figure does not exist here (no resonance peak, no crossover, unstable…).
    Undefined { reason: String },
}

impl FigureValue {
    /// A defined value, or `Undefined` with `reason` when `value` is `None` or not finite.
    pub fn from_option(value: Option<f64>, reason: &str) -> Self {
        match value {
            Some(v) if v.is_finite() => FigureValue::Defined { value: v },
            _ => FigureValue::Undefined {
                reason: reason.to_string(),
            },
        }
    }

    /// The value when defined.
    pub fn value(&self) -> Option<f64> {
        match self {
            FigureValue::Defined { value } => Some(*value),
            FigureValue::Undefined { .. } => None,
        }
    }
}

/// One cell of the influence table: a parameter step against one figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct InfluenceCell {
    /// `R_PCF` of the parameter step (dimensionless).
    pub r_pcf: f64,
    /// `R_PCD` of the figure, when both end values exist and `PCD_i ≠ 0`.
    pub r_pcd: Option<f64>,
    /// `C = R_PCD / R_PCF`, when defined.
    pub c: Option<f64>,
    /// Why `C` is undefined, when it is.
    pub undefined_reason: Option<String>,
}

/// Relative change `(initial − final)/initial`; `None` when `initial` is zero.
pub fn relative_change(initial: f64, final_value: f64) -> Option<f64> {
    if initial == 0.0 || !initial.is_finite() || !final_value.is_finite() {
        None
    } else {
        Some((initial - final_value) / initial)
    }
}

/// The study's coefficient for one parameter step `(pcf_i → pcf_f)` and one figure
/// `(pcd_i → pcd_f)`. Undefined (with the reason) when a figure is missing at either end, when
/// `PCD_i = 0`, or when the parameter does not change.
pub fn influence_cell(
    pcf_i: f64,
    pcf_f: f64,
    pcd_i: &FigureValue,
    pcd_f: &FigureValue,
) -> InfluenceCell {
    let r_pcf = relative_change(pcf_i, pcf_f).unwrap_or(0.0);
    let undefined = |reason: String| InfluenceCell {
        r_pcf,
        r_pcd: None,
        c: None,
        undefined_reason: Some(reason),
    };
    let (i, f) = match (pcd_i, pcd_f) {
        (FigureValue::Defined { value: i }, FigureValue::Defined { value: f }) => (*i, *f),
        (FigureValue::Undefined { reason }, _) => {
            return undefined(format!("undefined at the initial value: {reason}"))
        }
        (_, FigureValue::Undefined { reason }) => {
            return undefined(format!("undefined at the final value: {reason}"))
        }
    };
    if r_pcf == 0.0 {
        return undefined("the parameter does not change (R_PCF = 0)".into());
    }
    match relative_change(i, f) {
        Some(r_pcd) => InfluenceCell {
            r_pcf,
            r_pcd: Some(r_pcd),
            c: Some(r_pcd / r_pcf),
            undefined_reason: None,
        },
        None => undefined("the initial figure is zero (R_PCD undefined)".into()),
    }
}

/// Index of the entry with the largest `|C|` among defined ones.
pub fn argmax_abs<'a>(cells: impl Iterator<Item = &'a InfluenceCell>) -> Option<usize> {
    cells
        .enumerate()
        .filter_map(|(k, cell)| cell.c.map(|c| (k, c.abs())))
        .fold(None, |best: Option<(usize, f64)>, (k, c)| match best {
            Some((_, b)) if b >= c => best,
            _ => Some((k, c)),
        })
        .map(|(k, _)| k)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(v: f64) -> FigureValue {
        FigureValue::Defined { value: v }
    }

    #[test]
    fn study_definition_signs_and_ratio() {
        // A 60 → 70: R_PCF = -1/6; a figure 10 → 13: R_PCD = -0.3; C = 1.8 (same direction).
        let cell = influence_cell(60.0, 70.0, &d(10.0), &d(13.0));
        assert!((cell.r_pcf + 1.0 / 6.0).abs() < 1e-15);
        assert!((cell.r_pcd.unwrap() + 0.3).abs() < 1e-15);
        assert!((cell.c.unwrap() - 1.8).abs() < 1e-12);
        // A figure that falls while the parameter rises gives C < 0.
        let cell = influence_cell(60.0, 70.0, &d(10.0), &d(8.0));
        assert!(cell.c.unwrap() < 0.0);
    }

    #[test]
    fn undefined_figures_carry_their_reason() {
        let none = FigureValue::Undefined {
            reason: "no resonance peak".into(),
        };
        let cell = influence_cell(60.0, 70.0, &d(1.0), &none);
        assert!(cell.c.is_none());
        assert!(cell
            .undefined_reason
            .as_deref()
            .unwrap()
            .contains("no resonance peak"));
        let cell = influence_cell(60.0, 70.0, &d(0.0), &d(1.0));
        assert!(cell.undefined_reason.unwrap().contains("zero"));
        let cell = influence_cell(60.0, 60.0, &d(1.0), &d(2.0));
        assert!(cell.undefined_reason.unwrap().contains("does not change"));
    }

    #[test]
    fn argmax_skips_undefined_and_uses_magnitude() {
        let cells = [
            influence_cell(1.0, 2.0, &d(1.0), &d(1.5)),
            influence_cell(1.0, 2.0, &d(1.0), &d(0.0)),
            influence_cell(
                1.0,
                2.0,
                &d(1.0),
                &FigureValue::Undefined { reason: "x".into() },
            ),
        ];
        assert_eq!(argmax_abs(cells.iter()), Some(1));
    }
}
