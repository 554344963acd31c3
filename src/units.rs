//! Units of the variable table (SI inside) and the display units offered to importers.
//! Exponents in the FMI order kg, m, s, A, K, mol, cd, rad.

use fmi2::variable::{DisplayUnit, Unit};

const DEG: f64 = 180.0 / std::f64::consts::PI;

const fn unit(name: &'static str, base: [i32; 8], display: &'static [DisplayUnit]) -> Unit {
    Unit {
        name,
        base,
        factor: 1.0,
        display,
    }
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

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
    unit("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], &[du("deg/s2", DEG)]),
    unit("1/rad", [0, 0, 0, 0, 0, 0, 0, -1], &[]),
    unit("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]),
    unit("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]),
    unit("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0], &[]),
    unit("N", [1, 1, -2, 0, 0, 0, 0, 0], &[du("kN", 1e-3)]),
    unit("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[du("N/mm", 1e-3)]),
    unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
    unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
    unit(
        "N.m/rad",
        [1, 2, -2, 0, 0, 0, 0, -1],
        &[du("N.m/deg", 1.0 / DEG)],
    ),
    unit(
        "N/rad",
        [1, 1, -2, 0, 0, 0, 0, -1],
        &[du("N/deg", 1.0 / DEG)],
    ),
    unit(
        "rad/N",
        [-1, -1, 2, 0, 0, 0, 0, 1],
        &[du("deg/kN", DEG * 1e3)],
    ),
    unit("Pa", [1, -1, -2, 0, 0, 0, 0, 0], &[du("bar", 1e-5)]),
    unit("m2", [0, 2, 0, 0, 0, 0, 0, 0], &[]),
    unit("Hz", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
    unit("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
    unit("1/s2", [0, 0, -2, 0, 0, 0, 0, 0], &[]),
    // Gradients per lateral acceleration (understeer, roll): rad per m/s2, shown in deg/g.
    unit(
        "rad.s2/m",
        [0, -1, 2, 0, 0, 0, 0, 1],
        &[du("deg/g", DEG * 9.80665)],
    ),
    unit("s/m", [0, -1, 1, 0, 0, 0, 0, 0], &[]),
    unit("N.s2/m2", [1, -1, 0, 0, 0, 0, 0, 0], &[]),
];
