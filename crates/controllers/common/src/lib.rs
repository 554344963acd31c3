//! What the three controller FMUs (Driver, ESC, Skyhook) share: one unit list and the
//! builders of their variable rows. Each controller declares its own variable table with
//! these; the FMI layer (`fmi2`) does everything else. Names on a controller's side of a
//! connection are the Chassis names they connect to (`body.yawRate` in, `wheel.fl.brakeTorque`
//! out), so the wiring reads the same in every tool.

pub mod harness;
pub mod package;

use fmi2::model::DefaultExperiment;
use fmi2::variable::{
    Accessor, Causality, DisplayUnit, Initial, Setter, Unit, Variability, Variable,
};

const DEG: f64 = 180.0 / std::f64::consts::PI;

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

const fn unit(name: &'static str, base: [i32; 8], display: &'static [DisplayUnit]) -> Unit {
    Unit {
        name,
        base,
        factor: 1.0,
        display,
    }
}

/// The units of the controllers' tables (exponents in the FMI order kg, m, s, A, K, mol,
/// cd, rad); the same names and display units as Chassis, so a connection joins equal units.
pub static UNITS: &[Unit] = &[
    unit("s", [0, 0, 1, 0, 0, 0, 0, 0], &[du("ms", 1e3)]),
    unit("m", [0, 1, 0, 0, 0, 0, 0, 0], &[du("mm", 1e3)]),
    unit(
        "m/s",
        [0, 1, -1, 0, 0, 0, 0, 0],
        &[du("km/h", 3.6), du("mph", 1.0 / 0.44704)],
    ),
    unit("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[du("g", 1.0 / 9.80665)]),
    unit("rad", [0, 0, 0, 0, 0, 0, 0, 1], &[du("deg", DEG)]),
    unit("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[du("deg/s", DEG)]),
    unit(
        "rad.s2/m",
        [0, -1, 2, 0, 0, 0, 0, 1],
        &[du("deg/g", DEG * 9.80665)],
    ),
    unit("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]),
    unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
    unit("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1], &[]),
    unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
    unit("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], &[]),
    unit("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
    unit("1/s2", [0, 0, -2, 0, 0, 0, 0, 0], &[]),
];

/// The communication step the controllers are written for: 1 ms, the step of the
/// co-simulation runner and the SSP files (docs/cosimulation.md).
pub fn default_experiment(stop_time: f64) -> DefaultExperiment {
    DefaultExperiment {
        start_time: 0.0,
        stop_time,
        tolerance: 1e-6,
        step_size: 1e-3,
    }
}

/// What a row is: it fixes causality, variability and initial together.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A fixed parameter (set before initialisation).
    Parameter,
    /// A tunable parameter (also settable between steps).
    Tunable,
    /// A continuous input.
    Input,
    /// A continuous output.
    Output,
    /// A discrete output (Integer, Boolean).
    DiscreteOutput,
    /// A parameter the model calculates from the others.
    Calculated,
}

impl Kind {
    fn fmi(self) -> (Causality, Variability, Option<Initial>) {
        match self {
            Kind::Parameter => (Causality::Parameter, Variability::Fixed, None),
            Kind::Tunable => (Causality::Parameter, Variability::Tunable, None),
            Kind::Input => (Causality::Input, Variability::Continuous, None),
            Kind::Output => (
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Calculated),
            ),
            Kind::DiscreteOutput => (
                Causality::Output,
                Variability::Discrete,
                Some(Initial::Calculated),
            ),
            Kind::Calculated => (
                Causality::CalculatedParameter,
                Variability::Fixed,
                Some(Initial::Calculated),
            ),
        }
    }

    fn settable(self) -> bool {
        matches!(self, Kind::Parameter | Kind::Tunable | Kind::Input)
    }
}

/// The unit and display unit of a Real row: `("rad", Some("deg"))`, or none.
pub type Units = (Option<&'static str>, Option<&'static str>);

/// No unit.
pub const NONE: Units = (None, None);

/// A Real row. The setter is kept only for what the importer may set (parameters and
/// inputs); `set` writes the value or says why it cannot.
#[allow(clippy::too_many_arguments)]
pub fn real<M>(
    vr: u32,
    name: &'static str,
    kind: Kind,
    units: Units,
    range: (Option<f64>, Option<f64>),
    description: &'static str,
    get: fn(&M) -> f64,
    set: Setter<M, f64>,
) -> Variable<M> {
    let (causality, variability, initial) = kind.fmi();
    Variable {
        vr,
        name,
        causality,
        variability,
        initial,
        unit: units.0,
        display_unit: units.1,
        min: range.0,
        max: range.1,
        description,
        accessor: Accessor::Real {
            get,
            set: kind.settable().then_some(set),
        },
    }
}

/// A row of another type (Integer, Boolean, String, Enumeration): the accessor is given
/// whole, with its setter only where the kind is settable.
pub fn other<M>(
    vr: u32,
    name: &'static str,
    kind: Kind,
    range: (Option<f64>, Option<f64>),
    description: &'static str,
    accessor: Accessor<M>,
) -> Variable<M> {
    let (causality, mut variability, initial) = kind.fmi();
    if variability == Variability::Continuous {
        variability = Variability::Discrete;
    }
    Variable {
        vr,
        name,
        causality,
        variability,
        initial,
        unit: None,
        display_unit: None,
        min: range.0,
        max: range.1,
        description,
        accessor,
    }
}

/// The independent variable `time`.
pub fn time<M>(vr: u32, get: fn(&M) -> f64) -> Variable<M> {
    Variable {
        vr,
        name: "time",
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        unit: Some("s"),
        display_unit: None,
        min: None,
        max: None,
        description: "Simulation time",
        accessor: Accessor::Real { get, set: None },
    }
}

/// A Real row over one field of the model: `real_field!(vr, name, kind, units, (min, max),
/// description, a.b)` reads and writes `model.a.b` (also `a.b[k]`).
#[macro_export]
macro_rules! real_field {
    ($vr:expr, $name:expr, $kind:expr, $units:expr, $range:expr, $desc:expr, $($f:tt)+) => {
        $crate::real(
            $vr,
            $name,
            $kind,
            $units,
            $range,
            $desc,
            |m| m.$($f)+,
            |m, v| {
                m.$($f)+ = v;
                Ok(())
            },
        )
    };
}

/// A first-order lag step of time constant `tau` over `h`, exact for a held input
/// (`tau = 0`: no lag).
pub fn lag(y: f64, target: f64, tau: f64, h: f64) -> f64 {
    if tau <= 0.0 {
        target
    } else {
        target + (y - target) * (-h / tau).exp()
    }
}

/// Units shorthands.
pub const S: Units = (Some("s"), None);
pub const M: Units = (Some("m"), None);
pub const MPS: Units = (Some("m/s"), Some("km/h"));
pub const MPS2: Units = (Some("m/s2"), None);
pub const RAD: Units = (Some("rad"), Some("deg"));
pub const RADPS: Units = (Some("rad/s"), Some("deg/s"));
pub const KG: Units = (Some("kg"), None);
pub const NM: Units = (Some("N.m"), None);
pub const NM_PER_RAD: Units = (Some("N.m/rad"), None);
pub const NSM: Units = (Some("N.s/m"), None);
pub const PER_S: Units = (Some("1/s"), None);
pub const PER_S2: Units = (Some("1/s2"), None);
pub const UNDERSTEER: Units = (Some("rad.s2/m"), Some("deg/g"));
pub const YAW_DAMPING: Units = (Some("N.m.s/rad"), None);

/// The four corners in the Chassis order and naming.
pub const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];
