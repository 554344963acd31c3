//! Precedence of preset, vehicle file and single FMI values (docs/parameters.md): a value
//! set through FMI overrides file, preset and default, whatever the value (its start value
//! included); in Initialization Mode every value already reads what the model will use.

mod common;

use common::*;
use fmi2::types::fmi2Status::*;
use vehicle::estimate::allen;
use vehicle::presets::Preset;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// The whole parameter set of an instance, as text per parameter.
fn all_parameters(f: &Fmu) -> Vec<(String, String)> {
    parameters()
        .map(|v| (v.name.to_owned(), f.text(v)))
        .collect()
}

#[test]
fn preset_only_gives_the_preset_and_its_calculated_parameters() {
    let f = Fmu::new();
    assert_eq!(f.preset("truck"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("vehicle.mass"), 2985.0);
    assert_eq!(f.real("susp.front.springRate"), 86_920.0);
    assert_eq!(
        f.int("tyre.front.law"),
        enum_value("tyre.front.law", "burckhardt")
    );
    assert_eq!(
        f.int("susp.rear.spring.kind"),
        enum_value("susp.rear.spring.kind", "air")
    );
    let g = f.real("vehicle.gravity");
    let loads = f.real("axle.front.staticLoad") + f.real("axle.rear.staticLoad");
    assert!(rel(loads, 2985.0 * g) < 1e-12);
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
}

#[test]
fn file_only_gives_the_file_values() {
    let f = Fmu::new();
    assert_eq!(f.set_str("vehicle.file", "vehicles/smallSuv.json"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    let want = Preset::SmallSuv.params();
    assert_eq!(f.real("vehicle.mass"), want.vehicle.mass);
    assert_eq!(f.real("vehicle.wheelbase"), want.vehicle.wheelbase);
    assert_eq!(f.real("body.Ixx"), want.body.ixx);
    assert_eq!(
        f.int("susp.rear.kind"),
        enum_value("susp.rear.kind", "solidAxle")
    );
    // The preset selector itself stays at its start value: the file gave the values.
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "passengerCar")
    );
    assert!(rel(f.real("vehicle.rollDivergenceTime"), 0.307) < 0.01);
}

#[test]
fn file_plus_one_start_value_the_start_value_wins() {
    let f = Fmu::new();
    assert_eq!(f.set_str("vehicle.file", "vehicles/mediumSuv.json"), fmi2OK);
    assert_eq!(f.set_real("vehicle.mass", 2200.0), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    let want = Preset::MediumSuv.params();
    assert_eq!(f.real("vehicle.mass"), 2200.0);
    assert_eq!(f.real("vehicle.wheelbase"), want.vehicle.wheelbase);
    assert_eq!(f.real("susp.front.antiRollBar"), want.susp[0].anti_roll_bar);
}

#[test]
fn all_xml_start_values_written_back_plus_a_preset_keeps_every_value_written() {
    // Start values as an importer reads them from the XML: a fresh instance's parameters.
    let start = all_parameters(&Fmu::new());
    let f = Fmu::new();
    for v in parameters() {
        let (_, text) = start.iter().find(|(n, _)| n == v.name).expect("listed");
        let s = match &v.accessor {
            fmi2::variable::Accessor::Real { .. } => f.set_real(v.name, text.parse().unwrap()),
            fmi2::variable::Accessor::Integer { .. }
            | fmi2::variable::Accessor::Enumeration { .. } => {
                f.set_int(v.name, text.parse().unwrap())
            }
            fmi2::variable::Accessor::Boolean { .. } => f.set_bool(v.name, text == "true"),
            fmi2::variable::Accessor::String { .. } => f.set_str(v.name, text),
        };
        assert_eq!(s, fmi2OK, "{}", v.name);
    }
    assert_eq!(f.preset("mediumSuv"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    // Every parameter was set, so the preset has nothing left to give: what was written is
    // what the model uses (the default car's values, not the medium SUV's).
    let medium = Preset::MediumSuv.params();
    let car = Preset::PassengerCar.params();
    assert_ne!(medium.vehicle.mass, car.vehicle.mass);
    assert_eq!(f.real("vehicle.mass"), car.vehicle.mass);
    assert_eq!(f.real("susp.rear.antiRollBar"), car.susp[1].anti_roll_bar);
    assert_eq!(f.real("steer.ratio"), 16.0);
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "mediumSuv")
    );
}

#[test]
fn a_value_equal_to_its_start_value_overrides_preset_and_file() {
    // susp.front.antiRollBar starts at 20000 (the default car); smallSuv has 11940.
    let start = row("susp.front.antiRollBar");
    let start = match &start.accessor {
        fmi2::variable::Accessor::Real { get, .. } => get(&fresh()),
        _ => unreachable!(),
    };
    assert_eq!(start, 20_000.0);
    let small = Preset::SmallSuv.params().susp[0].anti_roll_bar;
    assert!((small - 11_940.0).abs() < 1.0, "{small}");
    for (how, select) in [("preset", false), ("file", true)] {
        let f = Fmu::new();
        if select {
            assert_eq!(f.set_str("vehicle.file", "vehicles/smallSuv.json"), fmi2OK);
        } else {
            assert_eq!(f.preset("smallSuv"), fmi2OK);
        }
        assert_eq!(f.set_real("susp.front.antiRollBar", 20_000.0), fmi2OK);
        let roll_init = f.real("axle.front.rollStiffness");
        assert_eq!(f.real("susp.front.antiRollBar"), 20_000.0, "{how}, init");
        assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
        assert_eq!(f.real("susp.front.antiRollBar"), 20_000.0, "{how}");
        assert_eq!(f.real("axle.front.rollStiffness"), roll_init, "{how}");
        // The rest is the small SUV's.
        assert_eq!(
            f.real("vehicle.mass"),
            Preset::SmallSuv.params().vehicle.mass,
            "{how}"
        );
    }
}

fn fresh() -> chassis::Chassis {
    use fmi2::model::Model;
    chassis::Chassis::new(&fmi2::model::InstantiateContext {
        instance_name: String::new(),
        resource_dir: None,
    })
}

/// The calculated parameters (and, with them, every parameter) read in Initialization
/// Mode after the selectors are set are those read after fmi2ExitInitializationMode.
#[test]
fn values_read_in_initialization_mode_are_those_after_exit() {
    let calculated: Vec<_> = table()
        .iter()
        .filter(|v| v.causality == fmi2::variable::Causality::CalculatedParameter)
        .collect();
    assert!(calculated.len() > 20);
    let file = temp_file(
        "init",
        r#"{ "vehicle.preset": "truck", "vehicle.mass": 3100, "vehicle.estimateInertia": true }"#,
    );
    let file = file.display().to_string();
    let cases: [(&str, &[(&str, &str)]); 6] = [
        ("passengerCar", &[]),
        ("smallSuv", &[("preset", "smallSuv")]),
        ("mediumSuv", &[("preset", "mediumSuv")]),
        ("truck", &[("preset", "truck")]),
        ("shipped file", &[("file", "vehicles/mediumSuv.json")]),
        (
            "file with preset key and estimate",
            &[("file", file.as_str())],
        ),
    ];
    for (name, sets) in cases {
        let f = Fmu::new();
        for (what, value) in sets {
            let s = match *what {
                "preset" => f.preset(value),
                _ => f.set_str("vehicle.file", value),
            };
            assert_eq!(s, fmi2OK);
        }
        let before: Vec<String> = calculated.iter().map(|v| f.text(v)).collect();
        let params_before = all_parameters(&f);
        assert_eq!(f.exit(), fmi2OK, "{name}: {}", f.errors());
        let after: Vec<String> = calculated.iter().map(|v| f.text(v)).collect();
        for ((v, b), a) in calculated.iter().zip(&before).zip(&after) {
            assert_eq!(b, a, "{name}: {}", v.name);
        }
        assert_eq!(params_before, all_parameters(&f), "{name}");
    }
    // The issue's case: the truck's mass and sprung mass before exit.
    let f = Fmu::new();
    assert_eq!(f.real("vehicle.mass"), 1500.0);
    assert_eq!(f.preset("truck"), fmi2OK);
    assert_eq!(f.real("vehicle.mass"), 2985.0);
    assert_eq!(f.real("vehicle.sprungMass"), 2665.0);
    // Another preset after a get: evaluated again.
    assert_eq!(f.preset("smallSuv"), fmi2OK);
    assert_eq!(
        f.real("vehicle.mass"),
        Preset::SmallSuv.params().vehicle.mass
    );
}

#[test]
fn evaluation_in_initialization_mode_leaves_no_trace_of_an_earlier_selection() {
    // A file naming the truck, read once in Initialization Mode, then removed: the
    // vehicle goes back to the default car, not to the file's preset.
    let path = temp_file("trace", r#"{ "vehicle.preset": "truck" }"#);
    let f = Fmu::new();
    assert_eq!(
        f.set_str("vehicle.file", &path.display().to_string()),
        fmi2OK
    );
    assert_eq!(f.real("vehicle.mass"), 2985.0);
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "truck")
    );
    assert_eq!(f.set_str("vehicle.file", ""), fmi2OK);
    assert_eq!(f.real("vehicle.mass"), 1500.0);
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "passengerCar")
    );
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("vehicle.mass"), 1500.0);
}

#[test]
fn a_get_in_initialization_mode_with_a_missing_file_is_an_error_naming_it() {
    let f = Fmu::new();
    assert_eq!(f.set_str("vehicle.file", "vehicles/nonesuch.json"), fmi2OK);
    let mut x = f64::NAN;
    let vr = row("vehicle.mass").vr;
    let s = unsafe { fmi2::api::fmi2GetReal::<chassis::Chassis>(f.c, &vr, 1, &mut x) };
    assert_eq!(s, fmi2Error);
    let e = f.errors();
    let line = e
        .lines()
        .find(|l| l.starts_with("fmi2GetReal: the values set so far cannot be evaluated: "))
        .unwrap_or_else(|| panic!("{e}"));
    assert!(
        line.contains("vehicle.file \"vehicles/nonesuch.json\"") && line.contains("cannot read"),
        "{line}"
    );
}

#[test]
fn start_value_overrides_a_preset_and_the_file_preset_key_is_a_base() {
    let f = Fmu::new();
    assert_eq!(f.preset("smallSuv"), fmi2OK);
    assert_eq!(f.set_real("steer.ratio", 17.5), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("steer.ratio"), 17.5);
    assert_eq!(
        f.real("vehicle.mass"),
        Preset::SmallSuv.params().vehicle.mass
    );

    // A file may name a preset and change a few values on top of it.
    let path = temp_file(
        "base",
        r#"{ "$comment": "loaded truck", "vehicle.preset": "truck", "vehicle.mass": 3100 }"#,
    );
    let f = Fmu::new();
    assert_eq!(
        f.set_str("vehicle.file", &path.display().to_string()),
        fmi2OK
    );
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("vehicle.mass"), 3100.0);
    assert_eq!(f.real("susp.front.springRate"), 86_920.0);
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "truck")
    );

    // The FMI preset wins over the file's preset key.
    let f = Fmu::new();
    assert_eq!(
        f.set_str("vehicle.file", &path.display().to_string()),
        fmi2OK
    );
    assert_eq!(f.preset("smallSuv"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("vehicle.mass"), 3100.0);
    assert_eq!(
        f.real("vehicle.wheelbase"),
        Preset::SmallSuv.params().vehicle.wheelbase
    );
}

#[test]
fn estimate_inertia_sets_cg_height_and_total_inertias_from_allen_eq18() {
    let f = Fmu::new();
    assert_eq!(f.preset("smallSuv"), fmi2OK);
    assert_eq!(f.set_bool("vehicle.estimateInertia", true), fmi2OK);
    assert_eq!(f.set_real("vehicle.roofHeight", 1.70), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    let p = Preset::SmallSuv.params();
    let track = 0.5 * (p.susp[0].track + p.susp[1].track);
    let est = allen(p.vehicle.wheelbase, track, 1.70, p.vehicle.mass);
    assert!(rel(f.real("vehicle.cgHeight"), 0.39 * 1.70) < 1e-12);
    for (k, name) in ["vehicle.IxxTotal", "vehicle.IyyTotal", "vehicle.IzzTotal"]
        .iter()
        .enumerate()
    {
        assert!(rel(f.real(name), est.total[k]) < 1e-9, "{name}");
    }
    assert!(f.real("body.Ixx") < est.total[0]);

    // A body inertia set through FMI is kept; the others are estimated.
    let f = Fmu::new();
    assert_eq!(f.set_bool("vehicle.estimateInertia", true), fmi2OK);
    assert_eq!(f.set_real("body.Izz", 2500.0), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(f.real("body.Izz"), 2500.0);
    assert!(rel(f.real("vehicle.cgHeight"), 0.39 * 1.41) < 1e-12);
}

#[test]
fn reset_returns_to_the_start_values() {
    let f = Fmu::new();
    assert_eq!(f.preset("truck"), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{}", f.errors());
    assert_eq!(
        unsafe { fmi2::api::fmi2Reset::<chassis::Chassis>(f.c) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2::api::fmi2EnterInitializationMode::<chassis::Chassis>(f.c) },
        fmi2OK
    );
    assert_eq!(f.real("vehicle.mass"), 1500.0);
    assert_eq!(
        f.int("vehicle.preset"),
        enum_value("vehicle.preset", "passengerCar")
    );
}
