//! Locked-wheel stop from 100 km/h on the Burckhardt law: stopping distance v^2/(2 mu_s g)
//! with mu_s the law's own sliding friction; the stopped car then stays still.
mod common;

use tyre::{ForceLaw, LawKind, TyreInput};

#[test]
fn locked_wheel_stop_distance_and_then_stays_still() {
    let mut p = common::clean_params();
    for t in &mut p.tyre {
        t.law = LawKind::Burckhardt;
    }
    // Sliding friction of the law at lock (kappa = -1).
    let f = p.tyre[0].forces(&TyreInput {
        fz: 4000.0,
        kappa: -1.0,
        ..Default::default()
    });
    let mu_s = -f.fx / 4000.0;
    let u0 = 100.0 / 3.6;
    p.initial_speed = u0;
    let g = p.vehicle.gravity;
    let mut v = common::init(p);
    v.inputs.brake_torque = [8000.0; 4];
    let mut stop = None;
    common::run(&mut v, 8.0, 0.001, |v| {
        if stop.is_none() && v.out.u < 1e-3 {
            stop = Some((v.time(), v.out.x));
        }
    })
    .expect("stop");
    let (t_stop, x_stop) = stop.expect("car stopped");
    let theory = u0 * u0 / (2.0 * mu_s * g);
    println!(
        "mu_s {mu_s:.4}: stopped after {x_stop:.3} m in {t_stop:.3} s, theory {theory:.3} m ({:+.2} %)",
        100.0 * (x_stop / theory - 1.0)
    );
    assert!(common::rel(x_stop, theory) < 0.02);
    // Stays still with the brakes on.
    let x_end = v.out.x;
    common::run(&mut v, 18.0, 0.01, |_| {}).expect("hold");
    let speed = v.out.u.abs() + v.out.v.abs();
    let crept = (v.out.x - x_end).abs();
    println!(
        "10 s later: |u|+|v| {speed:e} m/s, moved {crept:e} m, omega {:?}",
        v.out.omega
    );
    assert!(speed < 1e-6 && crept < 0.01);
    assert!(v.out.omega.iter().all(|w| w.abs() < 1e-6));
}
