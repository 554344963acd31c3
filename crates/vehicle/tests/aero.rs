//! Aerodynamic lift unloads its axle by exactly the lift force at the initial speed; a
//! crosswind from the right pushes the car to the left.
mod common;

#[test]
fn lift_unloads_its_axle_and_crosswind_pushes_sideways() {
    let mut p = common::clean_params();
    p.aero.lift_front = 0.3;
    p.aero.lift_rear = -0.2; // downforce
    let u = 40.0;
    p.initial_speed = u;
    let (m, g, l, a) = (
        p.vehicle.mass,
        p.vehicle.gravity,
        p.vehicle.wheelbase,
        p.vehicle.cg_to_front,
    );
    let q = 0.5 * p.aero.air_density * p.aero.frontal_area * u * u;
    let mut v = common::init(p);
    let front = v.out.fz[0] + v.out.fz[1];
    let rear = v.out.fz[2] + v.out.fz[3];
    let (f_theory, r_theory) = (m * g * (l - a) / l - 0.3 * q, m * g * a / l + 0.2 * q);
    println!("lift at {u} m/s: front {front:.2} N (theory {f_theory:.2}), rear {rear:.2} N (theory {r_theory:.2})");
    assert!(common::rel(front, f_theory) < 1e-9 && common::rel(rear, r_theory) < 1e-9);

    v.inputs.crosswind = 15.0;
    common::run(&mut v, 0.3, 0.01, |_| {}).expect("gust");
    println!(
        "crosswind +15 m/s: v {:.4} m/s, a_y {:.4} m/s^2",
        v.out.v, v.out.ay
    );
    assert!(v.out.v > 0.0);
}
