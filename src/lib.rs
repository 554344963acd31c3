//! Chassis.fmu: the vehicle model of the `vehicle` crate behind the generic FMI 2.0
//! Co-Simulation layer of the `fmi2` crate.
