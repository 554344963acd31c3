//! `fmu_package`: the generated vehicle data, written at build time rather than carried in
//! the FMU's library: the vehicle file of each preset (`resources/vehicles/<preset>.json`)
//! and the JSON Schema of vehicle files (`resources/vehicles/vehicle.schema.json`), both
//! from the variable table and written with serde_json. `package-fmu` writes them before it
//! zips `resources/`; `crates/package/tests/vehicle_files.rs` fails when the committed copies
//! are stale.

use chassis::setup::{is_file_key, is_preset_key, is_settable_parameter, Configurable};
use chassis::Chassis;
use fmi2::model::{InstantiateContext, Model};
use fmi2::variable::{Accessor, EnumType, Value, Variable};
use serde_json::{json, Map, Value as Json};
use std::path::Path;
use vehicle::presets::Preset;

/// The item name of value `k` of `ty`.
fn item_name(ty: &EnumType, k: i32) -> Option<&'static str> {
    ty.items
        .iter()
        .find(|(x, _, _)| *x == k)
        .map(|(_, n, _)| *n)
}

/// Pretty JSON, two-space indent, keys in table order, one final newline.
fn pretty(map: Map<String, Json>) -> String {
    let mut text = serde_json::to_string_pretty(&Json::Object(map)).expect("JSON of plain values");
    text.push('\n');
    text
}

/// The vehicle file of a preset: every vehicle parameter (the keys a file can set) with the
/// preset's value, after a `$comment` naming it.
pub fn preset_file(preset: Preset) -> String {
    let mut m = Chassis::new(&InstantiateContext {
        instance_name: String::new(),
        resource_dir: None,
    });
    *m.params_mut() = preset.params();
    let mut file = Map::new();
    file.insert(
        "$comment".into(),
        json!(format!(
            "Chassis.fmu vehicle file: {} (vehicle.preset = {}); keys are FMI parameter names, see docs/parameters.md",
            preset.description(),
            preset.name()
        )),
    );
    for v in Chassis::variables()
        .iter()
        .filter(|v| is_settable_parameter(v) && is_preset_key(v.name))
    {
        let value = match (&v.accessor, v.accessor.read(&m)) {
            (Accessor::Enumeration { ty, .. }, Value::Integer(k)) => json!(item_name(ty, k)),
            (_, Value::Real(x)) => json!(x),
            (_, Value::Integer(x)) => json!(x),
            (_, Value::Boolean(b)) => json!(b),
            (_, Value::String(s)) => json!(s),
        };
        file.insert(v.name.into(), value);
    }
    pretty(file)
}

/// The schema of row `v`: type, range or items, and the description with the unit.
fn property(v: &Variable<Chassis>) -> Json {
    let mut p = Map::new();
    let range = |kind: &str, p: &mut Map<String, Json>| {
        p.insert("type".into(), json!(kind));
        if let Some(lo) = v.min {
            p.insert("minimum".into(), json!(lo));
        }
        if let Some(hi) = v.max {
            p.insert("maximum".into(), json!(hi));
        }
    };
    match &v.accessor {
        Accessor::Real { .. } => range("number", &mut p),
        Accessor::Integer { .. } => range("integer", &mut p),
        Accessor::Enumeration { ty, .. } => {
            let items: Vec<&str> = ty.items.iter().map(|(_, n, _)| *n).collect();
            p.insert("enum".into(), json!(items));
        }
        Accessor::Boolean { .. } => {
            p.insert("type".into(), json!("boolean"));
        }
        Accessor::String { .. } => {
            p.insert("type".into(), json!("string"));
        }
    }
    let unit = v.unit.map_or(String::new(), |u| format!(" [{u}]"));
    p.insert(
        "description".into(),
        json!(format!("{}{unit}", v.description)),
    );
    Json::Object(p)
}

/// JSON Schema (draft 07) of the vehicle files: one property per key a file may set, with
/// its type, range or items, unit and description, so editors can check files.
pub fn json_schema() -> String {
    let mut props = Map::new();
    let presets: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
    props.insert(
        "vehicle.preset".into(),
        json!({
            "enum": presets,
            "description": "preset the file builds on (unless vehicle.preset is set through FMI)"
        }),
    );
    for v in Chassis::variables()
        .iter()
        .filter(|v| is_settable_parameter(v) && is_file_key(v.name))
    {
        props.insert(v.name.into(), property(v));
    }
    let mut schema = Map::new();
    schema.insert(
        "$schema".into(),
        json!("http://json-schema.org/draft-07/schema#"),
    );
    schema.insert("title".into(), json!("Chassis.fmu vehicle file"));
    schema.insert(
        "description".into(),
        json!(
            "Keys are FMI parameter names (docs/parameters.md); keys starting with $ are comments"
        ),
    );
    schema.insert("type".into(), json!("object"));
    schema.insert("patternProperties".into(), json!({ "^\\$": {} }));
    schema.insert("additionalProperties".into(), json!(false));
    schema.insert("properties".into(), Json::Object(props));
    pretty(schema)
}

/// The generated files of `dir` (`resources/vehicles`), as (file name, text).
pub fn vehicle_files() -> Vec<(String, String)> {
    let mut files: Vec<(String, String)> = Preset::ALL
        .iter()
        .map(|p| (format!("{}.json", p.name()), preset_file(*p)))
        .collect();
    files.push(("vehicle.schema.json".into(), json_schema()));
    files
}

/// Writes the generated files into `dir`.
pub fn write_vehicle_files(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for (name, text) in vehicle_files() {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    Ok(())
}
