//! The daN–cm–s ↔ SI conversion: every factor derived independently from 1 daN = 10 N and
//! 1 cm = 10⁻² m, conversions exact to rounding, round trips within 1 ulp.

use servodyn::params::{ParamSet, ParamSpec, Quantity, UnitSystem};
use std::collections::BTreeMap;

/// Dimension of each quantity as powers of (force, length) in the daN–cm–s system; time,
/// current and angle convert with factor 1. Mass daN·s²/cm = force¹·length⁻¹, etc.
fn dimension(q: Quantity) -> (i32, i32) {
    match q {
        Quantity::Dimensionless
        | Quantity::Gain
        | Quantity::Time
        | Quantity::Current
        | Quantity::Angle => (0, 0),
        Quantity::Length | Quantity::Velocity | Quantity::Acceleration => (0, 1),
        Quantity::Area => (0, 2),
        Quantity::Volume | Quantity::Flow => (0, 3),
        Quantity::Mass | Quantity::Damping | Quantity::Stiffness => (1, -1),
        Quantity::Force | Quantity::ForcePerCurrent => (1, 0),
        Quantity::Pressure => (1, -2),
        Quantity::FlowPerPressure => (-1, 5),
        Quantity::Density => (1, -4),
    }
}

#[test]
fn every_factor_is_the_correctly_rounded_power_of_ten() {
    for q in Quantity::ALL {
        let (force, length) = dimension(q);
        let exponent = force - 2 * length; // 10 N per daN, 10⁻² m per cm
                                           // Parsing "1e<k>" gives the correctly rounded double of 10^k: the exact reference.
        let exact: f64 = format!("1e{exponent}").parse().expect("literal");
        assert_eq!(q.si_factor(), exact, "{q:?}");
    }
}

#[test]
fn worked_examples_are_exact() {
    let si = UnitSystem::Si;
    assert_eq!(si.from_internal(Quantity::Mass, 1.0), 1000.0); // 1 daN·s²/cm = 1000 kg
    assert_eq!(si.from_internal(Quantity::Pressure, 1.0), 1e5); // 1 daN/cm² = 1 bar
    assert_eq!(si.from_internal(Quantity::Force, 1.0), 10.0);
    assert_eq!(si.from_internal(Quantity::Damping, 1.3), 1300.0);
    assert_eq!(si.to_internal(Quantity::Mass, 100.0), 0.1);
    assert_eq!(si.to_internal(Quantity::Pressure, 6e5), 6.0);
    assert_eq!(si.unit(Quantity::Mass), "kg");
    assert_eq!(
        UnitSystem::Dancms.unit(Quantity::FlowPerPressure),
        "cm⁵/(daN·s)"
    );
    // Factors below 1 are not representable; the result is the correctly rounded product.
    assert_eq!(si.from_internal(Quantity::Area, 60.0), 60.0 * 1e-4);
    assert!((si.from_internal(Quantity::Volume, 500.0) - 5e-4).abs() <= f64::EPSILON * 5e-4);
}

#[test]
fn round_trips_within_one_ulp() {
    // Multiply then divide by the same factor: two roundings, each ≤ ½ ulp, so ≤ 1 ulp overall.
    let samples = [
        1.0, 0.1, 0.45, 1.3, 60.0, 500.0, 1.4, 6.0, 1e-7, 123456.789, -2.5,
    ];
    for q in Quantity::ALL {
        for unit in [UnitSystem::Si, UnitSystem::Dancms] {
            for x in samples {
                let back = unit.to_internal(q, unit.from_internal(q, x));
                assert!(
                    (back - x).abs() <= f64::EPSILON * x.abs(),
                    "{q:?} {unit:?} {x} -> {back}"
                );
            }
        }
    }
    // The internal system is the identity.
    for q in Quantity::ALL {
        assert_eq!(UnitSystem::Dancms.from_internal(q, 0.45), 0.45);
    }
}

const SPECS: [ParamSpec; 1] = [ParamSpec {
    key: "m",
    symbol: "m",
    name: "mass",
    quantity: Quantity::Mass,
    default: 0.1,
    min: 0.1,
    max: 0.6,
    description: "test mass",
    kind: servodyn::params::ParamKind::Constructive,
    assumed: false,
}];

#[test]
fn param_set_takes_defaults_and_checks_values() {
    let set = ParamSet::defaults(&SPECS);
    assert_eq!(set.get("m"), Ok(0.1));
    assert!(set.get("x").is_err());
    let mut given = BTreeMap::new();
    given.insert("m".to_string(), 0.3);
    assert_eq!(
        ParamSet::from_values("lpm", &SPECS, &given)
            .unwrap()
            .get("m"),
        Ok(0.3)
    );
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 0.7] {
        given.insert("m".to_string(), bad);
        let msg = ParamSet::from_values("lpm", &SPECS, &given)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("lpm.m"), "{msg}");
        if bad.is_finite() {
            assert!(
                msg.contains("[0.1, 0.6]") && msg.contains(&bad.to_string()),
                "{msg}"
            );
        }
    }
    let mut unknown = BTreeMap::new();
    unknown.insert("mass".to_string(), 0.3);
    let msg = ParamSet::from_values("lpm", &SPECS, &unknown)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("\"mass\"") && msg.contains("allowed: m"),
        "{msg}"
    );
}
