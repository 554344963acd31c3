//! Air spring (truck eqs 2.5-2.7, Table 2): static force, static equilibrium of an
//! air-sprung solid rear axle, and the pipe-air states in a bump.
mod common;

use vehicle::{idx, AirSpringParams, Params, SpringKind, SuspensionKind};

#[test]
fn static_force_of_the_table_2_bag_is_8717_n() {
    let a = AirSpringParams::default();
    // 4.5 bar is absolute: (4.5e5 - 101325) Pa * 0.025 m^2.
    println!("(P - P_a) A_e = {:.3} N", a.static_force());
    assert!((a.static_force() - 8717.0).abs() < 0.5);
}

/// Default car with a solid rear axle on unlevelled air springs, the CG placed so that the
/// bags at their Table 2 pressure carry the rear sprung load exactly.
fn air_rear() -> Params {
    let mut p = common::clean_params();
    p.susp[1].kind = SuspensionKind::SolidAxle;
    p.susp[1].unsprung_mass = 60.0;
    p.susp[1].spring.kind = SpringKind::Air;
    p.susp[1].spring.air.levelling = false;
    let bag = p.susp[1].spring.air.static_force();
    p.vehicle.mass = 2985.0;
    // Rear sprung axle load 2 x 8716.875 N: m_s g a_s / L = 17433.75 N.
    let g = p.vehicle.gravity;
    let l = p.vehicle.wheelbase;
    let (muf, mur) = (2.0 * p.susp[0].unsprung_mass, 2.0 * p.susp[1].unsprung_mass);
    let m_s = p.vehicle.mass - muf - mur;
    let a_s = 2.0 * bag * l / (m_s * g);
    // a_s = a - x_s with x_s = (-muf a + mur (L - a)) / m_s  =>  solve for a.
    p.vehicle.cg_to_front = (a_s * m_s + mur * l) / (m_s + muf + mur);
    p.body.ixx = 1513.0;
    p.body.iyy = 6514.0;
    p.body.izz = 6335.0;
    p.susp[0].spring.rate = 86_920.0;
    p.susp[0].damper.bump = 9692.0;
    p.susp[0].damper.rebound = 9692.0;
    p
}

#[test]
fn air_sprung_solid_axle_rests_at_the_table_2_pressure() {
    let p = air_rear();
    let mut v = common::init(p.clone());
    println!(
        "static: x {:?}, spring forces {:?}, pressures {:?}",
        v.out.susp_travel, v.out.spring_force, v.out.air_pressure
    );
    for i in [2, 3] {
        assert!(v.out.susp_travel[i].abs() < 1e-9);
        assert!((v.out.air_pressure[i] - 4.5e5).abs() < 1e-3);
    }
    let m = p.vehicle.mass;
    let g = p.vehicle.gravity;
    let sum: f64 = v.out.fz.iter().sum();
    assert!(common::rel(sum, m * g) < 1e-9);
    let worst = common::largest_velocity(&mut v, 5.0);
    println!("largest velocity at rest: {worst:e}");
    assert!(worst < 1e-9);
}

#[test]
fn air_spring_pipe_air_moves_in_a_bump_and_settles() {
    let p = air_rear();
    let mut v = common::init(p);
    let mut peak: f64 = 0.0;
    common::run(&mut v, 4.0, 0.001, |v| {
        let t = v.time();
        let bump = if (0.5..0.6).contains(&t) { 0.03 } else { 0.0 };
        v.inputs.road_height = [0.0, 0.0, bump, bump];
        peak = peak.max(v.state()[idx::AIR_W + 2].abs());
    })
    .expect("bump");
    let x = v.state();
    println!(
        "pipe air peak displacement {peak:.4} m, final {:e} m, rate {:e} m/s",
        x[idx::AIR_W + 2],
        x[idx::AIR_V + 2]
    );
    assert!(peak > 1e-3);
    assert!(x[idx::AIR_W + 2].abs() < 1e-3 && x[idx::AIR_V + 2].abs() < 1e-2);
}
