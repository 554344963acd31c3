//! One RHS evaluation and one 1 ms RK4 step of the full default vehicle in a steady turn.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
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

/// `advance_to(t + dt)` from the same cornering state every iteration (the model is
/// time-invariant with constant inputs), so the figure is for a car at 20 m/s in a turn, not
/// one that has coasted to a stop over the benchmark's many iterations.
fn advance_from_cornering(c: &mut Criterion, name: &str, dt: f64) {
    let mut v = cornering_vehicle();
    let x0 = v.state().to_vec();
    let mut t = v.time();
    c.bench_function(name, |b| {
        b.iter(|| {
            if let Err(e) = v.set_state(&x0) {
                panic!("{e}");
            }
            t += dt;
            let _ = black_box(v.advance_to(t));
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
