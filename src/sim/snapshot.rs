//! The simulation's state as numbers, to continue exactly from it later (FMU states): ONE
//! serialization of everything that evolves or can be set after the build.
//!
//! Layout (f64 each): `t, phi_LP, phi_HP, Omega_LP, Omega_HP`, then u, v, a (n each, free DOF
//! numbering), the load amplitudes p (m, the columns of B), the speed inputs
//! `speed_LP, speed_HP, rate_LP, rate_HP, t_set`, the unbalances, their rates and setting times
//! (one per disc each), the rub settings `enabled, stiffness, friction, clearance, offset_x,
//! offset_y, regularisation` and the pending-restart flag (inputs set since the last step),
//! then the rub pair's state as the last step's contact iteration left it ([`RUB`] numbers:
//! the five forces, the 5 x 5 stiffness and damping, penetration, normal and friction force,
//! sliding velocity, the contact flag). That state is stored, not re-evaluated from u and v:
//! the iteration stops within its tolerance of the displacements the step reports, so a
//! re-evaluation would differ in the last digits (1e-8 relative) from what was read before
//! the state was saved.
//!
//! A restored state is validated: its length, finite numbers, displacements within
//! [`DIVERGED_DISPLACEMENT`], nothing beyond [`STATE_LIMIT`], speeds, unbalances and rub
//! settings in their ranges.

use faer::Mat;

use super::config::{DIVERGED_DISPLACEMENT, STATE_LIMIT};
use super::error::SimError;
use super::inputs::{Inputs, RubSettings, check_rub_law, check_speed};
use super::state::State;
use crate::contact::{Mat5, RubLaw, RubState, Vec5};
use crate::solver::StepState;

/// Numbers before u, and after p (speed inputs, rub settings and the flag), besides the
/// `3 * discs` unbalance numbers.
const HEAD: usize = 5;
const TAIL: usize = 5 + 8 + RUB;
/// Numbers of the rub pair's state.
const RUB: usize = 5 + 25 + 25 + 5;

/// How many numbers a snapshot of n DOFs, m load columns and `discs` discs holds.
pub(super) fn len(n: usize, m: usize, discs: usize) -> usize {
    HEAD + 3 * n + m + 3 * discs + TAIL
}

fn rub_numbers(g: &RubState, out: &mut Vec<f64>) {
    out.extend_from_slice(g.force.as_slice());
    out.extend_from_slice(g.stiffness.as_slice());
    out.extend_from_slice(g.damping.as_slice());
    out.extend([
        g.penetration,
        g.normal_force,
        g.friction_force,
        g.sliding_velocity,
        f64::from(u8::from(g.in_contact)),
    ]);
}

fn rub_state(x: &[f64]) -> Result<RubState, SimError> {
    let (force, rest) = x.split_at(5);
    let (stiffness, rest) = rest.split_at(25);
    let (damping, rest) = rest.split_at(25);
    let &[
        penetration,
        normal_force,
        friction_force,
        sliding_velocity,
        flag,
    ] = rest
    else {
        return Err(SimError::BadState("no rub state".into()));
    };
    if !(flag == 0.0 || flag == 1.0) {
        return Err(SimError::BadState(format!(
            "the rub contact flag {flag:e} is neither 0 nor 1"
        )));
    }
    Ok(RubState {
        force: Vec5::from_column_slice(force),
        stiffness: Mat5::from_column_slice(stiffness),
        damping: Mat5::from_column_slice(damping),
        penetration,
        normal_force,
        friction_force,
        sliding_velocity,
        in_contact: flag == 1.0,
    })
}

pub(super) fn snapshot(
    state: &State,
    inputs: &Inputs,
    rub: &RubSettings,
    pending: bool,
) -> Vec<f64> {
    let s = state;
    let i = inputs;
    let l = &rub.law;
    let x = &s.x;
    let mut out = Vec::with_capacity(len(x.u.nrows(), x.p.nrows(), i.unbalance.len()));
    out.extend([s.t, s.phi[0], s.phi[1], s.omega[0], s.omega[1]]);
    for m in [&x.u, &x.v, &x.a, &x.p] {
        out.extend_from_slice(m.col_as_slice(0));
    }
    out.extend([
        i.speed[0],
        i.speed[1],
        i.speed_rate[0],
        i.speed_rate[1],
        i.t_set,
    ]);
    for v in [&i.unbalance, &i.unbalance_rate, &i.unbalance_t_set] {
        out.extend_from_slice(v);
    }
    out.extend([
        f64::from(u8::from(rub.enabled)),
        l.stiffness,
        l.friction,
        l.clearance,
        l.offset[0],
        l.offset[1],
        l.regularisation,
        f64::from(u8::from(pending)),
    ]);
    rub_numbers(&s.rub, &mut out);
    out
}

/// A validated snapshot.
pub(super) struct Restored {
    pub state: State,
    pub inputs: Inputs,
    pub rub: RubSettings,
    pub pending: bool,
}

/// Check and unpack a [`snapshot`] for n DOFs, m load columns and `discs` discs; the rub disc
/// radius is the geometry's, `has_rub` whether the model has a rub pair, `beyond` the first
/// free DOF (and its physical displacement) beyond [`DIVERGED_DISPLACEMENT`] of n stored
/// displacements.
pub(super) fn restore(
    x: &[f64],
    (n, m, discs): (usize, usize, usize),
    disc_radius: f64,
    has_rub: bool,
    beyond: impl Fn(&[f64]) -> Option<(usize, f64)>,
) -> Result<Restored, SimError> {
    let want = len(n, m, discs);
    if x.len() != want {
        return Err(SimError::BadState(format!(
            "{} numbers, expected {want}",
            x.len()
        )));
    }
    if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
        return Err(SimError::BadState(format!("number {bad} is not finite")));
    }
    // Finite but absurd numbers would make the outputs overflow: displacements as large as a
    // diverged step's are refused (`beyond` finds the first free DOF beyond
    // DIVERGED_DISPLACEMENT of the stored coordinates), everything else beyond STATE_LIMIT.
    if let Some((bad, value)) = beyond(&x[HEAD..HEAD + n]) {
        return Err(SimError::BadState(format!(
            "displacement {bad} = {value:e} m is beyond {DIVERGED_DISPLACEMENT} m"
        )));
    }
    if let Some(bad) = x.iter().position(|v| v.abs() > STATE_LIMIT) {
        return Err(SimError::BadState(format!(
            "number {bad} = {:e} is implausibly large",
            x[bad]
        )));
    }
    let mut rest = x;
    let mut take = |k: usize| {
        let (head, tail) = rest.split_at(k);
        rest = tail;
        head
    };
    let &[t, p0, p1, w0, w1] = take(HEAD) else {
        return Err(SimError::BadState("no time, angles and speeds".into()));
    };
    for w in [w0, w1] {
        check_speed("state speed", w)?;
    }
    let column = |v: &[f64]| Mat::from_fn(v.len(), 1, |i, _| v[i]);
    let (u, v, a) = (column(take(n)), column(take(n)), column(take(n)));
    let p = column(take(m));
    let &[s0, s1, r0, r1, t_set] = take(5) else {
        return Err(SimError::BadState("no speed inputs".into()));
    };
    let (unbalance, unbalance_rate, unbalance_t_set) = (
        take(discs).to_vec(),
        take(discs).to_vec(),
        take(discs).to_vec(),
    );
    let &[
        enabled,
        stiffness,
        friction,
        clearance,
        ox,
        oy,
        regularisation,
        pending,
    ] = take(8)
    else {
        return Err(SimError::BadState("no rub settings".into()));
    };
    let law = RubLaw {
        stiffness,
        friction,
        clearance,
        offset: [ox, oy],
        disc_radius,
        regularisation,
    };
    let rub = rub_state(take(RUB))?;
    check_rub_law(&law, disc_radius)
        .map_err(|e| SimError::BadState(format!("rub settings out of range: {e}")))?;
    for w in [s0, s1] {
        check_speed("state input speed", w)?;
    }
    if unbalance.iter().any(|u| *u < 0.0) {
        return Err(SimError::BadState("negative unbalance".into()));
    }
    Ok(Restored {
        state: State {
            t,
            x: StepState { u, v, a, p },
            phi: [p0, p1],
            omega: [w0, w1],
            rub,
        },
        inputs: Inputs {
            speed: [s0, s1],
            speed_rate: [r0, r1],
            t_set,
            unbalance,
            unbalance_rate,
            unbalance_t_set,
        },
        rub: RubSettings {
            enabled: enabled != 0.0 && has_rub,
            law,
        },
        pending: pending != 0.0,
    })
}
