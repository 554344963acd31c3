//! Chassis.fmu: the vehicle model of the `vehicle` crate behind the generic FMI 2.0 layer
//! of the `fmi2` crate, as Co-Simulation and as Model Exchange.
//!
//! - `chassis`: the model's data, the vehicle with its programs and the FMU's setup.
//! - `fmu`: maps FMI calls onto the vehicle (no physics, no C types).
//! - `table`: the variable table, the only place an FMI variable is declared.
//! - `setup`: preset, vehicle file, inertia estimate and the precedence between them.
//! - `simulation`: the vehicle driven by the built-in manoeuvres, road and speed programs,
//!   with the stability monitors (no FMI types).
//! - `tyre_rig`: the front tyre's law at set load and slips, for tyre curves through FMI.
//! - `units`: unit definitions used by the table.
//! - `exchange`: Model Exchange: the continuous states and their derivatives as variables,
//!   the event indicators, the probes of the ModelStructure dependencies.
//! - the exported C API: `fmi2::export!(Chassis)`, every FMI function of the generic layer.

mod chassis;
pub mod exchange;
mod fmu;
pub mod setup;
pub mod simulation;
mod table;
pub mod tyre_rig;
mod units;
pub mod vehicle_file;

pub use chassis::Chassis;

fmi2::export!(Chassis);

/// The GUID of the committed `modelDescription/modelDescription.xml`, hashed at build time
/// (build.rs); `None` when the file was missing there.
pub const EMBEDDED_GUID: Option<&str> = if env!("CHASSIS_GUID").is_empty() {
    None
} else {
    Some(env!("CHASSIS_GUID"))
};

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
