//! What the simulation reports at its current state.
//!
//! - Node values: the free DOF of u, v or a at a node (0 where the DOF does not exist or is
//!   constrained).
//! - Rub torque about +z on the rub disc's rotor: the contact's generalised force on the disc's
//!   twist DOF, `-F_T R_d` ([`crate::contact`]).
//! - Drive torque: the reaction of a rotor's drive clamp, the clamped row of the full
//!   equations, `T = sum_j (M_cj a_j + C_cj v_j + K_cj u_j)` over the free DOFs j.
//! - Bearing force: `K (u_a - u_b) + C (v_a - v_b)`, the force end a exerts on end b.
//! - Vibration energy: `v^T M v / 2 + u^T K u / 2`.
//! - Damping power: `v^T C v`, what all damping dissipates (the gyroscopic terms do no work).

use faer::MatRef;

use super::loads::{RubDofs, rotor_index};
use super::reduced::{Dofs, Motion};
use super::state::State;
use crate::model::{CasingModel, Dof, Model, Structure};

/// Free DOF value of u, v or a (`which` 0, 1, 2) at a node, 0 where the DOF does not exist or
/// is constrained. Casing nodes of the point-mass variant all read the point mass.
pub(super) fn node_value(
    model: &Model,
    x: &Dofs<'_>,
    s: Structure,
    node: usize,
    dof: Dof,
    which: usize,
) -> f64 {
    let node = if s == Structure::Casing && model.options.casing == CasingModel::PointMass {
        0
    } else {
        node
    };
    model
        .layout
        .free_dof(s, node, dof)
        .map_or(0.0, |i| x.value(which, i))
}

/// The rub torque about +z on a rotor (N m; negative opposes a positive spin).
pub(super) fn rub_torque(rub: Option<&RubDofs>, state: &State, rotor: Structure) -> f64 {
    match rub {
        Some(rd) if rd.rotor == rotor => state.rub.force[2],
        _ => 0.0,
    }
}

/// The reaction torque of the drive clamp of a rotor (N m about +z), 0 for free-free torsion;
/// `clamps` holds each rotor's clamped DOF in the full numbering.
pub(super) fn drive_torque(
    model: &Model,
    clamps: &[Option<usize>; 2],
    x: &Motion<'_>,
    rotor: Structure,
) -> f64 {
    let Some(c) = clamps[rotor_index(rotor)] else {
        return 0.0;
    };
    let full = &model.full;
    let mut r = 0.0;
    for (fi, &ff) in model.layout.full_of_free.iter().enumerate() {
        r += full.m[(c, ff)] * x.a[fi] + full.c[(c, ff)] * x.v[fi] + full.k[(c, ff)] * x.u[fi];
    }
    r
}

/// Load carried by bearing j (N), the force end a exerts on end b (on the ground for a bearing
/// to ground).
pub(super) fn bearing_force(model: &Model, x: &Dofs<'_>, j: usize) -> [f64; 2] {
    let Some(b) = model.bearings.get(j) else {
        return [0.0, 0.0];
    };
    let pick = |which: usize, end: Option<(Structure, usize)>| -> [f64; 2] {
        end.map_or([0.0, 0.0], |(s, n)| {
            [
                node_value(model, x, s, n, Dof::Ux, which),
                node_value(model, x, s, n, Dof::Uy, which),
            ]
        })
    };
    let (ua, ub) = (pick(0, Some(b.a)), pick(0, b.b));
    let (va, vb) = (pick(1, Some(b.a)), pick(1, b.b));
    let du = nalgebra::Vector2::new(ua[0] - ub[0], ua[1] - ub[1]);
    let dv = nalgebra::Vector2::new(va[0] - vb[0], va[1] - vb[1]);
    let f = b.coefficients.k * du + b.coefficients.c * dv;
    [f[0], f[1]]
}

/// A spool's angle phi (rad); 0 for the casing.
pub(super) fn angle(state: &State, spool: Structure) -> f64 {
    match spool {
        Structure::Lp => state.phi[0],
        Structure::Hp => state.phi[1],
        Structure::Casing => 0.0,
    }
}

/// Vibration energy `v^T M v / 2 + u^T K u / 2` (J).
pub(super) fn energy(model: &Model, x: &Motion<'_>) -> f64 {
    let (u, v) = (column(x.u), column(x.v));
    let mv = &model.m * v;
    let ku = &model.k * u;
    let mut e = 0.0;
    for i in 0..model.n() {
        e += 0.5 * (v[(i, 0)] * mv[(i, 0)] + u[(i, 0)] * ku[(i, 0)]);
    }
    e
}

/// A slice as an n x 1 matrix.
fn column(x: &[f64]) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(x, x.len(), 1)
}

/// Power dissipated by all damping, `v^T C v` (W).
pub(super) fn damping_power(model: &Model, x: &Motion<'_>) -> f64 {
    let v = column(x.v);
    let cv = &model.c * v;
    (0..model.n()).map(|i| v[(i, 0)] * cv[(i, 0)]).sum()
}
