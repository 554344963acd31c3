//! Pneumatic trail shared by the laws: the aligning moment is `M_z = -t F_y` with a trail
//! that is `t0` at small slip (20-30 mm for a car tyre, overview seed, tyre mechanics) and
//! falls to zero as the contact patch saturates.

/// Trail fraction `t / t0` of the brush model with a parabolic pressure distribution
/// (Pacejka 2012, sec 3.2): with `psi = rho / 3`, `t / t0 = (1 - psi)^3 / (1 - psi + psi^2 / 3)`
/// for `psi < 1`, zero beyond (full sliding).
///
/// `rho` is the normalised slip `K s / (mu F_z)`: slip times slip stiffness over peak force,
/// which is the same for every law, so each law's trail falls where its force saturates.
/// The fraction is 1 at zero slip and goes to zero with zero slope (C2) at `rho = 3`.
pub fn brush_trail_fraction(rho: f64) -> f64 {
    let psi = rho.abs() * (1.0 / 3.0);
    if psi >= 1.0 || psi.is_nan() {
        return 0.0;
    }
    let r = 1.0 - psi;
    r * r * r / (r + psi * psi / 3.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trail_is_full_at_zero_slip_and_zero_at_sliding() {
        assert_eq!(brush_trail_fraction(0.0), 1.0);
        assert_eq!(brush_trail_fraction(3.0), 0.0);
        assert_eq!(brush_trail_fraction(30.0), 0.0);
        assert_eq!(brush_trail_fraction(f64::NAN), 0.0);
        // Monotonic fall between.
        let mut last = 1.0;
        for i in 1..=300 {
            let t = brush_trail_fraction(i as f64 * 0.01);
            assert!(t <= last && t >= 0.0);
            last = t;
        }
        // Just before full sliding the trail is already tiny (continuous at rho = 3).
        assert!(brush_trail_fraction(2.97) < 1e-5);
    }
}
