//! Characteristic quantities of a parameter set, computed without simulating: static
//! loads, inertias of the whole vehicle, rollover and handling indices (Allen 2003), roll
//! stiffness and gradient, ride frequencies. The FMU exposes them as calculated parameters.
//!
//! All are for the vehicle at rest on a level road (no aerodynamic lift) and use the same
//! mass split as the model (`dynamics::initialise`): unsprung masses are point masses at the
//! wheel centres, the sprung CG follows from the total CG.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use tyre::{ForceLaw, TyreInput};

use crate::params::{Params, SpringKind, SuspensionKind};

/// Standard gravity used for "per g" quantities (the FMU's display unit deg/g uses it).
pub const G_STANDARD: f64 = 9.80665;

/// Mass split and static geometry (the same formulas as `dynamics::initialise`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MassSplit {
    /// Sprung mass, kg.
    pub m_s: f64,
    /// Sprung CG behind the front axle, m.
    pub a_s: f64,
    /// Sprung CG height, m.
    pub h_s: f64,
    /// Unsprung mass per axle (both sides), kg.
    pub m_u_axle: [f64; 2],
}

impl MassSplit {
    pub fn of(p: &Params) -> MassSplit {
        let v = &p.vehicle;
        let m_u_axle = [2.0 * p.susp[0].unsprung_mass, 2.0 * p.susp[1].unsprung_mass];
        let m_s = v.mass - m_u_axle[0] - m_u_axle[1];
        // Moments about the front axle and the ground (unsprung CGs at the wheel centres).
        let a_s = (v.mass * v.cg_to_front - m_u_axle[1] * v.wheelbase) / m_s;
        let h_s = (v.mass * v.cg_height
            - m_u_axle[0] * p.wheel[0].unloaded_radius
            - m_u_axle[1] * p.wheel[1].unloaded_radius)
            / m_s;
        MassSplit {
            m_s,
            a_s,
            h_s,
            m_u_axle,
        }
    }

    /// Static sprung load per axle, N.
    pub fn sprung_axle_load(&self, p: &Params) -> [f64; 2] {
        let l = p.vehicle.wheelbase;
        let w = self.m_s * p.vehicle.gravity;
        [w * (l - self.a_s) / l, w * self.a_s / l]
    }
}

/// Everything this module derives from a parameter set. Axle arrays `[front, rear]`,
/// corner arrays `[fl, fr, rl, rr]`; SI units.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Characteristics {
    pub split: MassSplit,
    /// Static tyre load per corner, N.
    pub corner_load: [f64; 4],
    /// Static axle load, N.
    pub axle_load: [f64; 2],
    /// Front axle load over the total weight, -.
    pub front_weight_share: f64,
    /// Roll, pitch, yaw inertia of the whole vehicle about its total CG, kg m^2.
    pub inertia_total: [f64; 3],
    /// Static stability factor `T / (2 H_cg)` with the mean track, - (Allen eq 14).
    pub static_stability_factor: f64,
    /// Distance from the total CG to the tyre contact line `e = hypot(H_cg, T/2)`, m.
    pub cg_to_contact: f64,
    /// Roll divergence time constant at tip-up `T_d`, s (Allen eq 13).
    pub roll_divergence_time: f64,
    /// Axle cornering stiffness (both tyres, linearised at the static load), N/rad.
    pub cornering_stiffness: [f64; 2],
    /// Understeer gradient, rad per m/s^2 (positive = understeer).
    pub understeer_gradient: f64,
    /// `sqrt(L / |K|)`: characteristic speed when understeering, critical speed when
    /// oversteering, 0 for neutral steer, m/s.
    pub characteristic_speed: f64,
    /// Suspension roll stiffness per axle (springs and anti-roll bar, body against axle),
    /// N m/rad.
    pub roll_stiffness: [f64; 2],
    /// Suspension roll stiffness in series with the tyres' vertical roll stiffness, N m/rad.
    pub roll_stiffness_with_tyres: [f64; 2],
    /// Front share of the suspension roll stiffness, -.
    pub front_roll_stiffness_share: f64,
    /// Steady-state body roll angle per lateral acceleration, rad per m/s^2.
    pub roll_gradient: f64,
    /// Sprung-mass (body bounce) natural frequency per axle, Hz.
    pub ride_frequency: [f64; 2],
    /// Damping ratio of that mode, -.
    pub ride_damping: [f64; 2],
}

/// Spring rate at the static position of one spring of axle `k`, N/m. The air spring's
/// rate is its elastic rate `C_e` (below the pipe resonance the pipe air follows the bag,
/// truck eq 2.6); the table spring's is the slope of the segment holding the static load.
pub fn static_spring_rate(p: &Params, k: usize) -> f64 {
    let s = &p.susp[k].spring;
    match s.kind {
        SpringKind::Linear | SpringKind::Progressive => s.rate,
        SpringKind::Air => s.air.elastic_rate,
        SpringKind::Table => {
            let split = MassSplit::of(p);
            let load = 0.5 * split.sprung_axle_load(p)[k];
            match crate::elements::table_deflection_for(s, load) {
                Some(x) => {
                    let h = 1e-6;
                    (crate::elements::table_force(s, x + h)
                        - crate::elements::table_force(s, x - h))
                        / (2.0 * h)
                }
                None => 0.0,
            }
        }
    }
}

/// Lateral distance between the springs of axle `k` (wheels for independent suspension).
fn spring_track(p: &Params, k: usize) -> f64 {
    match p.susp[k].kind {
        SuspensionKind::Independent => p.susp[k].track,
        SuspensionKind::SolidAxle => p.susp[k].spring_track,
    }
}

/// Suspension roll stiffness of axle `k`: springs `k s^2 / 2` plus the anti-roll bar, N m/rad.
pub fn suspension_roll_stiffness(p: &Params, k: usize) -> f64 {
    let s = spring_track(p, k);
    0.5 * static_spring_rate(p, k) * s * s + p.susp[k].anti_roll_bar
}

/// Vertical roll stiffness of the two tyres of axle `k`, `k_t T^2 / 2`, N m/rad.
pub fn tyre_roll_stiffness(p: &Params, k: usize) -> f64 {
    let t = p.susp[k].track;
    0.5 * p.tyre[k].vertical.stiffness * t * t
}

/// Inertia of the unsprung masses and of the sprung mass's offset from the total CG about
/// the total CG, `[x, y, z]`, kg m^2 (parallel-axis terms): total inertia = sprung body
/// inertia + these. Independent wheels are point masses at the wheel centres; a solid
/// axle's mass sits at its centre for roll and contributes its own roll inertia, while in
/// yaw its two halves sit at the wheels, as in the model's mass matrix.
pub fn inertia_offsets(p: &Params) -> [f64; 3] {
    let v = &p.vehicle;
    let split = MassSplit::of(p);
    let (a, b, h) = (v.cg_to_front, v.wheelbase - v.cg_to_front, v.cg_height);
    let dx_s = a - split.a_s;
    let dz_s = split.h_s - h;
    let mut ix = split.m_s * dz_s * dz_s;
    let mut iy = split.m_s * (dx_s * dx_s + dz_s * dz_s);
    let mut iz = split.m_s * dx_s * dx_s;
    for k in 0..2 {
        let ax = &p.susp[k];
        let m = split.m_u_axle[k];
        let x = if k == 0 { a } else { b };
        let dz = p.wheel[k].unloaded_radius - h;
        let y = 0.5 * ax.track;
        ix += m * dz * dz
            + match ax.kind {
                SuspensionKind::Independent => m * y * y,
                SuspensionKind::SolidAxle => ax.axle_roll_inertia,
            };
        iy += m * (x * x + dz * dz);
        iz += m * (x * x + y * y);
    }
    [ix, iy, iz]
}

/// Slopes `(dF_y, dM_z)` of the two tyres of axle `k` at the static corner loads with
/// respect to the input that `set` varies (slip angle: cornering and aligning stiffness;
/// camber: camber stiffness): central difference of the selected tyre law at +-1e-4 rad,
/// N/rad and N m/rad.
fn axle_slope(
    p: &Params,
    k: usize,
    corner_load: &[f64; 4],
    set: fn(&mut TyreInput, f64),
) -> (f64, f64) {
    let h = 1e-4;
    let (mut dfy, mut dmz) = (0.0, 0.0);
    for i in [2 * k, 2 * k + 1] {
        let f = |x: f64| {
            let mut input = TyreInput {
                fz: corner_load[i],
                surface: p.surface[i],
                ..Default::default()
            };
            set(&mut input, x);
            p.tyre[k].forces(&input)
        };
        let (plus, minus) = (f(h), f(-h));
        dfy += (plus.fy - minus.fy) / (2.0 * h);
        dmz += (plus.mz - minus.mz) / (2.0 * h);
    }
    (dfy, dmz)
}

/// Roll gradient, rad per m/s^2, for the suspension roll stiffnesses `ks` (body against
/// axle). Moment balance about the roll axis, `m_s h' a_y + m_s g h' phi = sum M_k`, with
/// the body roll `phi` the sum of suspension roll `M_k / K_s` and axle roll on the tyres
/// `(M_k + A_k a_y) / K_t`, where `A_k a_y` is the load transfer the axle carries through
/// its roll centre and unsprung mass. With `h'` the sprung CG above the roll axis this gives
/// `phi / a_y = (m_s h' + sum (K_k / K_t) A_k) / (sum K_k - m_s g h')`, which reduces to
/// `m_s h' / (K_phi - m_s g h')` for rigid tyres. Infinite when the body is statically
/// unstable in roll.
fn roll_gradient_for(p: &Params, split: &MassSplit, ks: [f64; 2]) -> f64 {
    roll_response(p, split, ks).0
}

/// Roll gradient (see [`roll_gradient_for`]) and the axles' roll on their tyres per unit
/// lateral acceleration, `(M_k + A_k a_y) / K_t` with `M_k = K_k (phi - A_k a_y / K_t)`.
fn roll_response(p: &Params, split: &MassSplit, ks: [f64; 2]) -> (f64, [f64; 2]) {
    let l = p.vehicle.wheelbase;
    let g = p.vehicle.gravity;
    let (a_s, b_s) = (split.a_s, l - split.a_s);
    let rc = [p.susp[0].roll_centre_height, p.susp[1].roll_centre_height];
    let h_axis = (rc[0] * b_s + rc[1] * a_s) / l;
    let hp = split.h_s - h_axis;
    let m_s_axle = [split.m_s * b_s / l, split.m_s * a_s / l];
    let mut num = split.m_s * hp;
    let mut den = -split.m_s * g * hp;
    let mut terms = [(0.0, 0.0, 0.0); 2];
    for k in 0..2 {
        let kt = tyre_roll_stiffness(p, k);
        let kk = ks[k] * kt / (ks[k] + kt);
        let a_k = m_s_axle[k] * rc[k] + split.m_u_axle[k] * p.wheel[k].unloaded_radius;
        num += kk / kt * a_k;
        den += kk;
        terms[k] = (kk, kt, a_k);
    }
    if !(den > 0.0) {
        return (f64::INFINITY, [f64::INFINITY; 2]);
    }
    let phi = num / den;
    let axle = terms.map(|(kk, kt, a_k)| (kk * (phi - a_k / kt) + a_k) / kt);
    (phi, axle)
}

/// Computes every characteristic of `p`. Meaningful for a parameter set that passes
/// [`Params::validate`]; otherwise values may be non-finite, never a panic.
pub fn characteristics(p: &Params) -> Characteristics {
    let v = &p.vehicle;
    let g = v.gravity;
    let l = v.wheelbase;
    let split = MassSplit::of(p);
    let sprung = split.sprung_axle_load(p);
    let mut c = Characteristics {
        split,
        ..Default::default()
    };
    for i in 0..4 {
        let k = i / 2;
        c.corner_load[i] = 0.5 * sprung[k] + p.susp[k].unsprung_mass * g;
    }
    c.axle_load = [
        c.corner_load[0] + c.corner_load[1],
        c.corner_load[2] + c.corner_load[3],
    ];
    c.front_weight_share = c.axle_load[0] / (c.axle_load[0] + c.axle_load[1]);

    let off = inertia_offsets(p);
    c.inertia_total = [
        p.body.ixx + off[0],
        p.body.iyy + off[1],
        p.body.izz + off[2],
    ];

    // Allen eqs 11-13 with F_c = sqrt(2) m g (tip-up at about 1 g lateral) and the inertia
    // about the contact line I'_x = I_x + m e^2.
    let track = 0.5 * (p.susp[0].track + p.susp[1].track);
    let h = v.cg_height;
    c.static_stability_factor = track / (2.0 * h);
    c.cg_to_contact = h.hypot(0.5 * track);
    let e = c.cg_to_contact;
    let ix_contact = c.inertia_total[0] + v.mass * e * e;
    c.roll_divergence_time = (ix_contact / (2f64.sqrt() * v.mass * g * e)).sqrt();

    for k in 0..2 {
        c.roll_stiffness[k] = suspension_roll_stiffness(p, k);
        let kt = tyre_roll_stiffness(p, k);
        c.roll_stiffness_with_tyres[k] = c.roll_stiffness[k] * kt / (c.roll_stiffness[k] + kt);
    }
    c.front_roll_stiffness_share =
        c.roll_stiffness[0] / (c.roll_stiffness[0] + c.roll_stiffness[1]);
    let (roll_gradient, axle_roll) = roll_response(p, &split, c.roll_stiffness);
    c.roll_gradient = roll_gradient;

    // Steady-state bicycle model (Allen eqs 9-10) with roll camber (independent wheels
    // follow the body roll, solid axles their axle roll, as in the model) and lateral-force
    // steer compliance (Hac eq 18): each axle needs the slip angle
    // alpha_k = (m_k - C_gamma,k dgamma_k/da_y) a_y / C_alpha,k, so
    // delta = L/R + (alpha_f' - alpha_r' + K_F,f m_f - K_F,r m_r) a_y. The aligning moments
    // act on the yaw as in the model: with the pneumatic trails t_k = -dM_z/dF_y at small
    // slip, the yaw balance `a F_f - b F_r + M_z,f + M_z,r = 0` shares the lateral force as
    // m_f = m (b + t_r)/(L - t_f + t_r), m_r = m (a - t_f)/(L - t_f + t_r) instead of m b/L,
    // m a/L (pneumatic trail and `M_z = -C_m alpha`: overview seed, tyre mechanics).
    let set_alpha: fn(&mut TyreInput, f64) = |t, x| t.alpha = x;
    let set_gamma: fn(&mut TyreInput, f64) = |t, x| t.gamma = x;
    let mut trail = [0.0; 2];
    for k in 0..2 {
        let (dfy, dmz) = axle_slope(p, k, &c.corner_load, set_alpha);
        c.cornering_stiffness[k] = dfy;
        trail[k] = -dmz / dfy;
    }
    let a = l * c.axle_load[1] / (c.axle_load[0] + c.axle_load[1]);
    let m_total = (c.axle_load[0] + c.axle_load[1]) / g;
    let arm = l - trail[0] + trail[1];
    let m_axle = [
        m_total * (l - a + trail[1]) / arm,
        m_total * (a - trail[0]) / arm,
    ];
    let mut slip_per_ay = [0.0; 2];
    for k in 0..2 {
        let camber_per_ay = match p.susp[k].kind {
            SuspensionKind::Independent => -p.susp[k].camber_roll_coeff * c.roll_gradient,
            SuspensionKind::SolidAxle => -axle_roll[k],
        };
        let (c_gamma, _) = axle_slope(p, k, &c.corner_load, set_gamma);
        slip_per_ay[k] = (m_axle[k] - c_gamma * camber_per_ay) / c.cornering_stiffness[k];
    }
    let comp = p.steer.compliance;
    c.understeer_gradient =
        slip_per_ay[0] - slip_per_ay[1] + comp[0] * m_axle[0] - comp[1] * m_axle[1];
    c.characteristic_speed = if c.understeer_gradient.abs() > 1e-12 {
        (l / c.understeer_gradient.abs()).sqrt()
    } else {
        0.0
    };

    // Body bounce per axle: the corner's sprung mass on spring and tyre in series; the
    // damper acts across the spring (mean of bump and rebound).
    for k in 0..2 {
        let m = 0.5 * sprung[k] / g;
        let ks = static_spring_rate(p, k);
        let kt = p.tyre[k].vertical.stiffness;
        let ride = ks * kt / (ks + kt);
        let omega = (ride / m).sqrt();
        let damper = 0.5 * (p.susp[k].damper.bump + p.susp[k].damper.rebound);
        c.ride_frequency[k] = omega / (2.0 * PI);
        c.ride_damping[k] = damper / (2.0 * m * omega);
    }
    c
}

/// Sets the anti-roll bars of `p` so that the roll gradient is `gradient` (rad per m/s^2)
/// and the front share of the suspension roll stiffness is `front_share`, keeping the
/// springs. Errors when the springs alone already exceed the stiffness an axle needs.
pub fn tune_roll(p: &mut Params, gradient: f64, front_share: f64) -> Result<(), String> {
    if !(gradient > 0.0 && front_share > 0.0 && front_share < 1.0) {
        return Err(format!(
            "roll target {gradient} rad s^2/m, front share {front_share}: out of range"
        ));
    }
    let split = MassSplit::of(p);
    let ks_of = |total: f64| [front_share * total, (1.0 - front_share) * total];
    // The gradient falls monotonically with the total stiffness: bisect on a log scale.
    let (mut lo, mut hi) = (1.0_f64, 1e9_f64);
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if roll_gradient_for(p, &split, ks_of(mid)) > gradient {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ks = ks_of(0.5 * (lo + hi));
    for k in 0..2 {
        let s = spring_track(p, k);
        let springs = 0.5 * static_spring_rate(p, k) * s * s;
        let bar = ks[k] - springs;
        if bar < 0.0 {
            return Err(format!(
                "susp.{}: springs give {springs:.0} N m/rad, more than the {:.0} N m/rad the roll target needs",
                crate::params::AXLES[k],
                ks[k]
            ));
        }
        p.susp[k].anti_roll_bar = bar;
    }
    Ok(())
}
