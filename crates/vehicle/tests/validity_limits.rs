//! The acceleration limit measures the change of the CG's world velocity: in a steady turn
//! at constant speed (|V| constant, body-axis velocities constant) it is the centripetal
//! acceleration V r, so a limit just below that ends the run and one just above does not;
//! the typed errors keep the last good state and time.
mod common;

use vehicle::{Params, SimError};

/// Default car settled in a steady turn at 20 m/s; returns it and its a_y = u r.
fn steady_turn(limit: f64) -> (vehicle::Vehicle, f64) {
    let mut p = Params {
        initial_speed: 20.0,
        ..Default::default()
    };
    p.body_acceleration_limit = 50.0;
    let mut v = common::init(p);
    v.inputs.steering_wheel_angle = 0.5;
    common::run(&mut v, 4.0, 0.01, |v| common::hold_speed(v, 20.0)).expect("settle");
    let ay = v.out.u * v.out.yaw_rate;
    // The same vehicle in the same state with the limit lowered (parameters are fixed once
    // a vehicle is built).
    let mut p = v.params().clone();
    p.body_acceleration_limit = limit;
    let valid = vehicle::ValidParams::new(p).expect("valid");
    let mut w = vehicle::Vehicle::new(valid, v.inputs.clone(), v.time()).expect("rebuild");
    w.set_state(v.state()).expect("state");
    w.refresh_outputs();
    (w, ay)
}

#[test]
fn the_body_limit_sees_the_centripetal_acceleration() {
    let (_, ay) = steady_turn(50.0);
    println!("steady turn: u r = {ay} m/s2");
    assert!(ay > 3.0, "{ay}");
    let (mut v, _) = steady_turn(1.02 * ay);
    common::run(&mut v, 5.0, 0.01, |v| common::hold_speed(v, 20.0)).expect("above the limit");
    let (mut v, _) = steady_turn(0.98 * ay);
    let t0 = v.time();
    let x0 = v.state().to_vec();
    common::hold_speed(&mut v, 20.0);
    match v.advance_to(t0 + 0.01) {
        Err(SimError::BodyAcceleration {
            time,
            acceleration,
            limit,
        }) => {
            println!("discarded at {time}: {acceleration} > {limit}");
            assert_eq!(time, t0);
            assert_eq!(v.time(), t0);
            assert_eq!(v.state(), &x0[..]);
            assert!(
                common::rel(acceleration, ay) < 0.02,
                "{acceleration} vs {ay}"
            );
        }
        r => panic!("expected the body acceleration limit, got {r:?}"),
    }
}
