//! Monitors on synthetic signals with known answers, and the speed controller on a
//! point-mass plant with drag.

use manoeuvre::monitor::{Sample, LTR_WARNING};
use manoeuvre::{
    Mechanism, Monitors, SpeedMode, SpeedParams, SpeedPlant, SpeedState, SteeringKind,
    SteeringParams, SwdTiming,
};

fn run(ltr: impl Fn(f64) -> f64, eta: impl Fn(f64) -> f64, h: f64) -> Monitors {
    let mut m = Monitors::default();
    for k in 0..=((5.0 / h) as usize) {
        let t = k as f64 * h;
        m.update(
            &Sample {
                t,
                ltr: [ltr(t), 0.5 * ltr(t)],
                eta_max: eta(t),
                ..Default::default()
            },
            None,
        );
    }
    m
}

#[test]
fn crossing_times_are_interpolated_inside_the_step() {
    // LTR rises linearly 0.4/s: passes 0.8 at 2.0 s and 1.0 at 2.5 s whatever the step.
    for h in [1e-3, 7e-3, 0.1] {
        let m = run(|t| 0.4 * t, |_| 0.3, h);
        assert!(
            (m.t_ltr_warning - 2.0).abs() < 1e-9,
            "h {h}: {}",
            m.t_ltr_warning
        );
        assert!((m.t_ltr_lift - 2.5).abs() < 1e-9, "h {h}: {}", m.t_ltr_lift);
        assert_eq!(m.t_eta_saturation, -1.0);
        let t_end = (5.0 / h).floor() * h;
        assert!(
            (m.peaks.abs_ltr[0] - 0.4 * t_end).abs() < 1e-12
                && (m.peaks.abs_ltr[1] - 0.2 * t_end).abs() < 1e-12
        );
        assert_eq!(m.mechanism(), Mechanism::WheelLiftOff);
    }
}

#[test]
fn mechanism_follows_the_first_threshold_crossed() {
    let stable = run(|t| 0.1 * t, |t| 0.1 * t, 1e-3);
    assert_eq!(stable.mechanism(), Mechanism::Stable);
    let warning = run(|t| (0.18 * t).min(0.9), |_| 0.5, 1e-3);
    assert_eq!(warning.mechanism(), Mechanism::RolloverWarning);
    let slip = run(|_| 0.3, |t| (0.5 * t).min(1.0), 1e-3);
    assert_eq!(slip.mechanism(), Mechanism::SideSlip);
    // Saturation first, then LTR passes 0.8 without lift-off: still side-slip.
    let slip_first = run(|t| (0.17 * t).min(0.85), |t| (t).min(1.0), 1e-3);
    assert!(slip_first.t_eta_saturation < slip_first.t_ltr_warning);
    assert_eq!(slip_first.mechanism(), Mechanism::SideSlip);
    let combined = run(|t| (0.4 * t).min(1.0), |t| (0.3 * t).min(1.0), 1e-3);
    assert_eq!(combined.mechanism(), Mechanism::Combined);
    const { assert!(LTR_WARNING == 0.8) };
}

#[test]
fn two_wheel_lift_off_needs_both_wheels_of_one_side_at_5_cm() {
    let mut m = Monitors::default();
    m.update(
        &Sample {
            t: 0.0,
            gap: [0.06, 0.0, 0.04, 0.0],
            ..Default::default()
        },
        None,
    );
    assert!(!m.two_wheel_lift_off);
    m.update(
        &Sample {
            t: 0.1,
            gap: [0.06, 0.06, 0.0, 0.0],
            ..Default::default()
        },
        None,
    );
    assert!(
        !m.two_wheel_lift_off,
        "diagonal or one axle is not two-wheel lift-off"
    );
    m.update(
        &Sample {
            t: 0.2,
            gap: [0.0, 0.05, 0.0, 0.07],
            ..Default::default()
        },
        None,
    );
    assert!(m.two_wheel_lift_off);
    assert_eq!(m.t_two_wheel_lift_off, 0.2);
}

#[test]
fn sine_with_dwell_criteria_from_a_known_yaw_rate() {
    // Yaw rate after the reversal: -0.5 rad/s peak, decaying exponentially after completion.
    let w = SwdTiming {
        start: 1.0,
        completion: 1.0 + 1.0 / 0.7 + 0.5,
        reversal: 1.0 + 0.5 / 0.7,
        sign: 1.0,
    };
    let yaw = |t: f64| {
        if t < w.reversal {
            0.2
        } else if t < w.completion {
            -0.5
        } else {
            -0.5 * (-(t - w.completion) / 0.8).exp()
        }
    };
    // Lateral position: y = 0.9 (t - start)^2 along the initial heading 0.
    let mut m = Monitors::default();
    for k in 0..6000 {
        let t = k as f64 * 1e-3;
        let y = if t > 1.0 {
            0.9 * (t - 1.0).powi(2)
        } else {
            0.0
        };
        m.update(
            &Sample {
                t,
                yaw_rate: yaw(t),
                x: 20.0 * t,
                y,
                ..Default::default()
            },
            Some(&w),
        );
    }
    assert!((m.swd.peak_yaw_rate - 0.5).abs() < 1e-12);
    assert!(
        (m.swd.ratio_1000() - (-1.0f64 / 0.8).exp()).abs() < 1e-4,
        "{}",
        m.swd.ratio_1000()
    );
    assert!(
        (m.swd.ratio_1750() - (-1.75f64 / 0.8).exp()).abs() < 1e-4,
        "{}",
        m.swd.ratio_1750()
    );
    let lat = m.swd.lateral_displacement.expect("lateral displacement");
    assert!((lat - 0.9 * 1.07f64.powi(2)).abs() < 2e-3, "{lat}");
}

#[test]
fn speed_controller_holds_speed_against_drag() {
    let p = SpeedParams {
        mode: SpeedMode::Hold,
        ..Default::default()
    };
    let plant = SpeedPlant {
        mass: 1500.0,
        radius: [0.3, 0.3],
        front_load_share: 0.55,
    };
    let steering = SteeringParams::default();
    let mut st = SpeedState::default();
    let (mut u, h, target) = (20.0f64, 1e-3, 22.22);
    for k in 0..20_000 {
        let t = k as f64 * h;
        let (drive, brake) = p.torques(t, u, target, &steering, &plant, &st);
        p.integrate(t, h, u, target, &steering, &mut st);
        let force: f64 = drive.iter().sum::<f64>() / 0.3 - brake.iter().sum::<f64>() / 0.3;
        let drag = 0.5 * 1.2 * 0.3 * 2.2 * u * u + 0.012 * 1500.0 * 9.81;
        u += h * (force - drag) / 1500.0;
    }
    assert!((u - target).abs() < 0.5 / 3.6, "{u}");
    let release = SpeedParams {
        mode: SpeedMode::ReleaseAtStart,
        ..Default::default()
    };
    assert_ne!(
        release
            .torques(0.5, 20.0, 22.0, &steering, &plant, &SpeedState::default())
            .0,
        [0.0; 4]
    );
    assert_eq!(
        release.torques(1.5, 20.0, 22.0, &steering, &plant, &SpeedState::default()),
        ([0.0; 4], [0.0; 4])
    );
}

#[test]
fn spin_out_time_and_state_are_interpolated_and_win_over_a_later_lift_off() {
    // Body slip grows 10 deg/s from 1 s: 20 deg at 3.0 s whatever the step; a_y, steering,
    // speed and roll are linear in t, so the interpolated state is exact.
    for h in [1e-3, 7e-3, 0.1] {
        let mut m = Monitors::default();
        for k in 0..=((5.0 / h) as usize) {
            let t = k as f64 * h;
            m.update(
                &Sample {
                    t,
                    sideslip: -(10.0 * (t - 1.0).max(0.0)).to_radians(),
                    ay: 2.0 * t,
                    steering_wheel_angle: 0.1 * t,
                    speed: 20.0 - t,
                    roll: 0.01 * t,
                    ltr: [if t > 4.0 { 1.0 } else { 0.5 }, 0.0],
                    ..Default::default()
                },
                None,
            );
        }
        assert!(
            (m.t_spin_out - 3.0).abs() < 1e-9,
            "h = {h}: {}",
            m.t_spin_out
        );
        let e = m.at_spin_out.expect("spin-out state");
        assert!((e.t - 3.0).abs() < 1e-9);
        assert!((e.ay - 6.0).abs() < 1e-9 && (e.steering_wheel_angle - 0.3).abs() < 1e-9);
        assert!((e.speed - 17.0).abs() < 1e-9 && (e.roll - 0.03).abs() < 1e-9);
        assert!(m.t_ltr_lift > m.t_spin_out);
        assert_eq!(m.mechanism(), Mechanism::SpinOut);
    }
}

#[test]
fn peaks_before_lift_off_are_held_from_the_first_two_wheel_lift_off() {
    // Roll and a_y keep growing after the left wheels lift at 2.0 s (a tip-over).
    let mut m = Monitors::default();
    for k in 0..=300 {
        let t = k as f64 * 0.01;
        let gap = if t >= 2.0 { 0.1 } else { 0.0 };
        m.update(
            &Sample {
                t,
                roll: 0.1 * t,
                ay: -3.0 * t,
                ltr: [0.4 * t, 0.3 * t],
                gap: [gap, 0.0, gap, 0.0],
                steering_wheel_angle: 1.0,
                speed: 15.0,
                ..Default::default()
            },
            None,
        );
    }
    assert!((m.t_two_wheel_lift_off - 2.0).abs() < 1e-12);
    let b = m.before_lift_off;
    assert!((b.abs_roll - 0.2).abs() < 1e-12 && (b.abs_ay - 6.0).abs() < 1e-12);
    assert!((b.abs_ltr[0] - 0.8).abs() < 1e-12 && (b.abs_ltr[1] - 0.6).abs() < 1e-12);
    assert!((m.peaks.abs_roll - 0.3).abs() < 1e-12 && (m.peaks.abs_ay - 9.0).abs() < 1e-12);
    let e = m.at_two_wheel_lift_off.expect("lift-off state");
    assert!((e.roll - 0.2).abs() < 1e-12 && (e.ay + 6.0).abs() < 1e-12 && e.speed == 15.0);
    // |LTR| = 1 at 2.5 s on the front axle, interpolated: roll 0.25 there.
    let l = m.at_ltr_lift.expect("LTR = 1 state");
    assert!((l.t - 2.5).abs() < 1e-9 && (l.roll - 0.25).abs() < 1e-9);
}

#[test]
fn procedure_mode_coasts_the_fishhook_sine_with_dwell_and_j_turn_and_holds_the_others() {
    let procedure = SpeedParams::default();
    assert_eq!(procedure.mode, SpeedMode::Procedure);
    let plant = SpeedPlant {
        mass: 1500.0,
        radius: [0.3, 0.3],
        front_load_share: 0.55,
    };
    // 2 m/s below the target: the controller drives (about 4 m/s^2, clamped).
    let drives = |kind: SteeringKind, t: f64| {
        let steering = SteeringParams {
            kind,
            start_time: 1.0,
            ..Default::default()
        };
        let (drive, brake) =
            procedure.torques(t, 20.0, 22.0, &steering, &plant, &SpeedState::default());
        assert_eq!(brake, [0.0; 4]);
        drive.iter().sum::<f64>()
    };
    let full = 1500.0 * 4.0 * 0.3;
    for kind in [
        SteeringKind::Fishhook,
        SteeringKind::SineWithDwell,
        SteeringKind::JTurn,
    ] {
        assert_eq!(procedure.effective_mode(kind), SpeedMode::ReleaseAtStart);
        assert!((drives(kind, 0.999) - full).abs() < 1e-9, "{kind:?}");
        assert_eq!(drives(kind, 1.0), 0.0, "{kind:?}");
        assert_eq!(drives(kind, 5.0), 0.0, "{kind:?}");
    }
    for kind in [
        SteeringKind::Step,
        SteeringKind::Ramp,
        SteeringKind::SineSweep,
    ] {
        assert_eq!(procedure.effective_mode(kind), SpeedMode::Hold);
        assert!((drives(kind, 5.0) - full).abs() < 1e-9, "{kind:?}");
    }
    assert_eq!(
        procedure.effective_mode(SteeringKind::External),
        SpeedMode::External
    );
    assert_eq!(drives(SteeringKind::External, 0.5), 0.0);
    // An explicit mode is never overridden by the program.
    let hold = SpeedParams {
        mode: SpeedMode::Hold,
        ..Default::default()
    };
    assert_eq!(hold.effective_mode(SteeringKind::Fishhook), SpeedMode::Hold);
}

#[test]
fn after_start_peak_and_rms_are_those_of_the_signal_from_the_start() {
    // a_y = A sin(w t) sampled every 3 ms (the start at 1 s falls inside a step), from 0 to
    // 5 s: RMS over [1, 5] s is sqrt((1/4) int sin^2) in closed form, the peak A.
    let (amp, w, h, start, end) = (2.5, 2.0 * std::f64::consts::PI * 1.3, 0.003, 1.0, 5.0);
    let mut monitors = Monitors::default();
    monitors.after_start = manoeuvre::monitor::AfterStart::from(start);
    let n = (end / h) as usize;
    for k in 0..=n {
        let t = k as f64 * h;
        monitors.update(
            &Sample {
                t,
                ay: amp * (w * t).sin(),
                roll: 0.1 + 9.0 * (0.9 - t).max(0.0),
                axle_slip_angle: [0.0, -0.02],
                ..Default::default()
            },
            None,
        );
    }
    let m = monitors.after_start;
    let t_end = n as f64 * h;
    let int_sin2 = |t: f64| t / 2.0 - (2.0 * w * t).sin() / (4.0 * w);
    let rms = (amp * amp * (int_sin2(t_end) - int_sin2(start)) / (t_end - start)).sqrt();
    assert!(
        (m.duration - (t_end - start)).abs() < 1e-12,
        "{}",
        m.duration
    );
    assert!((m.rms(0) / rms - 1.0).abs() < 1e-4, "{} {rms}", m.rms(0));
    assert!(m.peak[0] <= amp && m.peak[0] > amp * 0.999, "{}", m.peak[0]);
    // The roll before the start (up to 8.2 rad) is not counted; a constant signal has RMS
    // = |x|.
    assert!((m.peak[1] - 0.1).abs() < 1e-12 && (m.rms(1) - 0.1).abs() < 1e-12);
    assert!((m.rms(4) - 0.02).abs() < 1e-12 && m.rms(3) == 0.0);
    // Before the start nothing is recorded.
    let early = Monitors::default();
    assert_eq!(early.after_start.rms(0), 0.0);
}
