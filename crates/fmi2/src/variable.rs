//! The variable table: the one place a model declares its FMI variables.
//!
//! Each row carries everything FMI needs (value reference, name, causality, variability,
//! initial, unit, range, description) and the accessor that reads or writes the value in
//! the model. From the table come the get/set dispatch, the settability rules, the
//! generated `modelDescription.xml`, the GUID and the generated variable reference.
//! Start values are *not* written in the table: they are read from a freshly created
//! model through the getter, so the XML start values and the binary's start values are
//! the same by construction.

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute; `None` means the attribute is absent (inputs, independent).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// An Enumeration type (`TypeDefinitions/SimpleType/Enumeration`). Item values are 1-based
/// by convention of this project; `items[k]` is `(value, name, description)`.
#[derive(Debug)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [(i32, &'static str, &'static str)],
}

/// A setter: writes the value into the model or says why it cannot.
pub type Setter<M, T> = fn(&mut M, T) -> Result<(), String>;
/// The String setter (its own alias: the `&str` lifetime is per call).
pub type StrSetter<M> = fn(&mut M, &str) -> Result<(), String>;

/// How a variable's value is read from and written to the model `M`.
/// `set: None` means the variable cannot be written (outputs, calculated parameters, ...).
/// A setter returns `Err(message)` to reject a value the table's min/max cannot express
/// (the glue turns it into fmi2Error with the message logged).
#[derive(Clone)]
pub enum Accessor<M> {
    Real {
        get: fn(&M) -> f64,
        set: Option<Setter<M, f64>>,
    },
    Integer {
        get: fn(&M) -> i32,
        set: Option<Setter<M, i32>>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<Setter<M, bool>>,
    },
    String {
        get: fn(&M) -> &str,
        set: Option<StrSetter<M>>,
    },
    /// Stored and exchanged as fmi2Integer (FMI 2.0 rule).
    Enumeration {
        ty: &'static EnumType,
        get: fn(&M) -> i32,
        set: Option<Setter<M, i32>>,
    },
}

/// One row of the variable table.
#[derive(Clone)]
pub struct Variable<M> {
    /// Fixed value reference, grouped by subsystem, never renumbered.
    pub vr: u32,
    /// Structured name, e.g. `body.roll`, `tyre.fl.Fz`.
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// SI unit name (must be declared in `Model::units()`), e.g. "m", "rad", "N/m".
    pub unit: Option<&'static str>,
    /// Display unit (declared under that unit), e.g. "deg", "km/h".
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub accessor: Accessor<M>,
}

/// A display unit: value_display = factor * value_si + offset.
#[derive(Debug)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// A unit for `UnitDefinitions`: exponents of the SI base units and radian,
/// in the FMI order kg, m, s, A, K, mol, cd, rad; plus its display units.
#[derive(Debug)]
pub struct Unit {
    pub name: &'static str,
    pub base: [i32; 8],
    pub factor: f64,
    pub display: &'static [DisplayUnit],
}

/// A value read from or written to a model through its table, whatever the FMI type
/// (Enumeration values are their Integer item values).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl<M> Accessor<M> {
    /// The variable's value in `m`.
    pub fn read(&self, m: &M) -> Value {
        match self {
            Accessor::Real { get, .. } => Value::Real(get(m)),
            Accessor::Integer { get, .. } | Accessor::Enumeration { get, .. } => {
                Value::Integer(get(m))
            }
            Accessor::Boolean { get, .. } => Value::Boolean(get(m)),
            Accessor::String { get, .. } => Value::String(get(m).to_owned()),
        }
    }

    /// Writes `value` into `m` through the setter, which may refuse it; a variable without
    /// a setter, or a value of another type, is an error too.
    pub fn write(&self, m: &mut M, value: &Value) -> Result<(), String> {
        let missing = || "has no setter".to_owned();
        match (self, value) {
            (Accessor::Real { set, .. }, Value::Real(x)) => set.ok_or_else(missing)?(m, *x),
            (
                Accessor::Integer { set, .. } | Accessor::Enumeration { set, .. },
                Value::Integer(x),
            ) => set.ok_or_else(missing)?(m, *x),
            (Accessor::Boolean { set, .. }, Value::Boolean(x)) => set.ok_or_else(missing)?(m, *x),
            (Accessor::String { set, .. }, Value::String(x)) => set.ok_or_else(missing)?(m, x),
            _ => Err(format!("a {} value of the wrong type", self.type_name())),
        }
    }

    /// The FMI element name: `Real`, `Integer`, `Boolean`, `String`, `Enumeration`.
    pub fn type_name(&self) -> &'static str {
        match self {
            Accessor::Real { .. } => "Real",
            Accessor::Integer { .. } => "Integer",
            Accessor::Boolean { .. } => "Boolean",
            Accessor::String { .. } => "String",
            Accessor::Enumeration { .. } => "Enumeration",
        }
    }

    /// Whether the table gave this variable a setter.
    pub fn has_setter(&self) -> bool {
        match self {
            Accessor::Real { set, .. } => set.is_some(),
            Accessor::Integer { set, .. } | Accessor::Enumeration { set, .. } => set.is_some(),
            Accessor::Boolean { set, .. } => set.is_some(),
            Accessor::String { set, .. } => set.is_some(),
        }
    }
}

impl<M> Variable<M> {
    /// `initial` as FMI 2.0 reads it: the table's value, or the default of the
    /// causality/variability combination when absent (none for inputs and the independent).
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        match (self.causality, self.variability) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Whether the XML carries a start value (required for exact/approx and inputs,
    /// forbidden for calculated and the independent variable).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(
                self.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            )
    }
}

impl Unit {
    /// A coherent SI unit (factor 1) without display units.
    pub const fn si(name: &'static str, base: [i32; 8]) -> Unit {
        Unit {
            name,
            base,
            factor: 1.0,
            display: &[],
        }
    }
}
