//! One RHS evaluation and one 1 ms RK4 step of the full default vehicle in a steady turn.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};
use vehicle::{Params, Vehicle, N_STATES};

fn cornering_vehicle_with(law: tyre::LawKind) -> Vehicle {
    let mut p = Params {
        initial_speed: 20.0,
        ..Default::default()
    };
    for t in &mut p.tyre {
        t.law = law;
    }
    let mut v = Vehicle::new(p);
    v.inputs.steering_wheel_angle = 0.5;
    if let Err(e) = v.initialise(0.0) {
        panic!("initialise: {e}");
    }
    if let Err(e) = v.advance_to(1.0) {
        panic!("advance: {e}");
    }
    v
}

fn cornering_vehicle() -> Vehicle {
    cornering_vehicle_with(tyre::LawKind::MagicFormula)
}

fn rhs_full_vehicle_linear_tyres(c: &mut Criterion) {
    let v = cornering_vehicle_with(tyre::LawKind::Linear);
    let x = v.state().to_vec();
    let mut dx = vec![0.0; N_STATES];
    c.bench_function("rhs_full_vehicle_linear_tyres", |b| {
        b.iter(|| v.rhs(black_box(&x), black_box(&mut dx)))
    });
}

fn rhs_full_vehicle(c: &mut Criterion) {
    let v = cornering_vehicle();
    let x = v.state().to_vec();
    let mut dx = vec![0.0; N_STATES];
    c.bench_function("rhs_full_vehicle", |b| {
        b.iter(|| v.rhs(black_box(&x), black_box(&mut dx)))
    });
}

/// Consecutive `advance_to(t + dt)` calls, as an importer makes them, in runs of one
/// simulated second from the same cornering state (cloned outside the timing), so the
/// figure is for a car at 20 m/s in a turn, not one that has coasted to a stop over the
/// benchmark's many iterations. Reported per call.
fn advance_from_cornering(c: &mut Criterion, name: &str, dt: f64) {
    let base = cornering_vehicle();
    let run = (1.0 / dt).round() as u64;
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            let mut done = 0;
            while done < iters {
                let mut v = base.clone();
                let t0 = v.time();
                let n = (iters - done).min(run);
                let start = Instant::now();
                for i in 1..=n {
                    let _ = black_box(v.advance_to(t0 + i as f64 * dt));
                }
                total += start.elapsed();
                done += n;
            }
            total
        })
    });
}

fn step_1ms_rk4(c: &mut Criterion) {
    advance_from_cornering(c, "step_1ms_rk4", 0.001);
}

fn advance_10ms_rk4(c: &mut Criterion) {
    advance_from_cornering(c, "advance_10ms_rk4", 0.01);
}

criterion_group!(
    benches,
    rhs_full_vehicle,
    rhs_full_vehicle_linear_tyres,
    step_1ms_rk4,
    advance_10ms_rk4
);
criterion_main!(benches);
