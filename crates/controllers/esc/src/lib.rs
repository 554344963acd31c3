//! ESC.fmu: electronic stability control for co-simulation with Chassis.fmu.
//!
//! The yaw-rate reference is the linear bicycle model's steady state for the steering the
//! vehicle sees, r_lin = u delta / (L + K u^2) with delta the steering-wheel angle over the
//! steering ratio and K the understeer gradient (the overview seed's delta = L/R + K a_y),
//! bounded by what the road can give, |r_ref| <= mu g / u. Outside a dead band the yaw-rate
//! error asks for a yaw moment M = -k_r (r - r_ref), and a body slip angle beyond its bound
//! adds M = k_beta (beta - beta_lim sign beta), which turns the vehicle back towards its
//! velocity. The moment is made by braking one wheel (ISO 8855: a brake force on the
//! right side turns the vehicle to the right): a moment against the yaw motion (oversteer)
//! brakes the outer front wheel, one with it (understeer) the inner rear wheel, with the
//! brake force 2 |M| / t. While it brakes, the ESC cuts the drive torque it passes on.
//!
//! The ESC sits between a driver (or nothing) and the vehicle: it takes the requested wheel
//! torques as inputs and gives the Chassis its `wheel.*.driveTorque` and
//! `wheel.*.brakeTorque`, the requested brake plus its own. Its brake torques build up
//! through a first-order lag (the hydraulics).

fmi2::export!(Esc);

use controller_common::{self as cc, lag, real_field, Kind};
use fmi2::model::{DefaultExperiment, InstantiateContext, Log, Model, StepError};
use fmi2::variable::{Accessor, EnumType, Unit, Variable};
use serde::{Deserialize, Serialize};

/// Parameters, SI units.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Params {
    pub enabled: bool,
    pub wheelbase: f64,
    pub track: f64,
    pub steer_ratio: f64,
    pub wheel_radius: f64,
    pub gravity: f64,
    pub understeer: f64,
    pub friction: f64,
    pub deadband: f64,
    pub yaw_gain: f64,
    pub sideslip_limit: f64,
    pub sideslip_gain: f64,
    pub min_speed: f64,
    pub max_brake: f64,
    pub brake_tau: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            enabled: true,
            wheelbase: 2.7,
            track: 1.55,
            steer_ratio: 16.0,
            wheel_radius: 0.3,
            gravity: 9.81,
            understeer: 0.0025,
            friction: 0.9,
            deadband: 2f64.to_radians(),
            yaw_gain: 30000.0,
            sideslip_limit: 4f64.to_radians(),
            sideslip_gain: 100000.0,
            min_speed: 5.0,
            max_brake: 3000.0,
            brake_tau: 0.03,
        }
    }
}

/// Inputs: the Chassis's outputs of the same names and the requested wheel torques.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Inputs {
    pub yaw_rate: f64,
    pub u: f64,
    pub sideslip: f64,
    pub steering_wheel_angle: f64,
    pub drive: [f64; 4],
    pub brake: [f64; 4],
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub reference: f64,
    pub moment: f64,
    pub active: bool,
    pub cut: f64,
    /// The ESC's own brake torques (fl, fr, rl, rr).
    pub esc_brake: [f64; 4],
    pub drive: [f64; 4],
    pub brake: [f64; 4],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Esc {
    time: f64,
    p: Params,
    u: Inputs,
    o: Outputs,
}

fn bool_param(vr: u32, name: &'static str, kind: Kind, desc: &'static str) -> Variable<Esc> {
    cc::other(
        vr,
        name,
        kind,
        (None, None),
        desc,
        Accessor::Boolean {
            get: |m| m.p.enabled,
            set: Some(|m, v| {
                m.p.enabled = v;
                Ok(())
            }),
        },
    )
}

fn table() -> Vec<Variable<Esc>> {
    use Kind::*;
    let mut v = vec![
        cc::time(0, |m: &Esc| m.time),
        bool_param(
            1,
            "esc.enabled",
            Tunable,
            "Stability control on (off: the requested torques pass unchanged)",
        ),
        real_field!(
            2,
            "vehicle.wheelbase",
            Parameter,
            cc::M,
            (Some(0.5), Some(20.0)),
            "Wheelbase L of the reference model",
            p.wheelbase
        ),
        real_field!(
            3,
            "vehicle.track",
            Parameter,
            cc::M,
            (Some(0.3), Some(4.0)),
            "Track t: brake force to yaw moment",
            p.track
        ),
        real_field!(
            4,
            "steer.ratio",
            Parameter,
            cc::NONE,
            (Some(1.0), Some(100.0)),
            "Steering ratio, steering-wheel angle / road-wheel angle",
            p.steer_ratio
        ),
        real_field!(
            5,
            "wheel.rollingRadius",
            Parameter,
            cc::M,
            (Some(0.05), Some(3.0)),
            "Rolling radius: brake force to brake torque",
            p.wheel_radius
        ),
        real_field!(
            6,
            "vehicle.gravity",
            Parameter,
            cc::MPS2,
            (Some(0.1), Some(30.0)),
            "Gravitational acceleration",
            p.gravity
        ),
        real_field!(
            7,
            "esc.understeerGradient",
            Parameter,
            cc::UNDERSTEER,
            (Some(-0.1), Some(0.1)),
            "Understeer gradient K of the reference, delta = L/R + K a_y",
            p.understeer
        ),
        real_field!(
            8,
            "esc.friction",
            Tunable,
            cc::NONE,
            (Some(0.05), Some(3.0)),
            "Road friction the reference is bounded by, |r_ref| <= mu g / u",
            p.friction
        ),
        real_field!(
            9,
            "esc.yawRateDeadband",
            Tunable,
            cc::RADPS,
            (Some(0.0), Some(1.0)),
            "Yaw-rate error the ESC lets pass",
            p.deadband
        ),
        real_field!(
            10,
            "esc.yawRateGain",
            Tunable,
            cc::YAW_DAMPING,
            (Some(0.0), Some(1e7)),
            "Yaw moment per yaw-rate error beyond the dead band",
            p.yaw_gain
        ),
        real_field!(
            11,
            "esc.sideslipLimit",
            Tunable,
            cc::RAD,
            (Some(0.0), Some(1.5)),
            "Body slip angle beyond which the slip term acts",
            p.sideslip_limit
        ),
        real_field!(
            12,
            "esc.sideslipGain",
            Tunable,
            cc::NM_PER_RAD,
            (Some(0.0), Some(1e8)),
            "Yaw moment per body slip angle beyond the limit",
            p.sideslip_gain
        ),
        real_field!(
            13,
            "esc.minSpeed",
            Parameter,
            cc::MPS,
            (Some(0.1), Some(100.0)),
            "Below this forward speed the ESC stays off",
            p.min_speed
        ),
        real_field!(
            14,
            "esc.maxBrakeTorque",
            Parameter,
            cc::NM,
            (Some(0.0), Some(100000.0)),
            "Largest brake torque the ESC puts on one wheel",
            p.max_brake
        ),
        real_field!(
            15,
            "esc.brakeTimeConstant",
            Parameter,
            cc::S,
            (Some(0.0), Some(1.0)),
            "Time constant of the brake torque build-up",
            p.brake_tau
        ),
        real_field!(
            20,
            "body.yawRate",
            Input,
            cc::RADPS,
            (None, None),
            "Yaw rate r, positive turning left (Chassis body.yawRate)",
            u.yaw_rate
        ),
        real_field!(
            21,
            "body.u",
            Input,
            cc::MPS,
            (None, None),
            "Forward velocity (Chassis body.u)",
            u.u
        ),
        real_field!(
            22,
            "body.sideslip",
            Input,
            cc::RAD,
            (None, None),
            "Body slip angle, positive moving left of the heading (Chassis body.sideslip)",
            u.sideslip
        ),
        real_field!(
            23,
            "steer.appliedSteeringWheelAngle",
            Input,
            cc::RAD,
            (None, None),
            "Steering-wheel angle the vehicle sees, positive left (Chassis output)",
            u.steering_wheel_angle
        ),
        real_field!(
            50,
            "esc.yawRateReference",
            Output,
            cc::RADPS,
            (None, None),
            "Yaw-rate reference: bicycle model, bounded by mu g / u",
            o.reference
        ),
        real_field!(
            51,
            "esc.yawMomentDemand",
            Output,
            (Some("N.m"), None),
            (None, None),
            "Yaw moment the ESC asks for, positive turning left",
            o.moment
        ),
        cc::other(
            52,
            "esc.active",
            DiscreteOutput,
            (None, None),
            "The ESC asks for a yaw moment",
            Accessor::Boolean {
                get: |m| m.o.active,
                set: None,
            },
        ),
        real_field!(
            53,
            "esc.engineTorqueCut",
            Output,
            cc::NONE,
            (None, None),
            "Share of the requested drive torque cut (1 while active)",
            o.cut
        ),
    ];
    type Get = fn(&Esc) -> f64;
    type Set = fn(&mut Esc, f64) -> Result<(), String>;
    const REQ_DRIVE: [&str; 4] = [
        "request.fl.driveTorque",
        "request.fr.driveTorque",
        "request.rl.driveTorque",
        "request.rr.driveTorque",
    ];
    const REQ_BRAKE: [&str; 4] = [
        "request.fl.brakeTorque",
        "request.fr.brakeTorque",
        "request.rl.brakeTorque",
        "request.rr.brakeTorque",
    ];
    const ESC_BRAKE: [&str; 4] = [
        "esc.fl.brakeTorque",
        "esc.fr.brakeTorque",
        "esc.rl.brakeTorque",
        "esc.rr.brakeTorque",
    ];
    const DRIVE: [&str; 4] = [
        "wheel.fl.driveTorque",
        "wheel.fr.driveTorque",
        "wheel.rl.driveTorque",
        "wheel.rr.driveTorque",
    ];
    const BRAKE: [&str; 4] = [
        "wheel.fl.brakeTorque",
        "wheel.fr.brakeTorque",
        "wheel.rl.brakeTorque",
        "wheel.rr.brakeTorque",
    ];
    let req_drive: [(Get, Set); 4] = [
        (
            |m| m.u.drive[0],
            |m, x| {
                m.u.drive[0] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.drive[1],
            |m, x| {
                m.u.drive[1] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.drive[2],
            |m, x| {
                m.u.drive[2] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.drive[3],
            |m, x| {
                m.u.drive[3] = x;
                Ok(())
            },
        ),
    ];
    let req_brake: [(Get, Set); 4] = [
        (
            |m| m.u.brake[0],
            |m, x| {
                m.u.brake[0] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.brake[1],
            |m, x| {
                m.u.brake[1] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.brake[2],
            |m, x| {
                m.u.brake[2] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.brake[3],
            |m, x| {
                m.u.brake[3] = x;
                Ok(())
            },
        ),
    ];
    let esc_brake: [Get; 4] = [
        |m| m.o.esc_brake[0],
        |m| m.o.esc_brake[1],
        |m| m.o.esc_brake[2],
        |m| m.o.esc_brake[3],
    ];
    let drive: [Get; 4] = [
        |m| m.o.drive[0],
        |m| m.o.drive[1],
        |m| m.o.drive[2],
        |m| m.o.drive[3],
    ];
    let brake: [Get; 4] = [
        |m| m.o.brake[0],
        |m| m.o.brake[1],
        |m| m.o.brake[2],
        |m| m.o.brake[3],
    ];
    let none: Set = |_, _| Ok(());
    for k in 0..4 {
        let vr = 30 + 5 * k as u32;
        v.push(cc::real(
            vr,
            REQ_DRIVE[k],
            Input,
            cc::NM,
            (Some(-100000.0), Some(100000.0)),
            "Requested drive torque (from a driver), positive drives forward",
            req_drive[k].0,
            req_drive[k].1,
        ));
        v.push(cc::real(
            vr + 1,
            REQ_BRAKE[k],
            Input,
            cc::NM,
            (Some(0.0), Some(100000.0)),
            "Requested brake torque (from a driver), >= 0",
            req_brake[k].0,
            req_brake[k].1,
        ));
        v.push(cc::real(
            vr + 2,
            ESC_BRAKE[k],
            Output,
            cc::NM,
            (None, None),
            "Brake torque the ESC adds at this wheel",
            esc_brake[k],
            none,
        ));
        v.push(cc::real(
            vr + 3,
            DRIVE[k],
            Output,
            cc::NM,
            (None, None),
            "Drive torque to the vehicle: the request less the cut (Chassis input)",
            drive[k],
            none,
        ));
        v.push(cc::real(
            vr + 4,
            BRAKE[k],
            Output,
            cc::NM,
            (None, None),
            "Brake torque to the vehicle: the request plus the ESC's (Chassis input)",
            brake[k],
            none,
        ));
    }
    v
}

impl Esc {
    /// The yaw-rate reference for the present inputs.
    pub fn reference(&self) -> f64 {
        let p = &self.p;
        let u = self.u.u;
        if u.abs() < p.min_speed {
            return 0.0;
        }
        let delta = self.u.steering_wheel_angle / p.steer_ratio;
        let linear = u * delta / (p.wheelbase + p.understeer * u * u);
        let bound = p.friction * p.gravity / u.abs();
        linear.clamp(-bound, bound)
    }

    /// The law at the present inputs; the brake torques for the interval `h` that follows.
    fn control(&mut self, h: f64) {
        let p = self.p.clone();
        let r = self.u.yaw_rate;
        let r_ref = self.reference();
        let beyond = |x: f64, band: f64| {
            if x.abs() > band {
                x - band.copysign(x)
            } else {
                0.0
            }
        };
        let on = p.enabled && self.u.u >= p.min_speed;
        let moment = if on {
            -p.yaw_gain * beyond(r - r_ref, p.deadband)
                + p.sideslip_gain * beyond(self.u.sideslip, p.sideslip_limit)
        } else {
            0.0
        };
        let mut demand = [0.0; 4];
        if moment != 0.0 {
            // A negative moment brakes the right side (fr, rr), a positive the left; the
            // front wheel when the moment opposes the yaw motion (oversteer), else the rear.
            let right = moment < 0.0;
            let front = moment * r < 0.0;
            let k = match (front, right) {
                (true, false) => 0,
                (true, true) => 1,
                (false, false) => 2,
                (false, true) => 3,
            };
            let force = 2.0 * moment.abs() / p.track;
            demand[k] = (force * p.wheel_radius).min(p.max_brake);
        }
        for (brake, d) in self.o.esc_brake.iter_mut().zip(demand) {
            *brake = lag(*brake, d, p.brake_tau, h);
        }
        self.o.reference = r_ref;
        self.o.moment = moment;
        self.o.active = moment != 0.0;
        self.o.cut = if self.o.active { 1.0 } else { 0.0 };
        self.pass_on();
    }

    /// The torques to the vehicle from the requests and the ESC's brakes.
    fn pass_on(&mut self) {
        for k in 0..4 {
            self.o.drive[k] = self.u.drive[k] * (1.0 - self.o.cut);
            self.o.brake[k] = self.u.brake[k] + self.o.esc_brake[k];
        }
    }
}

impl Model for Esc {
    const MODEL_NAME: &'static str = "ESC";
    const MODEL_IDENTIFIER: &'static str = "ESC";
    const DESCRIPTION: &'static str = "Electronic stability control: bicycle-model yaw-rate reference bounded by mu g / u, side-slip bound, differential braking through the four wheel brake torques, engine-torque cut";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const AUTHOR: &'static str = "Chassis.fmu project";

    fn variables() -> Vec<Variable<Self>> {
        table()
    }
    fn units() -> &'static [Unit] {
        cc::UNITS
    }
    fn enum_types() -> &'static [&'static EnumType] {
        &[]
    }
    fn default_experiment() -> DefaultExperiment {
        cc::default_experiment(5.0)
    }
    fn new(_ctx: &InstantiateContext) -> Self {
        Esc {
            time: 0.0,
            p: Params::default(),
            u: Inputs::default(),
            o: Outputs::default(),
        }
    }
    fn setup_experiment(&mut self, _tol: Option<f64>, start_time: f64, _stop: Option<f64>) {
        self.time = start_time;
    }
    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        self.o = Outputs::default();
        self.control(0.0);
        Ok(())
    }
    /// The requested torques pass on at once (direct feedthrough); the ESC's own part
    /// changes only at steps.
    fn after_set(&mut self) {
        self.pass_on();
    }
    fn do_step(
        &mut self,
        current_time: f64,
        step: f64,
        _log: &mut dyn Log,
    ) -> Result<(), StepError> {
        self.control(step);
        self.time = current_time + step;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.time
    }
}

/// The generated `modelDescription.xml`.
pub fn model_description_xml() -> String {
    fmi2::description::model_description::<Esc>()
}

#[cfg(test)]
mod tests;
