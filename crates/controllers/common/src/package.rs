//! The package step of a controller FMU, run by its `package-<id>` binary (each binary
//! links only its own model: the models' exported C symbols have the same names):
//! `package-<id> [--target DIR] [--no-write-sources]` zips `fmu/<Id>.fmu` from the release
//! library (`lib<name>.so` in `DIR/release`, default the workspace's `target/`) with its
//! generated `modelDescription.xml`, `documentation/index.html` and the crate's
//! `resources/`, and writes the committed copies, `modelDescription/<Id>.xml` and
//! `docs/variables-<id>.md`, like Chassis's package step.

use fmi2::model::Model;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

struct Fmu {
    id: &'static str,
    lib: &'static str,
    crate_dir: &'static str,
    description: &'static str,
    xml: String,
    reference: String,
}

fn fmu<M: Model>(lib: &'static str, crate_dir: &'static str) -> Fmu {
    Fmu {
        id: M::MODEL_IDENTIFIER,
        lib,
        crate_dir,
        description: M::DESCRIPTION,
        xml: fmi2::model_description::<M>(),
        reference: fmi2::reference_markdown::<M>(),
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

fn files_below(dir: &Path, rel: &str, out: &mut Vec<(String, PathBuf)>) -> Result<(), String> {
    if !dir.is_dir() {
        return Ok(());
    }
    let mut entries: Vec<_> = fs::read_dir(dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let r = if rel.is_empty() {
            name
        } else {
            format!("{rel}/{name}")
        };
        if path.is_dir() {
            files_below(&path, &r, out)?;
        } else {
            out.push((r, path));
        }
    }
    Ok(())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn package(f: &Fmu, target: &Path, write_sources: bool) -> Result<(), String> {
    let root = root();
    if write_sources {
        let md = root.join("modelDescription");
        fs::create_dir_all(&md).map_err(|e| e.to_string())?;
        fs::write(md.join(format!("{}.xml", f.id)), &f.xml).map_err(|e| e.to_string())?;
        let page = root
            .join("docs")
            .join(format!("variables-{}.md", f.id.to_lowercase()));
        fs::write(page, &f.reference).map_err(|e| e.to_string())?;
    }
    let lib = target.join("release").join(format!("lib{}.so", f.lib));
    let so = fs::read(&lib).map_err(|e| {
        format!(
            "cannot read {}: {e} (build it first: cargo build --release -p {}-fmu)",
            lib.display(),
            f.lib
        )
    })?;
    let out = root.join("fmu").join(format!("{}.fmu", f.id));
    fs::create_dir_all(root.join("fmu")).map_err(|e| e.to_string())?;
    let file =
        fs::File::create(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8], perm: u32| -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(perm))
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", f.xml.as_bytes(), 0o644)?;
    add(&format!("binaries/linux64/{}.so", f.id), &so, 0o755)?;
    let html = format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id} FMU</title></head>\n<body>\n<h1>{id}.fmu</h1>\n<p>{}</p>\n<p>How to connect it to Chassis.fmu: the project's <code>docs/cosimulation.md</code>.</p>\n<pre>\n{}\n</pre>\n</body></html>\n",
        escape(f.description),
        escape(&f.reference),
        id = f.id
    );
    add("documentation/index.html", html.as_bytes(), 0o644)?;
    let mut resources = Vec::new();
    files_below(
        &root.join(f.crate_dir).join("resources"),
        "",
        &mut resources,
    )?;
    for (rel, path) in &resources {
        let bytes = fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        add(&format!("resources/{rel}"), &bytes, 0o644)?;
    }
    if resources.is_empty() {
        zip.add_directory("resources/", opts)
            .map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    println!(
        "wrote {} ({} resource files)",
        out.display(),
        resources.len()
    );
    Ok(())
}

fn run<M: Model>(lib: &'static str, crate_dir: &'static str) -> Result<(), String> {
    let mut target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"));
    let mut write_sources = true;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--target" => target = args.next().ok_or("--target needs a folder")?.into(),
            "--no-write-sources" => write_sources = false,
            other => {
                return Err(format!(
                    "unknown argument '{other}' (allowed: --target DIR, --no-write-sources)"
                ))
            }
        }
    }
    package(&fmu::<M>(lib, crate_dir), &target, write_sources)
}

/// The `main` of a controller's package binary: `lib` is the library's name
/// (`lib<lib>.so`), `crate_dir` the crate's folder from the workspace root.
pub fn main<M: Model>(lib: &'static str, crate_dir: &'static str) -> ExitCode {
    match run::<M>(lib, crate_dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-{lib}: {e}");
            ExitCode::FAILURE
        }
    }
}
