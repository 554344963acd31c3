//! Tyre and wheel parameters per axle (value references 2000-2499 front, 2500-2999 rear)
//! and the road surface per wheel (3000-3099), crate `tyre`.

use super::*;
use tyre::{LawKind, Surface};

/// Tyre and wheel parameters of axle `$i` named `$ax`, value references from `$b`.
#[rustfmt::skip]
macro_rules! tyre_and_wheel {
    ($i:tt, $ax:literal, $b:expr) => {
        vec![
            e!($b, concat!("tyre.", $ax, ".law"), LawKind, "Tyre force law", tyre[$i].law),
            p!($b + 1, concat!("tyre.", $ax, ".vertical.stiffness"), "N/m", 1e3, 1e8, "Radial tyre stiffness (Hassan eq 7)", tyre[$i].vertical.stiffness),
            p!($b + 2, concat!("tyre.", $ax, ".vertical.damping"), "N.s/m", 0.0, 1e6, "Radial tyre damping", tyre[$i].vertical.damping),
            p!($b + 3, concat!("tyre.", $ax, ".relaxation.sigmaKappa"), "m", 1e-3, 10.0, "Longitudinal relaxation length", tyre[$i].relaxation.sigma_kappa),
            p!($b + 4, concat!("tyre.", $ax, ".relaxation.sigmaAlpha"), "m", 1e-3, 10.0, "Lateral relaxation length", tyre[$i].relaxation.sigma_alpha),
            p!($b + 5, concat!("tyre.", $ax, ".lowSpeed.vLow"), "m/s", 1e-3, 20.0, "Speed below which low-speed contact damping fades in", tyre[$i].low_speed.v_low),
            p!($b + 6, concat!("tyre.", $ax, ".lowSpeed.cKappa"), "s/m", 0.0, 10.0, "Low-speed longitudinal damping, slip per slip speed", tyre[$i].low_speed.c_kappa),
            p!($b + 7, concat!("tyre.", $ax, ".lowSpeed.cAlpha"), "s/m", 0.0, 10.0, "Low-speed lateral damping, slip per lateral speed", tyre[$i].low_speed.c_alpha),
            p!($b + 8, concat!("tyre.", $ax, ".rollingResistance"), "", 0.0, 0.5, "Rolling resistance coefficient f_r", tyre[$i].rolling.coefficient),
            p!($b + 9, concat!("tyre.", $ax, ".rollingResistanceSpeed"), "m/s", 1e-4, 10.0, "Circumferential speed over which rolling resistance builds up", tyre[$i].rolling.v_smooth),
            p!($b + 10, concat!("tyre.", $ax, ".linear.corneringStiffness"), "N/rad", 0.0, 1e7, "Linear law: cornering stiffness at nominal load", tyre[$i].linear.cornering_stiffness),
            p!($b + 11, concat!("tyre.", $ax, ".linear.slipStiffness"), "N", 0.0, 1e7, "Linear law: longitudinal slip stiffness at nominal load", tyre[$i].linear.slip_stiffness),
            p!($b + 12, concat!("tyre.", $ax, ".linear.FzNominal"), "N", 1.0, 1e6, "Linear law: nominal load of the stiffnesses", tyre[$i].linear.fz_nominal),
            p!($b + 13, concat!("tyre.", $ax, ".linear.trail"), "m", 0.0, 0.5, "Linear law: pneumatic trail", tyre[$i].linear.trail),
            p!($b + 14, concat!("tyre.", $ax, ".linear.mu"), "", 0.0, 3.0, "Linear law: friction coefficient reported for utilisation", tyre[$i].linear.mu),
            p!($b + 20, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C1"), "", 0.0, 3.0, "Burckhardt dry asphalt C1 (truck Table 1)", tyre[$i].burckhardt.dry_asphalt.c1),
            p!($b + 21, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C2"), "", 0.0, 1e4, "Burckhardt dry asphalt C2", tyre[$i].burckhardt.dry_asphalt.c2),
            p!($b + 22, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C3"), "", 0.0, 3.0, "Burckhardt dry asphalt C3", tyre[$i].burckhardt.dry_asphalt.c3),
            p!($b + 23, concat!("tyre.", $ax, ".burckhardt.wetGravel.C1"), "", 0.0, 3.0, "Burckhardt wet gravel C1", tyre[$i].burckhardt.wet_gravel.c1),
            p!($b + 24, concat!("tyre.", $ax, ".burckhardt.wetGravel.C2"), "", 0.0, 1e4, "Burckhardt wet gravel C2", tyre[$i].burckhardt.wet_gravel.c2),
            p!($b + 25, concat!("tyre.", $ax, ".burckhardt.wetGravel.C3"), "", 0.0, 3.0, "Burckhardt wet gravel C3", tyre[$i].burckhardt.wet_gravel.c3),
            p!($b + 26, concat!("tyre.", $ax, ".burckhardt.ice.C1"), "", 0.0, 3.0, "Burckhardt ice C1", tyre[$i].burckhardt.ice.c1),
            p!($b + 27, concat!("tyre.", $ax, ".burckhardt.ice.C2"), "", 0.0, 1e4, "Burckhardt ice C2", tyre[$i].burckhardt.ice.c2),
            p!($b + 28, concat!("tyre.", $ax, ".burckhardt.ice.C3"), "", 0.0, 3.0, "Burckhardt ice C3", tyre[$i].burckhardt.ice.c3),
            p!($b + 29, concat!("tyre.", $ax, ".burckhardt.trail"), "m", 0.0, 0.5, "Burckhardt law: pneumatic trail at small slip", tyre[$i].burckhardt.trail),
            p!($b + 40, concat!("tyre.", $ax, ".mf.FNOMIN"), "N", 1.0, 1e6, "MF nominal load F_z0", tyre[$i].mf.FNOMIN),
            p!($b + 41, concat!("tyre.", $ax, ".mf.UNLOADED_RADIUS"), "m", 0.05, 3.0, "MF unloaded radius R_0 (scales the trail)", tyre[$i].mf.UNLOADED_RADIUS),
            p!($b + 42, concat!("tyre.", $ax, ".mf.PCX1"), "", 0.1, 5.0, "MF longitudinal shape factor C_x", tyre[$i].mf.PCX1),
            p!($b + 43, concat!("tyre.", $ax, ".mf.PDX1"), "", 0.0, 5.0, "MF longitudinal friction mu_x at F_z0", tyre[$i].mf.PDX1),
            p!($b + 44, concat!("tyre.", $ax, ".mf.PDX2"), "", -5.0, 5.0, "MF variation of mu_x with load", tyre[$i].mf.PDX2),
            p!($b + 45, concat!("tyre.", $ax, ".mf.PDX3"), "", -100.0, 100.0, "MF variation of mu_x with camber squared", tyre[$i].mf.PDX3),
            p!($b + 46, concat!("tyre.", $ax, ".mf.PEX1"), "", -100.0, 1.0, "MF longitudinal curvature E_x at F_z0", tyre[$i].mf.PEX1),
            p!($b + 47, concat!("tyre.", $ax, ".mf.PEX2"), "", -100.0, 100.0, "MF variation of E_x with load", tyre[$i].mf.PEX2),
            p!($b + 48, concat!("tyre.", $ax, ".mf.PEX3"), "", -100.0, 100.0, "MF variation of E_x with load squared", tyre[$i].mf.PEX3),
            p!($b + 49, concat!("tyre.", $ax, ".mf.PEX4"), "", -1.0, 1.0, "MF E_x asymmetry drive/brake", tyre[$i].mf.PEX4),
            p!($b + 50, concat!("tyre.", $ax, ".mf.PKX1"), "", 0.0, 1000.0, "MF slip stiffness per load K_x/F_z at F_z0", tyre[$i].mf.PKX1),
            p!($b + 51, concat!("tyre.", $ax, ".mf.PKX2"), "", -100.0, 100.0, "MF variation of K_x/F_z with load", tyre[$i].mf.PKX2),
            p!($b + 52, concat!("tyre.", $ax, ".mf.PKX3"), "", -100.0, 100.0, "MF exponential variation of K_x/F_z with load", tyre[$i].mf.PKX3),
            p!($b + 53, concat!("tyre.", $ax, ".mf.PHX1"), "", -1.0, 1.0, "MF horizontal shift S_hx at F_z0", tyre[$i].mf.PHX1),
            p!($b + 54, concat!("tyre.", $ax, ".mf.PHX2"), "", -1.0, 1.0, "MF variation of S_hx with load", tyre[$i].mf.PHX2),
            p!($b + 55, concat!("tyre.", $ax, ".mf.PVX1"), "", -1.0, 1.0, "MF vertical shift S_vx/F_z at F_z0", tyre[$i].mf.PVX1),
            p!($b + 56, concat!("tyre.", $ax, ".mf.PVX2"), "", -1.0, 1.0, "MF variation of S_vx/F_z with load", tyre[$i].mf.PVX2),
            p!($b + 57, concat!("tyre.", $ax, ".mf.PCY1"), "", 0.1, 5.0, "MF lateral shape factor C_y", tyre[$i].mf.PCY1),
            p!($b + 58, concat!("tyre.", $ax, ".mf.PDY1"), "", 0.0, 5.0, "MF lateral friction mu_y at F_z0", tyre[$i].mf.PDY1),
            p!($b + 59, concat!("tyre.", $ax, ".mf.PDY2"), "", -5.0, 5.0, "MF variation of mu_y with load", tyre[$i].mf.PDY2),
            p!($b + 60, concat!("tyre.", $ax, ".mf.PDY3"), "", -100.0, 100.0, "MF variation of mu_y with camber squared", tyre[$i].mf.PDY3),
            p!($b + 61, concat!("tyre.", $ax, ".mf.PEY1"), "", -100.0, 1.0, "MF lateral curvature E_y at F_z0", tyre[$i].mf.PEY1),
            p!($b + 62, concat!("tyre.", $ax, ".mf.PEY2"), "", -100.0, 100.0, "MF variation of E_y with load", tyre[$i].mf.PEY2),
            p!($b + 63, concat!("tyre.", $ax, ".mf.PKY1"), "1/rad", 0.0, 1000.0, "MF maximum cornering stiffness per nominal load", tyre[$i].mf.PKY1),
            p!($b + 64, concat!("tyre.", $ax, ".mf.PKY2"), "", 0.01, 100.0, "MF load of peak cornering stiffness, in F_z0", tyre[$i].mf.PKY2),
            p!($b + 65, concat!("tyre.", $ax, ".mf.PKY3"), "1/rad", -100.0, 100.0, "MF variation of K_y with |camber|", tyre[$i].mf.PKY3),
            p!($b + 66, concat!("tyre.", $ax, ".mf.PHY1"), "rad", -1.0, 1.0, "MF horizontal shift S_hy at F_z0", tyre[$i].mf.PHY1),
            p!($b + 67, concat!("tyre.", $ax, ".mf.PHY2"), "rad", -1.0, 1.0, "MF variation of S_hy with load", tyre[$i].mf.PHY2),
            p!($b + 68, concat!("tyre.", $ax, ".mf.PHY3"), "", -10.0, 10.0, "MF camber thrust as equivalent slip angle", tyre[$i].mf.PHY3),
            p!($b + 69, concat!("tyre.", $ax, ".mf.PVY1"), "", -1.0, 1.0, "MF vertical shift S_vy/F_z at F_z0", tyre[$i].mf.PVY1),
            p!($b + 70, concat!("tyre.", $ax, ".mf.PVY2"), "", -1.0, 1.0, "MF variation of S_vy/F_z with load", tyre[$i].mf.PVY2),
            p!($b + 71, concat!("tyre.", $ax, ".mf.PVY3"), "1/rad", -10.0, 10.0, "MF variation of S_vy/F_z with camber", tyre[$i].mf.PVY3),
            p!($b + 72, concat!("tyre.", $ax, ".mf.PVY4"), "1/rad", -10.0, 10.0, "MF variation of S_vy/F_z with camber and load", tyre[$i].mf.PVY4),
            p!($b + 73, concat!("tyre.", $ax, ".mf.QDZ1"), "", 0.0, 1.0, "MF pneumatic trail at small slip per unloaded radius", tyre[$i].mf.QDZ1),
            p!($b + 74, concat!("tyre.", $ax, ".mf.QDZ2"), "", -10.0, 10.0, "MF variation of the trail with load", tyre[$i].mf.QDZ2),
            p!($b + 75, concat!("tyre.", $ax, ".mf.LMUX"), "", 0.0, 10.0, "MF scale factor of mu_x", tyre[$i].mf.LMUX),
            p!($b + 76, concat!("tyre.", $ax, ".mf.LMUY"), "", 0.0, 10.0, "MF scale factor of mu_y", tyre[$i].mf.LMUY),
            p!($b + 100, concat!("wheel.", $ax, ".inertia"), "kg.m2", 1e-3, 1e3, "Wheel spin inertia J_w (truck eq 2.8)", wheel[$i].inertia),
            p!($b + 101, concat!("wheel.", $ax, ".rollingRadius"), "m", 0.05, 3.0, "Effective rolling radius R_e", wheel[$i].rolling_radius),
            p!($b + 102, concat!("wheel.", $ax, ".unloadedRadius"), "m", 0.05, 3.0, "Unloaded tyre radius", wheel[$i].unloaded_radius),
            p!($b + 110, concat!("steer.", $ax, ".compliance"), "rad/N", 0.0, 1e-4, "Lateral-force steer compliance K_F (Hac eq 18)", steer.compliance[$i]),
        ]
    };
}

/// Per-wheel parameters of corner `$c` named `$cn`.
#[rustfmt::skip]
macro_rules! corner_params {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![enum_par(
            $b,
            concat!("tyre.", $cn, ".surface"),
            Surface::enum_type(),
            "Road surface under the wheel (Burckhardt law)",
            |m| code(m.sim.params.surface[$c]),
            |m, v| {
                m.sim.params.surface[$c] = decode(v)?;
                Ok(())
            },
        )]
    };
}

#[rustfmt::skip]
/// The tyre and wheel rows of both axles and the four corners.
pub(super) fn rows() -> Vec<Variable<M>> {
    let mut t = Vec::new();
    t.extend(tyre_and_wheel!(0, "front", 2000));
    t.extend(tyre_and_wheel!(1, "rear", 2500));
    t.extend(corner_params!(0, "fl", 3000));
    t.extend(corner_params!(1, "fr", 3001));
    t.extend(corner_params!(2, "rl", 3002));
    t.extend(corner_params!(3, "rr", 3003));
    t
}
