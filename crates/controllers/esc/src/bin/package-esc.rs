//! `package-esc`: packages fmu/ESC.fmu (controller_common::package).
fn main() -> std::process::ExitCode {
    controller_common::package::main::<esc::Esc>("esc", "crates/controllers/esc")
}
