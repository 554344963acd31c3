//! Skyhook.fmu: semi-active damping for co-simulation with Chassis.fmu, through its four
//! `susp.*.damperScale` inputs.
//!
//! At each corner the body's vertical velocity is v_b = w + p y - q x (body axes, ISO 8855:
//! x forward, y left, z up; from the Chassis's body.w, rollRate, pitchRate and the corner's
//! position), the damper's extension rate v_rel = -d(travel)/dt (travel is compression
//! positive; differentiated over the communication step, optionally low-passed) and the
//! wheel's v_w = v_b - v_rel. The semi-active damper can only dissipate, so it gives the
//! force an ideal damper to the sky (Karnopp et al. 1974; the overview seed's skyhook)
//! -c_sky v_b on the body when that opposes the extension (v_b v_rel > 0), and the
//! groundhook's -c_ground v_w on the wheel when v_w v_rel < 0; the hybrid blends them with
//! alpha (Ahmadian): c = [alpha c_sky max(v_b v_rel, 0) + (1 - alpha) c_ground max(-v_w v_rel,
//! 0)] / v_rel^2. The on-off law switches between the largest and smallest damping on the
//! same condition. The damping asked for is held between skyhook.minScale and
//! skyhook.maxScale times the passive damper and output as its scale.

fmi2::export!(Skyhook);

use controller_common::{self as cc, lag, real_field, Kind, CORNERS};
use fmi2::model::{DefaultExperiment, InstantiateContext, Log, Model, StepError};
use fmi2::variable::{Accessor, EnumType, Unit, Variable};
use serde::{Deserialize, Serialize};

pub static LAW: EnumType = EnumType {
    name: "DampingLaw",
    description: "Semi-active damping law",
    items: &[
        (
            1,
            "skyhook",
            "damper to the sky on the body velocity (skyhook.hybridShare ignored: 1)",
        ),
        (
            2,
            "groundhook",
            "damper to the ground on the wheel velocity (hybridShare ignored: 0)",
        ),
        (
            3,
            "hybrid",
            "skyhook.hybridShare x skyhook + the rest x groundhook",
        ),
    ],
};

pub static SWITCHING: EnumType = EnumType {
    name: "DampingSwitching",
    description: "How the damping follows the law",
    items: &[
        (
            1,
            "continuous",
            "the damping the law asks for, within the scale limits",
        ),
        (
            2,
            "onOff",
            "the largest damping when the law asks for any, else the smallest",
        ),
    ],
};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Params {
    pub enabled: bool,
    pub law: i32,
    pub switching: i32,
    pub c_sky: f64,
    pub c_ground: f64,
    pub alpha: f64,
    pub min_scale: f64,
    pub max_scale: f64,
    pub filter: f64,
    pub cg_to_front: f64,
    pub wheelbase: f64,
    pub track: [f64; 2],
    pub passive: [f64; 2],
}

impl Default for Params {
    fn default() -> Self {
        Params {
            enabled: true,
            law: 1,
            switching: 1,
            c_sky: 5000.0,
            c_ground: 2500.0,
            alpha: 0.5,
            min_scale: 0.2,
            max_scale: 2.5,
            filter: 0.0,
            cg_to_front: 1.2,
            wheelbase: 2.7,
            track: [1.55, 1.55],
            passive: [2500.0, 2500.0],
        }
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Inputs {
    pub w: f64,
    pub p: f64,
    pub q: f64,
    pub travel: [f64; 4],
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub scale: [f64; 4],
    pub body_velocity: [f64; 4],
    pub extension_rate: [f64; 4],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Skyhook {
    time: f64,
    p: Params,
    u: Inputs,
    o: Outputs,
    /// The travel at the last step, for its rate.
    last_travel: [f64; 4],
}

fn item_setter(ty: &'static EnumType, v: i32) -> Result<i32, String> {
    if ty.items.iter().any(|(k, _, _)| *k == v) {
        Ok(v)
    } else {
        let items: Vec<String> = ty
            .items
            .iter()
            .map(|(k, n, _)| format!("{k} {n}"))
            .collect();
        Err(format!("{v} is not a {} ({})", ty.name, items.join(", ")))
    }
}

fn table() -> Vec<Variable<Skyhook>> {
    use Kind::*;
    type Get = fn(&Skyhook) -> f64;
    type Set = fn(&mut Skyhook, f64) -> Result<(), String>;
    let mut v = vec![
        cc::time(0, |m: &Skyhook| m.time),
        cc::other(
            1,
            "skyhook.enabled",
            Tunable,
            (None, None),
            "Semi-active control on (off: damperScale 1, the passive damper)",
            Accessor::Boolean {
                get: |m| m.p.enabled,
                set: Some(|m, v| {
                    m.p.enabled = v;
                    Ok(())
                }),
            },
        ),
        cc::other(
            2,
            "skyhook.law",
            Tunable,
            (None, None),
            "Semi-active damping law",
            Accessor::Enumeration {
                ty: &LAW,
                get: |m| m.p.law,
                set: Some(|m, v| item_setter(&LAW, v).map(|v| m.p.law = v)),
            },
        ),
        cc::other(
            3,
            "skyhook.switching",
            Tunable,
            (None, None),
            "How the damping follows the law",
            Accessor::Enumeration {
                ty: &SWITCHING,
                get: |m| m.p.switching,
                set: Some(|m, v| item_setter(&SWITCHING, v).map(|v| m.p.switching = v)),
            },
        ),
        real_field!(
            4,
            "skyhook.cSky",
            Tunable,
            cc::NSM,
            (Some(0.0), Some(1e7)),
            "Skyhook damping coefficient (to the sky)",
            p.c_sky
        ),
        real_field!(
            5,
            "skyhook.cGround",
            Tunable,
            cc::NSM,
            (Some(0.0), Some(1e7)),
            "Groundhook damping coefficient (to the ground)",
            p.c_ground
        ),
        real_field!(
            6,
            "skyhook.hybridShare",
            Tunable,
            cc::NONE,
            (Some(0.0), Some(1.0)),
            "Hybrid law: share alpha of the skyhook term",
            p.alpha
        ),
        real_field!(
            7,
            "skyhook.minScale",
            Tunable,
            cc::NONE,
            (Some(0.0), Some(100.0)),
            "Smallest damping, times the passive damper",
            p.min_scale
        ),
        real_field!(
            8,
            "skyhook.maxScale",
            Tunable,
            cc::NONE,
            (Some(0.0), Some(100.0)),
            "Largest damping, times the passive damper",
            p.max_scale
        ),
        real_field!(
            9,
            "skyhook.rateFilter",
            Parameter,
            cc::S,
            (Some(0.0), Some(1.0)),
            "Time constant of the low-pass on the travel rate (0: none)",
            p.filter
        ),
        real_field!(
            10,
            "vehicle.cgToFront",
            Parameter,
            cc::M,
            (Some(0.0), Some(20.0)),
            "Distance of the CG behind the front axle (a): corner positions",
            p.cg_to_front
        ),
        real_field!(
            11,
            "vehicle.wheelbase",
            Parameter,
            cc::M,
            (Some(0.5), Some(20.0)),
            "Wheelbase L: corner positions",
            p.wheelbase
        ),
        real_field!(
            12,
            "susp.front.track",
            Parameter,
            cc::M,
            (Some(0.3), Some(4.0)),
            "Front track: corner positions",
            p.track[0]
        ),
        real_field!(
            13,
            "susp.rear.track",
            Parameter,
            cc::M,
            (Some(0.3), Some(4.0)),
            "Rear track: corner positions",
            p.track[1]
        ),
        real_field!(
            14,
            "susp.front.passiveDamping",
            Parameter,
            cc::NSM,
            (Some(1.0), Some(1e7)),
            "Passive front damper coefficient (Chassis damperScale 1)",
            p.passive[0]
        ),
        real_field!(
            15,
            "susp.rear.passiveDamping",
            Parameter,
            cc::NSM,
            (Some(1.0), Some(1e7)),
            "Passive rear damper coefficient (Chassis damperScale 1)",
            p.passive[1]
        ),
        real_field!(
            20,
            "body.w",
            Input,
            cc::MPS,
            (None, None),
            "Vertical velocity of the CG in body axes, positive up (Chassis body.w)",
            u.w
        ),
        real_field!(
            21,
            "body.rollRate",
            Input,
            cc::RADPS,
            (None, None),
            "Roll rate p, positive right side down (Chassis body.rollRate)",
            u.p
        ),
        real_field!(
            22,
            "body.pitchRate",
            Input,
            cc::RADPS,
            (None, None),
            "Pitch rate q, positive nose down (Chassis body.pitchRate)",
            u.q
        ),
    ];
    const TRAVEL: [&str; 4] = [
        "susp.fl.travel",
        "susp.fr.travel",
        "susp.rl.travel",
        "susp.rr.travel",
    ];
    const SCALE: [&str; 4] = [
        "susp.fl.damperScale",
        "susp.fr.damperScale",
        "susp.rl.damperScale",
        "susp.rr.damperScale",
    ];
    const BODY: [&str; 4] = [
        "skyhook.fl.bodyVelocity",
        "skyhook.fr.bodyVelocity",
        "skyhook.rl.bodyVelocity",
        "skyhook.rr.bodyVelocity",
    ];
    const EXT: [&str; 4] = [
        "skyhook.fl.extensionRate",
        "skyhook.fr.extensionRate",
        "skyhook.rl.extensionRate",
        "skyhook.rr.extensionRate",
    ];
    let travel: [(Get, Set); 4] = [
        (
            |m| m.u.travel[0],
            |m, x| {
                m.u.travel[0] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.travel[1],
            |m, x| {
                m.u.travel[1] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.travel[2],
            |m, x| {
                m.u.travel[2] = x;
                Ok(())
            },
        ),
        (
            |m| m.u.travel[3],
            |m, x| {
                m.u.travel[3] = x;
                Ok(())
            },
        ),
    ];
    let scale: [Get; 4] = [
        |m| m.o.scale[0],
        |m| m.o.scale[1],
        |m| m.o.scale[2],
        |m| m.o.scale[3],
    ];
    let body: [Get; 4] = [
        |m| m.o.body_velocity[0],
        |m| m.o.body_velocity[1],
        |m| m.o.body_velocity[2],
        |m| m.o.body_velocity[3],
    ];
    let ext: [Get; 4] = [
        |m| m.o.extension_rate[0],
        |m| m.o.extension_rate[1],
        |m| m.o.extension_rate[2],
        |m| m.o.extension_rate[3],
    ];
    let none: Set = |_, _| Ok(());
    for k in 0..4 {
        let vr = 30 + 4 * k as u32;
        v.push(cc::real(
            vr,
            TRAVEL[k],
            Input,
            cc::M,
            (None, None),
            "Suspension travel from static, compression positive (Chassis output)",
            travel[k].0,
            travel[k].1,
        ));
        v.push(cc::real(
            vr + 1,
            SCALE[k],
            Output,
            cc::NONE,
            (None, None),
            "Damper scale, 1 = passive (Chassis input)",
            scale[k],
            none,
        ));
        v.push(cc::real(
            vr + 2,
            BODY[k],
            Output,
            cc::MPS,
            (None, None),
            "Body vertical velocity at the corner, positive up",
            body[k],
            none,
        ));
        v.push(cc::real(
            vr + 3,
            EXT[k],
            Output,
            cc::MPS,
            (None, None),
            "Damper extension rate, -d(travel)/dt",
            ext[k],
            none,
        ));
    }
    debug_assert_eq!(CORNERS.len(), 4);
    v
}

impl Skyhook {
    /// Corner k's position (x forward, y left) relative to the CG.
    fn corner(&self, k: usize) -> (f64, f64) {
        let p = &self.p;
        let x = if k < 2 {
            p.cg_to_front
        } else {
            p.cg_to_front - p.wheelbase
        };
        let t = p.track[k / 2];
        (
            x,
            if k.is_multiple_of(2) {
                0.5 * t
            } else {
                -0.5 * t
            },
        )
    }

    /// The damping scale the law asks for at body velocity `vb` and extension rate `vrel`
    /// for a corner with passive damping `c_passive`.
    pub fn scale(p: &Params, vb: f64, vrel: f64, c_passive: f64) -> f64 {
        let alpha = match p.law {
            1 => 1.0,
            2 => 0.0,
            _ => p.alpha,
        };
        let vw = vb - vrel;
        let sky = (vb * vrel).max(0.0);
        let ground = (-vw * vrel).max(0.0);
        let demand = alpha * p.c_sky * sky + (1.0 - alpha) * p.c_ground * ground;
        let (lo, hi) = (p.min_scale, p.max_scale.max(p.min_scale));
        if p.switching == 2 {
            return if demand > 0.0 { hi } else { lo };
        }
        if demand <= 0.0 {
            return lo;
        }
        let v2 = vrel * vrel;
        if demand >= hi * c_passive * v2 {
            hi
        } else {
            (demand / (v2 * c_passive)).max(lo)
        }
    }

    fn control(&mut self, h: f64) {
        for k in 0..4 {
            let (x, y) = self.corner(k);
            let vb = self.u.w + self.u.p * y - self.u.q * x;
            let rate = if h > 0.0 {
                (self.u.travel[k] - self.last_travel[k]) / h
            } else {
                0.0
            };
            let ext = lag(self.o.extension_rate[k], -rate, self.p.filter, h);
            self.o.body_velocity[k] = vb;
            self.o.extension_rate[k] = ext;
            self.o.scale[k] = if self.p.enabled {
                Skyhook::scale(&self.p, vb, ext, self.p.passive[k / 2])
            } else {
                1.0
            };
        }
        self.last_travel = self.u.travel;
    }
}

impl Model for Skyhook {
    const MODEL_NAME: &'static str = "Skyhook";
    const MODEL_IDENTIFIER: &'static str = "Skyhook";
    const DESCRIPTION: &'static str = "Semi-active damping through the per-corner damperScale inputs: skyhook, groundhook or hybrid, continuous or on-off, from body and wheel velocities";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const AUTHOR: &'static str = "Chassis.fmu project";

    fn variables() -> Vec<Variable<Self>> {
        table()
    }
    fn units() -> &'static [Unit] {
        cc::UNITS
    }
    fn enum_types() -> &'static [&'static EnumType] {
        static TYPES: [&EnumType; 2] = [&LAW, &SWITCHING];
        &TYPES
    }
    fn default_experiment() -> DefaultExperiment {
        cc::default_experiment(10.0)
    }
    fn new(_ctx: &InstantiateContext) -> Self {
        Skyhook {
            time: 0.0,
            p: Params::default(),
            u: Inputs::default(),
            o: Outputs {
                scale: [1.0; 4],
                ..Outputs::default()
            },
            last_travel: [0.0; 4],
        }
    }
    fn setup_experiment(&mut self, _tol: Option<f64>, start_time: f64, _stop: Option<f64>) {
        self.time = start_time;
    }
    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        self.last_travel = self.u.travel;
        self.o = Outputs::default();
        self.control(0.0);
        Ok(())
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
    fmi2::description::model_description::<Skyhook>()
}

#[cfg(test)]
mod tests;
