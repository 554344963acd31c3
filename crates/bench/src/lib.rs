//! Benchmarks of Chassis.fmu: the criterion benches (`benches/`), the native C-API
//! benchmark (`src/bin/native_bench.rs`), the no-allocation test (`tests/`). Shared here:
//! the fishhook set-up both the benchmark and the test use.

/// The 20 outputs read at every communication point.
pub const OUTPUTS: [&str; 20] = [
    "body.ax",
    "body.ay",
    "body.sideslip",
    "body.u",
    "body.v",
    "body.rollRate",
    "body.yawRate",
    "body.roll",
    "body.pitch",
    "body.X",
    "body.Y",
    "body.heading",
    "steer.appliedSteeringWheelAngle",
    "tyre.etaMax",
    "axle.front.LTR",
    "axle.rear.LTR",
    "tyre.fl.Fz",
    "tyre.fr.Fz",
    "tyre.rl.Fz",
    "tyre.rr.Fz",
];

/// 50 mph, m/s.
pub const INITIAL_SPEED: f64 = 22.35;

/// Steering-wheel amplitude of the fishhook, rad (the figure, not pi).
#[allow(clippy::approx_constant)]
pub const AMPLITUDE: f64 = 3.14;
