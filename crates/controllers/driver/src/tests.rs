use super::Driver;
use controller_common::harness::Harness;
use fmi2::types::fmi2Status::*;

#[test]
fn table_is_consistent() {
    assert!(
        fmi2::check_table::<Driver>().is_empty(),
        "{:?}",
        fmi2::check_table::<Driver>()
    );
}

/// A kinematic vehicle of wheelbase L whose CG moves along the curvature tan(delta) / L:
/// on it, pure pursuit settles on a circle of radius R at delta = atan(L / R) exactly
/// (the aim point's chord gives sin(alpha) = L_d / (2 R)), with no cross-track error.
#[test]
fn settles_on_a_circle_at_the_kinematic_steer_angle() {
    let d = Harness::<Driver>::new(None);
    let (r, l, ratio, u) = (40.0, 2.7, 16.0, 10.0);
    d.set_int("course.kind", 3);
    d.set("course.radius", r);
    d.set("course.entry", 10.0);
    d.set("course.laps", 1.0);
    d.set("body.speed", u);
    d.set("speed.target", u);
    // Read in Initialization Mode, the length is the course's already.
    assert!((d.get("course.length") - std::f64::consts::TAU * r).abs() < 1e-9);
    assert_eq!(d.exit_init(), fmi2OK);
    let (mut x, mut y, mut psi) = (0.0f64, 0.0f64, 0.0f64);
    let h = 1e-3;
    let mut t = 0.0;
    for _ in 0..18000 {
        let delta = d.get("steer.steeringWheelAngle") / ratio;
        let kappa = delta.tan() / l;
        x += u * psi.cos() * h;
        y += u * psi.sin() * h;
        psi += u * kappa * h;
        d.set("body.X", x);
        d.set("body.Y", y);
        d.set("body.heading", psi);
        assert_eq!(d.step(t, h), fmi2OK);
        t += h;
    }
    let swa = d.get("steer.steeringWheelAngle");
    let expected = ratio * (l / r).atan();
    assert!(
        (swa - expected).abs() < 1e-3 * expected,
        "{swa} vs {expected}"
    );
    assert!(d.get("path.crossTrackError").abs() < 1e-3);
    // Along the circle: 180 s x 10 m/s, less the entry.
    let station = d.get("course.station");
    assert!(
        station > 0.0 && station < d.get("course.length"),
        "{station}"
    );
    assert!((d.get("course.length") - std::f64::consts::TAU * r).abs() < 1e-9);
}

#[test]
fn steering_robot_moves_at_most_at_its_rate() {
    let d = Harness::<Driver>::new(None);
    d.set_int("course.kind", 3);
    d.set("course.radius", 8.0);
    d.set("course.entry", 0.0);
    d.set("steer.maxRate", 2.0);
    d.set("body.speed", 5.0);
    assert_eq!(d.exit_init(), fmi2OK);
    assert_eq!(d.get("steer.steeringWheelAngle"), 0.0);
    // Held at the start of an 8 m circle, the wheel winds up by 2 rad/s x 10 ms per step.
    let mut t = 0.0;
    for k in 1..=5 {
        assert_eq!(d.step(t, 0.01), fmi2OK);
        t += 0.01;
        let swa = d.get("steer.steeringWheelAngle");
        assert!((swa - 0.02 * k as f64).abs() < 1e-12, "{swa}");
    }
}

#[test]
fn pi_speed_control_splits_drive_and_brake_torques() {
    let d = Harness::<Driver>::new(None);
    d.set("speed.target", 20.0);
    d.set("body.speed", 19.0);
    d.set("speed.kp", 2.0);
    d.set("speed.ki", 0.0);
    d.set("drive.frontShare", 0.25);
    assert_eq!(d.exit_init(), fmi2OK);
    // a = 2 m/s2, F = 3000 N, 0.3 m: 900 N.m, a quarter on the front axle.
    assert!((d.get("wheel.fl.driveTorque") - 112.5).abs() < 1e-9);
    assert!((d.get("wheel.rr.driveTorque") - 337.5).abs() < 1e-9);
    assert_eq!(d.get("wheel.fl.brakeTorque"), 0.0);
    d.set("body.speed", 22.0);
    assert_eq!(d.step(0.0, 1e-3), fmi2OK);
    // a = -4 m/s2, F = -6000 N: 1800 N.m of brake, 70 % on the front.
    assert!((d.get("wheel.fr.brakeTorque") - 630.0).abs() < 1e-9);
    assert!((d.get("wheel.rl.brakeTorque") - 270.0).abs() < 1e-9);
    assert_eq!(d.get("wheel.rl.driveTorque"), 0.0);
}

/// Held 1 m left of lane 1's centre line while running straight through the ISO 3888-2
/// track, the 1.8 m wide footprint (0.1 to 1.9 m) touches every cone on lane 1's left
/// boundary (centres 1.265 m), on lane 3's right boundary (1.965 m) and on lane 5's left
/// boundary (2.035 m), none on the right boundaries (-1.265 m): 5 per 12 m or 11 m lane (at
/// most 3 m apart), 15 in all. The largest cross-track error is at the line through lane
/// 3, 0.9 + 0.3 m inside its right boundary: 2.115 + 1.2 - 1 = 2.315 m.
#[test]
fn counts_each_touched_cone_once() {
    let d = Harness::<Driver>::new(None);
    d.set("course.entry", 10.0);
    d.set("body.Y", 1.0);
    d.set("body.speed", 20.0);
    assert_eq!(d.exit_init(), fmi2OK);
    let h = 1e-3;
    for k in 0..5000 {
        d.set("body.X", 20.0 * h * k as f64);
        assert_eq!(d.step(h * k as f64, h), fmi2OK);
    }
    assert_eq!(d.get_int("course.coneHits"), 15);
    assert!(d.get_bool("course.finished"));
    let e = d.get("path.maxAbsCrossTrackError");
    assert!((e - 2.315).abs() < 1e-9, "{e}");
}

#[test]
fn csv_course_from_a_file() {
    let dir = std::env::temp_dir().join(format!("driver-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("line.csv");
    std::fs::write(&good, "X,Y\n0,0\n50,0\n100,5\n").unwrap();
    let d = Harness::<Driver>::new(Some(&dir));
    d.set_int("course.kind", 4);
    assert_eq!(d.set_str("course.file", "line.csv"), fmi2OK);
    assert_eq!(d.exit_init(), fmi2OK);
    let length = 50.0 + 50.0f64.hypot(5.0);
    assert!((d.get("course.length") - length).abs() < 1e-9);
    drop(d);

    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "X,Y\n0,0\n50,zero\n").unwrap();
    let d = Harness::<Driver>::new(None);
    d.set_int("course.kind", 4);
    d.set_str("course.file", bad.to_str().unwrap());
    assert_eq!(d.exit_init(), fmi2Error);
    assert!(d.logged("line 3"), "{:?}", d.log.records());
    drop(d);

    let d = Harness::<Driver>::new(None);
    d.set_int("course.kind", 4);
    assert_eq!(d.exit_init(), fmi2Error);
    assert!(d.logged("needs course.file"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn refuses_a_radius_below_five_metres() {
    let d = Harness::<Driver>::new(None);
    assert_eq!(d.set("course.radius", 2.0), fmi2Error);
    assert!(d.logged("at least 5 m"));
}
