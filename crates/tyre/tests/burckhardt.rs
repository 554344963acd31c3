//! Burckhardt law against the truck paper (eqs 2.10-2.12, 2.17, Table 1).

use tyre::{Burckhardt, BurckhardtCoeffs, ForceLaw, Surface, TyreInput};

const G: f64 = 9.81;

fn pure_longitudinal(surface: Surface, kappa: f64) -> tyre::TyreForces {
    let input = TyreInput {
        fz: 4000.0,
        kappa,
        mu_scale: 1.0,
        surface,
        ..Default::default()
    };
    Burckhardt::default().forces(&input)
}

#[test]
fn dry_asphalt_peak_is_1_171_at_slip_0_170_giving_11_49_m_s2() {
    let (s, mu) = BurckhardtCoeffs::DRY_ASPHALT.peak();
    assert!((s - 0.170).abs() < 5e-4, "s_peak = {s}");
    assert!((mu - 1.171).abs() < 5e-4, "mu_peak = {mu}");
    assert!((mu * G - 11.49).abs() < 5e-3, "mu g = {}", mu * G);
    // The analytic peak is the maximum of the curve.
    for i in 0..=2000 {
        assert!(BurckhardtCoeffs::DRY_ASPHALT.mu(i as f64 * 1e-3) <= mu + 1e-12);
    }
}

#[test]
fn wet_gravel_peak_is_about_0_38_at_slip_0_140() {
    let (s, mu) = BurckhardtCoeffs::WET_GRAVEL.peak();
    assert!((s - 0.140).abs() < 5e-4, "s_peak = {s}");
    assert!((mu - 0.380).abs() < 1e-3, "mu_peak = {mu}");
}

#[test]
fn ice_rises_monotonically_to_0_05() {
    let ice = BurckhardtCoeffs::ICE;
    let mut last = 0.0;
    for i in 1..=1000 {
        let mu = ice.mu(i as f64 * 1e-3);
        // Strictly rising until it reaches 0.05 to double precision (s = 0.12), to rounding.
        let rising = if i < 100 {
            mu > last
        } else {
            mu >= last - 1e-15
        };
        assert!(rising && mu <= 0.05, "mu({}) = {mu}", i as f64 * 1e-3);
        last = mu;
    }
    assert!((last - 0.05).abs() < 1e-12);
    assert_eq!(ice.peak().1, 0.05);
    assert_eq!(pure_longitudinal(Surface::Ice, -0.5).mu_peak, 0.05);
}

#[test]
fn eta_is_one_at_the_peak_on_every_surface_with_a_peak() {
    for (surface, c) in [
        (Surface::DryAsphalt, BurckhardtCoeffs::DRY_ASPHALT),
        (Surface::WetGravel, BurckhardtCoeffs::WET_GRAVEL),
    ] {
        let (s, _) = c.peak();
        // Braking at the peak slip (s_x = kappa for kappa <= 0) ...
        let f = pure_longitudinal(surface, -s);
        let eta = f.eta(4000.0);
        assert!((eta - 1.0).abs() < 1e-12, "{surface:?}: eta = {eta}");
        // ... and combined slip with the resultant at the peak, in any direction.
        let input = TyreInput {
            fz: 4000.0,
            kappa: -s * 0.6,
            alpha: s * 0.8,
            mu_scale: 1.0,
            surface,
            ..Default::default()
        };
        let f = Burckhardt::default().forces(&input);
        let eta = f.eta(4000.0);
        assert!(
            (eta - 1.0).abs() < 1e-12,
            "{surface:?} combined: eta = {eta}"
        );
        assert!(f.fx < 0.0 && f.fy > 0.0);
        assert!(
            (f.fx / f.fy + 0.75).abs() < 1e-12,
            "force along the slip direction"
        );
    }
}

#[test]
fn driving_slip_uses_the_papers_normalisation() {
    // Truck eq 2.13: driving slip is divided by the circumferential speed, so kappa = 0.25
    // (omega R = 1.25 v) is s_x = 0.2.
    assert!((tyre::paper_slips(0.25, 0.0).0 - 0.2).abs() < 1e-15);
    assert_eq!(tyre::paper_slips(-0.3, 0.1), (-0.3, 0.1));
    assert_eq!(tyre::paper_slips(-3.0, 0.0).0, -1.0);
    let f = pure_longitudinal(Surface::DryAsphalt, 0.25);
    let mu = BurckhardtCoeffs::DRY_ASPHALT.mu(0.2);
    assert!((f.fx - mu * 4000.0).abs() < 1e-9);
}

#[test]
fn friction_scale_scales_force_and_peak() {
    let input = TyreInput {
        fz: 4000.0,
        kappa: -0.1,
        alpha: 0.05,
        mu_scale: 0.5,
        ..Default::default()
    };
    let half = Burckhardt::default().forces(&input);
    let full = Burckhardt::default().forces(&TyreInput {
        mu_scale: 1.0,
        ..input
    });
    assert!(
        (half.fx - 0.5 * full.fx).abs() < 1e-9 && (half.mu_peak - 0.5 * full.mu_peak).abs() < 1e-15
    );
}
