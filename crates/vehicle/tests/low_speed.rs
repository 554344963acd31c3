//! Low-speed robustness: full-lock parking turn from rest and reversing stay finite and
//! behave (the car turns the way it is steered, reverses when driven backwards).
mod common;

use vehicle::Params;

#[test]
fn full_lock_parking_turn_from_rest() {
    let mut v = common::init(Params::default());
    let lock = 8.0; // steering wheel, rad: 0.5 rad at the road wheels
    common::run(&mut v, 10.0, 0.01, |v| {
        v.inputs.steering_wheel_angle = lock;
        // Creep torque held to about 1.5 m/s.
        let t = 300.0 * (1.5 - v.out.u);
        v.inputs.drive_torque = [0.0, 0.0, t, t];
        assert!(v.state().iter().all(|s| s.is_finite()));
    })
    .expect("parking");
    let o = &v.out;
    let radius = o.u / o.yaw_rate;
    println!(
        "full lock at {:.2} m/s: yaw rate {:.3} rad/s, radius {radius:.2} m, steer {:?}",
        o.u, o.yaw_rate, o.steer_angle
    );
    // Ackermann-ish radius L / tan(0.5) = 4.9 m; left lock turns left.
    assert!(o.yaw_rate > 0.0 && radius > 4.0 && radius < 6.5);
}

#[test]
fn reversing_with_steer() {
    let mut v = common::init(Params::default());
    common::run(&mut v, 8.0, 0.01, |v| {
        v.inputs.steering_wheel_angle = 2.0;
        let t = 300.0 * (-2.0 - v.out.u);
        v.inputs.drive_torque = [0.0, 0.0, t, t];
        assert!(v.state().iter().all(|s| s.is_finite()));
    })
    .expect("reverse");
    let o = &v.out;
    println!(
        "reversing: u {:.3} m/s, yaw rate {:.4} rad/s, omega {:?}",
        o.u, o.yaw_rate, o.omega
    );
    // Reversing with left steer turns the heading to the right (negative yaw rate).
    assert!(o.u < -1.5 && o.yaw_rate < 0.0 && o.omega.iter().all(|w| *w < 0.0));
}
