//! Vehicle files: the shipped files are the presets, every value of a file arrives, and
//! every kind of bad file is rejected at initialisation with fmi2Error and a message that
//! names the file, the key and the allowed range.
//!
//! `CHASSIS_WRITE_VEHICLE_FILES=1 cargo test -p chassis --test params_files` rewrites
//! `resources/vehicles/*.json` and the schema (then run again: the other tests read them).

mod common;

use chassis::setup::preset_file;
use chassis::vehicle_file::{parse, Value};
use chassis::Chassis;
use common::*;
use fmi2::types::fmi2Status::*;
use vehicle::presets::Preset;

fn shipped(p: Preset) -> std::path::PathBuf {
    resources()
        .join("vehicles")
        .join(format!("{}.json", p.name()))
}

/// Asserts the committed file at `path` is `want` (writes it first on request).
fn assert_generated(path: &std::path::Path, want: &str) {
    if std::env::var_os("CHASSIS_WRITE_VEHICLE_FILES").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, want).unwrap();
    }
    let got = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        got == want,
        "{} is stale: rerun with CHASSIS_WRITE_VEHICLE_FILES=1",
        path.display()
    );
}

#[test]
fn shipped_vehicle_files_are_the_presets() {
    for p in Preset::ALL {
        assert_generated(&shipped(p), &preset_file::<Chassis>(p));
    }
}

#[test]
fn shipped_json_schema_is_the_table() {
    let want = chassis::setup::json_schema::<Chassis>();
    assert_generated(
        &resources().join("vehicles").join("vehicle.schema.json"),
        &want,
    );
    // It names every key of the shipped files (fmpy's test validates them with jsonschema).
    for p in Preset::ALL {
        for e in parse(&preset_file::<Chassis>(p)).unwrap() {
            if !e.key.starts_with('$') {
                assert!(want.contains(&format!("\"{}\": {{", e.key)), "{}", e.key);
            }
        }
    }
}

#[test]
fn each_shipped_file_gives_the_same_parameters_as_its_preset() {
    for p in Preset::ALL {
        let by_preset = Fmu::new();
        assert_eq!(by_preset.preset(p.name()), fmi2OK);
        assert_eq!(by_preset.exit(), fmi2OK, "{}", by_preset.errors());
        let by_file = Fmu::new();
        let file = format!("vehicles/{}.json", p.name());
        assert_eq!(by_file.set_str("vehicle.file", &file), fmi2OK);
        assert_eq!(by_file.exit(), fmi2OK, "{}", by_file.errors());
        for v in parameters()
            .filter(|v| !v.name.starts_with("vehicle.preset") && v.name != "vehicle.file")
        {
            assert_eq!(
                by_preset.text(v),
                by_file.text(v),
                "{}: {}",
                p.name(),
                v.name
            );
        }
        assert_eq!(by_file.step(0.0, 0.01), fmi2OK);
    }
}

/// Initialises with the file `text` and returns the error log; asserts fmi2Error.
fn rejected(tag: &str, text: &str) -> (String, String) {
    let path = temp_file(tag, text);
    let f = Fmu::new();
    assert_eq!(
        f.set_str("vehicle.file", &path.display().to_string()),
        fmi2OK
    );
    assert_eq!(f.exit(), fmi2Error, "{tag}: accepted");
    let errors = f.errors();
    assert!(
        errors.contains(&path.display().to_string()),
        "{tag}: no path in {errors}"
    );
    (errors, path.display().to_string())
}

#[test]
fn unknown_key_is_rejected_with_file_line_and_key() {
    let (e, _) = rejected(
        "unknown",
        "{\n  \"vehicle.mass\": 1400,\n  \"vehicle.masss\": 1400\n}",
    );
    assert!(
        e.contains("line 3, key \"vehicle.masss\": unknown key"),
        "{e}"
    );
}

#[test]
fn wrong_types_are_rejected_per_key() {
    let (e, _) = rejected(
        "types",
        r#"{"vehicle.mass": "1500", "susp.rear.kind": 2, "susp.rear.air.levelling": 1,
            "susp.front.spring.tablePoints": 2.5}"#,
    );
    assert!(
        e.contains("key \"vehicle.mass\": \"1500\" is not a number (Real)"),
        "{e}"
    );
    assert!(
        e.contains(
            "key \"susp.rear.kind\": 2 is not one of \"independent\", \"solidAxle\" (a string)"
        ),
        "{e}"
    );
    assert!(
        e.contains("key \"susp.rear.air.levelling\": 1 is not true or false"),
        "{e}"
    );
    assert!(
        e.contains("key \"susp.front.spring.tablePoints\": 2.5 is not an integer"),
        "{e}"
    );
}

#[test]
fn out_of_range_values_are_rejected_with_the_table_range() {
    let (e, _) = rejected(
        "range",
        r#"{"vehicle.mass": 0.5, "steer.ratio": 120, "tyre.front.law": "slick"}"#,
    );
    assert!(
        e.contains("key \"vehicle.mass\": 0.5 is outside the allowed range [1, 1000000]"),
        "{e}"
    );
    assert!(
        e.contains("key \"steer.ratio\": 120 is outside the allowed range [1, 100]"),
        "{e}"
    );
    assert!(e.contains("key \"tyre.front.law\": \"slick\" is not one of \"magicFormula\", \"burckhardt\", \"linear\""), "{e}");
}

#[test]
fn keys_a_file_cannot_set_are_rejected() {
    let (e, _) = rejected(
        "meta",
        r#"{"vehicle.file": "other.json", "body.roll": 0.1, "solver.step": 0.002}"#,
    );
    assert!(
        e.contains("key \"vehicle.file\": not a vehicle parameter a file can set"),
        "{e}"
    );
    assert!(
        e.contains("key \"body.roll\": not a vehicle parameter a file can set"),
        "{e}"
    );
    assert!(
        e.contains("key \"solver.step\": not a vehicle parameter a file can set"),
        "{e}"
    );
}

#[test]
fn syntax_errors_are_rejected_with_the_line() {
    let (e, _) = rejected(
        "syntax",
        "{\n \"vehicle.mass\": 1500\n \"vehicle.wheelbase\": 2.7\n}",
    );
    assert!(e.contains("line 3: expected ',' or '}'"), "{e}");
    let (e, _) = rejected("nested", "{ \"vehicle.mass\": [1500] }");
    assert!(
        e.contains("nested objects and arrays are not part of the vehicle file format"),
        "{e}"
    );
    let (e, _) = rejected(
        "twice",
        "{ \"vehicle.mass\": 1500,\n \"vehicle.mass\": 1600 }",
    );
    assert!(
        e.contains("line 2: key \"vehicle.mass\" given twice (first on line 1)"),
        "{e}"
    );
}

#[test]
fn missing_file_is_rejected_naming_the_resolved_path() {
    let f = Fmu::new();
    assert_eq!(f.set_str("vehicle.file", "vehicles/noSuchCar.json"), fmi2OK);
    assert_eq!(f.exit(), fmi2Error);
    let e = f.errors();
    let path = resources().join("vehicles/noSuchCar.json");
    assert!(
        e.contains("vehicle.file \"vehicles/noSuchCar.json\""),
        "{e}"
    );
    assert!(
        e.contains(&format!("({}): cannot read", path.display())),
        "{e}"
    );
}

#[test]
fn parser_reads_json_scalars_escapes_and_comments() {
    let e = parse(
        "\u{feff}{ \"a\": -1.5e3, \"b\": \"x\\\"y\\u00e9\", \"c\": true, \"d\": null, \"$c\": 0 }",
    )
    .expect("parses");
    let values: Vec<&Value> = e.iter().map(|e| &e.value).collect();
    assert_eq!(
        values,
        [
            &Value::Number(-1500.0),
            &Value::Str("x\"y\u{e9}".to_owned()),
            &Value::Bool(true),
            &Value::Null,
            &Value::Number(0.0),
        ]
    );
    assert!(parse("{}").expect("empty").is_empty());
    for bad in [
        "",
        "[]",
        "{\"a\": 01}",
        "{\"a\": 1.}",
        "{\"a\": .5}",
        "{\"a\": 1} x",
        "{\"a\": nan}",
    ] {
        assert!(parse(bad).is_err(), "{bad:?} accepted");
    }
}
