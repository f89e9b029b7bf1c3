//! The time-varying state of a simulation: time, spool angles and speeds, the integrator's
//! displacements, velocities, accelerations and load amplitudes (free DOF numbering, load
//! columns of B), and the rub pair's state at that time.

use crate::contact::RubState;
use crate::solver::StepState;

#[derive(Debug, Clone, PartialEq)]
pub(super) struct State {
    pub t: f64,
    /// u, v, a and the load amplitudes (unbalance forces, then contact forces) at t.
    pub x: StepState,
    /// Spool angles (rad) and speeds (rad/s) at t.
    pub phi: [f64; 2],
    pub omega: [f64; 2],
    pub rub: RubState,
}

impl State {
    /// At rest at time t with the given speeds, for n free DOFs and m load columns.
    pub fn rest(t: f64, omega: [f64; 2], n: usize, m: usize) -> Self {
        Self {
            t,
            x: StepState::rest(n, m),
            phi: [0.0, 0.0],
            omega,
            rub: RubState::default(),
        }
    }
}
