//! Roll gradient with linear springs and anti-roll bars: `phi / a_y = m_s h' / (K_phi - m_s g h')`.
mod common;

use vehicle::{Params, SuspensionKind};

#[test]
fn roll_gradient_matches_roll_axis_formula() {
    check(common::linear_params(), "independent");
}

/// Solid axles: the springs act at the spring track, the roll centre is the lateral link's
/// height; the same roll-axis formula holds with `K_phi = k t_s^2 / 2 + k_bar`.
#[test]
fn roll_gradient_of_solid_axles_matches_roll_axis_formula() {
    let mut p = common::linear_params();
    for a in &mut p.susp {
        a.kind = SuspensionKind::SolidAxle;
        a.unsprung_mass = 50.0;
        a.spring_track = 1.1;
        a.roll_centre_height = 0.30;
        a.spring.rate = 45_000.0;
    }
    check(p, "solid axles");
}

fn check(mut p: Params, what: &str) {
    // Stiff tyres, so the roll stiffness is the suspension's (tyre compliance is added in
    // series below anyway).
    for t in &mut p.tyre {
        t.vertical.stiffness *= 20.0;
    }
    let u = 20.0;
    p.initial_speed = u;
    let mut v = common::init(p.clone());
    v.inputs.steering_wheel_angle = 0.025 * p.steer.ratio;
    common::run(&mut v, 6.0, 0.01, |v| common::hold_speed(v, u)).expect("run");
    let d = v.derived().clone();
    let g = p.vehicle.gravity;
    let l = p.vehicle.wheelbase;
    // Roll axis height under the sprung CG.
    let (hf, hr) = (p.susp[0].roll_centre_height, p.susp[1].roll_centre_height);
    let h_axis = hf + (hr - hf) * d.a_s / l;
    let h1 = d.h_s - h_axis;
    let mut k_phi = 0.0;
    for a in 0..2 {
        let t = p.susp[a].track;
        let ts = match p.susp[a].kind {
            SuspensionKind::Independent => t,
            SuspensionKind::SolidAxle => p.susp[a].spring_track,
        };
        let susp = p.susp[a].spring.rate * ts * ts / 2.0 + p.susp[a].anti_roll_bar;
        let tyre = p.tyre[a].vertical.stiffness * t * t / 2.0;
        k_phi += susp * tyre / (susp + tyre);
    }
    let theory = d.m_s * h1 / (k_phi - d.m_s * g * h1);
    let grad = v.out.roll / v.out.ay;
    println!(
        "{what}: roll gradient {:.4} deg/g, theory {:.4} deg/g ({:+.2} %), a_y {:.3} g",
        grad.to_degrees() * g,
        theory.to_degrees() * g,
        100.0 * (grad / theory - 1.0),
        v.out.ay / g
    );
    // ISO: a left turn (a_y > 0) rolls the body right side down (roll > 0).
    assert!(v.out.ay > 0.2 * g && v.out.roll > 0.0);
    assert!(common::rel(grad, theory) < 0.03);
}
