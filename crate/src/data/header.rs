//! Column headers: splitting `t [s]`, `z (cm)`, `v/cm/s`, `Weg in mm` into name and unit, and
//! guessing what a column measures from them.

use serde::Serialize;

/// What a measured column is, for mapping it onto a model's characteristics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// Time stamps.
    Time,
    /// Displacement of the motor (the study's z).
    Displacement,
    /// Velocity dz/dt.
    Velocity,
    /// Acceleration d²z/dt².
    Acceleration,
    /// The drive's input (a current i, a flow Q, a command u).
    Input,
}

/// Split a header cell into a name and an optional unit.
///
/// Recognised forms, tried in this order: a trailing bracketed unit `name [unit]`,
/// `name (unit)`, `name {unit}`; the ISO 80000 quotient `name/unit` (split at the first `/`, so
/// `v/cm/s` is `v` in `cm/s`); `name in unit`. Anything else is a name without a unit.
/// Surrounding whitespace is removed; an empty unit counts as none.
pub fn split_name_unit(cell: &str) -> (String, Option<String>) {
    let cell = cell.trim();
    let unit = |u: &str| Some(u.trim().to_string()).filter(|u| !u.is_empty());
    for (open, close) in [('[', ']'), ('(', ')'), ('{', '}')] {
        if let Some(body) = cell.strip_suffix(close) {
            if let Some(at) = body.rfind(open) {
                return (body[..at].trim().to_string(), unit(&body[at + 1..]));
            }
        }
    }
    if let Some((name, rest)) = cell.split_once('/') {
        if !name.trim().is_empty() {
            return (name.trim().to_string(), unit(rest));
        }
    }
    if let Some((name, rest)) = cell.rsplit_once(" in ") {
        if !name.trim().is_empty() {
            return (name.trim().to_string(), unit(rest));
        }
    }
    (cell.to_string(), None)
}

/// A cell of a units row (`(s)`, `[cm]`, `cm/s`) as a unit, without its brackets.
pub fn unit_cell(cell: &str) -> Option<String> {
    let cell = cell.trim();
    let inner = [('[', ']'), ('(', ')'), ('{', '}')]
        .iter()
        .find_map(|&(o, c)| cell.strip_prefix(o).and_then(|r| r.strip_suffix(c)))
        .unwrap_or(cell)
        .trim();
    Some(inner.to_string()).filter(|u| !u.is_empty())
}

/// Factor from a time unit to seconds (`s`, `ms`, `us`/`µs`, `ns`, `min`, `h`), if it is one.
pub fn seconds_per(unit: &str) -> Option<f64> {
    match unit.trim() {
        "s" | "sec" | "S" => Some(1.0),
        "ms" => Some(1e-3),
        "us" | "µs" | "μs" => Some(1e-6),
        "ns" => Some(1e-9),
        "min" => Some(60.0),
        "h" => Some(3600.0),
        _ => None,
    }
}

/// Lower-case alphanumerics of a name, trailing digits dropped ("Pos_2" → "pos").
fn normalise(name: &str) -> String {
    let s: String = name
        .chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect();
    s.trim_end_matches(|c: char| c.is_ascii_digit()).to_string()
}

/// Guess the role of a column from its name, else from its unit.
///
/// Names (case-insensitive, punctuation and trailing digits ignored): time — `t`, `time*`,
/// `zeit*`; displacement — `z`, `x`, `y`, `s`, `pos*`, `disp*`, `weg`, `hub`, `stroke`;
/// velocity — `v`, `vel*`, `speed`, `geschw*`, `dz`, `zdot`, `xdot`; acceleration — `a`,
/// `acc*`, `beschl*`, `ddz`, `zddot`; input — `u`, `i`, `q`, `in`, `input`, `current`,
/// `strom`, `flow`, `cmd`, `command`, `setpoint`, `ref*`. Units: a time unit → time; m, cm, mm,
/// µm → displacement; a length per second → velocity; per second squared → acceleration;
/// A or mA → input.
pub fn guess_role(name: &str, unit: Option<&str>) -> Option<Role> {
    let n = normalise(name);
    let starts = |prefixes: &[&str]| prefixes.iter().any(|p| n.starts_with(p));
    let is = |names: &[&str]| names.contains(&n.as_str());
    let by_name = if is(&["t"]) || starts(&["time", "zeit"]) {
        Some(Role::Time)
    } else if is(&["z", "x", "y", "s", "weg", "hub", "stroke"]) || starts(&["pos", "disp"]) {
        Some(Role::Displacement)
    } else if is(&["v", "speed", "dz", "zdot", "xdot"]) || starts(&["vel", "geschw"]) {
        Some(Role::Velocity)
    } else if is(&["a", "ddz", "zddot"]) || starts(&["acc", "beschl"]) {
        Some(Role::Acceleration)
    } else if is(&[
        "u", "i", "q", "in", "input", "current", "strom", "flow", "cmd", "command", "setpoint",
    ]) || starts(&["ref"])
    {
        Some(Role::Input)
    } else {
        None
    };
    by_name.or_else(|| unit.and_then(role_from_unit))
}

fn role_from_unit(unit: &str) -> Option<Role> {
    let u = unit.trim();
    if seconds_per(u).is_some() {
        return Some(Role::Time);
    }
    let length = |l: &str| matches!(l, "m" | "cm" | "mm" | "µm" | "μm" | "um");
    if length(u) {
        return Some(Role::Displacement);
    }
    for suffix in ["/s²", "/s^2", "/s2", "/s/s"] {
        if let Some(l) = u.strip_suffix(suffix) {
            return length(l).then_some(Role::Acceleration);
        }
    }
    if let Some(l) = u.strip_suffix("/s") {
        return length(l).then_some(Role::Velocity);
    }
    matches!(u, "A" | "mA").then_some(Role::Input)
}
