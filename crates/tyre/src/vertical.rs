//! Vertical tyre (Hassan eq 7) and rolling resistance.

use serde::{Deserialize, Serialize};

/// Vertical tyre: radial spring and damper, `F_z = max(0, k d + c dd/dt)` (Hassan eq 7),
/// never pulling the wheel to the road (no suction from damping).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerticalTyre {
    /// Radial stiffness, N/m (default 250000; overview 150-250 N/mm).
    pub stiffness: f64,
    /// Radial damping, N s/m (default 300).
    pub damping: f64,
}

impl Default for VerticalTyre {
    fn default() -> Self {
        Self {
            stiffness: 250_000.0,
            damping: 300.0,
        }
    }
}

impl VerticalTyre {
    /// Load from the tyre compression `deflection` (m, positive compressed) and its rate
    /// (m/s). Returns `(F_z, contact_gap)`, the gap (m) being positive when lifted and zero in
    /// contact. The damping force is clipped with the spring force, so a wheel leaving the road
    /// faster than the tyre can expand gets `F_z = 0`, never a negative (suction) load.
    pub fn load(&self, deflection: f64, deflection_rate: f64) -> (f64, f64) {
        let contact = deflection > 0.0;
        if !contact {
            let gap = if deflection.is_nan() {
                0.0
            } else {
                -deflection
            };
            return (0.0, gap);
        }
        (
            (self.stiffness * deflection + self.damping * deflection_rate).max(0.0),
            0.0,
        )
    }
}

/// Rolling resistance `F_r = f_r F_z`, applied as a moment `f_r F_z R` opposing wheel spin,
/// the form the wheel-spin equation uses (`J dw/dt = T_drive - T_brake - F_x R_e - M_r`).
/// The sign follows `tanh(omega R / v_smooth)` so the moment goes smoothly through zero at
/// standstill instead of chattering.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RollingResistance {
    /// Rolling resistance coefficient `f_r`, - (default 0.012, passenger car on asphalt).
    pub coefficient: f64,
    /// Circumferential speed over which the moment builds up from zero, m/s (default 0.1).
    pub v_smooth: f64,
}

impl Default for RollingResistance {
    fn default() -> Self {
        Self {
            coefficient: 0.012,
            v_smooth: 0.1,
        }
    }
}

impl RollingResistance {
    /// Resisting moment about the wheel spin axis, N m, with the sign of `omega`: subtract it
    /// in the wheel-spin equation. `fz` in N, `omega` in rad/s, `radius` (loaded or effective
    /// rolling radius) in m.
    pub fn moment(&self, fz: f64, omega: f64, radius: f64) -> f64 {
        self.force(fz, omega * radius) * radius
    }

    /// Resisting force, N, with the sign of the circumferential speed `omega_re` (m/s); for a
    /// model that applies rolling resistance as a force at the contact patch instead.
    pub fn force(&self, fz: f64, omega_re: f64) -> f64 {
        let fz = if fz > 0.0 { fz } else { 0.0 };
        let x = omega_re / self.v_smooth.max(1e-6);
        // tanh rounds to exactly +-1 beyond |x| = 19.1: skip the call (the rolling wheel).
        let sign = if x.abs() > 20.0 { x.signum() } else { x.tanh() };
        self.coefficient * fz * sign
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertical_load_has_no_suction_and_reports_gap() {
        let v = VerticalTyre::default();
        assert_eq!(v.load(-0.05, 1.0), (0.0, 0.05));
        assert_eq!(v.load(0.01, -100.0), (0.0, 0.0));
        let (fz, gap) = v.load(0.016, 0.0);
        assert!((fz - 4000.0).abs() < 1e-9 && gap == 0.0);
        assert_eq!(v.load(f64::NAN, 0.0), (0.0, 0.0));
    }

    #[test]
    fn rolling_resistance_opposes_spin_and_vanishes_at_rest() {
        let r = RollingResistance::default();
        assert_eq!(r.moment(4000.0, 0.0, 0.3), 0.0);
        let m = r.moment(4000.0, 50.0, 0.3);
        assert!((m - 0.012 * 4000.0 * 0.3).abs() < 1e-9);
        assert!((r.moment(4000.0, -50.0, 0.3) + m).abs() < 1e-12);
        assert_eq!(r.moment(0.0, 50.0, 0.3), 0.0);
    }
}
