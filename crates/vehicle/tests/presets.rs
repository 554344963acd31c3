//! Presets against their seeds: Allen 2003 Table 6 (small and medium SUV) and the truck
//! paper's Table 2; every preset validates and drives.
// Indices run over parallel arrays (axes, axles).
#![allow(clippy::needless_range_loop)]

use vehicle::derived::{characteristics, G_STANDARD};
use vehicle::presets::Preset;
use vehicle::{Params, SpringKind, SuspensionKind, Vehicle};

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

fn deg_per_g(rad_per_ms2: f64) -> f64 {
    rad_per_ms2.to_degrees() * G_STANDARD
}

/// Table 6 targets: (preset, mass kg, T_d s, SSF, roll gradient deg/g, front roll share,
/// front weight share).
const TABLE6: [(Preset, f64, f64, f64, f64, f64, f64); 2] = [
    (Preset::SmallSuv, 1196.7, 0.307, 1.08, 8.26, 0.72, 0.542),
    (Preset::MediumSuv, 2086.9, 0.346, 1.08, 8.4, 0.64, 0.509),
];

#[test]
fn table6_conversions_mass_roll_divergence_time_and_stability_factor() {
    for (preset, mass, td, ssf, ..) in TABLE6 {
        let p = preset.params();
        let c = characteristics(&p);
        println!(
            "{}: mass {:.2} kg, T_d {:.4} s, SSF {:.4}, e {:.4} m, I_x total {:.1} kg m^2",
            preset.name(),
            p.vehicle.mass,
            c.roll_divergence_time,
            c.static_stability_factor,
            c.cg_to_contact,
            c.inertia_total[0]
        );
        assert!((p.vehicle.mass - mass).abs() < 0.05, "{}", preset.name());
        assert!(rel(c.roll_divergence_time, td) < 0.01, "{}", preset.name());
        assert!(
            rel(c.static_stability_factor, ssf) < 0.01,
            "{}",
            preset.name()
        );
    }
}

#[test]
fn suv_presets_have_table6_roll_gradient_roll_stiffness_share_and_weight_share() {
    for (preset, _, _, _, grad, share, front) in TABLE6 {
        let c = characteristics(&preset.params());
        let g = deg_per_g(c.roll_gradient);
        println!(
            "{}: roll gradient {g:.3} deg/g, front roll share {:.4}, front weight {:.4}, \
             bars {:?}, ride {:?} Hz, damping {:?}, K_us {:.3} deg/g",
            preset.name(),
            c.front_roll_stiffness_share,
            c.front_weight_share,
            [
                preset.params().susp[0].anti_roll_bar,
                preset.params().susp[1].anti_roll_bar
            ],
            c.ride_frequency,
            c.ride_damping,
            deg_per_g(c.understeer_gradient)
        );
        assert!(rel(g, grad) < 0.05, "{}", preset.name());
        assert!(rel(c.front_roll_stiffness_share, share) < 0.05);
        assert!(rel(c.front_weight_share, front) < 0.05);
    }
}

/// Holds the forward speed with a proportional drive torque on all wheels.
fn hold_speed(v: &mut Vehicle, u: f64) {
    let t = 400.0 * (u - v.out.u);
    v.inputs.drive_torque = [t; 4];
}

/// Constant steer at `u` m/s giving about `ay_target` m/s^2; returns (a_y, roll) after 8 s.
fn steady_state(p: &Params, u: f64, ay_target: f64) -> (f64, f64) {
    let mut p = p.clone();
    p.initial_speed = u;
    let c = characteristics(&p);
    let delta = p.vehicle.wheelbase * ay_target / (u * u) + c.understeer_gradient * ay_target;
    let mut v = Vehicle::new(
        vehicle::ValidParams::new(p.clone()).expect("valid"),
        vehicle::Inputs::default(),
        0.0,
    )
    .expect("initialise");
    v.inputs.steering_wheel_angle = delta * p.steer.ratio;
    let dt = 0.01;
    for n in 1..=800 {
        hold_speed(&mut v, u);
        v.advance_to(n as f64 * dt).expect("advance");
    }
    (v.out.ay, v.out.roll)
}

#[test]
fn suv_presets_roll_gradient_in_steady_state_cornering_at_0_35_g() {
    for (preset, _, _, _, grad, ..) in TABLE6 {
        let p = preset.params();
        let (ay, roll) = steady_state(&p, 20.0, 0.35 * G_STANDARD);
        let sim = deg_per_g(roll / ay);
        println!(
            "{}: a_y {:.3} g, roll {:.3} deg, gradient {sim:.3} deg/g (Table 6 {grad})",
            preset.name(),
            ay / G_STANDARD,
            roll.to_degrees()
        );
        assert!(ay > 0.25 * G_STANDARD && ay < 0.45 * G_STANDARD);
        assert!(rel(sim, grad) < 0.05, "{}: {sim} deg/g", preset.name());
    }
}

#[test]
fn truck_rear_air_springs_carry_the_rear_static_load_at_table2_pressure() {
    let p = Preset::Truck.params();
    assert_eq!(p.susp[1].kind, SuspensionKind::SolidAxle);
    assert_eq!(p.susp[1].spring.kind, SpringKind::Air);
    let bag = (4.5e5 - p.susp[1].spring.air.atmospheric_pressure) * 0.025;
    let v = Vehicle::new(
        vehicle::ValidParams::new(p.clone()).expect("valid"),
        vehicle::Inputs::default(),
        0.0,
    )
    .expect("initialise");
    let d = v.derived().clone();
    let g = p.vehicle.gravity;
    // The rear sprung load per side, as the model carries it.
    let rear_sprung = 0.5 * d.m_s * g * d.a_s / p.vehicle.wheelbase;
    println!(
        "truck: bag force {bag:.2} N, rear sprung load per side {rear_sprung:.2} N, \
         spring output {:.2} N, pressure {:.0} Pa, a = {:.4} m",
        v.out.spring_force[2], v.out.air_pressure[2], p.vehicle.cg_to_front
    );
    assert!(rel(rear_sprung, bag) < 1e-9);
    for i in [2, 3] {
        assert!(rel(v.out.spring_force[i], bag) < 1e-6);
        assert!(rel(v.out.air_pressure[i], 4.5e5) < 1e-6);
    }
    // Table 2: total mass, wheelbase, track, body inertias, front leaf spring and damper.
    assert_eq!(p.vehicle.mass, 2985.0);
    assert_eq!(p.vehicle.wheelbase, 2.585);
    assert_eq!(p.susp[0].track, 1.490);
    assert_eq!(
        [p.body.ixx, p.body.iyy, p.body.izz],
        [1513.0, 6514.0, 6335.0]
    );
    assert_eq!(p.susp[0].kind, SuspensionKind::SolidAxle);
    assert_eq!(p.susp[0].spring.kind, SpringKind::Linear);
    assert_eq!(p.susp[0].spring.rate, 86_920.0);
    assert_eq!(p.susp[0].damper.bump, 9692.0);
    assert_eq!(p.susp[0].damper.rebound, 9692.0);
    assert_eq!(p.susp[1].spring.air.area, 0.025);
    assert_eq!(p.susp[1].spring.air.pressure, 4.5e5);
    assert_eq!(p.steer.ratio, 19.0);
    assert_eq!(p.tyre[0].law, tyre::LawKind::Burckhardt);
    assert_eq!(p.tyre[1].law, tyre::LawKind::Burckhardt);
}

#[test]
fn derived_understeer_gradient_is_within_0_15_deg_per_g_of_a_steady_state_run() {
    // At 0.05 g and 20 m/s: K = (delta - L r / u) / a_y. What the linear model leaves out
    // (combined slip, load transfer, kinematics of the wide track) stays below 0.15 deg/g.
    for preset in Preset::ALL {
        let mut p = preset.params();
        let u = 20.0;
        p.initial_speed = u;
        let c = characteristics(&p);
        let l = p.vehicle.wheelbase;
        let ay = 0.05 * G_STANDARD;
        let delta = l * ay / (u * u) + c.understeer_gradient * ay;
        let mut v = Vehicle::new(
            vehicle::ValidParams::new(p.clone()).expect("valid"),
            vehicle::Inputs::default(),
            0.0,
        )
        .expect("initialise");
        v.inputs.steering_wheel_angle = delta * p.steer.ratio;
        for n in 1..=800 {
            hold_speed(&mut v, u);
            v.advance_to(n as f64 * 0.01).expect("advance");
        }
        let k_sim = (delta - l * v.out.yaw_rate / v.out.u) / v.out.ay;
        let (kd, ks) = (deg_per_g(c.understeer_gradient), deg_per_g(k_sim));
        println!(
            "{}: understeer gradient derived {kd:.3}, steady state {ks:.3} deg/g",
            preset.name()
        );
        assert!((kd - ks).abs() < 0.15, "{}", preset.name());
    }
}

#[test]
fn every_preset_validates_and_drives_a_step_steer() {
    for preset in Preset::ALL {
        let mut p = preset.params();
        assert!(
            p.validate().is_empty(),
            "{}: {:?}",
            preset.name(),
            p.validate()
        );
        p.initial_speed = 15.0;
        let c = characteristics(&p);
        println!(
            "{}: body I {:?} kg m^2, bars {:?} N m/rad, a {:.4} m, h {:.4} m\n{c:?}",
            preset.name(),
            [p.body.ixx, p.body.iyy, p.body.izz],
            [p.susp[0].anti_roll_bar, p.susp[1].anti_roll_bar],
            p.vehicle.cg_to_front,
            p.vehicle.cg_height
        );
        let mut v = Vehicle::new(
            vehicle::ValidParams::new(p.clone()).expect("valid"),
            vehicle::Inputs::default(),
            0.0,
        )
        .expect("initialise");
        v.inputs.steering_wheel_angle = 0.02 * p.steer.ratio;
        for n in 1..=300 {
            v.advance_to(n as f64 * 0.01).expect("advance");
        }
        assert!(v.out.ay > 0.5 && v.out.roll > 0.0, "{}", preset.name());
        assert_eq!(Preset::from_name(preset.name()), Some(preset));
        assert_eq!(Preset::from_code(preset as i32), Some(preset));
    }
}

#[test]
fn all_lists_every_preset_in_item_order() {
    use strum::IntoEnumIterator;
    assert_eq!(Preset::ALL.to_vec(), Preset::iter().collect::<Vec<_>>());
}
