//! Anti-dive and anti-squat: with fraction 1 the links carry all of an axle's share of the
//! pitch load transfer of its own longitudinal force, so that axle's springs do not move.
mod common;

/// Front travel (mean of fl, fr) and rear travel after 1.5 s of front braking or rear drive.
fn travel(anti: [f64; 2], brake_front: bool) -> ([f64; 2], f64) {
    let mut p = common::linear_params();
    for (a, f) in p.susp.iter_mut().zip(anti) {
        a.anti_pitch = f;
    }
    p.initial_speed = 20.0;
    let mut v = common::init(p);
    if brake_front {
        v.inputs.brake_torque = [500.0, 500.0, 0.0, 0.0];
    } else {
        v.inputs.drive_torque = [0.0, 0.0, 400.0, 400.0];
    }
    common::run(&mut v, 1.5, 0.01, |_| {}).expect("run");
    let t = v.out.susp_travel;
    ([0.5 * (t[0] + t[1]), 0.5 * (t[2] + t[3])], v.out.pitch)
}

#[test]
fn full_anti_dive_and_anti_squat_keep_that_axle_still() {
    let (plain, pitch_plain) = travel([0.0, 0.0], true);
    let (anti, pitch_anti) = travel([1.0, 0.0], true);
    println!("front braking: front travel {:.2} mm -> {:.3} mm with anti-dive 1, pitch {:.3} -> {:.3} deg", 1e3 * plain[0], 1e3 * anti[0], pitch_plain.to_degrees(), pitch_anti.to_degrees());
    // Dive: the front compresses and the nose goes down (pitch > 0).
    assert!(plain[0] > 2e-3 && pitch_plain > 0.0);
    assert!(anti[0].abs() < 0.05 * plain[0]);
    let (plain, _) = travel([0.0, 0.0], false);
    let (anti, _) = travel([0.0, 1.0], false);
    println!(
        "rear drive: rear travel {:.2} mm -> {:.3} mm with anti-squat 1",
        1e3 * plain[1],
        1e3 * anti[1]
    );
    assert!(plain[1] > 1e-3);
    assert!(anti[1].abs() < 0.05 * plain[1]);
}
