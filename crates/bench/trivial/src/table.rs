//! The variables of Trivial.fmu: the only place they are declared.

use crate::Trivial;
use fmi2::variable::{Accessor, Causality, Initial, Variability, Variable};

/// The variable table: `time`, the input `u` and the output `y`.
pub(crate) fn variables() -> Vec<Variable<Trivial>> {
    vec![
        Variable {
            vr: 0,
            name: "time",
            causality: Causality::Independent,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Simulation time",
            accessor: Accessor::Real {
                get: |m| m.time,
                set: None,
            },
        },
        Variable {
            vr: 1,
            name: "u",
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Input",
            accessor: Accessor::Real {
                get: |m| m.u,
                set: Some(|m, v| {
                    m.u = v;
                    Ok(())
                }),
            },
        },
        Variable {
            vr: 2,
            name: "y",
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Output, the input at the last communication point",
            accessor: Accessor::Real {
                get: |m| m.y,
                set: None,
            },
        },
    ]
}
