//! The unbalances turning with their discs: the lateral-torsional coupling they carry, as one
//! nonlinear element of the implicit step over every disc's `[x, y, theta]`.
//!
//! # Law
//!
//! Disc k carries the unbalance `U = m e` (kg m) at the phase beta. It sits on the disc, so it
//! turns with the disc's total angle `psi = phi + theta + beta`: the spool's rigid angle phi
//! (speed `Omega = phi'`, acceleration `alpha = Omega'`) plus the disc node's torsional twist
//! theta. The point mass's kinetic energy `m/2 |(x - e psi' sin psi, y + e psi' cos psi)'|^2`
//! holds the cross term `U psi' (y' cos psi - x' sin psi)`, linear in U; Lagrange's equations
//! give from it, as generalised forces on the disc's `[x, y, theta]` (signed speeds: the same
//! formulas hold in counter-rotation),
//!
//! - `F_x = U (w^2 cos psi + a sin psi)`,
//! - `F_y = U (w^2 sin psi - a cos psi)`,
//! - `T_z = U (x'' sin psi - y'' cos psi)`,
//!
//! with `w = Omega + theta'` and `a = alpha + theta''`. The point mass's own terms of order
//! `m` (its translational inertia, part of the disc's mass) and `m e^2` (its polar inertia, of
//! order `U^2 / m`: 6e-9 kg m^2 at the paper's 156e-6 kg m and 4 g, against disc polar inertias
//! of 1e-3 to 1e-1 kg m^2) are left out. With theta = 0 the forces are the plain unbalance
//! forcing; `T_z` is the only path by which lateral vibration drives torsion. The cross term's
//! Lagrangian makes the mass tangent symmetric.
//!
//! # Tangent
//!
//! With `F = (F_x, F_y)` and `s, c = sin psi, cos psi`, the nonzero entries of
//! `K = -dg/dq`, `C = -dg/dq'`, `M = -dg/dq''` (rows: force; columns: coordinate) are
//! `K[x, theta] = F_y`, `K[y, theta] = -F_x`, `K[theta, theta] = -U (x'' c + y'' s)`;
//! `C[x, theta] = -2 U w c`, `C[y, theta] = -2 U w s`;
//! `M[x, theta] = M[theta, x] = -U s`, `M[y, theta] = M[theta, y] = U c`.
//!
//! A disc whose twist is constrained (the drive disc under drive-clamped torsion) has theta = 0
//! and its `T_z` acts on the clamp; the simulation adds it to the clamp's reaction.

use std::ops::Range;

use crate::solver::{ElementContext, ElementResponse, LocalMotion, NonlinearElement};

/// One disc's unbalance as the element sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscUnbalance {
    /// The spool spinning the disc (0 LP, 1 HP).
    pub spool: usize,
    /// The unbalance's phase beta (rad).
    pub phase: f64,
    /// The unbalance U (kg m) at the end of the step.
    pub amount: f64,
}

/// A spool's angle phi (rad), speed (rad/s) and acceleration (rad/s^2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpoolMotion {
    pub phi: f64,
    pub omega: f64,
    pub accel: f64,
}

/// Spool `i`'s motion at the end of the step (at rest for a spool the context does not have).
fn spool(ctx: &ElementContext, i: usize) -> SpoolMotion {
    let at = |v: &[f64; 2]| v.get(i).copied().unwrap_or(0.0);
    SpoolMotion {
        phi: at(&ctx.phi),
        omega: at(&ctx.omega),
        accel: at(&ctx.accel),
    }
}

/// The forces and tangents of one disc's unbalance at `psi = phi + theta + beta`, for
/// `q = [x, y, theta]` and its rates, the spool speed `omega` and acceleration `accel`. Tangent
/// blocks are 3 x 3, column-major; each output is overwritten.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DiscResponse {
    pub force: [f64; 3],
    pub stiffness: [f64; 9],
    pub damping: [f64; 9],
    pub mass: [f64; 9],
}

/// The nonzero entries of one disc's forces and tangents (see the module header).
#[derive(Debug, Clone, Copy)]
struct Law {
    force: [f64; 3],
    /// `K[x, theta]`, `K[y, theta]`, `K[theta, theta]`.
    stiffness: [f64; 3],
    /// `C[x, theta]`, `C[y, theta]`.
    damping: [f64; 2],
    /// `M[x, theta] = M[theta, x]`, `M[y, theta] = M[theta, y]`.
    mass: [f64; 2],
}

impl DiscUnbalance {
    /// The law's nonzero entries at `x`, `y`, `theta` accelerations `qdd`, `theta`, its rate
    /// `theta_d` and the spool's motion.
    #[inline(always)]
    fn law(&self, qdd: [f64; 3], theta: f64, theta_d: f64, spool: SpoolMotion) -> Law {
        let SpoolMotion { phi, omega, accel } = spool;
        let u = self.amount;
        let (s, c) = (phi + theta + self.phase).sin_cos();
        let w = omega + theta_d;
        let a = accel + qdd[2];
        let fx = u * (w * w * c + a * s);
        let fy = u * (w * w * s - a * c);
        let tz = u * (qdd[0] * s - qdd[1] * c);
        Law {
            force: [fx, fy, tz],
            stiffness: [fy, -fx, -u * (qdd[0] * c + qdd[1] * s)],
            damping: [-2.0 * u * w * c, -2.0 * u * w * s],
            mass: [-u * s, u * c],
        }
    }

    /// The law at the disc's motion and its spool's.
    pub fn evaluate(
        &self,
        q: [f64; 3],
        qd: [f64; 3],
        qdd: [f64; 3],
        spool: SpoolMotion,
    ) -> DiscResponse {
        let l = self.law(qdd, q[2], qd[2], spool);
        // Column-major 3 x 3: entry (row i, column j) at 3 j + i; theta is column 2.
        let mut r = DiscResponse {
            force: l.force,
            ..Default::default()
        };
        r.stiffness[6..9].copy_from_slice(&l.stiffness);
        r.damping[6..8].copy_from_slice(&l.damping);
        r.mass[6..8].copy_from_slice(&l.mass);
        r.mass[2] = l.mass[0];
        r.mass[5] = l.mass[1];
        r
    }
}

/// Where disc k's tangent entries sit in the element's n x n column-major tangent (n = 3 x
/// discs), in increasing order: `[theta, x]`, `[theta, y]`, `[x, theta]`, `[y, theta]`,
/// `[theta, theta]` (row, column).
fn disc_entries(k: usize, n: usize) -> [usize; 5] {
    let (x, y, theta) = (3 * k, 3 * k + 1, 3 * k + 2);
    [
        x * n + theta,
        y * n + theta,
        theta * n + x,
        theta * n + y,
        theta * n + theta,
    ]
}

/// Every disc's unbalance coupling as one element: local coordinates `[x, y, theta]` of disc 0,
/// then disc 1, ...; load columns `first_column ..` in the same order (the simulation gives
/// each disc's twist column the inertia relief of free-free torsion).
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceElement {
    discs: Vec<DiscUnbalance>,
    dofs: Vec<Option<usize>>,
    first_column: usize,
    /// Every disc's [`disc_entries`], in order.
    pattern: Vec<usize>,
}

impl UnbalanceElement {
    /// For these discs, with the free DOF of each disc's `[x, y, theta]` (3 per disc, in
    /// order) and the first of their load columns.
    pub fn new(discs: Vec<DiscUnbalance>, dofs: Vec<Option<usize>>, first_column: usize) -> Self {
        let n = 3 * discs.len();
        let pattern = (0..discs.len()).flat_map(|k| disc_entries(k, n)).collect();
        Self {
            discs,
            dofs,
            first_column,
            pattern,
        }
    }

    /// Set disc k's unbalance (kg m) for the next evaluations.
    pub fn set_amount(&mut self, k: usize, amount: f64) {
        if let Some(d) = self.discs.get_mut(k) {
            d.amount = amount;
        }
    }

    /// Whether any disc carries an unbalance.
    pub fn active(&self) -> bool {
        self.discs.iter().any(|d| d.amount != 0.0)
    }

    /// Every disc's `[F_x, F_y, T_z]` into `out` (3 per disc) at the displacements, velocities
    /// and accelerations of all free DOFs (for a restart of the accelerations outside a step).
    pub fn forces_at(
        &self,
        u: &[f64],
        v: &[f64],
        a: &[f64],
        ctx: &ElementContext,
        out: &mut [f64],
    ) {
        let pick = |x: &[f64], k: usize| {
            let at = |j: usize| {
                self.dofs
                    .get(3 * k + j)
                    .copied()
                    .flatten()
                    .and_then(|i| x.get(i).copied())
                    .unwrap_or(0.0)
            };
            [at(0), at(1), at(2)]
        };
        for (k, d) in self.discs.iter().enumerate() {
            let f = d
                .evaluate(pick(u, k), pick(v, k), pick(a, k), spool(ctx, d.spool))
                .force;
            for (o, f) in out.iter_mut().skip(3 * k).zip(f) {
                *o = f;
            }
        }
    }

    pub fn discs(&self) -> &[DiscUnbalance] {
        &self.discs
    }
}

impl NonlinearElement for UnbalanceElement {
    fn dofs(&self) -> &[Option<usize>] {
        &self.dofs
    }

    fn load_columns(&self) -> Range<usize> {
        self.first_column..self.first_column + 3 * self.discs.len()
    }

    fn tangent_pattern(&self) -> Option<&[usize]> {
        Some(&self.pattern)
    }

    /// Writes, when acting, every disc's forces and its entries of the pattern (zero for a
    /// disc without unbalance).
    fn evaluate(
        &mut self,
        x: &LocalMotion<'_>,
        ctx: &ElementContext,
        out: &mut ElementResponse<'_>,
    ) -> bool {
        if !self.active() {
            return false;
        }
        let n = 3 * self.discs.len();
        let ok = [x.q.len(), x.qd.len(), x.qdd.len(), out.force.len()]
            .iter()
            .all(|&l| l == n)
            && [out.stiffness.len(), out.damping.len(), out.mass.len()]
                .iter()
                .all(|&l| l == n * n);
        if !ok {
            return false;
        }
        for (k, d) in self.discs.iter().enumerate() {
            let [tx, ty, xt, yt, tt] = disc_entries(k, n);
            let l = if d.amount == 0.0 {
                Law {
                    force: [0.0; 3],
                    stiffness: [0.0; 3],
                    damping: [0.0; 2],
                    mass: [0.0; 2],
                }
            } else {
                let b = 3 * k;
                let qdd = [x.qdd[b], x.qdd[b + 1], x.qdd[b + 2]];
                d.law(qdd, x.q[b + 2], x.qd[b + 2], spool(ctx, d.spool))
            };
            out.force[3 * k..3 * k + 3].copy_from_slice(&l.force);
            let (k_, c_, m_) = (&mut *out.stiffness, &mut *out.damping, &mut *out.mass);
            k_[tx] = 0.0;
            k_[ty] = 0.0;
            k_[xt] = l.stiffness[0];
            k_[yt] = l.stiffness[1];
            k_[tt] = l.stiffness[2];
            c_[tx] = 0.0;
            c_[ty] = 0.0;
            c_[xt] = l.damping[0];
            c_[yt] = l.damping[1];
            c_[tt] = 0.0;
            m_[tx] = l.mass[0];
            m_[ty] = l.mass[1];
            m_[xt] = l.mass[0];
            m_[yt] = l.mass[1];
            m_[tt] = 0.0;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn disc() -> DiscUnbalance {
        DiscUnbalance {
            spool: 1,
            phase: 0.4,
            amount: 156e-6,
        }
    }

    /// The exact tangent against central finite differences of the law, entry by entry, at a
    /// generic state in counter-rotation with a spool acceleration.
    #[test]
    fn tangent_matches_finite_differences() {
        let d = disc();
        let q = [3e-5, -2e-5, 4e-3];
        let qd = [0.02, 0.01, 0.7];
        let qdd = [35.0, -12.0, 90.0];
        let (phi, omega, accel) = (1.3, -534.0, 25.0);
        let sp = SpoolMotion { phi, omega, accel };
        let r = d.evaluate(q, qd, qdd, sp);
        for (which, scale) in [(0, 1e-3), (1, 1e-1), (2, 1e2)] {
            for j in 0..3 {
                let h = scale * 1e-6;
                let shifted = |sign: f64| {
                    let (mut a, mut b, mut c) = (q, qd, qdd);
                    match which {
                        0 => a[j] += sign * h,
                        1 => b[j] += sign * h,
                        _ => c[j] += sign * h,
                    }
                    d.evaluate(a, b, c, sp).force
                };
                let (fp, fm) = (shifted(1.0), shifted(-1.0));
                let tangent = match which {
                    0 => &r.stiffness,
                    1 => &r.damping,
                    _ => &r.mass,
                };
                for i in 0..3 {
                    let fd = -(fp[i] - fm[i]) / (2.0 * h);
                    let exact = tangent[3 * j + i];
                    let size = tangent.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
                    assert!(
                        (fd - exact).abs() <= 1e-6 * size,
                        "d g[{i}] / d (kind {which})[{j}]: exact {exact:e}, finite differences {fd:e}"
                    );
                }
            }
        }
    }

    /// With theta = 0 the forces are the plain unbalance forcing `U Omega^2 (cos, sin)` plus
    /// the angular-acceleration terms, and the torque of a steady circular synchronous whirl of
    /// radius r lagging by lambda is `-U Omega^2 r sin(lambda)` at every instant.
    #[test]
    fn rigid_disc_limits() {
        let d = DiscUnbalance {
            spool: 0,
            phase: 0.0,
            amount: 2e-4,
        };
        let (omega, accel, r, lambda) = (314.0_f64, 3.0, 5e-5, 0.6_f64);
        for t in [0.0, 0.001, 0.0137] {
            let phi = omega * t;
            let wt = phi - lambda;
            let qdd = [
                -omega * omega * r * wt.cos(),
                -omega * omega * r * wt.sin(),
                0.0,
            ];
            let g = d
                .evaluate([0.0; 3], [0.0; 3], qdd, SpoolMotion { phi, omega, accel })
                .force;
            let (s, c) = phi.sin_cos();
            let want_x = 2e-4 * (omega * omega * c + accel * s);
            let want_y = 2e-4 * (omega * omega * s - accel * c);
            assert!((g[0] - want_x).abs() <= 1e-12 * want_x.abs().max(1.0));
            assert!((g[1] - want_y).abs() <= 1e-12 * want_y.abs().max(1.0));
            let want_t = -2e-4 * omega * omega * r * lambda.sin();
            assert!(
                (g[2] - want_t).abs() <= 1e-9 * want_t.abs(),
                "{} != {want_t}",
                g[2]
            );
        }
    }

    /// The element places each disc's block on the diagonal of its tangent, skips discs
    /// without unbalance, and does not act when none has one.
    #[test]
    fn element_blocks() {
        let discs = vec![
            DiscUnbalance {
                spool: 0,
                phase: 0.0,
                amount: 0.0,
            },
            disc(),
        ];
        let mut e = UnbalanceElement::new(discs, vec![Some(0); 6], 0);
        let q = [0.0, 0.0, 0.0, 1e-5, 2e-5, 1e-3];
        let qd = [0.0, 0.0, 0.0, 0.01, 0.0, 0.5];
        let qdd = [0.0, 0.0, 0.0, 10.0, -5.0, 30.0];
        let ctx = ElementContext {
            t: 0.0,
            phi: [0.0, 2.0],
            omega: [300.0, -500.0],
            accel: [0.0, 1.0],
        };
        let (mut f, mut k, mut c, mut m) = ([0.0; 6], [0.0; 36], [0.0; 36], [0.0; 36]);
        let mut out = ElementResponse {
            force: &mut f,
            stiffness: &mut k,
            damping: &mut c,
            mass: &mut m,
        };
        let x = LocalMotion {
            q: &q,
            qd: &qd,
            qdd: &qdd,
        };
        assert!(e.evaluate(&x, &ctx, &mut out));
        let want = disc().evaluate(
            [1e-5, 2e-5, 1e-3],
            [0.01, 0.0, 0.5],
            [10.0, -5.0, 30.0],
            SpoolMotion {
                phi: 2.0,
                omega: -500.0,
                accel: 1.0,
            },
        );
        assert_eq!(&f[..3], &[0.0; 3]);
        assert_eq!(&f[3..], &want.force);
        for j in 0..3 {
            for i in 0..3 {
                assert_eq!(m[(3 + j) * 6 + 3 + i], want.mass[3 * j + i]);
                assert_eq!(k[(3 + j) * 6 + 3 + i], want.stiffness[3 * j + i]);
                assert_eq!(c[(3 + j) * 6 + 3 + i], want.damping[3 * j + i]);
            }
        }
        assert!(m[..18].iter().all(|&v| v == 0.0));
        e.set_amount(1, 0.0);
        assert!(!e.active());
    }
}
