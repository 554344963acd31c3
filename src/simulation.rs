//! The vehicle driven by the built-in programs: plain Rust, no FMI types.
//!
//! Every internal step on the fixed grid `t0 + k h` (h = `solver.step`) the program
//! (steering, speed control, road) is evaluated, added to the external inputs, the vehicle
//! advances one step, and the monitors take a sample. The built-in signals and the
//! monitors therefore live on the internal grid and do not depend on the communication
//! step; a communication point off the grid only inserts one extra sample.

use manoeuvre::{Feedback, Program, ProgramParams, Sample, SpeedPlant};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;
use vehicle::{idx, Inputs, Motion, Params, SimError, ValidParams, Vehicle};

#[derive(Clone, Serialize, Deserialize)]
pub struct Simulation {
    /// The vehicle's parameters as the importer and the setup leave them; the vehicle is
    /// built from them by `initialise`.
    pub params: Params,
    /// The vehicle built by the last `initialise` (before the first one: the default
    /// parameters' vehicle at rest, which no FMI call integrates or reads).
    pub vehicle: Vehicle,
    /// What the importer sets; the program's commands are added to these.
    pub external: Inputs,
    /// Built-in programs' parameters (FMI parameters).
    pub program_params: ProgramParams,
    /// Programs' running state and monitors (built at initialisation).
    pub program: Program,
    /// Start of the internal grid and the index of the last grid point reached.
    grid_start: f64,
    grid_index: u64,
    /// The time of the last communication point, exactly as the importer computed it. The
    /// vehicle's own time is this or a grid point less than `1e-9 solver.step` from it
    /// (see `advance_to`), so the two clocks never drift apart.
    clock: f64,
    /// Model Exchange: what the last completed integrator step or event left (None in
    /// Co-Simulation, where the vehicle integrates itself).
    pub exchange: Option<Exchange>,
}

/// Model Exchange: the importer's integrator moves the vehicle's 40 states; the programs'
/// own states (speed-error integral, distance travelled, the fishhook's roll-rate dwell) and
/// the monitors are discrete and advance at each completed integrator step and event, as
/// they do at each internal step in Co-Simulation (forward Euler with the feedback at the
/// start of the step).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Exchange {
    /// Time and program feedback (u, roll rate) at the last completed step or event.
    last_t: f64,
    last_u: f64,
    last_roll_rate: f64,
    /// Motion there, for the validity limits' mean accelerations.
    motion: Motion,
}

/// The finest time resolution the model needs, as a fraction of `solver.step`: a double
/// resolves `solver.step / 1e6` up to |t| = 1e-6 solver.step / 2^-52 (4.5e6 s at 1 ms).
/// Beyond that the internal grid `t0 + k h` and the monitors' crossing times lose digits,
/// and far beyond it `t + h == t`: the time stops.
const TIME_RESOLUTION: f64 = 1e-6;

/// Why the simulation could not be initialised.
#[derive(Debug)]
pub enum InitError {
    /// One message per bad parameter of the vehicle or the programs.
    Parameters(Vec<String>),
    /// Anything else (no static equilibrium, a start time beyond the model's limit).
    Failed(String),
}

/// The default parameters' vehicle at rest, built once per process (a static solve).
fn default_vehicle() -> &'static Vehicle {
    static DEFAULT: OnceLock<Vehicle> = OnceLock::new();
    DEFAULT.get_or_init(|| {
        let p = ValidParams::new(Params::default()).expect("the default parameters are valid");
        Vehicle::new(p, Inputs::default(), 0.0).expect("the default vehicle is balanced")
    })
}

impl Simulation {
    pub fn new() -> Self {
        Self {
            params: Params::default(),
            vehicle: default_vehicle().clone(),
            external: Inputs::default(),
            program_params: ProgramParams::default(),
            program: Program::default(),
            grid_start: 0.0,
            grid_index: 0,
            clock: 0.0,
            exchange: None,
        }
    }

    /// The largest |time| the model runs to with its internal step (see `TIME_RESOLUTION`).
    pub fn time_limit(&self) -> f64 {
        self.params.solver.step * TIME_RESOLUTION / f64::EPSILON
    }

    /// Why time `t` is one the model cannot run to (non-finite or beyond [`Self::time_limit`]),
    /// as the end of a sentence naming it; None if it can.
    pub fn beyond_time_limit(&self, t: f64) -> Option<String> {
        let limit = self.time_limit();
        (!t.is_finite() || t.abs() > limit).then(|| {
            format!(
                "is beyond the model's time limit {limit:e} s (|t| <= 1e-6 solver.step / 2^-52, where a double still resolves 1e-6 of an internal step)"
            )
        })
    }

    /// Whether a restored simulation can continue: the vehicle's own check, then the
    /// clocks and the grid, and once initialised the programs' parameters and that the
    /// vehicle is built from the parameters. (The caller checks that inputs, programs and
    /// monitors hold finite numbers.)
    pub fn check_restored(&self, initialised: bool) -> Result<(), String> {
        self.vehicle.check_restored()?;
        let t = self.vehicle.time();
        let h = self.vehicle.params().solver.step;
        for (name, x) in [("clock", self.clock), ("grid start", self.grid_start)] {
            if !x.is_finite() {
                return Err(format!("{name} {x} is not finite"));
            }
        }
        let limit = self.time_limit();
        if self.clock.abs() > limit {
            return Err(format!(
                "time {} s is beyond the model's time limit {limit:e} s",
                self.clock
            ));
        }
        if (self.clock - t).abs() > 2e-9 * h {
            return Err(format!(
                "clock {} s and vehicle time {t} s differ by more than 1e-9 solver.step",
                self.clock
            ));
        }
        let grid = self.grid_start + self.grid_index as f64 * h;
        if !(grid <= t + 1e-9 * h && t < grid + h) {
            return Err(format!(
                "grid point {} ({} + {} x {h}) does not hold the vehicle time {t}",
                grid, self.grid_start, self.grid_index
            ));
        }
        if initialised {
            let problems = self.program_params.validate();
            if !problems.is_empty() {
                return Err(problems.join("; "));
            }
            if *self.vehicle.params() != self.params {
                return Err("the vehicle is not built from the parameters".into());
            }
        }
        Ok(())
    }

    /// Validates the parameters of the vehicle and the programs (once), builds the vehicle
    /// at its static equilibrium at the initial speed, resets the programs and primes the
    /// monitors. On error nothing changes.
    pub fn initialise(&mut self, t0: f64) -> Result<(), InitError> {
        let vehicle = ValidParams::new(self.params.clone());
        let mut problems = vehicle.as_ref().err().cloned().unwrap_or_default();
        problems.extend(self.program_params.validate());
        let vehicle = match vehicle {
            Ok(v) if problems.is_empty() => v,
            _ => return Err(InitError::Parameters(problems)),
        };
        if let Some(why) = self.beyond_time_limit(t0) {
            return Err(InitError::Failed(format!("start time {t0} s {why}")));
        }
        self.vehicle =
            Vehicle::new(vehicle, self.external.clone(), t0).map_err(InitError::Failed)?;
        self.program = Program::start(
            self.program_params.clone(),
            self.vehicle.params().initial_speed,
        );
        self.grid_start = t0;
        self.grid_index = 0;
        self.clock = t0;
        // Outputs at a communication point show the inputs in force there.
        self.apply_commands(t0);
        self.vehicle.refresh_outputs();
        let s = self.sample();
        self.program.observe(&s);
        Ok(())
    }

    fn plant(&self) -> SpeedPlant {
        let p = self.vehicle.params();
        SpeedPlant {
            mass: p.vehicle.mass,
            radius: [p.wheel[0].rolling_radius, p.wheel[1].rolling_radius],
            front_load_share: 1.0 - p.vehicle.cg_to_front / p.vehicle.wheelbase,
        }
    }

    /// The programs' feedback, read from the state (the outputs `u` and `roll_rate` are
    /// these states), so it is current also before the outputs are refreshed.
    fn feedback(&self) -> Feedback {
        let x = |k: usize| self.vehicle.state().get(k).copied().unwrap_or(f64::NAN);
        Feedback {
            u: x(idx::U),
            roll_rate: x(idx::P),
        }
    }

    /// The vehicle's inputs from time `t` on: external plus program.
    fn apply_commands(&mut self, t: f64) {
        let fb = self.feedback();
        let plant = self.plant();
        let wheelbase = self.vehicle.params().vehicle.wheelbase;
        let c = self.program.commands(t, fb, &plant, wheelbase);
        let e = &self.external;
        let inp = &mut self.vehicle.inputs;
        inp.clone_from(e);
        inp.steering_wheel_angle += c.steering_wheel_angle;
        for k in 0..4 {
            inp.drive_torque[k] += c.drive_torque[k];
            inp.brake_torque[k] += c.brake_torque[k];
            inp.road_height[k] += c.road_height[k];
            inp.road_height_rate[k] += c.road_height_rate[k];
        }
    }

    fn sample(&self) -> Sample {
        let o = &self.vehicle.out;
        Sample {
            t: self.vehicle.time(),
            ltr: o.ltr,
            eta_max: o.eta_max,
            roll: o.roll,
            ay: o.ay,
            sideslip: o.beta,
            yaw_rate: o.yaw_rate,
            steering_wheel_angle: self.vehicle.inputs.steering_wheel_angle,
            speed: o.speed,
            gap: o.contact_gap,
            x: o.x,
            y: o.y,
            heading: o.heading,
            axle_slip_angle: o.axle_slip_angle,
        }
    }

    /// Advance to `t_end` through the internal grid. On error the vehicle keeps the last
    /// good state and time.
    ///
    /// After each internal step the programs set the inputs in force from the new grid
    /// point on and the outputs are evaluated with them, so a grid sample shows what a
    /// communication point there shows; that evaluation is also the next step's first
    /// stage (the vehicle reuses it while state, inputs and parameters are unchanged), and
    /// a communication point costs no extra evaluation.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        let h = self.vehicle.params().solver.step;
        // Grid points closer than this to t_end count as t_end (importers accumulate t += h).
        let eps = 1e-9 * h;
        // The importer may have changed the external inputs since the last call. After this,
        // the inputs are set once per step, at its end (evaluating the programs again at the
        // same time and state would give the same commands).
        self.apply_commands(self.vehicle.time());
        loop {
            let t = self.vehicle.time();
            if t >= t_end - eps {
                // Outputs at the communication point show the inputs in force there.
                self.vehicle.refresh_outputs();
                // The importer's time, exactly: a step shorter than eps moves the clock
                // only, and the vehicle follows once the clock is eps ahead of it.
                self.clock = t_end;
                return Ok(());
            }
            let next_grid = self.grid_start + (self.grid_index + 1) as f64 * h;
            let (t_next, on_grid) = if next_grid <= t_end + eps {
                (next_grid, true)
            } else {
                (t_end, false)
            };
            let fb = self.feedback();
            if let Err(e) = self.vehicle.integrate_to(t_next) {
                self.vehicle.refresh_outputs();
                self.clock = self.vehicle.time();
                return Err(e);
            }
            self.program.advance(t, t_next - t, fb);
            if on_grid {
                self.grid_index += 1;
            }
            self.apply_commands(self.vehicle.time());
            self.vehicle.refresh_outputs();
            let s = self.sample();
            self.program.observe(&s);
        }
    }

    /// The time of the last communication point (the importer's).
    pub fn time(&self) -> f64 {
        self.clock
    }

    // ---- Model Exchange ----

    /// From the initial state on, the importer integrates (see [`Exchange`]).
    pub fn start_exchange(&mut self) {
        let fb = self.feedback();
        self.exchange = Some(Exchange {
            last_t: self.vehicle.time(),
            last_u: fb.u,
            last_roll_rate: fb.roll_rate,
            motion: self.vehicle.motion(),
        });
    }

    /// The importer's time; the grid index follows so a saved state passes its checks.
    pub fn set_time(&mut self, t: f64) {
        self.vehicle.set_time(t);
        self.clock = t;
        let h = self.vehicle.params().solver.step;
        if t >= self.grid_start {
            let mut k = ((t - self.grid_start) / h).floor() as u64;
            while k > 0 && self.grid_start + k as f64 * h > t {
                k -= 1;
            }
            while self.grid_start + (k + 1) as f64 * h <= t {
                k += 1;
            }
            self.grid_index = k;
        }
    }

    /// Outputs and the state derivative at the current time, state and inputs, with the
    /// programs' commands there. The programs' own states do not move (the fishhook's dwell
    /// is decided at completed steps), so trial points of an integrator leave no trace.
    pub fn refresh(&mut self) {
        let keep = self.program.steering_state.clone();
        self.apply_commands(self.vehicle.time());
        self.program.steering_state = keep;
        self.vehicle.refresh_outputs();
    }

    /// A completed integrator step or an event at the current time and state: the validity
    /// limits (as after each internal step in Co-Simulation), then the programs advance over
    /// the step, their commands are taken, and the monitors sample. On error nothing moved.
    pub fn exchange_step(&mut self) -> Result<(), SimError> {
        let Some(ex) = self.exchange.as_ref() else {
            return Ok(());
        };
        let t = self.vehicle.time();
        let (t0, fb0) = (
            ex.last_t,
            Feedback {
                u: ex.last_u,
                roll_rate: ex.last_roll_rate,
            },
        );
        let mut motion = ex.motion;
        self.vehicle.check_limits(&mut motion)?;
        if t > t0 {
            self.program.advance(t0, t - t0, fb0);
        }
        self.apply_commands(t);
        self.vehicle.refresh_outputs();
        let s = self.sample();
        self.program.observe(&s);
        let fb = self.feedback();
        self.exchange = Some(Exchange {
            last_t: t,
            last_u: fb.u,
            last_roll_rate: fb.roll_rate,
            motion,
        });
        Ok(())
    }
}

impl Default for Simulation {
    fn default() -> Self {
        Self::new()
    }
}
