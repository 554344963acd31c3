//! `package-fmu`: the build step that turns the compiled shared library into `fmu/Chassis.fmu`.
//!
//! 1. Generates `modelDescription.xml` and the variable reference from the variable table
//!    (the only place a variable is declared) and writes them to `modelDescription/` and
//!    `docs/variables.md`, so a stale committed copy shows in `git diff` and in the tests.
//! 2. Zips the FMU: `modelDescription.xml`, one shared library per platform
//!    (`binaries/linux64/Chassis.so`, `binaries/win64/Chassis.dll`), `resources/` (vehicle
//!    data files) and `documentation/index.html`.
//!
//! Usage: `package-fmu [--binary PLATFORM=PATH]... [--lib PATH] [--out PATH] [--no-write-sources]`
//! with PLATFORM one of the FMI 2.0 folder names `linux64`, `win64`, `darwin64`; `--lib PATH`
//! is `--binary linux64=PATH` (defaults: the release `libchassis.so` of this workspace as
//! linux64 only, `fmu/Chassis.fmu`). tools/build-fmu gives the glibc-2.28 Linux build and the
//! Windows build.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

const MODEL_IDENTIFIER: &str = "Chassis";

/// The FMI 2.0 platform folders this packager knows, with their shared-library suffix.
const PLATFORMS: [(&str, &str); 3] = [("linux64", "so"), ("win64", "dll"), ("darwin64", "dylib")];

struct Options {
    /// (platform folder, shared library), in the order given.
    binaries: Vec<(String, PathBuf)>,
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
        binaries: Vec::new(),
        out: root.join("fmu").join(format!("{MODEL_IDENTIFIER}.fmu")),
        write_sources: true,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--lib" => opts
                .binaries
                .push(("linux64".into(), args.next().ok_or("--lib needs a path")?.into())),
            "--binary" => {
                let spec = args.next().ok_or("--binary needs PLATFORM=PATH")?;
                let (platform, path) = spec
                    .split_once('=')
                    .ok_or_else(|| format!("--binary {spec}: expected PLATFORM=PATH"))?;
                if !PLATFORMS.iter().any(|(p, _)| *p == platform) {
                    let known: Vec<&str> = PLATFORMS.iter().map(|(p, _)| *p).collect();
                    return Err(format!(
                        "--binary {spec}: unknown platform '{platform}' (allowed: {})",
                        known.join(", ")
                    ));
                }
                if opts.binaries.iter().any(|(p, _)| p == platform) {
                    return Err(format!("--binary {spec}: {platform} given twice"));
                }
                opts.binaries.push((platform.into(), path.into()));
            }
            "--out" => opts.out = args.next().ok_or("--out needs a path")?.into(),
            "--no-write-sources" => opts.write_sources = false,
            other => {
                return Err(format!(
                "unknown argument '{other}' (allowed: --binary PLATFORM=PATH, --lib PATH, --out PATH, --no-write-sources)"
            ))
            }
        }
    }
    if opts.binaries.is_empty() {
        opts.binaries.push((
            "linux64".into(),
            target.join("release").join("libchassis.so"),
        ));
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
    }
    let mut libs = Vec::new();
    for (platform, path) in &opts.binaries {
        let bytes = fs::read(path).map_err(|e| {
            format!("cannot read the {platform} shared library {}: {e} (build it first: tools/build-fmu)", path.display())
        })?;
        let suffix = PLATFORMS
            .iter()
            .find(|(p, _)| p == platform)
            .map(|(_, s)| *s)
            .expect("platforms are checked when parsed");
        libs.push((
            format!("binaries/{platform}/{MODEL_IDENTIFIER}.{suffix}"),
            bytes,
        ));
    }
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
    for (name, bytes) in &libs {
        add(name, bytes, 0o755)?;
    }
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
        "wrote {} ({}; {} resource files, {} variables)",
        opts.out.display(),
        opts.binaries
            .iter()
            .map(|(p, _)| p.as_str())
            .collect::<Vec<_>>()
            .join(", "),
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
