//! Physical limits of the simulation's inputs and settings: the one source of the ranges that
//! the simulation checks and that the variable table declares as `min`/`max`. Import-free, so
//! that `build.rs` compiles it too.

/// Largest spool speed accepted (rad/s): about 95 000 rev/min.
pub const MAX_SPEED: f64 = 1e4;

/// Largest rub contact stiffness accepted (N/m). Contact stiffnesses of rubbing discs and
/// casings lie around 1e6 to 1e9 N/m (the paper's Table 2: 8e6 N/m); beyond 1e10 N/m the
/// contact oscillates far faster than any internal step resolves.
pub const MAX_RUB_STIFFNESS: f64 = 1e10;

/// A communication step shorter than this fraction of `solver.step` is too short to integrate
/// (1e-8 s at the default step): time, the input ramps and the spool angles advance over it,
/// and the mechanical state is held. Integrating it would divide the rounding of the
/// displacements (`eps |u|`) by `beta h^2`, an acceleration error of `4 eps / (omega h)^2`
/// relative (1e-4 at the Table 2 whirl, 53.0 Hz, and h = 1e-8 s), while holding the state
/// leaves a motion of `omega H` undone (3e-6 relative there), as large as one internal
/// step's own phase error `(omega h)^3 / 12` at the default step.
pub const SHORT_STEP_FRACTION: f64 = 1e-4;

/// The default internal step of the integrator and the default experiment's communication
/// step (s), from the convergence study (`scripts/convergence.py`).
pub const DEFAULT_STEP: f64 = 1e-4;

/// The range of the HHT-alpha parameter in which the method is unconditionally stable and
/// second-order accurate (Hilber, Hughes and Taylor 1977); 0 is Newmark's average acceleration.
pub const HHT_ALPHA_MIN: f64 = -1.0 / 3.0;
pub const HHT_ALPHA_MAX: f64 = 0.0;

/// Most fixed-interface modes of the reduced model (`solver.modes`); the default geometry has
/// 141 interior DOFs, and 24 modes reproduce its Table 2 rub within 0.015 %.
pub const MAX_MODES: usize = 200;
