//! Why a call failed, and the one mapping from every error the FMI layer meets (a call in the
//! wrong state, bad arguments, parameter errors, geometry files, the simulation, FMU states)
//! to the status it returns, the log category and the message that says what to change.

use std::fmt;

use super::ffi::Fmi2Status;
use super::fsm::WrongState;
use super::state::StateError;
use crate::sim::{self, SimError};
use crate::vars::config::{BuildError, GeometryFileError};
use crate::vars::params::ParamError;
use crate::vars::value::Number;

/// A call's failure.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The state machine does not allow the call now.
    WrongState(WrongState),
    /// The C arguments or the call itself are wrong.
    Call(CallError),
    Param(ParamError),
    Geometry(GeometryFileError),
    /// The simulation refused to be built or to take a step before it began.
    Sim(SimError),
    /// A step that began and could not be completed (fmi2Discard).
    Refused(Box<Refused>),
    /// An FMU-state handle that is not a live state of the instance.
    State(StateError),
    /// FMU-state bytes or contents refused.
    Rejected(Rejected),
}

/// The C arguments or the call itself are wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    /// A NULL pointer where the call needs one.
    Null {
        what: &'static str,
    },
    UnknownCategory {
        name: String,
        known: Vec<&'static str>,
    },
    NotOfType {
        vr: u32,
        ty: &'static str,
    },
    BufferTooSmall {
        size: usize,
        needs: usize,
    },
    StartTime {
        start: f64,
    },
    StopTime {
        start: f64,
        stop: f64,
    },
    StepSize {
        h: f64,
    },
    /// A step that does not start at the FMU's time.
    NotContiguous {
        tc: f64,
        time: f64,
    },
    PastStop {
        t1: f64,
        stop: f64,
    },
    BelowResolution {
        h: f64,
        t: f64,
    },
    /// A function for a capability the FMU does not offer.
    Unsupported(Unsupported),
    /// A status kind that fmi2GetXxxStatus does not provide (fmi2Discard).
    StatusKind {
        kind: i32,
    },
}

/// Capabilities the FMU does not offer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unsupported {
    DirectionalDerivative,
    OutputDerivatives,
    CancelStep,
}

/// A step refused part way: the state stays at `at`, the last good internal step.
#[derive(Debug, Clone, PartialEq)]
pub struct Refused {
    pub from: f64,
    pub h: f64,
    pub at: f64,
    pub error: SimError,
    /// The values behind the refusal, so that the message says what to change.
    pub now: Now,
}

/// The values of the inputs and settings when a step was refused.
#[derive(Debug, Clone, PartialEq)]
pub struct Now {
    /// `lp.speed`, `hp.speed` (rad/s) and their rates (rad/s^2).
    pub speeds: [f64; 2],
    pub speed_rates: [f64; 2],
    /// The name and value (kg m) of the largest unbalance.
    pub largest_unbalance: (String, f64),
    /// `solver.step` (s).
    pub step: f64,
    /// `rub.stiffness` (N/m).
    pub rub_stiffness: f64,
}

/// FMU-state bytes or contents refused.
#[derive(Debug, Clone, PartialEq)]
pub enum Rejected {
    /// fmi2DeSerializeFMUstate: the bytes are no FMU state of this FMU.
    Bytes(StateError),
    /// fmi2SetFMUstate: the bytes, the saved values or the simulation state do not fit.
    Contents(StateError),
    Values(ParamError),
    Simulation(SimError),
}

impl Failure {
    /// The status the call returns: fmi2Discard for a refused step and for an unavailable
    /// status kind, fmi2Fatal in the fatal state, fmi2Error otherwise.
    pub fn status(&self) -> Fmi2Status {
        match self {
            Failure::WrongState(w) if w.state == super::fsm::Fsm::Fatal => Fmi2Status::Fatal,
            Failure::Refused(_) | Failure::Call(CallError::StatusKind { .. }) => {
                Fmi2Status::Discard
            }
            Failure::WrongState(_)
            | Failure::Call(_)
            | Failure::Param(_)
            | Failure::Geometry(_)
            | Failure::Sim(_)
            | Failure::State(_)
            | Failure::Rejected(_) => Fmi2Status::Error,
        }
    }

    /// The log category of the message.
    pub fn category(&self) -> &'static str {
        category(self.status())
    }
}

/// The log category of a status.
pub fn category(status: Fmi2Status) -> &'static str {
    match status {
        Fmi2Status::Discard => "logStatusDiscard",
        Fmi2Status::Warning => "logStatusWarning",
        Fmi2Status::Ok | Fmi2Status::Error | Fmi2Status::Fatal | Fmi2Status::Pending => {
            "logStatusError"
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::WrongState(e) => e.fmt(f),
            Failure::Call(e) => e.fmt(f),
            Failure::Param(e) => e.fmt(f),
            Failure::Geometry(e) => e.fmt(f),
            Failure::Sim(e) => e.fmt(f),
            Failure::Refused(r) => r.fmt(f),
            Failure::State(e) => e.fmt(f),
            Failure::Rejected(Rejected::Bytes(e)) => {
                write!(f, "serialized FMU state rejected: {e}")
            }
            Failure::Rejected(Rejected::Contents(e)) => write!(f, "FMU state rejected: {e}"),
            Failure::Rejected(Rejected::Values(e)) => write!(f, "FMU state rejected: {e}"),
            Failure::Rejected(Rejected::Simulation(e)) => write!(f, "FMU state rejected: {e}"),
        }
    }
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::Null { what } => write!(f, "{what} is NULL"),
            CallError::UnknownCategory { name, known } => {
                write!(f, "unknown log category `{name}` (known: {known:?})")
            }
            CallError::NotOfType { vr, ty } => {
                write!(f, "value reference {vr} is not of type {ty}")
            }
            CallError::BufferTooSmall { size, needs } => {
                write!(f, "buffer of {size} bytes, the state needs {needs}")
            }
            CallError::StartTime { start } => write!(f, "startTime = {start} is not finite"),
            CallError::StopTime { start, stop } => write!(
                f,
                "stopTime = {stop} must be finite and not before startTime = {start}"
            ),
            CallError::StepSize { h } => write!(
                f,
                "communicationStepSize = {h}: must be a finite number > 0"
            ),
            CallError::NotContiguous { tc, time } => write!(
                f,
                "currentCommunicationPoint = {tc} does not match the FMU's time {time} (steps \
                 must be contiguous; use fmi2SetFMUstate to go back)"
            ),
            CallError::PastStop { t1, stop } => {
                write!(f, "the step to t = {t1} s goes past stopTime = {stop} s")
            }
            CallError::BelowResolution { h, t } => write!(
                f,
                "communicationStepSize = {h:e} s is below the resolution of the time t = {t:e} s"
            ),
            CallError::Unsupported(Unsupported::DirectionalDerivative) => write!(
                f,
                "directional derivatives are not provided (providesDirectionalDerivative=false)"
            ),
            CallError::Unsupported(Unsupported::OutputDerivatives) => write!(
                f,
                "output derivatives are not provided (maxOutputDerivativeOrder=0)"
            ),
            CallError::Unsupported(Unsupported::CancelStep) => write!(
                f,
                "fmi2DoStep never returns fmi2Pending here, so there is no step to cancel"
            ),
            CallError::StatusKind { kind } => write!(
                f,
                "status kind {kind} is not available for this type (no asynchronous steps)"
            ),
        }
    }
}

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "step from t = {} s by {} s refused at t = {} s (the state stays there: \
             fmi2GetRealStatus(fmi2LastSuccessfulTime)): {}",
            sim::time(self.from),
            sim::time(self.h),
            sim::time(self.at),
            self.error
        )?;
        let n = &self.now;
        let speeds = format!(
            "`lp.speed` = {} rad/s, `hp.speed` = {} rad/s",
            Number(n.speeds[0]),
            Number(n.speeds[1])
        );
        let unbalance = format!(
            "largest unbalance `{}` = {} kg m (the paper's Table 2: 1.56e-4 kg m)",
            n.largest_unbalance.0,
            Number(n.largest_unbalance.1)
        );
        let step = format!("`solver.step` = {} s", Number(n.step));
        match &self.error {
            SimError::Diverged { .. } | SimError::Penetration { .. } => {
                write!(f, " (now {speeds}, {unbalance}, {step})")?
            }
            SimError::NewtonDiverged { .. } => write!(
                f,
                " (now `rub.stiffness` = {} N/m, {step})",
                Number(n.rub_stiffness)
            )?,
            SimError::Config { name, .. } if name.ends_with("speed") => write!(
                f,
                " (the ramp from fmi2SetRealInputDerivatives, {} and {} rad/s^2, leaves the \
                 speed range: lower the rates or shorten the ramp)",
                Number(n.speed_rates[0]),
                Number(n.speed_rates[1])
            )?,
            _ => {}
        }
        write!(f, "; restore an FMU state saved before to go on")
    }
}

impl From<WrongState> for Failure {
    fn from(e: WrongState) -> Self {
        Failure::WrongState(e)
    }
}

impl From<CallError> for Failure {
    fn from(e: CallError) -> Self {
        Failure::Call(e)
    }
}

impl From<ParamError> for Failure {
    fn from(e: ParamError) -> Self {
        Failure::Param(e)
    }
}

impl From<StateError> for Failure {
    fn from(e: StateError) -> Self {
        Failure::State(e)
    }
}

impl From<SimError> for Failure {
    fn from(e: SimError) -> Self {
        Failure::Sim(e)
    }
}

impl From<BuildError> for Failure {
    fn from(e: BuildError) -> Self {
        match e {
            BuildError::Geometry(e) => Failure::Geometry(e),
            BuildError::Sim(e) => Failure::Sim(e),
        }
    }
}

/// A NULL argument.
pub fn null(what: &'static str) -> Failure {
    Failure::Call(CallError::Null { what })
}
