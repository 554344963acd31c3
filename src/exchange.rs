//! Model Exchange: the vehicle's 40 continuous states and their derivatives as variables
//! (`state.*` and `der(state.*)`, in the order of `vehicle::idx`), the event indicators
//! (the roll and pitch limits), and the model values the ModelStructure `dependencies` are
//! probed at. The FMI side (state machine, C functions, XML) is the generic `fmi2` layer's.

use crate::chassis::Chassis;
use crate::table::real;
use fmi2::model::{InstantiateContext, Log, LogLevel, Model, SetRecord};
use fmi2::variable::{Causality, Initial, Variability, Variable};
use vehicle::presets::Preset;
use vehicle::{idx, N_STATES};

type M = Chassis;

/// Name, unit, unit of the derivative, description of each state, in state order.
const STATES: [(&str, &str, &str, &str); N_STATES] = [
    (
        "state.body.x",
        "m",
        "m/s",
        "Sprung-mass CG position x, earth axes",
    ),
    (
        "state.body.y",
        "m",
        "m/s",
        "Sprung-mass CG position y, earth axes",
    ),
    (
        "state.body.z",
        "m",
        "m/s",
        "Sprung-mass CG height, earth axes",
    ),
    (
        "state.body.roll",
        "rad",
        "rad/s",
        "Body roll angle (z-y-x Euler), positive right side down",
    ),
    (
        "state.body.pitch",
        "rad",
        "rad/s",
        "Body pitch angle, positive nose down",
    ),
    (
        "state.body.yaw",
        "rad",
        "rad/s",
        "Body yaw angle (heading), positive left",
    ),
    (
        "state.body.u",
        "m/s",
        "m/s2",
        "Body-axis forward velocity of the sprung CG",
    ),
    (
        "state.body.v",
        "m/s",
        "m/s2",
        "Body-axis lateral velocity of the sprung CG, positive left",
    ),
    (
        "state.body.w",
        "m/s",
        "m/s2",
        "Body-axis vertical velocity of the sprung CG, positive up",
    ),
    ("state.body.p", "rad/s", "rad/s2", "Body-axis roll rate"),
    ("state.body.q", "rad/s", "rad/s2", "Body-axis pitch rate"),
    ("state.body.r", "rad/s", "rad/s2", "Body-axis yaw rate"),
    (
        "state.fl.unsprung",
        "",
        "1/s",
        "Unsprung slot fl: wheel-centre height (m), or the solid axle's centre height (m)",
    ),
    (
        "state.fr.unsprung",
        "",
        "1/s",
        "Unsprung slot fr: wheel-centre height (m), or the solid axle's roll angle (rad)",
    ),
    (
        "state.rl.unsprung",
        "",
        "1/s",
        "Unsprung slot rl: wheel-centre height (m), or the solid axle's centre height (m)",
    ),
    (
        "state.rr.unsprung",
        "",
        "1/s",
        "Unsprung slot rr: wheel-centre height (m), or the solid axle's roll angle (rad)",
    ),
    (
        "state.fl.unsprungRate",
        "",
        "1/s",
        "Rate of state.fl.unsprung (m/s)",
    ),
    (
        "state.fr.unsprungRate",
        "",
        "1/s",
        "Rate of state.fr.unsprung (m/s, or rad/s for a solid axle)",
    ),
    (
        "state.rl.unsprungRate",
        "",
        "1/s",
        "Rate of state.rl.unsprung (m/s)",
    ),
    (
        "state.rr.unsprungRate",
        "",
        "1/s",
        "Rate of state.rr.unsprung (m/s, or rad/s for a solid axle)",
    ),
    ("state.fl.omega", "rad/s", "rad/s2", "Wheel spin speed fl"),
    ("state.fr.omega", "rad/s", "rad/s2", "Wheel spin speed fr"),
    ("state.rl.omega", "rad/s", "rad/s2", "Wheel spin speed rl"),
    ("state.rr.omega", "rad/s", "rad/s2", "Wheel spin speed rr"),
    (
        "state.fl.slipRatio",
        "",
        "1/s",
        "Lagged (transient) slip ratio fl",
    ),
    (
        "state.fr.slipRatio",
        "",
        "1/s",
        "Lagged (transient) slip ratio fr",
    ),
    (
        "state.rl.slipRatio",
        "",
        "1/s",
        "Lagged (transient) slip ratio rl",
    ),
    (
        "state.rr.slipRatio",
        "",
        "1/s",
        "Lagged (transient) slip ratio rr",
    ),
    (
        "state.fl.tanSlipAngle",
        "",
        "1/s",
        "Lagged tangent of the slip angle fl",
    ),
    (
        "state.fr.tanSlipAngle",
        "",
        "1/s",
        "Lagged tangent of the slip angle fr",
    ),
    (
        "state.rl.tanSlipAngle",
        "",
        "1/s",
        "Lagged tangent of the slip angle rl",
    ),
    (
        "state.rr.tanSlipAngle",
        "",
        "1/s",
        "Lagged tangent of the slip angle rr",
    ),
    (
        "state.fl.airDisplacement",
        "m",
        "m/s",
        "Air-spring pipe air displacement fl (truck eq 2.6)",
    ),
    (
        "state.fr.airDisplacement",
        "m",
        "m/s",
        "Air-spring pipe air displacement fr",
    ),
    (
        "state.rl.airDisplacement",
        "m",
        "m/s",
        "Air-spring pipe air displacement rl",
    ),
    (
        "state.rr.airDisplacement",
        "m",
        "m/s",
        "Air-spring pipe air displacement rr",
    ),
    (
        "state.fl.airRate",
        "m/s",
        "m/s2",
        "Air-spring pipe air velocity fl",
    ),
    (
        "state.fr.airRate",
        "m/s",
        "m/s2",
        "Air-spring pipe air velocity fr",
    ),
    (
        "state.rl.airRate",
        "m/s",
        "m/s2",
        "Air-spring pipe air velocity rl",
    ),
    (
        "state.rr.airRate",
        "m/s",
        "m/s2",
        "Air-spring pipe air velocity rr",
    ),
];

/// `der(...)` names, written out because the table holds `&'static str`.
const DER_NAMES: [&str; N_STATES] = [
    "der(state.body.x)",
    "der(state.body.y)",
    "der(state.body.z)",
    "der(state.body.roll)",
    "der(state.body.pitch)",
    "der(state.body.yaw)",
    "der(state.body.u)",
    "der(state.body.v)",
    "der(state.body.w)",
    "der(state.body.p)",
    "der(state.body.q)",
    "der(state.body.r)",
    "der(state.fl.unsprung)",
    "der(state.fr.unsprung)",
    "der(state.rl.unsprung)",
    "der(state.rr.unsprung)",
    "der(state.fl.unsprungRate)",
    "der(state.fr.unsprungRate)",
    "der(state.rl.unsprungRate)",
    "der(state.rr.unsprungRate)",
    "der(state.fl.omega)",
    "der(state.fr.omega)",
    "der(state.rl.omega)",
    "der(state.rr.omega)",
    "der(state.fl.slipRatio)",
    "der(state.fr.slipRatio)",
    "der(state.rl.slipRatio)",
    "der(state.rr.slipRatio)",
    "der(state.fl.tanSlipAngle)",
    "der(state.fr.tanSlipAngle)",
    "der(state.rl.tanSlipAngle)",
    "der(state.rr.tanSlipAngle)",
    "der(state.fl.airDisplacement)",
    "der(state.fr.airDisplacement)",
    "der(state.rl.airDisplacement)",
    "der(state.rr.airDisplacement)",
    "der(state.fl.airRate)",
    "der(state.fr.airRate)",
    "der(state.rl.airRate)",
    "der(state.rr.airRate)",
];

/// First value reference of the states; their derivatives start `DER_OFFSET` above.
const STATE_VR: u32 = 30000;
const DER_OFFSET: u32 = 100;

/// Getters of state k and of its derivative: one function per index (the table holds plain
/// function pointers).
fn state_of<const K: usize>(m: &M) -> f64 {
    m.sim.vehicle.state()[K]
}

fn derivative_of<const K: usize>(m: &M) -> f64 {
    // Refreshed by the glue before any read (`Model::refresh`); NaN only for a vehicle
    // never evaluated, which no reachable state is.
    m.sim
        .vehicle
        .derivative()
        .get(K)
        .copied()
        .unwrap_or(f64::NAN)
}

macro_rules! getters {
    ($($k:literal)*) => {
        [$((state_of::<$k> as fn(&M) -> f64, derivative_of::<$k> as fn(&M) -> f64)),*]
    };
}

/// A state's value and its derivative's, read from the model.
type StateGetters = (fn(&M) -> f64, fn(&M) -> f64);

const GETTERS: [StateGetters; N_STATES] = getters!(
    0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19
    20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39
);

/// The state rows (local, continuous, calculated: the static equilibrium), then their
/// derivatives (the state order is the order of the `der(...)` rows).
pub fn rows() -> Vec<Variable<M>> {
    let local = |vr, name, unit, description, get| {
        real(
            vr,
            name,
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Calculated),
            unit,
            (None, None),
            description,
            get,
            None,
        )
    };
    let mut states = Vec::with_capacity(2 * N_STATES);
    let mut derivatives = Vec::with_capacity(N_STATES);
    for (k, ((name, unit, der_unit, description), (get, der))) in
        STATES.iter().zip(GETTERS).enumerate()
    {
        let vr = STATE_VR + k as u32;
        states.push(local(vr, *name, *unit, *description, get));
        derivatives.push(local(
            vr + DER_OFFSET,
            DER_NAMES[k],
            *der_unit,
            "Time derivative of the state",
            der,
        ));
    }
    states.extend(derivatives);
    states
}

/// Number of event indicators: the roll and pitch limits.
pub const EVENT_INDICATORS: usize = 2;

/// `limit - |angle|` for roll and pitch: they cross zero where the model's validity ends.
pub fn event_indicators(m: &M, z: &mut [f64]) {
    let p = m.sim.vehicle.params();
    let x = m.sim.vehicle.state();
    let values = [
        p.roll_limit - x[idx::ROLL].abs(),
        p.pitch_limit - x[idx::PITCH].abs(),
    ];
    for (slot, v) in z.iter_mut().zip(values) {
        *slot = v;
    }
}

/// The limit a state event found (within a micro-radian: an integrator locates the
/// crossing to its tolerance, on either side), as the message that ends the run.
pub fn limit_reached(m: &M) -> Option<String> {
    let p = m.sim.vehicle.params();
    let x = m.sim.vehicle.state();
    let t = m.sim.time();
    let near = |angle: f64, limit: f64| angle.abs() >= limit - 1e-6;
    if near(x[idx::ROLL], p.roll_limit) {
        return Some(format!(
            "roll {} rad reached vehicle.rollLimit {} rad at t = {t} s, where the model's validity ends (a rollover): simulation terminated",
            x[idx::ROLL],
            p.roll_limit
        ));
    }
    if near(x[idx::PITCH], p.pitch_limit) {
        return Some(format!(
            "pitch {} rad reached vehicle.pitchLimit {} rad at t = {t} s, where the model's validity ends: simulation terminated",
            x[idx::PITCH],
            p.pitch_limit
        ));
    }
    None
}

/// Moves a state `x` at random from a static equilibrium, as far as a vehicle in a hard
/// manoeuvre goes: body attitude and rates, unsprung motion, wheel spin, transient slips,
/// air-spring pipes; `case` 2 also lifts the front-left wheel off the ground (what acts only
/// in contact drops out, what acts only in the air shows).
pub fn move_from_equilibrium(x: &mut [f64], case: usize, rng: &mut Lcg) {
    let mut r = || rng.next_value();
    x[idx::ROLL] += 0.02 * r();
    x[idx::PITCH] += 0.01 * r();
    x[idx::YAW] += 0.3 * r();
    x[idx::Z] += 0.01 * r();
    x[idx::V] += 0.8 * r();
    x[idx::W] += 0.05 * r();
    x[idx::P] += 0.1 * r();
    x[idx::Q] += 0.05 * r();
    x[idx::R] += 0.3 * r();
    for c in 0..4 {
        x[idx::ZU + c] += 0.005 * r();
        x[idx::WU + c] += 0.05 * r();
        x[idx::OMEGA + c] *= 1.0 + 0.03 * r();
        x[idx::KAPPA + c] += 0.03 * r();
        x[idx::ALPHA + c] += 0.04 * r();
        x[idx::AIR_W + c] += 0.002 * r();
        x[idx::AIR_V + c] += 0.01 * r();
    }
    if case == 2 {
        x[idx::ZU] += 0.15;
    }
}

/// A log that drops everything (probes are built without an importer).
struct Quiet;

impl Log for Quiet {
    fn log(&mut self, _level: LogLevel, _category: &'static str, _message: &str) {}
}

/// Deterministic pseudo-random numbers in [-1, 1] (a 64-bit LCG; the probes must be the
/// same on every build, since the XML and its GUID come from them).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next_value(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// A preset at its static equilibrium at 20 m/s, initialised as after
/// fmi2ExitInitializationMode.
pub fn preset_model(preset: Preset) -> Result<M, String> {
    let mut m = M::new(&InstantiateContext {
        instance_name: String::new(),
        resource_dir: None,
    });
    m.setup.preset = preset;
    m.sim.params.initial_speed = 20.0;
    let mut set = SetRecord::default();
    set.insert(50);
    set.insert(6);
    m.evaluate(&set, &mut Quiet)?;
    Ok(m)
}

/// States per vehicle of the probes: an output such as the largest tyre utilisation
/// depends on the wheel that has it, so each wheel must have it at some probe.
const PROBES_PER_VEHICLE: usize = 12;

/// The ModelStructure probes: every preset, each at states moved from its static
/// equilibrium in turn cornering, braking and driving, one wheel off the ground, with
/// inputs that reach every term: steer, drive and brake torques below the lock, road,
/// friction, damper, active forces and crosswind.
pub fn structure_probes() -> Vec<M> {
    let mut rng = Lcg(0x5eed_c4a5_515f_0001);
    let mut probes = Vec::new();
    let mut bases: Vec<M> = Preset::ALL
        .iter()
        .filter_map(|p| preset_model(*p).ok())
        .collect();
    // Air springs on both axles (the truck has them at the rear only): the front air
    // states' couplings exist for a vehicle that has them.
    if let Some(mut m) = bases
        .iter()
        .find(|m| m.setup.preset == Preset::Truck)
        .cloned()
    {
        let p = &mut m.sim.params;
        p.susp[0].spring = p.susp[1].spring.clone();
        if m.sim.initialise(m.start_time).is_ok() {
            bases.push(m);
        }
    }
    for base in bases {
        for case in (0..PROBES_PER_VEHICLE).map(|k| k % 3) {
            let mut m = base.clone();
            let mut x = m.sim.vehicle.state().to_vec();
            move_from_equilibrium(&mut x, case, &mut rng);
            let mut r = || rng.next_value();
            let e = &mut m.sim.external;
            e.steering_wheel_angle = 0.5 * r();
            e.rear_steer_angle = 0.01 * r();
            e.crosswind = 3.0 * r();
            for c in 0..4 {
                e.drive_torque[c] = 100.0 + 50.0 * r();
                e.brake_torque[c] = if case == 1 { 80.0 + 20.0 * r() } else { 0.0 };
                e.road_height[c] = 0.01 * r();
                e.road_height_rate[c] = 0.05 * r();
                e.friction_scale[c] = 1.0 + 0.1 * r();
                e.damper_scale[c] = 1.0 + 0.1 * r();
                e.active_force[c] = 100.0 * r();
            }
            // The tyre rig's inputs off their zero slips, so its outputs depend on each.
            let rig = &mut m.tyre_rig;
            rig.fz = 4000.0 + 500.0 * r();
            rig.kappa = 0.05 * r();
            rig.alpha = 0.05 * r();
            rig.gamma = 0.02 * r();
            rig.vx = 20.0 + 2.0 * r();
            if m.sim.vehicle.set_state(&x).is_ok() {
                m.sim.start_exchange();
                m.refresh();
                probes.push(m);
            }
        }
    }
    probes
}
