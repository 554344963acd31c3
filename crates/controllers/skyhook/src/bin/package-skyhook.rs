//! `package-skyhook`: packages fmu/Skyhook.fmu (controller_common::package).
fn main() -> std::process::ExitCode {
    controller_common::package::main::<skyhook::Skyhook>("skyhook", "crates/controllers/skyhook")
}
