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
//! `ut = u0 + h v0 + h^2 (1/2 - beta) a0`, `vt = v0 + h (1 - gamma) a0`:
//! `S u1 = M (c0 ut) + D ((1 + alpha)(c1 ut - vt) + alpha v0) + K (alpha u0) + B q`,
//! `S = c0 M + (1 + alpha)(c1 D + K)`, `q = (1 + alpha) p1 - alpha p0`.
//! A [`Factorization`] holds `S^-1 [M D K]` and `S^-1 B` for one step size and one pair of
//! speeds, so a step costs two or three dense products and no solve.

use faer::linalg::matmul::matmul;
use faer::linalg::solvers::DenseSolveCore;
use faer::{Accum, Mat, Par};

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

/// `S^-1` applied to the system matrices, for one step size and one pair of speeds.
#[derive(Debug, Clone)]
pub struct Factorization {
    pub h: f64,
    pub omega_lp: f64,
    pub omega_hp: f64,
    /// `[S^-1 M, S^-1 D, S^-1 K]`, n x 3n (the K block is unused when alpha = 0).
    pub p: Mat<f64>,
    /// `S^-1 B`, n x m.
    pub pb: Mat<f64>,
    /// `S^-1`, for corrections.
    pub s_inv: Mat<f64>,
}

impl Factorization {
    /// Factor `S` for step `h` at the given speeds (allocates; done outside the stepping loop
    /// except when the step size or a speed changes).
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
        let s = Mat::from_fn(n, n, |i, j| {
            c0 * sys.m[(i, j)] + a1 * (c1 * d(i, j) + sys.k[(i, j)])
        });
        let lu = s.partial_piv_lu();
        let s_inv = lu.inverse();
        if s_inv.as_ref().norm_max().is_nan() || !s_inv.as_ref().norm_max().is_finite() {
            return None;
        }
        let rhs = Mat::from_fn(n, 3 * n, |i, j| match j / n {
            0 => sys.m[(i, j)],
            1 => d(i, j - n),
            _ => sys.k[(i, j - 2 * n)],
        });
        let mut p = Mat::zeros(n, 3 * n);
        matmul(
            p.as_mut(),
            Accum::Replace,
            s_inv.as_ref(),
            rhs.as_ref(),
            1.0,
            Par::Seq,
        );
        let mut pb = Mat::zeros(n, sys.b.ncols());
        matmul(
            pb.as_mut(),
            Accum::Replace,
            s_inv.as_ref(),
            sys.b.as_ref(),
            1.0,
            Par::Seq,
        );
        Some(Self {
            h,
            omega_lp,
            omega_hp,
            p,
            pb,
            s_inv,
        })
    }

    pub fn matches(&self, h: f64, omega_lp: f64, omega_hp: f64) -> bool {
        self.h == h && self.omega_lp == omega_lp && self.omega_hp == omega_hp
    }
}

/// Preallocated vectors for one step.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// Stacked `[c0 ut; (1+alpha)(c1 ut - vt) + alpha v0; alpha u0]`, 3n x 1.
    pub stacked: Mat<f64>,
    pub ut: Mat<f64>,
    pub vt: Mat<f64>,
    /// The part of u1 that does not depend on the contact forces.
    pub u_lin: Mat<f64>,
    /// Gyroscopic correction force and its image under S^-1.
    pub corr: Mat<f64>,
    pub corr_tmp: Mat<f64>,
    pub vest: Mat<f64>,
}

impl Workspace {
    pub fn new(n: usize) -> Self {
        let z = || Mat::zeros(n, 1);
        Self {
            stacked: Mat::zeros(3 * n, 1),
            ut: z(),
            vt: z(),
            u_lin: z(),
            corr: z(),
            corr_tmp: z(),
            vest: z(),
        }
    }
}

/// `u_lin = S^-1 (M (c0 ut) + D (...) + K (alpha u0) + B q)` for the factorised speeds, plus the
/// lagged gyroscopic correction when the actual speeds differ from the factorised ones:
/// `-(1 + alpha) dD1 v_est + alpha dD0 v0` with `v_est = v0 + h a0` (the error of this
/// correction is second order in h times the relative speed difference).
#[allow(clippy::too_many_arguments)]
pub fn linear_predictor(
    sys: &LinearSystem<'_>,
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
    let (c0, c1) = (1.0 / (beta * h * h), gamma / (beta * h));
    for i in 0..n {
        let ut = u0[(i, 0)] + h * v0[(i, 0)] + h * h * (0.5 - beta) * a0[(i, 0)];
        let vt = v0[(i, 0)] + h * (1.0 - gamma) * a0[(i, 0)];
        ws.ut[(i, 0)] = ut;
        ws.vt[(i, 0)] = vt;
        ws.stacked[(i, 0)] = c0 * ut;
        ws.stacked[(n + i, 0)] = (1.0 + alpha) * (c1 * ut - vt) + alpha * v0[(i, 0)];
        ws.stacked[(2 * n + i, 0)] = alpha * u0[(i, 0)];
    }
    let cols = if alpha == 0.0 { 2 * n } else { 3 * n };
    matmul(
        ws.u_lin.as_mut(),
        Accum::Replace,
        f.p.as_ref().subcols(0, cols),
        ws.stacked.as_ref().subrows(0, cols),
        1.0,
        Par::Seq,
    );
    matmul(
        ws.u_lin.as_mut(),
        Accum::Add,
        f.pb.as_ref(),
        q.as_ref(),
        1.0,
        Par::Seq,
    );

    let d_lp = (speeds1.0 - f.omega_lp, speeds0.0 - f.omega_lp);
    let d_hp = (speeds1.1 - f.omega_hp, speeds0.1 - f.omega_hp);
    if d_lp != (0.0, 0.0) || d_hp != (0.0, 0.0) {
        for i in 0..n {
            ws.vest[(i, 0)] = v0[(i, 0)] + h * a0[(i, 0)];
        }
        ws.corr.fill(0.0);
        for (g, (d1, d0)) in [(sys.g_lp, d_lp), (sys.g_hp, d_hp)] {
            if (d1, d0) == (0.0, 0.0) {
                continue;
            }
            for i in 0..n {
                ws.corr_tmp[(i, 0)] =
                    -(1.0 + alpha) * d1 * ws.vest[(i, 0)] + alpha * d0 * v0[(i, 0)];
            }
            matmul(
                ws.corr.as_mut(),
                Accum::Add,
                g.as_ref(),
                ws.corr_tmp.as_ref(),
                1.0,
                Par::Seq,
            );
        }
        matmul(
            ws.u_lin.as_mut(),
            Accum::Add,
            f.s_inv.as_ref(),
            ws.corr.as_ref(),
            1.0,
            Par::Seq,
        );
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
            linear_predictor(
                &sys,
                &f,
                hht,
                &mut ws,
                &u,
                &v,
                &a,
                &q,
                (0.0, 0.0),
                (0.0, 0.0),
            );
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
