//! The plant of a loop: a linear model with a command input `u`, a load-force disturbance input
//! `d` and one measured output, sharing the same states:
//!
//! ```text
//! ẋ = A·x + B_u·u + B_d·d,      z = C·x + D_d·d
//! ```
//!
//! From a drive model: the LPM (`u` = flow Q, `d` = resisting force F, the model's own z/Q and
//! z/F channels on the physical states `[z, ż, Δp]`), or the linearised LHMPD (`u` = spool
//! current δi, `d` = load force δF entering the load equation `M·z̈ = … − F` as `∂z̈/∂F = −1/M`).
//! From a block tree or a typed transfer function: `u` only (no disturbance channel).

use nalgebra::{DMatrix, DVector, RowDVector};

use crate::blocks::Node;
use crate::control::damper::Damper;
use crate::description::{TfSpec, DEFAULT_PADE_ORDER};
use crate::error::{Error, Result};
use crate::lti::StateSpace;
use crate::lti::TransferFunction;
use crate::models::description::DriveModel;
use crate::models::hydraulic::{linearise_at_current, state, HydraulicParams, LinearOutput};
use crate::models::pneumatic::{Lpm, LpmInput};

/// A plant as described in a loop request: a drive model (`{"model": "lpm", …}`), a block
/// tree (`{"blocks": <tree>}`) or a typed transfer function (`{"tf": {"num": …, "den": …,
/// "delay": …}}`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[cfg_attr(
    target_arch = "wasm32",
    tsify(type = "{ blocks: Node } | { tf: TfSpec } | DriveModel")
)]
pub enum PlantDescription {
    /// A transfer function typed as coefficients, input → output (no disturbance channel).
    Tf {
        /// Numerator, denominator (highest power first) and dead time.
        tf: TfSpec,
    },
    /// A block diagram, input → output (no disturbance channel).
    Blocks {
        /// The tree.
        blocks: Node,
    },
    /// A drive model and its output channel.
    Model(DriveModel),
}

/// Chosen by key: `"blocks"` or `"model"`; a mistake inside is reported with its path.
impl<'de> serde::Deserialize<'de> for PlantDescription {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::Error as _;
        let mut map =
            crate::parse::object(d, "a {\"model\": …}, {\"blocks\": …} or {\"tf\": …} plant")?;
        let chosen: Vec<&str> = ["blocks", "tf", "model"]
            .into_iter()
            .filter(|k| map.contains_key(*k))
            .collect();
        match chosen.as_slice() {
            ["blocks"] | ["tf"] if map.len() > 1 => Err(D::Error::custom(format!(
                "a {{\"{}\": …}} plant has no other keys",
                chosen[0]
            ))),
            ["blocks"] => {
                let tree = map.remove("blocks").unwrap_or_default();
                crate::parse::by_key(Some("blocks"), tree)
                    .map(|blocks| PlantDescription::Blocks { blocks })
            }
            ["tf"] => {
                let tf = map.remove("tf").unwrap_or_default();
                crate::parse::by_key(Some("tf"), tf).map(|tf| PlantDescription::Tf { tf })
            }
            ["model"] => crate::parse::by_key(None, serde_json::Value::Object(map))
                .map(PlantDescription::Model),
            [] => Err(D::Error::custom(
                "a plant needs a \"model\" (lpm, lhmpd), a \"blocks\" or a \"tf\" entry",
            )),
            _ => Err(D::Error::custom(format!(
                "give one of \"model\", \"blocks\", \"tf\", not {}",
                chosen.join(" and ")
            ))),
        }
    }
}

impl PlantDescription {
    /// The plant's linear model with its dead time (a block tree's approximated by Padé of
    /// `pade_order` where it cannot stay exact).
    pub fn state_space(&self, pade_order: usize) -> Result<StateSpace> {
        match self {
            PlantDescription::Model(model) => model.to_state_space(),
            PlantDescription::Blocks { blocks } => Ok(blocks.evaluate(pade_order)?.system),
            PlantDescription::Tf { tf } => {
                TransferFunction::new(&tf.num, &tf.den, tf.delay)?.to_state_space()
            }
        }
    }
}

/// Where the load's equation of motion sits in the state vector (for the damper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MechanicalPort {
    /// Index of the displacement state z.
    pub position: usize,
    /// Index of the velocity state ż (its row is the force balance divided by `mass`).
    pub velocity: usize,
    /// The moving mass of that equation (daN·s²/cm).
    pub mass: f64,
}

/// A linear plant with command and disturbance inputs (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    /// n×n dynamics.
    pub a: DMatrix<f64>,
    /// Command input column.
    pub b_u: DVector<f64>,
    /// Disturbance (load force) column; `None` when the plant has no such input.
    pub b_d: Option<DVector<f64>>,
    /// Output row.
    pub c: RowDVector<f64>,
    /// Feed-through of the disturbance to the output (e.g. z̈ per F of the LPM).
    pub d_d: f64,
    /// The load's equation of motion, where known (drive models).
    pub port: Option<MechanicalPort>,
}

impl Plant {
    /// A plant with command input only, from a strictly proper state-space model (`D = 0`, no
    /// dead time: the loop would otherwise be algebraic or need a Padé approximation).
    pub fn from_state_space(sys: &StateSpace) -> Result<Self> {
        if sys.d != 0.0 {
            return Err(Error::Invalid {
                what: format!(
                    "plant: the command input has a direct feed-through D = {} (choose a \
                     strictly proper output, e.g. displacement or velocity)",
                    sys.d
                ),
            });
        }
        if sys.delay != 0.0 {
            return Err(Error::Invalid {
                what: "plant: a dead time inside the loop needs a Padé approximation (use a \
                       block tree)"
                    .into(),
            });
        }
        Ok(Self {
            a: sys.a.clone(),
            b_u: sys.b.clone(),
            b_d: None,
            c: sys.c.clone(),
            d_d: 0.0,
            port: None,
        })
    }

    /// Build from a description (block trees use the default Padé order for dead times).
    pub fn from_description(description: &PlantDescription) -> Result<Self> {
        match description {
            PlantDescription::Blocks { blocks } => {
                Self::from_state_space(&blocks.to_state_space(DEFAULT_PADE_ORDER)?)
            }
            PlantDescription::Tf { .. } => {
                Self::from_state_space(&description.state_space(DEFAULT_PADE_ORDER)?)
            }
            PlantDescription::Model(model) => Self::from_model(model),
        }
    }

    /// Build from a drive model (its `input` field is ignored: the loop commands the flow of
    /// the LPM and the current of the LHMPD, and the force is the disturbance).
    pub fn from_model(model: &DriveModel) -> Result<Self> {
        match model {
            DriveModel::Lpm { params, output, .. } => {
                let lpm = Lpm::from_values(params)?;
                let u = lpm.state_space(LpmInput::Flow, *output)?;
                let d = lpm.state_space(LpmInput::Force, *output)?;
                let mut plant = Self::from_state_space(&u)?;
                plant.b_d = Some(d.b);
                plant.d_d = d.d;
                plant.port = Some(MechanicalPort {
                    position: 0,
                    velocity: 1,
                    mass: lpm.mass,
                });
                Ok(plant)
            }
            DriveModel::Lhmpd {
                params,
                current,
                output,
            } => {
                let mut p = HydraulicParams::default();
                for (key, value) in params {
                    p.set(key, *value)?;
                }
                p.validate()?;
                let (_, sys) = linearise_at_current(&p, *current, *output)?;
                let mut plant = Self::from_state_space(&sys)?;
                let mut b_d = DVector::zeros(sys.order());
                b_d[state::Z_DOT] = -1.0 / p.mass_load;
                // An acceleration output z̈ = row(A)·x + ∂z̈/∂F·F carries the force through.
                plant.d_d = if *output == LinearOutput::Acceleration {
                    -1.0 / p.mass_load
                } else {
                    0.0
                };
                plant.b_d = Some(b_d);
                plant.port = Some(MechanicalPort {
                    position: state::Z,
                    velocity: state::Z_DOT,
                    mass: p.mass_load,
                });
                Ok(plant)
            }
        }
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// The command channel `z/u`.
    /// States nothing reads (the displacement of a velocity output, say) are left out.
    pub fn command(&self) -> Result<StateSpace> {
        let keep = read_states(&self.a, &[&self.c]);
        StateSpace::new(
            self.a.select_rows(&keep).select_columns(&keep),
            self.b_u.select_rows(&keep),
            self.c.select_columns(&keep),
            0.0,
            0.0,
        )
    }

    /// The disturbance channel `z/d`; `None` without a disturbance input.
    pub fn disturbance(&self) -> Result<Option<StateSpace>> {
        self.b_d
            .as_ref()
            .map(|b| StateSpace::new(self.a.clone(), b.clone(), self.c.clone(), self.d_d, 0.0))
            .transpose()
    }

    /// The plant with a rheological damper added (see [`Damper`]).
    pub fn with_damper(&self, damper: &Damper) -> Result<Self> {
        let port = self.port.ok_or_else(|| Error::Invalid {
            what: "damper: only a drive model has a load equation to add it to".into(),
        })?;
        damper.apply(self, port)
    }
}

/// Indices of the states something reads: state j is unread when its column of `a` and its entry
/// in every output row are zero (e.g. the position z of a drive observed by its velocity, whose
/// pole at 0 would otherwise be an unobservable integrator); removing one can free others, so
/// the test repeats on the remaining states.
pub(crate) fn read_states(a: &DMatrix<f64>, rows: &[&RowDVector<f64>]) -> Vec<usize> {
    let mut keep: Vec<usize> = (0..a.nrows()).collect();
    loop {
        let unread = keep.iter().position(|&j| {
            keep.iter().all(|&i| a[(i, j)] == 0.0) && rows.iter().all(|r| r[j] == 0.0)
        });
        match unread {
            Some(k) => {
                keep.remove(k);
            }
            None => return keep,
        }
    }
}
