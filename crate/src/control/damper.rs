//! Mechanical correction: a rheological damper added to the load's equation of motion.
//!
//! The drive's load equation is `m·z̈ = F_drive(x) − F` (its row of the plant's `A` is the force
//! balance divided by m). The damper is one of three elements (spring k in daN/cm, dashpot c in
//! daN·s/cm), with `Δz`, `Δż` the relative motion across it:
//!
//! ```text
//! viscous        F_c = c·Δż                                  (no added state)
//! Kelvin–Voigt   F_c = k·Δz + c·Δż        (spring ‖ dashpot) (no added state)
//! Maxwell        Ḟ_c = k·Δż − (k/c)·F_c   (spring + dashpot in series)   (adds the state F_c)
//! ```
//!
//! Placement **frame**: between the load and the frame, `Δz = z`: `m·z̈ = F_drive − F_c − F`.
//! The output is unchanged.
//!
//! Placement **series**: between the drive and the load; the moving mass splits into the drive's
//! part `m_p = m − m_L` and the load `m_L`, with the added states `z_L`, `ż_L` (and `F_c`), and
//! `Δz = z − z_L`:
//!
//! ```text
//! m_p·z̈ = F_drive − F_c,      m_L·z̈_L = F_c − F
//! ```
//!
//! The disturbance F now acts on the load, and the output becomes the load displacement z_L
//! (what the tool moves). A series element without a spring (viscous, Maxwell) lets the drive
//! and the load drift apart at constant force, as the physical element does.

use nalgebra::{DMatrix, DVector, RowDVector};
use serde::{Deserialize, Serialize};

use crate::control::plant::{MechanicalPort, Plant};
use crate::error::{in_range, Result};
use crate::params::{ParamKind, ParamSpec, Quantity};

/// The dashpot coefficient c (the error names it `damper.damping`).
pub const DAMPING: ParamSpec = ParamSpec::new(
    "damping",
    "c",
    "damper coefficient",
    Quantity::Damping,
    (1.0, 1e-9, 1e4),
    "Force per velocity of the dashpot.",
    ParamKind::Constructive,
);

/// The spring stiffness k of a Kelvin–Voigt or Maxwell element (`damper.stiffness`).
pub const STIFFNESS: ParamSpec = ParamSpec::new(
    "stiffness",
    "k",
    "damper spring stiffness",
    Quantity::Stiffness,
    (100.0, 1e-9, 1e6),
    "Force per length of the element's spring.",
    ParamKind::Constructive,
);

/// The rheological element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum DamperKind {
    /// Dashpot only.
    Viscous,
    /// Spring in parallel with a dashpot.
    KelvinVoigt,
    /// Spring in series with a dashpot.
    Maxwell,
}

/// Where the element sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum DamperPlacement {
    /// Between the load and the frame.
    Frame,
    /// Between the drive and the load (the load mass `load_mass` moves on its own).
    Series,
}

/// A damper: kind, placement and values (daN–cm–s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(deny_unknown_fields)]
pub struct Damper {
    /// Element.
    pub kind: DamperKind,
    /// Placement.
    pub placement: DamperPlacement,
    /// Dashpot coefficient c (daN·s/cm), in [`DAMPING`]'s range.
    pub damping: f64,
    /// Spring stiffness k (daN/cm), in [`STIFFNESS`]'s range; ignored by the viscous element.
    #[serde(default)]
    pub stiffness: f64,
    /// Series placement: the load's share m_L of the moving mass (daN·s²/cm), in (0, m).
    #[serde(default)]
    pub load_mass: f64,
}

impl Damper {
    /// The plant with this damper on its load equation `port` (see the module docs).
    pub fn apply(&self, plant: &Plant, port: MechanicalPort) -> Result<Plant> {
        in_range("damper.damping", self.damping, DAMPING.min, DAMPING.max)?;
        if self.kind != DamperKind::Viscous {
            in_range(
                "damper.stiffness",
                self.stiffness,
                STIFFNESS.min,
                STIFFNESS.max,
            )?;
        }
        let n = plant.order();
        let maxwell = self.kind == DamperKind::Maxwell;
        let series = self.placement == DamperPlacement::Series;
        // Added states: [z_L, ż_L] (series), then F_c (Maxwell).
        let (zl, vl) = (n, n + 1);
        let fc = n + if series { 2 } else { 0 };
        let size = n + 2 * usize::from(series) + usize::from(maxwell);
        let mut a = DMatrix::zeros(size, size);
        a.view_mut((0, 0), (n, n)).copy_from(&plant.a);
        let mut b_u = DVector::zeros(size);
        b_u.rows_mut(0, n).copy_from(&plant.b_u);
        let mut b_d = plant.b_d.as_ref().map(|b| {
            let mut v = DVector::zeros(size);
            v.rows_mut(0, n).copy_from(b);
            v
        });
        let mut c = RowDVector::zeros(size);
        c.columns_mut(0, n).copy_from(&plant.c);
        let (iz, iv, m) = (port.position, port.velocity, port.mass);
        // Mass on the drive side of the element.
        let m_drive = if series {
            in_range("damper.load_mass", self.load_mass, 1e-12, m * (1.0 - 1e-9))?;
            m - self.load_mass
        } else {
            m
        };
        if series {
            // The drive's row was the force balance over m: rescale it to m_p, move F to the load.
            let scale = m / m_drive;
            let row = a.row(iv).into_owned() * scale;
            a.set_row(iv, &row);
            b_u[iv] *= scale;
            if let Some(bd) = b_d.as_mut() {
                bd[iv] = 0.0;
                bd[vl] = -1.0 / self.load_mass;
            }
            a[(zl, vl)] = 1.0;
            c = RowDVector::zeros(size);
            c[zl] = 1.0;
        }
        // Coupling force F_c as a row over the states: relative motion across the element.
        let mut rel_z = RowDVector::zeros(size);
        let mut rel_v = RowDVector::zeros(size);
        rel_z[iz] = 1.0;
        rel_v[iv] = 1.0;
        if series {
            rel_z[zl] = -1.0;
            rel_v[vl] = -1.0;
        }
        let force: RowDVector<f64> = match self.kind {
            DamperKind::Viscous => &rel_v * self.damping,
            DamperKind::KelvinVoigt => &rel_z * self.stiffness + &rel_v * self.damping,
            DamperKind::Maxwell => {
                let (k, cd) = (self.stiffness, self.damping);
                let row = &rel_v * k;
                a.set_row(fc, &row);
                a[(fc, fc)] = -k / cd;
                let mut f = RowDVector::zeros(size);
                f[fc] = 1.0;
                f
            }
        };
        let drive_row = a.row(iv).into_owned() - &force / m_drive;
        a.set_row(iv, &drive_row);
        if series {
            let load_row = a.row(vl).into_owned() + &force / self.load_mass;
            a.set_row(vl, &load_row);
        }
        Ok(Plant {
            a,
            b_u,
            b_d,
            c,
            d_d: if series { 0.0 } else { plant.d_d },
            port: Some(if series {
                MechanicalPort {
                    position: zl,
                    velocity: vl,
                    mass: self.load_mass,
                }
            } else {
                port
            }),
        })
    }
}
