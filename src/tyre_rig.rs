//! The tyre rig: the front axle's tyre, as the vehicle runs it, held at a load, slips,
//! camber and speed set as inputs, with its steady-state forces as outputs. No vehicle
//! state takes part (the transient slips are bypassed: the rig gives the law's
//! characteristic, which the transient states relax towards), so the outputs follow the
//! inputs at once, in any mode after instantiation, with no step needed. This is how a
//! tool that reaches the FMU only through FMI reads a tyre's curves (`chassis tyre`): the
//! same law, coefficients and `.tir` file the vehicle drives on.
//!
//! Signs as the tyre crate defines them (ISO 8855 wheel axes): positive slip angle gives
//! positive `F_y`, positive slip ratio drives, positive camber tilts the top of the wheel
//! towards +y. The rig's wheel is the front left one (`TYRESIDE` mirroring applies).

use crate::chassis::Chassis;
use crate::table::real;
use fmi2::variable::{Causality, Initial, Variability, Variable};
use serde::{Deserialize, Serialize};
use tyre::{Side, TyreForces, TyreInput};

/// The rig's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TyreRig {
    /// Vertical load, N.
    pub fz: f64,
    /// Slip ratio, -.
    pub kappa: f64,
    /// Slip angle, rad.
    pub alpha: f64,
    /// Inclination (camber) angle, rad.
    pub gamma: f64,
    /// Wheel-centre speed along the wheel heading, m/s (speed-dependent friction, MF 6.1
    /// `LMUV`).
    pub vx: f64,
}

impl Default for TyreRig {
    fn default() -> Self {
        TyreRig {
            fz: 4000.0,
            kappa: 0.0,
            alpha: 0.0,
            gamma: 0.0,
            vx: 0.0,
        }
    }
}

impl TyreRig {
    /// The front axle's law at the rig's inputs, on the front left wheel, on that wheel's
    /// road surface (`tyre.fl.surface`), nominal friction.
    pub fn forces(&self, m: &Chassis) -> TyreForces {
        let params = &m.sim.params;
        params.tyre[0].forces_on(
            Side::Left,
            &TyreInput {
                fz: self.fz,
                kappa: self.kappa,
                alpha: self.alpha,
                gamma: self.gamma,
                vx: self.vx,
                mu_scale: 1.0,
                surface: params.surface[0],
            },
        )
    }

    /// The front tyre law's nominal load ([`tyre::TyreParams::nominal_load`]); for a law
    /// without one (Burckhardt) the static load of a front wheel, `m g (L - a) / (2 L)`.
    pub fn nominal_load(m: &Chassis) -> f64 {
        let p = &m.sim.params;
        p.tyre[0].nominal_load().unwrap_or_else(|| {
            let v = &p.vehicle;
            v.mass * v.gravity * (v.wheelbase - v.cg_to_front) / (2.0 * v.wheelbase)
        })
    }

    /// First non-finite input, for a restored state.
    pub fn first_non_finite(&self) -> Option<String> {
        [
            ("tyreRig.Fz", self.fz),
            ("tyreRig.slipRatio", self.kappa),
            ("tyreRig.slipAngle", self.alpha),
            ("tyreRig.camber", self.gamma),
            ("tyreRig.speed", self.vx),
        ]
        .iter()
        .find(|(_, x)| !x.is_finite())
        .map(|(n, x)| format!("{n} = {x}"))
    }
}

/// A rig input `m.tyre_rig.<field>`.
macro_rules! rig_input {
    ($vr:expr, $name:expr, $unit:expr, $min:expr, $max:expr, $desc:expr, $f:ident) => {
        real(
            $vr,
            $name,
            Causality::Input,
            Variability::Continuous,
            None,
            $unit,
            (Some($min), Some($max)),
            $desc,
            |m| m.tyre_rig.$f,
            Some(|m, v| {
                m.tyre_rig.$f = v;
                Ok(())
            }),
        )
    };
}

/// A rig output, one field of the forces at the rig's inputs.
macro_rules! rig_output {
    ($vr:expr, $name:expr, $unit:expr, $desc:expr, $f:ident) => {
        real(
            $vr,
            $name,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            $unit,
            (None, None),
            $desc,
            |m| m.tyre_rig.forces(m).$f,
            None,
        )
    };
}

/// The rig's rows of the variable table (value references 6400-6499).
#[rustfmt::skip]
pub fn rows() -> Vec<Variable<Chassis>> {
    vec![
        rig_input!(6400, "tyreRig.Fz", "N", 0.0, 1e5, "Tyre rig: vertical load on the front axle's tyre (no vehicle involved)", fz),
        rig_input!(6401, "tyreRig.slipRatio", "", -1.0, 1.0, "Tyre rig: slip ratio, positive driving", kappa),
        rig_input!(6402, "tyreRig.slipAngle", "rad", -1.5, 1.5, "Tyre rig: slip angle, positive gives positive Fy", alpha),
        rig_input!(6403, "tyreRig.camber", "rad", -0.5, 0.5, "Tyre rig: inclination angle, positive top of the wheel to the left", gamma),
        rig_input!(6404, "tyreRig.speed", "m/s", 0.0, 200.0, "Tyre rig: wheel speed (speed-dependent friction)", vx),
        rig_output!(6410, "tyreRig.Fx", "N", "Tyre rig: steady-state longitudinal force of the front axle's tyre law at the rig inputs", fx),
        rig_output!(6411, "tyreRig.Fy", "N", "Tyre rig: steady-state lateral force at the rig inputs", fy),
        rig_output!(6412, "tyreRig.Mz", "N.m", "Tyre rig: steady-state aligning moment at the rig inputs", mz),
        real(6420, "tyreRig.nominalLoad", Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated), "N", (None, None),
             "Tyre rig: nominal load of the front axle's tyre law (FNOMIN; Burckhardt: the static front wheel load)", TyreRig::nominal_load, None),
        rig_output!(6413, "tyreRig.muPeak", "", "Tyre rig: peak friction coefficient available at the rig inputs", mu_peak),
    ]
}
