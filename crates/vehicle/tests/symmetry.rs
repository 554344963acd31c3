//! Mirror symmetry: a left step steer gives exactly the negated lateral signals of a right
//! one on a symmetric vehicle.
mod common;

use vehicle::Vehicle;

fn step_steer(angle: f64, law: tyre::LawKind) -> Vec<Vehicle> {
    let mut p = vehicle::Params::default();
    for t in &mut p.tyre {
        t.law = law;
    }
    p.initial_speed = 25.0;
    let mut v = common::init(p);
    let mut snaps = Vec::new();
    common::run(&mut v, 4.0, 0.01, |v| {
        v.inputs.steering_wheel_angle = if v.time() >= 0.5 { angle } else { 0.0 };
        if (v.time() * 100.0).round() as i64 % 50 == 0 {
            snaps.push(v.clone());
        }
    })
    .expect("run");
    snaps.push(v);
    snaps
}

#[test]
fn left_step_steer_mirrors_right_exactly_linear_tyres() {
    mirrored(tyre::LawKind::Linear);
}

#[test]
fn left_step_steer_mirrors_right_exactly_magic_formula() {
    mirrored(tyre::LawKind::MagicFormula);
}

fn mirrored(law: tyre::LawKind) {
    let left = step_steer(0.5, law);
    let right = step_steer(-0.5, law);
    let mut checked = 0;
    for (l, r) in left.iter().zip(&right) {
        let (a, b) = (&l.out, &r.out);
        for (x, y) in [
            (a.ay, b.ay),
            (a.v, b.v),
            (a.yaw_rate, b.yaw_rate),
            (a.roll, b.roll),
            (a.roll_rate, b.roll_rate),
            (a.heading, b.heading),
            (a.y, b.y),
            (a.beta, b.beta),
            (a.rack_force, b.rack_force),
            (a.ltr[0], b.ltr[0]),
            (a.ltr[1], b.ltr[1]),
        ] {
            assert_eq!(x, -y, "lateral signal not mirrored at t = {}", a.time);
        }
        for (x, y) in [
            (a.ax, b.ax),
            (a.u, b.u),
            (a.pitch, b.pitch),
            (a.heave, b.heave),
            (a.x, b.x),
        ] {
            assert_eq!(x, y, "longitudinal signal differs at t = {}", a.time);
        }
        for (i, j) in [(0, 1), (1, 0), (2, 3), (3, 2)] {
            assert_eq!(a.fy[i], -b.fy[j]);
            assert_eq!(a.fz[i], b.fz[j]);
            assert_eq!(a.fx[i], b.fx[j]);
            assert_eq!(a.steer_angle[i], -b.steer_angle[j]);
        }
        checked += 1;
    }
    let last = &left[left.len() - 1].out;
    println!(
        "checked {checked} snapshots; final yaw rate {:.4} rad/s, roll {:.4} rad",
        last.yaw_rate, last.roll
    );
    assert!(last.yaw_rate > 0.1 && last.roll > 0.0);
}
