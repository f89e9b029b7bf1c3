//! FMU states: get, set, free, serialize and deserialize.

use crate::fmi2::boundary::{slice, slice_mut, with};
use crate::fmi2::errors::{CallError, Failure, Rejected, null};
use crate::fmi2::ffi::*;
use crate::fmi2::fsm::{Api, Outcome};
use crate::fmi2::state;

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetFMUstate", Api::GetFmuState, |h| {
            if state.is_null() {
                return Err(null("FMUstate pointer"));
            }
            let bytes = state::encode(&h.inst.save()?);
            if (*state).is_null() {
                *state = h.states.add(bytes);
            } else {
                h.states.replace(*state, bytes)?;
            }
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetFMUstate", Api::SetFmuState, |h| {
            let bytes = h.states.get(state)?;
            let saved =
                state::decode(bytes).map_err(|e| Failure::Rejected(Rejected::Contents(e)))?;
            h.inst.restore(saved).map(Outcome::Restored)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2FreeFMUstate", Api::FreeFmuState, |h| {
            if state.is_null() || (*state).is_null() {
                return Ok(Outcome::Ok);
            }
            h.states.free(*state)?;
            *state = std::ptr::null_mut();
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut size_t,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2SerializedFMUstateSize",
            Api::SerializeFmuState,
            |h| {
                let data = h.states.get(state)?;
                if size.is_null() {
                    return Err(null("size"));
                }
                *size = data.len();
                Ok(Outcome::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: size_t,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SerializeFMUstate", Api::SerializeFmuState, |h| {
            let data = h.states.get(state)?;
            if size < data.len() {
                return Err(CallError::BufferTooSmall {
                    size,
                    needs: data.len(),
                }
                .into());
            }
            let out =
                slice_mut(bytes as *mut u8, data.len()).ok_or_else(|| null("serializedState"))?;
            out.copy_from_slice(data);
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2DeSerializeFMUstate",
            Api::DeSerializeFmuState,
            |h| {
                if state.is_null() {
                    return Err(null("FMUstate pointer"));
                }
                let data =
                    slice(bytes as *const u8, size).ok_or_else(|| null("serializedState"))?;
                state::decode(data).map_err(|e| Failure::Rejected(Rejected::Bytes(e)))?;
                *state = h.states.add(data.to_vec());
                Ok(Outcome::Ok)
            },
        )
    }
}
