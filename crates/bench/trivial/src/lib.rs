//! Trivial.fmu: the smallest model the generic `fmi2` crate can wrap, `y = u` with one Real
//! input and one Real output. It exists to measure an importer's own cost per step (the
//! floor under any FMU) and to show that the FMI layer wraps a second model unchanged.
//!
//! It is built from the public `fmi2` API only, in three files: this model, its variable
//! table (`table.rs`) and the one-line packager (`package.rs`, `fmi2_package::cli`).

mod table;

fmi2::export!(Trivial);

use fmi2::model::{DefaultExperiment, InstantiateContext, Log, Model, StepError};
use fmi2::variable::{EnumType, Unit, Variable};
use serde::{Deserialize, Serialize};

/// The model: time, one input, one output.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Trivial {
    time: f64,
    u: f64,
    y: f64,
}

impl Model for Trivial {
    const MODEL_NAME: &'static str = "Trivial";
    const MODEL_IDENTIFIER: &'static str = "Trivial";
    const DESCRIPTION: &'static str = "y = u: the floor for importer-overhead benchmarks";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const AUTHOR: &'static str = "Chassis.fmu project";

    fn variables() -> Vec<Variable<Self>> {
        table::variables()
    }

    fn units() -> &'static [Unit] {
        &[]
    }

    fn enum_types() -> &'static [&'static EnumType] {
        &[]
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 0.001,
        }
    }

    fn new(_ctx: &InstantiateContext) -> Self {
        Trivial::default()
    }

    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64, _stop: Option<f64>) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        self.y = self.u;
        Ok(())
    }

    fn after_set(&mut self) {
        self.y = self.u;
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step: f64,
        _log: &mut dyn Log,
    ) -> Result<(), StepError> {
        self.time = current_time + step;
        self.y = self.u;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }
}

/// The generated `modelDescription.xml`.
pub fn model_description_xml() -> String {
    fmi2::description::model_description::<Trivial>()
}

#[cfg(test)]
mod tests {
    use super::Trivial;
    use fmi2::api;
    use fmi2::log::MemorySink;
    use fmi2::types::fmi2Status::*;
    use fmi2::types::{fmi2False, fmi2Type};

    #[test]
    fn table_is_consistent() {
        assert!(fmi2::check_table::<Trivial>().is_empty());
    }

    /// The getter remembers which row each position of the last call resolved to: changing
    /// the value references at those positions, or an unknown one, must not be served from
    /// that memory.
    #[test]
    fn getter_follows_changing_value_references() {
        let log = MemorySink::default();
        let guid = fmi2::guid::<Trivial>();
        let c = api::instantiate_with_sink::<Trivial>(
            Some("memo"),
            fmi2Type::fmi2CoSimulation,
            Some(&guid),
            None,
            Box::new(log.clone()),
            false,
        );
        assert!(!c.is_null());
        // SAFETY: a live instance; arrays of the lengths passed.
        unsafe {
            assert_eq!(
                api::fmi2SetupExperiment::<Trivial>(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(api::fmi2EnterInitializationMode::<Trivial>(c), fmi2OK);
            assert_eq!(api::fmi2SetReal::<Trivial>(c, &1, 1, &7.0), fmi2OK);
            assert_eq!(api::fmi2ExitInitializationMode::<Trivial>(c), fmi2OK);
            assert_eq!(api::fmi2DoStep::<Trivial>(c, 0.0, 0.5, fmi2False), fmi2OK);
            let mut out = [0.0; 3];
            assert_eq!(
                api::fmi2GetReal::<Trivial>(c, [0, 1, 2].as_ptr(), 3, out.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(out, [0.5, 7.0, 7.0]);
            assert_eq!(
                api::fmi2GetReal::<Trivial>(c, [2, 0, 1].as_ptr(), 3, out.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(out, [7.0, 0.5, 7.0]);
            assert_eq!(
                api::fmi2GetReal::<Trivial>(c, [2, 0, 1].as_ptr(), 3, out.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(out, [7.0, 0.5, 7.0]);
            assert_eq!(
                api::fmi2GetReal::<Trivial>(c, [2, 99, 1].as_ptr(), 3, out.as_mut_ptr()),
                fmi2Error
            );
            api::fmi2FreeInstance::<Trivial>(c);
        }
        assert!(log
            .records()
            .iter()
            .any(|r| r.message.contains("unknown value reference 99")));
    }
}
