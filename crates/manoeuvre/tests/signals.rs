//! Each built-in signal equals its defining formula at sampled times.

use manoeuvre::road::{iso8608_gd_n0, IsoTrack, ISO_BAND, ISO_N0};
use manoeuvre::{Road, RoadKind, RoadParams, SteeringKind, SteeringParams, SteeringState};
use std::f64::consts::PI;

fn program(kind: SteeringKind) -> SteeringParams {
    SteeringParams {
        kind,
        ..Default::default()
    }
}

fn angle(p: &SteeringParams, t: f64) -> f64 {
    p.angle(t, 1.0, &mut SteeringState::default())
}

#[test]
fn j_turn_follows_truck_eq_2_18() {
    let p = SteeringParams {
        amplitude: 120f64.to_radians(),
        tau: 0.3,
        start_time: 0.5,
        ..program(SteeringKind::JTurn)
    };
    for k in 0..200 {
        let t = k as f64 * 0.02;
        let expected = if t < 0.5 {
            0.0
        } else {
            p.amplitude * (1.0 - (-(t - 0.5) / 0.3).exp())
        };
        assert!((angle(&p, t) - expected).abs() <= 1e-12, "t = {t}");
    }
}

#[test]
fn fishhook_rates_amplitude_dwell_and_hold() {
    let a = 6.5 * 20f64.to_radians();
    let p = SteeringParams {
        amplitude: a,
        start_time: 1.0,
        dwell_time: 0.25,
        hold_time: 3.0,
        ..program(SteeringKind::Fishhook)
    };
    let rate = 720f64.to_radians();
    let t_up = a / rate;
    // Rising edge at 720 deg/s.
    let d = 1e-4;
    let slope = (angle(&p, 1.0 + 0.5 * t_up + d) - angle(&p, 1.0 + 0.5 * t_up - d)) / (2.0 * d);
    assert!((slope - rate).abs() < 1e-6 * rate, "rising rate {slope}");
    // Dwell at +A.
    assert!((angle(&p, 1.0 + t_up + 0.01) - a).abs() < 1e-12);
    assert!((angle(&p, 1.0 + t_up + 0.24) - a).abs() < 1e-12);
    // Reversal at 720 deg/s down to -A.
    let t_rev = 1.0 + t_up + 0.25;
    let slope = (angle(&p, t_rev + t_up + d) - angle(&p, t_rev + t_up - d)) / (2.0 * d);
    assert!((slope + rate).abs() < 1e-6 * rate, "reversal rate {slope}");
    let t_neg = t_rev + 2.0 * t_up;
    assert!((angle(&p, t_neg + 0.01) + a).abs() < 1e-12);
    assert!((angle(&p, t_neg + 2.99) + a).abs() < 1e-12);
    // Then back to zero.
    assert!(angle(&p, t_neg + 3.0 + t_up + 0.01).abs() < 1e-12);
    // Peak magnitude never exceeds A.
    for k in 0..10000 {
        assert!(angle(&p, k as f64 * 1e-3).abs() <= a + 1e-12);
    }
}

#[test]
fn fishhook_roll_rate_dwell_ends_early() {
    let a = 1.0;
    let p = SteeringParams {
        amplitude: a,
        start_time: 0.0,
        dwell_time: 0.25,
        roll_rate_threshold: 0.02,
        ..program(SteeringKind::Fishhook)
    };
    let rate = 720f64.to_radians();
    let t_up = a / rate;
    let mut st = SteeringState::default();
    // Roll rate high until t_up + 0.1, then low: the reversal starts there, not at +0.25.
    let mut reversal = None;
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let rr = if t < t_up + 0.1 { 0.5 } else { 0.001 };
        let d = p.angle(t, rr, &mut st);
        if reversal.is_none() && t > t_up && d < a - 1e-9 {
            reversal = Some(t);
        }
    }
    let t = reversal.expect("reversal");
    assert!(
        (t - (t_up + 0.1)).abs() < 2.5e-3,
        "reversal at {t}, expected {}",
        t_up + 0.1
    );
}

#[test]
fn sine_with_dwell_timing_follows_fmvss_126() {
    let a = 1.0;
    let p = SteeringParams {
        amplitude: a,
        start_time: 2.0,
        dwell_time: 0.5,
        frequency: 0.7,
        ..program(SteeringKind::SineWithDwell)
    };
    let period = 1.0 / 0.7;
    // First peak at T/4, second (negative) peak at 3T/4, dwell 500 ms, end at T + dwell.
    assert!((angle(&p, 2.0 + 0.25 * period) - a).abs() < 1e-12);
    assert!((angle(&p, 2.0 + 0.75 * period) + a).abs() < 1e-9);
    assert!((angle(&p, 2.0 + 0.75 * period + 0.49) + a).abs() < 1e-12);
    assert!(angle(&p, 2.0 + period + 0.5 + 1e-9).abs() < 1e-12);
    assert!((p.steer_duration().expect("duration") - (period + 0.5)).abs() < 1e-12);
    for k in 0..1000 {
        let t = 2.0 + k as f64 * 1e-3;
        if t - 2.0 < 0.75 * period {
            assert!((angle(&p, t) - a * (2.0 * PI * 0.7 * (t - 2.0)).sin()).abs() < 1e-12);
        }
    }
    // Continuous at the end of the dwell.
    let t_end_dwell = 2.0 + 0.75 * period + 0.5;
    assert!((angle(&p, t_end_dwell - 1e-9) - angle(&p, t_end_dwell + 1e-9)).abs() < 1e-6);
}

#[test]
fn step_ramp_and_sweep_formulas() {
    let step = SteeringParams {
        amplitude: -0.5,
        rate: 5.0,
        start_time: 1.0,
        ..program(SteeringKind::Step)
    };
    assert_eq!(angle(&step, 0.99), 0.0);
    assert!((angle(&step, 1.05) + 0.25).abs() < 1e-12);
    assert!((angle(&step, 3.0) + 0.5).abs() < 1e-12);
    let ramp = SteeringParams {
        amplitude: 1.0,
        rate: 0.1,
        start_time: 1.0,
        ..program(SteeringKind::Ramp)
    };
    assert!((angle(&ramp, 11.0) - 1.0).abs() < 1e-12);
    let sweep = SteeringParams {
        amplitude: 0.2,
        start_time: 0.0,
        sweep_start_frequency: 0.5,
        sweep_end_frequency: 2.5,
        sweep_duration: 10.0,
        ..program(SteeringKind::SineSweep)
    };
    for k in 0..100 {
        let t = k as f64 * 0.1;
        let phase = 2.0 * PI * (0.5 * t + 0.5 * 0.2 * t * t);
        assert!((angle(&sweep, t) - 0.2 * phase.sin()).abs() < 1e-12);
    }
    assert_eq!(angle(&program(SteeringKind::External), 5.0), 0.0);
}

/// Band-averaged displacement PSD of a sampled track from a Hann-windowed, segment-averaged
/// periodogram evaluated by direct DFT, expressed as the class reference value Gd(n0).
fn estimated_gd_n0(track: &IsoTrack, band: (f64, f64)) -> f64 {
    let ds = 0.05;
    let seg = 4096; // 204.8 m segments: 0.0049 cycles/m resolution
    let nseg = 12;
    let window: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
        .collect();
    let wpow: f64 = window.iter().map(|w| w * w).sum::<f64>() / seg as f64;
    let df = 1.0 / (seg as f64 * ds);
    let (k0, k1) = (
        (band.0 / df).ceil() as usize,
        (band.1 / df).floor() as usize,
    );
    let mut sum_ratio = 0.0;
    let mut count = 0.0;
    let mut psd = vec![0.0; k1 + 1];
    for s in 0..nseg {
        let h: Vec<f64> = (0..seg)
            .map(|i| track.height(((s * seg / 2) + i) as f64 * ds, 0.0).0 * window[i])
            .collect();
        for (k, p) in psd.iter_mut().enumerate().skip(k0) {
            let w = 2.0 * PI * k as f64 / seg as f64;
            let (mut re, mut im) = (0.0, 0.0);
            for (i, x) in h.iter().enumerate() {
                let (sn, cs) = (w * i as f64).sin_cos();
                re += x * cs;
                im -= x * sn;
            }
            // One-sided PSD, m^3.
            *p += 2.0 * ds * (re * re + im * im) / (seg as f64 * wpow) / nseg as f64;
        }
    }
    for (k, p) in psd.iter().enumerate().skip(k0) {
        let n = k as f64 * df;
        sum_ratio += p / (ISO_N0 / n).powi(2);
        count += 1.0;
    }
    sum_ratio / count
}

#[test]
fn iso_8608_psd_matches_the_class_reference_over_the_band() {
    for class in [3, 5] {
        let track = IsoTrack::new(class, 7);
        let reference = iso8608_gd_n0(class);
        // Octave bands across the generated band, away from its edges.
        let mut n = ISO_BAND.0 * 4.0;
        while n * 2.0 < ISO_BAND.1 * 0.7 {
            let est = estimated_gd_n0(&track, (n, 2.0 * n));
            assert!(
                (est / reference - 1.0).abs() < 0.10,
                "class {class} band {n}-{}: Gd(n0) {est:e} vs {reference:e}",
                2.0 * n
            );
            n *= 2.0;
        }
    }
}

#[test]
fn iso_8608_seed_gives_the_same_road_and_rear_follows_front() {
    let params = RoadParams {
        kind: RoadKind::Iso8608,
        iso_class: 4,
        iso_seed: 42,
        ..Default::default()
    };
    let a = Road::new(params.clone());
    let b = Road::new(params.clone());
    let c = Road::new(RoadParams {
        iso_seed: 43,
        ..params
    });
    let l = 2.7;
    let mut differs = false;
    for k in 0..500 {
        let s = 5.0 + k as f64 * 0.37;
        let (ha, _) = a.heights(0.0, s, 20.0, l);
        let (hb, _) = b.heights(0.0, s, 20.0, l);
        assert_eq!(ha, hb);
        let (hc, _) = c.heights(0.0, s, 20.0, l);
        differs |= (hc[0] - ha[0]).abs() > 1e-6;
        // The rear wheels at s see what the front wheels saw at s - l.
        let (h_front_earlier, _) = a.heights(0.0, s - l, 20.0, l);
        assert_eq!(ha[2], h_front_earlier[0]);
        assert_eq!(ha[3], h_front_earlier[1]);
        assert_ne!(ha[0], ha[1], "left and right tracks are independent");
    }
    assert!(differs, "another seed gives another road");
}

#[test]
fn sine_road_amplitudes_frequency_and_rear_delay() {
    let p = RoadParams {
        kind: RoadKind::Sine,
        sine_amplitude_left: 0.01,
        sine_amplitude_right: 0.02,
        sine_frequency: 2.0,
        ..Default::default()
    };
    let road = Road::new(p);
    let (v, l) = (20.0, 2.7);
    let (mut max_l, mut max_r) = (0.0f64, 0.0f64);
    let mut crossings = 0;
    let mut last = 0.0;
    // Upward zero crossings of the left front at 0.5, 1.0, ..., 10.0 s.
    for k in 1..=102_500 {
        let t = k as f64 * 1e-4;
        let (h, _) = road.heights(t, 0.0, v, l);
        max_l = max_l.max(h[0].abs());
        max_r = max_r.max(h[1].abs());
        if last < 0.0 && h[0] >= 0.0 {
            crossings += 1;
        }
        last = h[0];
        // Rear = front delayed by wheelbase / speed.
        let (hd, _) = road.heights(t - l / v, 0.0, v, l);
        assert!((h[2] - hd[0]).abs() < 1e-12 && (h[3] - hd[1]).abs() < 1e-12);
    }
    assert!(
        (max_l - 0.01).abs() < 1e-6 && (max_r - 0.02).abs() < 1e-6,
        "{max_l} {max_r}"
    );
    assert_eq!(crossings, 20, "2 Hz over 10.25 s");
}

#[test]
fn bump_has_its_height_and_length() {
    let road = Road::new(RoadParams {
        kind: RoadKind::Bump,
        bump_height: 0.05,
        bump_length: 0.5,
        bump_position: 10.0,
        ..Default::default()
    });
    assert_eq!(road.heights(0.0, 9.99, 10.0, 2.7).0[0], 0.0);
    assert!((road.heights(0.0, 10.25, 10.0, 2.7).0[0] - 0.05).abs() < 1e-12);
    assert_eq!(road.heights(0.0, 10.25, 10.0, 2.7).0[2], 0.0);
    assert!((road.heights(0.0, 12.95, 10.0, 2.7).0[3] - 0.05).abs() < 1e-12);
}

#[test]
fn end_time_follows_each_program_from_its_own_parameters() {
    let mut st = SteeringState::default();
    let base = SteeringParams {
        start_time: 2.0,
        amplitude: -1.5,
        rate: 0.5,
        ..Default::default()
    };
    // Fishhook: the wheel is back at zero exactly 1 s before the end, not before.
    let f = SteeringParams {
        kind: SteeringKind::Fishhook,
        ..base.clone()
    };
    let back = f.end_time() - 1.0;
    assert!(f.angle(back - 1e-3, 0.0, &mut st).abs() > 1e-5);
    let at_back = f.angle(back, 0.0, &mut st);
    assert!(at_back.abs() < 1e-12, "{at_back} at {back}");
    assert_eq!(f.angle(back + 1e-9, 0.0, &mut st), 0.0);
    // Ramp: reaches the end angle at the end time and holds it.
    let r = SteeringParams {
        kind: SteeringKind::Ramp,
        ..base.clone()
    };
    assert!((r.end_time() - (2.0 + 1.5 / 0.5)).abs() < 1e-12);
    assert!(r.angle(r.end_time() - 0.1, 0.0, &mut st) > -1.5);
    assert_eq!(r.angle(r.end_time() + 5.0, 0.0, &mut st), -1.5);
    // Sine with dwell: 1.75 s after completion of steer, then 0.5 s.
    let s = SteeringParams {
        kind: SteeringKind::SineWithDwell,
        frequency: 0.4,
        dwell_time: 0.5,
        ..base.clone()
    };
    let completion = 2.0 + s.steer_duration().expect("duration");
    assert!((s.end_time() - (completion + 2.25)).abs() < 1e-12);
    // J-turn: 5 tau, then 4 s.
    let j = SteeringParams {
        kind: SteeringKind::JTurn,
        tau: 0.5,
        ..base
    };
    assert!((j.end_time() - (2.0 + 2.5 + 4.0)).abs() < 1e-12);
}

#[test]
fn iso_8608_road_fades_in_from_zero_height_under_every_wheel() {
    // A vehicle in static equilibrium on a flat road meets no step at t = 0, whatever the
    // class: every wheel starts at zero height and zero rate; past the lead-in the road is
    // the generated track itself; the rate is the time derivative of the height.
    use manoeuvre::road::ISO_LEAD_IN;
    let road = Road::new(RoadParams {
        kind: RoadKind::Iso8608,
        iso_class: 8,
        iso_seed: 1,
        ..Default::default()
    });
    let (l, v) = (2.7, 22.0);
    let (h0, dh0) = road.heights(0.0, 0.0, v, l);
    assert_eq!(h0, [0.0; 4]);
    assert_eq!(dh0, [0.0; 4]);
    let track = IsoTrack::new(8, 2);
    for s in [ISO_LEAD_IN + l, 40.0, 123.4] {
        let (h, _) = road.heights(0.0, s, v, l);
        assert_eq!(h[0], track.height(s, v).0);
        assert_eq!(h[2], track.height(s - l, v).0);
    }
    // dh/dt against a central difference of h over time (s = v t), inside the lead-in.
    for s in [0.3, 2.0, 5.0, 9.9] {
        let dt = 1e-6;
        let (hp, _) = road.heights(0.0, s + v * dt, v, l);
        let (hm, _) = road.heights(0.0, s - v * dt, v, l);
        let (_, dh) = road.heights(0.0, s, v, l);
        let fd = (hp[0] - hm[0]) / (2.0 * dt);
        assert!(
            (dh[0] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
            "s = {s}: {} vs {fd}",
            dh[0]
        );
    }
}

#[test]
fn nhtsa_j_turn_steps_at_the_rate_holds_and_returns() {
    // NHTSA J-turn (Forkenbrock 2002): 8 x the angle for 0.3 g at 1000 deg/s.
    let a = 8.0 * 18f64.to_radians();
    let rate = 1000f64.to_radians();
    let p = SteeringParams {
        amplitude: -a,
        rate,
        start_time: 1.0,
        hold_time: 3.0,
        ..program(SteeringKind::NhtsaJTurn)
    };
    let t_up = a / rate;
    assert_eq!(angle(&p, 0.999), 0.0);
    assert!((angle(&p, 1.0 + 0.5 * t_up) + 0.5 * a).abs() < 1e-12);
    assert!((angle(&p, 1.0 + t_up + 1e-9) + a).abs() < 1e-9);
    assert!((angle(&p, 1.0 + t_up + 2.99) + a).abs() < 1e-12);
    // Unwinds at the same rate and is back at zero at the end time less 1 s.
    let t_back = 1.0 + t_up + 3.0;
    assert!((angle(&p, t_back + 0.5 * t_up) + 0.5 * a).abs() < 1e-12);
    assert_eq!(angle(&p, t_back + t_up + 1e-9), 0.0);
    assert!((p.end_time() - (t_back + t_up + 1.0)).abs() < 1e-12);
}

#[test]
fn iso_7401_pulse_is_a_triangle_of_its_duration() {
    let p = SteeringParams {
        amplitude: 0.6,
        start_time: 2.0,
        pulse_duration: 0.4,
        ..program(SteeringKind::Pulse)
    };
    assert_eq!(angle(&p, 1.99), 0.0);
    assert!((angle(&p, 2.1) - 0.3).abs() < 1e-12);
    assert!((angle(&p, 2.2) - 0.6).abs() < 1e-12);
    assert!((angle(&p, 2.3) - 0.3).abs() < 1e-12);
    assert!(angle(&p, 2.4).abs() < 1e-12);
    assert_eq!(angle(&p, 2.41), 0.0);
    // Its area is A d / 2 (trapezoidal rule, exact for a piecewise-linear signal on the knots).
    let h = 1e-4;
    let area: f64 = (0..10_000)
        .map(|k| angle(&p, 1.9 + (k as f64 + 0.5) * h) * h)
        .sum();
    assert!((area - 0.6 * 0.4 / 2.0).abs() < 1e-6, "{area}");
    assert!((p.end_time() - (2.4 + 4.0)).abs() < 1e-12);
}

#[test]
fn random_steer_has_its_rms_band_and_seed() {
    let p = SteeringParams {
        amplitude: 0.1,
        start_time: 0.0,
        sweep_start_frequency: 0.2,
        sweep_end_frequency: 2.0,
        sweep_duration: 60.0,
        seed: 7,
        ..program(SteeringKind::RandomSteer)
    };
    let h = 0.005;
    let x: Vec<f64> = (0..12_000).map(|k| angle(&p, k as f64 * h)).collect();
    // Starts and ends at zero (the fade), RMS |A| between the fades.
    assert_eq!(x[0], 0.0);
    assert!(angle(&p, 60.0 - 1e-6).abs() < 1e-6);
    let mid = &x[400..11_600];
    let rms = (mid.iter().map(|v| v * v).sum::<f64>() / mid.len() as f64).sqrt();
    assert!((rms - 0.1).abs() < 0.005, "rms {rms}");
    // Every sine lies in the band; no power outside it (DFT at 3 Hz and at 0.1 Hz).
    for (f, amp, _) in p.random_harmonics() {
        assert!((0.2..=2.0).contains(&f) && (amp - 0.1 * (2.0 / 64f64).sqrt()).abs() < 1e-15);
    }
    let power = |f: f64| {
        let (mut c, mut s) = (0.0, 0.0);
        for (k, v) in mid.iter().enumerate() {
            let w = 2.0 * PI * f * (k as f64 + 400.0) * h;
            c += v * w.cos();
            s += v * w.sin();
        }
        (c * c + s * s).sqrt() * 2.0 / mid.len() as f64
    };
    let inside = p
        .random_harmonics()
        .nth(10)
        .map(|(f, _, _)| f)
        .expect("harmonic");
    assert!(power(inside) > 0.01, "{}", power(inside));
    assert!(
        power(3.0) < 0.002 && power(0.05) < 0.005,
        "{} {}",
        power(3.0),
        power(0.05)
    );
    // The same seed gives the same steering; another seed another.
    let q = SteeringParams {
        seed: 8,
        ..p.clone()
    };
    assert_eq!(angle(&p, 12.345), angle(&p.clone(), 12.345));
    assert!((angle(&p, 12.345) - angle(&q, 12.345)).abs() > 1e-6);
}
