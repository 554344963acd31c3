//! Directional derivatives and the Jacobian's sparsity, for any model on this layer.
//!
//! `fmi2GetDirectionalDerivative` is evaluated on copies of the model: the knowns
//! (continuous states, Real inputs) are moved along the seed, the model refreshes its
//! outputs and derivatives ([`Model::refresh`]), and the unknowns are read through the
//! table's getters. The derivative is a central difference refined by one Richardson
//! extrapolation, `D = (4 D(e/2) - D(e)) / 3` with `D(e) = (f(x + e v) - f(x - e v)) / 2e`:
//! truncation error O(e^4), rounding error about 2^-52 |f| / e. With `e` = 1e-5 of each
//! known's scale (its magnitude, at least its nominal or 1) both stay below 1e-10 of the
//! result for a smooth right-hand side. A model whose right-hand side has kinks (contact
//! on/off, friction saturation) gets a one-sided value within `e` of a kink. An input at a
//! bound of its range is moved into the range only (a one-sided second-order difference,
//! error O(e^2)). Written here
//! rather than with a dual-number crate: the models on this layer are plain `f64` code, and
//! a dual-number evaluation would need every model generic over its number type.
//!
//! The sparsity of the ModelStructure `dependencies` is probed the same way with one
//! central difference per known at each of [`Model::structure_probes`]: an unknown depends
//! on a known when the difference is not exactly zero at some probe. A known the model's
//! code for an unknown never reads leaves that unknown bit-identical, so its difference is
//! exactly 0; a dependency that only vanishes in some regime (a wheel off the ground) is
//! found at a probe in another regime.

use crate::model::Model;
use crate::variable::{Accessor, Causality, Variability, Variable};

/// A known of the Jacobian.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    /// Continuous state k (position in the state vector).
    State(usize),
    /// A Real input, by its row in the table.
    Input(usize),
}

/// Row `row` as a known: a continuous state (`states[k].0 == row`) or a continuous Real
/// input with a setter.
pub fn known<M>(table: &[Variable<M>], states: &[(usize, usize)], row: usize) -> Option<Known> {
    if let Some(k) = states.iter().position(|(s, _)| *s == row) {
        return Some(Known::State(k));
    }
    let v = table.get(row)?;
    let settable_real = matches!(v.accessor, Accessor::Real { set: Some(_), .. });
    (v.causality == Causality::Input && v.variability == Variability::Continuous && settable_real)
        .then_some(Known::Input(row))
}

/// Relative size of the difference step against each known's scale.
const STEP: f64 = 1e-5;

/// The scale of each known: |value|, at least its nominal (states) or 1 (inputs).
fn scales<M: Model>(
    model: &M,
    table: &[Variable<M>],
    n_states: usize,
    knowns: &[Known],
) -> Vec<f64> {
    let mut x = vec![0.0; n_states];
    let mut nominal = vec![1.0; n_states];
    model.continuous_states(&mut x);
    model.nominals_of_continuous_states(&mut nominal);
    knowns
        .iter()
        .map(|k| match *k {
            Known::State(j) => x[j].abs().max(nominal[j].abs()).max(f64::MIN_POSITIVE),
            Known::Input(r) => match table[r].accessor {
                Accessor::Real { get, .. } => get(model).abs().max(1.0),
                _ => 1.0,
            },
        })
        .collect()
}

/// A point of the model and the knowns and unknowns (rows) differentiated there.
struct Point<'a, M> {
    model: &'a M,
    table: &'a [Variable<M>],
    n_states: usize,
    knowns: &'a [Known],
    unknowns: &'a [usize],
}

impl<M: Model> Point<'_, M> {
    /// The unknowns at the knowns moved by `e dv`.
    fn values_at(&self, dv: &[f64], e: f64) -> Result<Vec<f64>, String> {
        let mut m = self.model.clone();
        if self.knowns.iter().any(|k| matches!(k, Known::State(_))) {
            let mut x = vec![0.0; self.n_states];
            m.continuous_states(&mut x);
            for (k, d) in self.knowns.iter().zip(dv) {
                if let Known::State(j) = *k {
                    x[j] += e * d;
                }
            }
            m.set_continuous_states(&x)?;
        }
        for (k, d) in self.knowns.iter().zip(dv) {
            if let Known::Input(r) = *k {
                if let Accessor::Real {
                    get,
                    set: Some(set),
                } = self.table[r].accessor
                {
                    let value = get(&m) + e * d;
                    set(&mut m, value).map_err(|msg| format!("{}: {msg}", self.table[r].name))?;
                }
            }
        }
        m.refresh();
        Ok(self
            .unknowns
            .iter()
            .map(|r| match self.table[*r].accessor {
                Accessor::Real { get, .. } => get(&m),
                _ => f64::NAN,
            })
            .collect())
    }

    /// `(f(x + e dv) - f(x - e dv)) / 2e`.
    fn central(&self, dv: &[f64], e: f64) -> Result<Vec<f64>, String> {
        let plus = self.values_at(dv, e)?;
        let minus = self.values_at(dv, -e)?;
        Ok(plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * e))
            .collect())
    }
}

fn n_states<M>(table: &[Variable<M>]) -> usize {
    crate::description::state_rows(table).len()
}

/// `J dv` of the unknowns (table rows, Real) with respect to the knowns at `model`'s point
/// (refreshed). Errors name the variable a perturbed value was refused for.
pub fn directional<M: Model>(
    model: &M,
    table: &[Variable<M>],
    knowns: &[Known],
    dv: &[f64],
    unknowns: &[usize],
) -> Result<Vec<f64>, String> {
    let nx = n_states(table);
    // The step along dv: STEP of the scale of the known that dv moves most, relative to
    // that scale.
    let sc = scales(model, table, nx, knowns);
    let reach = dv
        .iter()
        .zip(&sc)
        .map(|(d, s)| d.abs() / s)
        .fold(0.0, f64::max);
    if reach == 0.0 {
        return Ok(vec![0.0; unknowns.len()]);
    }
    let e = STEP / reach;
    let at = Point {
        model,
        table,
        n_states: nx,
        knowns,
        unknowns,
    };
    // An input at a bound of its range (a brake torque of 0) is moved into the range only:
    // a one-sided second-order difference, (-3 f(0) + 4 f(e) - f(2e)) / 2e.
    let room = |sign: f64| {
        knowns.iter().zip(dv).all(|(k, d)| match *k {
            Known::Input(r) => {
                let v = &table[r];
                let Accessor::Real { get, .. } = v.accessor else {
                    return true;
                };
                let to = get(model) + sign * 2.0 * e * d;
                v.min.is_none_or(|m| to >= m) && v.max.is_none_or(|m| to <= m)
            }
            Known::State(_) => true,
        })
    };
    let (up, down) = (room(1.0), room(-1.0));
    if up != down {
        let e = if up { e } else { -e };
        let f0 = at.values_at(dv, 0.0)?;
        let f1 = at.values_at(dv, e)?;
        let f2 = at.values_at(dv, 2.0 * e)?;
        return Ok((0..unknowns.len())
            .map(|i| (-3.0 * f0[i] + 4.0 * f1[i] - f2[i]) / (2.0 * e))
            .collect());
    }
    let d1 = at.central(dv, e)?;
    let d2 = at.central(dv, 0.5 * e)?;
    Ok(d1
        .iter()
        .zip(&d2)
        .map(|(a, b)| (4.0 * b - a) / 3.0)
        .collect())
}

/// The knowns of Outputs and Derivatives in the ModelStructure: every continuous state,
/// then every continuous Real input, as rows.
pub fn structure_knowns<M>(table: &[Variable<M>]) -> Vec<usize> {
    let states = crate::description::state_rows(table);
    let mut rows: Vec<usize> = states.iter().map(|(s, _)| *s).collect();
    rows.extend(
        (0..table.len()).filter(|r| matches!(known(table, &states, *r), Some(Known::Input(_)))),
    );
    rows
}

/// `pattern[i][j]`: unknown `unknowns[i]` (a Real row) depends on known `known_rows[j]` at
/// one of `probes` (one central difference of STEP of the known's scale, not exactly 0).
pub fn sparsity<M: Model>(
    probes: &[M],
    table: &[Variable<M>],
    known_rows: &[usize],
    unknowns: &[usize],
) -> Result<Vec<Vec<bool>>, String> {
    let states = crate::description::state_rows(table);
    let nx = states.len();
    let knowns: Vec<Known> = known_rows
        .iter()
        .map(|r| {
            known(table, &states, *r).ok_or_else(|| format!("{} is not a known", table[*r].name))
        })
        .collect::<Result<_, _>>()?;
    let mut pattern = vec![vec![false; knowns.len()]; unknowns.len()];
    for probe in probes {
        let mut p = probe.clone();
        p.refresh();
        let sc = scales(&p, table, nx, &knowns);
        for (j, k) in knowns.iter().enumerate() {
            let at = Point {
                model: &p,
                table,
                n_states: nx,
                knowns: std::slice::from_ref(k),
                unknowns,
            };
            let d = at.central(&[1.0], STEP * sc[j])?;
            for (i, v) in d.iter().enumerate() {
                if *v != 0.0 {
                    pattern[i][j] = true;
                }
            }
        }
    }
    Ok(pattern)
}
