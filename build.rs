//! Writes `$OUT_DIR/Chassis.h` from `src/fmi2_exports.rs` with cbindgen. The header names the
//! official FMI typedefs without defining them: include `fmi2Functions.h` first.
//! tests/c_signatures.rs compiles it against the official headers.

use std::path::PathBuf;

fn main() {
    let root = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    let out =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("Chassis.h");
    for f in [
        "build.rs",
        "cbindgen.toml",
        "src/fmi2_exports.rs",
        "src/lib.rs",
        "tests/c/logger.c",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    // Without `mod fmi2_exports;` the library exports no FMI symbol: say so at build time,
    // and let tests/ffi_chassis.rs fail with that message instead of a link error.
    println!("cargo::rustc-check-cfg=cfg(chassis_exports)");
    let lib = std::fs::read_to_string(root.join("src/lib.rs")).unwrap_or_default();
    if lib
        .lines()
        .any(|l| l.trim() == "mod fmi2_exports;" || l.trim() == "pub mod fmi2_exports;")
    {
        println!("cargo::rustc-cfg=chassis_exports");
    } else {
        println!("cargo::warning=src/lib.rs does not declare `mod fmi2_exports;`: the FMU exports no FMI function");
    }
    test_logger(&root);
    let config =
        cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml is valid");
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/fmi2_exports.rs"))
        .generate()
        .expect("cbindgen can read src/fmi2_exports.rs")
        .write_to_file(out);
}

/// Compiles tests/c/logger.c (a real variadic C logger) into a static library linked into
/// the test binaries only. Without a C compiler the FFI tests fall back to a Rust logger.
fn test_logger(root: &std::path::Path) {
    println!("cargo::rustc-check-cfg=cfg(c_test_logger)");
    let Some(out) = std::env::var_os("OUT_DIR").map(PathBuf::from) else {
        return;
    };
    let object = out.join("fmi2_test_logger.o");
    let archive = out.join("libfmi2_test_logger.a");
    let ok = |c: &mut std::process::Command| c.status().map(|s| s.success()).unwrap_or(false);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_owned());
    let ar = std::env::var("AR").unwrap_or_else(|_| "ar".to_owned());
    let built = ok(std::process::Command::new(&cc)
        .args(["-std=c99", "-Wall", "-Werror", "-O1", "-fPIC", "-c"])
        .arg(root.join("tests/c/logger.c"))
        .arg("-o")
        .arg(&object))
        && ok(std::process::Command::new(&ar)
            .arg("crs")
            .arg(&archive)
            .arg(&object));
    if built {
        println!("cargo::rustc-link-arg-tests={}", archive.display());
        println!("cargo::rustc-cfg=c_test_logger");
    } else {
        println!("cargo::warning=no C compiler: the FFI tests use the Rust stand-in logger");
    }
}
