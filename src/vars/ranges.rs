//! The range of every Real parameter and input: what the setter accepts and what
//! `modelDescription.xml` declares as `min` and `max` (the table stores it, the validator in
//! [`super::params`] reads it there). The limits shared with the simulation come from
//! [`super::limits`]. Import-free apart from its siblings, so that `build.rs` compiles it too.
//!
//! | variable | range | why |
//! |---|---|---|
//! | `lp.speed` | [0, MAX_SPEED] rad/s | the LP spin defines +z |
//! | `hp.speed` | [-MAX_SPEED, MAX_SPEED] rad/s | negative: counter-rotation |
//! | `disc[k].unbalance` | [0, 1] kg m | the direction is the phase; Table 2: 1.56e-4 |
//! | `rub.stiffness` | [0, MAX_RUB_STIFFNESS] N/m | Table 2: 8e6 |
//! | `rub.friction` | [0, 2] | dry metal pairs 0.1 to 1; Table 2: 0.3 |
//! | `rub.clearance` | [1e-7, 1e-2] m | a gap > 0; Table 2: 1e-4, the paper's cascade 8e-6 |
//! | `rub.casing_offset_x/y` | [-1e-2, 1e-2] m | Table 2: 8e-5 |
//! | `rub.friction_regularisation` | [1e-6, 10] m/s | default 0.01; rim speeds are ~100 m/s |
//! | `disc[k].unbalance_phase` | [-2 pi, 2 pi] rad | one turn either way |
//! | `bearing[j].kxx/kyy` | [1e3, 1e10] N/m | the shipped geometries: 1.0e6 to 2.3e8 |
//! | `bearing[j].cxx/cyy` | [0, 1e6] N s/m | the shipped geometries: 100 to 6000 |
//! | `damping.alpha` | [0, 1e3] 1/s | default 7.9 (2 % at 35 Hz and 300 Hz) |
//! | `damping.beta` | [0, 1e-2] s | default 1.9e-5 |
//! | `solver.step` | [1e-6, 1e-2] s | default 1e-4; at most 1e4 internal steps per 10 ms |
//! | `solver.hht_alpha` | [-1/3, 0] | HHT's range of unconditional stability |
//! | `solver.modes` (Integer) | [0, MAX_MODES] | 0: the full model; at most the interior DOFs |

use super::limits::{HHT_ALPHA_MAX, HHT_ALPHA_MIN, MAX_MODES, MAX_RUB_STIFFNESS, MAX_SPEED};
use super::spec::{Fixed, Input, Rotor, Tunable, Var};

/// Largest unbalance accepted (kg m): 1 kg at 1 m, thousands of times the paper's.
pub const MAX_UNBALANCE: f64 = 1.0;
/// Largest Coulomb friction coefficient accepted.
pub const MAX_FRICTION: f64 = 2.0;
/// Smallest and largest rub clearance accepted (m): 0.1 um to 1 cm.
pub const CLEARANCE: (f64, f64) = (1e-7, 1e-2);
/// Largest casing offset accepted, either axis (m).
pub const MAX_OFFSET: f64 = 1e-2;
/// Friction regularisation velocity accepted (m/s).
pub const REGULARISATION: (f64, f64) = (1e-6, 10.0);
/// Bearing stiffness accepted (N/m).
pub const BEARING_STIFFNESS: (f64, f64) = (1e3, 1e10);
/// Largest bearing damping accepted (N s/m).
pub const MAX_BEARING_DAMPING: f64 = 1e6;
/// Largest Rayleigh mass coefficient accepted (1/s).
pub const MAX_RAYLEIGH_ALPHA: f64 = 1e3;
/// Largest Rayleigh stiffness coefficient accepted (s).
pub const MAX_RAYLEIGH_BETA: f64 = 1e-2;
/// Internal step accepted (s): below 1e-6 s one communication step of 10 ms already takes
/// 1e4 internal steps; above 1e-2 s the integrator resolves nothing of the dynamics.
pub const SOLVER_STEP: (f64, f64) = (1e-6, 1e-2);

/// `[min, max]` of a Real or Integer parameter or input; `None` for other variables.
pub fn range(var: Var) -> Option<(f64, f64)> {
    use std::f64::consts::TAU;
    match var {
        Var::Input(i) => Some(match i {
            Input::Speed(Rotor::Lp) => (0.0, MAX_SPEED),
            Input::Speed(Rotor::Hp) => (-MAX_SPEED, MAX_SPEED),
            Input::Unbalance(_) => (0.0, MAX_UNBALANCE),
        }),
        Var::Tunable(t) => match t {
            Tunable::RubEnabled => None,
            Tunable::RubStiffness => Some((0.0, MAX_RUB_STIFFNESS)),
            Tunable::RubFriction => Some((0.0, MAX_FRICTION)),
            Tunable::RubClearance => Some(CLEARANCE),
            Tunable::RubOffset(_) => Some((-MAX_OFFSET, MAX_OFFSET)),
            Tunable::RubRegularisation => Some(REGULARISATION),
        },
        Var::Fixed(f) => match f {
            Fixed::UnbalancePhase(_) => Some((-TAU, TAU)),
            Fixed::BearingStiffness(..) => Some(BEARING_STIFFNESS),
            Fixed::BearingDamping(..) => Some((0.0, MAX_BEARING_DAMPING)),
            Fixed::RayleighAlpha => Some((0.0, MAX_RAYLEIGH_ALPHA)),
            Fixed::RayleighBeta => Some((0.0, MAX_RAYLEIGH_BETA)),
            Fixed::SolverStep => Some(SOLVER_STEP),
            Fixed::SolverHhtAlpha => Some((HHT_ALPHA_MIN, HHT_ALPHA_MAX)),
            Fixed::SolverModes => Some((0.0, MAX_MODES as f64)),
            Fixed::SolverStartSteady
            | Fixed::UnbalanceCoupling
            | Fixed::CasingModel
            | Fixed::TorsionBoundary
            | Fixed::Geometry => None,
        },
        Var::Output(_) => None,
    }
}
