//! ODE integrators behind one small trait: fixed-step Ralston Runge-Kutta 2 and classical
//! Runge-Kutta 4, and adaptive Dormand-Prince 5(4). All work on slices, keep their scratch
//! buffers (sized once, not serialised) and never allocate after the first call with a given
//! dimension.

use serde::{Deserialize, Serialize};

/// A first-order ODE system `dx/dt = f(t, x)`.
pub trait OdeSystem {
    /// Writes `f(t, x)` into `dx` (same length as `x`).
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]);
}

/// Why an integration stopped early. The state and time passed in are left at the last
/// accepted substep.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError<E> {
    /// The user check rejected the state reached at `time`; the state was rolled back to
    /// the previous accepted substep.
    Rejected { error: E, time: f64 },
    /// The adaptive step fell below the smallest meaningful step at `time`.
    StepTooSmall { time: f64 },
    /// The right-hand side is not finite at the accepted state at `time` (the adaptive
    /// solver cannot shrink its way out of that).
    NonFinite { time: f64 },
}

/// An integrator that advances `x` from `*t` to `t_end` and calls `check` after each
/// accepted substep (with the new time and state). If `check` fails, `x` and `*t` are
/// restored to the previous accepted substep.
pub trait Integrator {
    /// As [`Integrator::integrate`], with `first_rate` the derivative `f(t, x)` at the start
    /// if the caller already has it (saves one evaluation; must be exactly what `sys` would
    /// return, so results do not depend on whether it is given).
    fn integrate_from<S: OdeSystem, E, C: FnMut(f64, &[f64]) -> Result<(), E>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
        check: C,
        first_rate: Option<&[f64]>,
    ) -> Result<(), SolverError<E>>;

    fn integrate<S: OdeSystem, E, C: FnMut(f64, &[f64]) -> Result<(), E>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
        check: C,
    ) -> Result<(), SolverError<E>> {
        self.integrate_from(sys, t, x, t_end, check, None)
    }
}

fn ensure(buf: &mut Vec<f64>, len: usize) {
    if buf.len() != len {
        buf.clear();
        buf.resize(len, 0.0);
    }
}

/// One substep of a fixed-step method: `(sys, ta, tb, x, k, tmp)` finds `k[..n]` holding
/// `f(ta, x)` and replaces `x` by the state at `tb` (the end stage is evaluated at `tb`
/// itself, not at `ta + (tb - ta)`).
type Substep<S> = fn(&mut S, f64, f64, &mut [f64], &mut [f64], &mut [f64]);

/// The fixed-step explicit Runge-Kutta methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FixedMethod {
    /// Ralston's second-order method (two stages: `k2 = f(t + 2h/3, x + 2h/3 k1)`,
    /// `x += h (k1 + 3 k2) / 4`; of the two-stage second-order methods the one with the
    /// smallest truncation-error bound, Ralston 1962).
    Rk2,
    /// Classical fourth-order Runge-Kutta (four stages).
    Rk4,
}

/// A fixed-step Runge-Kutta integrator. Substep `i` of a call starting at `t0` ends at
/// `t0 + (i+1) h` (computed, never accumulated); the last substep is clipped to `t_end`.
/// The first stage of a call is `first_rate` when given (the previous output refresh).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FixedStep {
    pub method: FixedMethod,
    /// Internal step, s.
    pub step: f64,
    #[serde(skip)]
    scratch: Vec<f64>,
}

impl FixedStep {
    pub fn new(method: FixedMethod, step: f64) -> Self {
        Self {
            method,
            step,
            scratch: Vec::new(),
        }
    }

    fn rk2<S: OdeSystem>(
        sys: &mut S,
        ta: f64,
        tb: f64,
        x: &mut [f64],
        k: &mut [f64],
        tmp: &mut [f64],
    ) {
        let h = tb - ta;
        let n = x.len();
        let (k1, k2) = k.split_at_mut(n);
        let c2 = 2.0 / 3.0;
        for j in 0..n {
            tmp[j] = x[j] + c2 * h * k1[j];
        }
        sys.rhs(ta + c2 * h, tmp, k2);
        for j in 0..n {
            x[j] += h * (0.25 * k1[j] + 0.75 * k2[j]);
        }
    }

    fn rk4<S: OdeSystem>(
        sys: &mut S,
        ta: f64,
        tb: f64,
        x: &mut [f64],
        k: &mut [f64],
        tmp: &mut [f64],
    ) {
        let h = tb - ta;
        let n = x.len();
        let (k1, rest) = k.split_at_mut(n);
        let (k2, rest) = rest.split_at_mut(n);
        let (k3, k4) = rest.split_at_mut(n);
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k1[j];
        }
        sys.rhs(ta + 0.5 * h, tmp, k2);
        for j in 0..n {
            tmp[j] = x[j] + 0.5 * h * k2[j];
        }
        sys.rhs(ta + 0.5 * h, tmp, k3);
        for j in 0..n {
            tmp[j] = x[j] + h * k3[j];
        }
        sys.rhs(tb, tmp, k4);
        for j in 0..n {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

impl Integrator for FixedStep {
    fn integrate_from<S: OdeSystem, E, C: FnMut(f64, &[f64]) -> Result<(), E>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
        mut check: C,
        first_rate: Option<&[f64]>,
    ) -> Result<(), SolverError<E>> {
        let (stages, substep): (usize, Substep<S>) = match self.method {
            FixedMethod::Rk2 => (2, Self::rk2),
            FixedMethod::Rk4 => (4, Self::rk4),
        };
        let n = x.len();
        ensure(&mut self.scratch, (stages + 2) * n);
        let t0 = *t;
        let span = t_end - t0;
        if !(span > 0.0) {
            return Ok(());
        }
        let steps = ((span / self.step) - 1e-9).ceil().max(1.0) as u64;
        let (k, rest) = self.scratch.split_at_mut(stages * n);
        let (tmp, backup) = rest.split_at_mut(n);
        for i in 0..steps {
            let ta = t0 + i as f64 * self.step;
            let tb = if i + 1 == steps {
                t_end
            } else {
                t0 + (i + 1) as f64 * self.step
            };
            backup.copy_from_slice(x);
            match first_rate {
                Some(f) if i == 0 && f.len() == n => k[..n].copy_from_slice(f),
                _ => sys.rhs(ta, x, &mut k[..n]),
            }
            substep(sys, ta, tb, x, k, tmp);
            if let Err(error) = check(tb, x) {
                x.copy_from_slice(backup);
                *t = ta;
                return Err(SolverError::Rejected { error, time: ta });
            }
            *t = tb;
        }
        *t = t_end;
        Ok(())
    }
}

// Dormand-Prince 5(4) tableau (Hairer, Norsett, Wanner, Solving ODEs I, Table 5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order minus 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// Adaptive Dormand-Prince 5(4) with the usual error norm
/// `sqrt(mean((e_i / (atol + rtol max(|x_i|, |x_new_i|)))^2)) <= 1`. The last step of a call
/// is clipped to `t_end`; the step size proposal is kept across calls.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DormandPrince {
    pub rtol: f64,
    pub atol: f64,
    /// Largest step, s.
    pub max_step: f64,
    /// Next step to try, s (0 = choose `max_step / 10`).
    pub next_step: f64,
    /// Accepted and rejected step counts (diagnostics).
    pub accepted: u64,
    pub rejected: u64,
    #[serde(skip)]
    scratch: Vec<f64>,
}

impl DormandPrince {
    pub fn new(rtol: f64, atol: f64, max_step: f64) -> Self {
        Self {
            rtol,
            atol,
            max_step,
            next_step: 0.0,
            accepted: 0,
            rejected: 0,
            scratch: Vec::new(),
        }
    }
}

impl Integrator for DormandPrince {
    fn integrate_from<S: OdeSystem, E, C: FnMut(f64, &[f64]) -> Result<(), E>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
        mut check: C,
        first_rate: Option<&[f64]>,
    ) -> Result<(), SolverError<E>> {
        let n = x.len();
        ensure(&mut self.scratch, 9 * n);
        if !(t_end > *t) {
            return Ok(());
        }
        let (k1, rest) = self.scratch.split_at_mut(n);
        let (k2, rest) = rest.split_at_mut(n);
        let (k3, rest) = rest.split_at_mut(n);
        let (k4, rest) = rest.split_at_mut(n);
        let (k5, rest) = rest.split_at_mut(n);
        let (k6, rest) = rest.split_at_mut(n);
        let (k7, rest) = rest.split_at_mut(n);
        let (tmp, ynew) = rest.split_at_mut(n);
        let mut h = if self.next_step > 0.0 {
            self.next_step
        } else {
            0.1 * self.max_step
        };
        h = h.min(self.max_step);
        // k1 at the start of every call, not the last call's k7: the inputs may have changed.
        match first_rate {
            Some(f) if f.len() == n => k1.copy_from_slice(f),
            _ => sys.rhs(*t, x, k1),
        }
        loop {
            if !k1.iter().all(|v| v.is_finite()) {
                return Err(SolverError::NonFinite { time: *t });
            }
            let remaining = t_end - *t;
            if remaining <= 1e-12 * t_end.abs().max(1.0) {
                *t = t_end;
                return Ok(());
            }
            let last = h >= remaining;
            let hs = if last { remaining } else { h };
            let ta = *t;
            for j in 0..n {
                tmp[j] = x[j] + hs * A21 * k1[j];
            }
            sys.rhs(ta + C2 * hs, tmp, k2);
            for j in 0..n {
                tmp[j] = x[j] + hs * (A31 * k1[j] + A32 * k2[j]);
            }
            sys.rhs(ta + C3 * hs, tmp, k3);
            for j in 0..n {
                tmp[j] = x[j] + hs * (A41 * k1[j] + A42 * k2[j] + A43 * k3[j]);
            }
            sys.rhs(ta + C4 * hs, tmp, k4);
            for j in 0..n {
                tmp[j] = x[j] + hs * (A51 * k1[j] + A52 * k2[j] + A53 * k3[j] + A54 * k4[j]);
            }
            sys.rhs(ta + C5 * hs, tmp, k5);
            for j in 0..n {
                tmp[j] = x[j]
                    + hs * (A61 * k1[j] + A62 * k2[j] + A63 * k3[j] + A64 * k4[j] + A65 * k5[j]);
            }
            let tb = if last { t_end } else { ta + hs };
            sys.rhs(tb, tmp, k6);
            for j in 0..n {
                ynew[j] =
                    x[j] + hs * (B1 * k1[j] + B3 * k3[j] + B4 * k4[j] + B5 * k5[j] + B6 * k6[j]);
            }
            sys.rhs(tb, ynew, k7);
            let mut acc = 0.0;
            for j in 0..n {
                let e = hs
                    * (E1 * k1[j] + E3 * k3[j] + E4 * k4[j] + E5 * k5[j] + E6 * k6[j] + E7 * k7[j]);
                let sc = self.atol + self.rtol * x[j].abs().max(ynew[j].abs());
                acc += (e / sc) * (e / sc);
            }
            let err = (acc / n.max(1) as f64).sqrt();
            let err_ok = err.is_finite() && err <= 1.0;
            let factor = if err.is_finite() {
                if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                }
            } else {
                0.2
            };
            if err_ok {
                if let Err(error) = check(tb, ynew) {
                    return Err(SolverError::Rejected { error, time: ta });
                }
                x.copy_from_slice(ynew);
                k1.copy_from_slice(k7);
                *t = tb;
                self.accepted += 1;
                // A step clipped to t_end says nothing about the step the dynamics allow.
                if !last || factor < 1.0 {
                    h = (hs * factor).min(self.max_step);
                }
                self.next_step = h;
                if last {
                    return Ok(());
                }
            } else {
                self.rejected += 1;
                h = hs * factor.min(1.0);
                if h < 1e-14 * ta.abs().max(1.0) {
                    return Err(SolverError::StepTooSmall { time: ta });
                }
            }
        }
    }
}
