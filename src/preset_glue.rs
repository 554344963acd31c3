//! Exchangeable parameters: preset, vehicle file, inertia estimate and the calculated
//! parameters, with the precedence rule applied whenever the model is evaluated in
//! Initialization Mode (before a get after a set, and at fmi2ExitInitializationMode):
//!
//! 1. the parameters set by the user are those the importer set with fmi2Set* before
//!    initialisation ended (the FMI layer's [`SetRecord`]), whatever their values;
//! 2. params = defaults, then the preset (`vehicle.preset` if the user set it, else the
//!    file's `"vehicle.preset"` key, if any, else the default), then the vehicle file
//!    (`vehicle.file`), then the user-set values again;
//! 3. with `vehicle.estimateInertia`, CG height and body inertias come from Allen eq 18,
//!    except those among them the user set.
//!
//! A value set through FMI therefore wins over file, preset and default, even when it
//! equals its start value. The rule reads only the record and the set values, so
//! evaluating again gives the same parameters. docs/parameters.md documents it.

use std::path::{Path, PathBuf};

use fmi2::model::{Log, LogLevel, Model, SetRecord};
use fmi2::variable::{Accessor, Causality, EnumType, Initial, Variability, Variable};
use serde::{Deserialize, Serialize};
use vehicle::derived::{characteristics, Characteristics};
use vehicle::presets::Preset;
use vehicle::{Params, SolverKind};

use crate::model::Chassis;
use crate::variables::{fixed_param, real};
use crate::vehicle_file::{self, Value};
use std::collections::HashMap;

/// Roof height of the default car, m: 0.55 m CG height / 0.39 (Allen Fig 8).
const DEFAULT_ROOF_HEIGHT: f64 = 1.41;

/// What the FMU adds to the vehicle's parameters: the selectors and the derived values.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Setup {
    /// [`vehicle.preset`].
    pub preset: Preset,
    /// [`vehicle.file`]: path of a vehicle file, absolute or relative to the resources.
    pub file: String,
    /// [`vehicle.estimateInertia`].
    pub estimate_inertia: bool,
    /// [`vehicle.roofHeight`], m.
    pub roof_height: f64,
    /// `tyre.front.tirFile`, `tyre.rear.tirFile`: `.tir` property file of the axle's MF 6.1
    /// tyre, absolute or relative to the resources; empty = the built-in passenger-car tyre.
    pub tir_file: [String; 2],
    /// The calculated parameters, refreshed at the end of initialisation.
    pub derived: Characteristics,
}

impl Default for Setup {
    fn default() -> Self {
        Setup {
            preset: Preset::default(),
            file: String::new(),
            estimate_inertia: false,
            roof_height: DEFAULT_ROOF_HEIGHT,
            tir_file: [String::new(), String::new()],
            derived: characteristics(&Params::default()),
        }
    }
}

pub static VEHICLE_PRESET: EnumType = EnumType {
    name: "VehiclePreset",
    description: "Complete vehicle parameter set (docs/parameters.md)",
    items: &[
        (
            1,
            "passengerCar",
            "generic passenger car, independent suspension, Magic Formula tyres (the defaults)",
        ),
        (2, "smallSuv", "small SUV, Allen 2003 Table 6"),
        (3, "mediumSuv", "medium SUV, Allen 2003 Table 6"),
        (
            4,
            "truck",
            "1.25-t light truck, truck paper Table 2, air-sprung rear axle",
        ),
        (
            5,
            "pickup",
            "large pick-up truck, Hac 2005, near gross weight with raised load",
        ),
    ],
};

/// A calculated parameter (fixed, computed at initialisation) `m.setup.derived.<path>`.
macro_rules! calc {
    ($vr:expr, $name:expr, $unit:expr, $desc:expr, $($f:tt)+) => {
        real(
            $vr,
            $name,
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            $unit,
            (None, None),
            $desc,
            |m| m.setup.derived.$($f)+,
            None,
        )
    };
}

macro_rules! axle_rows {
    ($k:tt, $ax:literal, $b:expr) => {
        vec![
            calc!(
                $b,
                concat!("axle.", $ax, ".staticLoad"),
                "N",
                "Static axle load at rest",
                axle_load[$k]
            ),
            calc!(
                $b + 1,
                concat!("axle.", $ax, ".corneringStiffness"),
                "N/rad",
                "Axle cornering stiffness, tyre law linearised at the static load",
                cornering_stiffness[$k]
            ),
            calc!(
                $b + 2,
                concat!("axle.", $ax, ".rollStiffness"),
                "N.m/rad",
                "Suspension roll stiffness (springs and anti-roll bar)",
                roll_stiffness[$k]
            ),
            calc!(
                $b + 3,
                concat!("axle.", $ax, ".rideFrequency"),
                "Hz",
                "Body bounce natural frequency, spring and tyre in series",
                ride_frequency[$k]
            ),
            calc!(
                $b + 4,
                concat!("axle.", $ax, ".rideDamping"),
                "",
                "Damping ratio of the body bounce mode",
                ride_damping[$k]
            ),
        ]
    };
}

/// The String parameter naming axle `k`'s `.tir` file.
fn tir_file_row(vr: u32, name: &'static str, k: usize) -> Variable<Chassis> {
    let (get, set): (
        fn(&Chassis) -> &str,
        fn(&mut Chassis, &str) -> Result<(), String>,
    ) = if k == 0 {
        (
            |m| m.setup.tir_file[0].as_str(),
            |m, v| {
                m.setup.tir_file[0] = v.to_owned();
                Ok(())
            },
        )
    } else {
        (
            |m| m.setup.tir_file[1].as_str(),
            |m, v| {
                m.setup.tir_file[1] = v.to_owned();
                Ok(())
            },
        )
    };
    fixed_param(
        vr,
        name,
        "Tyre property file (.tir, MF 5.2/6.1/6.2) of this axle, absolute or relative to the FMU resources, e.g. tyres/passengerCar_mf52.tir; selects the mf61 law; empty = none",
        Accessor::String { get, set: Some(set) },
    )
}

/// The rows this module adds to the variable table.
pub fn rows() -> Vec<Variable<Chassis>> {
    let mut t: Vec<Variable<Chassis>> = vec![
        fixed_param(
            50,
            "vehicle.preset",
            "Vehicle preset the parameters start from (overridden by vehicle.file keys and single parameters)",
            Accessor::Enumeration {
                ty: &VEHICLE_PRESET,
                get: |m| m.setup.preset as i32,
                set: Some(|m, v| {
                    m.setup.preset = Preset::from_code(v)
                        .ok_or_else(|| format!("{v} is not a VehiclePreset"))?;
                    Ok(())
                }),
            },
        ),
        fixed_param(
            51,
            "vehicle.file",
            "Vehicle file (JSON, keys are parameter names), absolute or relative to the FMU resources, e.g. vehicles/truck.json; empty = none",
            Accessor::String {
                get: |m| m.setup.file.as_str(),
                set: Some(|m, v| {
                    m.setup.file = v.to_owned();
                    Ok(())
                }),
            },
        ),
        fixed_param(
            52,
            "vehicle.estimateInertia",
            "Estimate CG height (0.39 roof height, Allen Fig 8) and body inertias (Allen eq 18) from wheelbase, track, roof height and mass",
            Accessor::Boolean {
                get: |m| m.setup.estimate_inertia,
                set: Some(|m, v| {
                    m.setup.estimate_inertia = v;
                    Ok(())
                }),
            },
        ),
        real(
            53,
            "vehicle.roofHeight",
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            "m",
            (Some(0.3), Some(6.0)),
            "Roof height above ground, input of the inertia estimate",
            |m| m.setup.roof_height,
            Some(|m, v| {
                m.setup.roof_height = v;
                Ok(())
            }),
        ),
        tir_file_row(54, "tyre.front.tirFile", 0),
        tir_file_row(55, "tyre.rear.tirFile", 1),
        calc!(5000, "vehicle.sprungMass", "kg", "Sprung mass: total less the unsprung masses", split.m_s),
        calc!(5001, "vehicle.frontWeightShare", "", "Front axle load over the total weight", front_weight_share),
        calc!(5002, "vehicle.staticStabilityFactor", "", "Static stability factor T/(2 H_cg), mean track (Allen eq 14)", static_stability_factor),
        calc!(5003, "vehicle.cgToContact", "m", "Distance e from the CG to the tyre contact line, hypot(H_cg, T/2)", cg_to_contact),
        calc!(5004, "vehicle.rollDivergenceTime", "s", "Roll divergence time constant sqrt(I'_x/(sqrt(2) m g e)) (Allen eq 13)", roll_divergence_time),
        calc!(5005, "vehicle.understeerGradient", "rad.s2/m", "Understeer gradient from the axle cornering stiffnesses and steer compliance (Allen eqs 9-10)", understeer_gradient),
        calc!(5006, "vehicle.characteristicSpeed", "m/s", "sqrt(L/|K|): characteristic speed (understeer) or critical speed (oversteer); 0 = neutral", characteristic_speed),
        calc!(5007, "vehicle.rollGradient", "rad.s2/m", "Steady-state body roll per lateral acceleration, roll axis with tyre compliance", roll_gradient),
        calc!(5008, "vehicle.frontRollStiffnessShare", "", "Front share of the suspension roll stiffness", front_roll_stiffness_share),
        calc!(5009, "vehicle.IxxTotal", "kg.m2", "Roll inertia of the whole vehicle about its CG", inertia_total[0]),
        calc!(5010, "vehicle.IyyTotal", "kg.m2", "Pitch inertia of the whole vehicle about its CG", inertia_total[1]),
        calc!(5011, "vehicle.IzzTotal", "kg.m2", "Yaw inertia of the whole vehicle about its CG", inertia_total[2]),
        calc!(5040, "tyre.fl.FzStatic", "N", "Static tyre load at rest", corner_load[0]),
        calc!(5041, "tyre.fr.FzStatic", "N", "Static tyre load at rest", corner_load[1]),
        calc!(5042, "tyre.rl.FzStatic", "N", "Static tyre load at rest", corner_load[2]),
        calc!(5043, "tyre.rr.FzStatic", "N", "Static tyre load at rest", corner_load[3]),
    ];
    t.extend(axle_rows!(0, "front", 5020));
    t.extend(axle_rows!(1, "rear", 5030));
    t
}

/// A value read through the table.
#[derive(Clone, Debug, PartialEq)]
enum Val {
    R(f64),
    I(i32),
    B(bool),
    S(String),
}

fn read(v: &Variable<Chassis>, m: &Chassis) -> Val {
    match &v.accessor {
        Accessor::Real { get, .. } => Val::R(get(m)),
        Accessor::Integer { get, .. } | Accessor::Enumeration { get, .. } => Val::I(get(m)),
        Accessor::Boolean { get, .. } => Val::B(get(m)),
        Accessor::String { get, .. } => Val::S(get(m).to_owned()),
    }
}

fn write(v: &Variable<Chassis>, m: &mut Chassis, val: &Val) -> Result<(), String> {
    let missing = || format!("{}: has no setter", v.name);
    match (&v.accessor, val) {
        (Accessor::Real { set, .. }, Val::R(x)) => set.ok_or_else(missing)?(m, *x),
        (Accessor::Integer { set, .. } | Accessor::Enumeration { set, .. }, Val::I(x)) => {
            set.ok_or_else(missing)?(m, *x)
        }
        (Accessor::Boolean { set, .. }, Val::B(x)) => set.ok_or_else(missing)?(m, *x),
        (Accessor::String { set, .. }, Val::S(x)) => set.ok_or_else(missing)?(m, x),
        _ => Err(format!("{}: value of the wrong type", v.name)),
    }
}

/// Parameters a user or a file can set.
fn is_settable_parameter(v: &Variable<Chassis>) -> bool {
    v.causality == Causality::Parameter && v.accessor.has_setter()
}

/// Subsystems whose parameters are vehicle data (a vehicle file may set them); run
/// settings (solver, initial speed, manoeuvre, road, speed control) are not.
const VEHICLE_GROUPS: [&str; 9] = [
    "vehicle.", "body.", "steer.", "aero.", "susp.", "tyre.", "wheel.", "brake.", "contact.",
];

/// Whether a vehicle file may set parameter `name` (`vehicle.preset` is read apart).
fn is_file_key(name: &str) -> bool {
    VEHICLE_GROUPS.iter().any(|g| name.starts_with(g))
        && !matches!(
            name,
            "vehicle.file" | "vehicle.preset" | "vehicle.initialSpeed"
        )
}

/// Whether the preset files list parameter `name` (the estimate switch and its input
/// are not part of a preset).
fn is_preset_key(name: &str) -> bool {
    is_file_key(name)
        && !matches!(
            name,
            "vehicle.estimateInertia"
                | "vehicle.roofHeight"
                | "tyre.front.tirFile"
                | "tyre.rear.tirFile"
        )
}

fn range_text(v: &Variable<Chassis>) -> String {
    let lo = v.min.map_or("-inf".to_owned(), |x| x.to_string());
    let hi = v.max.map_or("inf".to_owned(), |x| x.to_string());
    format!("[{lo}, {hi}]")
}

fn items_text(ty: &EnumType) -> String {
    let items: Vec<String> = ty
        .items
        .iter()
        .map(|(_, n, _)| format!("\"{n}\""))
        .collect();
    items.join(", ")
}

/// Converts a file value for row `v`, checking type and the table's range.
fn from_file(v: &Variable<Chassis>, value: &Value) -> Result<Val, String> {
    let in_range = |x: f64| !(v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m));
    match (&v.accessor, value) {
        (Accessor::Real { .. }, Value::Number(x)) => {
            if in_range(*x) {
                Ok(Val::R(*x))
            } else {
                Err(format!(
                    "{x} is outside the allowed range {}",
                    range_text(v)
                ))
            }
        }
        (Accessor::Real { .. }, _) => Err(format!("{value} is not a number (Real)")),
        (Accessor::Integer { .. }, Value::Number(x)) => {
            if x.fract() != 0.0 || x.abs() > f64::from(i32::MAX) {
                Err(format!("{x} is not an integer"))
            } else if in_range(*x) {
                Ok(Val::I(*x as i32))
            } else {
                Err(format!(
                    "{x} is outside the allowed range {}",
                    range_text(v)
                ))
            }
        }
        (Accessor::Integer { .. }, _) => Err(format!("{value} is not an integer")),
        (Accessor::Enumeration { ty, .. }, Value::Str(s)) => ty
            .items
            .iter()
            .find(|(_, n, _)| n == s)
            .map(|(k, _, _)| Val::I(*k))
            .ok_or_else(|| format!("\"{s}\" is not one of {}", items_text(ty))),
        (Accessor::Enumeration { ty, .. }, _) => Err(format!(
            "{value} is not one of {} (a string)",
            items_text(ty)
        )),
        (Accessor::Boolean { .. }, Value::Bool(b)) => Ok(Val::B(*b)),
        (Accessor::Boolean { .. }, _) => Err(format!("{value} is not true or false")),
        (Accessor::String { .. }, Value::Str(s)) => Ok(Val::S(s.clone())),
        (Accessor::String { .. }, _) => Err(format!("{value} is not a string")),
    }
}

/// Where `file` is: absolute, or relative to the FMU's resources folder (to the working
/// directory when the importer gave none).
pub fn resolve(file: &str, resource_dir: Option<&Path>) -> PathBuf {
    let p = Path::new(file);
    match resource_dir {
        Some(dir) if !p.is_absolute() => dir.join(p),
        _ => p.to_path_buf(),
    }
}

/// A parsed vehicle file: its preset key and its other entries, checked against the table.
struct FileValues {
    preset: Option<Preset>,
    values: Vec<(usize, Val)>,
}

fn read_file(table: &[Variable<Chassis>], file: &str, path: &Path) -> Result<FileValues, Problems> {
    let head = format!("vehicle.file \"{file}\" ({})", path.display());
    let text =
        vehicle_file::read_text(path).map_err(|e| Problems::from(vec![format!("{head}: {e}")]))?;
    let entries =
        vehicle_file::parse(&text).map_err(|e| Problems::from(vec![format!("{head}: {e}")]))?;
    let mut out = FileValues {
        preset: None,
        values: Vec::new(),
    };
    let rows: HashMap<&str, usize> = table.iter().enumerate().map(|(k, v)| (v.name, k)).collect();
    let mut problems = Problems::default();
    for e in &entries {
        if e.key.starts_with('$') {
            continue;
        }
        let at = || format!("{head}, line {}, key \"{}\"", e.line, e.key);
        if e.key == "vehicle.preset" {
            match &e.value {
                Value::Str(s) => match Preset::from_name(s) {
                    Some(p) => out.preset = Some(p),
                    None => problems.push_with(|| {
                        format!(
                            "{}: \"{s}\" is not one of {}",
                            at(),
                            items_text(&VEHICLE_PRESET)
                        )
                    }),
                },
                other => problems.push_with(|| {
                    format!(
                        "{}: {other} is not one of {} (a string)",
                        at(),
                        items_text(&VEHICLE_PRESET)
                    )
                }),
            }
            continue;
        }
        let Some(&row) = rows.get(e.key.as_str()) else {
            problems.push_with(|| format!(
                "{}: unknown key (not a variable of Chassis.fmu; the keys are the parameter names of docs/variables.md)",
                at()
            ));
            continue;
        };
        let v = &table[row];
        if !is_settable_parameter(v) || !is_file_key(v.name) {
            problems.push_with(|| {
                format!(
                    "{}: not a vehicle parameter a file can set (set it through FMI)",
                    at()
                )
            });
            continue;
        }
        match from_file(v, &e.value) {
            Ok(val) => out.values.push((row, val)),
            Err(m) => problems.push_with(|| format!("{}: {m}", at())),
        }
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(problems)
    }
}

/// Problems logged one a line, and joined in the error, at most this many; the rest are
/// counted (100,000 unknown keys must not become 100,000 log lines and megabytes of text).
pub const MAX_PROBLEM_LINES: usize = 20;

/// Logs each problem (the first [`MAX_PROBLEM_LINES`], then one line with the count of the
/// rest) and returns them as one error message, "`n` `what`: ...", summarised the same way.
pub fn fail_with(
    log: &mut dyn Log,
    what: &str,
    problems: impl Into<Problems>,
) -> Result<(), String> {
    let problems = problems.into();
    let shown = &problems.shown;
    for p in shown {
        log.log(LogLevel::Error, "logModel", p);
    }
    let rest = problems.total - shown.len();
    let mut message = format!("{} {what}: {}", problems.total, shown.join("; "));
    if rest > 0 {
        let more = format!("... and {rest} more not shown");
        log.log(LogLevel::Error, "logModel", &more);
        message.push_str("; ");
        message.push_str(&more);
    }
    Err(message)
}

fn fail(log: &mut dyn Log, problems: impl Into<Problems>) -> Result<(), String> {
    fail_with(log, "problem(s)", problems)
}

/// Problems found, with the text of the first [`MAX_PROBLEM_LINES`] only: the rest are
/// counted, never formatted.
#[derive(Default)]
pub struct Problems {
    shown: Vec<String>,
    total: usize,
}

impl Problems {
    pub fn push_with(&mut self, text: impl FnOnce() -> String) {
        self.total += 1;
        if self.shown.len() < MAX_PROBLEM_LINES {
            self.shown.push(text());
        }
    }

    pub fn is_empty(&self) -> bool {
        self.total == 0
    }
}

impl From<Vec<String>> for Problems {
    fn from(mut shown: Vec<String>) -> Self {
        let total = shown.len();
        shown.truncate(MAX_PROBLEM_LINES);
        Problems { shown, total }
    }
}

/// The vehicle parameters inside the FMU's model (the one place that knows the path).
fn params(m: &Chassis) -> &Params {
    &m.sim.params
}

fn params_mut(m: &mut Chassis) -> &mut Params {
    &mut m.sim.params
}

/// A model with every start value.
fn fresh(m: &Chassis) -> Chassis {
    Chassis::new(&fmi2::model::InstantiateContext {
        instance_name: String::new(),
        resource_dir: m.resource_dir.clone(),
    })
}

/// Rebuilds the parameters of `m` by the precedence rule of the module doc, `set` being what
/// the importer set. Inputs and everything outside the parameters stay as they are.
pub fn prepare(m: &mut Chassis, set: &SetRecord, log: &mut dyn Log) -> Result<(), String> {
    let table = Chassis::variables();
    let mut work = fresh(m);
    let user: Vec<usize> = (0..table.len())
        .filter(|&k| is_settable_parameter(&table[k]) && set.contains(table[k].vr))
        .collect();
    let user_set = |name: &str| user.iter().any(|&k| table[k].name == name);

    let file = if m.setup.file.is_empty() {
        None
    } else {
        let path = resolve(&m.setup.file, m.resource_dir.as_deref());
        match read_file(&table, &m.setup.file, &path) {
            Ok(f) => Some(f),
            Err(problems) => return fail(log, problems),
        }
    };
    // Not `m.setup.preset` unless set: an earlier evaluation may have put a file's key there.
    let preset = match &file {
        _ if user_set("vehicle.preset") => m.setup.preset,
        Some(FileValues {
            preset: Some(p), ..
        }) => *p,
        _ => work.setup.preset,
    };
    *params_mut(&mut work) = preset.params();
    work.setup.preset = preset;
    let mut problems = Vec::new();
    let file_values = file.map(|f| f.values).unwrap_or_default();
    for (row, val) in &file_values {
        if let Err(e) = write(&table[*row], &mut work, val) {
            problems.push(e);
        }
    }
    for &row in &user {
        if let Err(e) = write(&table[row], &mut work, &read(&table[row], m)) {
            problems.push(e);
        }
    }
    if !problems.is_empty() {
        return fail(log, problems);
    }
    if let Some(tolerance) = m.tolerance {
        apply_tolerance(
            params_mut(&mut work),
            tolerance,
            user_set("solver.rtol"),
            log,
        );
    }
    // Whether the user or the vehicle file chose each axle's law (then a .tir file must not
    // override it).
    let law_chosen = ["tyre.front.law", "tyre.rear.law"]
        .map(|name| user_set(name) || file_values.iter().any(|(row, _)| table[*row].name == name));
    if let Err(problems) = load_tir_files(&mut work, law_chosen, m.resource_dir.as_deref(), log) {
        return fail(log, problems);
    }
    if work.setup.estimate_inertia {
        let keep = [
            user_set("vehicle.cgHeight"),
            user_set("body.Ixx"),
            user_set("body.Iyy"),
            user_set("body.Izz"),
        ];
        let roof = work.setup.roof_height;
        if let Err(e) = vehicle::estimate::apply(params_mut(&mut work), roof, keep) {
            return fail(log, vec![e]);
        }
    }
    let source = match &m.setup.file {
        f if f.is_empty() => String::new(),
        f => format!(", vehicle file \"{f}\""),
    };
    log.log(
        LogLevel::Info,
        "logModel",
        &format!(
            "parameters: preset {}{source}, {} parameter(s) set through FMI{}",
            preset.name(),
            user.len(),
            if work.setup.estimate_inertia {
                ", inertia estimated (Allen eq 18)"
            } else {
                ""
            }
        ),
    );
    // Every parameter from `work` (a file may set any of them); inputs stay.
    for v in table.iter().filter(|v| is_settable_parameter(v)) {
        write(v, m, &read(v, &work))?;
    }
    m.setup = work.setup;
    Ok(())
}

/// The importer's tolerance (fmi2SetupExperiment with toleranceDefined) is Dormand-Prince's
/// relative tolerance `solver.rtol`, unless `solver.rtol` was set through FMI (the explicit
/// parameter wins). The fixed-step solvers have no tolerance: the log says it is not used.
fn apply_tolerance(p: &mut Params, tolerance: f64, rtol_set: bool, log: &mut dyn Log) {
    let s = &mut p.solver;
    let why = match s.kind {
        SolverKind::DormandPrince if !rtol_set => {
            // Its range is checked with every parameter's, by the message naming solver.rtol.
            s.rtol = tolerance;
            log.log(
                LogLevel::Info,
                "logModel",
                &format!("solver.rtol = {tolerance:e}: the tolerance of fmi2SetupExperiment"),
            );
            return;
        }
        SolverKind::DormandPrince => format!("solver.rtol = {:e} is set explicitly", s.rtol),
        SolverKind::Rk2 | SolverKind::Rk4 => format!(
            "solver.kind = {} is a fixed-step method (solver.step = {} s); solver.kind = dormandPrince uses it as solver.rtol",
            if s.kind == SolverKind::Rk2 { "rk2" } else { "rk4" },
            s.step
        ),
    };
    log.log(
        LogLevel::Info,
        "logModel",
        &format!("the tolerance {tolerance:e} of fmi2SetupExperiment is not used: {why}"),
    );
}

/// Reads each axle's `.tir` file into its MF 6.1 tyre. Naming a file selects the `mf61`
/// law; a file named together with another law chosen by the user or the vehicle file
/// (`law_chosen`) is refused rather than one of the two silently ignored.
fn load_tir_files(
    work: &mut Chassis,
    law_chosen: [bool; 2],
    resource_dir: Option<&Path>,
    log: &mut dyn Log,
) -> Result<(), Vec<String>> {
    let mut problems = Vec::new();
    for (k, axle) in ["front", "rear"].iter().enumerate() {
        let file = work.setup.tir_file[k].clone();
        if file.is_empty() {
            continue;
        }
        let law = params(work).tyre[k].law;
        if law_chosen[k] && law != tyre::LawKind::Mf61 {
            problems.push(format!(
                "tyre.{axle}.tirFile \"{file}\" names a property file but tyre.{axle}.law is {law:?}; set tyre.{axle}.law to mf61 or leave the file empty"
            ));
            continue;
        }
        let path = resolve(&file, resource_dir);
        match tyre::read_tir(&path) {
            Ok(f) => {
                for w in &f.warnings {
                    log.log(
                        LogLevel::Warning,
                        "logModel",
                        &format!("tyre.{axle}.tirFile \"{file}\": {w}"),
                    );
                }
                let t = &mut params_mut(work).tyre[k];
                t.law = tyre::LawKind::Mf61;
                t.mf61 = f.tyre;
            }
            Err(e) => problems.push(format!("tyre.{axle}.tirFile \"{file}\": {e}")),
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}

/// Refreshes the calculated parameters after a successful initialisation.
pub fn finish(m: &mut Chassis) {
    m.setup.derived = characteristics(params(m));
}

/// The vehicle file of a preset: every vehicle parameter (the keys a file can set) with
/// the preset's value, after a `$comment` naming it. These are the files shipped in
/// `resources/vehicles/` (a test keeps them in step).
pub fn preset_file(preset: Preset) -> String {
    let table = Chassis::variables();
    let mut m = Chassis::new(&fmi2::model::InstantiateContext {
        instance_name: String::new(),
        resource_dir: None,
    });
    *params_mut(&mut m) = preset.params();
    let mut pairs = vec![(
        "$comment".to_owned(),
        vehicle_file::quote(&format!(
            "Chassis.fmu vehicle file: {} (vehicle.preset = {}); keys are FMI parameter names, see docs/parameters.md",
            preset.description(),
            preset.name()
        )),
    )];
    for v in table
        .iter()
        .filter(|v| is_settable_parameter(v) && is_preset_key(v.name))
    {
        let text = match (&v.accessor, read(v, &m)) {
            (Accessor::Enumeration { ty, .. }, Val::I(k)) => {
                let name = ty
                    .items
                    .iter()
                    .find(|(x, _, _)| *x == k)
                    .map_or("?", |(_, n, _)| n);
                vehicle_file::quote(name)
            }
            (_, Val::R(x)) => format!("{x}"),
            (_, Val::I(x)) => format!("{x}"),
            (_, Val::B(b)) => format!("{b}"),
            (_, Val::S(s)) => vehicle_file::quote(&s),
        };
        pairs.push((v.name.to_owned(), text));
    }
    vehicle_file::write(&pairs)
}

/// JSON Schema (draft 07) of the vehicle files, from the table: one property per key a
/// file may set, with its type, range or items, unit and description. Shipped as
/// `resources/vehicles/vehicle.schema.json` so editors can check files.
pub fn json_schema() -> String {
    let table = Chassis::variables();
    let q = vehicle_file::quote;
    let enum_of = |ty: &EnumType| {
        let items: Vec<String> = ty.items.iter().map(|(_, n, _)| q(n)).collect();
        format!("\"enum\": [{}]", items.join(", "))
    };
    let mut props = vec![format!(
        "    {}: {{ {}, \"description\": {} }}",
        q("vehicle.preset"),
        enum_of(&VEHICLE_PRESET),
        q("preset the file builds on (unless vehicle.preset is set through FMI)")
    )];
    for v in table
        .iter()
        .filter(|v| is_settable_parameter(v) && is_file_key(v.name))
    {
        let unit = v.unit.map_or(String::new(), |u| format!(" [{u}]"));
        let desc = q(&format!("{}{unit}", v.description));
        let range = |kind: &str| {
            let mut s = format!("\"type\": \"{kind}\"");
            if let Some(lo) = v.min {
                s.push_str(&format!(", \"minimum\": {lo}"));
            }
            if let Some(hi) = v.max {
                s.push_str(&format!(", \"maximum\": {hi}"));
            }
            s
        };
        let ty = match &v.accessor {
            Accessor::Real { .. } => range("number"),
            Accessor::Integer { .. } => range("integer"),
            Accessor::Enumeration { ty, .. } => enum_of(ty),
            Accessor::Boolean { .. } => "\"type\": \"boolean\"".to_owned(),
            Accessor::String { .. } => "\"type\": \"string\"".to_owned(),
        };
        props.push(format!(
            "    {}: {{ {ty}, \"description\": {desc} }}",
            q(v.name)
        ));
    }
    format!(
        "{{\n  \"$schema\": \"http://json-schema.org/draft-07/schema#\",\n  \"title\": \"Chassis.fmu vehicle file\",\n  \"description\": \"Keys are FMI parameter names (docs/parameters.md); keys starting with $ are comments\",\n  \"type\": \"object\",\n  \"patternProperties\": {{ \"^\\\\$\": {{}} }},\n  \"additionalProperties\": false,\n  \"properties\": {{\n{}\n  }}\n}}\n",
        props.join(",\n")
    )
}
