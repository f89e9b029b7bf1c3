//! The fixed-step implicit integrator: HHT-alpha (Hilber, Hughes, Taylor 1977), which is
//! Newmark's average-acceleration rule for alpha = 0.
//!
//! For `M a + D v + K u = B p(t)` (D = C + Omega_L G_LP + Omega_H G_HP, p the amplitudes of the
//! load columns B), a step of size h from (u0, v0, a0) solves
//! `M a1 + (1 + alpha)(D v1 + K u1) - alpha (D v0 + K u0) = B ((1 + alpha) p1 - alpha p0)` with
//! `u1 = u0 + h v0 + h^2 ((1/2 - beta) a0 + beta a1)`, `v1 = v0 + h ((1 - gamma) a0 + gamma a1)`,
//! `beta = (1 - alpha)^2 / 4`, `gamma = 1/2 - alpha`, `alpha` in [-1/3, 0]. Second order,
//! unconditionally stable; alpha < 0 damps the highest frequencies.
//!
//! Written for u1 with `c0 = 1 / (beta h^2)`, `c1 = gamma / (beta h)`, predictors
//! `ut = u0 + h v0 + h^2 (1/2 - beta) a0`, `vt = v0 + h (1 - gamma) a0`, the effective matrix
//! `S = c0 M + (1 + alpha)(c1 D + K)` and `q = (1 + alpha) p1 - alpha p0`, the step is
//! `u1 = ut - S^-1 (K x + D y) + S^-1 B q` with `x = (1 + alpha) ut - alpha u0` and
//! `y = (1 + alpha) vt - alpha v0`.
//! A [`Factorization`] holds, for one step size and one pair of speeds, the LU factors of S in
//! a bandwidth-reducing order (reverse Cuthill-McKee; the assembled matrices are sparse and,
//! so ordered, banded) and `S^-1 B`. A step is then a sparse product and two banded triangular
//! solves: no dense n x n work and no allocation.

pub mod band;

use faer::Mat;

use band::{BandLu, Csr, reverse_cuthill_mckee};

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hht {
    /// HHT alpha in [-1/3, 0]; 0 is Newmark's average acceleration (no numerical dissipation).
    pub alpha: f64,
}

impl Hht {
    pub fn beta(&self) -> f64 {
        (1.0 - self.alpha).powi(2) / 4.0
    }
    pub fn gamma(&self) -> f64 {
        0.5 - self.alpha
    }
}

/// The matrices of a linear second-order system with speed-dependent gyroscopics.
pub struct LinearSystem<'a> {
    pub m: &'a Mat<f64>,
    pub k: &'a Mat<f64>,
    pub c: &'a Mat<f64>,
    pub g_lp: &'a Mat<f64>,
    pub g_hp: &'a Mat<f64>,
    /// Load columns B (n x m).
    pub b: &'a Mat<f64>,
}

/// The factorised effective matrix for one step size and one pair of speeds.
#[derive(Debug, Clone)]
pub struct Factorization {
    pub h: f64,
    pub omega_lp: f64,
    pub omega_hp: f64,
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
    pub pb: Mat<f64>,
    /// A column buffer for refactorisation.
    col: Vec<f64>,
}

impl Factorization {
    /// Factor `S` for step `h` at the given speeds (allocates: done at initialisation; later
    /// changes of step size or speed use [`Self::refactor`]).
    pub fn new(
        sys: &LinearSystem<'_>,
        hht: Hht,
        h: f64,
        omega_lp: f64,
        omega_hp: f64,
    ) -> Option<Self> {
        let n = sys.m.nrows();
        let (c0, c1) = (1.0 / (hht.beta() * h * h), hht.gamma() / (hht.beta() * h));
        let a1 = 1.0 + hht.alpha;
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
        let lu = BandLu::factor(n, b, |i, j| s(perm[i], perm[j]))?;
        let csr = |a: &Mat<f64>| Csr::from_fn(n, n, |i, j| a[(i, j)] != 0.0, |i, j| a[(i, j)]);
        let d_pattern = |i: usize, j: usize| {
            sys.c[(i, j)] != 0.0 || sys.g_lp[(i, j)] != 0.0 || sys.g_hp[(i, j)] != 0.0
        };
        let mut pb = Mat::zeros(n, sys.b.ncols());
        let mut col = vec![0.0; n];
        for c in 0..sys.b.ncols() {
            for (new, &old) in perm.iter().enumerate() {
                col[new] = sys.b[(old, c)];
            }
            lu.solve_in_place(&mut col);
            for (new, &old) in perm.iter().enumerate() {
                pb[(old, c)] = col[new];
            }
        }
        if pb.as_ref().norm_max().is_nan() {
            return None;
        }
        Some(Self {
            h,
            omega_lp,
            omega_hp,
            perm,
            pos,
            lu,
            k: csr(sys.k),
            d: Csr::from_fn(n, n, d_pattern, d),
            g_lp: csr(sys.g_lp),
            g_hp: csr(sys.g_hp),
            pb,
            col,
        })
    }

    /// Refactor for another step size or other speeds in place, reusing every buffer (the
    /// sparsity pattern, ordering and bandwidth do not depend on them). `false` if the
    /// factorisation fails; the factorisation is then unusable until refactored.
    pub fn refactor(
        &mut self,
        sys: &LinearSystem<'_>,
        hht: Hht,
        h: f64,
        omega_lp: f64,
        omega_hp: f64,
    ) -> bool {
        let (c0, c1) = (1.0 / (hht.beta() * h * h), hht.gamma() / (hht.beta() * h));
        let a1 = 1.0 + hht.alpha;
        let d = |i: usize, j: usize| {
            sys.c[(i, j)] + omega_lp * sys.g_lp[(i, j)] + omega_hp * sys.g_hp[(i, j)]
        };
        let perm = &self.perm;
        let ok = self.lu.refactor(|i, j| {
            let (r, c) = (perm[i], perm[j]);
            c0 * sys.m[(r, c)] + a1 * (c1 * d(r, c) + sys.k[(r, c)])
        });
        // Mark the speeds unusable until all of it is done.
        self.h = f64::NAN;
        if !ok {
            return false;
        }
        self.d.refill(d);
        for c in 0..sys.b.ncols() {
            for (new, &old) in self.perm.iter().enumerate() {
                self.col[new] = sys.b[(old, c)];
            }
            self.lu.solve_in_place(&mut self.col);
            for (new, &old) in self.perm.iter().enumerate() {
                self.pb[(old, c)] = self.col[new];
            }
        }
        if self.pb.as_ref().norm_max().is_nan() {
            return false;
        }
        self.h = h;
        self.omega_lp = omega_lp;
        self.omega_hp = omega_hp;
        true
    }

    pub fn matches(&self, h: f64, omega_lp: f64, omega_hp: f64) -> bool {
        self.h == h && self.omega_lp == omega_lp && self.omega_hp == omega_hp
    }

    /// Half-bandwidth of S in the reordered numbering.
    pub fn bandwidth(&self) -> usize {
        self.lu.b
    }
}

/// Preallocated vectors for one step.
#[derive(Debug, Clone)]
pub struct Workspace {
    pub ut: Mat<f64>,
    pub vt: Mat<f64>,
    /// The part of u1 that does not depend on the contact forces.
    pub u_lin: Mat<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    w: Vec<f64>,
    z: Vec<f64>,
    corr: Vec<f64>,
}

impl Workspace {
    pub fn new(n: usize) -> Self {
        let z = || Mat::zeros(n, 1);
        Self {
            ut: z(),
            vt: z(),
            u_lin: z(),
            x: vec![0.0; n],
            y: vec![0.0; n],
            w: vec![0.0; n],
            z: vec![0.0; n],
            corr: vec![0.0; n],
        }
    }
}

/// `u_lin = ut - S^-1 (K x + D y) + S^-1 B q` for the factorised speeds, plus the lagged
/// gyroscopic correction `S^-1 (-(1 + alpha) dD1 v_est + alpha dD0 v0)`, `v_est = v0 + h a0`,
/// when the actual speeds differ from the factorised ones (its error is second order in h
/// times the relative speed difference).
#[allow(clippy::too_many_arguments)]
pub fn linear_predictor(
    f: &Factorization,
    hht: Hht,
    ws: &mut Workspace,
    u0: &Mat<f64>,
    v0: &Mat<f64>,
    a0: &Mat<f64>,
    q: &Mat<f64>,
    speeds0: (f64, f64),
    speeds1: (f64, f64),
) {
    let n = u0.nrows();
    let h = f.h;
    let (beta, gamma, alpha) = (hht.beta(), hht.gamma(), hht.alpha);
    // Plain slices: element access through the matrix type costs more than the arithmetic.
    let (u0, v0, a0) = (u0.col_as_slice(0), v0.col_as_slice(0), a0.col_as_slice(0));
    {
        let ut_s = ws.ut.col_as_slice_mut(0);
        let vt_s = ws.vt.col_as_slice_mut(0);
        for i in 0..n {
            let (u, v, a) = (u0[i], v0[i], a0[i]);
            let ut = u + h * v + h * h * (0.5 - beta) * a;
            let vt = v + h * (1.0 - gamma) * a;
            ut_s[i] = ut;
            vt_s[i] = vt;
            ws.x[i] = (1.0 + alpha) * ut - alpha * u;
            ws.y[i] = (1.0 + alpha) * vt - alpha * v;
            ws.w[i] = 0.0;
        }
    }
    f.k.mul_add(&ws.x, 1.0, &mut ws.w);
    f.d.mul_add(&ws.y, 1.0, &mut ws.w);
    let d_lp = (speeds1.0 - f.omega_lp, speeds0.0 - f.omega_lp);
    let d_hp = (speeds1.1 - f.omega_hp, speeds0.1 - f.omega_hp);
    for (g, (d1, d0)) in [(&f.g_lp, d_lp), (&f.g_hp, d_hp)] {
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
    for (new, &old) in f.perm.iter().enumerate() {
        ws.z[new] = ws.w[old];
    }
    f.lu.solve_in_place(&mut ws.z);
    let ut_s = ws.ut.col_as_slice(0);
    let out = ws.u_lin.col_as_slice_mut(0);
    for i in 0..n {
        out[i] = ut_s[i] - ws.z[f.pos[i]];
    }
    for c in 0..q.nrows() {
        let qc = q[(c, 0)];
        if qc != 0.0 {
            for (o, p) in out.iter_mut().zip(f.pb.col_as_slice(c)) {
                *o += p * qc;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator m x'' + k x = 0 over one period: average acceleration conserves
    /// energy exactly and its period error is (omega h)^2 / 12 (Hughes, "The Finite Element
    /// Method", 2000, section 9.3).
    #[test]
    fn oscillator_energy_and_period() {
        let (m, k) = (
            Mat::from_fn(1, 1, |_, _| 2.0),
            Mat::from_fn(1, 1, |_, _| 800.0),
        );
        let z = Mat::zeros(1, 1);
        let b = Mat::zeros(1, 0);
        let sys = LinearSystem {
            m: &m,
            k: &k,
            c: &z,
            g_lp: &z,
            g_hp: &z,
            b: &b,
        };
        let hht = Hht { alpha: 0.0 };
        let w = 20.0_f64;
        let h = 2.0 * std::f64::consts::PI / w / 64.0;
        let f = Factorization::new(&sys, hht, h, 0.0, 0.0).unwrap();
        let mut ws = Workspace::new(1);
        let (mut u, mut v, mut a) = (
            Mat::from_fn(1, 1, |_, _| 1.0),
            Mat::zeros(1, 1),
            Mat::from_fn(1, 1, |_, _| -400.0),
        );
        let q = Mat::zeros(0, 1);
        let mut prev = (1.0, 0.0);
        let mut crossing = None;
        for step in 1..=200 {
            linear_predictor(&f, hht, &mut ws, &u, &v, &a, &q, (0.0, 0.0), (0.0, 0.0));
            let u1 = ws.u_lin[(0, 0)];
            let a1 = (u1 - ws.ut[(0, 0)]) / (hht.beta() * h * h);
            let v1 = ws.vt[(0, 0)] + hht.gamma() * h * a1;
            let e = 0.5 * 2.0 * v1 * v1 + 0.5 * 800.0 * u1 * u1;
            assert!((e - 400.0).abs() < 1e-9, "energy {e}");
            // Upward zero crossing of v (a minimum of u) gives half periods; track u's maxima.
            if prev.1 > 0.0 && v1 <= 0.0 && crossing.is_none() && step > 10 {
                let frac = prev.1 / (prev.1 - v1);
                crossing = Some((step as f64 - 1.0 + frac) * h);
            }
            prev = (u1, v1);
            u[(0, 0)] = u1;
            v[(0, 0)] = v1;
            a[(0, 0)] = a1;
        }
        let period = crossing.unwrap();
        let exact = 2.0 * std::f64::consts::PI / w;
        let wh = w * h;
        let predicted = exact * (1.0 + wh * wh / 12.0);
        assert!(
            (period - predicted).abs() < 2e-4 * exact,
            "{period} vs {predicted}"
        );
    }
}
