//! The reduced-order option (`solver.modes` > 0): the integrator steps a Craig-Bampton model
//! ([`crate::model::reduced`]) whose first coordinates are the DOFs the nonlinear elements act
//! on (every disc's ux, uy, rz and the rub casing node's ux, uy; then the bearings' ends), so
//! the rub and the unbalance coupling act on them unchanged, renumbered. An output of a DOF
//! kept physical reads its coordinate; the full displacements, velocities and accelerations
//! `u = T q`, `v = T q'`, `a = T q''` are recovered only when an output asks for another DOF
//! or for all of them (energy, damping power, drive torque), each once per state (a step or a
//! restore marks them stale).
//!
//! The 1 m divergence limit of a step and the range check of a restored state apply to the
//! physical displacements `T q`, as in the full model, not to the coordinates (the modal ones
//! are in m sqrt(kg)): a bound `sum_j max_i |T_ij| |q_j|` clears a step in n_r operations, and
//! only a step beyond it recovers u.
//!
//! With the full model (`solver.modes` = 0) the outputs read the integrator's state directly.

use std::cell::RefCell;

use super::error::SimError;
use crate::model::reduced::{ReductionError, boundary_dofs, reduce};
use crate::model::{Model, Reduction};
use crate::solver::StepState;

/// Which of u, v, a an output reads.
pub(super) type Need = [bool; 3];
pub(super) const V: Need = [false, true, false];
pub(super) const UV: Need = [true, true, false];
pub(super) const UVA: Need = [true, true, true];

/// The full displacements, velocities and accelerations (free numbering) of the current state.
#[derive(Debug, Clone, Copy)]
pub(super) struct Motion<'a> {
    pub u: &'a [f64],
    pub v: &'a [f64],
    pub a: &'a [f64],
}

/// The full vectors recovered from the reduced state, and which of them are current.
#[derive(Debug, Clone, Default)]
pub(super) struct Recovery {
    x: [Vec<f64>; 3],
    fresh: [bool; 3],
}

impl Recovery {
    /// Buffers for n full DOFs (none without a reduction).
    pub fn new(n: usize) -> Self {
        Self {
            x: [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            fresh: [false; 3],
        }
    }

    /// The state changed: recover again when asked.
    pub fn stale(&mut self) {
        self.fresh = [false; 3];
    }

    /// The largest physical displacement magnitude of the current reduced displacements q if
    /// some free DOF is beyond `limit` (or not a number): `u = T q` is recovered (and kept as
    /// the current u) only when the cheap bound exceeds the limit.
    pub fn diverged(&mut self, r: &Reduction, q: &[f64], limit: f64) -> Option<f64> {
        if r.displacement_bound(q) <= limit {
            return None;
        }
        r.expand(q, &mut self.x[0]);
        self.fresh[0] = true;
        let u = &self.x[0];
        u.iter()
            .any(|v| v.is_nan() || v.abs() > limit)
            .then(|| u.iter().fold(0.0, |m: f64, v| m.max(v.abs())))
    }
}

/// The first free DOF whose physical displacement, in reduced coordinates q, is beyond
/// `limit` (or not a number), and that displacement: the check of a restored state.
pub(super) fn beyond(r: &Reduction, q: &[f64], limit: f64) -> Option<(usize, f64)> {
    if r.displacement_bound(q) <= limit {
        return None;
    }
    let mut u = vec![0.0; r.t.nrows()];
    r.expand(q, &mut u);
    u.iter()
        .position(|v| v.is_nan() || v.abs() > limit)
        .map(|i| (i, u[i]))
}

/// The reduction for `modes` fixed-interface modes, `None` for 0 (the full model).
pub(super) fn build(model: &Model, modes: usize) -> Result<Option<Reduction>, SimError> {
    if modes == 0 {
        return Ok(None);
    }
    let boundary = boundary_dofs(model);
    reduce(model, &boundary, modes)
        .map(Some)
        .map_err(|e| SimError::Config {
            name: "solver.modes".into(),
            value: modes as f64,
            reason: match e {
                ReductionError::TooManyModes { interior, .. } => format!(
                    "at most {interior}, the number of interior DOFs of this model (0 is the \
                     full model)"
                ),
                e => e.to_string(),
            },
        })
}

/// Call `f` with the full motion of state `x`: `x` itself without a reduction, else the
/// vectors recovered into `recovery` (those in `need` that are stale first).
pub(super) fn with_motion<R>(
    reduction: Option<&Reduction>,
    recovery: &RefCell<Recovery>,
    x: &StepState,
    need: Need,
    f: impl FnOnce(&Motion<'_>) -> R,
) -> R {
    let Some(r) = reduction else {
        return f(&Motion {
            u: x.u.col_as_slice(0),
            v: x.v.col_as_slice(0),
            a: x.a.col_as_slice(0),
        });
    };
    {
        let mut c = recovery.borrow_mut();
        let c = &mut *c;
        for (w, q) in [&x.u, &x.v, &x.a].into_iter().enumerate() {
            if need[w] && !c.fresh[w] {
                r.expand(q.col_as_slice(0), &mut c.x[w]);
                c.fresh[w] = true;
            }
        }
    }
    let c = recovery.borrow();
    f(&Motion {
        u: &c.x[0],
        v: &c.x[1],
        a: &c.x[2],
    })
}

/// Single free DOFs of the full motion of state `x`: read from `x` without a reduction; in the
/// reduced model a boundary DOF is its coordinate (what `T q` gives for it), another one is
/// read from the recovered vector (recovered first if stale).
pub(super) struct Dofs<'a> {
    pub reduction: Option<&'a Reduction>,
    pub recovery: &'a RefCell<Recovery>,
    pub x: &'a StepState,
}

impl Dofs<'_> {
    /// Free DOF i of u, v or a (`which` 0, 1, 2).
    pub fn value(&self, which: usize, i: usize) -> f64 {
        let Some(q) = [&self.x.u, &self.x.v, &self.x.a].get(which).copied() else {
            return 0.0;
        };
        let Some(r) = self.reduction else {
            return q[(i, 0)];
        };
        if let Some(c) = r.coordinate(i) {
            return q[(c, 0)];
        }
        let mut need = [false; 3];
        need[which] = true;
        with_motion(self.reduction, self.recovery, self.x, need, |m| {
            [m.u, m.v, m.a][which].get(i).copied().unwrap_or(0.0)
        })
    }
}

/// Reduced coordinates of full vectors (the linear steady start), column by column.
pub(super) fn coordinates(r: &Reduction, u: &[f64], v: &[f64], x: &mut StepState) {
    for (full, q) in [(u, &mut x.u), (v, &mut x.v)] {
        for (i, c) in r.coordinates(full).into_iter().enumerate() {
            q[(i, 0)] = c;
        }
    }
}
