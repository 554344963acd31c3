//! Monitor outputs (value references 23000-23999): peaks, event times and states, the
//! mechanism and the FMVSS 126 criteria, updated on every internal step (crate `manoeuvre`).

use super::*;
use manoeuvre::Mechanism;

/// A calculated parameter: the time of FMVSS 126 criterion `k` (`SwdTiming::criteria_times`).
fn swd_time(vr: u32, name: &'static str, description: &'static str, k: usize) -> Variable<M> {
    let get: GetR = match k {
        0 => |m| swd_times(m)[0],
        1 => |m| swd_times(m)[1],
        _ => |m| swd_times(m)[2],
    };
    real(
        vr,
        name,
        Causality::CalculatedParameter,
        Variability::Fixed,
        Some(Initial::Calculated),
        "s",
        (None, None),
        description,
        get,
        None,
    )
}

fn swd_times(m: &M) -> [f64; 3] {
    manoeuvre::SwdTiming::of(&m.sim.program_params.steering)
        .map_or([-1.0; 3], |w| w.criteria_times())
}

/// The seven rows of a set of monitor peaks `m.sim.program.monitors.<field>: Peaks`.
macro_rules! peak_rows {
    ([$l0:expr, $l1:expr, $e:expr, $r:expr, $a:expr, $b:expr, $y:expr], $pre:literal, $max:literal, $when:literal, $f:ident) => {
        [
            mon!(
                $l0,
                concat!($pre, "front.maxAbsLTR"),
                "",
                concat!($max, " of |LTR|, front axle", $when),
                $f.abs_ltr[0]
            ),
            mon!(
                $l1,
                concat!($pre, "rear.maxAbsLTR"),
                "",
                concat!($max, " of |LTR|, rear axle", $when),
                $f.abs_ltr[1]
            ),
            mon!(
                $e,
                concat!($pre, "maxEta"),
                "",
                concat!($max, " of the friction utilisation eta_max", $when),
                $f.eta
            ),
            mon!(
                $r,
                concat!($pre, "maxAbsRoll"),
                "rad",
                concat!($max, " of |roll|", $when),
                $f.abs_roll
            ),
            mon!(
                $a,
                concat!($pre, "maxAbsAy"),
                "m/s2",
                concat!($max, " of |a_y|", $when),
                $f.abs_ay
            ),
            mon!(
                $b,
                concat!($pre, "maxAbsSideslip"),
                "rad",
                concat!($max, " of |body slip angle|", $when),
                $f.abs_sideslip
            ),
            mon!(
                $y,
                concat!($pre, "maxAbsYawRate"),
                "rad/s",
                concat!($max, " of |yaw rate|", $when),
                $f.abs_yaw_rate
            ),
        ]
    };
}

/// The four rows of the vehicle's state at a monitor event (0 until the event; its time is
/// `monitor.timeLTRLiftOff`, `monitor.timeTwoWheelLiftOff`, `monitor.timeSpinOut`),
/// `m.sim.program.monitors.<field>: Option<EventState>`.
macro_rules! event {
    ($vr:expr, $ev:literal, $what:literal, $f:ident) => {
        [
            event!(@row $vr, $ev, "ay", "m/s2", "Lateral acceleration", $what, $f, ay),
            event!(@row $vr + 1, $ev, "steeringWheelAngle", "rad", "Steering-wheel angle", $what, $f, steering_wheel_angle),
            event!(@row $vr + 2, $ev, "speed", "m/s", "Horizontal speed", $what, $f, speed),
            event!(@row $vr + 3, $ev, "roll", "rad", "Roll angle", $what, $f, roll),
        ]
    };
    (@row $vr:expr, $ev:literal, $q:literal, $unit:literal, $quantity:literal, $what:literal, $f:ident, $field:ident) => {
        out($vr, concat!("monitor.", $ev, ".", $q), $unit, concat!($quantity, " at ", $what, " (0 until then)"), |m| {
            m.sim.program.monitors.$f.map_or(0.0, |e| e.$field)
        })
    };
}

/// The monitor event times, mechanism and FMVSS 126 criteria.
#[rustfmt::skip]
pub(super) fn rows() -> Vec<Variable<M>> {
    vec![
        // Monitors, updated on every internal step (exact whatever the communication step).
        mon!(23013, "monitor.timeSpinOut", "s", "First time |body slip angle| reaches 20 deg (-1: never)", t_spin_out),
        mon!(23006, "monitor.timeLTRWarning", "s", "First time max |LTR| exceeds 0.8 (-1: never)", t_ltr_warning),
        mon!(23007, "monitor.timeLTRLiftOff", "s", "First time max |LTR| reaches 1 (-1: never)", t_ltr_lift),
        mon!(23008, "monitor.timeEtaSaturation", "s", "First time eta_max reaches 1 (-1: never)", t_eta_saturation),
        Variable {
            vr: 23009,
            name: "monitor.twoWheelLiftOff",
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Both wheels of one side 5 cm (2 in, NHTSA) off the road at once, so far",
            accessor: Accessor::Boolean { get: |m| m.sim.program.monitors.two_wheel_lift_off, set: None },
        },
        mon!(23010, "monitor.timeTwoWheelLiftOff", "s", "First time of two-wheel lift-off (-1: never)", t_two_wheel_lift_off),
        Variable {
            vr: 23011,
            name: "monitor.mechanism",
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Dominant instability mechanism so far: whichever threshold was crossed first",
            accessor: Accessor::Enumeration { ty: Mechanism::enum_type(), get: |m| code(m.sim.program.monitors.mechanism()), set: None },
        },
        swd_time(23024, "monitor.swd.time1000", "Sine with dwell: time of the 1.0 s yaw-rate criterion, 1.0 s after completion of steer (-1: another program)", 0),
        swd_time(23025, "monitor.swd.time1750", "Sine with dwell: time of the 1.75 s yaw-rate criterion, 1.75 s after completion of steer (-1: another program)", 1),
        swd_time(23026, "monitor.swd.timeLateralDisplacement", "Sine with dwell: time of the lateral displacement criterion, 1.07 s after start of steer (-1: another program)", 2),
        out(23020, "monitor.swd.peakYawRate", "rad/s", "Sine with dwell: peak yaw rate of the steering reversal", |m| m.sim.program.monitors.swd.peak_yaw_rate),
        out(23021, "monitor.swd.yawRateRatio1000", "", "Sine with dwell: yaw rate 1.0 s after completion of steer / peak (FMVSS 126: <= 0.35; -1 until known)", |m| m.sim.program.monitors.swd.ratio_1000()),
        out(23022, "monitor.swd.yawRateRatio1750", "", "Sine with dwell: yaw rate 1.75 s after completion of steer / peak (FMVSS 126: <= 0.20; -1 until known)", |m| m.sim.program.monitors.swd.ratio_1750()),
        out(23023, "monitor.swd.lateralDisplacement", "m", "Sine with dwell: lateral displacement 1.07 s after start of steer, towards the first steer (-1e9 until known)", |m| m.sim.program.monitors.swd.lateral_displacement.unwrap_or(-1e9)),
    ]
}

/// The two rows (peak |x| and RMS from `manoeuvre.startTime` on) of signal `$k` of
/// `m.sim.program.monitors.after_start` (`manoeuvre::monitor::AfterStart`).
macro_rules! after_start {
    ($vr:expr, $k:expr, $q:literal, $unit:literal, $what:literal) => {
        [
            mon!($vr, concat!("monitor.afterStart.maxAbs", $q), $unit,
                 concat!("Maximum of |", $what, "| from manoeuvre.startTime on (0 before)"), after_start.peak[$k]),
            out($vr + 1, concat!("monitor.afterStart.rms", $q), $unit,
                concat!("RMS of ", $what, " from manoeuvre.startTime on, time-weighted over the internal steps (0 before)"),
                |m| m.sim.program.monitors.after_start.rms($k)),
        ]
    };
}

/// The monitor peaks and the states at the events.
#[rustfmt::skip]
pub(super) fn peak_and_event_rows() -> Vec<Variable<M>> {
    let mut t = Vec::new();
    t.extend(peak_rows!([23000, 23001, 23002, 23003, 23004, 23005, 23012], "monitor.", "Running maximum", "", peaks));
    // The same peaks up to the first two-wheel lift-off, then held.
    t.extend(peak_rows!(
        [23030, 23031, 23032, 23033, 23034, 23035, 23036],
        "monitor.beforeLiftOff.",
        "Maximum",
        " up to the first two-wheel lift-off (held after)",
        before_lift_off
    ));
    t.extend(event!(23040, "ltrLiftOff", "the first |LTR| = 1", at_ltr_lift));
    t.extend(event!(23050, "twoWheelLiftOff", "the first two-wheel lift-off", at_two_wheel_lift_off));
    t.extend(event!(23060, "spinOut", "spin-out (|body slip angle| = 20 deg)", at_spin_out));
    t.extend(after_start!(23070, 0, "Ay", "m/s2", "lateral acceleration"));
    t.extend(after_start!(23072, 1, "Roll", "rad", "roll angle"));
    t.extend(after_start!(23074, 2, "YawRate", "rad/s", "yaw rate"));
    t.extend(after_start!(23076, 3, "FrontSlipAngle", "rad", "front axle slip angle"));
    t.extend(after_start!(23078, 4, "RearSlipAngle", "rad", "rear axle slip angle"));
    t
}
