//! Why a simulation could not be built, stepped or restored, with the data behind it; each
//! message says what to change.

use std::fmt;

use super::config::MAX_SUBSTEPS;
use crate::contact::{PENETRATION_LIMIT_FACTOR, PENETRATION_LIMIT_FLOOR, RubLaw};
use crate::model::{Dof, Model, ModelError, Reduction, Structure};
use crate::solver::{FactorError, StepError};

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    Model(ModelError),
    Config {
        name: String,
        value: f64,
        reason: String,
    },
    /// Newton on the contact DOFs did not converge.
    NewtonDiverged {
        t: f64,
        iterations: usize,
        residual: f64,
    },
    /// The state became non-finite or absurdly large.
    Diverged {
        t: f64,
        max_displacement: f64,
    },
    /// The disc went absurdly far into the casing: the penalty law is outside its range.
    Penetration {
        t: f64,
        penetration: f64,
        clearance: f64,
        stiffness: f64,
    },
    /// The initial state (rest or the linear steady response) is not finite.
    NonFiniteStart,
    /// A communication step would need more internal steps than [`MAX_SUBSTEPS`].
    TooManySubsteps {
        h_comm: f64,
        step: f64,
    },
    /// The effective matrix could not be factorised (`S^-1 B` not finite).
    Singular {
        h: f64,
    },
    /// The effective matrix's elimination met a pivot that is zero, negative or not finite:
    /// its index in the bandwidth-reducing order, the DOF it eliminates (0-based node), its
    /// value.
    SingularPivot {
        h: f64,
        pivot: usize,
        structure: Structure,
        node: usize,
        dof: Dof,
        value: f64,
    },
    BadState(String),
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Model(e) => e.fmt(f),
            SimError::Config {
                name,
                value,
                reason,
            } => write!(f, "`{name}` = {value}: {reason}"),
            SimError::NewtonDiverged {
                t,
                iterations,
                residual,
            } => write!(
                f,
                "the rub contact iteration did not converge at t = {} s ({iterations} iterations, \
                 residual {residual:.3e} m): reduce `solver.step` or `rub.stiffness`",
                time(*t)
            ),
            SimError::Diverged {
                t,
                max_displacement,
            } => write!(
                f,
                "the response diverged at t = {} s (displacement {max_displacement:.3e} m): check \
                 the speeds, unbalances and rub stiffness, or reduce `solver.step`",
                time(*t)
            ),
            SimError::Penetration {
                t,
                penetration,
                clearance,
                stiffness,
            } => write!(
                f,
                "the rub penetration reached {penetration:.3e} m at t = {} s, more than \
                 {PENETRATION_LIMIT_FACTOR} times the clearance {clearance:.3e} m (and more than \
                 {PENETRATION_LIMIT_FLOOR} m): the penalty rub law is far outside its range; \
                 lower the unbalances or the speeds, or raise `rub.stiffness` (now \
                 {stiffness:.3e} N/m)",
                time(*t)
            ),
            SimError::NonFiniteStart => write!(
                f,
                "the initial state is not finite: the stiffness, damping and mass parameters \
                 give no usable linear system at these speeds"
            ),
            SimError::TooManySubsteps { h_comm, step } => write!(
                f,
                "a communication step of {h_comm:e} s needs {:.3e} internal steps of \
                 `solver.step` = {step:e} s, more than {MAX_SUBSTEPS:e}: use shorter \
                 communication steps",
                h_comm / step
            ),
            SimError::Singular { h } => {
                write!(
                    f,
                    "the effective matrix for the internal step {h:e} s cannot be factorised \
                     (singular or not finite): check the bearing stiffness and damping, \
                     `damping.alpha`, `damping.beta` and `solver.step`"
                )
            }
            SimError::SingularPivot {
                h,
                pivot,
                structure,
                node,
                dof,
                value,
            } => {
                let part = match structure {
                    Structure::Lp => "LP",
                    Structure::Hp => "HP",
                    Structure::Casing => "casing",
                };
                write!(
                    f,
                    "the effective matrix for the internal step {h:e} s cannot be factorised: \
                     pivot {pivot} ({part} node {}, {}) is {value:.3e}, not positive: the mass, \
                     stiffness and damping at that node give no usable system; check the \
                     bearing stiffness and damping there, `damping.alpha`, `damping.beta` and \
                     `solver.step`",
                    node + 1,
                    dof.name()
                )
            }
            SimError::BadState(s) => write!(f, "invalid simulation state: {s}"),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ModelError> for SimError {
    fn from(e: ModelError) -> Self {
        SimError::Model(e)
    }
}

/// A time or step size for a message: rounded to 10 significant digits, so that the binary
/// rounding of sums of steps (0.6384000000000004, 9.999999999998899e-5) does not show.
pub fn time(x: f64) -> String {
    let rounded: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    if rounded == 0.0 || (1e-4..1e7).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// A refused step (or a failed factorisation at the build) as a simulation error at time t.
pub(super) fn step_error(
    model: &Model,
    reduction: Option<&Reduction>,
    law: &RubLaw,
    e: StepError,
    t: f64,
) -> SimError {
    match e {
        StepError::Factor(f) => singular(model, reduction, f),
        StepError::Newton {
            iterations,
            residual,
        } => SimError::NewtonDiverged {
            t,
            iterations,
            residual,
        },
        // The rub is the only nonlinear element.
        StepError::OutOfRange { range, .. } => SimError::Penetration {
            t,
            penetration: range.value,
            clearance: law.clearance,
            stiffness: law.stiffness,
        },
        StepError::Diverged { max_displacement } => SimError::Diverged {
            t,
            max_displacement,
        },
        StepError::BadElement { element } => SimError::BadState(format!(
            "nonlinear element {element} does not fit the model"
        )),
    }
}

/// A failed factorisation, with the failing pivot's structure, node and DOF (in the reduced
/// model, the DOF of a boundary coordinate; a modal one names none).
fn singular(model: &Model, reduction: Option<&Reduction>, e: FactorError) -> SimError {
    match e {
        FactorError::Pivot {
            h,
            pivot,
            dof,
            value,
            ..
        } => match reduction
            .map_or(Some(dof), |r| r.boundary.get(dof).copied())
            .and_then(|free| model.layout.describe_free(free))
        {
            Some((structure, node, dof)) => SimError::SingularPivot {
                h,
                pivot,
                structure,
                node,
                dof,
                value,
            },
            None => SimError::Singular { h },
        },
        FactorError::NotFinite { h } => SimError::Singular { h },
    }
}
