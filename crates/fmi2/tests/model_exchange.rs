//! Model Exchange through `fmi2::api` with a model of its own: a damped oscillator
//! `m x'' = -k x - c x' + F + F_step (t >= t_step)` whose step force is a time event and
//! whose `x` reaching `limit` is a state event that ends the run. Checked: the ME state
//! machine and its masks, the interfaces kept apart, the time and state events, the
//! solution against its closed form, directional derivatives against the analytic
//! Jacobian, and the XML's ModelExchange element, derivative attributes and dependencies.

use fmi2::api;
use fmi2::log::MemorySink;
use fmi2::model::{
    DefaultExperiment, EventUpdate, InstantiateContext, Log, LogLevel, Model, StepError,
};
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use fmi2::variable::{Accessor, Causality, Initial, Unit, Variability, Variable};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
struct Osc {
    t: f64,
    x: f64,
    v: f64,
    k: f64,
    c: f64,
    m: f64,
    force: f64,
    step_force: f64,
    t_step: f64,
    limit: f64,
    /// Derivatives and output as of the last refresh.
    a: f64,
    energy: f64,
    /// The step force is on: a discrete state, switched at the time event.
    on: bool,
    /// What the discrete part saw: completed steps and events.
    completed: u32,
    events: Vec<f64>,
}

impl Osc {
    fn applied(&self) -> f64 {
        self.force + if self.on { self.step_force } else { 0.0 }
    }
}

/// A Real setter of the oscillator's table.
type OscSetter = fn(&mut Osc, f64) -> Result<(), String>;

fn row(
    vr: u32,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    get: fn(&Osc) -> f64,
    set: Option<OscSetter>,
) -> Variable<Osc> {
    Variable {
        vr,
        name,
        causality,
        variability,
        initial,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description: "",
        accessor: Accessor::Real { get, set },
    }
}

const VR_X: u32 = 1;
const VR_V: u32 = 2;
const VR_DX: u32 = 3;
const VR_DV: u32 = 4;
const VR_F: u32 = 5;
const VR_E: u32 = 6;
const VR_K: u32 = 7;

impl Model for Osc {
    const MODEL_NAME: &'static str = "Osc";
    const MODEL_IDENTIFIER: &'static str = "Osc";
    const DESCRIPTION: &'static str = "damped oscillator";
    const VERSION: &'static str = "1";
    const AUTHOR: &'static str = "fmi2 tests";
    const MODEL_EXCHANGE: bool = true;

    fn variables() -> Vec<Variable<Self>> {
        use Causality as C;
        use Variability as V;
        vec![
            row(
                0,
                "time",
                C::Independent,
                V::Continuous,
                None,
                |m| m.t,
                None,
            ),
            row(
                VR_X,
                "x",
                C::Local,
                V::Continuous,
                Some(Initial::Exact),
                |m| m.x,
                Some(|m, x| {
                    m.x = x;
                    Ok(())
                }),
            ),
            row(
                VR_V,
                "v",
                C::Local,
                V::Continuous,
                Some(Initial::Exact),
                |m| m.v,
                Some(|m, x| {
                    m.v = x;
                    Ok(())
                }),
            ),
            row(
                VR_DX,
                "der(x)",
                C::Local,
                V::Continuous,
                Some(Initial::Calculated),
                |m| m.v,
                None,
            ),
            row(
                VR_DV,
                "der(v)",
                C::Local,
                V::Continuous,
                Some(Initial::Calculated),
                |m| m.a,
                None,
            ),
            row(
                VR_F,
                "force",
                C::Input,
                V::Continuous,
                None,
                |m| m.force,
                Some(|m, x| {
                    m.force = x;
                    Ok(())
                }),
            ),
            row(
                VR_E,
                "energy",
                C::Output,
                V::Continuous,
                Some(Initial::Calculated),
                |m| m.energy,
                None,
            ),
            row(
                VR_K,
                "k",
                C::Parameter,
                V::Fixed,
                Some(Initial::Exact),
                |m| m.k,
                Some(|m, x| {
                    m.k = x;
                    Ok(())
                }),
            ),
        ]
    }
    fn units() -> &'static [Unit] {
        &[]
    }
    fn enum_types() -> &'static [&'static fmi2::variable::EnumType] {
        &[]
    }
    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 5.0,
            tolerance: 1e-6,
            step_size: 1e-3,
        }
    }
    fn new(_ctx: &InstantiateContext) -> Self {
        let mut m = Osc {
            t: 0.0,
            x: 0.0,
            v: 0.0,
            k: 4.0,
            c: 0.4,
            m: 1.0,
            force: 0.0,
            step_force: 2.0,
            t_step: 1.0,
            limit: 0.9,
            a: 0.0,
            energy: 0.0,
            on: false,
            completed: 0,
            events: Vec::new(),
        };
        m.refresh();
        m
    }
    fn setup_experiment(&mut self, _tolerance: Option<f64>, start: f64, _stop: Option<f64>) {
        self.t = start;
    }
    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        self.refresh();
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut dyn Log) -> Result<(), StepError> {
        Err(StepError::Error(
            "the test drives this model as ME".to_owned(),
        ))
    }
    fn time(&self) -> f64 {
        self.t
    }

    fn number_of_event_indicators() -> usize {
        1
    }
    fn start_model_exchange(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.x, self.v]);
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.x = x[0];
        self.v = x[1];
        Ok(())
    }
    fn set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn refresh(&mut self) {
        self.a = (-self.k * self.x - self.c * self.v + self.applied()) / self.m;
        self.energy = 0.5 * self.m * self.v * self.v + 0.5 * self.k * self.x * self.x;
    }
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), StepError> {
        dx.copy_from_slice(&[self.v, self.a]);
        Ok(())
    }
    fn event_indicators(&self, z: &mut [f64]) {
        z[0] = self.limit - self.x;
    }
    fn event_update(&mut self, log: &mut dyn Log) -> Result<EventUpdate, StepError> {
        self.events.push(self.t);
        self.on = self.t >= self.t_step;
        if self.x >= self.limit - 1e-9 {
            log.log(LogLevel::Warning, "logAll", "x reached its limit");
            return Ok(EventUpdate {
                terminate_simulation: true,
                ..EventUpdate::default()
            });
        }
        Ok(EventUpdate {
            next_event_time: (self.t < self.t_step).then_some(self.t_step),
            ..EventUpdate::default()
        })
    }
    fn completed_integrator_step(&mut self, _log: &mut dyn Log) -> Result<bool, StepError> {
        self.completed += 1;
        Ok(false)
    }
    fn structure_probes() -> Vec<Self> {
        let mut m = Self::new(&fmi2::description::start_context());
        m.x = 0.3;
        m.v = -0.2;
        m.refresh();
        vec![m]
    }
}

struct Inst {
    c: fmi2Component,
    log: MemorySink,
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { api::fmi2FreeInstance::<Osc>(self.c) }
    }
}

fn instance(ty: fmi2Type) -> Inst {
    let log = MemorySink::default();
    let guid = fmi2::guid::<Osc>();
    let c = api::instantiate_with_sink::<Osc>(
        Some("osc"),
        ty,
        Some(&guid),
        None,
        Box::new(log.clone()),
        true,
    );
    assert!(!c.is_null(), "{:?}", log.records());
    Inst { c, log }
}

/// Instantiated → Event Mode at t = 0 (ME).
fn me_initialised() -> Inst {
    let i = instance(fmi2Type::fmi2ModelExchange);
    unsafe {
        assert_eq!(
            api::fmi2SetupExperiment::<Osc>(i.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::fmi2EnterInitializationMode::<Osc>(i.c), fmi2OK);
        assert_eq!(api::fmi2ExitInitializationMode::<Osc>(i.c), fmi2OK);
    }
    i
}

fn new_discrete_states(i: &Inst) -> (fmi2Status, fmi2EventInfo) {
    let mut info = fmi2EventInfo::default();
    let s = unsafe { api::fmi2NewDiscreteStates::<Osc>(i.c, &mut info) };
    (s, info)
}

/// x(t) of `m x'' + c x' + k x = F` from rest at t0 = 0 with F applied from `t_on`.
fn closed_form(t: f64, force: f64, t_on: f64, m: f64, c: f64, k: f64) -> f64 {
    if t < t_on {
        return 0.0;
    }
    let s = t - t_on;
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    force / k * (1.0 - (-zeta * wn * s).exp() * ((wd * s).cos() + zeta * wn / wd * (wd * s).sin()))
}

/// An importer's ME loop with classic RK4 at step h, time events at their times, state
/// events at the end of the step that changed the indicator's sign. Returns the (t, x)
/// samples, whether the model ended the run and the last status.
fn run(i: &Inst, h: f64, stop: f64) -> (Vec<(f64, f64)>, bool) {
    let (s, mut info) = new_discrete_states(i);
    assert_eq!(s, fmi2OK);
    unsafe {
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
    }
    let mut t = 0.0;
    let mut x = [0.0; 2];
    let mut z = [0.0; 1];
    let mut samples = vec![];
    let f = |t: f64, x: &[f64; 2]| -> [f64; 2] {
        let mut d = [0.0; 2];
        unsafe {
            assert_eq!(api::fmi2SetTime::<Osc>(i.c, t), fmi2OK);
            assert_eq!(
                api::fmi2SetContinuousStates::<Osc>(i.c, x.as_ptr(), 2),
                fmi2OK
            );
            assert_eq!(
                api::fmi2GetDerivatives::<Osc>(i.c, d.as_mut_ptr(), 2),
                fmi2OK
            );
        }
        d
    };
    unsafe {
        assert_eq!(
            api::fmi2GetContinuousStates::<Osc>(i.c, x.as_mut_ptr(), 2),
            fmi2OK
        );
        assert_eq!(
            api::fmi2GetEventIndicators::<Osc>(i.c, z.as_mut_ptr(), 1),
            fmi2OK
        );
    }
    while t < stop - 1e-12 {
        let mut t_next = (t + h).min(stop);
        let time_event = info.nextEventTimeDefined != 0 && info.nextEventTime <= t_next;
        if time_event {
            t_next = info.nextEventTime;
        }
        let dt = t_next - t;
        let add = |a: &[f64; 2], k: &[f64; 2], s: f64| [a[0] + s * k[0], a[1] + s * k[1]];
        let k1 = f(t, &x);
        let k2 = f(t + dt / 2.0, &add(&x, &k1, dt / 2.0));
        let k3 = f(t + dt / 2.0, &add(&x, &k2, dt / 2.0));
        let k4 = f(t_next, &add(&x, &k3, dt));
        for j in 0..2 {
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        t = t_next;
        let z_before = z[0];
        let (mut enter, mut term) = (0, 0);
        unsafe {
            assert_eq!(api::fmi2SetTime::<Osc>(i.c, t), fmi2OK);
            assert_eq!(
                api::fmi2SetContinuousStates::<Osc>(i.c, x.as_ptr(), 2),
                fmi2OK
            );
            assert_eq!(
                api::fmi2GetEventIndicators::<Osc>(i.c, z.as_mut_ptr(), 1),
                fmi2OK
            );
            assert_eq!(
                api::fmi2CompletedIntegratorStep::<Osc>(i.c, 1, &mut enter, &mut term),
                fmi2OK
            );
        }
        samples.push((t, x[0]));
        let state_event = (z_before > 0.0) != (z[0] > 0.0);
        if time_event || state_event {
            unsafe {
                assert_eq!(api::fmi2EnterEventMode::<Osc>(i.c), fmi2OK);
            }
            let (s, next) = new_discrete_states(i);
            info = next;
            if info.terminateSimulation != 0 {
                assert_eq!(s, fmi2Warning);
                return (samples, true);
            }
            assert_eq!(s, fmi2OK);
            unsafe {
                assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
            }
        }
    }
    (samples, false)
}

/// The events the model saw, read from an in-memory FMU state.
fn events(i: &Inst) -> Vec<f64> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(api::fmi2GetFMUstate::<Osc>(i.c, &mut s), fmi2OK);
        let snap = &*(s as *const fmi2::state::Snapshot<Osc>);
        let e = snap.core.model.events.clone();
        assert_eq!(api::fmi2FreeFMUstate::<Osc>(i.c, &mut s), fmi2OK);
        e
    }
}

#[test]
fn me_run_matches_the_closed_form_with_the_time_event_at_the_step_force() {
    let i = me_initialised();
    let (samples, ended) = run(&i, 1e-3, 5.0);
    assert!(!ended);
    let mut worst: f64 = 0.0;
    for (t, x) in &samples {
        worst = worst.max((x - closed_form(*t, 2.0, 1.0, 1.0, 0.4, 4.0)).abs());
    }
    assert!(worst < 1e-9, "largest |x - closed form| = {worst}");
    // The initial event, then the time event exactly at the step.
    assert_eq!(events(&i), vec![0.0, 1.0]);
    unsafe {
        assert_eq!(api::fmi2Terminate::<Osc>(i.c), fmi2OK);
    }
}

#[test]
fn the_state_event_at_the_limit_ends_the_run_with_a_warning() {
    let i = me_initialised();
    unsafe {
        // A larger step force overshoots the limit 0.9: F/k = 0.75, peak about 1.3.
        let f = 1.2;
        assert_eq!(api::fmi2SetReal::<Osc>(i.c, &VR_F, 1, &f), fmi2OK);
    }
    let (samples, ended) = run(&i, 1e-3, 5.0);
    assert!(ended);
    let (t_end, x_end) = *samples.last().unwrap();
    // The closed form (superposed: 1.2 from t = 0, 2 more from t = 1) first reaches the
    // limit inside the last step of the run.
    let xc =
        |t: f64| closed_form(t, 1.2, 0.0, 1.0, 0.4, 4.0) + closed_form(t, 2.0, 1.0, 1.0, 0.4, 4.0);
    let t_cross = (0..500_000)
        .map(|k| k as f64 * 1e-5)
        .find(|t| xc(*t) >= 0.9)
        .unwrap();
    assert!(
        t_end >= t_cross && t_end < t_cross + 1e-3 + 1e-9,
        "ended at {t_end}, crossing at {t_cross}"
    );
    assert!((0.9..0.91).contains(&x_end), "x = {x_end} at {t_end}");
    assert!(i
        .log
        .records()
        .iter()
        .any(|r| r.status == fmi2Warning && r.message.contains("limit")));
}

#[test]
fn masks_keep_the_interfaces_and_modes_apart() {
    let i = me_initialised();
    let x = [0.0; 2];
    let mut d = [0.0; 2];
    unsafe {
        // Event Mode: no states may be set, no step taken, no CS status asked.
        assert_eq!(
            api::fmi2SetContinuousStates::<Osc>(i.c, x.as_ptr(), 2),
            fmi2Error
        );
    }
    let i = me_initialised();
    unsafe {
        assert_eq!(api::fmi2DoStep::<Osc>(i.c, 0.0, 0.1, 1), fmi2Error);
    }
    let i = me_initialised();
    unsafe {
        let mut st = fmi2OK;
        assert_eq!(
            api::fmi2GetStatus::<Osc>(i.c, fmi2StatusKind::fmi2DoStepStatus, &mut st),
            fmi2Error
        );
    }
    let i = me_initialised();
    unsafe {
        // Wrong lengths name both.
        assert_eq!(
            api::fmi2GetDerivatives::<Osc>(i.c, d.as_mut_ptr(), 3),
            fmi2Error
        );
    }
    assert!(i
        .log
        .records()
        .iter()
        .any(|r| r.message.contains("nx 3 differs from the model's 2")));
    // Continuous-Time Mode: a fixed parameter cannot be set, the input can.
    let i = me_initialised();
    let (_, _) = new_discrete_states(&i);
    unsafe {
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
        assert_eq!(
            api::fmi2NewDiscreteStates::<Osc>(i.c, &mut fmi2EventInfo::default()),
            fmi2Error
        );
    }
    let i = me_initialised();
    let (_, _) = new_discrete_states(&i);
    unsafe {
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
        let f = 0.5;
        assert_eq!(api::fmi2SetReal::<Osc>(i.c, &VR_F, 1, &f), fmi2OK);
        let k = 5.0;
        assert_eq!(api::fmi2SetReal::<Osc>(i.c, &VR_K, 1, &k), fmi2Error);
    }
    // The time may not go back past the last event.
    let i = me_initialised();
    unsafe {
        assert_eq!(api::fmi2SetTime::<Osc>(i.c, -1.0), fmi2Error);
    }
    // A Co-Simulation instance refuses the ME functions.
    let cs = instance(fmi2Type::fmi2CoSimulation);
    unsafe {
        assert_eq!(
            api::fmi2SetupExperiment::<Osc>(cs.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::fmi2EnterInitializationMode::<Osc>(cs.c), fmi2OK);
        let mut x = [0.0; 2];
        assert_eq!(
            api::fmi2GetContinuousStates::<Osc>(cs.c, x.as_mut_ptr(), 2),
            fmi2Error
        );
    }
    assert!(cs
        .log
        .records()
        .iter()
        .any(|r| r.message.contains("a Model Exchange function")));
}

#[test]
fn outputs_follow_states_and_inputs_set_in_continuous_time_mode() {
    let i = me_initialised();
    let _ = new_discrete_states(&i);
    let x = [0.5, 2.0];
    unsafe {
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
        assert_eq!(
            api::fmi2SetContinuousStates::<Osc>(i.c, x.as_ptr(), 2),
            fmi2OK
        );
        let mut e = 0.0;
        assert_eq!(api::fmi2GetReal::<Osc>(i.c, &VR_E, 1, &mut e), fmi2OK);
        assert_eq!(e, 0.5 * 4.0 + 0.5 * 4.0 * 0.25);
        let f = 3.0;
        assert_eq!(api::fmi2SetReal::<Osc>(i.c, &VR_F, 1, &f), fmi2OK);
        let mut a = 0.0;
        assert_eq!(api::fmi2GetReal::<Osc>(i.c, &VR_DV, 1, &mut a), fmi2OK);
        assert_eq!(a, -4.0 * 0.5 - 0.4 * 2.0 + 3.0);
    }
}

#[test]
fn directional_derivatives_equal_the_analytic_jacobian() {
    let i = me_initialised();
    let _ = new_discrete_states(&i);
    let x = [0.3, -0.7];
    unsafe {
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Osc>(i.c), fmi2OK);
        assert_eq!(
            api::fmi2SetContinuousStates::<Osc>(i.c, x.as_ptr(), 2),
            fmi2OK
        );
    }
    let dd = |unknowns: &[u32], knowns: &[u32], seed: &[f64]| {
        let mut out = vec![f64::NAN; unknowns.len()];
        let s = unsafe {
            api::fmi2GetDirectionalDerivative::<Osc>(
                i.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, fmi2OK, "{:?}", i.log.records());
        out
    };
    let (k, c, m) = (4.0, 0.4, 1.0);
    let col_x = dd(&[VR_DX, VR_DV, VR_E], &[VR_X], &[1.0]);
    let col_v = dd(&[VR_DX, VR_DV, VR_E], &[VR_V], &[1.0]);
    let col_f = dd(&[VR_DV], &[VR_F], &[1.0]);
    let both = dd(&[VR_DV, VR_E], &[VR_X, VR_V], &[2.0, -3.0]);
    let want_x = [0.0, -k / m, k * x[0]];
    let want_v = [1.0, -c / m, m * x[1]];
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
    for j in 0..3 {
        assert!(
            close(col_x[j], want_x[j]),
            "d/dx {j}: {} vs {}",
            col_x[j],
            want_x[j]
        );
        assert!(
            close(col_v[j], want_v[j]),
            "d/dv {j}: {} vs {}",
            col_v[j],
            want_v[j]
        );
    }
    assert!(close(col_f[0], 1.0 / m));
    assert!(close(both[0], 2.0 * want_x[1] - 3.0 * want_v[1]));
    assert!(close(both[1], 2.0 * want_x[2] - 3.0 * want_v[2]));
    // A known that is neither a state nor an input is refused by name.
    let mut out = [0.0];
    let s = unsafe {
        api::fmi2GetDirectionalDerivative::<Osc>(i.c, &VR_DV, 1, &VR_K, 1, &1.0, out.as_mut_ptr())
    };
    assert_eq!(s, fmi2Error);
    assert!(i
        .log
        .records()
        .iter()
        .any(|r| r.message.contains("k (vr 7) is not a known")));
}

#[test]
fn the_description_declares_model_exchange_states_and_dependencies() {
    let xml = fmi2::model_description::<Osc>();
    assert!(xml.contains(r#"<ModelExchange modelIdentifier="Osc""#));
    assert!(xml.contains(r#"numberOfEventIndicators="1""#));
    assert!(xml.contains(r#"providesDirectionalDerivative="true""#));
    // Rows 2 and 3 are x and v; der(x) and der(v) point at them.
    assert!(xml.contains(r#"<Real derivative="2"/>"#) || xml.contains(r#" derivative="2""#));
    assert!(xml.contains(r#" derivative="3""#));
    // der(x) = v; der(v) = f(x, v, force); energy = f(x, v). Indices: x 2, v 3, force 6.
    assert!(
        xml.contains(r#"<Unknown index="4" dependencies="3"/>"#),
        "{xml}"
    );
    assert!(
        xml.contains(r#"<Unknown index="5" dependencies="2 3 6"/>"#),
        "{xml}"
    );
    assert!(
        xml.contains(r#"<Unknown index="7" dependencies="2 3"/>"#),
        "{xml}"
    );
    assert!(xml.contains("<Derivatives>"));
}
