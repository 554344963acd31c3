//! The integrators against ODEs with analytic answers.

use vehicle::solver::{DormandPrince, FixedMethod, FixedStep, Integrator, OdeSystem, SolverError};

fn rk2(h: f64) -> FixedStep {
    FixedStep::new(FixedMethod::Rk2, h)
}

fn rk4(h: f64) -> FixedStep {
    FixedStep::new(FixedMethod::Rk4, h)
}

/// Harmonic oscillator x'' = -w^2 x: x = cos(w t), x' = -w sin(w t).
struct Oscillator {
    w: f64,
    calls: u64,
}

impl OdeSystem for Oscillator {
    fn rhs(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
        self.calls += 1;
        dx[0] = x[1];
        dx[1] = -self.w * self.w * x[0];
    }
}

/// Time-dependent y' = cos(t) y: y = exp(sin t).
struct Forced;

impl OdeSystem for Forced {
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = t.cos() * x[0];
    }
}

fn ok<E>(_: f64, _: &[f64]) -> Result<(), E> {
    Ok(())
}

/// Error at t = 10 s on the oscillator, and the evaluations used.
fn oscillator_error<I: Integrator>(mut s: I) -> (f64, u64) {
    let mut sys = Oscillator { w: 2.0, calls: 0 };
    let mut x = [1.0, 0.0];
    let mut t = 0.0;
    s.integrate(&mut sys, &mut t, &mut x, 10.0, ok::<()>)
        .expect("integrate");
    assert_eq!(t, 10.0);
    ((x[0] - (2.0f64 * 10.0).cos()).abs(), sys.calls)
}

fn rk4_error(h: f64) -> f64 {
    oscillator_error(rk4(h)).0
}

#[test]
fn rk4_is_fourth_order_on_the_oscillator() {
    let (e1, e2) = (rk4_error(0.01), rk4_error(0.005));
    println!(
        "RK4 error h=0.01: {e1:e}, h=0.005: {e2:e}, ratio {:.2}",
        e1 / e2
    );
    assert!(e1 < 1e-6);
    assert!((e1 / e2 - 16.0).abs() < 1.0);
}

#[test]
fn rk2_is_second_order_with_two_evaluations_per_step() {
    let ((e1, n1), (e2, _)) = (oscillator_error(rk2(0.01)), oscillator_error(rk2(0.005)));
    println!(
        "RK2 error h=0.01: {e1:e}, h=0.005: {e2:e}, ratio {:.2}",
        e1 / e2
    );
    assert!(e1 < 2e-3);
    assert!((e1 / e2 - 4.0).abs() < 0.3);
    assert_eq!(n1, 2 * 1000);
    // Clipping and the time argument of the stages, as for RK4 (y = exp(sin t)).
    let mut s = rk2(0.0003);
    let (mut x, mut t) = ([1.0], 0.0);
    s.integrate(&mut Forced, &mut t, &mut x, 1.0, ok::<()>)
        .expect("rk2");
    assert_eq!(t, 1.0);
    assert!((x[0] - 1.0f64.sin().exp()).abs() < 1e-7, "{}", x[0]);
}

#[test]
fn rk4_clips_the_last_substep_and_follows_a_time_dependent_rhs() {
    let mut s = rk4(0.003);
    let mut x = [1.0];
    let mut t = 0.0;
    // 1.0 / 0.003 is not an integer: the last substep is shorter.
    s.integrate(&mut Forced, &mut t, &mut x, 1.0, ok::<()>)
        .expect("rk4");
    assert_eq!(t, 1.0);
    assert!((x[0] - 1.0f64.sin().exp()).abs() < 1e-10, "{}", x[0]);
}

#[test]
fn rk4_rejection_keeps_the_last_good_state() {
    let mut sys = Oscillator { w: 1.0, calls: 0 };
    let mut s = rk4(0.01);
    let mut x = [1.0, 0.0];
    let mut t = 0.0;
    // Reject once x drops below 0.5 (t = pi/3).
    let r = s.integrate(&mut sys, &mut t, &mut x, 2.0, |_, x: &[f64]| {
        if x[0] < 0.5 {
            Err("low")
        } else {
            Ok(())
        }
    });
    match r {
        Err(SolverError::Rejected { error: "low", time }) => {
            assert_eq!(time, t);
            assert!(x[0] >= 0.5 && (t - 1.04).abs() < 1e-9, "t {t} x {}", x[0]);
            assert_eq!(t, 104.0 * 0.01);
        }
        other => panic!("expected a rejection, got {other:?}"),
    }
}

#[test]
fn dormand_prince_meets_its_tolerance_and_ends_exactly() {
    for rtol in [1e-6, 1e-9] {
        let mut sys = Oscillator { w: 2.0, calls: 0 };
        let mut s = DormandPrince::new(rtol, rtol * 1e-2, 0.5);
        let mut x = [1.0, 0.0];
        let mut t = 0.0;
        // Several calls, as communication steps would make.
        for k in 1..=10 {
            s.integrate(&mut sys, &mut t, &mut x, k as f64, ok::<()>)
                .expect("dopri");
            assert_eq!(t, k as f64);
        }
        let err = (x[0] - 20.0f64.cos()).abs();
        println!(
            "DOPRI5 rtol {rtol:e}: error {err:e}, {} accepted, {} rejected, {} calls",
            s.accepted, s.rejected, sys.calls
        );
        assert!(err < 200.0 * rtol, "error {err}");
    }
    let mut s = DormandPrince::new(1e-10, 1e-12, 0.1);
    let mut x = [1.0];
    let mut t = 0.0;
    s.integrate(&mut Forced, &mut t, &mut x, 3.0, ok::<()>)
        .expect("dopri");
    assert!((x[0] - 3.0f64.sin().exp()).abs() < 1e-8);
}

#[test]
fn dormand_prince_rejection_keeps_the_last_good_state() {
    let mut sys = Oscillator { w: 1.0, calls: 0 };
    let mut s = DormandPrince::new(1e-8, 1e-10, 0.05);
    let mut x = [1.0, 0.0];
    let mut t = 0.0;
    let r = s.integrate(&mut sys, &mut t, &mut x, 2.0, |_, x: &[f64]| {
        if x[0] < 0.5 {
            Err(())
        } else {
            Ok(())
        }
    });
    assert!(matches!(r, Err(SolverError::Rejected { .. })));
    assert!(x[0] >= 0.5 && t < std::f64::consts::FRAC_PI_3 && t > 0.9);
    assert!((x[0] - t.cos()).abs() < 1e-7);
}
