//! Prints pure-slip force curves of every law as CSV on stdout, for `tools/plot_tyres.py`.
//! Columns: law, surface, fz (N), sweep (`alpha`, `kappa`, or `combined`: kappa swept at a
//! fixed alpha), kappa (-), alpha (deg), fx (N), fy (N), mz (N m), mu_peak (-).

use tyre::{Burckhardt, ForceLaw, Linear, MagicFormula, Surface, TyreInput};

const LOADS: [f64; 3] = [2000.0, 4000.0, 6000.0];

fn sweep(law: &dyn ForceLaw, name: &str, surface: Surface) {
    for fz in LOADS {
        for i in 0..=400 {
            let alpha_deg = -20.0 + 0.1 * i as f64;
            row(law, name, surface, fz, "alpha", 0.0, alpha_deg);
        }
        for i in 0..=400 {
            let kappa = -1.0 + 0.005 * i as f64;
            row(law, name, surface, fz, "kappa", kappa, 0.0);
        }
    }
}

/// Braking and driving at fixed slip angles, nominal load: the combined-slip method.
fn combined(law: &dyn ForceLaw, name: &str) {
    for alpha_deg in [2.0, 4.0, 8.0] {
        for i in 0..=400 {
            let kappa = -1.0 + 0.005 * i as f64;
            row(
                law,
                name,
                Surface::DryAsphalt,
                4000.0,
                "combined",
                kappa,
                alpha_deg,
            );
        }
    }
}

fn row(
    law: &dyn ForceLaw,
    name: &str,
    surface: Surface,
    fz: f64,
    sweep: &str,
    kappa: f64,
    alpha_deg: f64,
) {
    let input = TyreInput {
        fz,
        kappa,
        alpha: alpha_deg.to_radians(),
        mu_scale: 1.0,
        surface,
        ..Default::default()
    };
    let f = law.forces(&input);
    println!(
        "{name},{surface:?},{fz},{sweep},{kappa},{alpha_deg},{},{},{},{}",
        f.fx, f.fy, f.mz, f.mu_peak
    );
}

fn main() {
    println!("law,surface,fz,sweep,kappa,alpha_deg,fx,fy,mz,mu_peak");
    sweep(
        &MagicFormula::default(),
        "magic_formula",
        Surface::DryAsphalt,
    );
    combined(&MagicFormula::default(), "magic_formula");
    for surface in [Surface::DryAsphalt, Surface::WetGravel, Surface::Ice] {
        sweep(&Burckhardt::default(), "burckhardt", surface);
    }
    sweep(&Linear::default(), "linear", Surface::DryAsphalt);
}
