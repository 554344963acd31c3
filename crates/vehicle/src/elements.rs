//! Suspension force elements: spring characteristics with bump/rebound stops, dampers.
//!
//! Deflection `x` is compression (m, positive when the wheel or spring seat moves towards
//! the body) from the design position; forces are compression-positive (pushing body up).

use crate::params::{DamperParams, SpringKind, SpringParams};

/// The used table points and the index of the segment that `value` falls in along
/// `keys` (the first or last segment beyond the ends, for linear extrapolation).
fn table_segment(s: &SpringParams, value: f64, by_force: bool) -> (&[f64], &[f64], usize) {
    let n = s.table_points.clamp(2, crate::params::TABLE_POINTS);
    let d = &s.table_deflection[..n];
    let f = &s.table_force[..n];
    let keys = if by_force { f } else { d };
    let mut i = 0;
    while i + 2 < n && value > keys[i + 1] {
        i += 1;
    }
    (d, f, i)
}

/// Piecewise-linear interpolation of the spring table with linear extrapolation beyond
/// both ends (validated: at least two points, strictly increasing deflections).
pub(crate) fn table_force(s: &SpringParams, x: f64) -> f64 {
    let (d, f, i) = table_segment(s, x, false);
    f[i] + (f[i + 1] - f[i]) / (d[i + 1] - d[i]) * (x - d[i])
}

/// Deflection at which the (rising) table gives `force`, by inverting the same
/// interpolation; `None` if the table is not rising where it must be.
pub(crate) fn table_deflection_for(s: &SpringParams, force: f64) -> Option<f64> {
    let (d, f, i) = table_segment(s, force, true);
    let slope = (f[i + 1] - f[i]) / (d[i + 1] - d[i]);
    if !(slope > 0.0) {
        return None;
    }
    Some(d[i] + (force - f[i]) / slope)
}

/// Bump and rebound stops beyond the free travel (truck eq 2.4): stiff linear springs.
pub(crate) fn stop_force(s: &SpringParams, x: f64) -> f64 {
    if x > s.bump_travel {
        s.stop_rate * (x - s.bump_travel)
    } else if x < -s.rebound_travel {
        s.stop_rate * (x + s.rebound_travel)
    } else {
        0.0
    }
}

/// Spring force (without stops). `preload` is the force at `x = 0` solved at
/// initialisation (for the air spring: the levelled `(P - P_a) A_e`); `w_s` is the air
/// spring's pipe air displacement state (truck eq 2.5).
pub(crate) fn spring_force(s: &SpringParams, preload: f64, x: f64, w_s: f64) -> f64 {
    match s.kind {
        SpringKind::Linear => preload + s.rate * x,
        SpringKind::Progressive => {
            let xp = s.progression_length;
            preload + s.rate * xp * (x / xp).clamp(-50.0, 50.0).exp_m1()
        }
        SpringKind::Table => table_force(s, x),
        SpringKind::Air => preload + s.air.elastic_rate * x + s.air.pipe_rate * (x - w_s),
    }
}

/// Damper force from the compression rate `xd` (m/s), positive pushing the body up.
pub(crate) fn damper_force(d: &DamperParams, scale: f64, xd: f64) -> f64 {
    let c = if xd > 0.0 { d.bump } else { d.rebound };
    c * scale.max(0.0) * xd
}

/// Rate of the pipe air (truck eq 2.6 with exponent 2):
/// `M w_s'' = C_v (x - w_s) - K_m |w_s'| w_s'`.
pub(crate) fn air_pipe_accel(s: &SpringParams, x: f64, w_s: f64, w_s_rate: f64) -> f64 {
    let a = &s.air;
    (a.pipe_rate * (x - w_s) - a.pipe_damping * w_s_rate.abs() * w_s_rate) / a.pipe_mass
}
