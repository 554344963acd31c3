//! Chassis.fmu: the vehicle model of the `vehicle` crate behind the generic FMI 2.0 layer
//! of the `fmi2` crate, as Co-Simulation and as Model Exchange.
//!
//! - `model`: maps FMI calls onto the vehicle (no physics, no C types).
//! - `variables`: the variable table, the only place an FMI variable is declared.
//! - `simulation`: the vehicle driven by the built-in manoeuvres, road and speed programs,
//!   with the stability monitors (no FMI types).
//! - `units`: unit definitions used by the table.
//! - `exchange`: Model Exchange: the continuous states and their derivatives as variables,
//!   the event indicators, the probes of the ModelStructure dependencies.
//! - the exported C API: `fmi2::export!(Chassis)`, every FMI function of the generic layer.

pub mod exchange;
mod model;
pub mod preset_glue;
pub mod simulation;
mod units;
mod variables;
pub mod vehicle_file;

pub use model::Chassis;

fmi2::export!(Chassis);

pub const DESCRIPTION: &str =
    "Full-vehicle chassis, suspension and tyre model (6-DOF body, wheel hop or solid axles, wheel spin, transient tyres), ISO 8855 axes, SI units";

/// The generated `modelDescription.xml` (GUID included).
pub fn model_description_xml() -> String {
    fmi2::description::model_description::<Chassis>()
}

/// The generated variable and parameter reference (Markdown).
pub fn variable_reference_markdown() -> String {
    fmi2::description::reference_markdown::<Chassis>()
}

/// Number of rows in the variable table.
pub fn variable_count() -> usize {
    <Chassis as fmi2::model::Model>::variables().len()
}
