//! The time-varying state of a simulation: time, spool angles and speeds, the integrator's
//! displacements, velocities, accelerations and load amplitudes (free DOF numbering, load
//! columns of B), and the rub pair's state at that time.

use faer::Mat;

use crate::contact::RubState;

#[derive(Debug, Clone, PartialEq)]
pub(super) struct State {
    pub t: f64,
    pub u: Mat<f64>,
    pub v: Mat<f64>,
    pub a: Mat<f64>,
    /// Spool angles (rad) and speeds (rad/s) at t.
    pub phi: [f64; 2],
    pub omega: [f64; 2],
    /// Load amplitudes at t (unbalance forces, then contact forces).
    pub p: Mat<f64>,
    pub rub: RubState,
}

impl State {
    /// At rest at time t with the given speeds, for n free DOFs and m load columns.
    pub fn rest(t: f64, omega: [f64; 2], n: usize, m: usize) -> Self {
        Self {
            t,
            u: Mat::zeros(n, 1),
            v: Mat::zeros(n, 1),
            a: Mat::zeros(n, 1),
            phi: [0.0, 0.0],
            omega,
            p: Mat::zeros(m, 1),
            rub: RubState::default(),
        }
    }
}
