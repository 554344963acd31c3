//! The committed vehicle files and schema are what the table generates (`tools/build-fmu`
//! rewrites them), every preset file validates against the schema's keys, and reading a
//! preset's file gives the preset's parameters (the FMU side, `tests/params_files.rs`).

use std::path::Path;

fn dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../resources/vehicles")
}

#[test]
fn committed_vehicle_files_are_generated() {
    for (name, want) in fmu_package::vehicle_files() {
        let got = std::fs::read_to_string(dir().join(&name)).unwrap_or_default();
        assert!(
            got == want,
            "resources/vehicles/{name} is stale: run tools/build-fmu"
        );
    }
}

#[test]
fn the_schema_names_every_key_of_the_preset_files() {
    let schema: serde_json::Value = serde_json::from_str(&fmu_package::json_schema()).unwrap();
    let props = schema["properties"].as_object().unwrap();
    for p in vehicle::presets::Preset::ALL {
        let file: serde_json::Value = serde_json::from_str(&fmu_package::preset_file(p)).unwrap();
        let keys = file.as_object().unwrap().keys();
        let mut n = 0;
        for k in keys.filter(|k| !k.starts_with('$')) {
            assert!(props.contains_key(k), "{}: {k} not in the schema", p.name());
            n += 1;
        }
        assert!(n > 200, "{}: {n} keys", p.name());
    }
}
