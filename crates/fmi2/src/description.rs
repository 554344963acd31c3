//! `modelDescription.xml`, its GUID, the table checks and the generated variable reference,
//! all from the one variable table. Start values are read through the getters from
//! `M::new(&start_context())`, so the XML and the binary agree by construction.

use crate::hash::{fnv1a_128, guid_string};
use crate::instance::settable;
use crate::log::categories;
use crate::model::{InstantiateContext, Model};
use crate::variable::{Accessor, Causality, Initial, Variability, Variable};
use std::collections::{HashMap, HashSet};
use std::fmt::Write;

/// The context start values are read with: no resources, so they cannot depend on files.
pub fn start_context() -> InstantiateContext {
    InstantiateContext {
        instance_name: "modelDescription".to_owned(),
        resource_dir: None,
    }
}

/// The GUID of the variable table: FNV-1a 128 of the XML generated with an empty guid and
/// without the `dependencies` attributes, as `{8-4-4-4-12}`. It is the one
/// [`model_description`] writes. The dependencies are left out because they come from
/// probing the model (a tenth of a second), which a model without an embedded GUID would
/// repeat on every load; they follow from the model's equations, whose variables, structure
/// and version the hashed XML holds.
pub fn table_guid<M: Model>() -> String {
    guid_hash(&xml::<M>("", false))
}

/// The GUID fmi2Instantiate compares the importer's against: [`Model::GUID`] when the model
/// embedded one at build time, else [`table_guid`]. The two agree unless the embedded one
/// was hashed from a stale `modelDescription.xml`.
pub fn guid<M: Model>() -> String {
    M::GUID.map_or_else(table_guid::<M>, str::to_owned)
}

/// The GUID of a `modelDescription.xml` that [`model_description`] wrote: its `guid`
/// attribute emptied and its `dependencies` attributes dropped, then hashed as
/// [`table_guid`] does, so a build script can embed the GUID of the committed XML
/// ([`Model::GUID`]) without the variable table. `None` when the text has no `guid`
/// attribute on `fmiModelDescription`.
pub fn guid_of_model_description(xml: &str) -> Option<String> {
    const ATTRIBUTE: &str = " guid=\"";
    const DEPENDENCIES: &str = " dependencies=\"";
    let root = xml.find("<fmiModelDescription ")?;
    let value = root + xml[root..].find(ATTRIBUTE)? + ATTRIBUTE.len();
    let end = value + xml[value..].find('"')?;
    let mut text = format!("{}{}", &xml[..value], &xml[end..]);
    while let Some(at) = text.find(DEPENDENCIES) {
        let close = at + DEPENDENCIES.len() + text[at + DEPENDENCIES.len()..].find('"')?;
        text.replace_range(at..=close, "");
    }
    Some(guid_hash(&text))
}

fn guid_hash(xml_without_guid: &str) -> String {
    guid_string(fnv1a_128(xml_without_guid.as_bytes()))
}

/// The continuous states: (row of `x`, row of `der(x)`) for each `der(x)` row of the
/// table whose `x` is a row too, in the order of the `der(x)` rows (the state order).
pub fn state_rows<M>(table: &[Variable<M>]) -> Vec<(usize, usize)> {
    table
        .iter()
        .enumerate()
        .filter_map(|(d, v)| {
            let x = v.name.strip_prefix("der(")?.strip_suffix(')')?;
            let s = table.iter().position(|w| w.name == x)?;
            Some((s, d))
        })
        .collect()
}

/// The complete `modelDescription.xml`.
pub fn model_description<M: Model>() -> String {
    xml::<M>(&table_guid::<M>(), true)
}

/// XML-escapes text and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' | '\r' | '\t' => {
                let _ = write!(out, "&#{};", c as u32);
            }
            // Other control characters are not allowed in XML 1.0 at all.
            c if (c as u32) < 0x20 => {}
            c => out.push(c),
        }
    }
    out
}

/// Shortest round-trip decimal; exponent form outside a readable range (valid xs:double).
pub fn real_text(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_text(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_text(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The start value of `v` in `model`, as XML attribute text.
fn start_text<M>(v: &Variable<M>, model: &M) -> String {
    match &v.accessor {
        Accessor::Real { get, .. } => real_text(get(model)),
        Accessor::Integer { get, .. } | Accessor::Enumeration { get, .. } => get(model).to_string(),
        Accessor::Boolean { get, .. } => get(model).to_string(),
        Accessor::String { get, .. } => escape(get(model)),
    }
}

fn enum_type_name<M>(v: &Variable<M>) -> Option<&'static str> {
    match &v.accessor {
        Accessor::Enumeration { ty, .. } => Some(ty.name),
        _ => None,
    }
}

/// 1-based ScalarVariable indices of the ModelStructure lists.
pub fn outputs<M: Model>() -> Vec<usize> {
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k + 1)
        .collect()
}

/// Outputs with initial approx/calculated, calculated parameters, and the continuous
/// states and derivatives with initial approx/calculated (FMI 2.0 section 2.2.8).
pub fn initial_unknowns<M: Model>() -> Vec<usize> {
    let calculated = |v: &Variable<M>| {
        matches!(
            v.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        )
    };
    let vars = M::variables();
    let states = state_rows(&vars);
    let is_state = |k: usize| states.iter().any(|(s, d)| *s == k || *d == k);
    vars.iter()
        .enumerate()
        .filter(|(k, v)| {
            (v.causality == Causality::Output && calculated(v))
                || v.causality == Causality::CalculatedParameter
                || (is_state(*k) && calculated(v))
        })
        .map(|(k, _)| k + 1)
        .collect()
}

/// 1-based indices of the `der(x)` rows (ModelStructure/Derivatives), in state order.
pub fn derivatives<M: Model>() -> Vec<usize> {
    state_rows(&M::variables())
        .iter()
        .map(|(_, d)| d + 1)
        .collect()
}

/// The `dependencies` of each unknown of Outputs and Derivatives, as 1-based indices of
/// the knowns (continuous states and continuous Real inputs), probed from the model (see
/// [`crate::jacobian`]); None for every unknown when the model gives no probes, and for
/// non-Real outputs (each may then depend on every known).
pub fn dependencies<M: Model>() -> Result<HashMap<usize, Vec<usize>>, String> {
    let probes = M::structure_probes();
    let mut deps = HashMap::new();
    if probes.is_empty() {
        return Ok(deps);
    }
    let table = M::variables();
    let known_rows = crate::jacobian::structure_knowns(&table);
    let unknowns: Vec<usize> = outputs::<M>()
        .into_iter()
        .chain(derivatives::<M>())
        .map(|k| k - 1)
        .filter(|r| matches!(table[*r].accessor, Accessor::Real { .. }))
        .collect();
    let pattern = crate::jacobian::sparsity(&probes, &table, &known_rows, &unknowns)?;
    for (u, row) in unknowns.iter().zip(pattern) {
        let mut on: Vec<usize> = known_rows
            .iter()
            .zip(row)
            .filter(|(_, nz)| *nz)
            .map(|(k, _)| k + 1)
            .collect();
        on.sort_unstable();
        deps.insert(u + 1, on);
    }
    Ok(deps)
}

fn xml<M: Model>(guid: &str, with_dependencies: bool) -> String {
    let vars = M::variables();
    let start = M::new(&start_context());
    let states = state_rows(&vars);
    let n_indicators = if M::MODEL_EXCHANGE {
        M::number_of_event_indicators()
    } else {
        0
    };
    // A model without probes, or whose probing fails (its test says why), declares none.
    // A setter that panics while probed (a test build's panic-injection input) leaves the
    // dependencies out, like any other probing failure.
    let deps = if with_dependencies {
        std::panic::catch_unwind(dependencies::<M>)
            .ok()
            .and_then(Result::ok)
            .unwrap_or_default()
    } else {
        HashMap::new()
    };
    let mut x = String::new();
    let e = escape;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="{n_indicators}">"#,
        e(M::MODEL_NAME),
        e(guid),
        e(M::DESCRIPTION),
        e(M::AUTHOR),
        e(M::VERSION),
        e(concat!("fmi2 crate (Rust) ", env!("CARGO_PKG_VERSION"))),
    );
    // Directional derivatives come with Model Exchange: both need the model's refresh.
    let dd = M::MODEL_EXCHANGE;
    if M::MODEL_EXCHANGE {
        let _ = writeln!(
            x,
            r#"  <ModelExchange modelIdentifier="{}" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="true"/>"#,
            e(M::MODEL_IDENTIFIER)
        );
    }
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="{dd}"/>"#,
        e(M::MODEL_IDENTIFIER)
    );

    let used_units: HashSet<&str> = vars.iter().filter_map(|v| v.unit).collect();
    let units: Vec<_> = M::units()
        .iter()
        .filter(|u| used_units.contains(u.name))
        .collect();
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in units {
            let _ = writeln!(x, r#"    <Unit name="{}">"#, e(u.name));
            x.push_str("      <BaseUnit");
            for (name, exp) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
                .iter()
                .zip(u.base)
            {
                if exp != 0 {
                    let _ = write!(x, r#" {name}="{exp}""#);
                }
            }
            if u.factor != 1.0 {
                let _ = write!(x, r#" factor="{}""#, real_text(u.factor));
            }
            x.push_str("/>\n");
            for d in u.display {
                let _ = write!(
                    x,
                    r#"      <DisplayUnit name="{}" factor="{}""#,
                    e(d.name),
                    real_text(d.factor)
                );
                if d.offset != 0.0 {
                    let _ = write!(x, r#" offset="{}""#, real_text(d.offset));
                }
                x.push_str("/>\n");
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    let used_types: HashSet<&str> = vars.iter().filter_map(enum_type_name).collect();
    let types: Vec<_> = M::enum_types()
        .iter()
        .filter(|t| used_types.contains(t.name))
        .collect();
    if !types.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for t in types {
            let _ = writeln!(
                x,
                r#"    <SimpleType name="{}" description="{}">"#,
                e(t.name),
                e(t.description)
            );
            x.push_str("      <Enumeration>\n");
            for (value, name, description) in t.items {
                let _ = writeln!(
                    x,
                    r#"        <Item name="{}" value="{value}" description="{}"/>"#,
                    e(name),
                    e(description)
                );
            }
            x.push_str("      </Enumeration>\n    </SimpleType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (name, description) in categories::<M>() {
        let _ = writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            e(name),
            e(description)
        );
    }
    x.push_str("  </LogCategories>\n");

    let d = M::default_experiment();
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        real_text(d.start_time),
        real_text(d.stop_time),
        real_text(d.tolerance),
        real_text(d.step_size)
    );

    x.push_str("  <ModelVariables>\n");
    for (k, v) in vars.iter().enumerate() {
        let _ = write!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
            k + 1,
            e(v.name),
            v.vr
        );
        if !v.description.is_empty() {
            let _ = write!(x, r#" description="{}""#, e(v.description));
        }
        let _ = write!(
            x,
            r#" causality="{}" variability="{}""#,
            causality_text(v.causality),
            variability_text(v.variability)
        );
        if let Some(i) = v.effective_initial() {
            let _ = write!(x, r#" initial="{}""#, initial_text(i));
        }
        x.push_str(">\n      <");
        x.push_str(v.accessor.type_name());
        if let Some(t) = enum_type_name(v) {
            let _ = write!(x, r#" declaredType="{}""#, e(t));
        }
        if let Some(u) = v.unit {
            let _ = write!(x, r#" unit="{}""#, e(u));
        }
        if let Some(u) = v.display_unit {
            let _ = write!(x, r#" displayUnit="{}""#, e(u));
        }
        for (attr, bound) in [("min", v.min), ("max", v.max)] {
            if let Some(b) = bound {
                let _ = write!(x, r#" {attr}="{}""#, real_text(b));
            }
        }
        if v.has_start() {
            let _ = write!(x, r#" start="{}""#, start_text(v, &start));
        }
        if let Some((s, _)) = states.iter().find(|(_, d)| *d == k) {
            let _ = write!(x, r#" derivative="{}""#, s + 1);
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    for (element, list) in [
        ("Outputs", outputs::<M>()),
        ("Derivatives", derivatives::<M>()),
        ("InitialUnknowns", initial_unknowns::<M>()),
    ] {
        if list.is_empty() {
            continue;
        }
        // Outputs and Derivatives carry the probed `dependencies`; without them (and for
        // InitialUnknowns, whose knowns are the parameters) each unknown may depend on
        // every known, which is always correct.
        let _ = writeln!(x, "    <{element}>");
        for index in list {
            match deps.get(&index).filter(|_| element != "InitialUnknowns") {
                Some(on) => {
                    let list: Vec<String> = on.iter().map(|k| k.to_string()).collect();
                    let _ = writeln!(
                        x,
                        r#"      <Unknown index="{index}" dependencies="{}"/>"#,
                        list.join(" ")
                    );
                }
                None => {
                    let _ = writeln!(x, r#"      <Unknown index="{index}"/>"#);
                }
            }
        }
        let _ = writeln!(x, "    </{element}>");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

// ---- structured names (FMI 2.0 section 2.2.9, the grammar fmpy checks) ----

/// `name = identifier | "der(" identifier ["," unsignedInteger] ")"`.
pub fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        let id = match inner.rsplit_once(',') {
            Some((id, n)) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => id,
            _ => inner,
        };
        return is_identifier(id);
    }
    is_identifier(name)
}

/// `identifier = B-name [arrayIndices] {"." B-name [arrayIndices]}`.
fn is_identifier(s: &str) -> bool {
    let b = s.as_bytes();
    let mut k = 0;
    loop {
        k = match name_part(b, k) {
            Some(k) => k,
            None => return false,
        };
        if k < b.len() && b[k] == b'[' {
            k = match array_indices(b, k) {
                Some(k) => k,
                None => return false,
            };
        }
        match b.get(k) {
            None => return true,
            Some(b'.') => k += 1,
            Some(_) => return false,
        }
    }
}

/// A B-name (nondigit {digit | nondigit}) or a Q-name ('...' of fmpy's Q-chars and escapes);
/// returns the end.
fn name_part(b: &[u8], mut k: usize) -> Option<usize> {
    let nondigit = |c: u8| c == b'_' || c.is_ascii_alphabetic();
    match *b.get(k)? {
        b'\'' => {
            k += 1;
            let start = k;
            loop {
                match *b.get(k)? {
                    b'\'' if k > start => return Some(k + 1),
                    b'\'' => return None,
                    b'\\' => {
                        if !matches!(
                            *b.get(k + 1)?,
                            b'\''
                                | b'"'
                                | b'?'
                                | b'\\'
                                | b'a'
                                | b'b'
                                | b'f'
                                | b'n'
                                | b'r'
                                | b't'
                                | b'v'
                        ) {
                            return None;
                        }
                        k += 2;
                    }
                    c if c.is_ascii_alphanumeric()
                        || b"_!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(&c) =>
                    {
                        k += 1
                    }
                    _ => return None,
                }
            }
        }
        c if nondigit(c) => {
            k += 1;
            while k < b.len() && (nondigit(b[k]) || b[k].is_ascii_digit()) {
                k += 1;
            }
            Some(k)
        }
        _ => None,
    }
}

/// `"[" unsignedInteger {"," unsignedInteger} "]"`, starting at the '['.
fn array_indices(b: &[u8], mut k: usize) -> Option<usize> {
    k += 1;
    loop {
        let start = k;
        while k < b.len() && b[k].is_ascii_digit() {
            k += 1;
        }
        if k == start {
            return None;
        }
        match *b.get(k)? {
            b',' => k += 1,
            b']' => return Some(k + 1),
            _ => return None,
        }
    }
}

// ---- table checks ----

/// Why this causality/variability/initial combination is illegal in FMI 2.0, if it is.
fn combination_problem<M>(v: &Variable<M>) -> Option<String> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    let legal_pair = match v.variability {
        V::Constant => matches!(v.causality, C::Output | C::Local),
        V::Fixed | V::Tunable => matches!(
            v.causality,
            C::Parameter | C::CalculatedParameter | C::Local
        ),
        V::Discrete => matches!(v.causality, C::Input | C::Output | C::Local),
        V::Continuous => matches!(
            v.causality,
            C::Input | C::Output | C::Local | C::Independent
        ),
    };
    if !legal_pair {
        return Some(format!(
            "causality {:?} with variability {:?} is illegal",
            v.causality, v.variability
        ));
    }
    let allowed: &[I] = match (v.causality, v.variability) {
        (C::Input | C::Independent, _) => &[],
        (_, V::Constant) | (C::Parameter, _) => &[I::Exact],
        (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
            &[I::Approx, I::Calculated]
        }
        _ => &[I::Exact, I::Approx, I::Calculated],
    };
    match v.initial {
        Some(i) if !allowed.contains(&i) => Some(format!(
            "initial {i:?} is illegal for causality {:?}, variability {:?}",
            v.causality, v.variability
        )),
        _ => None,
    }
}

/// Problems of `M`'s variable table, units, types and default experiment, one line each
/// (empty when the table is sound). Tests assert this is empty.
pub fn check_table<M: Model>() -> Vec<String> {
    let vars = M::variables();
    let start = M::new(&start_context());
    let mut p = Vec::new();
    let mut vrs = HashSet::new();
    let mut names = HashSet::new();
    let mut independents = 0;
    for v in &vars {
        let n = v.name;
        if !vrs.insert(v.vr) {
            p.push(format!("{n}: duplicate value reference {}", v.vr));
        }
        if !names.insert(n) {
            p.push(format!("{n}: duplicate name"));
        }
        if !is_structured_name(n) {
            p.push(format!("{n}: not a structured FMI name"));
        }
        p.extend(combination_problem(v).map(|m| format!("{n}: {m}")));
        let is_real = matches!(v.accessor, Accessor::Real { .. });
        if !is_real && v.variability == Variability::Continuous {
            p.push(format!(
                "{n}: a {} variable cannot be continuous",
                v.accessor.type_name()
            ));
        }
        if v.causality == Causality::Independent {
            independents += 1;
            if !is_real || v.accessor.has_setter() {
                p.push(format!(
                    "{n}: the independent variable must be a Real without setter"
                ));
            }
        }
        let writable = v.causality == Causality::Input
            || settable(v, crate::instance::State::Instantiated)
            || settable(v, crate::instance::State::StepComplete);
        if writable != v.accessor.has_setter() {
            p.push(format!(
                "{n}: setter {} but the variable is {}settable",
                if v.accessor.has_setter() {
                    "given"
                } else {
                    "missing"
                },
                if writable { "" } else { "not " }
            ));
        }
        // Range and start.
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                p.push(format!("{n}: min {lo} > max {hi}"));
            }
        }
        let value = match &v.accessor {
            Accessor::Real { get, .. } => Some(get(&start)),
            Accessor::Integer { get, .. } | Accessor::Enumeration { get, .. } => {
                Some(f64::from(get(&start)))
            }
            _ => None,
        };
        if let Some(x) = value.filter(|_| v.has_start()) {
            if !x.is_finite() {
                p.push(format!("{n}: start {x} is not finite"));
            } else if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                p.push(format!("{n}: start {x} outside [{:?}, {:?}]", v.min, v.max));
            }
        }
        match &v.accessor {
            Accessor::Real { .. } => {}
            Accessor::Integer { .. } => {
                if [v.min, v.max]
                    .iter()
                    .flatten()
                    .any(|b| b.fract() != 0.0 || b.abs() > f64::from(i32::MAX))
                {
                    p.push(format!("{n}: Integer min/max must be 32-bit integers"));
                }
            }
            Accessor::Enumeration { ty, get, .. } => {
                if !M::enum_types().iter().any(|t| std::ptr::eq(*t, *ty)) {
                    p.push(format!(
                        "{n}: enumeration type {} not in Model::enum_types()",
                        ty.name
                    ));
                }
                if v.has_start() && !ty.items.iter().any(|(value, _, _)| *value == get(&start)) {
                    p.push(format!(
                        "{n}: start {} is not an item of {}",
                        get(&start),
                        ty.name
                    ));
                }
            }
            Accessor::Boolean { .. } | Accessor::String { .. } => {
                if v.min.is_some() || v.max.is_some() {
                    p.push(format!(
                        "{n}: a {} variable has no min/max",
                        v.accessor.type_name()
                    ));
                }
            }
        }
        // Units.
        if (v.unit.is_some() || v.display_unit.is_some()) && !is_real {
            p.push(format!("{n}: only Real variables have units"));
        }
        if let Some(u) = v.unit {
            match M::units().iter().find(|x| x.name == u) {
                None => p.push(format!("{n}: unit {u} not declared in Model::units()")),
                Some(unit) => {
                    if let Some(d) = v.display_unit {
                        if !unit.display.iter().any(|x| x.name == d) {
                            p.push(format!("{n}: display unit {d} not declared under unit {u}"));
                        }
                    }
                }
            }
        } else if let Some(d) = v.display_unit {
            p.push(format!("{n}: display unit {d} without a unit"));
        }
    }
    if independents > 1 {
        p.push(format!(
            "{independents} independent variables (at most one)"
        ));
    }
    let mut unit_names = HashSet::new();
    for u in M::units() {
        if !unit_names.insert(u.name) {
            p.push(format!("unit {}: declared twice", u.name));
        }
        let mut display = HashSet::new();
        for d in u.display {
            if !display.insert(d.name)
                || !d.factor.is_finite()
                || d.factor == 0.0
                || !d.offset.is_finite()
            {
                p.push(format!(
                    "unit {}: display unit {} duplicate or with a bad factor/offset",
                    u.name, d.name
                ));
            }
        }
    }
    let mut type_names = HashSet::new();
    for t in M::enum_types() {
        if !type_names.insert(t.name) {
            p.push(format!("type {}: declared twice", t.name));
        }
        if names.contains(t.name) {
            p.push(format!("type {}: clashes with a variable name", t.name));
        }
        let mut items = HashSet::new();
        let mut item_names = HashSet::new();
        if t.items.is_empty() {
            p.push(format!("type {}: no items", t.name));
        }
        for (value, name, _) in t.items {
            if !items.insert(*value) || !item_names.insert(*name) {
                p.push(format!("type {}: item {value} {name} duplicate", t.name));
            }
        }
    }
    let d = M::default_experiment();
    if !(d.start_time.is_finite()
        && d.stop_time > d.start_time
        && d.tolerance > 0.0
        && d.step_size > 0.0
        && d.step_size.is_finite()
        && d.stop_time.is_finite())
    {
        p.push(format!("default experiment {d:?} is not sound"));
    }
    let mut category_names = HashSet::new();
    for (name, _) in M::log_categories() {
        if !category_names.insert(name) {
            p.push(format!("log category {name}: declared twice"));
        }
    }
    p
}

// ---- generated reference ----

fn md(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The variable and parameter reference page (Markdown), in table order.
pub fn reference_markdown<M: Model>() -> String {
    let start = M::new(&start_context());
    let mut out = String::new();
    let _ = writeln!(out, "# {} variables\n", md(M::MODEL_NAME));
    let _ = writeln!(
        out,
        "Generated from the variable table of `{}` (FMI 2.0 Co-Simulation, GUID `{}`).\n",
        md(M::MODEL_IDENTIFIER),
        table_guid::<M>()
    );
    out.push_str(
        "| Name | Causality | Variability | Type | Unit | Min | Max | Start | Description |\n",
    );
    out.push_str("|---|---|---|---|---|---|---|---|---|\n");
    for v in &M::variables() {
        let bound = |b: Option<f64>| b.map(real_text).unwrap_or_default();
        let ty = match &v.accessor {
            Accessor::Enumeration { ty, .. } => ty.name,
            a => a.type_name(),
        };
        let start_value = if v.has_start() {
            match &v.accessor {
                Accessor::Enumeration { ty, get, .. } => {
                    let x = get(&start);
                    let item = ty
                        .items
                        .iter()
                        .find(|(value, _, _)| *value == x)
                        .map_or("?", |(_, name, _)| name);
                    format!("{x} ({item})")
                }
                Accessor::String { get, .. } => format!("\"{}\"", get(&start)),
                _ => start_text(v, &start),
            }
        } else {
            String::new()
        };
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} (shown in {d})"),
            (Some(u), None) => u.to_owned(),
            _ => String::new(),
        };
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |",
            md(v.name),
            causality_text(v.causality),
            variability_text(v.variability),
            ty,
            md(&unit),
            bound(v.min),
            bound(v.max),
            md(&start_value),
            md(v.description)
        );
    }
    let types: Vec<_> = M::enum_types().iter().collect();
    if !types.is_empty() {
        out.push_str("\n## Enumerations\n");
        for t in types {
            let _ = writeln!(out, "\n`{}`: {}\n", md(t.name), md(t.description));
            for (value, name, description) in t.items {
                let _ = writeln!(out, "- {value} `{}`: {}", md(name), md(description));
            }
        }
    }
    out
}
