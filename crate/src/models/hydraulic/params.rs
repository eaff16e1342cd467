//! LHMPD parameters: metadata for the UI (one table) and the validated value set.

use std::f64::consts::PI;

use crate::error::{short, Error, Result};
use crate::params::{ParamKind, ParamSpec, Quantity};

macro_rules! hydraulic_params {
    ($( $field:ident : $key:literal, $symbol:literal, $name:literal, $q:ident, $default:expr,
        [$min:expr, $max:expr], $kind:ident, $assumed:literal, $desc:literal; )*) => {
        /// Values of every LHMPD parameter, in the internal daN–cm–s system (lengths in cm,
        /// angle in degrees). Field docs give the key, quantity and default of [`SPECS`].
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
        #[serde(default)]
        pub struct HydraulicParams {
            $( #[doc = concat!("`", $key, "`: ", $desc)] pub $field: f64, )*
        }

        /// Metadata of every LHMPD parameter, in the order of [`HydraulicParams`]' fields.
        pub const SPECS: &[ParamSpec] = &[ $( ParamSpec {
            key: $key, symbol: $symbol, name: $name, quantity: Quantity::$q, default: $default,
            min: $min, max: $max, description: $desc, kind: ParamKind::$kind, assumed: $assumed,
        }, )* ];

        impl Default for HydraulicParams {
            /// The study's stand values, completed by the assumed values of the docs.
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        impl HydraulicParams {
            /// All values in the order of [`SPECS`].
            pub fn values(&self) -> Vec<f64> {
                vec![ $( self.$field, )* ]
            }

            /// Set the parameter `key` (internal units) after checking its range; unknown keys
            /// are an error listing the valid ones.
            pub fn set(&mut self, key: &str, value: f64) -> Result<()> {
                let slot = match key {
                    $( $key => &mut self.$field, )*
                    _ => return Err(Error::Invalid {
                        what: format!("unknown hydraulic parameter `{key}`; valid keys: {}",
                            SPECS.iter().map(|s| s.key).collect::<Vec<_>>().join(", ")),
                    }),
                };
                let spec = SPECS.iter().find(|s| s.key == key).ok_or_else(|| Error::Invalid {
                    what: format!("no metadata for `{key}`"),
                })?;
                *slot = spec.check(value)?;
                Ok(())
            }
        }
    };
}

hydraulic_params! {
    k_m: "k_m", "k_m", "solenoid force gain", ForcePerCurrent, 2.0, [0.01, 100.0], Constructive, false,
        "force of the proportional solenoid per unit spool current";
    d: "d", "d", "pilot diameter", Length, 1.0, [0.1, 5.0], Constructive, false,
        "diameter of the pilot valve (10 mm); also the printed l of the pilot's flow force";
    k_e: "k_e", "k_e", "pilot spring stiffness", Stiffness, 0.0454, [1e-4, 100.0], Constructive, false,
        "elasticity constant of the pilot valve's spring";
    x0: "x0", "x₀", "pilot stroke", Length, 0.07, [0.005, 1.0], Constructive, false,
        "maximal travel of the pilot (0.7 mm); r = x₁/x₀ is clipped to ±1 (the pilot's stop)";
    m: "m", "m", "pilot mass", Mass, 6e-6, [1e-9, 1e-2], Constructive, false,
        "mass of the pilot valve";
    h: "h", "h", "pilot damping", Damping, 0.04, [1e-5, 100.0], Constructive, false,
        "viscous damping of the pilot valve";
    m_s: "m_s", "m_s", "distributor spool mass", Mass, 2e-4, [1e-8, 1.0], Constructive, false,
        "mass of the distributor (main) spool";
    p0: "p0", "p₀", "supply pressure", Pressure, 20.0, [1.0, 400.0], Functional, false,
        "pressure of the supply (the stand's test pressure)";
    dd: "D", "D", "distributor spool diameter", Length, 1.6, [0.2, 10.0], Constructive, false,
        "diameter of the distributor spool (16 mm)";
    phi: "phi", "φ", "orifice angle", Angle, 60.0, [1.0, 89.0], Constructive, false,
        "angle of the triangular metering notch of the distributor";
    d_m: "D_m", "D_m", "motor bore", Length, 6.3, [1.0, 50.0], Constructive, false,
        "piston diameter of the linear hydraulic motor (63 mm); A₁ = πD_m²/4";
    a_m: "a_m", "a_m", "leakage gradient", FlowPerPressure, 0.3, [0.0, 100.0], Constructive, false,
        "leakage flow of the motor per unit chamber pressure above the return pressure";
    b_m: "b_m", "b_m (= H)", "load viscous damping", Damping, 0.3, [0.0, 1000.0], Constructive, false,
        "viscous force per unit load velocity; the H of the load equation";
    v: "V", "V", "chamber volume", Volume, 2500.0, [1.0, 1e6], Constructive, false,
        "internal volume of the motor; the chamber capacitance is V/(2E)";
    mass_load: "M", "M", "load mass", Mass, 0.030, [1e-5, 100.0], Constructive, false,
        "mass of the load and the motor rod";
    e: "E", "E", "oil bulk modulus", Pressure, 14000.0, [100.0, 1e5], Constructive, true,
        "bulk modulus of the oil (≈ 1.4 GPa, mineral oil)";
    c_d: "c_d", "c_d", "discharge coefficient", Dimensionless, 0.62, [0.1, 1.0], Constructive, true,
        "discharge coefficient of the orifices (sharp-edged orifice)";
    k: "k", "k", "distributor spring stiffness", Stiffness, 50.0, [1e-3, 1e5], Constructive, true,
        "centring spring of the distributor spool";
    h_s: "h_s", "h_s", "distributor damping", Damping, 0.2, [1e-5, 1000.0], Constructive, true,
        "viscous damping of the distributor spool";
    c_fu: "c_fu", "c_fu", "Coulomb friction coefficient", Dimensionless, 0.03, [0.0, 0.5], Constructive, true,
        "Coulomb friction of the motor as a fraction of the magnitude of its pressure force";
    rho: "rho", "ρ", "oil density", Density, 8.7e-7, [1e-7, 2e-6], Constructive, true,
        "density of the oil (870 kg/m³)";
    f: "F", "F", "load force", Force, 10.0, [0.0, 1e4], Functional, true,
        "constant resisting force of the load";
    d_rod: "d_rod", "d_rod", "rod diameter", Length, 3.6, [0.0, 49.0], Constructive, true,
        "rod diameter of the motor (36 mm); A₂ = A₁ − πd_rod²/4 (must be below D_m)";
    p_r: "p_r", "p_r", "return pressure", Pressure, 1.0, [0.0, 400.0], Functional, true,
        "pressure on the rod side of the motor and at the leakage outlet";
    p_tank: "p_tank", "p_tank", "tank pressure", Pressure, 0.0, [0.0, 400.0], Functional, true,
        "pressure the chamber drains to when the distributor opens backwards (y < 0)";
    v_eps: "v_eps", "v_ε", "friction regularisation velocity", Velocity, 0.01, [1e-6, 10.0], Functional, true,
        "velocity scale of the smooth Coulomb friction tanh(ż/v_ε) (0.1 mm/s)";
}

impl HydraulicParams {
    /// Check every value against its range, then the cross-constraints `d_rod < D_m` (positive
    /// rod-side area) and `p_tank < p0`, `p_r < p0`. Errors name the parameter and range.
    pub fn validate(&self) -> Result<()> {
        for (spec, value) in SPECS.iter().zip(self.values()) {
            spec.check(value)?;
        }
        if self.d_rod > 0.99 * self.d_m {
            return Err(Error::Invalid {
                what: format!(
                    "d_rod = {} and D_m = {} conflict: the rod must be thinner than the bore, \
                     d_rod ≤ 0.99·D_m = {} (lower d_rod or raise D_m)",
                    short(self.d_rod),
                    short(self.d_m),
                    short(0.99 * self.d_m)
                ),
            });
        }
        crate::error::in_range("p_tank", self.p_tank, 0.0, self.p0)?;
        crate::error::in_range("p_r", self.p_r, 0.0, self.p0)?;
        Ok(())
    }

    /// Piston area A₁ = πD_m²/4 (cm²).
    pub fn area_piston(&self) -> f64 {
        PI * self.d_m * self.d_m / 4.0
    }

    /// Rod-side annulus area A₂ = A₁ − πd_rod²/4 (cm²).
    pub fn area_rod_side(&self) -> f64 {
        self.area_piston() - PI * self.d_rod * self.d_rod / 4.0
    }
}
