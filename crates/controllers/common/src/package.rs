//! The package step of a controller FMU, run by its `package-<lib>` binary (each binary
//! links only its own model: the models' exported C symbols have the same names):
//! `package-<lib> [fmi2_package arguments] [--no-write-sources]` writes `fmu/<Id>.fmu` with
//! `fmi2_package` (default library: `lib<lib>.so` of the workspace's release build; default
//! resources: the crate's `resources/`, when it has one) and the committed copies,
//! `modelDescription/<Id>.xml` and `docs/variables-<id>.md`, as Chassis's package step does.

use fmi2::model::Model;
use fmi2_package::{Args, Error};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const NO_WRITE_SOURCES: &str = "--no-write-sources";

fn root() -> PathBuf {
    // crates/controllers/common -> project root
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

fn run<M: Model>(lib: &str, crate_dir: &str) -> Result<(), Error> {
    let root = root();
    let mut args = Args::parse(std::env::args().skip(1), &[NO_WRITE_SOURCES])?;
    args.or_release_library(&root, lib, &format!("{lib}-fmu"))?;
    let resources = root.join(crate_dir).join("resources");
    if args.resources.is_none() && resources.is_dir() {
        args.resources = Some(resources);
    }
    if !args.has(NO_WRITE_SOURCES) {
        let io = |e: std::io::Error| Error(e.to_string());
        let md = root.join("modelDescription");
        fs::create_dir_all(&md).map_err(io)?;
        fs::write(
            md.join(format!("{}.xml", M::MODEL_IDENTIFIER)),
            fmi2::model_description::<M>(),
        )
        .map_err(io)?;
        let page = root.join("docs").join(format!(
            "variables-{}.md",
            M::MODEL_IDENTIFIER.to_lowercase()
        ));
        fs::write(page, fmi2::reference_markdown::<M>()).map_err(io)?;
    }
    let out = root
        .join("fmu")
        .join(format!("{}.fmu", M::MODEL_IDENTIFIER));
    args.package::<M>(Some(&out))?;
    Ok(())
}

/// The `main` of a controller's package binary: `lib` is the library's name
/// (`lib<lib>.so`), `crate_dir` the crate's folder from the workspace root.
pub fn main<M: Model>(lib: &str, crate_dir: &str) -> ExitCode {
    match run::<M>(lib, crate_dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-{lib}: error: {e}");
            ExitCode::from(2)
        }
    }
}
