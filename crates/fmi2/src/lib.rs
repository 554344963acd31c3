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
//!
//! # Wrapping a model
//! 1. Implement [`model::Model`] for the model type; declare every variable in its table.
//! 2. Copy the workspace's `src/fmi2_exports.rs` into the FMU crate and point its
//!    `use crate::Chassis as M;` at the model type; it forwards each exported C symbol to
//!    [`api`]. Copy `build.rs`/`cbindgen.toml` for the C header if wanted.
//! 3. Write `modelDescription.xml` from [`model_description`]; the GUID in it
//!    ([`guid`]) is the one `fmi2Instantiate` checks.
//! 4. In a test, assert [`check_table`] is empty; publish [`reference_markdown`] as the
//!    variable reference.
//!
//! The glue records which variables the importer set before initialisation ended
//! ([`model::SetRecord`], cleared by fmi2Reset, carried by FMU states) and calls
//! [`model::Model::evaluate`] with it before a get in Initialization Mode that follows a set,
//! and at exit: a model whose parameters have defaults of its own (presets, files) lets a set
//! value win by consulting the record, never by comparing values.
//!
//! Start values are read from `M::new(&description::start_context())`, which has no
//! resource folder: a model's start values must not depend on its resources, or the XML
//! and the binary would disagree.
//!
//! Rust tests and Rust hosts can create instances with [`api::instantiate_with_sink`] and a
//! [`log::MemorySink`] to see every message; the C path uses the importer's logger.

pub mod api;
pub mod description;
pub mod finite;
mod hash;
pub mod instance;
pub mod jacobian;
pub mod log;
pub mod model;
pub mod state;
pub mod types;
pub mod uri;
pub mod variable;

pub use description::{check_table, guid, model_description, reference_markdown};
