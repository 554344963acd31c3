//! `package-fmu`: the build step that turns the compiled shared library into `fmu/Chassis.fmu`.
//!
//! 1. Generates `modelDescription.xml` and the variable reference from the variable table
//!    (the only place a variable is declared) and writes them to `modelDescription/` and
//!    `docs/variables.md`, so a stale committed copy shows in `git diff` and in the tests.
//! 2. Zips the FMU with `fmi2_package`: `modelDescription.xml`, `binaries/<platform>/`,
//!    `resources/` (vehicle data files) and `documentation/index.html`.
//!
//! Usage: `package-fmu [--lib PATH] [--binary TRIPLE=PATH]... [--resources DIR] [--out PATH]
//! [--no-write-sources]` (defaults: the release `libchassis.so` of this workspace, the
//! project's `resources/`, `fmu/Chassis.fmu`).

use chassis::Chassis;
use fmi2::model::Model;
use fmi2_package::{Args, Error, Platform};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const NO_WRITE_SOURCES: &str = "--no-write-sources";

fn project_root() -> PathBuf {
    // crates/package -> project root
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn run() -> Result<(), Error> {
    let root = project_root();
    let mut args = Args::parse(std::env::args().skip(1), &[NO_WRITE_SOURCES])?;
    if args.binaries.is_empty() {
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        let lib = target.join("release").join("libchassis.so");
        if !lib.exists() {
            return Err(Error(format!(
                "no shared library at {} (build it first: cargo build --release -p chassis, or pass --lib PATH)",
                lib.display()
            )));
        }
        args.binaries.push((Platform::host()?, lib));
    }
    args.resources.get_or_insert_with(|| root.join("resources"));
    if !args.has(NO_WRITE_SOURCES) {
        let io = |e: std::io::Error| Error(e.to_string());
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
    }
    let out = root
        .join("fmu")
        .join(format!("{}.fmu", Chassis::MODEL_IDENTIFIER));
    args.package::<Chassis>(Some(&out))?;
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-fmu: error: {e}");
            ExitCode::from(2)
        }
    }
}
