//! Embeds the GUID of the committed `modelDescription/modelDescription.xml` as
//! `CHASSIS_GUID` (see `Chassis`'s `Model::GUID`), and compiles tests/c/logger.c for the FFI
//! tests (see `test_logger`). The exported C functions and their header come from
//! `fmi2::export!` (crates/fmi2).

use std::path::PathBuf;

fn main() {
    let root = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    for f in [
        "build.rs",
        "tests/c/logger.c",
        "modelDescription/modelDescription.xml",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    // The XML is generated from the table compiled here, so it cannot be generated in this
    // script: the committed copy stands for it. When the table changes, tools/build-fmu
    // writes the new XML and builds again; tests/model_description.rs catches a stale copy.
    // It describes the default build: the panic-test feature adds a variable, so that build
    // embeds no GUID and hashes its own XML at run time.
    let xml = std::fs::read_to_string(root.join("modelDescription/modelDescription.xml"));
    let guid = match xml
        .as_deref()
        .map(fmi2::description::guid_of_model_description)
    {
        _ if std::env::var_os("CARGO_FEATURE_PANIC_TEST").is_some() => String::new(),
        Ok(Some(guid)) => guid,
        _ => {
            println!("cargo::warning=no GUID in modelDescription/modelDescription.xml: fmi2Instantiate hashes the generated XML each time (run tools/build-fmu)");
            String::new()
        }
    };
    println!("cargo::rustc-env=CHASSIS_GUID={guid}");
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
