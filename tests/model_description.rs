//! The committed model description and variable reference are exactly what the variable
//! table generates (regenerate both with `tools/build-fmu`), and the table is well formed.

use std::path::Path;

fn committed(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

#[test]
fn committed_model_description_is_not_stale() {
    assert!(
        committed("modelDescription/modelDescription.xml") == chassis::model_description_xml(),
        "modelDescription/modelDescription.xml is stale: run tools/build-fmu and commit it"
    );
}

#[test]
fn committed_variable_reference_is_not_stale() {
    assert!(
        committed("docs/variables.md") == chassis::variable_reference_markdown(),
        "docs/variables.md is stale: run tools/build-fmu and commit it"
    );
}

/// fmi2Instantiate checks the GUID build.rs hashed from the committed XML: it must be the
/// one the table gives, or the FMU would refuse the GUID of its own packaged XML.
#[test]
fn embedded_guid_is_the_tables() {
    assert_eq!(
        <chassis::Chassis as fmi2::model::Model>::GUID,
        Some(fmi2::description::table_guid::<chassis::Chassis>().as_str()),
        "the GUID embedded from modelDescription/modelDescription.xml is stale: run tools/build-fmu and commit it"
    );
}

#[test]
fn variable_table_is_well_formed() {
    let problems = fmi2::description::check_table::<chassis::Chassis>();
    assert!(
        problems.is_empty(),
        "variable table problems:\n{}",
        problems.join("\n")
    );
}
