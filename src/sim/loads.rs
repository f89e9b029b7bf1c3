//! The load columns B of `M a + D v + K u = B p(t)` and the unbalance load amplitudes.
//!
//! Columns `2k, 2k + 1` carry disc k's unbalance force along x and y, amplitude
//! `U (Omega^2 cos(phi + phi_k) + Omega' sin(phi + phi_k))` and
//! `U (Omega^2 sin(phi + phi_k) - Omega' cos(phi + phi_k))` for the unbalance U, the spool
//! angle phi, speed Omega and acceleration Omega', the phase phi_k.
//! The rub pair, if any, adds five columns after them, one per contact DOF
//! `[x_d, y_d, theta_d, x_c, y_c]` ([`crate::contact`]): unit loads on those DOFs. With
//! free-free torsion the rub torque's column also carries the inertia relief: a drive torque
//! spread over the rotor's twist DOFs in proportion to its polar inertia (consistent mass), so
//! the net torque on the rotor's rigid rotation is zero.

use faer::Mat;

use super::inputs::Inputs;
use crate::contact::RubPlacement;
use crate::model::{Dof, Model, Structure, TorsionBc};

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

/// B (n x m) and the rub pair's DOFs and columns.
pub(super) fn load_columns(model: &Model) -> (Mat<f64>, Option<RubDofs>) {
    let n = model.n();
    let nd = model.discs.len();
    let m_cols = 2 * nd + if model.rub.is_some() { 5 } else { 0 };
    let mut b = Mat::<f64>::zeros(n, m_cols);
    for (k, d) in model.discs.iter().enumerate() {
        for (j, dof) in [Dof::Ux, Dof::Uy].into_iter().enumerate() {
            if let Some(i) = model.layout.free_dof(d.structure, d.node, dof) {
                b[(i, 2 * k + j)] = 1.0;
            }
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
        let col = 2 * nd;
        for (j, i) in dof.iter().enumerate() {
            if let Some(i) = *i {
                b[(i, col + j)] = 1.0;
            }
        }
        if model.options.torsion == TorsionBc::FreeFree
            && let Some(lr) = l.structure(d.structure)
        {
            let rz: Vec<usize> = (0..lr.nodes())
                .filter_map(|nd| l.free_dof(d.structure, nd, Dof::Rz))
                .collect();
            let w: Vec<f64> = (0..n)
                .map(|i| rz.iter().map(|&j| model.m[(i, j)]).sum())
                .collect();
            let total: f64 = rz.iter().map(|&i| w[i]).sum();
            for &i in &rz {
                b[(i, col + 2)] -= w[i] / total;
            }
        }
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

/// The load amplitudes known before a step, at time t for the given spool angles, speeds and
/// accelerations: the unbalance forces, and zero in the rub's columns after them (its forces
/// are solved for in the step).
pub(super) fn external_loads(
    p: &mut Mat<f64>,
    model: &Model,
    inputs: &Inputs,
    t: f64,
    phi: [f64; 2],
    omega: [f64; 2],
    accel: [f64; 2],
) {
    for (k, d) in model.discs.iter().enumerate() {
        let r = rotor_index(d.structure);
        let (w, al) = (omega[r], accel[r]);
        let ang = phi[r] + d.unbalance_phase_rad;
        let u = inputs.unbalance_at(k, t);
        let (s, c) = ang.sin_cos();
        p[(2 * k, 0)] = u * (w * w * c + al * s);
        p[(2 * k + 1, 0)] = u * (w * w * s - al * c);
    }
    for j in 2 * model.discs.len()..p.nrows() {
        p[(j, 0)] = 0.0;
    }
}
