//! The C boundary: what an `fmi2Component` points to, the panic boundary every export runs
//! in ([`with`]), and the conversions of C arrays and strings. A call in a state that does not
//! allow it is refused here; how a call ended moves the state machine on here; every failure
//! is logged here, by the one mapping of [`super::errors`].

use std::ffi::{CStr, CString};
use std::panic::{AssertUnwindSafe, catch_unwind};

use libc::c_char;

use super::errors::Failure;
use super::ffi::{Fmi2Component, Fmi2Status};
use super::fsm::{self, Api, Outcome};
use super::instance::Instance;
use super::state;

pub(super) const HANDLE_MAGIC: u64 = 0x4452_4353_464d_5532; // "DRCSFMU2"

/// What `fmi2Component` points to. The magic number catches foreign and freed pointers.
pub(super) struct Handle {
    pub(super) magic: u64,
    pub(super) inst: Instance,
    /// The FMU states handed out and not freed.
    pub(super) states: state::Registry,
    /// Storage for strings handed out by fmi2GetString (valid until the next call).
    pub(super) strings: Vec<CString>,
}

/// Run `f` on the instance behind `c` inside the panic boundary, after the state check for
/// `api`. Errors are logged; the state machine moves on by how the call ended.
pub(super) unsafe fn with<F>(c: Fmi2Component, name: &str, api: Api, f: F) -> Fmi2Status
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
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer promises `n` valid elements behind a non-null pointer.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(super) unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the importer passes a NUL-terminated string.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}
