//! The parameter set as the variable table declares it: every parameter has a structured
//! name, a one-line description, a Real one a unit (or is dimensionless) and a range that
//! holds its start value and every preset's value; calculated parameters are fixed and
//! calculated.

mod common;

use common::*;
use fmi2::types::fmi2Status::*;
use fmi2::variable::{Accessor, Causality, Initial, Variability};
use vehicle::presets::Preset;

#[test]
fn every_parameter_has_name_description_unit_and_range() {
    let mut problems = Vec::new();
    for v in parameters() {
        let parts: Vec<&str> = v.name.split('.').collect();
        if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
            problems.push(format!("{}: not a structured name", v.name));
        }
        if v.description.is_empty() || v.description.contains('\n') {
            problems.push(format!("{}: needs a one-line description", v.name));
        }
        if let Accessor::Real { .. } = v.accessor {
            if v.min.is_none() || v.max.is_none() {
                problems.push(format!("{}: Real parameter without min/max", v.name));
            }
            if v.unit == Some("rad") && v.display_unit != Some("deg") {
                problems.push(format!("{}: angle without the deg display unit", v.name));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_preset_value_lies_in_the_table_range() {
    for p in Preset::ALL {
        let f = Fmu::new();
        assert_eq!(f.preset(p.name()), fmi2OK);
        assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
        for v in parameters().filter(|v| matches!(v.accessor, Accessor::Real { .. })) {
            let x = f.real(v.name);
            let lo = v.min.unwrap_or(f64::NEG_INFINITY);
            let hi = v.max.unwrap_or(f64::INFINITY);
            assert!(
                x >= lo && x <= hi,
                "{}: {} = {x} outside [{lo}, {hi}]",
                p.name(),
                v.name
            );
        }
    }
}

#[test]
fn calculated_parameters_are_fixed_calculated_and_readable_after_initialisation() {
    let calculated: Vec<_> = table()
        .iter()
        .filter(|v| v.causality == Causality::CalculatedParameter)
        .collect();
    assert!(
        calculated.len() >= 26,
        "{} calculated parameters",
        calculated.len()
    );
    let f = Fmu::new();
    assert_eq!(f.preset("mediumSuv"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    for v in calculated {
        assert_eq!(v.variability, Variability::Fixed, "{}", v.name);
        assert_eq!(v.initial, Some(Initial::Calculated), "{}", v.name);
        assert!(f.real(v.name).is_finite(), "{}", v.name);
    }
    let g = f.real("vehicle.gravity");
    let corners: f64 = ["fl", "fr", "rl", "rr"]
        .iter()
        .map(|c| f.real(&format!("tyre.{c}.FzStatic")))
        .sum();
    assert!((corners / (f.real("vehicle.mass") * g) - 1.0).abs() < 1e-12);
    assert!((f.real("vehicle.frontWeightShare") - 0.509).abs() < 1e-9);
    assert!(f.real("vehicle.understeerGradient") > 0.0);
    let k = f.real("vehicle.understeerGradient");
    let vch = f.real("vehicle.characteristicSpeed");
    assert!((vch * vch * k / f.real("vehicle.wheelbase") - 1.0).abs() < 1e-9);
}
