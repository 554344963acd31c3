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

mod burckhardt;
mod linear;
mod magic_formula;
mod trail;
mod transient;
mod vertical;

pub use burckhardt::{paper_slips, Burckhardt, BurckhardtCoeffs};
pub use linear::Linear;
pub use magic_formula::{MagicFormula, MfCurve};
pub use trail::brush_trail_fraction;
pub use transient::{LowSpeed, Relaxation};
pub use vertical::{RollingResistance, VerticalTyre};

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

/// Which force law an axle uses (FMI Enumeration `tyre.<axle>.law`, 1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum LawKind {
    #[default]
    MagicFormula = 1,
    Burckhardt = 2,
    Linear = 3,
}

/// Everything an axle's tyres need: the selected law, every law's coefficients (all of
/// them are FMI parameters, the law selects which is used), transient slip, low-speed
/// damping, vertical tyre and rolling resistance.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct TyreParams {
    /// Force law of this axle (default Magic Formula).
    pub law: LawKind,
    /// Linear law coefficients.
    pub linear: Linear,
    /// Relaxation lengths of the transient slip states.
    pub relaxation: Relaxation,
    /// Vertical spring and damper.
    pub vertical: VerticalTyre,
    /// Magic Formula coefficients (`tyre.<axle>.mf.<KEYWORD>`).
    pub mf: MagicFormula,
    /// Burckhardt coefficients per surface.
    pub burckhardt: Burckhardt,
    /// Low-speed damping of the transient slips.
    pub low_speed: LowSpeed,
    /// Rolling resistance.
    pub rolling: RollingResistance,
}

impl ForceLaw for TyreParams {
    fn forces(&self, input: &TyreInput) -> TyreForces {
        match self.law {
            LawKind::MagicFormula => self.mf.forces(input),
            LawKind::Burckhardt => self.burckhardt.forces(input),
            LawKind::Linear => self.linear.forces(input),
        }
    }
}

impl TyreParams {
    /// Slips to pass to [`ForceLaw::forces`] from the transient states `k` (lagged slip ratio)
    /// and `a` (lagged tangent of the slip angle), with the low-speed damping added
    /// ([`LowSpeed::slips`]). Returns `(kappa, alpha)`, alpha in rad.
    pub fn slips(&self, k: f64, a: f64, vx: f64, vy: f64, omega_re: f64) -> (f64, f64) {
        self.low_speed.slips(k, a, vx, vy, omega_re)
    }

    /// Rates `(dk/dt, da/dt)` of the transient states ([`Relaxation::rates`]).
    pub fn slip_rates(&self, k: f64, a: f64, vx: f64, vy: f64, omega_re: f64) -> (f64, f64) {
        self.relaxation.rates(k, a, vx, vy, omega_re)
    }
}
