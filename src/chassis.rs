//! `Chassis`: what one instance of the FMU holds, the vehicle with its built-in programs plus
//! what the FMU adds. Data only; `fmu` makes it an `fmi2::model::Model`, `table` reads and
//! writes it.

use crate::setup::Setup;
use crate::simulation::Simulation;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The FMU's model: the vehicle with its built-in programs, plus what the FMU adds.
#[derive(Clone, Serialize, Deserialize)]
pub struct Chassis {
    pub sim: Simulation,
    /// Folder of the FMU's `resources/`, when the importer gave one.
    pub resource_dir: Option<PathBuf>,
    /// Start time from fmi2SetupExperiment.
    pub start_time: f64,
    /// The importer's tolerance (fmi2SetupExperiment with toleranceDefined): Dormand-Prince's
    /// `solver.rtol` unless that is set explicitly (`setup::prepare`).
    pub tolerance: Option<f64>,
    /// Preset, vehicle file, inertia estimate and calculated parameters.
    pub setup: Setup,
    /// Inputs of the tyre rig (`tyreRig.*`).
    pub tyre_rig: crate::tyre_rig::TyreRig,
    /// Test-only: a setter that panics, to prove no panic crosses the C boundary.
    #[cfg(feature = "panic-test")]
    pub panic_trigger: f64,
}
