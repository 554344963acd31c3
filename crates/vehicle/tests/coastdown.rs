//! Coast-down with only rolling resistance and drag follows
//! `m_eq du/dt = -f_r m g - 1/2 rho C_d A u^2`, `m_eq` the mass plus the wheels' spin
//! inertia `sum J_w / R_e^2` (the wheels slow down with the car).
mod common;

#[test]
fn coast_down_follows_rolling_resistance_and_drag() {
    let mut p = common::clean_params();
    p.aero.drag_coefficient = 0.30;
    for t in &mut p.tyre {
        t.rolling.coefficient = 0.012;
    }
    let u0 = 30.0;
    p.initial_speed = u0;
    let m = p.vehicle.mass;
    let g = p.vehicle.gravity;
    let re = p.wheel[0].rolling_radius;
    let m_eq = m + 4.0 * p.wheel[0].inertia / (re * re);
    let c = 0.5 * p.aero.air_density * p.aero.drag_coefficient * p.aero.frontal_area;
    let fr = 0.012;
    let mut v = common::init(p);
    // Reference ODE, integrated with small RK4 steps.
    let f = |u: f64| (-fr * m * g - c * u * u) / m_eq;
    let mut u_ref = u0;
    let mut worst: f64 = 0.0;
    for s in 1..=30 {
        v.advance_to(s as f64).expect("coast");
        for _ in 0..1000 {
            let h = 1e-3;
            let k1 = f(u_ref);
            let k2 = f(u_ref + 0.5 * h * k1);
            let k3 = f(u_ref + 0.5 * h * k2);
            let k4 = f(u_ref + h * k3);
            u_ref += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        worst = worst.max(common::rel(v.out.u, u_ref));
    }
    println!("coast-down 30 s from {u0} m/s: u {:.4} m/s, reference {u_ref:.4} m/s, worst deviation {:.3} %", v.out.u, 100.0 * worst);
    assert!(worst < 0.01);
}
