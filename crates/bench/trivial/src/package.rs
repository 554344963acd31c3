//! `package-trivial --lib PATH --out PATH`: writes Trivial.fmu (see `fmi2_package::Args`).

fn main() -> std::process::ExitCode {
    fmi2_package::cli::<trivial::Trivial>()
}
