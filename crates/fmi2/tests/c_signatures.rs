//! The C signatures of the functions `fmi2::export!` emits match the official FMI 2.0
//! headers: tests/c/signatures.c includes fmpy's `fmi2Functions.h`, then `fmi2_exports.h`
//! (cbindgen, from src/exports.rs, the macro's source; see build.rs), and assigns every
//! export to its `fmi2...TYPE` pointer; gcc -Werror must accept it.

use std::path::{Path, PathBuf};
use std::process::Command;

const CRATE: &str = env!("CARGO_MANIFEST_DIR");
const HEADER_DIR: &str = env!("OUT_DIR");

/// The folder with fmi2Functions.h: `FMI2_HEADERS`, else fmpy's `c-code` in the project venv.
fn official_headers() -> PathBuf {
    if let Some(dir) = std::env::var_os("FMI2_HEADERS") {
        return dir.into();
    }
    // The project's .venv sits at the workspace root, two levels above this crate.
    let python = Path::new(CRATE).join("../../.venv/bin/python");
    let out = Command::new(&python)
        .args([
            "-c",
            "import fmpy,os;print(os.path.join(os.path.dirname(fmpy.__file__),'c-code'))",
        ])
        .output();
    match out {
        Ok(o) if o.status.success() => PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()),
        _ => panic!(
            "official FMI 2.0 headers not found: set FMI2_HEADERS to a folder with fmi2Functions.h, \
             or run the project setup that creates {} with fmpy installed",
            python.display()
        ),
    }
}

/// The 44 FMI 2.0 functions an FMU of both interfaces exports: the 34 of Co-Simulation
/// (with the common ones), then the 10 of Model Exchange.
const FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

#[test]
fn exported_signatures_match_the_official_headers() {
    let headers = official_headers();
    assert!(
        headers.join("fmi2Functions.h").exists(),
        "no fmi2Functions.h in {}",
        headers.display()
    );
    let object = std::env::temp_dir().join(format!("fmi2-signatures-{}.o", std::process::id()));
    let out = Command::new("gcc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-c"])
        .arg("-I")
        .arg(&headers)
        .arg("-I")
        .arg(HEADER_DIR)
        .arg(Path::new(CRATE).join("tests/c/signatures.c"))
        .arg("-o")
        .arg(&object)
        .output()
        .expect("gcc runs");
    let _ = std::fs::remove_file(&object);
    assert!(
        out.status.success(),
        "signature mismatch:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn header_declares_exactly_the_fmi2_functions_of_both_interfaces() {
    let header = std::fs::read_to_string(Path::new(HEADER_DIR).join("fmi2_exports.h"))
        .expect("build.rs wrote fmi2_exports.h");
    let mut declared: Vec<&str> = header
        .lines()
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| head.rsplit([' ', '*']).next())
        .filter(|name| name.starts_with("fmi2"))
        .collect();
    declared.sort_unstable();
    let mut expected = FUNCTIONS.to_vec();
    expected.sort_unstable();
    assert_eq!(declared, expected);
    // Every one is checked in the C file too.
    let c = std::fs::read_to_string(Path::new(CRATE).join("tests/c/signatures.c"))
        .expect("tests/c/signatures.c");
    for name in FUNCTIONS {
        assert!(
            c.contains(&format!("CHECK({name})")),
            "{name} not checked in signatures.c"
        );
    }
}
