//! The exported FMI 2.0 C symbols of Skyhook.fmu: the workspace's forwarding layer compiled
//! for this model.
#[path = "../../../../src/fmi2_exports.rs"]
mod fmi2_exports;
