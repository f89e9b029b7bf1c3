//! The fixed-step implicit integrator: HHT-alpha (Hilber, Hughes, Taylor 1977), which is
//! Newmark's average-acceleration rule for alpha = 0, with nonlinear elements condensed into
//! each step.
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
//!
//! Some load amplitudes are forces of nonlinear elements ([`NonlinearElement`], e.g. the rub):
//! they depend on u1, v1 and a1 at a few DOFs and are solved for with the linear part condensed
//! on those DOFs, so a step stays a sparse product, two banded triangular solves and a small
//! dense Newton iteration: no dense n x n work and no allocation.
//!
//! Files: `system` (the linear system and the HHT parameters), [`band`] (ordering, sparse and
//! banded kernels), `product` (the step's `K x + D y`), `factor` (the factorised effective
//! matrix and the linear predictor), `element` (the element trait), `newton` (the condensed
//! iteration), `dense` (its small dense kernels), `step` (one step, accepted or refused).

pub mod band;
mod dense;
mod element;
mod factor;
mod newton;
mod product;
mod step;
mod system;
#[cfg(test)]
mod tests;

pub use element::{ElementContext, ElementResponse, LocalMotion, NonlinearElement, OutOfRange};
pub use factor::{FactorError, Factorization};
pub use newton::NEWTON_MAX_ITER;
pub use step::{Integrator, REFACTOR_FLOOR, Settings, Step, StepError, StepState};
pub use system::{Hht, LinearSystem};
