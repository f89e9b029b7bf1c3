//! fmi2DoStep allocates nothing once initialised (constant speeds, with and without contact).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::{Fmu, TABLE2_SPEEDS, vr};
use dual_rotor_casing::fmi2::*;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Allocations made by this thread (the tests run on parallel threads).
    static MINE: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn mine() -> usize {
    MINE.with(|c| c.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        let _ = MINE.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        let _ = MINE.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Fixed-interface modes of the reduced model in the tests of it.
const MODES: i32 = 24;

/// An initialised instance with the given spool speeds (rad/s) and `solver.modes`, without a
/// logger.
fn start_with(name: &str, speeds: [f64; 2], modes: i32) -> Fmu {
    let f = Fmu::quiet(name);
    assert_eq!(f.set_int("solver.modes", modes), Fmi2Status::Ok);
    let vrs = [vr("lp.speed"), vr("hp.speed")];
    // SAFETY: two value references, two values.
    unsafe {
        assert_eq!(
            fmi2SetReal(f.c, vrs.as_ptr(), 2, speeds.as_ptr()),
            Fmi2Status::Ok
        );
    }
    f.init(0.0, None);
    f
}

#[test]
fn do_step_does_not_allocate() {
    steps_without_allocating(0);
}

#[test]
fn do_step_does_not_allocate_in_the_reduced_model() {
    steps_without_allocating(MODES);
}

/// 1500 steps of the Table 2 case with `solver.modes` = `modes`, reading outputs that the
/// reduced model recovers (disc and node values, a bearing force), allocate nothing.
fn steps_without_allocating(modes: i32) {
    let f = start_with("noalloc", TABLE2_SPEEDS, modes);
    let c = f.c;
    unsafe {
        let out = [
            vr("disc[1].ux"),
            vr("rub.normal_force"),
            vr("casing.node[3].ux"),
            vr("bearing[1].fx"),
            vr("casing.node[3].ax"),
            vr("lp.node[3].ux"),
        ];
        let mut vals = [0.0; 6];
        let mut t = 0.0;
        // Warm up (the first step factorises), then count.
        assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::Ok);
        t += 1e-3;
        let before = mine();
        let mut contact_steps = 0;
        for _ in 0..1500 {
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::Ok);
            t += 1e-3;
            assert_eq!(
                fmi2GetReal(c, out.as_ptr(), out.len(), vals.as_mut_ptr()),
                Fmi2Status::Ok
            );
            if vals[1] > 0.0 {
                contact_steps += 1;
            }
        }
        let after = mine();
        assert!(
            contact_steps > 0,
            "the Table 2 case must rub in this window"
        );
        assert_eq!(after - before, 0, "allocations during 1500 steps");
    }
}

#[test]
fn do_step_does_not_allocate_during_a_run_up() {
    run_up_without_allocating(0);
}

#[test]
fn do_step_does_not_allocate_during_a_run_up_in_the_reduced_model() {
    run_up_without_allocating(MODES);
}

fn run_up_without_allocating(modes: i32) {
    // A ramp crosses many refactorisation thresholds: the factorisations are refactored in
    // place. Speeds ramp through fmi2SetRealInputDerivatives and through fmi2SetReal at every
    // communication point (as a master interpolating an input table does).
    let f = start_with("runup", [10.0, -17.0], modes);
    let c = f.c;
    let vrs = [vr("lp.speed"), vr("hp.speed")];
    unsafe {
        let rate = 300.0; // rad/s^2
        let orders = [1, 1];
        assert_eq!(
            fmi2SetRealInputDerivatives(
                c,
                vrs.as_ptr(),
                2,
                orders.as_ptr(),
                [rate, -1.7 * rate].as_ptr()
            ),
            Fmi2Status::Ok
        );
        let mut t = 0.0;
        assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::Ok);
        t += 1e-3;
        let before = mine();
        for k in 0..500 {
            if k % 2 == 0 {
                let w = 10.0 + rate * t;
                assert_eq!(
                    fmi2SetReal(c, vrs.as_ptr(), 2, [w, -1.7 * w].as_ptr()),
                    Fmi2Status::Ok
                );
            } else {
                assert_eq!(
                    fmi2SetRealInputDerivatives(
                        c,
                        vrs.as_ptr(),
                        2,
                        orders.as_ptr(),
                        [rate, -1.7 * rate].as_ptr()
                    ),
                    Fmi2Status::Ok
                );
            }
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), Fmi2Status::Ok);
            t += 1e-3;
        }
        let after = mine();
        assert_eq!(
            after - before,
            0,
            "allocations during a run-up from 10 to 160 rad/s"
        );
    }
}
