//! Magic Formula (Hassan eq 8) properties: odd symmetry, peak D, slope B C D, friction ellipse.

use tyre::{ForceLaw, MagicFormula, TyreInput};

/// Coefficients with every shift zero (the defaults put camber thrust in PHY3 only, which is
/// zero at zero camber anyway; zeroed here so the test does not depend on that).
fn unshifted() -> MagicFormula {
    MagicFormula {
        PHY3: 0.0,
        ..MagicFormula::default()
    }
}

fn at(mf: &MagicFormula, fz: f64, kappa: f64, alpha: f64) -> tyre::TyreForces {
    mf.forces(&TyreInput {
        fz,
        kappa,
        alpha,
        mu_scale: 1.0,
        ..Default::default()
    })
}

#[test]
fn lateral_force_is_odd_in_slip_angle_with_zero_shifts() {
    let mf = unshifted();
    for fz in [1000.0, 4000.0, 8000.0] {
        for i in 1..=90 {
            let a = (i as f64).to_radians();
            let (p, n) = (at(&mf, fz, 0.0, a), at(&mf, fz, 0.0, -a));
            assert_eq!(p.fy, -n.fy, "F_y at {i} deg, {fz} N");
            assert_eq!(p.mz, -n.mz);
            assert!(p.fy > 0.0);
        }
    }
}

#[test]
fn peak_equals_d_lateral_and_longitudinal() {
    let mf = unshifted();
    for fz in [1000.0, 4000.0, 8000.0] {
        let cy = mf.lateral_curve(fz, 0.0, 1.0);
        let cx = mf.longitudinal_curve(fz, 0.0, 1.0);
        let peak_y = (0..=20_000)
            .map(|i| at(&mf, fz, 0.0, i as f64 * 1e-4).fy)
            .fold(0.0, f64::max);
        let peak_x = (0..=20_000)
            .map(|i| at(&mf, fz, i as f64 * 1e-4, 0.0).fx)
            .fold(0.0, f64::max);
        assert!(
            (peak_y - cy.d).abs() < 1e-6 * cy.d,
            "{fz} N: peak {peak_y} D {}",
            cy.d
        );
        assert!(
            (peak_x - cx.d).abs() < 1e-6 * cx.d,
            "{fz} N: peak {peak_x} D {}",
            cx.d
        );
        // D = mu F_z: default mu_y = PDY1 + PDY2 dfz.
        let dfz = (fz - 4000.0) / 4000.0;
        assert!((cy.d - (1.0 - 0.08 * dfz) * fz).abs() < 1e-9);
    }
}

#[test]
fn slope_at_zero_equals_bcd_and_follows_the_load_law() {
    let mf = unshifted();
    let h = 1e-7;
    for fz in [1000.0, 4000.0, 8000.0] {
        let cy = mf.lateral_curve(fz, 0.0, 1.0);
        let cx = mf.longitudinal_curve(fz, 0.0, 1.0);
        let ky = (at(&mf, fz, 0.0, h).fy - at(&mf, fz, 0.0, -h).fy) / (2.0 * h);
        let kx = (at(&mf, fz, h, 0.0).fx - at(&mf, fz, -h, 0.0).fx) / (2.0 * h);
        assert!(
            (ky - cy.b * cy.c * cy.d).abs() < 1e-6 * ky,
            "{fz} N: {ky} vs BCD"
        );
        assert!((kx - cx.b * cx.c * cx.d).abs() < 1e-6 * kx);
        // K_y = PKY1 F_z0 sin(2 atan(F_z / (PKY2 F_z0))), K_x = PKX1 F_z.
        let ky_law = 17.0 * 4000.0 * (2.0 * (fz / (1.7 * 4000.0)).atan()).sin();
        assert!(
            (ky - ky_law).abs() < 1e-6 * ky_law,
            "{fz} N: {ky} vs {ky_law}"
        );
        assert!((kx - 20.0 * fz).abs() < 1e-6 * kx);
    }
    // Default cornering stiffness at the nominal load is about 59 kN/rad.
    let c = mf.lateral_curve(4000.0, 0.0, 1.0);
    assert!((c.b * c.c * c.d - 59_430.0).abs() < 10.0);
}

#[test]
fn combined_force_stays_within_mu_peak_fz_over_a_dense_grid() {
    let mf = MagicFormula::default();
    for fz in [500.0, 4000.0, 12_000.0] {
        for i in 0..=200 {
            let kappa = -1.0 + i as f64 * 0.01;
            for j in 0..=180 {
                let alpha = (-90.0 + j as f64).to_radians();
                let f = at(&mf, fz, kappa, alpha);
                let eta = f.fx.hypot(f.fy) / (f.mu_peak * fz);
                assert!(
                    eta <= 1.001,
                    "eta {eta} at kappa {kappa} alpha {alpha} fz {fz}"
                );
            }
        }
    }
}

#[test]
fn eta_reaches_one_at_the_pure_slip_peaks() {
    let mf = unshifted();
    let fz = 4000.0;
    let best = |f: &dyn Fn(f64) -> tyre::TyreForces| {
        (0..=20_000)
            .map(|i| f(i as f64 * 1e-4))
            .map(|t| t.fx.hypot(t.fy) / (t.mu_peak * fz))
            .fold(0.0, f64::max)
    };
    let eta_y = best(&|a| at(&mf, fz, 0.0, a));
    let eta_x = best(&|k| at(&mf, fz, -k, 0.0));
    assert!(
        (eta_y - 1.0).abs() < 1e-6 && (eta_x - 1.0).abs() < 1e-6,
        "{eta_y} {eta_x}"
    );
}

#[test]
fn braking_reduces_side_force_and_locked_wheel_slides_along_its_slip() {
    let mf = MagicFormula::default();
    let free = at(&mf, 4000.0, 0.0, 0.05);
    let braked = at(&mf, 4000.0, -0.1, 0.05);
    let locked = at(&mf, 4000.0, -1.0, 0.05);
    assert!(braked.fy < free.fy && locked.fy < braked.fy && locked.fy > 0.0);
    assert!(locked.fx < 0.0 && locked.fx.abs() > 10.0 * locked.fy);
}

#[test]
fn aligning_moment_trail_is_about_25_mm_at_small_slip_and_vanishes_at_saturation() {
    let mf = MagicFormula::default();
    let small = at(&mf, 4000.0, 0.0, 1e-4);
    let t = -small.mz / small.fy;
    assert!((t - 0.0248).abs() < 1e-4, "trail {t}");
    let sliding = at(&mf, 4000.0, 0.0, 0.5);
    assert_eq!(sliding.mz, 0.0);
}

#[test]
fn pure_slip_is_hassan_eq_8_including_shifts() {
    // Outside the peak (where the vertical shift could be clipped) the combined law in pure
    // slip is exactly D sin(C atan(B phi)) + S_v with phi from the shifted slip.
    let mf = MagicFormula {
        PHY1: 0.004,
        PVY1: 0.03,
        PHX1: 0.002,
        PVX1: -0.02,
        ..MagicFormula::default()
    };
    for fz in [2000.0, 4000.0, 6000.0] {
        let cy = mf.lateral_curve(fz, 0.0, 1.0);
        let cx = mf.longitudinal_curve(fz, 0.0, 1.0);
        for alpha in [-0.3, -0.05, 0.0, 0.02, 0.05] {
            // kappa = -S_hx puts the longitudinal slip at zero so the lateral curve is pure.
            let f = at(&mf, fz, -0.002, alpha);
            assert!(
                (f.fy - cy.force(alpha)).abs() < 1e-9 * fz,
                "{fz} {alpha}: {} {}",
                f.fy,
                cy.force(alpha)
            );
        }
        for kappa in [0.01, 0.05, 0.5] {
            let f = at(&mf, fz, kappa, -0.004);
            assert!((f.fx - cx.force(kappa)).abs() < 1e-9 * fz);
        }
    }
}
