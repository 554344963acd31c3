use super::{Params, Skyhook};
use controller_common::harness::Harness;
use fmi2::types::fmi2Status::*;

#[test]
fn table_is_consistent() {
    assert!(
        fmi2::check_table::<Skyhook>().is_empty(),
        "{:?}",
        fmi2::check_table::<Skyhook>()
    );
}

/// The continuous skyhook gives the body the force -c_sky v_b when the damper can (v_b
/// v_rel > 0): the scale is c_sky v_b / (v_rel c_passive), within its limits.
#[test]
fn skyhook_law_asks_for_the_sky_force() {
    let p = Params {
        law: 1,
        ..Params::default()
    };
    // Body rising at 0.1 m/s, damper extending at 0.4 m/s: 5000 x 0.1 / (0.4 x 2500) = 0.5.
    assert!((Skyhook::scale(&p, 0.1, 0.4, 2500.0) - 0.5).abs() < 1e-12);
    // Extending while the body falls: the damper would push the body down, so the least.
    assert_eq!(Skyhook::scale(&p, -0.1, 0.4, 2500.0), 0.2);
    // A small extension rate asks for more than the damper has: the most.
    assert_eq!(Skyhook::scale(&p, 0.1, 0.01, 2500.0), 2.5);
    let on_off = Params {
        switching: 2,
        ..p.clone()
    };
    assert_eq!(Skyhook::scale(&on_off, 0.1, 0.4, 2500.0), 2.5);
    assert_eq!(Skyhook::scale(&on_off, -0.1, 0.4, 2500.0), 0.2);
}

/// The groundhook gives the wheel -c_ground v_w when v_w v_rel < 0: with the body still
/// and the damper compressing at 0.5 m/s (wheel rising at 0.5 m/s), 2500 x 0.5 / (0.5 x
/// 2500) = 1; the hybrid at alpha = 0.5 halves it.
#[test]
fn groundhook_and_hybrid_laws() {
    let g = Params {
        law: 2,
        ..Params::default()
    };
    assert!((Skyhook::scale(&g, 0.0, -0.5, 2500.0) - 1.0).abs() < 1e-12);
    let h = Params {
        law: 3,
        alpha: 0.5,
        ..Params::default()
    };
    assert!((Skyhook::scale(&h, 0.0, -0.5, 2500.0) - 0.5).abs() < 1e-12);
}

/// Corner velocities: the left front corner of a body rolling at p = 0.1 rad/s (left side
/// up) and pitching at q = 0.2 rad/s (nose down) rises at w + p t/2 - q a; the extension
/// rate is minus the travel rate over the step.
#[test]
fn corner_velocities_from_body_rates_and_travel() {
    let s = Harness::<Skyhook>::new(None);
    assert_eq!(s.exit_init(), fmi2OK);
    s.set("body.w", 0.05);
    s.set("body.rollRate", 0.1);
    s.set("body.pitchRate", 0.2);
    s.set("susp.rl.travel", 0.002);
    assert_eq!(s.step(0.0, 1e-3), fmi2OK);
    assert!((s.get("skyhook.fl.bodyVelocity") - (0.05 + 0.1 * 0.775 - 0.2 * 1.2)).abs() < 1e-12);
    assert!((s.get("skyhook.rr.bodyVelocity") - (0.05 - 0.1 * 0.775 + 0.2 * 1.5)).abs() < 1e-12);
    assert!((s.get("skyhook.rl.extensionRate") + 2.0).abs() < 1e-9);
    s.set_bool("skyhook.enabled", false);
    assert_eq!(s.step(1e-3, 1e-3), fmi2OK);
    assert_eq!(s.get("susp.fl.damperScale"), 1.0);
}
