//! The FMI 2.0 Co-Simulation C API: 34 thin `extern "C"` exports.
//!
//! Each export checks its pointers, converts them to slices and strings, and calls the safe
//! [`Instance`] inside one panic boundary; no panic crosses into the host (a caught panic is
//! `fmi2Fatal`). The state machine is the table in [`instance::allowed`]. A call in the wrong
//! state returns `fmi2Error` and changes nothing; an error while executing a call puts the
//! instance into the error state, from which `fmi2Reset` (or `fmi2SetFMUstate`) recovers.

#![allow(non_snake_case)]

pub mod ffi;
pub mod harness;
pub mod instance;
pub mod state;
pub mod uri;

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use ffi::*;
use instance::{Api, Fsm, Instance, Logger, Value, interface};

use crate::vars::GUID;
use crate::vars::table::LOG_CATEGORIES;

const HANDLE_MAGIC: u64 = 0x4452_4353_464d_5532; // "DRCSFMU2"

/// What `fmi2Component` points to. The magic number catches foreign and freed pointers.
struct Handle {
    magic: u64,
    inst: Instance,
    /// Storage for strings handed out by fmi2GetString (valid until the next call).
    strings: Vec<CString>,
}

fn category_of(status: Fmi2Status) -> &'static str {
    match status {
        Fmi2Status::Discard => "logStatusDiscard",
        Fmi2Status::Warning => "logStatusWarning",
        _ => "logStatusError",
    }
}

/// Run `f` on the instance behind `c` inside the panic boundary, after the state check for
/// `api`. Errors are logged; an execution error puts the instance into the error state.
unsafe fn with<F>(c: Fmi2Component, name: &str, api: Api, f: F) -> Fmi2Status
where
    F: FnOnce(&mut Handle) -> Result<(), (Fmi2Status, String)>,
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
        if let Err((status, msg)) = h.inst.check(api, name) {
            h.inst.logger.log(status, category_of(status), &msg);
            return status;
        }
        match f(h) {
            Ok(()) => Fmi2Status::Ok,
            Err((status, msg)) => {
                h.inst
                    .logger
                    .log(status, category_of(status), &format!("{name}: {msg}"));
                if status == Fmi2Status::Error {
                    h.inst.fsm = Fsm::Error;
                } else if status == Fmi2Status::Fatal {
                    h.inst.fsm = Fsm::Fatal;
                }
                status
            }
        }
    }));
    r.unwrap_or_else(|_| {
        // The instance may be inconsistent: mark it fatal if we can still reach it.
        if !c.is_null() {
            let h = c as *mut Handle;
            // SAFETY: as above; only the plain fields are touched.
            unsafe {
                if (*h).magic == HANDLE_MAGIC {
                    (*h).inst.fsm = Fsm::Fatal;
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

fn null(what: &str) -> (Fmi2Status, String) {
    (Fmi2Status::Error, format!("{what} is NULL"))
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
            None => Ok(None),
            Some(u) if u.is_empty() => Ok(None),
            Some(u) => uri::resource_dir(&u).map(Some),
        };
        if let Err(e) = &resources {
            logger.log(
                Fmi2Status::Warning,
                "logStatusWarning",
                &format!("fmi2Instantiate: {e}"),
            );
        }
        let _ = interface();
        let h = Box::new(Handle {
            magic: HANDLE_MAGIC,
            inst: Instance::new(logger, resources),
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
            let b = Box::from_raw(h);
            for s in &b.inst.states {
                drop(Box::from_raw(*s as *mut Vec<u8>));
            }
            drop(b);
        }
    }));
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetDebugLogging", Api::SetDebugLogging, |h| {
            let cats = slice(categories, n).ok_or_else(|| null("categories"))?;
            let mut names = Vec::with_capacity(n);
            for p in cats {
                let s = string(*p).ok_or_else(|| null("a category"))?;
                if !LOG_CATEGORIES.iter().any(|(c, _)| *c == s) {
                    return Err((
                        Fmi2Status::Error,
                        format!(
                            "unknown log category `{s}` (known: {:?})",
                            LOG_CATEGORIES.iter().map(|c| c.0).collect::<Vec<_>>()
                        ),
                    ));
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
            Ok(())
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
            |h| {
                h.inst.fsm = Fsm::InitializationMode;
                Ok(())
            },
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
                h.inst.ensure_sim()?;
                h.inst.fsm = Fsm::StepComplete;
                Ok(())
            },
        )
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Terminate", Api::Terminate, |h| {
            h.inst.fsm = Fsm::Terminated;
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Reset", Api::Reset, |h| {
            h.inst.reset();
            Ok(())
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting variables.

unsafe fn get_values<T>(
    c: Fmi2Component,
    name: &str,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut T,
    conv: impl Fn(Value) -> Option<T>,
    want: &str,
) -> Fmi2Status {
    unsafe {
        with(c, name, Api::Get, |h| {
            let vrs = slice(vr, n).ok_or_else(|| null("vr"))?;
            let out = slice_mut(out, n).ok_or_else(|| null("value"))?;
            for (v, o) in vrs.iter().zip(out.iter_mut()) {
                let value = h.inst.get(*v)?;
                *o = conv(value).ok_or_else(|| {
                    (
                        Fmi2Status::Error,
                        format!("value reference {v} is not of type {want}"),
                    )
                })?;
            }
            Ok(())
        })
    }
}

unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    name: &str,
    vr: *const Fmi2ValueReference,
    n: usize,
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
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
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
    n: usize,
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
    n: usize,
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
    n: usize,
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
                        return Err((
                            Fmi2Status::Error,
                            format!("value reference {v} is not of type String"),
                        ));
                    }
                }
            }
            for (o, s) in out.iter_mut().zip(&h.strings) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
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
    n: usize,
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
    n: usize,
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
    n: usize,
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

fn known_state(h: &Handle, s: Fmi2FmuState) -> Result<(), (Fmi2Status, String)> {
    if s.is_null() {
        Err(null("FMUstate"))
    } else if !h.inst.states.contains(&(s as usize)) {
        Err((
            Fmi2Status::Error,
            "FMUstate was not made by this instance or was freed".into(),
        ))
    } else {
        Ok(())
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetFMUstate", Api::GetFmuState, |h| {
            if state.is_null() {
                return Err(null("FMUstate pointer"));
            }
            let bytes = h.inst.save()?;
            let cur = *state;
            if !cur.is_null() {
                known_state(h, cur)?;
                *(cur as *mut Vec<u8>) = bytes;
            } else {
                let p = Box::into_raw(Box::new(bytes)) as Fmi2FmuState;
                h.inst.states.insert(p as usize);
                *state = p;
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetFMUstate", Api::SetFmuState, |h| {
            known_state(h, state)?;
            let bytes = (*(state as *const Vec<u8>)).clone();
            h.inst.restore(&bytes)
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
                return Ok(());
            }
            known_state(h, *state)?;
            h.inst.states.remove(&(*state as usize));
            drop(Box::from_raw(*state as *mut Vec<u8>));
            *state = std::ptr::null_mut();
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2SerializedFMUstateSize",
            Api::SerializeFmuState,
            |h| {
                known_state(h, state)?;
                if size.is_null() {
                    return Err(null("size"));
                }
                *size = (*(state as *const Vec<u8>)).len();
                Ok(())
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
    size: usize,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SerializeFMUstate", Api::SerializeFmuState, |h| {
            known_state(h, state)?;
            let data = &*(state as *const Vec<u8>);
            if size < data.len() {
                return Err((
                    Fmi2Status::Error,
                    format!("buffer of {size} bytes, the state needs {}", data.len()),
                ));
            }
            let out =
                slice_mut(bytes as *mut u8, data.len()).ok_or_else(|| null("serializedState"))?;
            out.copy_from_slice(data);
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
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
                state::decode(data).map_err(|e| {
                    (
                        Fmi2Status::Error,
                        format!("serialized FMU state rejected: {e}"),
                    )
                })?;
                let p = Box::into_raw(Box::new(data.to_vec())) as Fmi2FmuState;
                h.inst.states.insert(p as usize);
                *state = p;
                Ok(())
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
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2GetDirectionalDerivative",
            Api::DirectionalDerivative,
            |_| {
                Err((Fmi2Status::Error, "directional derivatives are not provided (providesDirectionalDerivative=false)".into()))
            },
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
    n: usize,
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
                Ok(())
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
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(
            c,
            "fmi2GetRealOutputDerivatives",
            Api::GetOutputDerivatives,
            |_| {
                Err((
                    Fmi2Status::Error,
                    "output derivatives are not provided (maxOutputDerivativeOrder=0)".into(),
                ))
            },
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
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2CancelStep", Api::CancelStep, |_| {
            Err((
                Fmi2Status::Error,
                "fmi2DoStep never returns fmi2Pending here, so there is no step to cancel".into(),
            ))
        })
    }
}

unsafe fn status_out<T>(
    c: Fmi2Component,
    name: &str,
    out: *mut T,
    f: impl FnOnce(&Instance) -> Result<T, (Fmi2Status, String)>,
) -> Fmi2Status {
    unsafe {
        with(c, name, Api::GetStatus, |h| {
            if out.is_null() {
                return Err(null("value"));
            }
            *out = f(&h.inst)?;
            Ok(())
        })
    }
}

fn no_status<T>(kind: c_int) -> Result<T, (Fmi2Status, String)> {
    Err((
        Fmi2Status::Discard,
        format!("status kind {kind} is not available for this type (no asynchronous steps)"),
    ))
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
                Ok(i.last_successful_time)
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
