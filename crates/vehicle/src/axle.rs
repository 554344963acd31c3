//! What depends on the suspension architecture of an axle (`susp.<axle>.kind`), kept in one
//! place: where the wheel centres and spring seats are and how fast they move, the camber,
//! the unsprung equations of motion, the design state and the static unknowns. Each stage
//! of the right-hand side matches the kind once per axle here. Slots per axle `k`: left
//! corner `2k`, right corner `2k + 1` (state layout in [`crate::dynamics::idx`]).

use crate::dynamics::idx::{ROLL, WU, ZU};
use crate::dynamics::{cross, dot, small_sin_cos, Derived, Tilt};
use crate::params::{Params, SuspensionKind};

/// Vertical positions and speeds of the unsprung parts at the corners, from the state.
#[derive(Clone, Copy)]
pub(crate) struct Corners {
    /// Wheel-centre height and its rate, m and m/s.
    pub zw: [f64; 4],
    pub zwd: [f64; 4],
    /// Spring-seat height and its rate (independent: the wheel centre), m and m/s.
    pub zseat: [f64; 4],
    pub zseatd: [f64; 4],
    /// Camber to the road, rad (ISO 8855: positive tops out to the left).
    pub gamma: [f64; 4],
    /// Cosine of the axle roll angle per axle (1 for an independent axle, not read there).
    pub axle_cos: [f64; 2],
}

/// Wheel centres, spring seats and camber from the state (Hassan eqs 3, 5-7 for independent
/// corners; truck eq 2.3 for a solid axle: heave `za` and roll `pa` of the axle).
#[inline(always)]
pub(crate) fn corners(p: &Params, x: &[f64]) -> Corners {
    let mut c = Corners {
        zw: [0.0; 4],
        zwd: [0.0; 4],
        zseat: [0.0; 4],
        zseatd: [0.0; 4],
        gamma: [0.0; 4],
        axle_cos: [1.0; 2],
    };
    for k in 0..2 {
        let (l, r) = (2 * k, 2 * k + 1);
        let a = &p.susp[k];
        match a.kind {
            SuspensionKind::Independent => {
                for i in [l, r] {
                    c.zw[i] = x[ZU + i];
                    c.zwd[i] = x[WU + i];
                    c.zseat[i] = c.zw[i];
                    c.zseatd[i] = c.zwd[i];
                    c.gamma[i] = -a.camber_roll_coeff * x[ROLL];
                }
            }
            SuspensionKind::SolidAxle => {
                let (za, zad) = (x[ZU + l], x[WU + l]);
                let (sa, ca) = x[ZU + r].sin_cos();
                let pad = x[WU + r];
                let ht = 0.5 * a.track;
                let hs = 0.5 * a.spring_track;
                c.zw[l] = za + ht * sa;
                c.zw[r] = za - ht * sa;
                c.zwd[l] = zad + ht * ca * pad;
                c.zwd[r] = zad - ht * ca * pad;
                c.zseat[l] = za + hs * sa;
                c.zseat[r] = za - hs * sa;
                c.zseatd[l] = zad + hs * ca * pad;
                c.zseatd[r] = zad - hs * ca * pad;
                c.gamma[l] = -x[ZU + r];
                c.gamma[r] = -x[ZU + r];
                c.axle_cos[k] = ca;
            }
        }
    }
    c
}

/// Vertical forces at the corners on the unsprung parts, N (positive up on the body, so
/// down on the unsprung part), and the yaw-frame lateral tyre forces.
pub(crate) struct CornerLoads<'a> {
    pub fz: &'a [f64; 4],
    /// Spring + damper + active + anti-roll bar.
    pub fsusp: &'a [f64; 4],
    pub fjack: &'a [f64; 4],
    pub fanti: &'a [f64; 4],
    /// Tyre forces turned into the yaw frame, `[x, y]`.
    pub fxy: &'a [[f64; 2]; 4],
}

/// The sprung body's motion the unsprung parts follow horizontally.
pub(crate) struct BodyMotion {
    pub tilt: Tilt,
    /// Rates p, q, r.
    pub om: [f64; 3],
    /// `w x v` of the body-axis velocities.
    pub wv: [f64; 3],
    /// Body-axis accelerations du, dv, dw, dp, dq, dr.
    pub acc: [f64; 6],
}

/// Unsprung vertical dynamics: wheel hop per independent corner, axle heave and roll of a
/// solid axle (truck eq 2.3, its lateral link at roll-centre height).
#[inline(always)]
pub(crate) fn dynamics(
    p: &Params,
    d: &Derived,
    x: &[f64],
    c: &Corners,
    f: &CornerLoads,
    b: &BodyMotion,
    dx: &mut [f64],
) {
    let g = p.vehicle.gravity;
    let (fz, fsusp, fjack, fanti) = (f.fz, f.fsusp, f.fjack, f.fanti);
    for k in 0..2 {
        let (l_, r_) = (2 * k, 2 * k + 1);
        let a = &p.susp[k];
        match a.kind {
            SuspensionKind::Independent => {
                for i in [l_, r_] {
                    let m = d.m_u[i];
                    dx[ZU + i] = x[WU + i];
                    dx[WU + i] = (fz[i] - fsusp[i] - fjack[i] - fanti[i] - m * g) / m;
                }
            }
            SuspensionKind::SolidAxle => {
                let ma = d.m_u[l_] + d.m_u[r_];
                let ht = 0.5 * a.track;
                let hs = 0.5 * a.spring_track;
                let ca = c.axle_cos[k];
                dx[ZU + l_] = x[WU + l_];
                dx[ZU + r_] = x[WU + r_];
                dx[WU + l_] = ((fz[l_] + fz[r_])
                    - (fsusp[l_] + fsusp[r_])
                    - (fanti[l_] + fanti[r_])
                    - ma * g)
                    / ma;
                // Lateral link (Panhard) force at roll-centre height: tyre forces less the
                // axle's own lateral inertia (acceleration of its attachment point).
                let (om, wv, acc) = (b.om, b.wv, b.acc);
                let pt = [d.cx[l_], 0.0, d.z_rc[l_]];
                let (tangential, centripetal) = (
                    cross([acc[3], acc[4], acc[5]], pt),
                    cross(om, cross(om, pt)),
                );
                let acc_pt = [
                    acc[0] + wv[0] + tangential[0] + centripetal[0],
                    acc[1] + wv[1] + tangential[1] + centripetal[1],
                    acc[2] + wv[2] + tangential[2] + centripetal[2],
                ];
                let hy = b.tilt.row_y();
                let ay_pt = dot(hy, acc_pt);
                let fy_tyres = f.fxy[l_][1] + f.fxy[r_][1];
                let f_link = fy_tyres - ma * ay_pt;
                let re = p.wheel[k].unloaded_radius;
                let moment = ca * ht * (fz[l_] - fz[r_]) - hs * (fsusp[l_] - fsusp[r_])
                    + re * fy_tyres
                    + (a.roll_centre_height - re) * f_link;
                dx[WU + r_] = moment / a.axle_roll_inertia;
            }
        }
    }
}

/// Vertical speeds of the wheel centres (solid axle: axle heave plus roll at the half track),
/// for the validity check between steps (the Taylor cosine: no library call per step).
pub fn wheel_vertical_speeds(p: &Params, x: &[f64]) -> [f64; 4] {
    let mut s = [0.0; 4];
    for k in 0..2 {
        let (l, r) = (2 * k, 2 * k + 1);
        match p.susp[k].kind {
            SuspensionKind::Independent => {
                s[l] = x[WU + l];
                s[r] = x[WU + r];
            }
            SuspensionKind::SolidAxle => {
                let ht = 0.5 * p.susp[k].track;
                let roll = ht * small_sin_cos(x[ZU + r]).1 * x[WU + r];
                s[l] = x[WU + l] + roll;
                s[r] = x[WU + l] - roll;
            }
        }
    }
    s
}

/// Per-corner geometry fixed at initialisation: spring y (independent: the wheel; solid
/// axle: the spring seat), m, and the jacking factor (`-sign(y) tan(gamma)`, Hac eq 1,
/// Fig 7; 0 for a solid axle, whose lateral link carries no jacking).
pub(crate) fn spring_y_and_jack(p: &Params, k: usize, side: f64, wheel_y: f64) -> (f64, f64) {
    let ax = &p.susp[k];
    match ax.kind {
        SuspensionKind::Independent => (wheel_y, -side * ax.roll_centre_height / (0.5 * ax.track)),
        SuspensionKind::SolidAxle => (side * 0.5 * ax.spring_track, 0.0),
    }
}

/// The unsprung states of axle `k` at design (wheel-centre or axle-centre height `zu_ref`
/// of the left corner and, for a solid axle, zero axle roll in the right slot).
pub(crate) fn set_design_state(p: &Params, d: &Derived, k: usize, x: &mut [f64]) {
    let (l, r) = (2 * k, 2 * k + 1);
    match p.susp[k].kind {
        SuspensionKind::Independent => {
            x[ZU + l] = d.zu_ref[l];
            x[ZU + r] = d.zu_ref[r];
        }
        SuspensionKind::SolidAxle => {
            x[ZU + l] = d.zu_ref[l];
            x[ZU + r] = 0.0;
        }
    }
}

/// The static unknown of axle `k`: the states moved together (left and right, so the state
/// stays mirror-symmetric) and the acceleration that must vanish.
pub(crate) fn static_unknown(p: &Params, k: usize) -> (Vec<usize>, usize) {
    let (l, r) = (2 * k, 2 * k + 1);
    match p.susp[k].kind {
        SuspensionKind::Independent => (vec![ZU + l, ZU + r], WU + l),
        SuspensionKind::SolidAxle => (vec![ZU + l], WU + l),
    }
}
