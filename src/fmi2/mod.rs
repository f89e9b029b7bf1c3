//! The FMI 2.0 Co-Simulation C API: 34 thin `extern "C"` exports.
//!
//! Each export checks its pointers, converts them to slices and strings, and calls the safe
//! [`Instance`] inside one panic boundary; no panic crosses into the host (a caught panic is
//! `fmi2Fatal`). The state machine is [`fsm`]: a call in the wrong state returns `fmi2Error` and
//! changes nothing; an error while executing a call puts the instance into the error state, from
//! which `fmi2Reset` (or `fmi2SetFMUstate`) recovers.

#![allow(non_snake_case)]

pub mod errors;
pub mod ffi;
pub mod fsm;
pub mod instance;
pub mod logger;
mod persist;
pub mod state;
pub mod uri;

use std::ffi::{CStr, CString};

use libc::{c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::vars::config::Resources;
use errors::{CallError, Failure, Rejected, Unsupported, null};
use ffi::*;
use fsm::{Api, Outcome};
use instance::Instance;
use logger::Logger;

use crate::vars::table::LOG_CATEGORIES;
use crate::vars::{GUID, Value};

const HANDLE_MAGIC: u64 = 0x4452_4353_464d_5532; // "DRCSFMU2"

/// What `fmi2Component` points to. The magic number catches foreign and freed pointers.
struct Handle {
    magic: u64,
    inst: Instance,
    /// The FMU states handed out and not freed.
    states: state::Registry,
    /// Storage for strings handed out by fmi2GetString (valid until the next call).
    strings: Vec<CString>,
}

/// Run `f` on the instance behind `c` inside the panic boundary, after the state check for
/// `api`. Errors are logged; the state machine moves on by how the call ended.
unsafe fn with<F>(c: Fmi2Component, name: &str, api: Api, f: F) -> Fmi2Status
where
    F: FnOnce(&mut Handle) -> Result<Outcome, Failure>,
{
    let r = catch_unwind(AssertUnwindSafe(|| {
        if c.is_null() {
            return Fmi2Status::Error;
        }
        // SAFETY: a non-null component is one of our handles unless the importer passes garbage;
        // the magic number turns the common mistakes (freed or foreign pointers) into an error.
        let h = unsafe { &mut *(c as *mut Handle) };
        if h.magic != HANDLE_MAGIC {
            return Fmi2Status::Error;
        }
        if let Err(e) = fsm::check(h.inst.fsm(), api) {
            let e = Failure::WrongState(e);
            let status = e.status();
            h.inst
                .logger
                .log(status, e.category(), &format!("{name}: {e}"));
            return status;
        }
        let (status, outcome) = match f(h) {
            Ok(outcome) => (Fmi2Status::Ok, outcome),
            Err(e) => {
                let status = e.status();
                h.inst
                    .logger
                    .log(status, e.category(), &format!("{name}: {e}"));
                let outcome = match status {
                    Fmi2Status::Discard => Outcome::Discard,
                    Fmi2Status::Error => Outcome::Error,
                    Fmi2Status::Fatal => Outcome::Fatal,
                    Fmi2Status::Ok | Fmi2Status::Warning | Fmi2Status::Pending => Outcome::Ok,
                };
                (status, outcome)
            }
        };
        h.inst.transition(api, outcome);
        status
    }));
    r.unwrap_or_else(|_| {
        // The instance may be inconsistent: mark it fatal if we can still reach it.
        if !c.is_null() {
            let h = c as *mut Handle;
            // SAFETY: as above; only the plain fields are touched.
            unsafe {
                if (*h).magic == HANDLE_MAGIC {
                    (*h).inst.transition(api, Outcome::Fatal);
                    (*h).inst.logger.log(
                        Fmi2Status::Fatal,
                        "logStatusError",
                        &format!("{name}: internal error (panic)"),
                    );
                }
            }
        }
        Fmi2Status::Fatal
    })
}

/// A slice from a C array; `None` if the pointer is NULL while n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer promises `n` valid elements behind a non-null pointer.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the importer passes a NUL-terminated string.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ---------------------------------------------------------------------------------------------
// Common functions.

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Pointers as the FMI 2.0 standard defines them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: read once and copied; the callbacks struct is valid only during this call.
        let cb = if functions.is_null() {
            None
        } else {
            Some(unsafe { *functions })
        };
        let name = unsafe { string(instance_name) };
        let logger = Logger {
            callback: cb.and_then(|c| c.logger),
            env: cb.map_or(std::ptr::null_mut(), |c| c.component_environment),
            name: CString::new(name.clone().unwrap_or_default().replace('\0', " "))
                .unwrap_or_default(),
            debug: logging_on != 0,
            categories: vec![true; LOG_CATEGORIES.len()],
        };
        let fail = |msg: &str| {
            logger.log(
                Fmi2Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut::<c_void>()
        };
        if cb.is_none() {
            return std::ptr::null_mut();
        }
        match name.as_deref() {
            None | Some("") => return fail("instanceName must be a non-empty string"),
            _ => {}
        }
        if fmu_type != FMI2_COSIMULATION {
            return fail(&format!(
                "fmuType {fmu_type}: this FMU is Co-Simulation only (fmi2CoSimulation = 1)"
            ));
        }
        let guid = unsafe { string(fmu_guid) };
        if guid.as_deref() != Some(GUID) {
            return fail(&format!(
                "fmuGUID {guid:?} does not match this FMU's GUID {GUID}"
            ));
        }
        let resources = match unsafe { string(resource_location) } {
            None => Resources::None,
            Some(u) if u.is_empty() => Resources::None,
            Some(u) => match uri::resource_dir(&u) {
                Ok(dir) => Resources::Dir(dir),
                Err(e) => Resources::Unusable(e),
            },
        };
        if let Resources::Unusable(e) = &resources {
            logger.log(
                Fmi2Status::Warning,
                "logStatusWarning",
                &format!("fmi2Instantiate: {e}"),
            );
        }
        let _ = crate::vars::variables();
        let h = Box::new(Handle {
            magic: HANDLE_MAGIC,
            inst: Instance::new(logger, resources),
            states: state::Registry::default(),
            strings: Vec::new(),
        });
        Box::into_raw(h) as Fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a component from fmi2Instantiate not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if c.is_null() {
            return;
        }
        let h = c as *mut Handle;
        // SAFETY: see `with`; the magic is cleared so a second free is caught.
        unsafe {
            if (*h).magic != HANDLE_MAGIC {
                return;
            }
            (*h).magic = 0;
            drop(Box::from_raw(h));
        }
    }));
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: size_t,
    categories: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetDebugLogging", Api::SetDebugLogging, |h| {
            let cats = slice(categories, n).ok_or_else(|| null("categories"))?;
            let mut names = Vec::with_capacity(n);
            for p in cats {
                let s = string(*p).ok_or_else(|| null("a category"))?;
                if !LOG_CATEGORIES.iter().any(|(c, _)| *c == s) {
                    return Err(CallError::UnknownCategory {
                        name: s,
                        known: LOG_CATEGORIES.iter().map(|c| c.0).collect(),
                    }
                    .into());
                }
                names.push(s);
            }
            let l = &mut h.inst.logger;
            l.debug = logging_on != 0;
            if names.is_empty() || names.iter().any(|s| s == "logAll") {
                l.categories.iter_mut().for_each(|c| *c = logging_on != 0);
            } else {
                for s in names {
                    let i = LOG_CATEGORIES
                        .iter()
                        .position(|(c, _)| *c == s)
                        .expect("checked");
                    l.categories[i] = logging_on != 0;
                }
                l.debug = l.categories.iter().any(|c| *c);
            }
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetupExperiment", Api::SetupExperiment, |h| {
            h.inst
                .setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
                .map(|()| Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2EnterInitializationMode",
            Api::EnterInitializationMode,
            |_| Ok(Outcome::Ok),
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2ExitInitializationMode",
            Api::ExitInitializationMode,
            |h| {
                h.inst.exit_initialization()?;
                Ok(Outcome::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2Terminate", Api::Terminate, |_| Ok(Outcome::Ok)) }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Reset", Api::Reset, |h| {
            h.inst.reset();
            Ok(Outcome::Ok)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting variables.

unsafe fn get_values<T>(
    c: Fmi2Component,
    name: &str,
    vr: *const Fmi2ValueReference,
    n: size_t,
    out: *mut T,
    conv: impl Fn(Value) -> Option<T>,
    want: &'static str,
) -> Fmi2Status {
    unsafe {
        with(c, name, Api::Get, |h| {
            let vrs = slice(vr, n).ok_or_else(|| null("vr"))?;
            let out = slice_mut(out, n).ok_or_else(|| null("value"))?;
            for (v, o) in vrs.iter().zip(out.iter_mut()) {
                let value = h.inst.get(*v)?;
                *o = conv(value).ok_or(CallError::NotOfType { vr: *v, ty: want })?;
            }
            Ok(Outcome::Ok)
        })
    }
}

unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    name: &str,
    vr: *const Fmi2ValueReference,
    n: size_t,
    values: *const T,
    conv: impl Fn(T) -> Option<Value>,
) -> Fmi2Status {
    unsafe {
        with(c, name, Api::Set, |h| {
            let vrs = slice(vr, n).ok_or_else(|| null("vr"))?;
            let vals = slice(values, n).ok_or_else(|| null("value"))?;
            for (v, x) in vrs.iter().zip(vals) {
                let value = conv(*x).ok_or_else(|| null("a string value"))?;
                h.inst.set(*v, value)?;
            }
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        get_values(
            c,
            "fmi2GetReal",
            vr,
            n,
            value,
            |v| {
                if let Value::Real(x) = v {
                    Some(x)
                } else {
                    None
                }
            },
            "Real",
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        get_values(
            c,
            "fmi2GetInteger",
            vr,
            n,
            value,
            |v| {
                if let Value::Integer(x) = v {
                    Some(x)
                } else {
                    None
                }
            },
            "Integer",
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        get_values(
            c,
            "fmi2GetBoolean",
            vr,
            n,
            value,
            |v| {
                if let Value::Boolean(x) = v {
                    Some(if x { FMI2_TRUE } else { FMI2_FALSE })
                } else {
                    None
                }
            },
            "Boolean",
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules. The returned strings stay valid until the next call on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetString", Api::Get, |h| {
            let vrs = slice(vr, n).ok_or_else(|| null("vr"))?;
            let out = slice_mut(value, n).ok_or_else(|| null("value"))?;
            h.strings.clear();
            for v in vrs {
                match h.inst.get(*v)? {
                    Value::Str(s) => h
                        .strings
                        .push(CString::new(s.replace('\0', " ")).unwrap_or_default()),
                    _ => {
                        return Err(CallError::NotOfType {
                            vr: *v,
                            ty: "String",
                        }
                        .into());
                    }
                }
            }
            for (o, s) in out.iter_mut().zip(&h.strings) {
                *o = s.as_ptr();
            }
            Ok(Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe { set_values(c, "fmi2SetReal", vr, n, value, |x| Some(Value::Real(x))) }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        set_values(c, "fmi2SetInteger", vr, n, value, |x| {
            Some(Value::Integer(x))
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        set_values(c, "fmi2SetBoolean", vr, n, value, |x| {
            Some(Value::Boolean(x != 0))
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    value: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        set_values(c, "fmi2SetString", vr, n, value, |p| {
            string(p).map(Value::Str)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// FMU state.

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

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: size_t,
    _known: *const Fmi2ValueReference,
    _n_known: size_t,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2GetDirectionalDerivative",
            Api::DirectionalDerivative,
            |_| Err(CallError::Unsupported(Unsupported::DirectionalDerivative).into()),
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation.

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: size_t,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2SetRealInputDerivatives",
            Api::SetInputDerivatives,
            |h| {
                let vrs = slice(vr, n).ok_or_else(|| null("vr"))?;
                let orders = slice(order, n).ok_or_else(|| null("order"))?;
                let vals = slice(value, n).ok_or_else(|| null("value"))?;
                for i in 0..n {
                    h.inst.set_input_derivative(vrs[i], orders[i], vals[i])?;
                }
                Ok(Outcome::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: size_t,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2GetRealOutputDerivatives",
            Api::GetOutputDerivatives,
            |_| Err(CallError::Unsupported(Unsupported::OutputDerivatives).into()),
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2DoStep", Api::DoStep, |h| {
            h.inst
                .do_step(current_communication_point, communication_step_size)
                .map(|()| Outcome::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2CancelStep", Api::CancelStep, |_| {
            Err(CallError::Unsupported(Unsupported::CancelStep).into())
        })
    }
}

unsafe fn status_out<T>(
    c: Fmi2Component,
    name: &str,
    out: *mut T,
    f: impl FnOnce(&Instance) -> Result<T, Failure>,
) -> Fmi2Status {
    unsafe {
        with(c, name, Api::GetStatus, |h| {
            if out.is_null() {
                return Err(null("value"));
            }
            *out = f(&h.inst)?;
            Ok(Outcome::Ok)
        })
    }
}

fn no_status<T>(kind: c_int) -> Result<T, Failure> {
    Err(CallError::StatusKind { kind }.into())
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    unsafe { status_out(c, "fmi2GetStatus", value, |_| no_status(kind)) }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        status_out(c, "fmi2GetRealStatus", value, |i| {
            if kind == FMI2_LAST_SUCCESSFUL_TIME {
                Ok(i.last_successful_time())
            } else {
                no_status(kind)
            }
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe { status_out(c, "fmi2GetIntegerStatus", value, |_| no_status(kind)) }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        status_out(c, "fmi2GetBooleanStatus", value, |_| {
            // The FMU never asks to end the simulation.
            if kind == FMI2_TERMINATED {
                Ok(FMI2_FALSE)
            } else {
                no_status(kind)
            }
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2String,
) -> Fmi2Status {
    let _ = (
        FMI2_DO_STEP_STATUS,
        FMI2_PENDING_STATUS,
        FMI2_MODEL_EXCHANGE,
    );
    unsafe { status_out(c, "fmi2GetStringStatus", value, |_| no_status(kind)) }
}
