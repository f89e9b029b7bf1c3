//! Getting and setting variables: fmi2Get/fmi2Set for Real, Integer, Boolean and String.

use std::ffi::CString;

use crate::fmi2::boundary::{slice, slice_mut, string, with};
use crate::fmi2::errors::{CallError, null};
use crate::fmi2::ffi::*;
use crate::fmi2::fsm::{Api, Outcome};
use crate::vars::Value;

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
