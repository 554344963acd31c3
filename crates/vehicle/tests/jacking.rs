//! Jacking (Hac eq 1, Figs 7-8): with roll centres at the ground and linear springs the
//! body does not heave in a steady turn; raised roll centres lift it by what `F_y tan(gamma)`
//! predicts; a progressive spring lifts it too.
mod common;

use vehicle::{Params, SpringKind, Vehicle};

const U: f64 = 20.0;

/// Steady left turn at about 0.5 g with speed hold; returns the vehicle at the end.
fn turn(p: Params) -> Vehicle {
    let mut p = p;
    p.initial_speed = U;
    // Stiffer tyres only make the heave easier to read; the roll-centre geometry is the point.
    let ratio = p.steer.ratio;
    let mut v = common::init(p);
    v.inputs.steering_wheel_angle = 0.042 * ratio;
    common::run(&mut v, 6.0, 0.01, |v| common::hold_speed(v, U)).expect("turn");
    v
}

fn with_roll_centres(h: f64) -> Params {
    let mut p = common::linear_params();
    for a in &mut p.susp {
        a.roll_centre_height = h;
    }
    p
}

#[test]
fn ground_roll_centres_and_linear_springs_give_no_heave() {
    let v = turn(with_roll_centres(0.0));
    println!(
        "roll centres at ground: a_y {:.3} g, roll {:.3} deg, heave {:.4} mm",
        v.out.ay / 9.81,
        v.out.roll.to_degrees(),
        1e3 * v.out.heave
    );
    assert!(v.out.ay > 0.45 * 9.81);
    assert!(v.out.heave.abs() < 1e-3);
}

#[test]
fn raised_roll_centres_lift_the_body_by_the_jacking_force() {
    let h = 0.15;
    let p = with_roll_centres(h);
    let v = turn(p.clone());
    let d = v.derived();
    let l = p.vehicle.wheelbase;
    // Hac eq 1 per corner, F_z = F_y tan(gamma), tan(gamma) = h / (t/2), pushing up at the
    // outer (right) wheels and down at the inner ones; the springs take it.
    let mut lift = [0.0; 2];
    for (k, lift) in lift.iter_mut().enumerate() {
        let tan_g = h / (0.5 * p.susp[k].track);
        let fy = |i: usize| {
            v.out.fy[i] * v.out.steer_angle[i].cos() + v.out.fx[i] * v.out.steer_angle[i].sin()
        };
        let jack = (fy(2 * k + 1) - fy(2 * k)) * tan_g;
        *lift = jack / (2.0 * p.susp[k].spring.rate);
    }
    let predicted = (d.b_s * lift[0] + d.a_s * lift[1]) / l;
    println!(
        "roll centres {h} m: a_y {:.3} g, heave {:.3} mm, predicted {:.3} mm ({:+.1} %)",
        v.out.ay / 9.81,
        1e3 * v.out.heave,
        1e3 * predicted,
        100.0 * (v.out.heave / predicted - 1.0)
    );
    assert!(predicted > 1e-3);
    // The reported jacking forces are Hac eq 1 at each corner: outer up, inner down.
    assert!(v.out.jacking_force[1] > 0.0 && v.out.jacking_force[0] < 0.0);
    let net: f64 = v.out.jacking_force.iter().sum();
    assert!(net > 0.0);
    assert!(common::rel(v.out.heave, predicted) < 0.10);
}

#[test]
fn progressive_springs_lift_the_body_in_cornering() {
    let linear = turn(with_roll_centres(0.0));
    let mut p = with_roll_centres(0.0);
    for a in &mut p.susp {
        a.spring.kind = SpringKind::Progressive;
        a.spring.progression_length = 0.05;
    }
    let prog = turn(p);
    println!(
        "heave in the turn: linear springs {:.3} mm, progressive {:.3} mm (roll {:.2} deg)",
        1e3 * linear.out.heave,
        1e3 * prog.out.heave,
        prog.out.roll.to_degrees()
    );
    // Hac Fig 8: the inner spring extends more than the outer compresses.
    assert!(prog.out.heave > 2e-3);
    assert!(prog.out.susp_travel[0] < 0.0 && prog.out.susp_travel[1] > 0.0);
    assert!(-prog.out.susp_travel[0] > prog.out.susp_travel[1]);
}
