//! Convergence: halving the RK4 step, switching to Dormand-Prince and changing the
//! communication step all leave a severe 10 s manoeuvre's key outputs unchanged within the
//! stated tolerances.
mod common;

use vehicle::{Params, SolverKind, Vehicle};

/// Key results: final X, Y, heading, and the largest |a_y|, |roll| and |yaw rate| seen.
#[derive(Debug)]
struct Key([f64; 6]);

/// Severe sine steer (90 deg at the steering wheel, 0.5 Hz) at 25 m/s on the default Magic
/// Formula car, with braking from 6 s (or a step steer at 1 s when `step_steer`).
fn manoeuvre(p: Params, comm: f64, step_steer: bool) -> Key {
    let mut p = p;
    p.initial_speed = 25.0;
    let mut v: Vehicle = common::init(p);
    let mut k = [0.0f64; 6];
    common::run(&mut v, 10.0, comm, |v| {
        let t = v.time();
        v.inputs.steering_wheel_angle = if step_steer {
            if t >= 1.0 - 1e-9 {
                1.2
            } else {
                0.0
            }
        } else {
            // Sampled on a 10 ms grid so every communication step sees the same input.
            let ts = (t * 100.0 + 1e-6).floor() / 100.0;
            1.57 * (std::f64::consts::PI * ts).sin()
        };
        v.inputs.brake_torque = if t >= 6.0 - 1e-9 {
            [600.0, 600.0, 300.0, 300.0]
        } else {
            [0.0; 4]
        };
        k[3] = k[3].max(v.out.ay.abs());
        k[4] = k[4].max(v.out.roll.abs());
        k[5] = k[5].max(v.out.yaw_rate.abs());
    })
    .expect("manoeuvre");
    k[0] = v.out.x;
    k[1] = v.out.y;
    k[2] = v.out.heading;
    Key(k)
}

fn worst(a: &Key, b: &Key) -> f64 {
    a.0.iter()
        .zip(&b.0)
        .map(|(x, y)| (x - y).abs() / y.abs().max(1e-3))
        .fold(0.0, f64::max)
}

#[test]
fn halving_the_rk4_step_changes_little_and_dopri_agrees() {
    let base = Params::default();
    let coarse = manoeuvre(base.clone(), 0.01, false);
    let mut p = base.clone();
    p.solver.step = 0.0005;
    let fine = manoeuvre(p, 0.01, false);
    let mut p = base;
    p.solver.kind = SolverKind::DormandPrince;
    p.solver.rtol = 1e-7;
    p.solver.atol = 1e-9;
    let dopri = manoeuvre(p, 0.01, false);
    println!("RK4 default step: {coarse:?}\nRK4 0.5 ms: {fine:?}\nDOPRI5:     {dopri:?}");
    let (e_h, e_d) = (worst(&coarse, &fine), worst(&dopri, &fine));
    println!("largest relative change: step halving {e_h:e}, DOPRI5 vs RK4 {e_d:e}");
    assert!(e_h < 1e-3);
    assert!(e_d < 5e-3);
}

#[test]
fn communication_step_does_not_change_the_result() {
    let p = Params::default();
    // Communication steps that are multiples of the internal step (2 ms by default).
    let runs: Vec<Key> = [2.0 * p.solver.step, 0.01, 0.1]
        .iter()
        .map(|&c| manoeuvre(p.clone(), c, true))
        .collect();
    for r in &runs {
        println!("{r:?}");
    }
    let (e1, e2) = (worst(&runs[0], &runs[1]), worst(&runs[2], &runs[1]));
    println!("largest relative difference 4 vs 10 ms: {e1:e}, 100 vs 10 ms: {e2:e}");
    // RK4 substeps land on the same times whatever the communication step, so the results
    // agree to rounding; the maxima are sampled at communication points, so they are
    // compared at the coarsest sampling's resolution only through the final values.
    for k in 0..3 {
        assert!((runs[0].0[k] - runs[1].0[k]).abs() <= 1e-9 * runs[1].0[k].abs().max(1.0));
        assert!((runs[2].0[k] - runs[1].0[k]).abs() <= 1e-9 * runs[1].0[k].abs().max(1.0));
    }
    // A communication step shorter than the internal step (1 ms against 2 ms: a 1 kHz
    // co-simulation) clips the substeps, so it agrees to the integration error only; the
    // step-halving test above bounds that error by 1e-3, here it is far smaller.
    let off_grid = manoeuvre(p.clone(), 0.001, true);
    for k in 0..3 {
        let rel = (off_grid.0[k] - runs[1].0[k]).abs() / runs[1].0[k].abs().max(1.0);
        println!("1 ms vs 10 ms, final value {k}: {rel:e}");
        assert!(rel <= 1e-5);
    }
    let mut p = Params::default();
    p.solver.kind = SolverKind::DormandPrince;
    let d: Vec<Key> = [0.001, 0.01, 0.1]
        .iter()
        .map(|&c| manoeuvre(p.clone(), c, true))
        .collect();
    for k in 0..3 {
        let scale = d[1].0[k].abs().max(1.0);
        println!(
            "DOPRI5 final value {k}: {:?}",
            [d[0].0[k], d[1].0[k], d[2].0[k]]
        );
        assert!((d[0].0[k] - d[1].0[k]).abs() <= 1e-4 * scale);
        assert!((d[2].0[k] - d[1].0[k]).abs() <= 1e-4 * scale);
    }
}
