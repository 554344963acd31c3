//! `package-fmu`: the build step that turns the compiled shared library into `fmu/Chassis.fmu`.
//!
//! 1. Generates `modelDescription.xml` and the variable reference from the variable table
//!    (the only place a variable is declared) and writes them to `modelDescription/` and
//!    `docs/variables.md`, so a stale committed copy shows in `git diff` and in the tests.
//!    It writes the preset vehicle files and their schema into `resources/vehicles/` too
//!    (`fmu_package`).
//! 2. Zips the FMU: `modelDescription.xml`, `binaries/linux64/Chassis.so`, `resources/`
//!    (vehicle data files) and `documentation/index.html`.
//!
//! Usage: `package-fmu [--lib PATH] [--out PATH] [--no-write-sources]`
//! (defaults: the release `libchassis.so` of this workspace, `fmu/Chassis.fmu`).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

const MODEL_IDENTIFIER: &str = "Chassis";

struct Options {
    lib: PathBuf,
    out: PathBuf,
    write_sources: bool,
}

fn project_root() -> PathBuf {
    // crates/package -> project root
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn parse_args() -> Result<Options, String> {
    let root = project_root();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let mut opts = Options {
        lib: target.join("release").join("libchassis.so"),
        out: root.join("fmu").join(format!("{MODEL_IDENTIFIER}.fmu")),
        write_sources: true,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--lib" => opts.lib = args.next().ok_or("--lib needs a path")?.into(),
            "--out" => opts.out = args.next().ok_or("--out needs a path")?.into(),
            "--no-write-sources" => opts.write_sources = false,
            other => {
                return Err(format!(
                "unknown argument '{other}' (allowed: --lib PATH, --out PATH, --no-write-sources)"
            ))
            }
        }
    }
    Ok(opts)
}

/// Every file below `dir`, as (path relative to `dir` with '/' separators, absolute path), sorted.
fn files_below(dir: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = fs::read_dir(&d).map_err(|e| format!("cannot read {}: {e}", d.display()))?;
        for entry in entries {
            let path = entry
                .map_err(|e| format!("cannot read {}: {e}", d.display()))?
                .path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path
                    .strip_prefix(dir)
                    .map_err(|e| e.to_string())?
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect::<Vec<_>>()
                    .join("/");
                found.push((rel, path));
            }
        }
    }
    found.sort();
    Ok(found)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `documentation/index.html`: the generated variable reference, wrapped in a page.
fn documentation_html(reference_md: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Chassis FMU</title></head>\n<body>\n<h1>Chassis.fmu</h1>\n<p>{}</p>\n<p>Full documentation: the project's <code>docs/</code> folder. The variable reference below is generated from the variable table.</p>\n<pre>\n{}\n</pre>\n</body></html>\n",
        html_escape(chassis::DESCRIPTION),
        html_escape(reference_md)
    )
}

fn run(opts: &Options) -> Result<(), String> {
    let root = project_root();
    let xml = chassis::model_description_xml();
    let reference = chassis::variable_reference_markdown();
    if opts.write_sources {
        let md_dir = root.join("modelDescription");
        fs::create_dir_all(&md_dir).map_err(|e| e.to_string())?;
        fs::write(md_dir.join("modelDescription.xml"), &xml).map_err(|e| e.to_string())?;
        fs::create_dir_all(root.join("docs")).map_err(|e| e.to_string())?;
        fs::write(root.join("docs").join("variables.md"), &reference).map_err(|e| e.to_string())?;
        // Before `resources/` is zipped, so the FMU carries them.
        fmu_package::write_vehicle_files(&root.join("resources").join("vehicles"))?;
    }
    let lib = fs::read(&opts.lib).map_err(|e| {
        format!("cannot read the shared library {}: {e} (build it first: cargo build --release -p chassis)", opts.lib.display())
    })?;
    if let Some(parent) = opts.out.parent() {
        fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    let file = fs::File::create(&opts.out)
        .map_err(|e| format!("cannot create {}: {e}", opts.out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let deflate = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8], perm: u32| -> Result<(), String> {
        zip.start_file(name, deflate.unix_permissions(perm))
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", xml.as_bytes(), 0o644)?;
    add(
        &format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
        &lib,
        0o755,
    )?;
    add(
        "documentation/index.html",
        documentation_html(&reference).as_bytes(),
        0o644,
    )?;
    let resources = root.join("resources");
    let mut n_resources = 0;
    for (rel, path) in files_below(&resources)? {
        let bytes = fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        add(&format!("resources/{rel}"), &bytes, 0o644)?;
        n_resources += 1;
    }
    if n_resources == 0 {
        // FMI 2.0 lists resources/ as a folder of the archive; keep it present.
        zip.add_directory("resources/", deflate)
            .map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    println!(
        "wrote {} ({} resource files, {} variables)",
        opts.out.display(),
        n_resources,
        chassis::variable_count()
    );
    Ok(())
}

fn main() -> ExitCode {
    match parse_args().and_then(|o| run(&o)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
