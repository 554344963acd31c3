//! `package-trivial --lib PATH --out PATH`: zips Trivial.fmu (modelDescription.xml and
//! `binaries/linux64/Trivial.so`) from the built `libtrivial.so`.

use std::fs;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

fn run() -> Result<(), String> {
    let mut lib: Option<PathBuf> = None;
    let mut out: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--lib" => lib = Some(args.next().ok_or("--lib needs a path")?.into()),
            "--out" => out = Some(args.next().ok_or("--out needs a path")?.into()),
            other => {
                return Err(format!(
                    "unknown argument '{other}' (allowed: --lib PATH, --out PATH)"
                ))
            }
        }
    }
    let lib = lib.ok_or("--lib PATH is required")?;
    let out = out.ok_or("--out PATH is required")?;
    let so = fs::read(&lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    if let Some(parent) = out.parent() {
        fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    let file =
        fs::File::create(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", opts.unix_permissions(0o644))
        .map_err(|e| e.to_string())?;
    zip.write_all(trivial::model_description_xml().as_bytes())
        .map_err(|e| e.to_string())?;
    zip.start_file("binaries/linux64/Trivial.so", opts.unix_permissions(0o755))
        .map_err(|e| e.to_string())?;
    zip.write_all(&so).map_err(|e| e.to_string())?;
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-trivial: {e}");
            ExitCode::FAILURE
        }
    }
}
