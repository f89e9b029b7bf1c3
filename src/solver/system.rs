//! The linear second-order system `M a + (C + Omega_L G_LP + Omega_H G_HP) v + K u = B p` the
//! integrator steps, and the HHT-alpha parameters `beta = (1 - alpha)^2 / 4`,
//! `gamma = 1/2 - alpha`.

use faer::Mat;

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
