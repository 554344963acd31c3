//! Steady-state handling with linear tyres at 0.1 g against the bicycle model (Allen eqs
//! 5-10): yaw rate `r = u delta / (L (1 + K u^2))` below and above the characteristic speed,
//! and the understeer gradient.
mod common;

use vehicle::Params;

/// Stability factor `K = (1/(g L)) (1/Y*_1 - 1/Y*_2)` (Allen eq 10) with the cornering
/// coefficients (cornering stiffness per unit load) of the linear tyres.
fn stability_factor(p: &Params) -> f64 {
    let y1 = p.tyre[0].linear.cornering_stiffness / p.tyre[0].linear.fz_nominal;
    let y2 = p.tyre[1].linear.cornering_stiffness / p.tyre[1].linear.fz_nominal;
    (1.0 / y1 - 1.0 / y2) / (p.vehicle.gravity * p.vehicle.wheelbase)
}

/// Runs a steady turn at speed `u` with the road-wheel angle giving 0.1 g and returns
/// (mean front road-wheel angle, yaw rate, lateral acceleration).
fn steady_turn(u: f64) -> (f64, f64, f64) {
    let mut p = common::linear_params();
    p.initial_speed = u;
    let k = stability_factor(&p);
    let l = p.vehicle.wheelbase;
    let delta = 0.1 * p.vehicle.gravity * l * (1.0 + k * u * u) / (u * u);
    let ratio = p.steer.ratio;
    let mut v = common::init(p);
    v.inputs.steering_wheel_angle = delta * ratio;
    common::run(&mut v, 8.0, 0.01, |v| common::hold_speed(v, u)).expect("run");
    let o = &v.out;
    (
        0.5 * (o.steer_angle[0] + o.steer_angle[1]),
        o.yaw_rate,
        o.ay,
    )
}

#[test]
fn steady_yaw_rate_follows_bicycle_model_below_and_above_characteristic_speed() {
    let p = common::linear_params();
    let k = stability_factor(&p);
    let l = p.vehicle.wheelbase;
    let u_char = 1.0 / k.sqrt();
    println!("K = {k:.4e} s^2/m^2, characteristic speed {u_char:.1} m/s");
    for u in [0.5 * u_char, 1.5 * u_char] {
        let (delta, r, ay) = steady_turn(u);
        let r_theory = u * delta / (l * (1.0 + k * u * u));
        // Understeer gradient from the run: delta - L r / u = K L a_y (rad, a_y in m/s^2).
        let k_run = (delta - l * r / u) / (l * ay);
        println!(
            "u {u:.1} m/s: r {r:.6} rad/s, theory {r_theory:.6} ({:+.3} %), a_y {:.3} g, K {k_run:.4e} ({:+.2} %)",
            100.0 * (r / r_theory - 1.0),
            ay / p.vehicle.gravity,
            100.0 * (k_run / k - 1.0)
        );
        assert!(common::rel(r, r_theory) < 0.02);
        assert!(
            common::rel(k_run, k) < 0.02,
            "understeer gradient {k_run} vs {k}"
        );
    }
}
