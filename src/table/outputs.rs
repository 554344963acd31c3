//! Outputs of the vehicle (value references 20000-20999), per corner (21000-21999) and per
//! axle (22000-22999), read from `vehicle::Outputs`.

use super::*;

/// Outputs of corner `$c` named `$cn`, value references from `$b`.
#[rustfmt::skip]
macro_rules! corner_outputs {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![
            o!($b, concat!("tyre.", $cn, ".Fx"), "N", "Tyre longitudinal force (wheel axes)", fx[$c]),
            o!($b + 1, concat!("tyre.", $cn, ".Fy"), "N", "Tyre lateral force (wheel axes)", fy[$c]),
            o!($b + 2, concat!("tyre.", $cn, ".Fz"), "N", "Tyre vertical load", fz[$c]),
            o!($b + 3, concat!("tyre.", $cn, ".Mz"), "N.m", "Tyre aligning moment", mz[$c]),
            o!($b + 4, concat!("tyre.", $cn, ".slipRatio"), "", "Lagged longitudinal slip ratio", slip_ratio[$c]),
            o!($b + 5, concat!("tyre.", $cn, ".slipAngle"), "rad", "Lagged slip angle, positive gives positive Fy", slip_angle[$c]),
            o!($b + 6, concat!("tyre.", $cn, ".contactGap"), "m", "Gap between tyre and road (0 in contact)", contact_gap[$c]),
            o!($b + 7, concat!("tyre.", $cn, ".eta"), "", "Friction utilisation hypot(Fx, Fy)/(mu_peak Fz) (truck eq 2.17)", eta[$c]),
            Variable {
                vr: $b + 8,
                name: concat!("tyre.", $cn, ".liftOff"),
                causality: Causality::Output,
                variability: Variability::Discrete,
                initial: Some(Initial::Calculated),
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                description: "Wheel lifted off the road (Fz = 0)",
                accessor: Accessor::Boolean {
                    get: |m| m.sim.vehicle.out.lift_off[$c],
                    set: None,
                },
            },
            o!($b + 10, concat!("wheel.", $cn, ".omega"), "rad/s", "Wheel spin speed, positive rolling forward", omega[$c]),
            o!($b + 11, concat!("steer.", $cn, ".angle"), "rad", "Road-wheel steer angle after Ackermann and compliance", steer_angle[$c]),
            o!($b + 20, concat!("susp.", $cn, ".travel"), "m", "Suspension travel from static, compression positive", susp_travel[$c]),
            o!($b + 21, concat!("susp.", $cn, ".springForce"), "N", "Spring force incl. preload and stops, compression positive", spring_force[$c]),
            o!($b + 22, concat!("susp.", $cn, ".damperForce"), "N", "Damper force, positive pushes the body up", damper_force[$c]),
            o!($b + 23, concat!("susp.", $cn, ".airPressure"), "Pa", "Absolute air-spring pressure (0 without air spring)", air_pressure[$c]),
            out($b + 40, concat!("wheel.", $cn, ".appliedDriveTorque"), "N.m", "Drive torque the wheel sees: input plus built-in speed control", |m| m.sim.vehicle.inputs.drive_torque[$c]),
            out($b + 41, concat!("wheel.", $cn, ".appliedBrakeTorque"), "N.m", "Brake torque capacity the wheel sees: input plus built-in speed control", |m| m.sim.vehicle.inputs.brake_torque[$c]),
            o!($b + 24, concat!("susp.", $cn, ".jackingForce"), "N", "Jacking force of the links on the body, F_y tan(gamma) (Hac eq 1), positive lifts", jacking_force[$c]),
        ]
    };
}

/// The whole-vehicle outputs.
#[rustfmt::skip]
pub(super) fn vehicle_rows() -> Vec<Variable<M>> {
    vec![
        // Vehicle outputs.
        o!(20000, "body.ax", "m/s2", "Longitudinal acceleration in body axes", ax),
        o!(20001, "body.ay", "m/s2", "Lateral acceleration dv/dt + u r (truck eq 2.15)", ay),
        o!(20017, "body.az", "m/s2", "Vertical acceleration dw/dt + p v - q u in body axes, positive up", az),
        o!(20002, "body.sideslip", "rad", "Body slip angle atan2(v, u), positive moving left of the heading", beta),
        o!(20003, "body.u", "m/s", "Forward velocity of the sprung-mass CG in body axes", u),
        o!(20004, "body.v", "m/s", "Lateral velocity in body axes", v),
        o!(20005, "body.w", "m/s", "Vertical velocity in body axes", w),
        o!(20006, "body.rollRate", "rad/s", "Roll rate p (body axes)", roll_rate),
        o!(20007, "body.pitchRate", "rad/s", "Pitch rate q (body axes)", pitch_rate),
        o!(20008, "body.yawRate", "rad/s", "Yaw rate r (body axes), positive turning left", yaw_rate),
        o!(20009, "body.roll", "rad", "Roll angle, positive right side down", roll),
        o!(20010, "body.pitch", "rad", "Pitch angle, positive nose down", pitch),
        o!(20011, "body.heave", "m", "Heave of the sprung-mass CG above its static height", heave),
        o!(20012, "body.speed", "m/s", "Horizontal speed of the sprung-mass CG", speed),
        o!(20013, "body.X", "m", "Global X of the sprung-mass CG", x),
        o!(20014, "body.Y", "m", "Global Y of the sprung-mass CG", y),
        o!(20015, "body.Z", "m", "Global Z of the sprung-mass CG", z),
        o!(20016, "body.heading", "rad", "Heading (yaw angle)", heading),
        o!(20100, "steer.rackForce", "N", "Rack force holding the front wheels, positive pushes them left", rack_force),
        o!(20101, "steer.wheelTorque", "N.m", "Steering-wheel torque for an ideal gear", steering_wheel_torque),
        o!(20200, "tyre.etaMax", "", "Largest friction utilisation of the four wheels", eta_max),
        out(20300, "steer.appliedSteeringWheelAngle", "rad", "Steering-wheel angle the vehicle sees: input plus built-in program", |m| m.sim.vehicle.inputs.steering_wheel_angle),
    ]
}

/// The per-axle outputs.
#[rustfmt::skip]
pub(super) fn axle_rows() -> Vec<Variable<M>> {
    vec![
        o!(22000, "axle.front.LTR", "", "Load transfer ratio (Fz_left - Fz_right)/(Fz_left + Fz_right) (truck eq 2.16)", ltr[0]),
        o!(22001, "axle.front.slipAngle", "rad", "Axle slip angle (mean of its two wheels)", axle_slip_angle[0]),
        o!(22100, "axle.rear.LTR", "", "Load transfer ratio (Fz_left - Fz_right)/(Fz_left + Fz_right) (truck eq 2.16)", ltr[1]),
        o!(22101, "axle.rear.slipAngle", "rad", "Axle slip angle (mean of its two wheels)", axle_slip_angle[1]),
    ]
}

/// The per-corner outputs.
pub(super) fn corner_rows() -> Vec<Variable<M>> {
    let mut t = Vec::new();
    t.extend(corner_outputs!(0, "fl", 21000));
    t.extend(corner_outputs!(1, "fr", 21100));
    t.extend(corner_outputs!(2, "rl", 21200));
    t.extend(corner_outputs!(3, "rr", 21300));
    t
}
