//! Generic FMI 2.0 Co-Simulation layer.
//!
//! A model implements [`model::Model`] and declares its variables in one table of
//! [`variable::Variable`] rows; this crate provides everything else: the state machine,
//! argument and settability checks, status escalation, logging, FMU state and its
//! serialisation, and `modelDescription.xml`. It knows nothing of any particular model.
//!
//! - [`api`]: the C API, generic over the model (an FMU forwards its exports here);
//! - [`description`]: `modelDescription.xml`, GUID, table checks, variable reference page;
//! - [`instance`]: the state machine and checks in safe Rust;
//! - [`types`]: the C types with the standard's names.

pub mod api;
pub mod description;
mod hash;
pub mod instance;
pub mod log;
pub mod model;
pub mod state;
pub mod types;
pub mod uri;
pub mod variable;

pub use description::{check_table, guid, model_description, reference_markdown};
