//! Parameters of the built-in programs of crate `manoeuvre`: steering (500-599), speed
//! control (600-649) and road profiles (650-699).

use super::*;
use manoeuvre::{RoadKind, SpeedMode, SteeringKind};
/// The rows of the built-in programs.
#[rustfmt::skip]
pub(super) fn rows() -> Vec<Variable<M>> {
    vec![
        // Built-in steering programs (crate manoeuvre).
        enum_par(500, "manoeuvre.kind", SteeringKind::enum_type(), "Built-in steering-wheel program (added to the steering input)", |m| code(m.sim.program_params.steering.kind), |m, v| {
            m.sim.program_params.steering.kind = decode(v)?;
            Ok(())
        }),
        pp!(501, "manoeuvre.startTime", "s", 0.0, 1e5, "Time the program starts", steering.start_time),
        pp!(502, "manoeuvre.amplitude", "rad", -20.0, 20.0, "Steering-wheel amplitude, sign = first direction (positive left); random steer: RMS", steering.amplitude),
        pp!(503, "manoeuvre.rate", "rad/s", 1e-3, 100.0, "Steering-wheel rate of step, ramp, fishhook (NHTSA 720 deg/s) and NHTSA J-turn (1000 deg/s)", steering.rate),
        pp!(504, "manoeuvre.tau", "s", 1e-3, 100.0, "J-turn time constant (truck eq 2.18)", steering.tau),
        pp!(505, "manoeuvre.dwellTime", "s", 0.0, 100.0, "Dwell: fishhook at the first peak, sine-with-dwell at the second (FMVSS 126: 0.5 s)", steering.dwell_time),
        pp!(506, "manoeuvre.rollRateThreshold", "rad/s", 0.0, 10.0, "Fishhook: end the dwell once |roll rate| falls below this (0 = fixed dwell)", steering.roll_rate_threshold),
        pp!(507, "manoeuvre.holdTime", "s", 0.0, 100.0, "Fishhook hold at the second peak; NHTSA J-turn hold at the amplitude", steering.hold_time),
        pp!(508, "manoeuvre.frequency", "Hz", 1e-3, 100.0, "Sine-with-dwell frequency (FMVSS 126: 0.7 Hz)", steering.frequency),
        pp!(509, "manoeuvre.sweepStartFrequency", "Hz", 1e-3, 100.0, "Sine sweep and random steer start frequency", steering.sweep_start_frequency),
        pp!(510, "manoeuvre.sweepEndFrequency", "Hz", 1e-3, 100.0, "Sine sweep and random steer end frequency", steering.sweep_end_frequency),
        pp!(511, "manoeuvre.sweepDuration", "s", 1e-3, 1e5, "Sine sweep and random steer duration", steering.sweep_duration),
        pp!(513, "manoeuvre.pulseDuration", "s", 1e-3, 100.0, "ISO 7401 pulse duration, base of the triangle (0.3-0.5 s)", steering.pulse_duration),
        ipp!(514, "manoeuvre.seed", 0, i32::MAX, "Random steer seed (same seed, same steering)", steering.seed),
        real(512, "manoeuvre.endTime", Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated), "s", (None, None),
             "Time the program and what is watched after it end (step, J-turn, pulse: 4 s after the steer; fishhook, NHTSA J-turn: 1 s after the return to zero; sine with dwell: 0.5 s after the 1.75 s criterion; sweep, random steer: 1 s after; ramp: at the end angle)",
             |m| m.sim.program_params.steering.end_time(), None),
        // Speed control.
        enum_par(600, "speed.mode", SpeedMode::enum_type(), "Speed control through wheel torques (added to the torque inputs)", |m| code(m.sim.program_params.speed.mode), |m, v| {
            m.sim.program_params.speed.mode = decode(v)?;
            Ok(())
        }),
        pp!(601, "speed.kp", "1/s", 0.0, 100.0, "Speed controller proportional gain (acceleration per speed error)", speed.kp),
        pp!(602, "speed.ki", "1/s2", 0.0, 100.0, "Speed controller integral gain", speed.ki),
        pp!(603, "speed.frontDriveShare", "", 0.0, 1.0, "Share of the drive force on the front axle (0 = rear-wheel drive)", speed.front_drive_share),
        pp!(604, "speed.maxAcceleration", "m/s2", 1e-3, 50.0, "Largest commanded acceleration magnitude", speed.max_acceleration),
        // Road profiles.
        enum_par(650, "road.profile", RoadKind::enum_type(), "Built-in road profile (added to the road height inputs)", |m| code(m.sim.program_params.road.kind), |m, v| {
            m.sim.program_params.road.kind = decode(v)?;
            Ok(())
        }),
        pp!(651, "road.sine.amplitudeLeft", "m", -1.0, 1.0, "Sine road amplitude, left wheels (Hassan: 10 mm)", road.sine_amplitude_left),
        pp!(652, "road.sine.amplitudeRight", "m", -1.0, 1.0, "Sine road amplitude, right wheels (Hassan: 20 mm)", road.sine_amplitude_right),
        pp!(653, "road.sine.frequency", "Hz", 1e-3, 200.0, "Sine road frequency", road.sine_frequency),
        ipp!(654, "road.iso.class", 1, 8, "ISO 8608 road class, 1..8 = A..H", road.iso_class),
        ipp!(655, "road.iso.seed", 0, i32::MAX, "ISO 8608 random seed (same seed, same road)", road.iso_seed),
        pp!(656, "road.bump.height", "m", -1.0, 1.0, "Bump height", road.bump_height),
        pp!(657, "road.bump.length", "m", 1e-3, 100.0, "Bump length along the road", road.bump_length),
        pp!(658, "road.bump.position", "m", -1e6, 1e6, "Distance travelled by the front axle where the bump starts", road.bump_position),
    ]
}
