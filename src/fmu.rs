//! `Chassis` (crate::chassis) as an `fmi2::model::Model`: the vehicle of the `vehicle` crate.
//! This file maps FMI calls onto the vehicle; it holds no physics and no C types.

use crate::chassis::Chassis;
use crate::setup::{self, Configurable, Setup};
use crate::simulation::{InitError, Simulation};
use crate::{table, units};
use fmi2::finite::first_non_finite;
use fmi2::model::{
    DefaultExperiment, EventUpdate, InstantiateContext, Log, LogLevel, Model, SetRecord, StepError,
};
use fmi2::variable::{EnumType, Unit, Variable};
use std::path::Path;
use vehicle::SimError;

impl Model for Chassis {
    const MODEL_NAME: &'static str = "Chassis";
    const MODEL_IDENTIFIER: &'static str = "Chassis";
    const DESCRIPTION: &'static str = crate::DESCRIPTION;
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const AUTHOR: &'static str = "Chassis.fmu developers";
    // Hashed by build.rs from the committed modelDescription.xml, so fmi2Instantiate does not
    // generate and hash the XML each time; tests/model_description.rs fails when it is stale.
    const GUID: Option<&'static str> = crate::EMBEDDED_GUID;

    fn variables() -> Vec<Variable<Self>> {
        table::variables()
    }

    fn units() -> &'static [Unit] {
        units::UNITS
    }

    fn enum_types() -> &'static [&'static EnumType] {
        table::enum_types()
    }

    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[(
            "logModel",
            "Vehicle model: initialisation, solver and validity messages",
        )]
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 5.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        }
    }

    fn new(ctx: &InstantiateContext) -> Self {
        Chassis {
            sim: Simulation::new(),
            resource_dir: ctx.resource_dir.clone(),
            start_time: 0.0,
            tolerance: None,
            setup: Setup::default(),
            tyre_rig: crate::tyre_rig::TyreRig::default(),
            #[cfg(feature = "panic-test")]
            panic_trigger: 0.0,
        }
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) {
        self.start_time = start_time;
        self.tolerance = tolerance;
    }

    /// Everything initialisation computes, so a get in Initialization Mode reads it: the
    /// parameters, the calculated parameters, the initial state and outputs. (The default
    /// `exit_initialization` then has nothing left to do.)
    fn evaluate(&mut self, set: &SetRecord, log: &mut dyn Log) -> Result<(), String> {
        // Preset, vehicle file, FMI-set values, estimate: docs/parameters.md.
        setup::prepare(self, &Self::variables(), set, log)?;
        match self.sim.initialise(self.start_time) {
            Ok(()) => {}
            Err(InitError::Parameters(problems)) => {
                return setup::fail_with(log, "invalid parameter(s)", problems)
            }
            Err(InitError::Failed(m)) => return Err(m),
        }
        // A fixed step the fastest mode would grow at: fmi2Warning naming a stable step.
        if let Some(advice) = self.sim.vehicle.step_advice() {
            log.log(LogLevel::Warning, "logModel", &advice.to_string());
        }
        setup::finish(self);
        Ok(())
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step: f64,
        _log: &mut dyn Log,
    ) -> Result<(), StepError> {
        let t_end = current_time + step;
        if let Some(why) = self.sim.beyond_time_limit(t_end) {
            // An fmi2Error, not a discard: the importer asked for a time the model cannot
            // represent with its internal step, and nothing was integrated.
            return Err(StepError::Error(format!("step to {t_end:e} s {why}")));
        }
        match self.sim.advance_to(t_end) {
            Ok(()) => Ok(()),
            Err(e) => Err(discard(&e, self.sim.time())),
        }
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Numbers anywhere in the simulation (state, inputs, programs, monitors) finite, then
    /// the simulation's and the vehicle's own checks (lengths, solver, clocks, grid).
    fn check_restored(&self, initialised: bool) -> Result<(), String> {
        let finite = |what: &str, m: Option<String>| match m {
            Some(m) => Err(format!("{what} {m} is not finite")),
            None => Ok(()),
        };
        finite("input", first_non_finite(&self.sim.external))?;
        finite("program", first_non_finite(&self.sim.program))?;
        finite("start time", first_non_finite(&self.start_time))?;
        finite("tolerance", first_non_finite(&self.tolerance))?;
        if let Some(m) = self.tyre_rig.first_non_finite() {
            return Err(format!("tyre rig input {m} is not finite"));
        }
        self.sim.check_restored(initialised)
    }

    // ---- Model Exchange (src/exchange.rs) ----

    const MODEL_EXCHANGE: bool = true;

    fn number_of_event_indicators() -> usize {
        crate::exchange::EVENT_INDICATORS
    }

    fn start_model_exchange(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        self.sim.start_exchange();
        Ok(())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.sim.vehicle.state());
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.sim.vehicle.set_state(x)
    }

    fn set_time(&mut self, t: f64) {
        self.sim.set_time(t);
    }

    fn refresh(&mut self) {
        self.sim.refresh();
    }

    fn derivatives(&self, dx: &mut [f64]) -> Result<(), StepError> {
        let d = self.sim.vehicle.derivative();
        if d.len() != dx.len() {
            return Err(StepError::Error(format!(
                "the vehicle has {} derivatives, {} asked for",
                d.len(),
                dx.len()
            )));
        }
        if let Some(k) = d.iter().position(|v| !v.is_finite()) {
            return Err(StepError::Discard {
                last_time: self.sim.time(),
                reason: format!("derivative {k} of the state is {} (not finite)", d[k]),
                terminate: false,
            });
        }
        dx.copy_from_slice(d);
        Ok(())
    }

    fn event_indicators(&self, z: &mut [f64]) {
        crate::exchange::event_indicators(self, z);
    }

    /// The programs and monitors take the event like a completed step (a validity limit
    /// reached ends the run there), and the next switch of a program is the next time event.
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, StepError> {
        if let Some(done) = self.exchange_step(log)? {
            return Ok(done);
        }
        Ok(EventUpdate {
            next_event_time: self.sim.program.next_switch_after(self.sim.time()),
            ..EventUpdate::default()
        })
    }

    fn completed_integrator_step(&mut self, log: &mut dyn Log) -> Result<bool, StepError> {
        Ok(self.exchange_step(log)?.is_some())
    }

    fn structure_probes() -> Vec<Self> {
        crate::exchange::structure_probes()
    }
}

impl Chassis {
    /// [`crate::simulation::Simulation::exchange_step`]; a validity limit reached (the roll
    /// or pitch limit a state event found, to within a micro-radian, or any limit the state
    /// went beyond) ends the run with fmi2Warning and the reason: `Some` terminate. A
    /// non-finite state: fmi2Discard.
    fn exchange_step(&mut self, log: &mut dyn Log) -> Result<Option<EventUpdate>, StepError> {
        let ended = EventUpdate {
            terminate_simulation: true,
            ..EventUpdate::default()
        };
        if let Some(why) = crate::exchange::limit_reached(self) {
            log.log(LogLevel::Warning, "logModel", &why);
            return Ok(Some(ended));
        }
        match self.sim.exchange_step() {
            Ok(()) => Ok(None),
            Err(e) if e.limit_name().is_some() => {
                log.log(
                    LogLevel::Warning,
                    "logModel",
                    &format!("{e}: the model's validity ends there, simulation terminated"),
                );
                Ok(Some(ended))
            }
            Err(e) => Err(StepError::Discard {
                last_time: self.sim.time(),
                reason: e.to_string(),
                terminate: true,
            }),
        }
    }
}

impl Configurable for Chassis {
    fn params(&self) -> &vehicle::Params {
        &self.sim.params
    }

    fn params_mut(&mut self) -> &mut vehicle::Params {
        &mut self.sim.params
    }

    fn setup(&self) -> &Setup {
        &self.setup
    }

    fn setup_mut(&mut self) -> &mut Setup {
        &mut self.setup
    }

    fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }
}

/// Every simulation error of the vehicle ends the run where the last good state was.
fn discard(e: &SimError, last_time: f64) -> StepError {
    StepError::Discard {
        last_time,
        reason: e.to_string(),
        terminate: true,
    }
}
