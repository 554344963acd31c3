//! Suspension parameters per axle (value references 1000-1499 front, 1500-1999 rear):
//! architecture, geometry, springs (linear, progressive, table, air), dampers.

use super::*;
use vehicle::{SpringKind, SuspensionKind};

/// Suspension parameters of axle `$i` named `$ax`, value references from `$b`.
#[rustfmt::skip]
macro_rules! suspension {
    ($i:tt, $ax:literal, $b:expr) => {
        vec![
            enum_par($b, concat!("susp.", $ax, ".kind"), SuspensionKind::enum_type(), "Suspension architecture", |m| code(m.sim.params.susp[$i].kind), |m, v| {
                m.sim.params.susp[$i].kind = decode(v)?;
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
            e!($b + 10, concat!("susp.", $ax, ".spring.kind"), SpringKind, "Spring characteristic", susp[$i].spring.kind),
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
                    get: |m| m.sim.params.susp[$i].spring.table_points as i32,
                    set: Some(|m, v| {
                        m.sim.params.susp[$i].spring.table_points = v.max(0) as usize;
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
                    get: |m| m.sim.params.susp[$i].spring.air.levelling,
                    set: Some(|m, v| {
                        m.sim.params.susp[$i].spring.air.levelling = v;
                        Ok(())
                    }),
                },
            },
            p!($b + 50, concat!("susp.", $ax, ".damperBump"), "N.s/m", 0.0, 1e7, "Damper coefficient in bump (compression)", susp[$i].damper.bump),
            p!($b + 51, concat!("susp.", $ax, ".damperRebound"), "N.s/m", 0.0, 1e7, "Damper coefficient in rebound (extension)", susp[$i].damper.rebound),
        ]
    };
}

/// The suspension rows of both axles.
pub(super) fn rows() -> Vec<Variable<M>> {
    let mut t = Vec::new();
    t.extend(suspension!(0, "front", 1000));
    t.extend(suspension!(1, "rear", 1500));
    t
}
