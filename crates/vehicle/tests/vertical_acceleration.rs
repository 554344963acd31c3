//! `body.az` (dw/dt + p v - q u) against the central difference of the body's vertical
//! velocity on a sine road, and zero at rest.

mod common;

use std::f64::consts::PI;

#[test]
fn vertical_acceleration_matches_the_derivative_of_the_vertical_velocity() {
    let mut p = common::clean_params();
    p.initial_speed = 20.0;
    p.solver.step = 0.001;
    let mut v = common::init(p);
    assert!(v.out.az.abs() < 1e-9, "at rest vertically: {}", v.out.az);
    let h = 1e-3;
    let (f, amp) = (1.5, 0.01);
    let mut w = Vec::new();
    let mut az = Vec::new();
    let mut pvqu = Vec::new();
    for k in 0..3000 {
        let t = k as f64 * h;
        // Left and right in phase, front and rear alike: heave and pitch (ZOH over the step).
        for c in 0..4 {
            v.inputs.road_height[c] = amp * (2.0 * PI * f * t).sin();
            v.inputs.road_height_rate[c] = amp * 2.0 * PI * f * (2.0 * PI * f * t).cos();
        }
        v.advance_to(t + h).expect("step");
        let o = &v.out;
        w.push(o.w);
        az.push(o.az);
        pvqu.push(o.roll_rate * o.v - o.pitch_rate * o.u);
    }
    let peak = az.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(peak > 0.1, "the road excites the body: peak a_z {peak}");
    let mut worst = 0.0f64;
    for k in 1000..2999 {
        let dw = (w[k + 1] - w[k - 1]) / (2.0 * h);
        worst = worst.max((az[k] - (dw + pvqu[k])).abs());
    }
    // The road moves stepwise (held over each step), so the difference quotient carries
    // an O(h) error; 1 % of the peak bounds it.
    assert!(
        worst < 0.01 * peak,
        "largest difference {worst} against peak {peak}"
    );
}
