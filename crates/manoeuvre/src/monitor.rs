//! Stability monitors updated on every internal step, so their values do not depend on
//! the communication step: running maxima, first threshold-crossing times (interpolated
//! inside the step), two-wheel lift-off, spin-out, the vehicle's state at each of these
//! events, the peaks up to the first two-wheel lift-off, the instability mechanism (truck
//! sec 3.1-3.3) and the FMVSS 126 sine-with-dwell criteria.

use crate::steering::{SteeringKind, SteeringParams};
use serde::{Deserialize, Serialize};

/// Rollover warning threshold on |LTR| (truck sec 2.3).
pub const LTR_WARNING: f64 = 0.8;
/// Wheel lift-off on |LTR| (truck sec 2.3).
pub const LTR_LIFT: f64 = 1.0;
/// Friction saturation on eta_max (truck eq 2.17). A tyre at its peak gives eta = 1 to
/// rounding, so the test allows 1e-6.
pub const ETA_SATURATION: f64 = 1.0 - 1e-6;
/// Two-wheel lift-off: both wheels of one side 5 cm (2 in, NHTSA) off the road.
pub const LIFT_GAP: f64 = 0.05;
/// Spin-out on |body slip angle|, rad (20 deg). No seed gives a number: at the limit of
/// adhesion a car keeps |beta| under about 10 deg and the kinematic slip of its tightest
/// turn stays under 20 deg, so past it the vehicle is sliding sideways, not turning.
pub const SPIN_OUT_SIDESLIP: f64 = 20.0 * std::f64::consts::PI / 180.0;

/// Dominant instability mechanism (FMI Enumeration `monitor.mechanism`, 1-based).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Serialize,
    Deserialize,
    Default,
    strum::EnumIter,
    strum::IntoStaticStr,
    strum::EnumMessage,
)]
#[strum(serialize_all = "camelCase")]
pub enum Mechanism {
    #[default]
    #[strum(message = "no threshold crossed")]
    Stable = 1,
    /// |LTR| passed 0.8 first and never reached 1.
    #[strum(message = "|LTR| passed 0.8 first, no lift-off")]
    RolloverWarning = 2,
    /// |LTR| passed 0.8 first and reached 1.
    #[strum(message = "|LTR| passed 0.8 first and reached 1")]
    WheelLiftOff = 3,
    /// eta_max reached 1 first (or without LTR passing 0.8).
    #[strum(message = "friction utilisation reached 1 first")]
    SideSlip = 4,
    /// Both wheel lift-off and friction saturation happened.
    #[strum(message = "wheel lift-off and friction saturation both")]
    Combined = 5,
    /// |body slip angle| passed [`SPIN_OUT_SIDESLIP`] before any wheel lift-off.
    #[strum(message = "|body slip angle| passed 20 deg before any wheel lift-off")]
    SpinOut = 6,
}

/// What the monitors read from the vehicle after each internal step.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sample {
    pub t: f64,
    /// Signed LTR per axle.
    pub ltr: [f64; 2],
    pub eta_max: f64,
    /// Roll angle, rad.
    pub roll: f64,
    /// Lateral acceleration, m/s^2.
    pub ay: f64,
    /// Body slip angle, rad.
    pub sideslip: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Steering-wheel angle the vehicle sees, rad, positive left.
    pub steering_wheel_angle: f64,
    /// Horizontal speed of the CG, m/s.
    pub speed: f64,
    /// Contact gaps `[fl, fr, rl, rr]`, m.
    pub gap: [f64; 4],
    /// Global position and heading of the CG.
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    /// Axle slip angles (mean of each axle's two wheels), front and rear, rad.
    pub axle_slip_angle: [f64; 2],
}

/// The vehicle's state at an event, interpolated to the event time inside the step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EventState {
    /// Time, s.
    pub t: f64,
    /// Lateral acceleration, m/s^2.
    pub ay: f64,
    /// Steering-wheel angle, rad.
    pub steering_wheel_angle: f64,
    /// Horizontal speed, m/s.
    pub speed: f64,
    /// Roll angle, rad.
    pub roll: f64,
}

impl EventState {
    fn of(s: &Sample) -> Self {
        Self {
            t: s.t,
            ay: s.ay,
            steering_wheel_angle: s.steering_wheel_angle,
            speed: s.speed,
            roll: s.roll,
        }
    }

    /// The state at time `t` on the straight line from `self` to `next`.
    fn towards(&self, next: &Self, t: f64) -> Self {
        let f = if next.t > self.t {
            (t - self.t) / (next.t - self.t)
        } else {
            1.0
        };
        let at = |a: f64, b: f64| a + f * (b - a);
        Self {
            t,
            ay: at(self.ay, next.ay),
            steering_wheel_angle: at(self.steering_wheel_angle, next.steering_wheel_angle),
            speed: at(self.speed, next.speed),
            roll: at(self.roll, next.roll),
        }
    }
}

/// Running maxima of magnitudes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Peaks {
    pub abs_ltr: [f64; 2],
    pub eta: f64,
    pub abs_roll: f64,
    pub abs_ay: f64,
    pub abs_sideslip: f64,
    pub abs_yaw_rate: f64,
}

impl Peaks {
    fn update(&mut self, s: &Sample) {
        for k in 0..2 {
            self.abs_ltr[k] = self.abs_ltr[k].max(s.ltr[k].abs());
        }
        self.eta = self.eta.max(s.eta_max);
        self.abs_roll = self.abs_roll.max(s.roll.abs());
        self.abs_ay = self.abs_ay.max(s.ay.abs());
        self.abs_sideslip = self.abs_sideslip.max(s.sideslip.abs());
        self.abs_yaw_rate = self.abs_yaw_rate.max(s.yaw_rate.abs());
    }
}

/// Sine-with-dwell timing the monitors need (from the steering program).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwdTiming {
    /// Start of steer, s.
    pub start: f64,
    /// Completion of steer, s.
    pub completion: f64,
    /// Time the steering crosses zero into the second lobe, s.
    pub reversal: f64,
    /// Sign of the first steer (+1 left).
    pub sign: f64,
}

/// FMVSS 126 S5.2: the yaw rate is judged 1.0 s and 1.75 s after completion of steer, the
/// lateral displacement 1.07 s after the beginning of steer.
pub const SWD_AFTER_COMPLETION: [f64; 2] = [1.0, 1.75];
pub const SWD_DISPLACEMENT_AFTER_START: f64 = 1.07;

impl SwdTiming {
    /// The timing of a sine-with-dwell program, `None` for any other program.
    pub fn of(s: &SteeringParams) -> Option<Self> {
        (s.kind == SteeringKind::SineWithDwell).then(|| Self {
            start: s.start_time,
            completion: s.start_time + 1.0 / s.frequency + s.dwell_time,
            reversal: s.start_time + 0.5 / s.frequency,
            sign: if s.amplitude >= 0.0 { 1.0 } else { -1.0 },
        })
    }

    /// Times of the three criteria: yaw rate at 1.0 s and 1.75 s after completion of steer,
    /// lateral displacement 1.07 s after the start, s.
    pub fn criteria_times(&self) -> [f64; 3] {
        [
            self.completion + SWD_AFTER_COMPLETION[0],
            self.completion + SWD_AFTER_COMPLETION[1],
            self.start + SWD_DISPLACEMENT_AFTER_START,
        ]
    }
}

/// FMVSS 126 sine-with-dwell results.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Swd {
    /// Peak yaw rate of the reversal lobe (magnitude), rad/s.
    pub peak_yaw_rate: f64,
    /// Yaw rate 1.0 s and 1.75 s after completion of steer, rad/s (signed like the peak).
    pub yaw_rate_1000: Option<f64>,
    pub yaw_rate_1750: Option<f64>,
    /// Lateral displacement of the CG 1.07 s after the start of steer, relative to the
    /// initial position and heading, m, positive towards the first steer.
    pub lateral_displacement: Option<f64>,
    /// Position and heading at the start of steer.
    pub origin: Option<(f64, f64, f64)>,
}

impl Swd {
    /// Yaw-rate ratio at 1.0 s (FMVSS 126 requires <= 0.35); -1 when not available.
    pub fn ratio_1000(&self) -> f64 {
        ratio(self.yaw_rate_1000, self.peak_yaw_rate)
    }
    /// Yaw-rate ratio at 1.75 s (FMVSS 126 requires <= 0.20); -1 when not available.
    pub fn ratio_1750(&self) -> f64 {
        ratio(self.yaw_rate_1750, self.peak_yaw_rate)
    }
}

fn ratio(r: Option<f64>, peak: f64) -> f64 {
    match r {
        Some(r) if peak > 0.0 => r / peak,
        _ => -1.0,
    }
}

/// Signals of [`AfterStart`]: lateral acceleration, roll angle, yaw rate, front and rear
/// axle slip angle.
pub const AFTER_START_SIGNALS: usize = 5;

/// Peak magnitude and RMS of five responses from a start time on (the manoeuvre's start:
/// the responses to the steer, as Hassan's Monte Carlo reads them), taken at every
/// internal step. The RMS is the trapezoidal time average of the square from the start
/// (the sample at the start interpolated inside its step) to the last sample; both are 0
/// until the start.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AfterStart {
    /// Start time, s.
    pub start: f64,
    /// Largest |x| of each signal since the start.
    pub peak: [f64; AFTER_START_SIGNALS],
    /// Integral of x^2 dt since the start.
    pub integral_sq: [f64; AFTER_START_SIGNALS],
    /// Time since the start covered by `integral_sq`, s.
    pub duration: f64,
    last: Option<(f64, [f64; AFTER_START_SIGNALS])>,
}

impl AfterStart {
    /// Starting at `start` (s).
    pub fn from(start: f64) -> Self {
        Self {
            start,
            ..Default::default()
        }
    }

    fn signals(s: &Sample) -> [f64; AFTER_START_SIGNALS] {
        [
            s.ay,
            s.roll,
            s.yaw_rate,
            s.axle_slip_angle[0],
            s.axle_slip_angle[1],
        ]
    }

    fn update(&mut self, s: &Sample) {
        let x = Self::signals(s);
        let last = self.last.replace((s.t, x));
        if s.t < self.start {
            return;
        }
        // The interval integrated and the value at its beginning: from the previous sample,
        // or from the start interpolated between the previous sample and this one.
        let from = match last {
            Some((t0, x0)) if t0 >= self.start => Some((t0, x0)),
            Some((t0, x0)) if s.t > t0 => {
                let f = (self.start - t0) / (s.t - t0);
                Some((
                    self.start,
                    std::array::from_fn(|k| x0[k] + f * (x[k] - x0[k])),
                ))
            }
            _ => None,
        };
        if let Some((t0, x0)) = from {
            let dt = s.t - t0;
            for k in 0..AFTER_START_SIGNALS {
                self.integral_sq[k] += 0.5 * dt * (x0[k] * x0[k] + x[k] * x[k]);
                self.peak[k] = self.peak[k].max(x0[k].abs());
            }
            self.duration += dt;
        }
        for (peak, xk) in self.peak.iter_mut().zip(x.iter()) {
            *peak = peak.max(xk.abs());
        }
    }

    /// RMS of signal `k` since the start (0 before any time has passed).
    pub fn rms(&self, k: usize) -> f64 {
        if self.duration > 0.0 {
            (self.integral_sq[k] / self.duration).sqrt()
        } else {
            0.0
        }
    }
}

/// The monitors. Times are -1 until the event happens.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Monitors {
    /// Peaks of the whole run.
    pub peaks: Peaks,
    /// First time max |LTR| of the axles exceeds 0.8, s.
    pub t_ltr_warning: f64,
    /// First time it reaches 1, s.
    pub t_ltr_lift: f64,
    /// First time eta_max reaches 1, s.
    pub t_eta_saturation: f64,
    pub two_wheel_lift_off: bool,
    /// First time of two-wheel lift-off, s.
    pub t_two_wheel_lift_off: f64,
    /// First time |body slip angle| reaches [`SPIN_OUT_SIDESLIP`], s.
    pub t_spin_out: f64,
    /// Peaks up to and including the first two-wheel lift-off, then held: the figures of
    /// the manoeuvre before the vehicle tips, not of the tip-over.
    pub before_lift_off: Peaks,
    /// State at the first |LTR| = 1, at the first two-wheel lift-off and at spin-out.
    pub at_ltr_lift: Option<EventState>,
    pub at_two_wheel_lift_off: Option<EventState>,
    pub at_spin_out: Option<EventState>,
    pub swd: Swd,
    /// Peaks and RMS from the manoeuvre's start on ([`AfterStart`]).
    pub after_start: AfterStart,
    /// The previous sample's values, for interpolating crossing times inside a step.
    last_t: Option<f64>,
    last_abs_ltr: f64,
    last_eta: f64,
    last_yaw: f64,
    last_lat: f64,
    last_abs_sideslip: f64,
    last_state: EventState,
}

impl Default for Monitors {
    fn default() -> Self {
        Self {
            peaks: Peaks::default(),
            t_ltr_warning: -1.0,
            t_ltr_lift: -1.0,
            t_eta_saturation: -1.0,
            two_wheel_lift_off: false,
            t_two_wheel_lift_off: -1.0,
            t_spin_out: -1.0,
            before_lift_off: Peaks::default(),
            at_ltr_lift: None,
            at_two_wheel_lift_off: None,
            at_spin_out: None,
            swd: Swd::default(),
            after_start: AfterStart::default(),
            last_t: None,
            last_abs_ltr: 0.0,
            last_eta: 0.0,
            last_yaw: 0.0,
            last_lat: 0.0,
            last_abs_sideslip: 0.0,
            last_state: EventState::default(),
        }
    }
}

/// Time at which a signal going from `a` (at `t0`) to `b` (at `t1`) crosses `level`.
fn crossing(t0: f64, a: f64, t1: f64, b: f64, level: f64) -> f64 {
    if b == a {
        return t1;
    }
    (t0 + (t1 - t0) * (level - a) / (b - a)).clamp(t0, t1)
}

fn lateral(origin: (f64, f64, f64), x: f64, y: f64, sign: f64) -> f64 {
    let (x0, y0, psi0) = origin;
    sign * (-(x - x0) * psi0.sin() + (y - y0) * psi0.cos())
}

impl Monitors {
    /// Take one internal-step sample. `swd` gives the sine-with-dwell timing when that program runs.
    pub fn update(&mut self, s: &Sample, swd: Option<&SwdTiming>) {
        let abs_ltr = s.ltr[0].abs().max(s.ltr[1].abs());
        self.peaks.update(s);
        self.after_start.update(s);
        if !self.two_wheel_lift_off {
            self.before_lift_off.update(s);
        }
        let now = EventState::of(s);
        let abs_sideslip = s.sideslip.abs();
        let (t0, ltr0, eta0, slip0, state0) = match self.last_t {
            Some(t) => (
                t,
                self.last_abs_ltr,
                self.last_eta,
                self.last_abs_sideslip,
                self.last_state,
            ),
            None => (s.t, abs_ltr, s.eta_max, abs_sideslip, now),
        };
        if self.t_ltr_warning < 0.0 && abs_ltr > LTR_WARNING {
            self.t_ltr_warning = crossing(t0, ltr0, s.t, abs_ltr, LTR_WARNING);
        }
        if self.t_ltr_lift < 0.0 && abs_ltr >= LTR_LIFT {
            self.t_ltr_lift = crossing(t0, ltr0, s.t, abs_ltr, LTR_LIFT);
            self.at_ltr_lift = Some(state0.towards(&now, self.t_ltr_lift));
        }
        if self.t_spin_out < 0.0 && abs_sideslip >= SPIN_OUT_SIDESLIP {
            self.t_spin_out = crossing(t0, slip0, s.t, abs_sideslip, SPIN_OUT_SIDESLIP);
            self.at_spin_out = Some(state0.towards(&now, self.t_spin_out));
        }
        if self.t_eta_saturation < 0.0 && s.eta_max >= ETA_SATURATION {
            self.t_eta_saturation = crossing(t0, eta0, s.t, s.eta_max, ETA_SATURATION);
        }
        let left = s.gap[0] >= LIFT_GAP && s.gap[2] >= LIFT_GAP;
        let right = s.gap[1] >= LIFT_GAP && s.gap[3] >= LIFT_GAP;
        if (left || right) && !self.two_wheel_lift_off {
            self.two_wheel_lift_off = true;
            self.t_two_wheel_lift_off = s.t;
            self.at_two_wheel_lift_off = Some(now);
        }
        if let Some(w) = swd {
            self.update_swd(s, t0, w);
        }
        self.last_t = Some(s.t);
        self.last_abs_ltr = abs_ltr;
        self.last_eta = s.eta_max;
        self.last_yaw = s.yaw_rate;
        self.last_abs_sideslip = abs_sideslip;
        self.last_state = now;
    }

    fn update_swd(&mut self, s: &Sample, t0: f64, w: &SwdTiming) {
        let sw = &mut self.swd;
        if sw.origin.is_none() && s.t >= w.start {
            sw.origin = Some((s.x, s.y, s.heading));
        }
        let Some(origin) = sw.origin else { return };
        let lat = lateral(origin, s.x, s.y, w.sign);
        // Peak yaw rate of the reversal lobe: yaw rate against the first steer.
        let [t_1000, t_1750, t_lateral] = w.criteria_times();
        if s.t >= w.reversal && s.t <= t_1750 {
            sw.peak_yaw_rate = sw.peak_yaw_rate.max(-w.sign * s.yaw_rate);
        }
        let interp = |target: f64, a: f64, b: f64| -> Option<f64> {
            if t0 < target && s.t >= target {
                let f = if s.t > t0 {
                    (target - t0) / (s.t - t0)
                } else {
                    1.0
                };
                Some(a + f * (b - a))
            } else {
                None
            }
        };
        if sw.yaw_rate_1000.is_none() {
            sw.yaw_rate_1000 = interp(t_1000, -w.sign * self.last_yaw, -w.sign * s.yaw_rate);
        }
        if sw.yaw_rate_1750.is_none() {
            sw.yaw_rate_1750 = interp(t_1750, -w.sign * self.last_yaw, -w.sign * s.yaw_rate);
        }
        if sw.lateral_displacement.is_none() {
            sw.lateral_displacement = interp(t_lateral, self.last_lat, lat);
        }
        self.last_lat = lat;
    }

    /// The instability mechanism: whichever threshold was crossed first (truck sec 3), and
    /// spin-out when the body slip passed its threshold before any wheel lifted.
    pub fn mechanism(&self) -> Mechanism {
        let lift = self.t_ltr_lift >= 0.0;
        if self.t_spin_out >= 0.0 && (!lift || self.t_spin_out < self.t_ltr_lift) {
            return Mechanism::SpinOut;
        }
        let saturated = self.t_eta_saturation >= 0.0;
        let warned = self.t_ltr_warning >= 0.0;
        if lift && saturated {
            Mechanism::Combined
        } else if saturated && (!warned || self.t_eta_saturation < self.t_ltr_warning) {
            Mechanism::SideSlip
        } else if lift {
            Mechanism::WheelLiftOff
        } else if warned {
            Mechanism::RolloverWarning
        } else {
            Mechanism::Stable
        }
    }
}
