//! Arbitrary bytes into `fmi2DeSerializeFMUstate` of a freshly instantiated instance, through
//! the C API as an importer calls it.
//!
//! Each input is tried twice: as it is, and with its trailing checksum recomputed, so that
//! mutated contents get past the framing check into the decoder and `fmi2SetFMUstate`. When a
//! state is accepted it is set, the instance takes a short step (ten internal steps), and every
//! Real variable is read back: no call may end in `fmi2Fatal` (a caught panic), and after a
//! step that returned `fmi2OK` every value must be finite. libfuzzer-sys turns a panic, even
//! one caught at the C boundary, into an abort, so a panic anywhere is reported as a crash.

#![no_main]

use std::sync::OnceLock;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::{self, Fmu, vr};
use dual_rotor_casing::fmi2::state;
use dual_rotor_casing::fmi2::*;
use libfuzzer_sys::fuzz_target;

/// Value references of every Real variable, and of `solver.step`.
fn reals() -> &'static (Vec<u32>, u32) {
    static R: OnceLock<(Vec<u32>, u32)> = OnceLock::new();
    R.get_or_init(|| (harness::reals(), vr("solver.step")))
}

fn not_fatal(what: &str, s: Fmi2Status) -> Fmi2Status {
    assert!(s != Fmi2Status::Fatal, "{what} returned fmi2Fatal");
    s
}

fn attempt(bytes: &[u8]) {
    // Without a logger; freed on drop.
    let f = Fmu::quiet("fuzz");
    let c = f.c;
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: `bytes` is a valid buffer of its length; `st` receives the state.
    let s = unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut st) };
    match not_fatal("fmi2DeSerializeFMUstate", s) {
        Fmi2Status::Ok => {
            assert!(!st.is_null());
            let decoded = state::decode(bytes).expect("an accepted state decodes");
            // SAFETY: `st` belongs to `c`.
            let set = not_fatal("fmi2SetFMUstate", unsafe { fmi2SetFMUstate(c, st) });
            if set == Fmi2Status::Ok {
                step_and_read(c, decoded.time);
            }
            // SAFETY: as above; freeing sets `st` to NULL.
            not_fatal("fmi2FreeFMUstate", unsafe { fmi2FreeFMUstate(c, &mut st) });
            assert!(st.is_null());
        }
        _ => assert!(st.is_null(), "a rejected state handed out a pointer"),
    }
}

fn step_and_read(c: Fmi2Component, t: f64) {
    let (vrs, step_vr) = reals();
    let mut values = vec![0.0; vrs.len()];
    // SAFETY: arrays of the right lengths.
    let got = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
    not_fatal("fmi2GetReal", got);
    let mut h = f64::NAN;
    // SAFETY: one value reference, one value.
    if unsafe { fmi2GetReal(c, step_vr, 1, &mut h) } != Fmi2Status::Ok {
        return; // not readable in this state (instantiated)
    }
    // Ten internal steps: bounded work whatever step the state sets.
    // SAFETY: a valid component.
    let s = not_fatal("fmi2DoStep", unsafe { fmi2DoStep(c, t, 10.0 * h, 0) });
    // SAFETY: as above.
    let got = not_fatal("fmi2GetReal", unsafe {
        fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
    });
    if s == Fmi2Status::Ok && got == Fmi2Status::Ok {
        for (vr, v) in vrs.iter().zip(&values) {
            assert!(
                v.is_finite(),
                "value reference {vr} is {v} after a successful step"
            );
        }
    }
}

fuzz_target!(|data: &[u8]| {
    attempt(data);
    if data.len() >= 8 {
        let (body, _) = data.split_at(data.len() - 8);
        let mut sealed = body.to_vec();
        sealed.extend_from_slice(&state::checksum(body).to_le_bytes());
        if sealed != data {
            attempt(&sealed);
        }
    }
});
