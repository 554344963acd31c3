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
