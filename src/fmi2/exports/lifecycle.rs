//! The common functions of the lifecycle: platform and version, instantiation and freeing,
//! debug logging, setup, initialization mode, termination and reset.

use std::ffi::CString;
use std::panic::{AssertUnwindSafe, catch_unwind};

use libc::{c_char, c_int, c_void};

use crate::fmi2::boundary::{HANDLE_MAGIC, Handle, slice, string, with};
use crate::fmi2::errors::null;
use crate::fmi2::ffi::*;
use crate::fmi2::fsm::{Api, Outcome};
use crate::fmi2::instance::Instance;
use crate::fmi2::logger::Logger;
use crate::fmi2::{state, uri};
use crate::vars::GUID;
use crate::vars::config::Resources;
use crate::vars::table::LOG_CATEGORIES;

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
                Err(e) => Resources::Unusable(e.to_string()),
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
                names.push(string(*p).ok_or_else(|| null("a category"))?);
            }
            h.inst.logger.set_debug_logging(logging_on != 0, &names)?;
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
