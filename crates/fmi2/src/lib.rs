//! Generic FMI 2.0 Co-Simulation layer.
//!
//! A model implements [`model::Model`] and declares its variables in one table of
//! [`variable::Variable`] rows; this crate provides everything else: the state machine,
//! argument and settability checks, status escalation, logging, FMU state and its
//! serialisation, and `modelDescription.xml`. It knows nothing of any particular model.

pub mod model;
pub mod variable;
