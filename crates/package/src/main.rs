//! `package-fmu`: the build step that turns the compiled shared library into `fmu/Chassis.fmu`.
//!
//! 1. Generates `modelDescription.xml` and the variable reference from the variable table
//!    (the only place a variable is declared) and writes them to `modelDescription/` and
//!    `docs/variables.md`, so a stale committed copy shows in `git diff` and in the tests.
//!    It writes the preset vehicle files and their schema into `resources/vehicles/` too
//!    (`fmu_package`).
//! 2. Zips the FMU with `fmi2_package`: `modelDescription.xml`, `binaries/<platform>/`,
//!    `resources/` (vehicle data files) and `documentation/index.html`.
//!
//! Usage: `package-fmu [--lib PATH] [--binary TRIPLE=PATH]... [--resources DIR] [--out PATH]
//! [--no-write-sources | --generate-only]` (defaults: the release `libchassis.so` of this
//! workspace, the project's `resources/`, `fmu/Chassis.fmu`). `--generate-only` writes the
//! generated sources of step 1 and packages nothing (tools/generate).

use chassis::Chassis;
use fmi2::model::Model;
use fmi2_package::{Args, Error};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const NO_WRITE_SOURCES: &str = "--no-write-sources";
/// Writes the generated sources and stops (tools/generate).
const GENERATE_ONLY: &str = "--generate-only";

fn project_root() -> PathBuf {
    // crates/package -> project root
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Exit code when the library embeds the GUID of an older modelDescription.xml: build it
/// again (tools/build-fmu does) and package again.
const STALE_GUID: u8 = 3;

fn run() -> Result<(), (Error, u8)> {
    let fail = |e: Error| (e, 2);
    let root = project_root();
    let mut args =
        Args::parse(std::env::args().skip(1), &[NO_WRITE_SOURCES, GENERATE_ONLY]).map_err(fail)?;
    if args.has(NO_WRITE_SOURCES) && args.has(GENERATE_ONLY) {
        return Err(fail(Error(format!(
            "{GENERATE_ONLY} and {NO_WRITE_SOURCES} exclude each other"
        ))));
    }
    if !args.has(NO_WRITE_SOURCES) {
        let io = |e: std::io::Error| fail(Error(e.to_string()));
        let md_dir = root.join("modelDescription");
        fs::create_dir_all(&md_dir).map_err(io)?;
        fs::write(
            md_dir.join("modelDescription.xml"),
            chassis::model_description_xml(),
        )
        .map_err(io)?;
        fs::create_dir_all(root.join("docs")).map_err(io)?;
        fs::write(
            root.join("docs").join("variables.md"),
            chassis::variable_reference_markdown(),
        )
        .map_err(io)?;
        // Before `resources/` is zipped, so the FMU carries them.
        fmu_package::write_vehicle_files(&root.join("resources").join("vehicles"))
            .map_err(|e| fail(Error(e)))?;
    }
    if args.has(GENERATE_ONLY) {
        return Ok(());
    }
    args.or_release_library(&root, "chassis", "chassis")
        .map_err(fail)?;
    args.resources.get_or_insert_with(|| root.join("resources"));
    if let Some(e) = fmi2_package::stale_guid::<Chassis>() {
        let why = if args.has(NO_WRITE_SOURCES) {
            "the committed modelDescription.xml is stale: run tools/build-fmu without --no-write-sources"
        } else {
            "modelDescription.xml was regenerated: build the library again, then package"
        };
        return Err((Error(format!("{e} ({why})")), STALE_GUID));
    }
    let out = root
        .join("fmu")
        .join(format!("{}.fmu", Chassis::MODEL_IDENTIFIER));
    args.package::<Chassis>(Some(&out)).map_err(fail)?;
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err((e, code)) => {
            eprintln!("package-fmu: error: {e}");
            ExitCode::from(code)
        }
    }
}
