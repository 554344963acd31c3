//! A vehicle at rest on a flat road stays at rest, and its loads are the textbook ones.
mod common;

use vehicle::Params;

#[test]
fn rest_stays_at_rest_and_loads_match_weight() {
    let p = Params::default();
    let m = p.vehicle.mass;
    let g = p.vehicle.gravity;
    let (a, l) = (p.vehicle.cg_to_front, p.vehicle.wheelbase);
    let b = l - a;
    let mut v = common::init(p);
    let sum: f64 = v.out.fz.iter().sum();
    assert!(
        common::rel(sum, m * g) < 1e-9,
        "sum Fz {sum} vs m g {}",
        m * g
    );
    let front = v.out.fz[0] + v.out.fz[1];
    let rear = v.out.fz[2] + v.out.fz[3];
    assert!(common::rel(front, m * g * b / l) < 1e-9, "front {front}");
    assert!(common::rel(rear, m * g * a / l) < 1e-9, "rear {rear}");
    let worst = common::largest_velocity(&mut v, 10.0);
    assert!(worst < 1e-9, "largest velocity {worst}");
    let sum: f64 = v.out.fz.iter().sum();
    assert!(common::rel(sum, m * g) < 1e-9);
    println!("static: sum Fz = {sum:.6} N, largest velocity over 10 s = {worst:e}");
}

/// Nonlinear springs whose static deflection the initialisation has to find: a table
/// spring front (progressive, through zero force at 12 cm extension) and an unlevelled air
/// spring rear whose bag pressure does not match the load.
#[test]
fn table_and_unlevelled_air_springs_also_start_at_rest() {
    let mut p = Params::default();
    let s = &mut p.susp[0].spring;
    s.kind = vehicle::SpringKind::Table;
    s.table_points = 4;
    s.table_deflection[..4].copy_from_slice(&[-0.12, 0.0, 0.05, 0.10]);
    s.table_force[..4].copy_from_slice(&[0.0, 3000.0, 5000.0, 8000.0]);
    p.susp[1].spring.kind = vehicle::SpringKind::Air;
    p.susp[1].spring.air.levelling = false;
    p.susp[1].spring.air.pressure = 2.0e5;
    p.initial_speed = 0.0;
    let m = p.vehicle.mass;
    let g = p.vehicle.gravity;
    let mut v = common::init(p);
    let sum: f64 = v.out.fz.iter().sum();
    println!(
        "table/air: travel {:?} m, pitch {:.4} deg, air pressure {:.0} Pa",
        v.out.susp_travel,
        v.out.pitch.to_degrees(),
        v.out.air_pressure[2]
    );
    assert!(common::rel(sum, m * g) < 1e-9);
    assert!(v.out.susp_travel[0] > 0.0 && v.out.susp_travel[2] > 0.0);
    let worst = common::largest_velocity(&mut v, 10.0);
    println!("table/air: largest velocity over 10 s {worst:e}");
    assert!(worst < 1e-9);
}
