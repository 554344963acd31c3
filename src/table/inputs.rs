//! Inputs (value references 10000-10999): steering, crosswind and the per-corner torques,
//! road and suspension actuators (`vehicle::Inputs`).

use super::*;

/// Inputs of corner `$c` named `$cn`, value references from `$b`.
#[rustfmt::skip]
macro_rules! corner_inputs {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![
            i!($b, concat!("wheel.", $cn, ".driveTorque"), "N.m", -1e5, 1e5, "Drive torque, positive drives forward", drive_torque[$c]),
            i!($b + 1, concat!("wheel.", $cn, ".brakeTorque"), "N.m", 0.0, 1e5, "Brake torque capacity, opposes rotation and holds a stopped wheel", brake_torque[$c]),
            i!($b + 2, concat!("road.", $cn, ".height"), "m", -10.0, 10.0, "Road height under the wheel, positive up", road_height[$c]),
            i!($b + 3, concat!("road.", $cn, ".heightRate"), "m/s", -100.0, 100.0, "Rate of the road height (for tyre damping)", road_height_rate[$c]),
            i!($b + 4, concat!("road.", $cn, ".frictionScale"), "", 0.0, 5.0, "Friction scale at the wheel, 1 = nominal", friction_scale[$c]),
            i!($b + 5, concat!("susp.", $cn, ".damperScale"), "", 0.0, 100.0, "Semi-active damper scale (1 = passive)", damper_scale[$c]),
            i!($b + 6, concat!("susp.", $cn, ".activeForce"), "N", -1e6, 1e6, "Active suspension force, positive pushes body up and wheel down", active_force[$c]),
        ]
    };
}

/// The whole-vehicle inputs.
#[rustfmt::skip]
pub(super) fn vehicle_rows() -> Vec<Variable<M>> {
    vec![
        i!(10000, "steer.steeringWheelAngle", "rad", -20.0, 20.0, "Steering-wheel angle, positive steers left", steering_wheel_angle),
        i!(10001, "steer.rearAngle", "rad", -1.0, 1.0, "Rear road-wheel steer angle (4WS), positive left", rear_steer_angle),
        i!(10002, "aero.crosswind", "m/s", -100.0, 100.0, "Wind velocity along the vehicle's +y", crosswind),
    ]
}

/// The per-corner inputs.
pub(super) fn corner_rows() -> Vec<Variable<M>> {
    let mut t = Vec::new();
    t.extend(corner_inputs!(0, "fl", 10100));
    t.extend(corner_inputs!(1, "fr", 10120));
    t.extend(corner_inputs!(2, "rl", 10140));
    t.extend(corner_inputs!(3, "rr", 10160));
    t
}
