//! Tyre force laws behind one interface.
//!
//! Sign conventions (ISO 8855 wheel axes; stated once here, used everywhere):
//! - x along the wheel heading in the ground plane, y to the left, z up.
//! - Slip ratio `kappa = (omega R_e - v_x) / |v_x|`: positive when driving, -1 when locked.
//! - Slip angle `alpha = atan(-v_y / |v_x|)` with `v_y` the lateral velocity of the contact
//!   patch: this is the ISO-axes convention of Pacejka (2012, sec 1.2) and of MF `.tir`
//!   files, in which a positive slip angle gives a positive lateral force `F_y`.
//! - `F_x`, `F_y` act on the tyre from the road along wheel x and y; `M_z` about z.
//!
//! The transient (lagged) slips are states of the vehicle model; the laws here turn them
//! into forces and give their rates ([`Relaxation`]).

use serde::{Deserialize, Serialize};

/// Road surface for laws that use one (Burckhardt). Truck paper Table 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Surface {
    #[default]
    DryAsphalt,
    WetGravel,
    Ice,
}

/// What a force law needs at one wheel and one instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct TyreInput {
    /// Vertical load, N (>= 0; 0 when the wheel is lifted).
    pub fz: f64,
    /// Longitudinal slip ratio, -.
    pub kappa: f64,
    /// Slip angle, rad (positive gives positive `F_y`).
    pub alpha: f64,
    /// Inclination (camber) angle to the road normal, rad, positive top of wheel towards +y.
    pub gamma: f64,
    /// Longitudinal speed of the wheel centre in wheel axes, m/s.
    pub vx: f64,
    /// Friction scale from the road (1 = nominal).
    pub mu_scale: f64,
    /// Road surface under this wheel.
    pub surface: Surface,
}

/// What a force law returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreForces {
    /// Longitudinal force, N.
    pub fx: f64,
    /// Lateral force, N.
    pub fy: f64,
    /// Aligning moment, N m.
    pub mz: f64,
    /// Peak friction coefficient available at this load and surface, so that the friction
    /// utilisation is `eta = hypot(fx, fy) / (mu_peak fz)` (truck eq 2.17).
    pub mu_peak: f64,
}

/// A tyre force law: pure function of the input.
pub trait ForceLaw {
    fn forces(&self, input: &TyreInput) -> TyreForces;
}

/// Linear tyre: `F_x = C_kappa kappa`, `F_y = C_alpha alpha`, no saturation; for checks
/// against bicycle-model theory (Allen eqs 1-10). Zero force when unloaded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Linear {
    /// Cornering stiffness at the nominal load, N/rad.
    pub cornering_stiffness: f64,
    /// Longitudinal slip stiffness at the nominal load, N (per unit slip).
    pub slip_stiffness: f64,
    /// Nominal load the stiffnesses are given at, N; stiffness scales linearly with F_z.
    pub fz_nominal: f64,
    /// Pneumatic trail, m (M_z = -t F_y).
    pub trail: f64,
    /// Friction coefficient reported as `mu_peak` (utilisation only; the law never saturates).
    pub mu: f64,
}

impl Default for Linear {
    fn default() -> Self {
        Self { cornering_stiffness: 60_000.0, slip_stiffness: 80_000.0, fz_nominal: 4000.0, trail: 0.025, mu: 1.0 }
    }
}

impl ForceLaw for Linear {
    fn forces(&self, i: &TyreInput) -> TyreForces {
        let load = i.fz.max(0.0) / self.fz_nominal;
        let fy = self.cornering_stiffness * load * i.alpha;
        TyreForces {
            fx: self.slip_stiffness * load * i.kappa,
            fy,
            mz: -self.trail * fy,
            mu_peak: self.mu * i.mu_scale,
        }
    }
}

/// First-order transient slip (relaxation lengths), after Pacejka (2012) sec 7.2:
/// `sigma_k dk/dt + |v_x| k = omega R_e - v_x` and `sigma_a da/dt + |v_x| a = -v_y`,
/// where `k`, `a` are the lagged slip ratio and (tangent of the) slip angle. The rates never
/// divide by a speed, so they are defined at standstill.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Relaxation {
    /// Longitudinal relaxation length, m.
    pub sigma_kappa: f64,
    /// Lateral relaxation length, m.
    pub sigma_alpha: f64,
}

impl Default for Relaxation {
    fn default() -> Self {
        Self { sigma_kappa: 0.1, sigma_alpha: 0.3 }
    }
}

impl Relaxation {
    /// Rates `(dk/dt, da/dt)` of the lagged slips from the wheel-centre velocities in wheel
    /// axes (`vx`, `vy`, m/s) and the wheel's circumferential speed `omega_re` (m/s).
    pub fn rates(&self, kappa: f64, alpha: f64, vx: f64, vy: f64, omega_re: f64) -> (f64, f64) {
        let dk = (omega_re - vx - vx.abs() * kappa) / self.sigma_kappa;
        let da = (-vy - vx.abs() * alpha) / self.sigma_alpha;
        (dk, da)
    }
}

/// Which force law an axle uses (FMI Enumeration `tyre.<axle>.law`, 1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum LawKind {
    #[default]
    MagicFormula = 1,
    Burckhardt = 2,
    Linear = 3,
}

/// Vertical tyre: radial spring and damper, `F_z = max(0, k d + c dd/dt)` (Hassan eq 7),
/// never pulling the wheel to the road (no suction from damping).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerticalTyre {
    /// Radial stiffness, N/m.
    pub stiffness: f64,
    /// Radial damping, N s/m.
    pub damping: f64,
}

impl Default for VerticalTyre {
    fn default() -> Self {
        Self { stiffness: 250_000.0, damping: 300.0 }
    }
}

impl VerticalTyre {
    /// Load from the tyre compression `deflection` (m, positive compressed) and its rate
    /// (m/s). Returns `(F_z, contact_gap)`, the gap (m) being positive when lifted.
    pub fn load(&self, deflection: f64, deflection_rate: f64) -> (f64, f64) {
        if deflection <= 0.0 {
            return (0.0, -deflection);
        }
        ((self.stiffness * deflection + self.damping * deflection_rate).max(0.0), 0.0)
    }
}

/// Everything an axle's tyres need: the selected law, every law's coefficients (all of
/// them are FMI parameters, the law selects which is used), transient slip, vertical tyre.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct TyreParams {
    pub law: LawKind,
    pub linear: Linear,
    pub relaxation: Relaxation,
    pub vertical: VerticalTyre,
}

impl ForceLaw for TyreParams {
    fn forces(&self, input: &TyreInput) -> TyreForces {
        match self.law {
            LawKind::Linear => self.linear.forces(input),
            // Filled in by the Magic Formula and Burckhardt laws.
            LawKind::MagicFormula | LawKind::Burckhardt => self.linear.forces(input),
        }
    }
}
