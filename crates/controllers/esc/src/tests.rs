use super::Esc;
use controller_common::harness::Harness;
use fmi2::types::fmi2Status::*;

#[test]
fn table_is_consistent() {
    assert!(
        fmi2::check_table::<Esc>().is_empty(),
        "{:?}",
        fmi2::check_table::<Esc>()
    );
}

fn esc() -> Harness<Esc> {
    let e = Harness::<Esc>::new(None);
    e.set("esc.brakeTimeConstant", 0.0);
    e.set("esc.yawRateDeadband", 0.0);
    e.set("esc.sideslipGain", 0.0);
    e
}

/// The reference is the bicycle model's u delta / (L + K u^2), cut at mu g / u.
#[test]
fn yaw_rate_reference_is_the_bounded_bicycle_model() {
    let e = esc();
    e.set("body.u", 20.0);
    e.set("steer.appliedSteeringWheelAngle", 0.32); // 0.02 rad at the road wheels
    assert_eq!(e.exit_init(), fmi2OK);
    let expected = 20.0 * 0.02 / (2.7 + 0.0025 * 400.0);
    assert!((e.get("esc.yawRateReference") - expected).abs() < 1e-12);
    e.set("steer.appliedSteeringWheelAngle", 3.2);
    assert_eq!(e.step(0.0, 1e-3), fmi2OK);
    assert!((e.get("esc.yawRateReference") - 0.9 * 9.81 / 20.0).abs() < 1e-12);
}

/// Turning left (reference 0.1081 rad/s) at 0.3 rad/s: oversteer, a negative moment of
/// 30000 x 0.1919 N.m, made by the outer (right) front wheel with 2 |M| / t x r_w.
#[test]
fn oversteer_brakes_the_outer_front_wheel_and_cuts_the_drive() {
    let e = esc();
    e.set("body.u", 20.0);
    e.set("steer.appliedSteeringWheelAngle", 0.32);
    e.set("request.rl.driveTorque", 200.0);
    e.set("request.fl.brakeTorque", 50.0);
    e.set("body.yawRate", 0.3);
    assert_eq!(e.exit_init(), fmi2OK);
    let r_ref = e.get("esc.yawRateReference");
    let m = -30000.0 * (0.3 - r_ref);
    assert!((e.get("esc.yawMomentDemand") - m).abs() < 1e-9);
    let torque = (2.0 * m.abs() / 1.55 * 0.3).min(3000.0);
    assert!(
        (e.get("esc.fr.brakeTorque") - torque).abs() < 1e-9,
        "{}",
        e.get("esc.fr.brakeTorque")
    );
    assert_eq!(e.get("esc.fl.brakeTorque"), 0.0);
    assert_eq!(e.get("wheel.fl.brakeTorque"), 50.0);
    assert!((e.get("wheel.fr.brakeTorque") - torque).abs() < 1e-9);
    assert!(e.get_bool("esc.active"));
    assert_eq!(e.get("wheel.rl.driveTorque"), 0.0);
}

/// Turning left at less yaw rate than the reference: understeer, the inner (left) rear
/// wheel brakes.
#[test]
fn understeer_brakes_the_inner_rear_wheel() {
    let e = esc();
    e.set("body.u", 20.0);
    e.set("steer.appliedSteeringWheelAngle", 0.32);
    e.set("body.yawRate", 0.1);
    assert_eq!(e.exit_init(), fmi2OK);
    let m = e.get("esc.yawMomentDemand");
    assert!(m > 0.0);
    assert!((e.get("esc.rl.brakeTorque") - 2.0 * m / 1.55 * 0.3).abs() < 1e-9);
    for w in ["fl", "fr", "rr"] {
        assert_eq!(e.get(&format!("esc.{w}.brakeTorque")), 0.0);
    }
}

/// The brake torque builds up as 1 - exp(-t / tau).
#[test]
fn brake_torque_builds_up_through_the_lag() {
    let e = Harness::<Esc>::new(None);
    e.set("esc.yawRateDeadband", 0.0);
    e.set("esc.sideslipGain", 0.0);
    e.set("esc.maxBrakeTorque", 1000.0);
    e.set("body.u", 20.0);
    e.set("body.yawRate", -1.0);
    assert_eq!(e.exit_init(), fmi2OK);
    assert_eq!(e.get("esc.fl.brakeTorque"), 0.0);
    let mut t = 0.0;
    for _ in 0..30 {
        assert_eq!(e.step(t, 1e-3), fmi2OK);
        t += 1e-3;
    }
    let expected = 1000.0 * (1.0 - (-1.0f64).exp());
    assert!(
        (e.get("esc.fl.brakeTorque") - expected).abs() < 1e-9,
        "{}",
        e.get("esc.fl.brakeTorque")
    );
}

#[test]
fn off_or_slow_passes_the_requests_unchanged() {
    let e = esc();
    e.set_bool("esc.enabled", false);
    e.set("body.u", 20.0);
    e.set("body.yawRate", 0.5);
    e.set("request.fr.driveTorque", 120.0);
    e.set("request.rr.brakeTorque", 80.0);
    assert_eq!(e.exit_init(), fmi2OK);
    assert!(!e.get_bool("esc.active"));
    assert_eq!(e.get("wheel.fr.driveTorque"), 120.0);
    assert_eq!(e.get("wheel.rr.brakeTorque"), 80.0);
    // Switched on between steps it acts; below esc.minSpeed it does not.
    e.set_bool("esc.enabled", true);
    assert_eq!(e.step(0.0, 1e-3), fmi2OK);
    assert!(e.get_bool("esc.active"));
    e.set("body.u", 3.0);
    assert_eq!(e.step(1e-3, 1e-3), fmi2OK);
    assert!(!e.get_bool("esc.active"));
    assert_eq!(e.get("wheel.fr.driveTorque"), 120.0);
}

/// A body slip angle past the limit turns the vehicle back towards its velocity: at
/// beta = -10 deg (sliding right of the heading, as an oversteering left turn does) the
/// moment is negative.
#[test]
fn sideslip_beyond_its_bound_asks_for_a_moment_against_it() {
    let e = Harness::<Esc>::new(None);
    e.set("esc.yawRateGain", 0.0);
    e.set("body.u", 20.0);
    e.set("body.sideslip", -10f64.to_radians());
    assert_eq!(e.exit_init(), fmi2OK);
    let m = e.get("esc.yawMomentDemand");
    assert!((m - 100000.0 * (-6f64).to_radians()).abs() < 1e-6, "{m}");
}
