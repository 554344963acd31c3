//! Directional derivatives and the ModelStructure `dependencies` of Chassis.fmu, through
//! the generic FMI functions (the path of the exported C functions), on states of every
//! preset (and the truck with air springs on both axles) moved at random from the static
//! equilibrium: cornering, braking, and the front-left wheel off the ground.
//!
//! - fmi2GetDirectionalDerivative equals this test's own central differences (states moved
//!   with fmi2SetContinuousStates, inputs with fmi2SetReal, unknowns read with
//!   fmi2GetReal) within 1e-6 relative: `|dd - fd| <= 1e-6 (|fd| + |f| / s)`, `f` the
//!   unknown's value and `s` the known's scale (|value|, at least 1), i.e. 1e-6 of the
//!   change of the unknown when the known moves by its own size;
//! - every non-zero of the Jacobian (a difference not exactly 0) is a declared dependency,
//!   and every declared dependency is non-zero at one of these states.

mod common;

use chassis::exchange::{move_from_equilibrium, Lcg};
use chassis::Chassis;
use common::{enum_value, row, table};
use fmi2::api;
use fmi2::log::MemorySink;
use fmi2::types::fmi2Status::*;
use fmi2::types::*;
use fmi2::variable::{Accessor, Causality, Variability};
use std::collections::BTreeSet;

struct Me {
    c: fmi2Component,
    log: MemorySink,
}

impl Drop for Me {
    fn drop(&mut self) {
        unsafe { api::fmi2FreeInstance::<Chassis>(self.c) }
    }
}

impl Me {
    fn set_real(&self, name: &str, x: f64) {
        let s = unsafe { api::fmi2SetReal::<Chassis>(self.c, &row(name).vr, 1, &x) };
        assert_eq!(s, fmi2OK, "set {name}: {:?}", self.log.records());
    }
    fn set_int(&self, name: &str, x: i32) {
        let s = unsafe { api::fmi2SetInteger::<Chassis>(self.c, &row(name).vr, 1, &x) };
        assert_eq!(s, fmi2OK, "set {name}: {:?}", self.log.records());
    }
    fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            api::fmi2GetReal::<Chassis>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        assert_eq!(s, fmi2OK, "{:?}", self.log.records());
        out
    }
    fn states(&self) -> Vec<f64> {
        let mut x = vec![0.0; 40];
        let s = unsafe { api::fmi2GetContinuousStates::<Chassis>(self.c, x.as_mut_ptr(), 40) };
        assert_eq!(s, fmi2OK);
        x
    }
    fn set_states(&self, x: &[f64]) {
        let s = unsafe { api::fmi2SetContinuousStates::<Chassis>(self.c, x.as_ptr(), x.len()) };
        assert_eq!(s, fmi2OK, "{:?}", self.log.records());
    }
    fn dd(&self, unknowns: &[u32], known: u32) -> Vec<f64> {
        let mut out = vec![f64::NAN; unknowns.len()];
        let s = unsafe {
            api::fmi2GetDirectionalDerivative::<Chassis>(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &known,
                1,
                &1.0,
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, fmi2OK, "{:?}", self.log.records());
        out
    }
}

/// Preset `preset` at 20 m/s in Continuous-Time Mode at t = 0, the inputs set at random
/// for `case` (1: braking); `front_air`: the rear air springs copied to the front.
fn instance(preset: &str, front_air: bool, case: usize, rng: &mut Lcg) -> Me {
    let log = MemorySink::default();
    let guid = fmi2::guid::<Chassis>();
    let c = api::instantiate_with_sink::<Chassis>(
        Some("jacobian"),
        fmi2Type::fmi2ModelExchange,
        Some(&guid),
        None,
        Box::new(log.clone()),
        true,
    );
    assert!(!c.is_null());
    let me = Me { c, log };
    me.set_int("vehicle.preset", enum_value("vehicle.preset", preset));
    me.set_real("vehicle.initialSpeed", 20.0);
    for v in inputs() {
        let mut r = || rng.next_value();
        let x = match v.rsplit('.').next().unwrap() {
            "steeringWheelAngle" => 0.5 * r(),
            "rearAngle" => 0.01 * r(),
            "crosswind" => 3.0 * r(),
            "driveTorque" => 100.0 + 50.0 * r(),
            "brakeTorque" if case == 1 => 80.0 + 20.0 * r(),
            "brakeTorque" => 0.0,
            "height" => 0.01 * r(),
            "heightRate" => 0.05 * r(),
            "frictionScale" | "damperScale" => 1.0 + 0.1 * r(),
            "activeForce" => 100.0 * r(),
            // The tyre rig (tyreRig.*), off its zero slips.
            "Fz" => 4000.0 + 500.0 * r(),
            "slipRatio" => 0.05 * r(),
            "slipAngle" => 0.05 * r(),
            "camber" => 0.02 * r(),
            "speed" => 20.0 + 2.0 * r(),
            other => panic!("no test value for the input {other}"),
        };
        me.set_real(v, x);
    }
    unsafe {
        assert_eq!(
            api::fmi2SetupExperiment::<Chassis>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(api::fmi2EnterInitializationMode::<Chassis>(c), fmi2OK);
    }
    if front_air {
        for v in table() {
            let Some(rest) = v.name.strip_prefix("susp.rear.") else {
                continue;
            };
            if !(rest.starts_with("spring") || rest.starts_with("air.")) || rest == "springTrack" {
                continue;
            }
            let front = format!("susp.front.{rest}");
            match v.accessor {
                Accessor::Real { .. } => {
                    let x = me.reals(&[v.vr])[0];
                    me.set_real(&front, x);
                }
                Accessor::Enumeration { get: _, .. } | Accessor::Integer { .. } => {
                    let mut x = 0;
                    unsafe { api::fmi2GetInteger::<Chassis>(c, &v.vr, 1, &mut x) };
                    me.set_int(&front, x);
                }
                _ => {}
            }
        }
    }
    let mut info = fmi2EventInfo::default();
    unsafe {
        assert_eq!(
            api::fmi2ExitInitializationMode::<Chassis>(c),
            fmi2OK,
            "{:?}",
            me.log.records()
        );
        assert_eq!(api::fmi2NewDiscreteStates::<Chassis>(c, &mut info), fmi2OK);
        assert_eq!(api::fmi2EnterContinuousTimeMode::<Chassis>(c), fmi2OK);
    }
    me
}

fn inputs() -> Vec<&'static str> {
    table()
        .iter()
        .filter(|v| v.causality == Causality::Input && v.variability == Variability::Continuous)
        .map(|v| v.name)
        .collect()
}

/// The state moved at random from the equilibrium as the FMU's probes move theirs, with
/// another seed.
fn moved(x0: &[f64], case: usize, rng: &mut Lcg) -> Vec<f64> {
    let mut x = x0.to_vec();
    move_from_equilibrium(&mut x, case, rng);
    x
}

/// (unknown index, known index) pairs of the ModelStructure, 1-based as in the XML; and
/// the unknowns (Outputs and Derivatives) that declare dependencies.
fn declared() -> (BTreeSet<(usize, usize)>, Vec<usize>) {
    let xml = chassis::model_description_xml();
    let mut pairs = BTreeSet::new();
    let mut unknowns = Vec::new();
    let structure =
        &xml[xml.find("<ModelStructure>").unwrap()..xml.find("<InitialUnknowns>").unwrap()];
    for line in structure.lines() {
        let Some(rest) = line.trim().strip_prefix("<Unknown index=\"") else {
            continue;
        };
        let (index, rest) = rest.split_once('"').unwrap();
        let Some(deps) = rest.strip_prefix(" dependencies=\"") else {
            continue;
        };
        let deps = deps.split_once('"').unwrap().0;
        let i: usize = index.parse().unwrap();
        unknowns.push(i);
        for d in deps.split_whitespace() {
            pairs.insert((i, d.parse().unwrap()));
        }
    }
    (pairs, unknowns)
}

#[test]
fn directional_derivatives_equal_central_differences_and_the_dependencies_are_the_sparsity() {
    let t = table();
    fmi2::description::dependencies::<Chassis>().expect("the probes evaluate");
    let (declared, unknown_idx) = declared();
    assert!(!declared.is_empty());
    let unknown_vrs: Vec<u32> = unknown_idx.iter().map(|i| t[i - 1].vr).collect();
    let state_idx: Vec<usize> = (0..t.len())
        .filter(|k| t[*k].name.starts_with("state."))
        .map(|k| k + 1)
        .collect();
    assert_eq!(state_idx.len(), 40);
    let input_idx: Vec<usize> = inputs()
        .iter()
        .map(|n| t.iter().position(|v| v.name == *n).unwrap() + 1)
        .collect();

    let mut rng = Lcg(0x7e_570f_d1ff_0002);
    let mut seen = BTreeSet::new();
    let mut worst = (0.0, String::new());
    let mut points = 0;
    let bases = [
        ("passengerCar", false),
        ("smallSuv", false),
        ("mediumSuv", false),
        ("truck", false),
        ("pickup", false),
        ("truck", true),
    ];
    for (preset, front_air) in bases {
        for case in (0..12).map(|k| k % 3) {
            let me = instance(preset, front_air, case, &mut rng);
            let x = moved(&me.states(), case, &mut rng);
            me.set_states(&x);
            points += 1;
            let f0 = me.reals(&unknown_vrs);
            // (row, step, the unknowns at the known moved by a given amount)
            #[allow(clippy::type_complexity)]
            let mut columns: Vec<(usize, f64, Box<dyn Fn(f64) -> Vec<f64> + '_>)> = Vec::new();
            let vrs = &unknown_vrs;
            for (j, k) in state_idx.iter().enumerate() {
                let me = &me;
                let x = x.clone();
                columns.push((
                    *k,
                    x[j].abs().max(1.0),
                    Box::new(move |h| {
                        let mut y = x.clone();
                        y[j] += h;
                        me.set_states(&y);
                        let v = me.reals(vrs);
                        me.set_states(&x);
                        v
                    }),
                ));
            }
            for k in &input_idx {
                let me = &me;
                let name = t[k - 1].name;
                let u0 = me.reals(&[t[k - 1].vr])[0];
                columns.push((
                    *k,
                    u0.abs().max(1.0),
                    Box::new(move |h| {
                        me.set_real(name, u0 + h);
                        let v = me.reals(vrs);
                        me.set_real(name, u0);
                        v
                    }),
                ));
            }
            for (k, scale, eval) in &columns {
                let h = 1e-6 * scale;
                // An input at the lower bound of its range (a brake torque of 0) moves up
                // only: the one-sided second-order difference (-3 f(0) + 4 f(h) - f(2h)) / 2h.
                let v = &t[k - 1];
                let at_bound =
                    v.causality == Causality::Input && v.min == Some(me.reals(&[v.vr])[0]);
                let (plus, minus, fds): (Vec<f64>, Vec<f64>, Vec<f64>) = if at_bound {
                    let (p1, p2) = (eval(h), eval(2.0 * h));
                    let fd = (0..p1.len())
                        .map(|i| (-3.0 * f0[i] + 4.0 * p1[i] - p2[i]) / (2.0 * h))
                        .collect();
                    (p1, f0.clone(), fd)
                } else {
                    let (p, m) = (eval(h), eval(-h));
                    let fd = (0..p.len()).map(|i| (p[i] - m[i]) / (2.0 * h)).collect();
                    (p, m, fd)
                };
                let dd = me.dd(&unknown_vrs, t[k - 1].vr);
                for (i, u) in unknown_idx.iter().enumerate() {
                    let fd = fds[i];
                    if plus[i] != minus[i] {
                        seen.insert((*u, *k));
                        assert!(
                            declared.contains(&(*u, *k)),
                            "{} depends on {} at {preset} case {case} (d = {fd:e}) but does not declare it",
                            t[u - 1].name,
                            t[k - 1].name
                        );
                    }
                    let allowed = 1e-6 * (fd.abs() + f0[i].abs() / scale);
                    let err = (dd[i] - fd).abs();
                    if allowed > 0.0 && err / allowed > worst.0 {
                        worst = (
                            err / allowed,
                            format!(
                                "d {} / d {} at {preset} case {case}: {} vs {fd}",
                                t[u - 1].name,
                                t[k - 1].name,
                                dd[i]
                            ),
                        );
                    }
                    if allowed == 0.0 {
                        assert_eq!(dd[i], 0.0, "d {} / d {}", t[u - 1].name, t[k - 1].name);
                    }
                }
            }
        }
    }
    eprintln!("{points} states, {} declared dependencies, worst directional derivative at {:.3} of its tolerance: {}", declared.len(), worst.0, worst.1);
    assert!(
        worst.0 <= 1.0,
        "worst directional derivative at {:.3} of its tolerance: {}",
        worst.0,
        worst.1
    );
    let never: Vec<String> = declared
        .difference(&seen)
        .map(|(u, k)| format!("{} <- {}", t[u - 1].name, t[k - 1].name))
        .collect();
    assert!(
        never.is_empty(),
        "declared but zero at all {points} states: {never:?}"
    );
}
