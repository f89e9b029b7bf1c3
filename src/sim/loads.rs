//! The load columns B of `M a + D v + K u = B p(t)` and the unbalance load amplitudes.
//!
//! Without the unbalance coupling, columns `2k, 2k + 1` carry disc k's unbalance force along x
//! and y, amplitude `U (Omega^2 cos(phi + phi_k) + Omega' sin(phi + phi_k))` and
//! `U (Omega^2 sin(phi + phi_k) - Omega' cos(phi + phi_k))` for the unbalance U, the spool
//! angle phi, speed Omega and acceleration Omega', the phase phi_k: loads known before a step.
//! With it, columns `3k, 3k + 1, 3k + 2` carry disc k's `[F_x, F_y, T_z]`, solved for in the
//! step as one nonlinear element ([`crate::unbalance`]); the external loads are zero there.
//! The rub pair, if any, adds five columns after them, one per contact DOF
//! `[x_d, y_d, theta_d, x_c, y_c]` ([`crate::contact`]): unit loads on those DOFs. With
//! free-free torsion every torque column (the rub's, the unbalances') also carries the inertia
//! relief: a drive torque spread over the rotor's twist DOFs in proportion to its polar inertia
//! (consistent mass), so the net torque on the rotor's rigid rotation is zero.

use faer::Mat;

use super::inputs::Inputs;
use crate::contact::RubPlacement;
use crate::model::{Dof, Model, Structure, TorsionBc};
use crate::solver::ElementContext;
use crate::unbalance::{DiscUnbalance, UnbalanceElement};

/// The rub pair's DOFs in the free numbering and the load columns of its forces, and the
/// rotor its disc sits on.
#[derive(Debug, Clone)]
pub(super) struct RubDofs {
    pub at: RubPlacement,
    pub rotor: Structure,
}

/// The spool index (0 LP, 1 HP) of a rotor.
pub(super) fn rotor_index(s: Structure) -> usize {
    match s {
        Structure::Hp => 1,
        _ => 0,
    }
}

/// Load columns per disc: 2 (the unbalance force, a known load) or, with the coupling, 3
/// (`[F_x, F_y, T_z]`, an element's forces).
pub(super) fn disc_columns(coupled: bool) -> usize {
    if coupled { 3 } else { 2 }
}

/// The inertia relief of a torque on a twist DOF of `rotor` in column `col` under free-free
/// torsion: minus the torque spread over the rotor's twist DOFs in proportion to its polar
/// inertia (the rows of M summed over them). Nothing for drive-clamped torsion.
fn inertia_relief(b: &mut Mat<f64>, model: &Model, rotor: Structure, col: usize) {
    let l = &model.layout;
    if model.options.torsion != TorsionBc::FreeFree {
        return;
    }
    let Some(lr) = l.structure(rotor) else {
        return;
    };
    let n = model.n();
    let rz: Vec<usize> = (0..lr.nodes())
        .filter_map(|nd| l.free_dof(rotor, nd, Dof::Rz))
        .collect();
    let w: Vec<f64> = (0..n)
        .map(|i| rz.iter().map(|&j| model.m[(i, j)]).sum())
        .collect();
    let total: f64 = rz.iter().map(|&i| w[i]).sum();
    for &i in &rz {
        b[(i, col)] -= w[i] / total;
    }
}

/// B (n x m) and the rub pair's DOFs and columns, with or without the unbalance coupling.
pub(super) fn load_columns(model: &Model, coupled: bool) -> (Mat<f64>, Option<RubDofs>) {
    let n = model.n();
    let nd = model.discs.len();
    let per = disc_columns(coupled);
    let m_cols = per * nd + if model.rub.is_some() { 5 } else { 0 };
    let mut b = Mat::<f64>::zeros(n, m_cols);
    for (k, d) in model.discs.iter().enumerate() {
        for (j, dof) in [Dof::Ux, Dof::Uy, Dof::Rz]
            .into_iter()
            .take(per)
            .enumerate()
        {
            if let Some(i) = model.layout.free_dof(d.structure, d.node, dof) {
                b[(i, per * k + j)] = 1.0;
            }
        }
        if coupled {
            inertia_relief(&mut b, model, d.structure, per * k + 2);
        }
    }
    let rub_dofs = model.rub.map(|r| {
        let d = &model.discs[r.disc];
        let l = &model.layout;
        let dof = [
            l.free_dof(d.structure, d.node, Dof::Ux),
            l.free_dof(d.structure, d.node, Dof::Uy),
            l.free_dof(d.structure, d.node, Dof::Rz),
            l.free_dof(Structure::Casing, r.casing_node, Dof::Ux),
            l.free_dof(Structure::Casing, r.casing_node, Dof::Uy),
        ];
        let col = per * nd;
        for (j, i) in dof.iter().enumerate() {
            if let Some(i) = *i {
                b[(i, col + j)] = 1.0;
            }
        }
        inertia_relief(&mut b, model, d.structure, col + 2);
        RubDofs {
            at: RubPlacement {
                dofs: dof,
                first_column: col,
                spool: rotor_index(d.structure),
            },
            rotor: d.structure,
        }
    });
    (b, rub_dofs)
}

/// The unbalance coupling element for every disc of the model (amounts zero until set), its
/// load columns first; `coordinate` maps a free DOF to the integrator's numbering.
pub(super) fn unbalance_element(
    model: &Model,
    coordinate: impl Fn(usize) -> Option<usize>,
) -> UnbalanceElement {
    let l = &model.layout;
    let discs = model
        .discs
        .iter()
        .map(|d| DiscUnbalance {
            spool: rotor_index(d.structure),
            phase: d.unbalance_phase_rad,
            amount: 0.0,
        })
        .collect();
    let dofs = model
        .discs
        .iter()
        .flat_map(|d| {
            [Dof::Ux, Dof::Uy, Dof::Rz]
                .map(|c| l.free_dof(d.structure, d.node, c).and_then(&coordinate))
        })
        .collect();
    UnbalanceElement::new(discs, dofs, 0)
}

/// The load amplitudes known before a step, at the time and spool kinematics of `at`: the
/// unbalance forces (zero with the coupling: then they are an element's), and zero in the
/// rub's columns after them (its forces are solved for in the step).
pub(super) fn external_loads(
    p: &mut Mat<f64>,
    model: &Model,
    inputs: &Inputs,
    coupled: bool,
    at: &ElementContext,
) {
    if coupled {
        p.col_as_slice_mut(0).fill(0.0);
        return;
    }
    for (k, d) in model.discs.iter().enumerate() {
        let r = rotor_index(d.structure);
        let (w, al) = (at.omega[r], at.accel[r]);
        let ang = at.phi[r] + d.unbalance_phase_rad;
        let u = inputs.unbalance_at(k, at.t);
        let (s, c) = ang.sin_cos();
        p[(2 * k, 0)] = u * (w * w * c + al * s);
        p[(2 * k + 1, 0)] = u * (w * w * s - al * c);
    }
    for j in 2 * model.discs.len()..p.nrows() {
        p[(j, 0)] = 0.0;
    }
}
