//! modelDescription.xml, GUID, table checks and the reference page, on the toy.

mod toy;

use fmi2::api;
use fmi2::description::{escape, initial_unknowns, is_structured_name, outputs, real_text};
use fmi2::description::{guid_of_model_description, table_guid};
use fmi2::log::MemorySink;
use fmi2::model::{DefaultExperiment, InstantiateContext, Log, Model, StepError};
use fmi2::types::fmi2Type;
use fmi2::variable::{
    Accessor, Causality as C, EnumType, Initial, Unit, Variability as V, Variable,
};
use fmi2::{check_table, guid, model_description, reference_markdown};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::process::Command;
use toy::*;

/// fmpy's Python: `FMPY_PYTHON`, else the workspace's `.venv`.
fn fmpy_python() -> PathBuf {
    if let Some(p) = std::env::var_os("FMPY_PYTHON") {
        return p.into();
    }
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../.venv/bin/python");
    assert!(
        p.exists(),
        "fmpy not found at {}: create the venv with fmpy (the project's setup) or set FMPY_PYTHON",
        p.display()
    );
    p
}

#[test]
fn toy_table_is_sound() {
    assert_eq!(check_table::<Toy>(), Vec::<String>::new());
}

#[test]
fn xml_passes_fmpy_schema_and_validation() {
    let dir = std::env::temp_dir().join(format!("fmi2-description-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("modelDescription.xml");
    std::fs::write(&path, model_description::<Toy>()).unwrap();
    let script = "import sys\n\
from fmpy.model_description import read_model_description\n\
from fmpy.validation import validate_model_description\n\
md = read_model_description(sys.argv[1], validate=True)\n\
problems = validate_model_description(md, validate_variable_names=True, validate_model_structure=True)\n\
print(md.guid)\n\
print('\\n'.join(problems))\n\
sys.exit(1 if problems else 0)\n";
    let out = Command::new(fmpy_python())
        .arg("-c")
        .arg(script)
        .arg(&path)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(stdout.lines().next(), Some(guid::<Toy>().as_str()));
}

/// What a build script hashes from the committed XML is the GUID the table gives; any other
/// change to the XML changes it.
#[test]
fn guid_of_a_written_model_description_is_the_tables() {
    let xml = model_description::<Toy>();
    assert_eq!(guid_of_model_description(&xml), Some(table_guid::<Toy>()));
    assert_eq!(table_guid::<Toy>(), guid::<Toy>()); // the toy embeds none
    let edited = xml.replacen("causality=", "causality =", 1);
    let other = guid_of_model_description(&edited).unwrap();
    assert_ne!(other, table_guid::<Toy>());
    assert_eq!(other.len(), 38);
    assert_eq!(
        guid_of_model_description("<fmiModelDescription fmiVersion=\"2.0\">"),
        None
    );
    assert_eq!(guid_of_model_description("not xml"), None);
}

#[test]
fn guid_is_stable_braced_and_in_the_xml() {
    let g = guid::<Toy>();
    assert_eq!(g, guid::<Toy>());
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    assert_eq!(g.matches('-').count(), 4);
    assert!(model_description::<Toy>().contains(&format!("guid=\"{g}\"")));
    // The GUID instantiate checks is this one.
    let c = api::instantiate_with_sink::<Toy>(
        Some("a"),
        fmi2Type::fmi2CoSimulation,
        Some(&g),
        None,
        Box::new(MemorySink::default()),
        false,
    );
    assert!(!c.is_null());
    unsafe { api::fmi2FreeInstance::<Toy>(c) };
}

/// The value of attribute `attr` in the element that follows `name="<name>"`.
fn attribute(xml: &str, name: &str, attr: &str) -> Option<String> {
    let at = xml.find(&format!("name=\"{name}\""))?;
    let element_end = at + xml[at..].find("</ScalarVariable>")?;
    let body = &xml[at..element_end];
    let k = body.find(&format!(" {attr}=\""))? + attr.len() + 3;
    Some(body[k..k + body[k..].find('"')?].to_owned())
}

#[test]
fn xml_start_values_are_the_binary_start_values() {
    let xml = model_description::<Toy>();
    let i = Inst::new();
    i.init();
    // After initialisation, exact variables still hold their start values.
    for (name, vr) in [
        ("spring.mass", VR_MASS),
        ("spring.k", VR_K),
        ("body.x", VR_X),
        ("body.v", VR_V),
        ("input.F", VR_F),
        ("limit.x", VR_LIMIT),
    ] {
        let start: f64 = attribute(&xml, name, "start").unwrap().parse().unwrap();
        assert_eq!(start.to_bits(), i.real(vr).to_bits(), "{name}");
    }
    assert_eq!(
        attribute(&xml, "solver.substeps", "start"),
        Some(i.get_integer(VR_SUBSTEPS).1.to_string())
    );
    assert_eq!(
        attribute(&xml, "solver.method", "start"),
        Some("1".to_owned())
    );
    assert_eq!(
        attribute(&xml, "solver.method", "declaredType"),
        Some("Integrator".to_owned())
    );
    assert_eq!(attribute(&xml, "label", "start"), i.get_string(VR_LABEL).1);
    assert_eq!(
        attribute(&xml, "input.frozen", "start"),
        Some("false".to_owned())
    );
    // No start for calculated variables and the independent variable; no initial for inputs.
    for name in [
        "time",
        "body.a",
        "spring.omega",
        "solver.steps",
        "info.resources",
    ] {
        assert_eq!(attribute(&xml, name, "start"), None, "{name}");
    }
    for name in ["time", "input.F", "input.frozen"] {
        assert_eq!(attribute(&xml, name, "initial"), None, "{name}");
    }
}

#[test]
fn model_structure_lists_outputs_and_initial_unknowns_by_index() {
    assert_eq!(outputs::<Toy>(), vec![7, 8, 9, 15, 16]);
    // Outputs with initial calculated, and the calculated parameter; not the exact outputs.
    assert_eq!(initial_unknowns::<Toy>(), vec![9, 10, 15, 16]);
    let xml = model_description::<Toy>();
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<TypeDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let positions: Vec<usize> = order.iter().map(|e| xml.find(e).unwrap()).collect();
    assert!(
        positions.windows(2).all(|w| w[0] < w[1]),
        "schema element order"
    );
}

#[test]
fn units_only_those_used_with_display_units() {
    let xml = model_description::<Toy>();
    assert!(xml.contains(r#"<BaseUnit s="-1" rad="1"/>"#));
    assert!(xml.contains(r#"<DisplayUnit name="mm" factor="1000"/>"#));
    assert!(xml.contains(r#"<Real unit="m" displayUnit="mm" start="0.1"/>"#));
}

#[test]
fn structured_names() {
    for ok in [
        "a",
        "body.roll",
        "tyre.fl.Fz",
        "_x1",
        "a[1]",
        "a[1,2].b",
        "der(x)",
        "der(a.b,2)",
        "'quoted name'.x",
        "x.'a\\'b'",
    ] {
        assert!(is_structured_name(ok), "{ok}");
    }
    for bad in [
        "", "1a", "a.", ".a", "a..b", "a b", "a[", "a[]", "a[x]", "der(1)", "tyre-fl", "''",
        "a.'b", "körper", "'é'", "'a\"b'", "'a`b'",
    ] {
        assert!(!is_structured_name(bad), "{bad}");
    }
}

#[test]
fn escaping_and_number_text() {
    assert_eq!(
        escape("a<b & \"c\" 'd'>\n"),
        "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;&#10;"
    );
    assert_eq!(escape("bell\u{7}"), "bell");
    for x in [
        0.0,
        0.1,
        1.0,
        -2.5,
        1e-7,
        1e300,
        123456.789,
        f64::MIN_POSITIVE,
        1.0 / 3.0,
    ] {
        assert_eq!(
            real_text(x).parse::<f64>().unwrap().to_bits(),
            x.to_bits(),
            "{x}"
        );
    }
    assert_eq!(real_text(1000.0), "1000");
    assert_eq!(real_text(1e-6), "1e-6");
}

#[test]
fn reference_markdown_lists_every_variable() {
    let md = reference_markdown::<Toy>();
    assert!(md.starts_with("# Toy variables"));
    for v in Toy::variables() {
        assert!(md.contains(&format!("| `{}` |", v.name)), "{}", v.name);
    }
    assert!(
        md.contains("| `spring.mass` | parameter | fixed | Real | kg | 0.1 | 100 | 1 | Mass |"),
        "{md}"
    );
    assert!(
        md.contains("| `solver.method` | parameter | fixed | Integrator |  |  |  | 1 (euler) |")
    );
    assert!(md.contains("| `label` | parameter | fixed | String |  |  |  | \"toy\" |"));
    assert!(md.contains("- 2 `midpoint`: Explicit midpoint"));
}

// ---- a model whose table breaks every rule check_table knows ----

#[derive(Clone, Serialize, Deserialize)]
struct Bad(f64, i32);

static UNDECLARED: EnumType = EnumType {
    name: "Undeclared",
    description: "",
    items: &[(1, "a", ""), (1, "a", "")],
};
static BAD_UNITS: [Unit; 2] = [
    Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
];

fn row(
    vr: u32,
    name: &'static str,
    causality: C,
    variability: V,
    initial: Option<Initial>,
    accessor: Accessor<Bad>,
) -> Variable<Bad> {
    Variable {
        vr,
        name,
        causality,
        variability,
        initial,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description: "",
        accessor,
    }
}

fn real_rw() -> Accessor<Bad> {
    Accessor::Real {
        get: |b| b.0,
        set: Some(|b, x| {
            b.0 = x;
            Ok(())
        }),
    }
}

fn bad_table() -> Vec<Variable<Bad>> {
    vec![
        row(
            1,
            "ok.param",
            C::Parameter,
            V::Fixed,
            Some(Initial::Exact),
            real_rw(),
        ),
        row(1, "dup.vr", C::Parameter, V::Fixed, None, real_rw()),
        row(2, "ok.param", C::Input, V::Continuous, None, real_rw()),
        row(
            3,
            "1bad name",
            C::Local,
            V::Continuous,
            None,
            Accessor::Real {
                get: |b| b.0,
                set: None,
            },
        ),
        row(4, "constant.input", C::Input, V::Constant, None, real_rw()),
        row(
            5,
            "param.calculated",
            C::Parameter,
            V::Fixed,
            Some(Initial::Calculated),
            real_rw(),
        ),
        row(
            6,
            "int.continuous",
            C::Output,
            V::Continuous,
            None,
            Accessor::Integer {
                get: |b| b.1,
                set: None,
            },
        ),
        Variable {
            min: Some(2.0),
            max: Some(1.0),
            ..row(7, "range.inverted", C::Parameter, V::Fixed, None, real_rw())
        },
        Variable {
            min: Some(5.0),
            ..row(
                8,
                "start.below.min",
                C::Parameter,
                V::Fixed,
                None,
                real_rw(),
            )
        },
        Variable {
            unit: Some("kg"),
            ..row(
                9,
                "unit.undeclared",
                C::Parameter,
                V::Fixed,
                None,
                real_rw(),
            )
        },
        Variable {
            unit: Some("m"),
            display_unit: Some("mm"),
            ..row(
                10,
                "display.undeclared",
                C::Parameter,
                V::Fixed,
                None,
                real_rw(),
            )
        },
        row(
            11,
            "no.setter",
            C::Parameter,
            V::Tunable,
            None,
            Accessor::Real {
                get: |b| b.0,
                set: None,
            },
        ),
        row(
            12,
            "output.setter",
            C::Output,
            V::Continuous,
            Some(Initial::Calculated),
            real_rw(),
        ),
        row(
            13,
            "enum.undeclared",
            C::Parameter,
            V::Fixed,
            None,
            Accessor::Enumeration {
                ty: &UNDECLARED,
                get: |b| b.1,
                set: Some(|b, x| {
                    b.1 = x;
                    Ok(())
                }),
            },
        ),
        row(
            14,
            "t1",
            C::Independent,
            V::Continuous,
            None,
            Accessor::Real {
                get: |b| b.0,
                set: None,
            },
        ),
        row(
            15,
            "t2",
            C::Independent,
            V::Continuous,
            None,
            Accessor::Real {
                get: |b| b.0,
                set: None,
            },
        ),
        Variable {
            min: Some(0.5),
            ..row(
                16,
                "int.fraction",
                C::Parameter,
                V::Fixed,
                None,
                Accessor::Integer {
                    get: |b| b.1,
                    set: Some(|b, x| {
                        b.1 = x;
                        Ok(())
                    }),
                },
            )
        },
    ]
}

impl Model for Bad {
    const MODEL_NAME: &'static str = "Bad";
    const MODEL_IDENTIFIER: &'static str = "Bad";
    const DESCRIPTION: &'static str = "";
    const VERSION: &'static str = "0";
    const AUTHOR: &'static str = "";
    fn variables() -> Vec<Variable<Self>> {
        bad_table()
    }
    fn units() -> &'static [Unit] {
        &BAD_UNITS
    }
    fn enum_types() -> &'static [&'static EnumType] {
        &[]
    }
    fn log_categories() -> &'static [(&'static str, &'static str)] {
        &[("logX", ""), ("logX", "")]
    }
    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: -1.0,
            tolerance: 1e-6,
            step_size: 0.1,
        }
    }
    fn new(_: &InstantiateContext) -> Self {
        Bad(1.0, 7)
    }
    fn setup_experiment(&mut self, _: Option<f64>, _: f64, _: Option<f64>) {}
    fn exit_initialization(&mut self, _: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn Log) -> Result<(), StepError> {
        Ok(())
    }
    fn time(&self) -> f64 {
        0.0
    }
}

#[test]
fn check_table_names_every_problem() {
    let problems = check_table::<Bad>();
    let expect = [
        "dup.vr: duplicate value reference 1",
        "ok.param: duplicate name",
        "1bad name: not a structured FMI name",
        "constant.input: causality Input with variability Constant is illegal",
        "param.calculated: initial Calculated is illegal for causality Parameter",
        "int.continuous: a Integer variable cannot be continuous",
        "range.inverted: min 2 > max 1",
        "start.below.min: start 1 outside",
        "unit.undeclared: unit kg not declared",
        "display.undeclared: display unit mm not declared under unit m",
        "no.setter: setter missing but the variable is settable",
        "output.setter: setter given but the variable is not settable",
        "enum.undeclared: enumeration type Undeclared not in Model::enum_types()",
        "enum.undeclared: start 7 is not an item of Undeclared",
        "2 independent variables",
        "int.fraction: Integer min/max must be 32-bit integers",
        "unit m: declared twice",
        "log category logX: declared twice",
        "default experiment",
    ];
    for e in expect {
        assert!(
            problems.iter().any(|p| p.starts_with(e)),
            "missing {e:?} in {problems:#?}"
        );
    }
    assert!(
        !problems
            .iter()
            .any(|p| p.starts_with("ok.param: causality")),
        "{problems:#?}"
    );
}
