//! Compiles tests/c/logger.c for the FFI tests (see `test_logger`). The exported C functions
//! and their header come from `fmi2::export!` (crates/fmi2).

use std::path::PathBuf;

fn main() {
    let root = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    for f in ["build.rs", "tests/c/logger.c"] {
        println!("cargo:rerun-if-changed={f}");
    }
    test_logger(&root);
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
