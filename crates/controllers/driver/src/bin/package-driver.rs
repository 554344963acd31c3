//! `package-driver`: packages fmu/Driver.fmu (controller_common::package).
fn main() -> std::process::ExitCode {
    controller_common::package::main::<driver::Driver>("driver", "crates/controllers/driver")
}
