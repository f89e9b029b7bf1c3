//! What is fixed once a simulation is built: the geometry and model options, the integrator's
//! settings, and the limits a step is checked against.
//!
//! The internal step h splits each communication step H into `ceil(H / h)` equal sub-steps of
//! the HHT-alpha integrator with `alpha` in [-1/3, 0] ([`crate::solver`]). The effective matrix
//! is refactorised when a spool speed moves by more than `refactor_relative` of the factorised
//! one (below that the gyroscopic difference is a lagged correction force).

use crate::model::{CasingModel, Geometry, TorsionBc};

/// Everything that is fixed once the simulation is built.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    pub geometry: Geometry,
    pub casing: CasingModel,
    pub torsion: TorsionBc,
    /// Largest internal step (s).
    pub step: f64,
    /// HHT alpha in [-1/3, 0].
    pub hht_alpha: f64,
    /// Start from the linear steady unbalance response instead of rest.
    pub start_steady: bool,
    /// Whether the rub law acts (if the geometry has a rub pair).
    pub rub_enabled: bool,
    /// Whether the unbalances turn with their discs' twist and drive torsion
    /// ([`crate::unbalance`]); without it they are known loads on the rigid spool angle.
    pub unbalance_coupling: bool,
    /// Relative speed change beyond which the effective matrix is refactorised (below it the
    /// gyroscopic difference is a lagged correction force, see [`crate::solver`]).
    pub refactor_relative: f64,
    /// Fixed-interface modes of the Craig-Bampton reduced model the integrator steps; 0 is
    /// the full model ([`crate::model::reduced`]).
    pub modes: usize,
}

impl SimConfig {
    pub fn new(geometry: Geometry) -> Self {
        Self {
            torsion: geometry.torsion,
            geometry,
            casing: CasingModel::Beam,
            step: DEFAULT_STEP,
            hht_alpha: 0.0,
            start_steady: false,
            rub_enabled: true,
            unbalance_coupling: true,
            refactor_relative: REFACTOR_RELATIVE,
            modes: 0,
        }
    }
}

pub use super::limits::DEFAULT_STEP;

/// Default relative speed change beyond which the effective matrix is refactorised. The lagged
/// gyroscopic correction below it is accurate to about (dOmega / Omega) (omega h)^2 / 2 of the
/// gyroscopic force, 1e-4 of it for a 5 % change at omega h = 0.06.
pub const REFACTOR_RELATIVE: f64 = 0.05;
/// Displacement magnitude (m) beyond which a step counts as diverged.
pub const DIVERGED_DISPLACEMENT: f64 = 1.0;
/// Most internal steps one communication step may take (about 15 minutes of computing).
pub const MAX_SUBSTEPS: f64 = 1e8;
/// Magnitude beyond which a number in a restored state is refused as implausible.
pub const STATE_LIMIT: f64 = 1e100;
