//! Restarting the loads, contact forces and accelerations at the current time, after an input
//! or a rub setting jumped (and at the start): `M a0 = B p0 - (C + Omega G) v0 - K u0` in the
//! stepped system (the reduced one with `solver.modes` > 0), with the unbalance coupling's
//! forces iterated to a fixed point.

use faer::linalg::matmul::matmul;
use faer::{Accum, Par};

use super::inputs::{SPEED_NAMES, check_speed};
use super::{SimError, Simulation, linear_system, loads};
use crate::contact::RubState;
use crate::solver::ElementContext;

/// Most fixed-point passes of a restart with the coupling.
const RESTART_PASSES: usize = 20;

impl Simulation {
    /// Loads, contact forces and accelerations at the current time from the current inputs:
    /// `M a0 = B p0 - (C + Omega G) v0 - K u0`, after an input or rub setting jumped.
    pub(super) fn restart_loads(&mut self) -> Result<(), SimError> {
        let t0 = self.state.t;
        let (omega0, accel0) = self.inputs.speeds_at(t0);
        for (name, v) in SPEED_NAMES.into_iter().zip(omega0) {
            check_speed(name, v)?;
        }
        self.state.omega = omega0;
        let now = ElementContext {
            t: t0,
            phi: self.state.phi,
            omega: omega0,
            accel: accel0,
        };
        loads::external_loads(
            &mut self.state.x.p,
            &self.model,
            &self.inputs,
            self.unbalance.is_some(),
            &now,
        );
        self.state.rub = RubState::default();
        if let Some(g) = self.contact_at_state()
            && let Some(rd) = &self.rub_dofs
        {
            let col = rd.at.first_column;
            for j in 0..5 {
                self.state.x.p[(col + j, 0)] = g.force[j];
            }
            self.state.rub = g;
        }
        let x = &self.state.x;
        let m = linear_system(&self.model, self.reduction.as_ref(), &self.b);
        matmul(
            self.r0.as_mut(),
            Accum::Replace,
            self.b.as_ref(),
            x.p.as_ref(),
            1.0,
            Par::Seq,
        );
        for (a, y, scale) in [
            (m.c, &x.v, -1.0),
            (m.g_lp, &x.v, -omega0[0]),
            (m.g_hp, &x.v, -omega0[1]),
            (m.k, &x.u, -1.0),
        ] {
            matmul(
                self.r0.as_mut(),
                Accum::Add,
                a.as_ref(),
                y.as_ref(),
                scale,
                Par::Seq,
            );
        }
        matmul(
            self.state.x.a.as_mut(),
            Accum::Replace,
            self.m_inv.as_ref(),
            self.r0.as_ref(),
            1.0,
            Par::Seq,
        );
        self.restart_coupling(&now);
        self.recovery.get_mut().stale();
        self.inputs_changed = false;
        Ok(())
    }

    /// With the coupling, its forces depend on the accelerations they cause:
    /// `M a = B p(a) - D v - K u`. From the accelerations without them, iterate
    /// `a += M^-1 B_c (p_c(a) - p_c)` to a fixed point (a contraction by about
    /// `U^2 / (m I_p)`, 1e-4 at the paper's unbalances: three or four passes).
    fn restart_coupling(&mut self, now: &ElementContext) {
        let Some(el) = self.unbalance.as_mut() else {
            return;
        };
        for k in 0..el.discs().len() {
            el.set_amount(k, self.inputs.unbalance_at(k, now.t));
        }
        let cols = 3 * el.discs().len();
        let f = &mut self.restart_forces;
        f.resize(cols, 0.0);
        for _ in 0..RESTART_PASSES {
            let x = &mut self.state.x;
            el.forces_at(
                x.u.col_as_slice(0),
                x.v.col_as_slice(0),
                x.a.col_as_slice(0),
                now,
                f,
            );
            let p = &mut x.p.col_as_slice_mut(0)[..cols];
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            for (j, (pj, &fj)) in p.iter_mut().zip(f.iter()).enumerate() {
                let d = fj - *pj;
                *pj = fj;
                change = change.max(d.abs());
                size = size.max(fj.abs());
                if d != 0.0 {
                    for (a, m) in
                        x.a.col_as_slice_mut(0)
                            .iter_mut()
                            .zip(self.m_inv_b.col_as_slice(j))
                    {
                        *a += m * d;
                    }
                }
            }
            if change <= 1e-14 * size {
                break;
            }
        }
    }
}
