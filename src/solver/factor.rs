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
//!
//! Everything of the step lives in that order: the predictor's vectors, the rows of
//! `[K | D]` (one pass over `[x; y]`), the padded banded solve, and `S^-1 B`, so that
//! `u1 = ut - z + sum_c (S^-1 B)_c t_c` over the nonzero load terms `t_c` (q, then the
//! elements' forces) is a few vector passes that also check the result; the state is
//! gathered from the caller's order at the start and scattered back when a step is accepted.
//! Each entry sees the same operations in the same order as the plain kernels, so the
//! results do not depend on this layout.

use faer::Mat;
use faer::traits::pulp::{Simd, WithSimd};

use super::band::{BandLu, Csr, PivotError, reverse_cuthill_mckee};
use super::product::StiffDamp;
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
    /// The rows of `[K | D]`, `D = C + Omega_L G_LP + Omega_H G_HP` at the factorised speeds,
    /// in the factorised order.
    kd: StiffDamp,
    /// G_LP and G_HP in the factorised order.
    g_lp: Csr,
    g_hp: Csr,
    /// `S^-1 B` in the factorised order, by columns of n rounded up to 4 rows (the rows past
    /// n zero): entry (r, c) at `c np + r`.
    pb: Vec<f64>,
    /// Load columns m.
    m: usize,
    /// A column buffer for refactorisation.
    col: Vec<f64>,
    /// Counts the factorisations made in this one (by [`Self::refactor`]).
    generation: u64,
}

/// The rows of the vectors of the corrector: n rounded up to a multiple of 4.
fn padded_rows(n: usize) -> usize {
    n.div_ceil(4) * 4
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
        // 32-bit indices hold any system whose dense n x n matrices fit in memory; one that
        // does not fit them cannot be stepped either.
        let kd = StiffDamp::new(&csr(sys.k), &Csr::from_fn(n, n, d_pattern, d), &perm, &pos)
            .ok_or(FactorError::NotFinite { h })?;
        let m = sys.b.ncols();
        let mut f = Self {
            h,
            omega,
            lu,
            kd,
            g_lp: csr(sys.g_lp).permuted(&perm, &pos),
            g_hp: csr(sys.g_hp).permuted(&perm, &pos),
            perm,
            pos,
            pb: vec![0.0; padded_rows(n) * m],
            m,
            col: vec![0.0; n],
            generation: 0,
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
            for (r, &v) in self.col.iter().enumerate() {
                self.pb[c * padded_rows(self.col.len()) + r] = v;
            }
        }
        if self.pb.iter().any(|v| v.is_nan()) {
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
        self.generation = self.generation.wrapping_add(1);
        factored.map_err(|e| pivot_error(h, &self.perm, e))?;
        self.kd.refill_d(d);
        self.solve_b(sys.b)
            .map_err(|_| FactorError::NotFinite { h })?;
        self.h = h;
        self.omega = omega;
        Ok(())
    }

    /// Changes with every refactorisation.
    pub(super) fn generation(&self) -> u64 {
        self.generation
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

    /// The linear part of the step last predicted into `ws`, for the condensed iteration.
    pub(super) fn linear_part<'a>(&'a self, ws: &'a Predictor) -> LinearPart<'a> {
        LinearPart { f: self, ws }
    }

    /// `u_lin` of the step from (u0, v0, a0) with the load combination q, from speeds0 to
    /// speeds1 (see the module header), in `ws`: `ut`, `vt`, the solved `z` and the load terms
    /// of q (its nonzero entries, in column order).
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
        let n = self.perm.len();
        let h = self.h;
        let (beta, gamma, alpha) = (hht.beta(), hht.gamma(), hht.alpha);
        // The state in the factorised order, then the predictors in one pass over it.
        let gathered = ws.u0.iter_mut().zip(&mut ws.v0).zip(&mut ws.a0);
        for (((u, v), a), &i) in gathered.zip(&self.perm) {
            (*u, *v, *a) = (u0[i], v0[i], a0[i]);
        }
        let (xs, ys) = ws.xy[..2 * n].split_at_mut(n);
        let ends = ws.ut.iter_mut().zip(&mut ws.vt).zip(xs.iter_mut().zip(ys));
        let starts = ws.u0.iter().zip(&ws.v0).zip(&ws.a0);
        for (((ut, vt), (x, y)), ((&u, &v), &a)) in ends.zip(starts) {
            *ut = u + h * v + h * h * (0.5 - beta) * a;
            *vt = v + h * (1.0 - gamma) * a;
            *x = (1.0 + alpha) * *ut - alpha * u;
            *y = (1.0 + alpha) * *vt - alpha * v;
        }
        let p = self.lu.padding();
        let w = &mut ws.z[p..p + n];
        self.kd.apply(&ws.xy, w);
        let d_lp = (speeds1[0] - self.omega[0], speeds0[0] - self.omega[0]);
        let d_hp = (speeds1[1] - self.omega[1], speeds0[1] - self.omega[1]);
        for (g, (d1, d0)) in [(&self.g_lp, d_lp), (&self.g_hp, d_hp)] {
            if (d1, d0) == (0.0, 0.0) {
                continue;
            }
            // w -= correction force, i.e. w += G ((1 + alpha) d1 v_est - alpha d0 v0).
            for ((c, &v), &a) in ws.corr.iter_mut().zip(&ws.v0).zip(&ws.a0) {
                let vest = v + h * a;
                *c = (1.0 + alpha) * d1 * vest - alpha * d0 * v;
            }
            g.mul_add(&ws.corr, 1.0, w);
        }
        self.lu.solve_padded(&mut ws.z);
        ws.terms.clear();
        ws.terms.extend(
            q.iter()
                .enumerate()
                .filter(|(_, q)| **q != 0.0)
                .map(|(c, q)| (c, *q)),
        );
    }

    /// `u1 = ut - z + sum_c (S^-1 B)_c t_c` over `ws`'s load terms, into `ws`; `Err` with the
    /// largest magnitude (NaN ignored) if it is not finite or exceeds `limit`.
    pub(super) fn correct(
        &self,
        ws: &mut Predictor,
        limit: f64,
        c0: f64,
        gamma_h: f64,
    ) -> Result<(), f64> {
        let n = self.perm.len();
        // Finite and within the limit: `|u| <= limit` with a finite limit (false for NaN).
        let limit = limit.min(f64::MAX);
        let ok = self.lu.arch().dispatch(Correct {
            f: self,
            ws,
            limit,
            c0,
            gamma_h,
        });
        if !ok {
            let mut max_u: f64 = 0.0;
            let mut finite = true;
            for &[u, ..] in &ws.end[..n] {
                finite &= u.is_finite();
                max_u = max_u.max(u.abs());
            }
            if !finite || max_u > limit {
                return Err(max_u);
            }
        }
        Ok(())
    }

    /// The pass of [`Self::correct`]: `u1 = ut - z`, plus each load term's column of
    /// `S^-1 B` in turn, then `a1 = c0 (u1 - ut)` and `v1 = vt + gamma h a1`; whether every
    /// row is finite and within `limit` (the rows past n are zero).
    #[inline(always)]
    fn correct_rows(&self, ws: &mut Predictor, limit: f64, c0: f64, gamma_h: f64) -> bool {
        let np = ws.ut.len();
        let p = self.lu.padding();
        let (u1, ut, vt, z) = (
            &mut ws.u1[..np],
            &ws.ut[..np],
            &ws.vt[..np],
            &ws.z[p..p + np],
        );
        for ((u, t), z) in u1.iter_mut().zip(ut).zip(z) {
            *u = t - z;
        }
        for &(c, t) in &ws.terms {
            let col = &self.pb[c * np..(c + 1) * np];
            for (u, p) in u1.iter_mut().zip(col) {
                *u += p * t;
            }
        }
        let mut ok = true;
        for (((end, &u), t), vt) in ws.end.iter_mut().zip(&*u1).zip(ut).zip(vt) {
            let a = c0 * (u - t);
            *end = [u, vt + gamma_h * a, a, 0.0];
            ok &= u.abs() <= limit;
        }
        ok
    }

    /// The accepted step from `ws` (after [`Self::correct`]) into the caller's order.
    pub(super) fn accept(&self, ws: &Predictor, u: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        let outs = u.iter_mut().zip(v.iter_mut()).zip(a.iter_mut());
        for (((u, v), a), &r) in outs.zip(&self.pos) {
            [*u, *v, *a, _] = ws.end[r];
        }
    }
}

/// [`Factorization::correct`]'s pass as an operation for the widest vectors the processor
/// has.
struct Correct<'a> {
    f: &'a Factorization,
    ws: &'a mut Predictor,
    limit: f64,
    c0: f64,
    gamma_h: f64,
}

impl WithSimd for Correct<'_> {
    type Output = bool;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) -> bool {
        self.f
            .correct_rows(self.ws, self.limit, self.c0, self.gamma_h)
    }
}

/// The linear part of a step at the caller's DOFs: what the condensed iteration reads.
pub(super) struct LinearPart<'a> {
    f: &'a Factorization,
    ws: &'a Predictor,
}

impl LinearPart<'_> {
    /// The number of DOFs n.
    pub fn order(&self) -> usize {
        self.f.perm.len()
    }

    /// The number of load columns m.
    pub fn columns(&self) -> usize {
        self.f.m
    }

    /// Row i of `S^-1 B`: entry c at `c np`.
    fn pb_row(&self, i: usize) -> (&[f64], usize) {
        (&self.f.pb[self.f.pos[i]..], self.ws.ut.len())
    }

    /// Entry (i, c) of `S^-1 B`.
    pub fn pb(&self, i: usize, c: usize) -> f64 {
        let (row, np) = self.pb_row(i);
        row[c * np]
    }

    /// `u_lin[i] = ut[i] - z[i] + sum_c (S^-1 B)_ic q_c`.
    pub fn u_lin(&self, i: usize) -> f64 {
        let r = self.f.pos[i];
        let mut u = self.ws.ut[r] - self.ws.z[self.f.lu.padding() + r];
        let (row, np) = self.pb_row(i);
        for &(c, q) in &self.ws.terms {
            u += row[c * np] * q;
        }
        u
    }

    pub fn ut(&self, i: usize) -> f64 {
        self.ws.ut[self.f.pos[i]]
    }

    pub fn vt(&self, i: usize) -> f64 {
        self.ws.vt[self.f.pos[i]]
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

/// Preallocated vectors of the linear part of a step, in the factorised order.
#[derive(Debug, Clone)]
pub(super) struct Predictor {
    /// `ut`, `vt` (n rounded up to 4, the rows past n zero).
    ut: Vec<f64>,
    vt: Vec<f64>,
    /// `u1`, and the step's end `[u1, v1, a1, 0]` per row (n rounded up to 4 each).
    u1: Vec<f64>,
    end: Vec<[f64; 4]>,
    /// `[x; y]` (2n).
    xy: Vec<f64>,
    /// The banded solve's vector, padded on both sides ([`BandLu::padding`]).
    z: Vec<f64>,
    corr: Vec<f64>,
    /// The state at the start of the step (n each).
    u0: Vec<f64>,
    v0: Vec<f64>,
    a0: Vec<f64>,
    /// The nonzero load terms `(column, coefficient)` of `u1`.
    terms: Vec<(usize, f64)>,
}

impl Predictor {
    /// For the factorisations of this system (all share the ordering and the bandwidth), with
    /// room for `terms` load terms (the load columns and every element's coordinates).
    pub fn new(f: &Factorization, terms: usize) -> Self {
        let n = f.perm.len();
        let np = padded_rows(n);
        let z = |len: usize| vec![0.0; len];
        Self {
            ut: z(np),
            vt: z(np),
            u1: z(np),
            end: vec![[0.0; 4]; np],
            xy: z(f.kd.input_len()),
            z: z(np + 2 * f.lu.padding()),
            corr: z(n),
            u0: z(n),
            v0: z(n),
            a0: z(n),
            terms: Vec::with_capacity(terms),
        }
    }

    /// Add the load term `coef` of column c to `u1`.
    pub fn add_term(&mut self, c: usize, coef: f64) {
        self.terms.push((c, coef));
    }
}
