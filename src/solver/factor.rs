//! The factorised effective matrix `S = c0 M + (1 + alpha)(c1 D + K)` for one step size and one
//! pair of speeds, and the linear part of a step with it (the predictor).
//!
//! S is factorised in a bandwidth-reducing order (reverse Cuthill-McKee; the assembled
//! matrices are sparse and, so ordered, banded) together with `S^-1 B`. The linear part of a
//! step is then a sparse product and two banded triangular solves:
//! `u_lin = ut - S^-1 (K x + D y) + S^-1 B q` for the factorised speeds, plus the lagged
//! gyroscopic correction `S^-1 (-(1 + alpha) dD1 v_est + alpha dD0 v0)`, `v_est = v0 + h a0`,
//! when the actual speeds differ from the factorised ones (its error is second order in h
//! times the relative speed difference).

use faer::Mat;

use super::band::{BandLu, Csr, PivotError, reverse_cuthill_mckee};
use super::system::{Hht, LinearSystem};

/// The effective matrix could not be factorised for the step h.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FactorError {
    /// The elimination met a pivot that is not finite or not positive: `pivot` counts in the
    /// bandwidth-reducing order, `dof` is the free DOF it eliminates, `value` the pivot and
    /// `diagonal` the diagonal entry of S there.
    Pivot {
        h: f64,
        pivot: usize,
        dof: usize,
        value: f64,
        diagonal: f64,
    },
    /// `S^-1 B` is not finite.
    NotFinite { h: f64 },
}

/// The factorised effective matrix for one step size and one pair of speeds.
#[derive(Debug, Clone)]
pub struct Factorization {
    h: f64,
    omega: [f64; 2],
    /// `perm[new] = old` and its inverse.
    perm: Vec<usize>,
    pos: Vec<usize>,
    lu: BandLu,
    k: Csr,
    /// `D = C + Omega_L G_LP + Omega_H G_HP` at the factorised speeds.
    d: Csr,
    g_lp: Csr,
    g_hp: Csr,
    /// `S^-1 B`, n x m.
    pb: Mat<f64>,
    /// A column buffer for refactorisation.
    col: Vec<f64>,
}

/// The coefficients `c0 = 1 / (beta h^2)`, `c1 = gamma / (beta h)` of the HHT relations.
pub(super) fn coefficients(hht: Hht, h: f64) -> (f64, f64) {
    (1.0 / (hht.beta() * h * h), hht.gamma() / (hht.beta() * h))
}

impl Factorization {
    /// Factor `S` for step `h` at the speeds `omega` `[LP, HP]` (allocates: done when the
    /// integrator is built; later changes of step size or speed use [`Self::refactor`]).
    pub fn new(
        sys: &LinearSystem<'_>,
        hht: Hht,
        h: f64,
        omega: [f64; 2],
    ) -> Result<Self, FactorError> {
        let n = sys.m.nrows();
        let (c0, c1) = coefficients(hht, h);
        let a1 = 1.0 + hht.alpha;
        let [omega_lp, omega_hp] = omega;
        let d = |i: usize, j: usize| {
            sys.c[(i, j)] + omega_lp * sys.g_lp[(i, j)] + omega_hp * sys.g_hp[(i, j)]
        };
        let s = |i: usize, j: usize| c0 * sys.m[(i, j)] + a1 * (c1 * d(i, j) + sys.k[(i, j)]);
        let nz = |a: &Mat<f64>, i: usize, j: usize| a[(i, j)] != 0.0 || a[(j, i)] != 0.0;
        let any = |i: usize, j: usize| {
            nz(sys.m, i, j)
                || nz(sys.k, i, j)
                || nz(sys.c, i, j)
                || nz(sys.g_lp, i, j)
                || nz(sys.g_hp, i, j)
        };
        let adj: Vec<Vec<usize>> = (0..n)
            .map(|i| (0..n).filter(|&j| j != i && any(i, j)).collect())
            .collect();
        let perm = reverse_cuthill_mckee(&adj);
        let mut pos = vec![0; n];
        for (new, &old) in perm.iter().enumerate() {
            pos[old] = new;
        }
        let b = (0..n)
            .flat_map(|i| adj[i].iter().map(move |&j| (i, j)))
            .map(|(i, j)| pos[i].abs_diff(pos[j]))
            .max()
            .unwrap_or(0);
        let lu = BandLu::factor(n, b, |i, j| s(perm[i], perm[j]))
            .map_err(|e| pivot_error(h, &perm, e))?;
        let csr = |a: &Mat<f64>| Csr::from_fn(n, n, |i, j| a[(i, j)] != 0.0, |i, j| a[(i, j)]);
        let d_pattern = |i: usize, j: usize| {
            sys.c[(i, j)] != 0.0 || sys.g_lp[(i, j)] != 0.0 || sys.g_hp[(i, j)] != 0.0
        };
        let mut f = Self {
            h,
            omega,
            perm,
            pos,
            lu,
            k: csr(sys.k),
            d: Csr::from_fn(n, n, d_pattern, d),
            g_lp: csr(sys.g_lp),
            g_hp: csr(sys.g_hp),
            pb: Mat::zeros(n, sys.b.ncols()),
            col: vec![0.0; n],
        };
        f.solve_b(sys.b)?;
        Ok(f)
    }

    /// `S^-1 B` from the factors.
    fn solve_b(&mut self, b: &Mat<f64>) -> Result<(), FactorError> {
        for c in 0..b.ncols() {
            for (new, &old) in self.perm.iter().enumerate() {
                self.col[new] = b[(old, c)];
            }
            self.lu.solve_in_place(&mut self.col);
            for (new, &old) in self.perm.iter().enumerate() {
                self.pb[(old, c)] = self.col[new];
            }
        }
        if self.pb.as_ref().norm_max().is_nan() {
            return Err(FactorError::NotFinite { h: self.h });
        }
        Ok(())
    }

    /// Refactor for another step size or other speeds in place, reusing every buffer (the
    /// sparsity pattern, ordering and bandwidth do not depend on them). On an error the
    /// factorisation is unusable until refactored.
    pub fn refactor(
        &mut self,
        sys: &LinearSystem<'_>,
        hht: Hht,
        h: f64,
        omega: [f64; 2],
    ) -> Result<(), FactorError> {
        let (c0, c1) = coefficients(hht, h);
        let a1 = 1.0 + hht.alpha;
        let [omega_lp, omega_hp] = omega;
        let d = |i: usize, j: usize| {
            sys.c[(i, j)] + omega_lp * sys.g_lp[(i, j)] + omega_hp * sys.g_hp[(i, j)]
        };
        let perm = &self.perm;
        let factored = self.lu.refactor(|i, j| {
            let (r, c) = (perm[i], perm[j]);
            c0 * sys.m[(r, c)] + a1 * (c1 * d(r, c) + sys.k[(r, c)])
        });
        // Mark the speeds unusable until all of it is done.
        self.h = f64::NAN;
        factored.map_err(|e| pivot_error(h, &self.perm, e))?;
        self.d.refill(d);
        self.solve_b(sys.b)
            .map_err(|_| FactorError::NotFinite { h })?;
        self.h = h;
        self.omega = omega;
        Ok(())
    }

    /// The step size factorised for.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// The speeds `[LP, HP]` factorised for.
    pub fn speeds(&self) -> [f64; 2] {
        self.omega
    }

    pub fn matches(&self, h: f64, omega: [f64; 2]) -> bool {
        self.h == h && self.omega == omega
    }

    /// Half-bandwidth of S in the reordered numbering.
    pub fn bandwidth(&self) -> usize {
        self.lu.bandwidth()
    }

    /// `S^-1 B`.
    pub(super) fn pb(&self) -> &Mat<f64> {
        &self.pb
    }

    /// Column c of `S^-1 B`.
    pub(super) fn pb_col(&self, c: usize) -> &[f64] {
        self.pb.col_as_slice(c)
    }

    /// `u_lin` of the step from (u0, v0, a0) with the load combination q, from speeds0 to
    /// speeds1 (see the module header); `ut`, `vt` and `u_lin` land in `ws`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn predict(
        &self,
        hht: Hht,
        ws: &mut Predictor,
        u0: &[f64],
        v0: &[f64],
        a0: &[f64],
        q: &[f64],
        speeds0: [f64; 2],
        speeds1: [f64; 2],
    ) {
        let n = u0.len();
        let h = self.h;
        let (beta, gamma, alpha) = (hht.beta(), hht.gamma(), hht.alpha);
        for i in 0..n {
            let (u, v, a) = (u0[i], v0[i], a0[i]);
            let ut = u + h * v + h * h * (0.5 - beta) * a;
            let vt = v + h * (1.0 - gamma) * a;
            ws.ut[i] = ut;
            ws.vt[i] = vt;
            ws.x[i] = (1.0 + alpha) * ut - alpha * u;
            ws.y[i] = (1.0 + alpha) * vt - alpha * v;
            ws.w[i] = 0.0;
        }
        self.k.mul_add(&ws.x, 1.0, &mut ws.w);
        self.d.mul_add(&ws.y, 1.0, &mut ws.w);
        let d_lp = (speeds1[0] - self.omega[0], speeds0[0] - self.omega[0]);
        let d_hp = (speeds1[1] - self.omega[1], speeds0[1] - self.omega[1]);
        for (g, (d1, d0)) in [(&self.g_lp, d_lp), (&self.g_hp, d_hp)] {
            if (d1, d0) == (0.0, 0.0) {
                continue;
            }
            // w -= correction force, i.e. w += G ((1 + alpha) d1 v_est - alpha d0 v0).
            for i in 0..n {
                let vest = v0[i] + h * a0[i];
                ws.corr[i] = (1.0 + alpha) * d1 * vest - alpha * d0 * v0[i];
            }
            g.mul_add(&ws.corr, 1.0, &mut ws.w);
        }
        for (new, &old) in self.perm.iter().enumerate() {
            ws.z[new] = ws.w[old];
        }
        self.lu.solve_in_place(&mut ws.z);
        for i in 0..n {
            ws.u_lin[i] = ws.ut[i] - ws.z[self.pos[i]];
        }
        for (c, &qc) in q.iter().enumerate() {
            if qc != 0.0 {
                for (o, p) in ws.u_lin.iter_mut().zip(self.pb.col_as_slice(c)) {
                    *o += p * qc;
                }
            }
        }
    }
}

fn pivot_error(h: f64, perm: &[usize], e: PivotError) -> FactorError {
    FactorError::Pivot {
        h,
        pivot: e.index,
        dof: perm.get(e.index).copied().unwrap_or(e.index),
        value: e.value,
        diagonal: e.diagonal,
    }
}

/// Preallocated vectors of the linear part of a step (n each).
#[derive(Debug, Clone)]
pub(super) struct Predictor {
    pub ut: Vec<f64>,
    pub vt: Vec<f64>,
    /// The part of u1 that does not depend on the nonlinear forces.
    pub u_lin: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    w: Vec<f64>,
    z: Vec<f64>,
    corr: Vec<f64>,
}

impl Predictor {
    pub fn new(n: usize) -> Self {
        let z = || vec![0.0; n];
        Self {
            ut: z(),
            vt: z(),
            u_lin: z(),
            x: z(),
            y: z(),
            w: z(),
            z: z(),
            corr: z(),
        }
    }
}
