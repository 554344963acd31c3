//! Solid axles: static equilibrium, and in a steady turn the load moves to the outer wheels
//! through the axle roll and the body rolls outwards.
mod common;

use vehicle::{idx, SuspensionKind};

fn solid_params() -> vehicle::Params {
    let mut p = common::linear_params();
    for a in &mut p.susp {
        a.kind = SuspensionKind::SolidAxle;
        a.unsprung_mass = 50.0;
        a.spring_track = 1.1;
        a.roll_centre_height = 0.35;
    }
    p
}

#[test]
fn solid_axles_rest_and_corner() {
    let p = solid_params();
    let (m, g) = (p.vehicle.mass, p.vehicle.gravity);
    let (a, l) = (p.vehicle.cg_to_front, p.vehicle.wheelbase);
    let mut v = common::init(p.clone());
    let front = v.out.fz[0] + v.out.fz[1];
    assert!(common::rel(front, m * g * (l - a) / l) < 1e-9);
    let worst = common::largest_velocity(&mut v, 5.0);
    assert!(worst < 1e-9, "largest velocity {worst}");

    let mut p = p;
    p.initial_speed = 20.0;
    let mut v = common::init(p);
    v.inputs.steering_wheel_angle = 0.5;
    common::run(&mut v, 5.0, 0.01, |v| common::hold_speed(v, 20.0)).expect("turn");
    let o = &v.out;
    println!(
        "solid axles in a left turn: a_y {:.3} g, roll {:.3} deg, axle roll {:.3} deg, LTR {:?}",
        o.ay / g,
        o.roll.to_degrees(),
        v.state()[idx::ZU + 1].to_degrees(),
        o.ltr
    );
    assert!(o.ay > 0.3 * g && o.roll > 0.0);
    // Outer (right) wheels loaded: LTR = (left - right)/(left + right) < 0.
    assert!(o.ltr[0] < -0.1 && o.ltr[1] < -0.1);
}
