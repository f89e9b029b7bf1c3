//! The rub law between a disc and the casing (Ma et al. 2018, eqs. 1-4): penalty normal force
//! and regularised Coulomb friction, returning the forces AND their exact tangent.
//!
//! # Contact DOFs
//!
//! `q = [x_d, y_d, theta_d, x_c, y_c]`: the disc centre's lateral displacements, the disc's
//! torsional twist, and the lateral displacements of the casing node opposite it. `qd` are their
//! velocities. The forces returned are the generalised forces on these DOFs (forces on the disc
//! and casing in N, the torque on the disc's torsion DOF in N m).
//!
//! # Law
//!
//! Relative position `r = (x_d - x_c + x_m, y_d - y_c + y_m)` with the casing centre offset
//! `(x_m, y_m)`, `e = |(x_m, y_m)|`; `xi = |r|`; penetration `delta = xi - e - c` when positive.
//! Normal `n = r / xi` (from the casing centre to the disc centre) and tangent `t = (-n_y, n_x)`
//! (the +z sense of rotation). Normal force `F_N = k_r delta`, on the disc `-F_N n`, on the casing
//! `+F_N n`. The disc rim slides on the casing at
//! `v_s = (Omega + theta_d') R_d + (v_d - v_c) . t`, and the friction `F_T = mu F_N s(v_s)` with
//! `s(v) = v / sqrt(v^2 + v_eps^2)` acts on the disc as `-F_T t` at the rim, so the disc also gets
//! the torque `-F_T R_d` about +z; the casing gets `+F_T t`.
//!
//! # In the implicit step
//!
//! [`RubElement`] binds the law to the model (the free DOF of each contact coordinate, the load
//! columns of the contact forces, the spool spinning the disc) as a
//! [`NonlinearElement`] of the integrator: forces with the exact stiffness and damping tangents
//! (no mass part), acting while in contact, refused beyond the penetration limit.

use std::ops::Range;

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

use crate::solver::{ElementContext, ElementResponse, LocalMotion, NonlinearElement, OutOfRange};

pub type Vec5 = SVector<f64, 5>;
pub type Mat5 = SMatrix<f64, 5, 5>;

/// A step is refused when the rub penetration exceeds this many clearances and
/// [`PENETRATION_LIMIT_FLOOR`]: the penalty law models local contact deformation, orders of
/// magnitude below the clearance (14 um against 100 um at the Table 2 peak).
pub const PENETRATION_LIMIT_FACTOR: f64 = 10.0;
/// Penetration (m) below which no step is refused, however small the clearance.
pub const PENETRATION_LIMIT_FLOOR: f64 = 1e-3;

/// Parameters of one rub pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubLaw {
    /// Contact stiffness k_r (N/m).
    pub stiffness: f64,
    /// Friction coefficient mu.
    pub friction: f64,
    /// Minimum gap c (m).
    pub clearance: f64,
    /// Casing centre offset (x_m, y_m) (m).
    pub offset: [f64; 2],
    /// Disc radius R_d (m).
    pub disc_radius: f64,
    /// Velocity scale v_eps of the friction sign regularisation (m/s).
    pub regularisation: f64,
}

/// Forces on the contact DOFs, their tangents, and the quantities users read.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RubState {
    /// Generalised forces on `[x_d, y_d, theta_d, x_c, y_c]`.
    pub force: Vec5,
    /// `-d force / d q`: the contact's tangent stiffness.
    pub stiffness: Mat5,
    /// `-d force / d qd`: the contact's tangent damping.
    pub damping: Mat5,
    pub penetration: f64,
    pub normal_force: f64,
    /// F_T = mu F_N s(v_s), signed like the sliding velocity.
    pub friction_force: f64,
    pub sliding_velocity: f64,
    pub in_contact: bool,
}

impl RubLaw {
    /// The largest penetration (m) the penalty law is trusted with:
    /// [`PENETRATION_LIMIT_FACTOR`] clearances, at least [`PENETRATION_LIMIT_FLOOR`].
    pub fn penetration_limit(&self) -> f64 {
        (PENETRATION_LIMIT_FACTOR * self.clearance).max(PENETRATION_LIMIT_FLOOR)
    }

    /// Eccentricity e = |(x_m, y_m)|.
    pub fn eccentricity(&self) -> f64 {
        self.offset[0].hypot(self.offset[1])
    }

    /// Evaluate the law at contact displacements `q`, velocities `qd`, and disc spin `spin`
    /// (rad/s, the rigid spool speed).
    pub fn evaluate(&self, q: &Vec5, qd: &Vec5, spin: f64) -> RubState {
        let r = Vector2::new(q[0] - q[3] + self.offset[0], q[1] - q[4] + self.offset[1]);
        let xi = r.norm();
        let delta = xi - self.eccentricity() - self.clearance;
        if delta <= 0.0 || xi == 0.0 {
            return RubState {
                penetration: 0.0,
                ..Default::default()
            };
        }
        let (k, mu, rd, eps) = (
            self.stiffness,
            self.friction,
            self.disc_radius,
            self.regularisation,
        );
        let n = r / xi;
        let t = Vector2::new(-n[1], n[0]);
        let rot = Matrix2::new(0.0, -1.0, 1.0, 0.0);
        let proj = (Matrix2::identity() - n * n.transpose()) / xi; // dn/dr
        let dt_dr = rot * proj;
        let w = Vector2::new(qd[0] - qd[3], qd[1] - qd[4]);
        let vs = (spin + qd[2]) * rd + w.dot(&t);
        let root = (vs * vs + eps * eps).sqrt();
        let s = vs / root;
        let ds = eps * eps / (root * root * root);
        let fnorm = k * delta;
        let ft = mu * fnorm * s;

        // Forces on the disc (2), its torque, and on the casing (2).
        let f_disc = -fnorm * n - ft * t;
        let torque = -ft * rd;
        let mut force = Vec5::zeros();
        force[0] = f_disc[0];
        force[1] = f_disc[1];
        force[2] = torque;
        force[3] = -f_disc[0];
        force[4] = -f_disc[1];

        // Derivatives with respect to r (2), w (2) and theta_d' (1).
        let dvs_dr = (w.transpose() * dt_dr).transpose(); // column 2-vector
        let dfn_dr = -k * (n * n.transpose() + delta * proj);
        let dft_dr = mu * k * (s * n + delta * ds * dvs_dr); // dF_T/dr as column
        let dff_dr = -(t * dft_dr.transpose() + ft * dt_dr);
        let dfdisc_dr = dfn_dr + dff_dr;
        let dfdisc_dw = -(mu * fnorm * ds) * t * t.transpose();
        let dfdisc_dth = -(mu * fnorm * ds * rd) * t;
        let dtq_dr = -rd * dft_dr;
        let dtq_dw = -rd * mu * fnorm * ds * t;
        let dtq_dth = -rd * rd * mu * fnorm * ds;

        // Chain to the contact DOFs: r and w depend on (x_d, y_d) with +1 and (x_c, y_c) with -1.
        let mut dq = Mat5::zeros();
        let mut dqd = Mat5::zeros();
        for (col, sign) in [(0usize, 1.0), (3, -1.0)] {
            for j in 0..2 {
                for i in 0..2 {
                    dq[(i, col + j)] = sign * dfdisc_dr[(i, j)];
                    dq[(3 + i, col + j)] = -sign * dfdisc_dr[(i, j)];
                    dqd[(i, col + j)] = sign * dfdisc_dw[(i, j)];
                    dqd[(3 + i, col + j)] = -sign * dfdisc_dw[(i, j)];
                }
                dq[(2, col + j)] = sign * dtq_dr[j];
                dqd[(2, col + j)] = sign * dtq_dw[j];
            }
        }
        for i in 0..2 {
            dqd[(i, 2)] = dfdisc_dth[i];
            dqd[(3 + i, 2)] = -dfdisc_dth[i];
        }
        dqd[(2, 2)] = dtq_dth;

        RubState {
            force,
            stiffness: -dq,
            damping: -dqd,
            penetration: delta,
            normal_force: fnorm,
            friction_force: ft,
            sliding_velocity: vs,
            in_contact: true,
        }
    }
}

/// Where a rub pair sits in the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RubPlacement {
    /// Free DOF index of `[x_d, y_d, theta_d, x_c, y_c]` (`None` for a constrained one).
    pub dofs: [Option<usize>; 5],
    /// First of the five load columns of the contact forces.
    pub first_column: usize,
    /// Spool (0 LP, 1 HP) whose speed spins the disc.
    pub spool: usize,
}

impl RubPlacement {
    /// The contact coordinates and their velocities in the free-DOF vectors u, v.
    pub fn gather(&self, u: &[f64], v: &[f64]) -> (Vec5, Vec5) {
        let pick = |x: &[f64], j: usize| self.dofs[j].and_then(|i| x.get(i)).map_or(0.0, |x| *x);
        (
            Vec5::from_fn(|j, _| pick(u, j)),
            Vec5::from_fn(|j, _| pick(v, j)),
        )
    }
}

/// The rub law of one pair as a nonlinear element of the implicit step; it keeps the state of
/// its last evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct RubElement {
    law: RubLaw,
    at: RubPlacement,
    last: RubState,
}

impl RubElement {
    pub fn new(law: RubLaw, at: RubPlacement) -> Self {
        Self {
            law,
            at,
            last: RubState::default(),
        }
    }

    /// The state of the last evaluation (after a converged step, the step's end).
    pub fn state(&self) -> &RubState {
        &self.last
    }
}

/// Every entry of a 5 x 5 tangent, in column-major order.
const ALL_ENTRIES: [usize; 25] = {
    let mut all = [0; 25];
    let mut i = 0;
    while i < 25 {
        all[i] = i;
        i += 1;
    }
    all
};

impl NonlinearElement for RubElement {
    fn dofs(&self) -> &[Option<usize>] {
        &self.at.dofs
    }

    /// In contact it writes all five forces and the whole stiffness and damping (the mass
    /// tangent stays zero).
    fn tangent_pattern(&self) -> Option<&[usize]> {
        Some(&ALL_ENTRIES)
    }

    fn load_columns(&self) -> Range<usize> {
        self.at.first_column..self.at.first_column + 5
    }

    fn evaluate(
        &mut self,
        x: &LocalMotion<'_>,
        ctx: &ElementContext,
        out: &mut ElementResponse<'_>,
    ) -> bool {
        let local = |v: &[f64]| Vec5::from_fn(|j, _| v.get(j).copied().unwrap_or(0.0));
        let spin = ctx.omega.get(self.at.spool).copied().unwrap_or(0.0);
        self.last = self.law.evaluate(&local(x.q), &local(x.qd), spin);
        let g = &self.last;
        if !g.in_contact {
            return false;
        }
        for (dst, src) in [
            (&mut *out.force, g.force.as_slice()),
            (&mut *out.stiffness, g.stiffness.as_slice()),
            (&mut *out.damping, g.damping.as_slice()),
        ] {
            for (d, s) in dst.iter_mut().zip(src) {
                *d = *s;
            }
        }
        true
    }

    fn check(&self) -> Result<(), OutOfRange> {
        let limit = self.law.penetration_limit();
        if self.last.penetration > limit {
            Err(OutOfRange {
                value: self.last.penetration,
                limit,
            })
        } else {
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> RubLaw {
        RubLaw {
            stiffness: 8e6,
            friction: 0.3,
            clearance: 1e-4,
            offset: [8e-5, 0.0],
            disc_radius: 0.2331,
            regularisation: 0.05,
        }
    }

    #[test]
    fn no_force_inside_the_clearance() {
        let s = law().evaluate(&Vec5::new(5e-5, 0.0, 0.0, 0.0, 0.0), &Vec5::zeros(), 300.0);
        assert!(!s.in_contact);
        assert_eq!(s.force, Vec5::zeros());
    }

    #[test]
    fn tangent_matches_finite_differences() {
        let l = law();
        let spin = 0.3; // slow, so the regularisation's curvature matters
        let q = Vec5::new(1.3e-4, 0.9e-4, 1e-3, -1e-5, 2e-5);
        let qd = Vec5::new(0.01, -0.02, 0.05, 0.003, -0.001);
        let s = l.evaluate(&q, &qd, spin);
        assert!(s.in_contact);
        for j in 0..5 {
            for (vel, h) in [(false, 1e-10), (true, 1e-7)] {
                let (mut qp, mut qm, mut vp, mut vm) = (q, q, qd, qd);
                if vel {
                    vp[j] += h;
                    vm[j] -= h;
                } else {
                    qp[j] += h;
                    qm[j] -= h;
                }
                let fp = l.evaluate(&qp, &vp, spin).force;
                let fm = l.evaluate(&qm, &vm, spin).force;
                let fd = -(fp - fm) / (2.0 * h);
                let an = if vel {
                    s.damping.column(j).into_owned()
                } else {
                    s.stiffness.column(j).into_owned()
                };
                let scale = an.norm().max(fd.norm()).max(1e-12);
                assert!(
                    (an - fd).norm() < 1e-5 * scale,
                    "column {j} vel {vel}: {an} vs {fd}"
                );
            }
        }
    }

    #[test]
    fn normal_force_is_radial_and_friction_opposes_sliding() {
        let l = law();
        // Disc displaced along +x beyond e + c: contact at +x.
        let q = Vec5::new(1.5e-4, 0.0, 0.0, 0.0, 0.0);
        let s = l.evaluate(&q, &Vec5::zeros(), 300.0);
        let delta = 1.5e-4 + 8e-5 - 8e-5 - 1e-4;
        assert!((s.penetration - delta).abs() < 1e-15);
        assert!((s.normal_force - 8e6 * delta).abs() < 1e-6);
        // Normal pushes the disc back (-x); the rim moves +y at the contact point (spin about
        // +z), so friction on the disc points -y, and its torque opposes the spin.
        assert!(s.force[0] < 0.0 && s.force[1] < 0.0 && s.force[2] < 0.0);
        assert!((s.force[0] + s.normal_force).abs() < 1e-9);
        // Nearly saturated friction: |F_T| -> mu F_N.
        assert!((s.friction_force - 0.3 * s.normal_force).abs() < 1e-6 * s.normal_force);
        // Action and reaction.
        assert_eq!(s.force[3], -s.force[0]);
        assert_eq!(s.force[4], -s.force[1]);
        // Reversed spin reverses the friction.
        let r = l.evaluate(&q, &Vec5::zeros(), -300.0);
        assert!(r.force[1] > 0.0 && r.force[2] > 0.0);
    }

    #[test]
    fn frictionless_normal_force_is_conservative() {
        // With mu = 0 the force is the gradient of k (xi - e - c)^2 / 2: its tangent is symmetric.
        let l = RubLaw {
            friction: 0.0,
            ..law()
        };
        let s = l.evaluate(
            &Vec5::new(1.2e-4, 1.1e-4, 0.0, 1e-5, 0.0),
            &Vec5::zeros(),
            100.0,
        );
        let k = s.stiffness;
        assert!((k - k.transpose()).norm() < 1e-9 * k.norm());
        assert_eq!(s.damping, Mat5::zeros());
    }
}
