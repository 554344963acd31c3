//! Edge cases every law must survive: unloaded, standstill, locked wheel, 90 deg slip angle,
//! and continuity across zero slip.

use strum::IntoEnumIterator;
use tyre::{ForceLaw, LawKind, Surface, TyreForces, TyreInput, TyreParams};

/// Every law and every surface, from the enums themselves: a new law is tested here without
/// an edit.
fn laws() -> impl Iterator<Item = LawKind> {
    LawKind::iter()
}

fn surfaces() -> impl Iterator<Item = Surface> {
    Surface::iter()
}

fn eval(law: LawKind, surface: Surface, fz: f64, kappa: f64, alpha: f64, vx: f64) -> TyreForces {
    let params = TyreParams {
        law,
        ..Default::default()
    };
    params.forces(&TyreInput {
        fz,
        kappa,
        alpha,
        gamma: 0.02,
        vx,
        mu_scale: 1.0,
        surface,
    })
}

fn finite(f: &TyreForces) -> bool {
    f.fx.is_finite() && f.fy.is_finite() && f.mz.is_finite() && f.mu_peak.is_finite()
}

#[test]
fn unloaded_tyre_gives_zero_force_at_any_slip() {
    for law in laws() {
        for surface in surfaces() {
            for (kappa, alpha) in [
                (0.0, 0.0),
                (-1.0, 0.0),
                (0.3, 0.1),
                (0.0, std::f64::consts::FRAC_PI_2),
                (-1.0, -1.5),
            ] {
                for fz in [0.0, -100.0] {
                    let f = eval(law, surface, fz, kappa, alpha, 10.0);
                    assert!(finite(&f), "{law:?} {surface:?} {kappa} {alpha}: {f:?}");
                    assert_eq!(
                        (f.fx, f.fy, f.mz),
                        (0.0, 0.0, 0.0),
                        "{law:?} {surface:?} fz {fz}"
                    );
                    assert_eq!(f.eta(fz), 0.0);
                }
            }
        }
    }
}

#[test]
fn standstill_locked_wheel_and_90_deg_slip_angle_are_finite() {
    let right = std::f64::consts::FRAC_PI_2;
    for law in laws() {
        for surface in surfaces() {
            for (kappa, alpha, vx) in [
                (0.0, 0.0, 0.0),
                (-1.0, 0.0, 0.0),
                (-1.0, 0.0, 30.0),
                (0.0, right, 5.0),
                (0.0, -right, 0.0),
                (-1.0, right, 0.0),
                (5.0, 0.0, 0.0),
            ] {
                let f = eval(law, surface, 4000.0, kappa, alpha, vx);
                assert!(
                    finite(&f),
                    "{law:?} {surface:?} kappa {kappa} alpha {alpha}: {f:?}"
                );
                assert!(f.mu_peak > 0.0);
                if law != LawKind::Linear {
                    let eta = f.fx.hypot(f.fy) / (f.mu_peak * 4000.0);
                    assert!(eta <= 1.0 + 1e-12, "{law:?} {surface:?}: eta {eta}");
                }
            }
        }
        // Locked wheel brakes, wheel sliding sideways pushes back.
        assert!(eval(law, Surface::DryAsphalt, 4000.0, -1.0, 0.0, 30.0).fx < 0.0);
        assert!(eval(law, Surface::DryAsphalt, 4000.0, 0.0, right, 5.0).fy > 0.0);
    }
}

#[test]
fn forces_are_continuous_across_zero_slip() {
    // Steps of 1e-9 in slip must move the force by no more than stiffness times the step.
    let h = 1e-9;
    for law in laws() {
        for surface in surfaces() {
            for (dk, da) in [(1.0, 0.0), (0.0, 1.0), (0.6, -0.8)] {
                let zero = eval(law, surface, 4000.0, 0.0, 0.0, 20.0);
                let plus = eval(law, surface, 4000.0, dk * h, da * h, 20.0);
                let minus = eval(law, surface, 4000.0, -dk * h, -da * h, 20.0);
                for f in [plus, minus] {
                    // Ice has the largest initial slope, C1 C2 F_z = 61 kN per unit slip.
                    let jump = (f.fx - zero.fx).hypot(f.fy - zero.fy);
                    assert!(jump < 2e5 * h, "{law:?} {surface:?} jump {jump}");
                    assert!((f.mz - zero.mz).abs() < 1e4 * h);
                }
                // And locally linear: the two steps move the force by opposite amounts.
                let odd_x = plus.fx + minus.fx - 2.0 * zero.fx;
                let odd_y = plus.fy + minus.fy - 2.0 * zero.fy;
                assert!(
                    odd_x.abs() < 1e-6 && odd_y.abs() < 1e-6,
                    "{law:?} {odd_x} {odd_y}"
                );
            }
        }
    }
}

#[test]
fn zero_slip_gives_no_force_but_camber_thrust_for_the_magic_formula() {
    for law in [LawKind::Burckhardt, LawKind::Linear] {
        let f = eval(law, Surface::DryAsphalt, 4000.0, 0.0, 0.0, 20.0);
        assert_eq!((f.fx, f.fy), (0.0, 0.0));
    }
    // PHY3 = 0.05: 0.02 rad camber acts like 1 mrad of slip angle, about 59 N.
    let f = eval(
        LawKind::MagicFormula,
        Surface::DryAsphalt,
        4000.0,
        0.0,
        0.0,
        20.0,
    );
    assert!(f.fx == 0.0 && (f.fy - 59.4).abs() < 0.5, "{f:?}");
}

#[test]
fn four_wheels_at_once_equal_each_wheel_alone_bit_for_bit() {
    let inputs: [TyreInput; 4] = std::array::from_fn(|i| TyreInput {
        fz: [4200.0, 3100.0, 0.0, 5200.0][i],
        kappa: [-0.04, 0.2, 0.1, -1.0][i],
        alpha: [0.06, -0.3, 0.0, 1.2][i],
        gamma: [0.01, -0.02, 0.0, 0.03][i],
        vx: 20.0,
        mu_scale: [1.0, 0.6, 1.0, 0.0][i],
        surface: [
            Surface::DryAsphalt,
            Surface::WetGravel,
            Surface::Ice,
            Surface::DryAsphalt,
        ][i],
    });
    let mf = TyreParams::default();
    let mut rear = TyreParams::default();
    rear.mf.PCY1 = 1.5;
    rear.mf.PEY1 = 0.2;
    let other = TyreParams {
        law: LawKind::Burckhardt,
        ..Default::default()
    };
    let mf61 = TyreParams {
        law: LawKind::Mf61,
        ..Default::default()
    };
    let mut mf61_right = mf61;
    mf61_right.mf61.tyreside = tyre::Side::Right;
    // All Magic Formula (the lockstep path), all MF 6.1, and mixed laws (one by one).
    for params in [
        [&mf, &mf, &rear, &rear],
        [&mf61, &mf61_right, &mf61, &mf61_right],
        [&mf, &mf, &other, &other],
        [&mf61, &mf61, &other, &mf],
    ] {
        let together = TyreParams::forces4(params, &inputs);
        for i in 0..4 {
            let alone = params[i].forces_on(tyre::CORNER_SIDES[i], &inputs[i]);
            for (a, b) in [
                (together[i].fx, alone.fx),
                (together[i].fy, alone.fy),
                (together[i].mz, alone.mz),
                (together[i].mu_peak, alone.mu_peak),
            ] {
                assert_eq!(a.to_bits(), b.to_bits(), "wheel {i}");
            }
        }
    }
}
