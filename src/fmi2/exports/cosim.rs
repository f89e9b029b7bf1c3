//! The Co-Simulation functions (input derivatives, fmi2DoStep, the status queries) and the
//! derivatives the FMU does not provide.

use libc::c_int;

use crate::fmi2::boundary::{slice, with};
use crate::fmi2::errors::{CallError, Failure, Unsupported, null};
use crate::fmi2::ffi::*;
use crate::fmi2::fsm::{Api, Outcome};
use crate::fmi2::instance::Instance;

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
