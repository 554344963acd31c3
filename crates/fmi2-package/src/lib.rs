//! Writes the `.fmu` archive of any model wrapped by the [`fmi2`] crate: the one place the
//! FMI 2.0 archive layout is written down.
//!
//! ```text
//! modelDescription.xml                      fmi2::model_description::<M>()
//! binaries/<platform>/<modelIdentifier>.<ext>  one per platform (linux64/.so, win64/.dll, ...)
//! resources/...                              a folder, copied as it is
//! documentation/index.html                   the variable reference, or a page of your own
//! ```
//!
//! From Rust: [`Fmu::new`], [`Fmu::binary`] (once per platform), [`Fmu::resources`],
//! [`Fmu::write`]. As the packaging binary of an FMU crate, one line:
//!
//! ```text
//! fn main() -> std::process::ExitCode { fmi2_package::cli::<MyModel>() }
//! ```
//!
//! which takes `--lib PATH` (the library built for this machine), `--binary TRIPLE=PATH`
//! (repeatable, a library cross-built for that target triple), `--resources DIR` and
//! `--out PATH` ([`Args`]).

use fmi2::model::Model;
use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

/// A packaging error: what went wrong, naming the file or argument.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error(pub String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

fn err<T>(msg: impl Into<String>) -> Result<T, Error> {
    Err(Error(msg.into()))
}

/// An FMI 2.0 platform: the folder below `binaries/` and the shared-library extension
/// (FMI 2.0.4 section 2.3: win32, win64, linux32, linux64, darwin32, darwin64).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Platform {
    /// The folder below `binaries/`, e.g. `linux64`.
    pub folder: &'static str,
    /// The extension of the shared library, without the dot, e.g. `so`.
    pub extension: &'static str,
}

/// The target triples with an FMI 2.0 platform folder, as (arch, OS marker, platform).
const PLATFORMS: [(&str, &str, Platform); 6] = [
    (
        "x86_64",
        "linux",
        Platform {
            folder: "linux64",
            extension: "so",
        },
    ),
    (
        "i686",
        "linux",
        Platform {
            folder: "linux32",
            extension: "so",
        },
    ),
    (
        "x86_64",
        "windows",
        Platform {
            folder: "win64",
            extension: "dll",
        },
    ),
    (
        "i686",
        "windows",
        Platform {
            folder: "win32",
            extension: "dll",
        },
    ),
    (
        "x86_64",
        "darwin",
        Platform {
            folder: "darwin64",
            extension: "dylib",
        },
    ),
    (
        "i686",
        "darwin",
        Platform {
            folder: "darwin32",
            extension: "dylib",
        },
    ),
];

impl Platform {
    /// The platform of a Rust target triple: `x86_64-unknown-linux-gnu` -> linux64 (`.so`),
    /// `x86_64-pc-windows-gnu` or `-msvc` -> win64 (`.dll`), `x86_64-apple-darwin` ->
    /// darwin64 (`.dylib`), and their 32-bit `i686` forms. Other triples have no folder in
    /// FMI 2.0 and are refused.
    pub fn from_target_triple(triple: &str) -> Result<Platform, Error> {
        let mut parts = triple.split('-');
        let arch = parts.next().unwrap_or_default();
        let rest: Vec<&str> = parts.collect();
        let os = if rest.contains(&"linux") {
            "linux"
        } else if rest.contains(&"windows") {
            "windows"
        } else if rest.contains(&"darwin") {
            "darwin"
        } else {
            ""
        };
        PLATFORMS
            .iter()
            .find(|(a, o, _)| *a == arch && *o == os)
            .map(|(_, _, p)| *p)
            .ok_or_else(|| {
                Error(format!(
                    "target triple '{triple}' has no FMI 2.0 platform folder (allowed: \
                     x86_64 or i686 with linux, windows or apple-darwin, e.g. \
                     x86_64-unknown-linux-gnu, x86_64-pc-windows-gnu, x86_64-apple-darwin)"
                ))
            })
    }

    /// The platform this program was built for (the library built beside it by the same
    /// `cargo build` runs on it).
    pub fn host() -> Result<Platform, Error> {
        let os = match std::env::consts::OS {
            "macos" => "darwin",
            other => other,
        };
        let arch = match std::env::consts::ARCH {
            "x86" => "i686",
            other => other,
        };
        Platform::from_target_triple(&format!("{arch}-host-{os}")).map_err(|_| {
            Error(format!(
                "this machine ({arch}, {os}) has no FMI 2.0 platform folder"
            ))
        })
    }
}

/// What [`Fmu::write`] wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// The archive's entries, in order.
    pub entries: Vec<String>,
    /// How many of them came from the resources folder.
    pub resource_files: usize,
}

/// An FMU archive to be written: the model description of `M`, its binaries, resources and
/// documentation.
#[derive(Clone, Debug)]
pub struct Fmu {
    model_identifier: &'static str,
    model_description: String,
    binaries: Vec<(Platform, Vec<u8>)>,
    resources: Option<PathBuf>,
    documentation: String,
    stale_guid: Option<Error>,
}

impl Fmu {
    /// The FMU of model `M`: its `modelDescription.xml` ([`fmi2::model_description`]) and,
    /// until [`Fmu::documentation`] says otherwise, a `documentation/index.html` holding its
    /// description and variable reference ([`fmi2::reference_markdown`]).
    pub fn new<M: Model>() -> Fmu {
        Fmu {
            model_identifier: M::MODEL_IDENTIFIER,
            model_description: fmi2::model_description::<M>(),
            binaries: Vec::new(),
            resources: None,
            documentation: reference_page::<M>(),
            stale_guid: stale_guid::<M>(),
        }
    }

    /// Adds the shared library built for `platform`, read from `path`; it is stored as
    /// `binaries/<folder>/<modelIdentifier>.<extension>`. One library per platform.
    pub fn binary(&mut self, platform: Platform, path: &Path) -> Result<&mut Fmu, Error> {
        if self.binaries.iter().any(|(p, _)| *p == platform) {
            return err(format!(
                "two libraries for binaries/{} (one per platform)",
                platform.folder
            ));
        }
        let bytes = fs::read(path).map_err(|e| {
            Error(format!(
                "cannot read the shared library {}: {e}",
                path.display()
            ))
        })?;
        self.binaries.push((platform, bytes));
        Ok(self)
    }

    /// Copies every file below `dir` into `resources/`, keeping the folder structure.
    pub fn resources(&mut self, dir: &Path) -> &mut Fmu {
        self.resources = Some(dir.to_path_buf());
        self
    }

    /// Replaces the generated `documentation/index.html` with a page of your own.
    pub fn documentation(&mut self, html: String) -> &mut Fmu {
        self.documentation = html;
        self
    }

    /// Writes the archive to `out` (its folder is created). It is written beside `out` first
    /// and renamed into place, so `out` is either the whole new FMU or left as it was.
    ///
    /// Refused when the model embeds a GUID other than its table's ([`stale_guid`]): the
    /// library would reject the GUID of the `modelDescription.xml` packaged beside it.
    pub fn write(&self, out: &Path) -> Result<Written, Error> {
        if let Some(e) = &self.stale_guid {
            return Err(e.clone());
        }
        if self.binaries.is_empty() {
            return err("no shared library given: an FMU needs at least one binary");
        }
        let resources = match &self.resources {
            Some(dir) => files_below(dir)?,
            None => Vec::new(),
        };
        if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
            fs::create_dir_all(parent)
                .map_err(|e| Error(format!("cannot create {}: {e}", parent.display())))?;
        }
        let mut partial = out.as_os_str().to_owned();
        partial.push(".partial");
        let partial = PathBuf::from(partial);
        let written = self.write_zip(&partial, &resources).and_then(|w| {
            fs::rename(&partial, out)
                .map_err(|e| Error(format!("cannot write {}: {e}", out.display())))?;
            Ok(w)
        });
        if written.is_err() {
            let _ = fs::remove_file(&partial);
        }
        written
    }

    fn write_zip(&self, path: &Path, resources: &[(String, PathBuf)]) -> Result<Written, Error> {
        let file = fs::File::create(path)
            .map_err(|e| Error(format!("cannot create {}: {e}", path.display())))?;
        let zip_err = |e: &dyn fmt::Display| Error(format!("cannot write {}: {e}", path.display()));
        let mut zip = zip::ZipWriter::new(file);
        let deflate =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let mut entries = Vec::new();
        let mut add = |name: String, bytes: &[u8], perm: u32| -> Result<(), Error> {
            zip.start_file(name.as_str(), deflate.unix_permissions(perm))
                .map_err(|e| zip_err(&e))?;
            zip.write_all(bytes).map_err(|e| zip_err(&e))?;
            entries.push(name);
            Ok(())
        };
        add(
            "modelDescription.xml".into(),
            self.model_description.as_bytes(),
            0o644,
        )?;
        for (platform, bytes) in &self.binaries {
            let name = format!(
                "binaries/{}/{}.{}",
                platform.folder, self.model_identifier, platform.extension
            );
            add(name, bytes, 0o755)?;
        }
        add(
            "documentation/index.html".into(),
            self.documentation.as_bytes(),
            0o644,
        )?;
        for (rel, file) in resources {
            let bytes = fs::read(file)
                .map_err(|e| Error(format!("cannot read {}: {e}", file.display())))?;
            add(format!("resources/{rel}"), &bytes, 0o644)?;
        }
        if self.resources.is_some() && resources.is_empty() {
            // An empty resources folder given: keep it in the archive as a folder.
            zip.add_directory("resources/", deflate)
                .map_err(|e| zip_err(&e))?;
            entries.push("resources/".into());
        }
        zip.finish().map_err(|e| zip_err(&e))?;
        Ok(Written {
            entries,
            resource_files: resources.len(),
        })
    }
}

/// The error when `M` embeds a GUID ([`Model::GUID`], from a build-time copy of its
/// `modelDescription.xml`) other than the one its variable table gives
/// ([`fmi2::description::table_guid`]): that library, built from a stale copy, would refuse
/// the importer's GUID. Regenerate the XML, then rebuild the library.
pub fn stale_guid<M: Model>() -> Option<Error> {
    let table = fmi2::description::table_guid::<M>();
    M::GUID
        .filter(|embedded| *embedded != table)
        .map(|embedded| {
            Error(format!(
                "{} embeds GUID {embedded}, from a modelDescription.xml older than its variable \
             table (GUID {table}): regenerate the XML and rebuild the library",
                M::MODEL_IDENTIFIER
            ))
        })
}

/// `documentation/index.html` of model `M`: its name, description and the variable
/// reference generated from its table.
pub fn reference_page<M: Model>() -> String {
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name} FMU</title></head>\n<body>\n<h1>{id}.fmu</h1>\n<p>{description}</p>\n<p>The variable reference below is generated from the variable table.</p>\n<pre>\n{reference}\n</pre>\n</body></html>\n",
        name = html_escape(M::MODEL_NAME),
        id = html_escape(M::MODEL_IDENTIFIER),
        description = html_escape(M::DESCRIPTION),
        reference = html_escape(&fmi2::reference_markdown::<M>()),
    )
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Every file below `dir`, as (path relative to `dir` with '/' separators, path), sorted.
fn files_below(dir: &Path) -> Result<Vec<(String, PathBuf)>, Error> {
    if !dir.is_dir() {
        return err(format!("resources folder {} does not exist", dir.display()));
    }
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let cannot = |e: std::io::Error| Error(format!("cannot read {}: {e}", d.display()));
        for entry in fs::read_dir(&d).map_err(cannot)? {
            let path = entry.map_err(cannot)?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path
                    .strip_prefix(dir)
                    .map_err(|e| Error(e.to_string()))?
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

/// The command line of a packaging binary:
/// `--lib PATH` (the library built for this machine, [`Platform::host`]),
/// `--binary TRIPLE=PATH` (repeatable: a library cross-built for a target triple),
/// `--resources DIR`, `--out PATH`, and any extra flags the caller allows.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Args {
    /// The libraries, by platform, in the order given.
    pub binaries: Vec<(Platform, PathBuf)>,
    /// `--resources DIR`.
    pub resources: Option<PathBuf>,
    /// `--out PATH`.
    pub out: Option<PathBuf>,
    /// The extra flags given, among those allowed.
    pub flags: Vec<String>,
}

impl Args {
    /// Parses `args` (without the program name); `extra_flags` are further flags without a
    /// value that the caller handles (e.g. `--no-write-sources`).
    pub fn parse(
        args: impl IntoIterator<Item = String>,
        extra_flags: &[&str],
    ) -> Result<Args, Error> {
        let mut parsed = Args::default();
        let mut args = args.into_iter();
        let allowed = || {
            let mut all = vec![
                "--lib PATH",
                "--binary TRIPLE=PATH",
                "--resources DIR",
                "--out PATH",
            ];
            all.extend(extra_flags);
            all.join(", ")
        };
        while let Some(a) = args.next() {
            let mut value = |what: &str| {
                args.next()
                    .ok_or_else(|| Error(format!("{a} needs {what}")))
            };
            match a.as_str() {
                "--lib" => {
                    let path = value("a path")?;
                    parsed.binaries.push((Platform::host()?, path.into()));
                }
                "--binary" => {
                    let v = value("TRIPLE=PATH")?;
                    let (triple, path) = v.split_once('=').ok_or_else(|| {
                        Error(format!("--binary '{v}': expected TRIPLE=PATH, e.g. x86_64-pc-windows-gnu=chassis.dll"))
                    })?;
                    parsed
                        .binaries
                        .push((Platform::from_target_triple(triple)?, path.into()));
                }
                "--resources" => parsed.resources = Some(value("a folder")?.into()),
                "--out" => parsed.out = Some(value("a path")?.into()),
                flag if extra_flags.contains(&flag) => parsed.flags.push(flag.to_owned()),
                other => {
                    return err(format!(
                        "unknown argument '{other}' (allowed: {})",
                        allowed()
                    ))
                }
            }
        }
        Ok(parsed)
    }

    /// With no binary given, the host's `lib<lib>.so` of the workspace's release build
    /// (`$CARGO_TARGET_DIR` or `<root>/target`), refused with the command that builds it
    /// (`cargo build --release -p <package>`) when it is not there.
    pub fn or_release_library(
        &mut self,
        root: &Path,
        lib: &str,
        package: &str,
    ) -> Result<(), Error> {
        if !self.binaries.is_empty() {
            return Ok(());
        }
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        let so = target.join("release").join(format!("lib{lib}.so"));
        if !so.exists() {
            return err(format!(
                "no shared library at {} (build it first: cargo build --release -p {package}, or pass --lib PATH)",
                so.display()
            ));
        }
        self.binaries.push((Platform::host()?, so));
        Ok(())
    }

    /// Whether the extra flag `flag` was given.
    pub fn has(&self, flag: &str) -> bool {
        self.flags.iter().any(|f| f == flag)
    }

    /// The FMU of model `M` with these binaries and resources, written to `--out`
    /// (or `default_out`); prints what it wrote.
    pub fn package<M: Model>(&self, default_out: Option<&Path>) -> Result<Written, Error> {
        let out = self
            .out
            .as_deref()
            .or(default_out)
            .ok_or_else(|| Error("--out PATH is required".into()))?;
        if self.binaries.is_empty() {
            return err("no shared library given (pass --lib PATH or --binary TRIPLE=PATH)");
        }
        let mut fmu = Fmu::new::<M>();
        for (platform, path) in &self.binaries {
            fmu.binary(*platform, path)?;
        }
        if let Some(dir) = &self.resources {
            fmu.resources(dir);
        }
        let written = fmu.write(out)?;
        let n = self.binaries.len();
        println!(
            "wrote {} ({n} {}, {} resource files, {} variables)",
            out.display(),
            if n == 1 { "binary" } else { "binaries" },
            written.resource_files,
            M::variables().len()
        );
        Ok(written)
    }
}

/// The whole packaging binary of an FMU crate: parses [`Args`] from the command line,
/// writes the FMU of `M`, and on error prints `<program>: error: ...` and exits with 2.
pub fn cli<M: Model>() -> ExitCode {
    let program = std::env::args()
        .next()
        .map(|p| {
            Path::new(&p)
                .file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or(p)
        })
        .unwrap_or_else(|| "package".into());
    match Args::parse(std::env::args().skip(1), &[]).and_then(|a| a.package::<M>(None)) {
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{program}: error: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Args, Platform};

    fn platform(triple: &str) -> (&'static str, &'static str) {
        let p = Platform::from_target_triple(triple).unwrap();
        (p.folder, p.extension)
    }

    /// The folders of FMI 2.0.4 section 2.3, from the triples rustc names.
    #[test]
    fn platform_folders_follow_the_standard() {
        assert_eq!(platform("x86_64-unknown-linux-gnu"), ("linux64", "so"));
        assert_eq!(platform("x86_64-unknown-linux-musl"), ("linux64", "so"));
        assert_eq!(platform("i686-unknown-linux-gnu"), ("linux32", "so"));
        assert_eq!(platform("x86_64-pc-windows-gnu"), ("win64", "dll"));
        assert_eq!(platform("x86_64-pc-windows-msvc"), ("win64", "dll"));
        assert_eq!(platform("i686-pc-windows-msvc"), ("win32", "dll"));
        assert_eq!(platform("x86_64-apple-darwin"), ("darwin64", "dylib"));
        for refused in [
            "aarch64-unknown-linux-gnu",
            "wasm32-unknown-unknown",
            "linux64",
            "",
        ] {
            let e = Platform::from_target_triple(refused).unwrap_err();
            assert!(e.0.contains(&format!("'{refused}'")), "{e}");
            assert!(e.0.contains("x86_64-pc-windows-gnu"), "{e}");
        }
    }

    #[test]
    fn the_host_is_a_platform_on_this_machine() {
        let host = Platform::host().unwrap();
        if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
            assert_eq!((host.folder, host.extension), ("linux64", "so"));
        }
    }

    fn parse(args: &[&str]) -> Result<Args, super::Error> {
        Args::parse(args.iter().map(|s| s.to_string()), &["--dry"])
    }

    #[test]
    fn arguments_name_each_binary_by_platform() {
        let a = parse(&[
            "--lib",
            "libm.so",
            "--binary",
            "x86_64-pc-windows-gnu=m.dll",
            "--resources",
            "res",
            "--out",
            "M.fmu",
            "--dry",
        ])
        .unwrap();
        assert_eq!(a.binaries.len(), 2);
        assert_eq!(a.binaries[0].0, Platform::host().unwrap());
        assert_eq!(a.binaries[1].0.folder, "win64");
        assert_eq!(a.binaries[1].1.to_str(), Some("m.dll"));
        assert_eq!(a.resources.as_deref().and_then(|p| p.to_str()), Some("res"));
        assert_eq!(a.out.as_deref().and_then(|p| p.to_str()), Some("M.fmu"));
        assert!(a.has("--dry") && !a.has("--wet"));
    }

    #[test]
    fn bad_arguments_say_what_is_allowed() {
        let e = parse(&["--frobnicate"]).unwrap_err().0;
        assert!(
            e.contains("'--frobnicate'")
                && e.contains("--binary TRIPLE=PATH")
                && e.contains("--dry"),
            "{e}"
        );
        let e = parse(&["--out"]).unwrap_err().0;
        assert_eq!(e, "--out needs a path");
        let e = parse(&["--binary", "m.dll"]).unwrap_err().0;
        assert!(e.contains("expected TRIPLE=PATH"), "{e}");
        let e = parse(&["--binary", "sparc-sun-solaris=m.so"])
            .unwrap_err()
            .0;
        assert!(e.contains("'sparc-sun-solaris'"), "{e}");
    }
}
