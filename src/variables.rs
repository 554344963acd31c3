//! The variable table: the only place an FMI variable of Chassis.fmu is declared.
//!
//! One row per variable: fixed value reference, structured name, unit, range, description
//! and accessor. The get/set dispatch, the settability rules, `modelDescription.xml`, the
//! GUID and `docs/variables.md` are all generated from it (crate `fmi2`); start values are
//! the model's defaults, read through the getters. Value references are grouped by
//! subsystem and never renumbered:
//!
//! | range | group |
//! | --- | --- |
//! | 0 | time |
//! | 1-99 | vehicle (50-59: preset, vehicle file, inertia estimate; `preset_glue`) |
//! | 100-199 | body inertia |
//! | 200-299 | steering |
//! | 300-399 | aerodynamics |
//! | 400-499 | solver, brake |
//! | 1000-1499, 1500-1999 | suspension front, rear |
//! | 2000-2499, 2500-2999 | tyre and wheel front, rear |
//! | 3000-3099 | per-wheel parameters |
//! | 5000-5099 | calculated parameters (`preset_glue`) |
//! | 10000-10999 | inputs |
//! | 20000-20999 | vehicle outputs |
//! | 21000-21999 | per-corner outputs |
//! | 22000-22999 | per-axle outputs |
//! | 30000-30039, 30100-30139 | continuous states and their derivatives (`exchange`) |
//! | 90000- | test-only variables |
//!
//! Signs and axes are ISO 8855 (x forward, y left, z up; positive roll = right side down,
//! positive pitch = nose down, positive yaw and steer = to the left); the vehicle crate
//! states each quantity's convention where it is defined.

use crate::model::Chassis;
use fmi2::variable::{Accessor, Causality, EnumType, Initial, Variability, Variable};
use manoeuvre::{RoadKind, SpeedMode, SteeringKind};
use tyre::{LawKind, Surface};
use vehicle::{SolverKind, SpringKind, SuspensionKind};

type M = Chassis;
type GetR = fn(&M) -> f64;
type SetR = fn(&mut M, f64) -> Result<(), String>;
type GetI = fn(&M) -> i32;
type SetI = fn(&mut M, i32) -> Result<(), String>;

/// The default display unit of an SI unit, so that importers show degrees, km/h and bar.
fn display_for(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "m/s" => Some("km/h"),
        "Pa" => Some("bar"),
        "rad/N" => Some("deg/kN"),
        "rad.s2/m" => Some("deg/g"),
        _ => None,
    }
}

fn unit_of(unit: &'static str) -> Option<&'static str> {
    (!unit.is_empty()).then_some(unit)
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn real(
    vr: u32,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    unit: &'static str,
    range: (Option<f64>, Option<f64>),
    description: &'static str,
    get: GetR,
    set: Option<SetR>,
) -> Variable<M> {
    Variable {
        vr,
        name,
        causality,
        variability,
        initial,
        unit: unit_of(unit),
        display_unit: display_for(unit),
        min: range.0,
        max: range.1,
        description,
        accessor: Accessor::Real { get, set },
    }
}

/// A fixed Real parameter with a range.
#[allow(clippy::too_many_arguments)]
fn par(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &'static str,
    get: GetR,
    set: SetR,
) -> Variable<M> {
    real(
        vr,
        name,
        Causality::Parameter,
        Variability::Fixed,
        Some(Initial::Exact),
        unit,
        (Some(min), Some(max)),
        description,
        get,
        Some(set),
    )
}

/// A continuous Real input with a range.
#[allow(clippy::too_many_arguments)]
fn input(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &'static str,
    get: GetR,
    set: SetR,
) -> Variable<M> {
    real(
        vr,
        name,
        Causality::Input,
        Variability::Continuous,
        None,
        unit,
        (Some(min), Some(max)),
        description,
        get,
        Some(set),
    )
}

/// A continuous Real output.
fn out(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    get: GetR,
) -> Variable<M> {
    real(
        vr,
        name,
        Causality::Output,
        Variability::Continuous,
        Some(Initial::Calculated),
        unit,
        (None, None),
        description,
        get,
        None,
    )
}

/// A fixed parameter without unit or range (Enumeration, String, Boolean).
pub(crate) fn fixed_param(
    vr: u32,
    name: &'static str,
    description: &'static str,
    accessor: Accessor<M>,
) -> Variable<M> {
    Variable {
        vr,
        name,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description,
        accessor,
    }
}

fn enum_par(
    vr: u32,
    name: &'static str,
    ty: &'static EnumType,
    description: &'static str,
    get: GetI,
    set: SetI,
) -> Variable<M> {
    fixed_param(
        vr,
        name,
        description,
        Accessor::Enumeration {
            ty,
            get,
            set: Some(set),
        },
    )
}

/// Reads and writes a vehicle parameter `m.sim.vehicle.params.<path>`.
macro_rules! p {
    ($vr:expr, $name:expr, $unit:expr, $min:expr, $max:expr, $desc:expr, $($f:tt)+) => {
        par($vr, $name, $unit, $min, $max, $desc, |m| m.sim.vehicle.params.$($f)+, |m, v| {
            m.sim.vehicle.params.$($f)+ = v;
            Ok(())
        })
    };
}

/// A vehicle input `m.sim.external.<path>`.
macro_rules! i {
    ($vr:expr, $name:expr, $unit:expr, $min:expr, $max:expr, $desc:expr, $($f:tt)+) => {
        input($vr, $name, $unit, $min, $max, $desc, |m| m.sim.external.$($f)+, |m, v| {
            m.sim.external.$($f)+ = v;
            Ok(())
        })
    };
}

/// A vehicle output `m.sim.vehicle.out.<path>`.
macro_rules! o {
    ($vr:expr, $name:expr, $unit:expr, $desc:expr, $($f:tt)+) => {
        out($vr, $name, $unit, $desc, |m| m.sim.vehicle.out.$($f)+)
    };
}

/// An Enumeration parameter backed by a Rust enum with 1-based discriminants.
macro_rules! e {
    ($vr:expr, $name:expr, $ty:expr, $conv:ident, $desc:expr, $($f:tt)+) => {
        enum_par($vr, $name, $ty, $desc, |m| m.sim.vehicle.params.$($f)+ as i32, |m, v| {
            m.sim.vehicle.params.$($f)+ = $conv(v)?;
            Ok(())
        })
    };
}

/// A parameter of the built-in programs `m.sim.program_params.<path>`.
macro_rules! pp {
    ($vr:expr, $name:expr, $unit:expr, $min:expr, $max:expr, $desc:expr, $($f:tt)+) => {
        par($vr, $name, $unit, $min, $max, $desc, |m| m.sim.program_params.$($f)+, |m, v| {
            m.sim.program_params.$($f)+ = v;
            Ok(())
        })
    };
}

/// An Integer parameter of the built-in programs.
macro_rules! ipp {
    ($vr:expr, $name:expr, $min:expr, $max:expr, $desc:expr, $($f:tt)+) => {
        Variable {
            vr: $vr,
            name: $name,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            min: Some($min as f64),
            max: Some($max as f64),
            description: $desc,
            accessor: Accessor::Integer {
                get: |m| m.sim.program_params.$($f)+,
                set: Some(|m, v| {
                    m.sim.program_params.$($f)+ = v;
                    Ok(())
                }),
            },
        }
    };
}

/// A monitor output `m.sim.program.monitors.<path>`.
macro_rules! mon {
    ($vr:expr, $name:expr, $unit:expr, $desc:expr, $($f:tt)+) => {
        out($vr, $name, $unit, $desc, |m| m.sim.program.monitors.$($f)+)
    };
}

/// A calculated parameter: the time of FMVSS 126 criterion `k` (`SwdTiming::criteria_times`).
fn swd_time(vr: u32, name: &'static str, description: &'static str, k: usize) -> Variable<M> {
    let get: GetR = match k {
        0 => |m| swd_times(m)[0],
        1 => |m| swd_times(m)[1],
        _ => |m| swd_times(m)[2],
    };
    real(
        vr,
        name,
        Causality::CalculatedParameter,
        Variability::Fixed,
        Some(Initial::Calculated),
        "s",
        (None, None),
        description,
        get,
        None,
    )
}

fn swd_times(m: &M) -> [f64; 3] {
    manoeuvre::SwdTiming::of(&m.sim.program_params.steering)
        .map_or([-1.0; 3], |w| w.criteria_times())
}

/// The seven rows of a set of monitor peaks `m.sim.program.monitors.<field>: Peaks`.
macro_rules! peak_rows {
    ([$l0:expr, $l1:expr, $e:expr, $r:expr, $a:expr, $b:expr, $y:expr], $pre:literal, $max:literal, $when:literal, $f:ident) => {
        [
            mon!(
                $l0,
                concat!($pre, "front.maxAbsLTR"),
                "",
                concat!($max, " of |LTR|, front axle", $when),
                $f.abs_ltr[0]
            ),
            mon!(
                $l1,
                concat!($pre, "rear.maxAbsLTR"),
                "",
                concat!($max, " of |LTR|, rear axle", $when),
                $f.abs_ltr[1]
            ),
            mon!(
                $e,
                concat!($pre, "maxEta"),
                "",
                concat!($max, " of the friction utilisation eta_max", $when),
                $f.eta
            ),
            mon!(
                $r,
                concat!($pre, "maxAbsRoll"),
                "rad",
                concat!($max, " of |roll|", $when),
                $f.abs_roll
            ),
            mon!(
                $a,
                concat!($pre, "maxAbsAy"),
                "m/s2",
                concat!($max, " of |a_y|", $when),
                $f.abs_ay
            ),
            mon!(
                $b,
                concat!($pre, "maxAbsSideslip"),
                "rad",
                concat!($max, " of |body slip angle|", $when),
                $f.abs_sideslip
            ),
            mon!(
                $y,
                concat!($pre, "maxAbsYawRate"),
                "rad/s",
                concat!($max, " of |yaw rate|", $when),
                $f.abs_yaw_rate
            ),
        ]
    };
}

/// The four rows of the vehicle's state at a monitor event (0 until the event; its time is
/// `monitor.time...`), `m.sim.program.monitors.<field>: Option<EventState>`.
macro_rules! event {
    ($vr:expr, $ev:literal, $what:literal, $f:ident) => {
        [
            event!(@row $vr, $ev, "ay", "m/s2", "Lateral acceleration", $what, $f, ay),
            event!(@row $vr + 1, $ev, "steeringWheelAngle", "rad", "Steering-wheel angle", $what, $f, steering_wheel_angle),
            event!(@row $vr + 2, $ev, "speed", "m/s", "Horizontal speed", $what, $f, speed),
            event!(@row $vr + 3, $ev, "roll", "rad", "Roll angle", $what, $f, roll),
        ]
    };
    (@row $vr:expr, $ev:literal, $q:literal, $unit:literal, $quantity:literal, $what:literal, $f:ident, $field:ident) => {
        out($vr, concat!("monitor.", $ev, ".", $q), $unit, concat!($quantity, " at ", $what, " (0 until then)"), |m| {
            m.sim.program.monitors.$f.map_or(0.0, |e| e.$field)
        })
    };
}

pub static STEERING_KIND: EnumType = EnumType {
    name: "SteeringProgram",
    description: "Built-in steering-wheel program",
    items: &[
        (1, "external", "none: the steering input only"),
        (
            2,
            "step",
            "ramp at manoeuvre.rate to manoeuvre.amplitude, hold",
        ),
        (
            3,
            "ramp",
            "steady ramp at manoeuvre.rate to manoeuvre.amplitude, hold (steady-state handling)",
        ),
        (
            4,
            "jTurn",
            "exponential rise with time constant manoeuvre.tau (truck eq 2.18)",
        ),
        (
            5,
            "fishhook",
            "NHTSA fishhook: +A, dwell, -A, hold, back to zero at manoeuvre.rate",
        ),
        (
            6,
            "sineWithDwell",
            "FMVSS 126 sine with dwell at the second peak",
        ),
        (7, "sineSweep", "sine with linearly rising frequency"),
    ],
};
pub static SPEED_MODE: EnumType = EnumType {
    name: "SpeedMode",
    description: "Speed control through wheel torques",
    items: &[
        (1, "external", "torques from the inputs only"),
        (2, "hold", "PI control at the initial speed"),
        (
            3,
            "releaseAtStart",
            "hold until the manoeuvre starts, then release the throttle",
        ),
        (
            4,
            "procedure",
            "as the built-in program's test procedure drives it: fishhook, sineWithDwell and jTurn releaseAtStart (coast through the steering), step, ramp and sineSweep hold, external with no program",
        ),
    ],
};
pub static ROAD_PROFILE: EnumType = EnumType {
    name: "RoadProfile",
    description: "Built-in road profile (added to the road height inputs)",
    items: &[
        (1, "flat", "flat road"),
        (
            2,
            "sine",
            "sine in time, separate left and right amplitudes",
        ),
        (3, "iso8608", "ISO 8608 random road of a class A-H"),
        (4, "bump", "single cosine bump"),
    ],
};
pub static MECHANISM: EnumType = EnumType {
    name: "InstabilityMechanism",
    description: "Which stability threshold was crossed first (truck sec 3)",
    items: &[
        (1, "stable", "no threshold crossed"),
        (2, "rolloverWarning", "|LTR| passed 0.8 first, no lift-off"),
        (3, "wheelLiftOff", "|LTR| passed 0.8 first and reached 1"),
        (4, "sideSlip", "friction utilisation reached 1 first"),
        (5, "combined", "wheel lift-off and friction saturation both"),
        (
            6,
            "spinOut",
            "|body slip angle| passed 20 deg before any wheel lift-off",
        ),
    ],
};

pub static SUSPENSION_KIND: EnumType = EnumType {
    name: "SuspensionKind",
    description: "Suspension architecture of an axle",
    items: &[
        (1, "independent", "one wheel-hop DOF per corner"),
        (2, "solidAxle", "rigid axle: axle heave and axle roll"),
    ],
};
pub static SPRING_KIND: EnumType = EnumType {
    name: "SpringKind",
    description: "Spring characteristic",
    items: &[
        (1, "linear", "F = F0 + k x"),
        (2, "progressive", "stiffness rising with compression"),
        (
            3,
            "table",
            "user table (deflection, force), linear extrapolation",
        ),
        (
            4,
            "air",
            "air spring with pipe air mass (truck eqs 2.5-2.7)",
        ),
    ],
};
pub static TYRE_LAW: EnumType = EnumType {
    name: "TyreLaw",
    description: "Tyre force law",
    items: &[
        (1, "magicFormula", "simple Magic Formula, Hassan eq 8"),
        (2, "burckhardt", "Burckhardt, truck eqs 2.10-2.14"),
        (3, "linear", "linear cornering and slip stiffness"),
        (
            4,
            "mf61",
            "Magic Formula 6.1 from tyre.<axle>.tirFile (5.2 and 6.2 files by version)",
        ),
    ],
};
pub static SURFACE: EnumType = EnumType {
    name: "Surface",
    description: "Road surface (Burckhardt coefficients, truck Table 1)",
    items: &[
        (1, "dryAsphalt", "dry asphalt"),
        (2, "wetGravel", "wet gravel"),
        (3, "ice", "ice"),
    ],
};
pub static SOLVER_KIND: EnumType = EnumType {
    name: "SolverKind",
    description: "Integrator",
    items: &[
        (1, "rk4", "fixed-step Runge-Kutta 4"),
        (2, "dormandPrince", "adaptive Dormand-Prince 5(4)"),
        (3, "rk2", "fixed-step Ralston Runge-Kutta 2 (the default)"),
    ],
};

pub static ENUM_TYPES: &[&EnumType] = &[
    &SUSPENSION_KIND,
    &SPRING_KIND,
    &TYRE_LAW,
    &SURFACE,
    &SOLVER_KIND,
    &STEERING_KIND,
    &SPEED_MODE,
    &ROAD_PROFILE,
    &MECHANISM,
    &crate::preset_glue::VEHICLE_PRESET,
];

fn bad_item(ty: &EnumType, v: i32) -> String {
    let items: Vec<String> = ty
        .items
        .iter()
        .map(|(k, n, _)| format!("{k} = {n}"))
        .collect();
    format!("{v} is not a {} ({})", ty.name, items.join(", "))
}

/// The variant of item value `v` of `ty`, `variants` listed in the order of `ty.items`
/// (values 1, 2, ...; the test below checks that the Rust discriminants agree).
fn decode<T: Copy>(ty: &EnumType, variants: &[T], v: i32) -> Result<T, String> {
    usize::try_from(v - 1)
        .ok()
        .and_then(|k| variants.get(k))
        .copied()
        .ok_or_else(|| bad_item(ty, v))
}

const SUSPENSION_KINDS: [SuspensionKind; 2] =
    [SuspensionKind::Independent, SuspensionKind::SolidAxle];
const SPRING_KINDS: [SpringKind; 4] = [
    SpringKind::Linear,
    SpringKind::Progressive,
    SpringKind::Table,
    SpringKind::Air,
];
const TYRE_LAWS: [LawKind; 4] = [
    LawKind::MagicFormula,
    LawKind::Burckhardt,
    LawKind::Linear,
    LawKind::Mf61,
];
const SOLVER_KINDS: [SolverKind; 3] = [SolverKind::Rk4, SolverKind::DormandPrince, SolverKind::Rk2];
const STEERING_KINDS: [SteeringKind; 7] = [
    SteeringKind::External,
    SteeringKind::Step,
    SteeringKind::Ramp,
    SteeringKind::JTurn,
    SteeringKind::Fishhook,
    SteeringKind::SineWithDwell,
    SteeringKind::SineSweep,
];
const SPEED_MODES: [SpeedMode; 4] = [
    SpeedMode::External,
    SpeedMode::Hold,
    SpeedMode::ReleaseAtStart,
    SpeedMode::Procedure,
];
const ROAD_KINDS: [RoadKind; 4] = [
    RoadKind::Flat,
    RoadKind::Sine,
    RoadKind::Iso8608,
    RoadKind::Bump,
];
const SURFACES: [Surface; 3] = [Surface::DryAsphalt, Surface::WetGravel, Surface::Ice];

fn suspension_kind(v: i32) -> Result<SuspensionKind, String> {
    decode(&SUSPENSION_KIND, &SUSPENSION_KINDS, v)
}

fn spring_kind(v: i32) -> Result<SpringKind, String> {
    decode(&SPRING_KIND, &SPRING_KINDS, v)
}

fn tyre_law(v: i32) -> Result<LawKind, String> {
    decode(&TYRE_LAW, &TYRE_LAWS, v)
}

fn solver_kind(v: i32) -> Result<SolverKind, String> {
    decode(&SOLVER_KIND, &SOLVER_KINDS, v)
}

fn steering_kind(v: i32) -> Result<SteeringKind, String> {
    decode(&STEERING_KIND, &STEERING_KINDS, v)
}

fn speed_mode(v: i32) -> Result<SpeedMode, String> {
    decode(&SPEED_MODE, &SPEED_MODES, v)
}

fn road_kind(v: i32) -> Result<RoadKind, String> {
    decode(&ROAD_PROFILE, &ROAD_KINDS, v)
}

/// `Surface` has no discriminants of its own (crate tyre); its FMI value is its position + 1.
fn surface_code(s: Surface) -> i32 {
    SURFACES
        .iter()
        .position(|x| *x == s)
        .map_or(0, |k| k as i32 + 1)
}

fn surface(v: i32) -> Result<Surface, String> {
    decode(&SURFACE, &SURFACES, v)
}

/// Suspension parameters of axle `$i` named `$ax`, value references from `$b`.
#[rustfmt::skip]
macro_rules! suspension {
    ($i:tt, $ax:literal, $b:expr) => {
        vec![
            enum_par($b, concat!("susp.", $ax, ".kind"), &SUSPENSION_KIND, "Suspension architecture", |m| m.sim.vehicle.params.susp[$i].kind as i32, |m, v| {
                m.sim.vehicle.params.susp[$i].kind = suspension_kind(v)?;
                Ok(())
            }),
            p!($b + 1, concat!("susp.", $ax, ".track"), "m", 0.3, 4.0, "Track width, contact patch to contact patch", susp[$i].track),
            p!($b + 2, concat!("susp.", $ax, ".unsprungMass"), "kg", 0.0, 2000.0, "Unsprung mass per wheel (solid axle: half the axle mass)", susp[$i].unsprung_mass),
            p!($b + 3, concat!("susp.", $ax, ".axleRollInertia"), "kg.m2", 0.0, 5000.0, "Roll inertia of a solid axle about its centre", susp[$i].axle_roll_inertia),
            p!($b + 4, concat!("susp.", $ax, ".springTrack"), "m", 0.1, 4.0, "Lateral distance of the spring seats of a solid axle", susp[$i].spring_track),
            p!($b + 5, concat!("susp.", $ax, ".rollCentreHeight"), "m", -0.5, 2.0, "Roll-centre height above ground at static ride height (Hac eq 1)", susp[$i].roll_centre_height),
            p!($b + 6, concat!("susp.", $ax, ".antiRollBar"), "N.m/rad", 0.0, 1e7, "Anti-roll bar stiffness referred to body roll", susp[$i].anti_roll_bar),
            p!($b + 7, concat!("susp.", $ax, ".antiPitch"), "", 0.0, 1.0, "Anti-dive (front) or anti-squat (rear) fraction", susp[$i].anti_pitch),
            p!($b + 8, concat!("susp.", $ax, ".camberRollCoeff"), "", -2.0, 2.0, "Camber change per unit body roll of an independent suspension", susp[$i].camber_roll_coeff),
            e!($b + 10, concat!("susp.", $ax, ".spring.kind"), &SPRING_KIND, spring_kind, "Spring characteristic", susp[$i].spring.kind),
            p!($b + 11, concat!("susp.", $ax, ".springRate"), "N/m", 0.0, 1e8, "Spring rate at the static position (independent: wheel rate)", susp[$i].spring.rate),
            p!($b + 12, concat!("susp.", $ax, ".spring.progression"), "m", 1e-3, 10.0, "Progression length of the progressive spring", susp[$i].spring.progression_length),
            p!($b + 13, concat!("susp.", $ax, ".bumpTravel"), "m", 0.0, 1.0, "Free compression travel before the bump stop", susp[$i].spring.bump_travel),
            p!($b + 14, concat!("susp.", $ax, ".reboundTravel"), "m", 0.0, 1.0, "Free extension travel before the rebound stop", susp[$i].spring.rebound_travel),
            p!($b + 15, concat!("susp.", $ax, ".stopRate"), "N/m", 0.0, 1e9, "Stiffness of bump and rebound stops (truck eq 2.4)", susp[$i].spring.stop_rate),
            Variable {
                vr: $b + 16,
                name: concat!("susp.", $ax, ".spring.tablePoints"),
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                unit: None,
                display_unit: None,
                min: Some(2.0),
                max: Some(vehicle::TABLE_POINTS as f64),
                description: "Number of spring table points used",
                accessor: Accessor::Integer {
                    get: |m| m.sim.vehicle.params.susp[$i].spring.table_points as i32,
                    set: Some(|m, v| {
                        m.sim.vehicle.params.susp[$i].spring.table_points = v.max(0) as usize;
                        Ok(())
                    }),
                },
            },
            p!($b + 20, concat!("susp.", $ax, ".spring.tableDeflection[1]"), "m", -1.0, 1.0, "Spring table: deflection of point 1 (compression positive)", susp[$i].spring.table_deflection[0]),
            p!($b + 21, concat!("susp.", $ax, ".spring.tableDeflection[2]"), "m", -1.0, 1.0, "Spring table: deflection of point 2", susp[$i].spring.table_deflection[1]),
            p!($b + 22, concat!("susp.", $ax, ".spring.tableDeflection[3]"), "m", -1.0, 1.0, "Spring table: deflection of point 3", susp[$i].spring.table_deflection[2]),
            p!($b + 23, concat!("susp.", $ax, ".spring.tableDeflection[4]"), "m", -1.0, 1.0, "Spring table: deflection of point 4", susp[$i].spring.table_deflection[3]),
            p!($b + 24, concat!("susp.", $ax, ".spring.tableDeflection[5]"), "m", -1.0, 1.0, "Spring table: deflection of point 5", susp[$i].spring.table_deflection[4]),
            p!($b + 25, concat!("susp.", $ax, ".spring.tableDeflection[6]"), "m", -1.0, 1.0, "Spring table: deflection of point 6", susp[$i].spring.table_deflection[5]),
            p!($b + 26, concat!("susp.", $ax, ".spring.tableDeflection[7]"), "m", -1.0, 1.0, "Spring table: deflection of point 7", susp[$i].spring.table_deflection[6]),
            p!($b + 27, concat!("susp.", $ax, ".spring.tableDeflection[8]"), "m", -1.0, 1.0, "Spring table: deflection of point 8", susp[$i].spring.table_deflection[7]),
            p!($b + 30, concat!("susp.", $ax, ".spring.tableForce[1]"), "N", -1e7, 1e7, "Spring table: force of point 1 (compression positive)", susp[$i].spring.table_force[0]),
            p!($b + 31, concat!("susp.", $ax, ".spring.tableForce[2]"), "N", -1e7, 1e7, "Spring table: force of point 2", susp[$i].spring.table_force[1]),
            p!($b + 32, concat!("susp.", $ax, ".spring.tableForce[3]"), "N", -1e7, 1e7, "Spring table: force of point 3", susp[$i].spring.table_force[2]),
            p!($b + 33, concat!("susp.", $ax, ".spring.tableForce[4]"), "N", -1e7, 1e7, "Spring table: force of point 4", susp[$i].spring.table_force[3]),
            p!($b + 34, concat!("susp.", $ax, ".spring.tableForce[5]"), "N", -1e7, 1e7, "Spring table: force of point 5", susp[$i].spring.table_force[4]),
            p!($b + 35, concat!("susp.", $ax, ".spring.tableForce[6]"), "N", -1e7, 1e7, "Spring table: force of point 6", susp[$i].spring.table_force[5]),
            p!($b + 36, concat!("susp.", $ax, ".spring.tableForce[7]"), "N", -1e7, 1e7, "Spring table: force of point 7", susp[$i].spring.table_force[6]),
            p!($b + 37, concat!("susp.", $ax, ".spring.tableForce[8]"), "N", -1e7, 1e7, "Spring table: force of point 8", susp[$i].spring.table_force[7]),
            p!($b + 40, concat!("susp.", $ax, ".air.area"), "m2", 1e-4, 1.0, "Air spring effective area A_e (truck eq 2.7)", susp[$i].spring.air.area),
            p!($b + 41, concat!("susp.", $ax, ".air.pressure"), "Pa", 1e4, 1e7, "Air spring absolute pressure at design height", susp[$i].spring.air.pressure),
            p!($b + 42, concat!("susp.", $ax, ".air.atmosphericPressure"), "Pa", 1e4, 2e5, "Atmospheric pressure P_a", susp[$i].spring.air.atmospheric_pressure),
            p!($b + 43, concat!("susp.", $ax, ".air.elasticRate"), "N/m", 0.0, 1e8, "Air spring elastic stiffness C_e", susp[$i].spring.air.elastic_rate),
            p!($b + 44, concat!("susp.", $ax, ".air.pipeRate"), "N/m", 0.0, 1e8, "Stiffness coupling bag and pipe air C_v", susp[$i].spring.air.pipe_rate),
            p!($b + 45, concat!("susp.", $ax, ".air.pipeMass"), "kg", 0.0, 1e3, "Equivalent mass of the pipe air M (truck eq 2.6)", susp[$i].spring.air.pipe_mass),
            p!($b + 46, concat!("susp.", $ax, ".air.pipeDamping"), "N.s2/m2", 0.0, 1e8, "Quadratic pipe flow resistance K_m", susp[$i].spring.air.pipe_damping),
            Variable {
                vr: $b + 47,
                name: concat!("susp.", $ax, ".air.levelling"),
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                description: "Levelling valve: pressure set at initialisation to carry the static load at design height",
                accessor: Accessor::Boolean {
                    get: |m| m.sim.vehicle.params.susp[$i].spring.air.levelling,
                    set: Some(|m, v| {
                        m.sim.vehicle.params.susp[$i].spring.air.levelling = v;
                        Ok(())
                    }),
                },
            },
            p!($b + 50, concat!("susp.", $ax, ".damperBump"), "N.s/m", 0.0, 1e7, "Damper coefficient in bump (compression)", susp[$i].damper.bump),
            p!($b + 51, concat!("susp.", $ax, ".damperRebound"), "N.s/m", 0.0, 1e7, "Damper coefficient in rebound (extension)", susp[$i].damper.rebound),
        ]
    };
}

/// Tyre and wheel parameters of axle `$i` named `$ax`, value references from `$b`.
#[rustfmt::skip]
macro_rules! tyre_and_wheel {
    ($i:tt, $ax:literal, $b:expr) => {
        vec![
            e!($b, concat!("tyre.", $ax, ".law"), &TYRE_LAW, tyre_law, "Tyre force law", tyre[$i].law),
            p!($b + 1, concat!("tyre.", $ax, ".vertical.stiffness"), "N/m", 1e3, 1e8, "Radial tyre stiffness (Hassan eq 7)", tyre[$i].vertical.stiffness),
            p!($b + 2, concat!("tyre.", $ax, ".vertical.damping"), "N.s/m", 0.0, 1e6, "Radial tyre damping", tyre[$i].vertical.damping),
            p!($b + 3, concat!("tyre.", $ax, ".relaxation.sigmaKappa"), "m", 1e-3, 10.0, "Longitudinal relaxation length", tyre[$i].relaxation.sigma_kappa),
            p!($b + 4, concat!("tyre.", $ax, ".relaxation.sigmaAlpha"), "m", 1e-3, 10.0, "Lateral relaxation length", tyre[$i].relaxation.sigma_alpha),
            p!($b + 5, concat!("tyre.", $ax, ".lowSpeed.vLow"), "m/s", 1e-3, 20.0, "Speed below which low-speed contact damping fades in", tyre[$i].low_speed.v_low),
            p!($b + 6, concat!("tyre.", $ax, ".lowSpeed.cKappa"), "s/m", 0.0, 10.0, "Low-speed longitudinal damping, slip per slip speed", tyre[$i].low_speed.c_kappa),
            p!($b + 7, concat!("tyre.", $ax, ".lowSpeed.cAlpha"), "s/m", 0.0, 10.0, "Low-speed lateral damping, slip per lateral speed", tyre[$i].low_speed.c_alpha),
            p!($b + 8, concat!("tyre.", $ax, ".rollingResistance"), "", 0.0, 0.5, "Rolling resistance coefficient f_r", tyre[$i].rolling.coefficient),
            p!($b + 9, concat!("tyre.", $ax, ".rollingResistanceSpeed"), "m/s", 1e-4, 10.0, "Circumferential speed over which rolling resistance builds up", tyre[$i].rolling.v_smooth),
            p!($b + 10, concat!("tyre.", $ax, ".linear.corneringStiffness"), "N/rad", 0.0, 1e7, "Linear law: cornering stiffness at nominal load", tyre[$i].linear.cornering_stiffness),
            p!($b + 11, concat!("tyre.", $ax, ".linear.slipStiffness"), "N", 0.0, 1e7, "Linear law: longitudinal slip stiffness at nominal load", tyre[$i].linear.slip_stiffness),
            p!($b + 12, concat!("tyre.", $ax, ".linear.FzNominal"), "N", 1.0, 1e6, "Linear law: nominal load of the stiffnesses", tyre[$i].linear.fz_nominal),
            p!($b + 13, concat!("tyre.", $ax, ".linear.trail"), "m", 0.0, 0.5, "Linear law: pneumatic trail", tyre[$i].linear.trail),
            p!($b + 14, concat!("tyre.", $ax, ".linear.mu"), "", 0.0, 3.0, "Linear law: friction coefficient reported for utilisation", tyre[$i].linear.mu),
            p!($b + 20, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C1"), "", 0.0, 3.0, "Burckhardt dry asphalt C1 (truck Table 1)", tyre[$i].burckhardt.dry_asphalt.c1),
            p!($b + 21, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C2"), "", 0.0, 1e4, "Burckhardt dry asphalt C2", tyre[$i].burckhardt.dry_asphalt.c2),
            p!($b + 22, concat!("tyre.", $ax, ".burckhardt.dryAsphalt.C3"), "", 0.0, 3.0, "Burckhardt dry asphalt C3", tyre[$i].burckhardt.dry_asphalt.c3),
            p!($b + 23, concat!("tyre.", $ax, ".burckhardt.wetGravel.C1"), "", 0.0, 3.0, "Burckhardt wet gravel C1", tyre[$i].burckhardt.wet_gravel.c1),
            p!($b + 24, concat!("tyre.", $ax, ".burckhardt.wetGravel.C2"), "", 0.0, 1e4, "Burckhardt wet gravel C2", tyre[$i].burckhardt.wet_gravel.c2),
            p!($b + 25, concat!("tyre.", $ax, ".burckhardt.wetGravel.C3"), "", 0.0, 3.0, "Burckhardt wet gravel C3", tyre[$i].burckhardt.wet_gravel.c3),
            p!($b + 26, concat!("tyre.", $ax, ".burckhardt.ice.C1"), "", 0.0, 3.0, "Burckhardt ice C1", tyre[$i].burckhardt.ice.c1),
            p!($b + 27, concat!("tyre.", $ax, ".burckhardt.ice.C2"), "", 0.0, 1e4, "Burckhardt ice C2", tyre[$i].burckhardt.ice.c2),
            p!($b + 28, concat!("tyre.", $ax, ".burckhardt.ice.C3"), "", 0.0, 3.0, "Burckhardt ice C3", tyre[$i].burckhardt.ice.c3),
            p!($b + 29, concat!("tyre.", $ax, ".burckhardt.trail"), "m", 0.0, 0.5, "Burckhardt law: pneumatic trail at small slip", tyre[$i].burckhardt.trail),
            p!($b + 40, concat!("tyre.", $ax, ".mf.FNOMIN"), "N", 1.0, 1e6, "MF nominal load F_z0", tyre[$i].mf.FNOMIN),
            p!($b + 41, concat!("tyre.", $ax, ".mf.UNLOADED_RADIUS"), "m", 0.05, 3.0, "MF unloaded radius R_0 (scales the trail)", tyre[$i].mf.UNLOADED_RADIUS),
            p!($b + 42, concat!("tyre.", $ax, ".mf.PCX1"), "", 0.1, 5.0, "MF longitudinal shape factor C_x", tyre[$i].mf.PCX1),
            p!($b + 43, concat!("tyre.", $ax, ".mf.PDX1"), "", 0.0, 5.0, "MF longitudinal friction mu_x at F_z0", tyre[$i].mf.PDX1),
            p!($b + 44, concat!("tyre.", $ax, ".mf.PDX2"), "", -5.0, 5.0, "MF variation of mu_x with load", tyre[$i].mf.PDX2),
            p!($b + 45, concat!("tyre.", $ax, ".mf.PDX3"), "", -100.0, 100.0, "MF variation of mu_x with camber squared", tyre[$i].mf.PDX3),
            p!($b + 46, concat!("tyre.", $ax, ".mf.PEX1"), "", -100.0, 1.0, "MF longitudinal curvature E_x at F_z0", tyre[$i].mf.PEX1),
            p!($b + 47, concat!("tyre.", $ax, ".mf.PEX2"), "", -100.0, 100.0, "MF variation of E_x with load", tyre[$i].mf.PEX2),
            p!($b + 48, concat!("tyre.", $ax, ".mf.PEX3"), "", -100.0, 100.0, "MF variation of E_x with load squared", tyre[$i].mf.PEX3),
            p!($b + 49, concat!("tyre.", $ax, ".mf.PEX4"), "", -1.0, 1.0, "MF E_x asymmetry drive/brake", tyre[$i].mf.PEX4),
            p!($b + 50, concat!("tyre.", $ax, ".mf.PKX1"), "", 0.0, 1000.0, "MF slip stiffness per load K_x/F_z at F_z0", tyre[$i].mf.PKX1),
            p!($b + 51, concat!("tyre.", $ax, ".mf.PKX2"), "", -100.0, 100.0, "MF variation of K_x/F_z with load", tyre[$i].mf.PKX2),
            p!($b + 52, concat!("tyre.", $ax, ".mf.PKX3"), "", -100.0, 100.0, "MF exponential variation of K_x/F_z with load", tyre[$i].mf.PKX3),
            p!($b + 53, concat!("tyre.", $ax, ".mf.PHX1"), "", -1.0, 1.0, "MF horizontal shift S_hx at F_z0", tyre[$i].mf.PHX1),
            p!($b + 54, concat!("tyre.", $ax, ".mf.PHX2"), "", -1.0, 1.0, "MF variation of S_hx with load", tyre[$i].mf.PHX2),
            p!($b + 55, concat!("tyre.", $ax, ".mf.PVX1"), "", -1.0, 1.0, "MF vertical shift S_vx/F_z at F_z0", tyre[$i].mf.PVX1),
            p!($b + 56, concat!("tyre.", $ax, ".mf.PVX2"), "", -1.0, 1.0, "MF variation of S_vx/F_z with load", tyre[$i].mf.PVX2),
            p!($b + 57, concat!("tyre.", $ax, ".mf.PCY1"), "", 0.1, 5.0, "MF lateral shape factor C_y", tyre[$i].mf.PCY1),
            p!($b + 58, concat!("tyre.", $ax, ".mf.PDY1"), "", 0.0, 5.0, "MF lateral friction mu_y at F_z0", tyre[$i].mf.PDY1),
            p!($b + 59, concat!("tyre.", $ax, ".mf.PDY2"), "", -5.0, 5.0, "MF variation of mu_y with load", tyre[$i].mf.PDY2),
            p!($b + 60, concat!("tyre.", $ax, ".mf.PDY3"), "", -100.0, 100.0, "MF variation of mu_y with camber squared", tyre[$i].mf.PDY3),
            p!($b + 61, concat!("tyre.", $ax, ".mf.PEY1"), "", -100.0, 1.0, "MF lateral curvature E_y at F_z0", tyre[$i].mf.PEY1),
            p!($b + 62, concat!("tyre.", $ax, ".mf.PEY2"), "", -100.0, 100.0, "MF variation of E_y with load", tyre[$i].mf.PEY2),
            p!($b + 63, concat!("tyre.", $ax, ".mf.PKY1"), "1/rad", 0.0, 1000.0, "MF maximum cornering stiffness per nominal load", tyre[$i].mf.PKY1),
            p!($b + 64, concat!("tyre.", $ax, ".mf.PKY2"), "", 0.01, 100.0, "MF load of peak cornering stiffness, in F_z0", tyre[$i].mf.PKY2),
            p!($b + 65, concat!("tyre.", $ax, ".mf.PKY3"), "1/rad", -100.0, 100.0, "MF variation of K_y with |camber|", tyre[$i].mf.PKY3),
            p!($b + 66, concat!("tyre.", $ax, ".mf.PHY1"), "rad", -1.0, 1.0, "MF horizontal shift S_hy at F_z0", tyre[$i].mf.PHY1),
            p!($b + 67, concat!("tyre.", $ax, ".mf.PHY2"), "rad", -1.0, 1.0, "MF variation of S_hy with load", tyre[$i].mf.PHY2),
            p!($b + 68, concat!("tyre.", $ax, ".mf.PHY3"), "", -10.0, 10.0, "MF camber thrust as equivalent slip angle", tyre[$i].mf.PHY3),
            p!($b + 69, concat!("tyre.", $ax, ".mf.PVY1"), "", -1.0, 1.0, "MF vertical shift S_vy/F_z at F_z0", tyre[$i].mf.PVY1),
            p!($b + 70, concat!("tyre.", $ax, ".mf.PVY2"), "", -1.0, 1.0, "MF variation of S_vy/F_z with load", tyre[$i].mf.PVY2),
            p!($b + 71, concat!("tyre.", $ax, ".mf.PVY3"), "1/rad", -10.0, 10.0, "MF variation of S_vy/F_z with camber", tyre[$i].mf.PVY3),
            p!($b + 72, concat!("tyre.", $ax, ".mf.PVY4"), "1/rad", -10.0, 10.0, "MF variation of S_vy/F_z with camber and load", tyre[$i].mf.PVY4),
            p!($b + 73, concat!("tyre.", $ax, ".mf.QDZ1"), "", 0.0, 1.0, "MF pneumatic trail at small slip per unloaded radius", tyre[$i].mf.QDZ1),
            p!($b + 74, concat!("tyre.", $ax, ".mf.QDZ2"), "", -10.0, 10.0, "MF variation of the trail with load", tyre[$i].mf.QDZ2),
            p!($b + 75, concat!("tyre.", $ax, ".mf.LMUX"), "", 0.0, 10.0, "MF scale factor of mu_x", tyre[$i].mf.LMUX),
            p!($b + 76, concat!("tyre.", $ax, ".mf.LMUY"), "", 0.0, 10.0, "MF scale factor of mu_y", tyre[$i].mf.LMUY),
            p!($b + 100, concat!("wheel.", $ax, ".inertia"), "kg.m2", 1e-3, 1e3, "Wheel spin inertia J_w (truck eq 2.8)", wheel[$i].inertia),
            p!($b + 101, concat!("wheel.", $ax, ".rollingRadius"), "m", 0.05, 3.0, "Effective rolling radius R_e", wheel[$i].rolling_radius),
            p!($b + 102, concat!("wheel.", $ax, ".unloadedRadius"), "m", 0.05, 3.0, "Unloaded tyre radius", wheel[$i].unloaded_radius),
            p!($b + 110, concat!("steer.", $ax, ".compliance"), "rad/N", 0.0, 1e-4, "Lateral-force steer compliance K_F (Hac eq 18)", steer.compliance[$i]),
        ]
    };
}

/// Inputs of corner `$c` named `$cn`, value references from `$b`.
#[rustfmt::skip]
macro_rules! corner_inputs {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![
            i!($b, concat!("wheel.", $cn, ".driveTorque"), "N.m", -1e5, 1e5, "Drive torque, positive drives forward", drive_torque[$c]),
            i!($b + 1, concat!("wheel.", $cn, ".brakeTorque"), "N.m", 0.0, 1e5, "Brake torque capacity, opposes rotation and holds a stopped wheel", brake_torque[$c]),
            i!($b + 2, concat!("road.", $cn, ".height"), "m", -10.0, 10.0, "Road height under the wheel, positive up", road_height[$c]),
            i!($b + 3, concat!("road.", $cn, ".heightRate"), "m/s", -100.0, 100.0, "Rate of the road height (for tyre damping)", road_height_rate[$c]),
            i!($b + 4, concat!("road.", $cn, ".frictionScale"), "", 0.0, 5.0, "Friction scale at the wheel, 1 = nominal", friction_scale[$c]),
            i!($b + 5, concat!("susp.", $cn, ".damperScale"), "", 0.0, 100.0, "Semi-active damper scale (1 = passive)", damper_scale[$c]),
            i!($b + 6, concat!("susp.", $cn, ".activeForce"), "N", -1e6, 1e6, "Active suspension force, positive pushes body up and wheel down", active_force[$c]),
        ]
    };
}

/// Outputs of corner `$c` named `$cn`, value references from `$b`.
#[rustfmt::skip]
macro_rules! corner_outputs {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![
            o!($b, concat!("tyre.", $cn, ".Fx"), "N", "Tyre longitudinal force (wheel axes)", fx[$c]),
            o!($b + 1, concat!("tyre.", $cn, ".Fy"), "N", "Tyre lateral force (wheel axes)", fy[$c]),
            o!($b + 2, concat!("tyre.", $cn, ".Fz"), "N", "Tyre vertical load", fz[$c]),
            o!($b + 3, concat!("tyre.", $cn, ".Mz"), "N.m", "Tyre aligning moment", mz[$c]),
            o!($b + 4, concat!("tyre.", $cn, ".slipRatio"), "", "Lagged longitudinal slip ratio", slip_ratio[$c]),
            o!($b + 5, concat!("tyre.", $cn, ".slipAngle"), "rad", "Lagged slip angle, positive gives positive Fy", slip_angle[$c]),
            o!($b + 6, concat!("tyre.", $cn, ".contactGap"), "m", "Gap between tyre and road (0 in contact)", contact_gap[$c]),
            o!($b + 7, concat!("tyre.", $cn, ".eta"), "", "Friction utilisation hypot(Fx, Fy)/(mu_peak Fz) (truck eq 2.17)", eta[$c]),
            Variable {
                vr: $b + 8,
                name: concat!("tyre.", $cn, ".liftOff"),
                causality: Causality::Output,
                variability: Variability::Discrete,
                initial: Some(Initial::Calculated),
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                description: "Wheel lifted off the road (Fz = 0)",
                accessor: Accessor::Boolean {
                    get: |m| m.sim.vehicle.out.lift_off[$c],
                    set: None,
                },
            },
            o!($b + 10, concat!("wheel.", $cn, ".omega"), "rad/s", "Wheel spin speed, positive rolling forward", omega[$c]),
            o!($b + 11, concat!("steer.", $cn, ".angle"), "rad", "Road-wheel steer angle after Ackermann and compliance", steer_angle[$c]),
            o!($b + 20, concat!("susp.", $cn, ".travel"), "m", "Suspension travel from static, compression positive", susp_travel[$c]),
            o!($b + 21, concat!("susp.", $cn, ".springForce"), "N", "Spring force incl. preload and stops, compression positive", spring_force[$c]),
            o!($b + 22, concat!("susp.", $cn, ".damperForce"), "N", "Damper force, positive pushes the body up", damper_force[$c]),
            o!($b + 23, concat!("susp.", $cn, ".airPressure"), "Pa", "Absolute air-spring pressure (0 without air spring)", air_pressure[$c]),
            out($b + 40, concat!("wheel.", $cn, ".appliedDriveTorque"), "N.m", "Drive torque the wheel sees: input plus built-in speed control", |m| m.sim.vehicle.inputs.drive_torque[$c]),
            out($b + 41, concat!("wheel.", $cn, ".appliedBrakeTorque"), "N.m", "Brake torque capacity the wheel sees: input plus built-in speed control", |m| m.sim.vehicle.inputs.brake_torque[$c]),
            o!($b + 24, concat!("susp.", $cn, ".jackingForce"), "N", "Jacking force of the links on the body, F_y tan(gamma) (Hac eq 1), positive lifts", jacking_force[$c]),
        ]
    };
}

/// Per-wheel parameters of corner `$c` named `$cn`.
#[rustfmt::skip]
macro_rules! corner_params {
    ($c:tt, $cn:literal, $b:expr) => {
        vec![enum_par(
            $b,
            concat!("tyre.", $cn, ".surface"),
            &SURFACE,
            "Road surface under the wheel (Burckhardt law)",
            |m| surface_code(m.sim.vehicle.params.surface[$c]),
            |m, v| {
                m.sim.vehicle.params.surface[$c] = surface(v)?;
                Ok(())
            },
        )]
    };
}

#[rustfmt::skip]
fn build() -> Vec<Variable<M>> {
    let mut t = vec![
        real(0, "time", Causality::Independent, Variability::Continuous, None, "s", (None, None), "Simulation time", |m| m.sim.time(), None),
        // Vehicle.
        p!(1, "vehicle.mass", "kg", 1.0, 1e6, "Total mass including unsprung masses", vehicle.mass),
        p!(2, "vehicle.cgToFront", "m", 0.0, 20.0, "Distance of the total CG behind the front axle (a)", vehicle.cg_to_front),
        p!(3, "vehicle.wheelbase", "m", 0.5, 20.0, "Wheelbase L", vehicle.wheelbase),
        p!(4, "vehicle.cgHeight", "m", 0.05, 5.0, "Height of the total CG above ground at static ride height", vehicle.cg_height),
        p!(5, "vehicle.gravity", "m/s2", 0.1, 30.0, "Gravitational acceleration", vehicle.gravity),
        p!(6, "vehicle.initialSpeed", "m/s", -100.0, 100.0, "Forward speed at initialisation", initial_speed),
        p!(7, "vehicle.rollLimit", "rad", 0.01, 1.5, "Largest |roll| the model is valid for; beyond it the step is discarded", roll_limit),
        p!(8, "vehicle.pitchLimit", "rad", 0.01, 1.5, "Largest |pitch| the model is valid for; beyond it the step is discarded", pitch_limit),
        p!(9, "vehicle.bodyAccelerationLimit", "m/s2", 1.0, 1e4, "Largest mean sprung-CG acceleration over a solver step; beyond it the step is discarded", body_acceleration_limit),
        p!(10, "vehicle.wheelAccelerationLimit", "m/s2", 1.0, 1e5, "Largest mean wheel-centre vertical acceleration over a solver step; beyond it the step is discarded", wheel_acceleration_limit),
        // Body.
        p!(100, "body.Ixx", "kg.m2", 1.0, 1e7, "Sprung-body roll inertia about its CG", body.ixx),
        p!(101, "body.Iyy", "kg.m2", 1.0, 1e7, "Sprung-body pitch inertia about its CG", body.iyy),
        p!(102, "body.Izz", "kg.m2", 1.0, 1e7, "Sprung-body yaw inertia about its CG", body.izz),
        p!(103, "body.Ixz", "kg.m2", -1e7, 1e7, "Sprung-body product of inertia Ixz", body.ixz),
        // Steering.
        p!(200, "steer.ratio", "", 1.0, 100.0, "Steering ratio, steering-wheel angle / road-wheel angle", steer.ratio),
        p!(201, "steer.ackermann", "", 0.0, 1.0, "Ackermann factor, 0 parallel, 1 full Ackermann", steer.ackermann),
        p!(202, "steer.mechanicalTrail", "m", -0.5, 0.5, "Mechanical (caster) trail", steer.mechanical_trail),
        p!(203, "steer.armLength", "m", 0.01, 1.0, "Steering-arm length, rack force to kingpin moment", steer.arm_length),
        // Aerodynamics.
        p!(300, "aero.airDensity", "kg/m3", 0.0, 5.0, "Air density", aero.air_density),
        p!(301, "aero.Cd", "", 0.0, 5.0, "Drag coefficient", aero.drag_coefficient),
        p!(302, "aero.frontalArea", "m2", 0.0, 50.0, "Frontal area", aero.frontal_area),
        p!(303, "aero.ClFront", "", -10.0, 10.0, "Lift coefficient at the front axle (negative = downforce)", aero.lift_front),
        p!(304, "aero.ClRear", "", -10.0, 10.0, "Lift coefficient at the rear axle", aero.lift_rear),
        p!(305, "aero.Cy", "", 0.0, 10.0, "Side-force coefficient on the frontal area", aero.side_coefficient),
        p!(306, "aero.cpHeight", "m", -5.0, 10.0, "Height of the centre of pressure above ground", aero.cp_height),
        p!(307, "aero.cpForward", "m", -20.0, 20.0, "Centre of pressure ahead of the total CG", aero.cp_forward),
        // Solver and brake.
        e!(400, "solver.kind", &SOLVER_KIND, solver_kind, "Integrator", solver.kind),
        p!(401, "solver.step", "s", 1e-6, 0.01, "Internal step of the fixed-step integrators (rk2, rk4) and grid of the built-in manoeuvres", solver.step),
        p!(402, "solver.rtol", "", 1e-12, 0.1, "Relative tolerance of Dormand-Prince", solver.rtol),
        p!(403, "solver.atol", "", 1e-15, 0.1, "Absolute tolerance of Dormand-Prince", solver.atol),
        p!(404, "solver.maxStep", "s", 1e-6, 0.1, "Largest Dormand-Prince step", solver.max_step),
        p!(410, "brake.holdTimeConstant", "s", 1e-4, 1.0, "Time constant with which a brake that can hold the wheel stops it", brake.hold_time_constant),
        // Built-in steering programs (crate manoeuvre).
        enum_par(500, "manoeuvre.kind", &STEERING_KIND, "Built-in steering-wheel program (added to the steering input)", |m| m.sim.program_params.steering.kind as i32, |m, v| {
            m.sim.program_params.steering.kind = steering_kind(v)?;
            Ok(())
        }),
        pp!(501, "manoeuvre.startTime", "s", 0.0, 1e5, "Time the program starts", steering.start_time),
        pp!(502, "manoeuvre.amplitude", "rad", -20.0, 20.0, "Steering-wheel amplitude, sign = first direction (positive left)", steering.amplitude),
        pp!(503, "manoeuvre.rate", "rad/s", 1e-3, 100.0, "Steering-wheel rate of step, ramp and fishhook (NHTSA 720 deg/s)", steering.rate),
        pp!(504, "manoeuvre.tau", "s", 1e-3, 100.0, "J-turn time constant (truck eq 2.18)", steering.tau),
        pp!(505, "manoeuvre.dwellTime", "s", 0.0, 100.0, "Dwell: fishhook at the first peak, sine-with-dwell at the second (FMVSS 126: 0.5 s)", steering.dwell_time),
        pp!(506, "manoeuvre.rollRateThreshold", "rad/s", 0.0, 10.0, "Fishhook: end the dwell once |roll rate| falls below this (0 = fixed dwell)", steering.roll_rate_threshold),
        pp!(507, "manoeuvre.holdTime", "s", 0.0, 100.0, "Fishhook hold at the second peak", steering.hold_time),
        pp!(508, "manoeuvre.frequency", "Hz", 1e-3, 100.0, "Sine-with-dwell frequency (FMVSS 126: 0.7 Hz)", steering.frequency),
        pp!(509, "manoeuvre.sweepStartFrequency", "Hz", 1e-3, 100.0, "Sine sweep start frequency", steering.sweep_start_frequency),
        pp!(510, "manoeuvre.sweepEndFrequency", "Hz", 1e-3, 100.0, "Sine sweep end frequency", steering.sweep_end_frequency),
        pp!(511, "manoeuvre.sweepDuration", "s", 1e-3, 1e5, "Sine sweep duration", steering.sweep_duration),
        real(512, "manoeuvre.endTime", Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated), "s", (None, None),
             "Time the program and what is watched after it end (step, J-turn: 4 s after the steer; fishhook: 1 s after the return to zero; sine with dwell: 0.5 s after the 1.75 s criterion; sweep: 1 s after; ramp: at the end angle)",
             |m| m.sim.program_params.steering.end_time(), None),
        // Speed control.
        enum_par(600, "speed.mode", &SPEED_MODE, "Speed control through wheel torques (added to the torque inputs)", |m| m.sim.program_params.speed.mode as i32, |m, v| {
            m.sim.program_params.speed.mode = speed_mode(v)?;
            Ok(())
        }),
        pp!(601, "speed.kp", "1/s", 0.0, 100.0, "Speed controller proportional gain (acceleration per speed error)", speed.kp),
        pp!(602, "speed.ki", "1/s2", 0.0, 100.0, "Speed controller integral gain", speed.ki),
        pp!(603, "speed.frontDriveShare", "", 0.0, 1.0, "Share of the drive force on the front axle (0 = rear-wheel drive)", speed.front_drive_share),
        pp!(604, "speed.maxAcceleration", "m/s2", 1e-3, 50.0, "Largest commanded acceleration magnitude", speed.max_acceleration),
        // Road profiles.
        enum_par(650, "road.profile", &ROAD_PROFILE, "Built-in road profile (added to the road height inputs)", |m| m.sim.program_params.road.kind as i32, |m, v| {
            m.sim.program_params.road.kind = road_kind(v)?;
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
        // Inputs.
        i!(10000, "steer.steeringWheelAngle", "rad", -20.0, 20.0, "Steering-wheel angle, positive steers left", steering_wheel_angle),
        i!(10001, "steer.rearAngle", "rad", -1.0, 1.0, "Rear road-wheel steer angle (4WS), positive left", rear_steer_angle),
        i!(10002, "aero.crosswind", "m/s", -100.0, 100.0, "Wind velocity along the vehicle's +y", crosswind),
        // Vehicle outputs.
        o!(20000, "body.ax", "m/s2", "Longitudinal acceleration in body axes", ax),
        o!(20001, "body.ay", "m/s2", "Lateral acceleration dv/dt + u r (truck eq 2.15)", ay),
        o!(20017, "body.az", "m/s2", "Vertical acceleration dw/dt + p v - q u in body axes, positive up", az),
        o!(20002, "body.sideslip", "rad", "Body slip angle atan2(v, u), positive moving left of the heading", beta),
        o!(20003, "body.u", "m/s", "Forward velocity of the sprung-mass CG in body axes", u),
        o!(20004, "body.v", "m/s", "Lateral velocity in body axes", v),
        o!(20005, "body.w", "m/s", "Vertical velocity in body axes", w),
        o!(20006, "body.rollRate", "rad/s", "Roll rate p (body axes)", roll_rate),
        o!(20007, "body.pitchRate", "rad/s", "Pitch rate q (body axes)", pitch_rate),
        o!(20008, "body.yawRate", "rad/s", "Yaw rate r (body axes), positive turning left", yaw_rate),
        o!(20009, "body.roll", "rad", "Roll angle, positive right side down", roll),
        o!(20010, "body.pitch", "rad", "Pitch angle, positive nose down", pitch),
        o!(20011, "body.heave", "m", "Heave of the sprung-mass CG above its static height", heave),
        o!(20012, "body.speed", "m/s", "Horizontal speed of the sprung-mass CG", speed),
        o!(20013, "body.X", "m", "Global X of the sprung-mass CG", x),
        o!(20014, "body.Y", "m", "Global Y of the sprung-mass CG", y),
        o!(20015, "body.Z", "m", "Global Z of the sprung-mass CG", z),
        o!(20016, "body.heading", "rad", "Heading (yaw angle)", heading),
        o!(20100, "steer.rackForce", "N", "Rack force holding the front wheels, positive pushes them left", rack_force),
        o!(20101, "steer.wheelTorque", "N.m", "Steering-wheel torque for an ideal gear", steering_wheel_torque),
        o!(20200, "tyre.etaMax", "", "Largest friction utilisation of the four wheels", eta_max),
        out(20300, "steer.appliedSteeringWheelAngle", "rad", "Steering-wheel angle the vehicle sees: input plus built-in program", |m| m.sim.vehicle.inputs.steering_wheel_angle),
        // Monitors, updated on every internal step (exact whatever the communication step).
        mon!(23013, "monitor.timeSpinOut", "s", "First time |body slip angle| reaches 20 deg (-1: never)", t_spin_out),
        mon!(23006, "monitor.timeLTRWarning", "s", "First time max |LTR| exceeds 0.8 (-1: never)", t_ltr_warning),
        mon!(23007, "monitor.timeLTRLiftOff", "s", "First time max |LTR| reaches 1 (-1: never)", t_ltr_lift),
        mon!(23008, "monitor.timeEtaSaturation", "s", "First time eta_max reaches 1 (-1: never)", t_eta_saturation),
        Variable {
            vr: 23009,
            name: "monitor.twoWheelLiftOff",
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Both wheels of one side 5 cm (2 in, NHTSA) off the road at once, so far",
            accessor: Accessor::Boolean { get: |m| m.sim.program.monitors.two_wheel_lift_off, set: None },
        },
        mon!(23010, "monitor.timeTwoWheelLiftOff", "s", "First time of two-wheel lift-off (-1: never)", t_two_wheel_lift_off),
        Variable {
            vr: 23011,
            name: "monitor.mechanism",
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Dominant instability mechanism so far: whichever threshold was crossed first",
            accessor: Accessor::Enumeration { ty: &MECHANISM, get: |m| m.sim.program.monitors.mechanism() as i32, set: None },
        },
        swd_time(23024, "monitor.swd.time1000", "Sine with dwell: time of the 1.0 s yaw-rate criterion, 1.0 s after completion of steer (-1: another program)", 0),
        swd_time(23025, "monitor.swd.time1750", "Sine with dwell: time of the 1.75 s yaw-rate criterion, 1.75 s after completion of steer (-1: another program)", 1),
        swd_time(23026, "monitor.swd.timeLateralDisplacement", "Sine with dwell: time of the lateral displacement criterion, 1.07 s after start of steer (-1: another program)", 2),
        out(23020, "monitor.swd.peakYawRate", "rad/s", "Sine with dwell: peak yaw rate of the steering reversal", |m| m.sim.program.monitors.swd.peak_yaw_rate),
        out(23021, "monitor.swd.yawRateRatio1000", "", "Sine with dwell: yaw rate 1.0 s after completion of steer / peak (FMVSS 126: <= 0.35; -1 until known)", |m| m.sim.program.monitors.swd.ratio_1000()),
        out(23022, "monitor.swd.yawRateRatio1750", "", "Sine with dwell: yaw rate 1.75 s after completion of steer / peak (FMVSS 126: <= 0.20; -1 until known)", |m| m.sim.program.monitors.swd.ratio_1750()),
        out(23023, "monitor.swd.lateralDisplacement", "m", "Sine with dwell: lateral displacement 1.07 s after start of steer, towards the first steer (-1e9 until known)", |m| m.sim.program.monitors.swd.lateral_displacement.unwrap_or(-1e9)),
        o!(22000, "axle.front.LTR", "", "Load transfer ratio (Fz_left - Fz_right)/(Fz_left + Fz_right) (truck eq 2.16)", ltr[0]),
        o!(22001, "axle.front.slipAngle", "rad", "Axle slip angle (mean of its two wheels)", axle_slip_angle[0]),
        o!(22100, "axle.rear.LTR", "", "Load transfer ratio (Fz_left - Fz_right)/(Fz_left + Fz_right) (truck eq 2.16)", ltr[1]),
        o!(22101, "axle.rear.slipAngle", "rad", "Axle slip angle (mean of its two wheels)", axle_slip_angle[1]),
    ];
    t.extend(peak_rows!([23000, 23001, 23002, 23003, 23004, 23005, 23012], "monitor.", "Running maximum", "", peaks));
    // The same peaks up to the first two-wheel lift-off, then held.
    t.extend(peak_rows!(
        [23030, 23031, 23032, 23033, 23034, 23035, 23036],
        "monitor.beforeLiftOff.",
        "Maximum",
        " up to the first two-wheel lift-off (held after)",
        before_lift_off
    ));
    t.extend(event!(23040, "ltrLiftOff", "the first |LTR| = 1", at_ltr_lift));
    t.extend(event!(23050, "twoWheelLiftOff", "the first two-wheel lift-off", at_two_wheel_lift_off));
    t.extend(event!(23060, "spinOut", "spin-out (|body slip angle| = 20 deg)", at_spin_out));
    t.extend(suspension!(0, "front", 1000));
    t.extend(suspension!(1, "rear", 1500));
    t.extend(tyre_and_wheel!(0, "front", 2000));
    t.extend(tyre_and_wheel!(1, "rear", 2500));
    t.extend(corner_params!(0, "fl", 3000));
    t.extend(corner_params!(1, "fr", 3001));
    t.extend(corner_params!(2, "rl", 3002));
    t.extend(corner_params!(3, "rr", 3003));
    t.extend(corner_inputs!(0, "fl", 10100));
    t.extend(corner_inputs!(1, "fr", 10120));
    t.extend(corner_inputs!(2, "rl", 10140));
    t.extend(corner_inputs!(3, "rr", 10160));
    t.extend(corner_outputs!(0, "fl", 21000));
    t.extend(corner_outputs!(1, "fr", 21100));
    t.extend(corner_outputs!(2, "rl", 21200));
    t.extend(corner_outputs!(3, "rr", 21300));
    t.extend(crate::preset_glue::rows());
    t.extend(crate::exchange::rows());
    #[cfg(feature = "panic-test")]
    t.push(input(
        90000,
        "test.panic",
        "",
        -1.0,
        1.0,
        "Test only: setting it panics inside the FMU",
        |m| m.panic_trigger,
        |_, v| panic!("test.panic set to {v}: injected panic"),
    ));
    t
}

/// The table (each FMU instance builds its own copy; see `fmi2::model::Model::variables`).
pub fn variables() -> Vec<Variable<M>> {
    build()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The getters write `variant as i32`: the discriminants must be the FMI item values.
    #[test]
    fn enum_discriminants_are_the_item_values() {
        fn check<T: Copy + PartialEq + std::fmt::Debug>(
            ty: &EnumType,
            variants: &[T],
            code: impl Fn(T) -> i32,
        ) {
            assert_eq!(ty.items.len(), variants.len(), "{}", ty.name);
            for (k, (v, (value, _, _))) in variants.iter().zip(ty.items).enumerate() {
                assert_eq!(code(*v), *value, "{} item {k}", ty.name);
                assert_eq!(decode(ty, variants, *value), Ok(*v));
            }
            assert!(
                decode(ty, variants, 0).is_err()
                    && decode(ty, variants, variants.len() as i32 + 1).is_err()
            );
        }
        check(&SUSPENSION_KIND, &SUSPENSION_KINDS, |v| v as i32);
        check(&SPRING_KIND, &SPRING_KINDS, |v| v as i32);
        check(&TYRE_LAW, &TYRE_LAWS, |v| v as i32);
        check(&SOLVER_KIND, &SOLVER_KINDS, |v| v as i32);
        check(&STEERING_KIND, &STEERING_KINDS, |v| v as i32);
        check(&SPEED_MODE, &SPEED_MODES, |v| v as i32);
        check(&ROAD_PROFILE, &ROAD_KINDS, |v| v as i32);
        check(&SURFACE, &SURFACES, surface_code);
    }
}
