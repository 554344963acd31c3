//! The trait a model implements to be wrapped as an FMI 2.0 FMU: Co-Simulation always,
//! Model Exchange beside it when the model provides its continuous states (the ME hooks
//! at the end of [`Model`], with defaults for a Co-Simulation-only model).
//! The glue owns the state machine, argument checks, logging, FMU state and the C API;
//! the model owns its numbers.

use crate::variable::{EnumType, Unit, Variable};
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use std::path::PathBuf;

/// The value references the importer set with fmi2Set* in Instantiated or Initialization
/// Mode: what a model's own defaults (presets, files, estimates) must not override,
/// whatever the value, even one equal to its start value. Cleared by fmi2Reset, carried by
/// FMU states. Sorted without duplicates (a deserialised record is put in order).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(from = "Vec<u32>", into = "Vec<u32>")]
pub struct SetRecord(Vec<u32>);

impl SetRecord {
    pub fn insert(&mut self, vr: u32) {
        if let Err(k) = self.0.binary_search(&vr) {
            self.0.insert(k, vr);
        }
    }
    pub fn contains(&self, vr: u32) -> bool {
        self.0.binary_search(&vr).is_ok()
    }
    pub fn len(&self) -> usize {
        self.0.len()
    }
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    /// The value references in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = u32> + '_ {
        self.0.iter().copied()
    }
}

impl From<Vec<u32>> for SetRecord {
    fn from(mut vrs: Vec<u32>) -> Self {
        vrs.sort_unstable();
        vrs.dedup();
        SetRecord(vrs)
    }
}

impl From<SetRecord> for Vec<u32> {
    fn from(r: SetRecord) -> Self {
        r.0
    }
}

/// What the importer told the FMU at instantiation.
#[derive(Clone, Debug)]
pub struct InstantiateContext {
    pub instance_name: String,
    /// Decoded `fmuResourceLocation` (a folder), when one was given and could be decoded.
    pub resource_dir: Option<PathBuf>,
}

/// `DefaultExperiment` of the model description.
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// Severity of a log message from the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogLevel {
    Info,
    Warning,
    Error,
}

/// Where a model writes log messages; the glue forwards them to the importer's logger
/// according to the debug-logging settings (errors always pass).
pub trait Log {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str);
}

/// The result of a model step that did not complete.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The model cannot go on from here (diverging state, beyond its validity):
    /// fmi2Discard. The model keeps its state at `last_time`, the last good point.
    /// `terminate`: true if the simulation cannot be continued at all.
    Discard {
        last_time: f64,
        reason: String,
        terminate: bool,
    },
    /// A hard error (fmi2Error).
    Error(String),
}

/// What the model says after handling an event (fmi2NewDiscreteStates).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// The continuous states were changed at the event (the importer must read them again).
    pub values_of_continuous_states_changed: bool,
    /// The model cannot go on from here (e.g. a validity limit was reached).
    pub terminate_simulation: bool,
    /// The next time event after the current time, if any.
    pub next_event_time: Option<f64>,
}

/// A model that the FMI 2.0 glue can wrap.
///
/// `Clone` gives fmi2GetFMUstate; `Serialize`/`DeserializeOwned` give the serialised
/// FMU state (the glue adds header, version and GUID). The whole model value is the state:
/// parameters, inputs, continuous state, solver state, monitors. Keep scratch buffers
/// out of it (`#[serde(skip)]`) or make them cheap to rebuild.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// `modelName` and `modelIdentifier` (the shared library is `<identifier>.so`).
    const MODEL_NAME: &'static str;
    const MODEL_IDENTIFIER: &'static str;
    const DESCRIPTION: &'static str;
    const VERSION: &'static str;
    const AUTHOR: &'static str;
    /// The GUID of this build's `modelDescription.xml`, if it was embedded at build time
    /// (e.g. hashed from the committed XML with [`guid_of_model_description`] in build.rs);
    /// `fmi2Instantiate` then compares against it instead of generating and hashing the
    /// whole XML on every call. `None`: [`table_guid`] is computed each time. A test of the
    /// model should assert it equals [`table_guid`], which is what the XML says.
    ///
    /// [`guid_of_model_description`]: crate::description::guid_of_model_description
    /// [`table_guid`]: crate::description::table_guid
    const GUID: Option<&'static str> = None;

    /// The variable table (value references unique; exactly one `Independent` variable "time").
    /// Built by value: each instance keeps its own copy, freed with it, so nothing built at
    /// run time outlives an unloaded library (an importer that loads and unloads the FMU
    /// repeatedly would otherwise lose the table each time; statics are never freed).
    fn variables() -> Vec<Variable<Self>>;
    /// Units used by the table.
    fn units() -> &'static [Unit];
    /// Enumeration types used by the table.
    fn enum_types() -> &'static [&'static EnumType];
    /// Model-specific log categories (name, description), beside the glue's standard ones.
    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[]
    }
    fn default_experiment() -> DefaultExperiment;

    /// A model with all start values (this is what the XML start values are read from).
    fn new(ctx: &InstantiateContext) -> Self;

    /// fmi2SetupExperiment.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>);

    /// Initialization Mode: bring every value up to date with what has been set so far
    /// (`set`: which variables the importer set), so that a get reads what the model will
    /// use: e.g. parameters a preset or file selector implies, calculated parameters,
    /// initial outputs. Errors name the variable, its value and the allowed range.
    ///
    /// The glue calls it before a get in Initialization Mode when something was set since
    /// the last call (the dirty flag of Reference-FMUs), and always at
    /// fmi2ExitInitializationMode, before [`Model::exit_initialization`]; it must therefore
    /// give the same result however often it runs. Default: nothing to do.
    fn evaluate(&mut self, _set: &SetRecord, _log: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    /// fmi2ExitInitializationMode, after [`Model::evaluate`]: validate parameters (one
    /// message per bad parameter, naming it, its value and its allowed range), solve the
    /// initial state, compute calculated parameters and outputs (what `evaluate` did not).
    /// Default: nothing (a model whose `evaluate` does it all).
    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    /// Called after every successful fmi2Set* call outside Instantiated, so outputs that
    /// depend on inputs or tunable parameters can be refreshed. Default: nothing.
    fn after_set(&mut self) {}

    /// fmi2DoStep: advance from `current_time` by `step`. The glue has checked the call
    /// sequence, `current_time` against the instance time and `step > 0`.
    fn do_step(&mut self, current_time: f64, step: f64, log: &mut dyn Log)
        -> Result<(), StepError>;

    /// The model's current time.
    fn time(&self) -> f64;

    /// Whether a deserialised model value can be continued from: lengths, finiteness, step
    /// sizes and anything else the model relies on, with a message naming what is wrong.
    /// `initialised`: the instance was past fmi2ExitInitializationMode. The glue checks its
    /// own bookkeeping (time finite, instance state) before; it calls this only for states
    /// that come from bytes, never for in-memory snapshots. Default: nothing more to check.
    fn check_restored(&self, _initialised: bool) -> Result<(), String> {
        Ok(())
    }

    // ---- Model Exchange (defaults: a Co-Simulation-only model) ----
    //
    // The continuous states are the table's variables `x` that have a `der(x)` row, in the
    // order of the `der(x)` rows; the glue counts them and hands the model slices of that
    // length. Getters of state, derivative and output rows read what [`Model::refresh`]
    // computed last: the glue calls it after the time, the states or an input changed and
    // before anything is read.

    /// Whether the FMU also provides Model Exchange (`<ModelExchange>` in the XML and
    /// fmi2Instantiate with fmi2ModelExchange).
    const MODEL_EXCHANGE: bool = false;

    /// Number of event indicators (`numberOfEventIndicators`).
    fn number_of_event_indicators() -> usize {
        0
    }

    /// ME only, after fmi2ExitInitializationMode succeeded: from now on the importer
    /// integrates the continuous states and the model keeps no integrator of its own.
    fn start_model_exchange(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        Err("this model provides Co-Simulation only".to_owned())
    }

    /// fmi2GetContinuousStates.
    fn continuous_states(&self, _x: &mut [f64]) {}

    /// fmi2SetContinuousStates (length checked by the glue; values finite).
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// fmi2SetTime (finite; the glue checks it does not go back past the last event).
    fn set_time(&mut self, _t: f64) {}

    /// Brings outputs and derivatives up to date with the time, states and inputs.
    fn refresh(&mut self) {}

    /// fmi2GetDerivatives, after [`Model::refresh`].
    fn derivatives(&self, _dx: &mut [f64]) -> Result<(), StepError> {
        Ok(())
    }

    /// fmi2GetEventIndicators, after [`Model::refresh`]: a sign change of an indicator
    /// between two points of the integration is a state event.
    fn event_indicators(&self, _z: &mut [f64]) {}

    /// fmi2GetNominalsOfContinuousStates: typical magnitudes (default 1).
    fn nominals_of_continuous_states(&self, n: &mut [f64]) {
        n.fill(1.0);
    }

    /// fmi2NewDiscreteStates: handle the event at the current time and state (time events,
    /// state events, the first call after initialisation).
    fn event_update(&mut self, _log: &mut dyn Log) -> Result<EventUpdate, StepError> {
        Ok(EventUpdate::default())
    }

    /// fmi2CompletedIntegratorStep: the importer accepted the integration up to the
    /// current time and state. Returns whether the simulation must terminate.
    fn completed_integrator_step(&mut self, _log: &mut dyn Log) -> Result<bool, StepError> {
        Ok(false)
    }

    /// Model values at which the glue probes the Jacobian's sparsity for the ModelStructure
    /// `dependencies` (each should be initialised and ready to evaluate, and together they
    /// should visit every regime of the model). Empty: no `dependencies` attributes (each
    /// unknown may depend on every known).
    fn structure_probes() -> Vec<Self> {
        Vec::new()
    }
}
