//! The FMI 2.0 Co-Simulation state machine (section 4.2.4): the states, the functions whose
//! calls depend on them, in which states each may be called ([`allowed`]), and which state a
//! call leads to ([`next`]). The instance's state changes through [`next`] alone.
//!
//! A call in a state that does not allow it is refused by [`check`] and changes nothing. A call
//! that fails while executing escalates: `fmi2Error` leaves the instance in [`Fsm::Error`], from
//! which only `fmi2Reset`, `fmi2SetFMUstate` and `fmi2FreeInstance` lead on; `fmi2Fatal` (or a
//! caught panic) leaves it in [`Fsm::Fatal`], where nothing is allowed.

use std::fmt;

/// FMI 2.0 Co-Simulation states (section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fsm {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl Fsm {
    /// Every state, in the order of their codes.
    const ALL: [Fsm; 8] = [
        Fsm::Instantiated,
        Fsm::InitializationMode,
        Fsm::StepComplete,
        Fsm::StepFailed,
        Fsm::StepCanceled,
        Fsm::Terminated,
        Fsm::Error,
        Fsm::Fatal,
    ];

    /// The state's code in serialized FMU states.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(c: u8) -> Option<Self> {
        Self::ALL.get(c as usize).copied()
    }
}

/// The API functions whose calls depend on the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeSerializeFmuState,
    DirectionalDerivative,
    SetInputDerivatives,
    GetOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

/// How an allowed call ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// fmi2OK (or fmi2Warning).
    Ok,
    /// fmi2SetFMUstate restored a state saved in this state.
    Restored(Fsm),
    /// fmi2Discard.
    Discard,
    /// fmi2Error while executing the call.
    Error,
    /// fmi2Fatal, or a panic caught at the C boundary.
    Fatal,
}

/// The table of section 4.2.4: in which states each function may be called.
pub fn allowed(api: Api) -> &'static [Fsm] {
    use Fsm::*;
    const ALL_BUT_FATAL: &[Fsm] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ];
    const READABLE: &[Fsm] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ];
    match api {
        Api::SetDebugLogging | Api::Reset | Api::FreeFmuState => ALL_BUT_FATAL,
        Api::SetupExperiment | Api::EnterInitializationMode => &[Instantiated],
        Api::ExitInitializationMode => &[InitializationMode],
        Api::Terminate => &[StepComplete, StepFailed, StepCanceled],
        Api::Get | Api::DirectionalDerivative => READABLE,
        Api::Set | Api::SetInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        // A state taken in the error state would bring the error back when restored.
        Api::GetFmuState => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
        ],
        Api::SetFmuState | Api::SerializeFmuState | Api::DeSerializeFmuState => ALL_BUT_FATAL,
        Api::GetOutputDerivatives => &[StepComplete, StepFailed, StepCanceled, Terminated, Error],
        Api::DoStep => &[StepComplete],
        Api::CancelStep => &[StepComplete, StepFailed, StepCanceled],
        Api::GetStatus => &[StepComplete, StepFailed, StepCanceled, Terminated],
    }
}

/// A call refused because the instance's state does not allow it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WrongState {
    pub api: Api,
    pub state: Fsm,
}

impl fmt::Display for WrongState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.state == Fsm::Fatal {
            write!(f, "the instance is unusable after a fatal error")
        } else if (self.api, self.state) == (Api::GetFmuState, Fsm::Error) {
            write!(
                f,
                "not allowed in state Error: a state taken now would restore the error; call \
                 fmi2Reset, or fmi2SetFMUstate with a state saved before the error"
            )
        } else {
            write!(
                f,
                "not allowed in state {:?} (allowed: {:?}); after an error call fmi2Reset",
                self.state,
                allowed(self.api)
            )
        }
    }
}

/// Whether `api` may be called in `state`.
pub fn check(state: Fsm, api: Api) -> Result<(), WrongState> {
    if allowed(api).contains(&state) {
        Ok(())
    } else {
        Err(WrongState { api, state })
    }
}

/// The state after a call of `api`, allowed in `from`, that ended with `outcome`.
pub fn next(from: Fsm, api: Api, outcome: Outcome) -> Fsm {
    use Fsm::*;
    match outcome {
        Outcome::Fatal => Fatal,
        Outcome::Error => Error,
        Outcome::Discard => match api {
            // A refused step: the state stays at the last good internal step.
            Api::DoStep => StepFailed,
            _ => from,
        },
        Outcome::Restored(saved) => restored(saved),
        Outcome::Ok => match api {
            Api::EnterInitializationMode => InitializationMode,
            Api::ExitInitializationMode | Api::DoStep => StepComplete,
            Api::Terminate => Terminated,
            Api::Reset => Instantiated,
            Api::SetDebugLogging
            | Api::SetupExperiment
            | Api::Get
            | Api::Set
            | Api::GetFmuState
            | Api::SetFmuState
            | Api::FreeFmuState
            | Api::SerializeFmuState
            | Api::DeSerializeFmuState
            | Api::DirectionalDerivative
            | Api::SetInputDerivatives
            | Api::GetOutputDerivatives
            | Api::CancelStep
            | Api::GetStatus => from,
        },
    }
}

/// The state after restoring an FMU state saved in `saved`: a state saved after a failed or
/// canceled step continues from its last good point, so stepping may go on.
fn restored(saved: Fsm) -> Fsm {
    use Fsm::*;
    match saved {
        StepFailed | StepCanceled => StepComplete,
        Instantiated | InitializationMode | StepComplete | Terminated | Error | Fatal => saved,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for s in Fsm::ALL {
            assert_eq!(Fsm::from_code(s.code()), Some(s));
        }
        assert_eq!(Fsm::from_code(8), None);
    }

    #[test]
    fn errors_escalate_and_fatal_is_final() {
        for s in Fsm::ALL {
            assert_eq!(next(s, Api::Set, Outcome::Error), Fsm::Error);
            assert_eq!(next(s, Api::Get, Outcome::Fatal), Fsm::Fatal);
        }
        for api in [Api::Reset, Api::Get, Api::SetFmuState, Api::SetDebugLogging] {
            assert!(check(Fsm::Fatal, api).is_err(), "{api:?}");
        }
        assert!(check(Fsm::Error, Api::Reset).is_ok());
        assert!(check(Fsm::Error, Api::SetFmuState).is_ok());
        assert!(check(Fsm::Error, Api::DoStep).is_err());
        let e = check(Fsm::Error, Api::GetFmuState).unwrap_err();
        assert!(e.to_string().contains("not allowed in state Error"), "{e}");
    }

    #[test]
    fn the_lifecycle() {
        use Fsm::*;
        let mut s = Instantiated;
        for (api, outcome, to) in [
            (Api::SetupExperiment, Outcome::Ok, Instantiated),
            (
                Api::EnterInitializationMode,
                Outcome::Ok,
                InitializationMode,
            ),
            (Api::ExitInitializationMode, Outcome::Ok, StepComplete),
            (Api::DoStep, Outcome::Ok, StepComplete),
            (Api::DoStep, Outcome::Discard, StepFailed),
            (
                Api::SetFmuState,
                Outcome::Restored(StepFailed),
                StepComplete,
            ),
            (
                Api::SetFmuState,
                Outcome::Restored(StepCanceled),
                StepComplete,
            ),
            (Api::GetStatus, Outcome::Discard, StepComplete),
            (Api::Terminate, Outcome::Ok, Terminated),
            (Api::Reset, Outcome::Ok, Instantiated),
        ] {
            assert!(check(s, api).is_ok(), "{api:?} in {s:?}");
            s = next(s, api, outcome);
            assert_eq!(s, to, "{api:?} {outcome:?}");
        }
    }
}
