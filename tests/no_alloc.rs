//! fmi2DoStep allocates nothing once initialised (constant speeds, with and without contact).

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering};

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars::GUID;
use dual_rotor_casing::vars::variables;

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

fn vr(n: &str) -> u32 {
    variables().iter().find(|s| s.name == n).unwrap().vr
}

/// An initialised instance with the given spool speeds (rad/s), logging off.
fn start(name: &str, speeds: [f64; 2]) -> Fmi2Component {
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new(name).unwrap();
    let guid = CString::new(GUID).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        let vrs = [vr("lp.speed"), vr("hp.speed")];
        assert_eq!(
            fmi2SetReal(c, vrs.as_ptr(), 2, speeds.as_ptr()),
            Fmi2Status::Ok
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        c
    }
}

#[test]
fn do_step_does_not_allocate() {
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    let c = start("noalloc", [w, -1.7 * w]);
    unsafe {
        let out = [vr("disc[1].ux"), vr("rub.normal_force")];
        let mut vals = [0.0; 2];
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
                fmi2GetReal(c, out.as_ptr(), 2, vals.as_mut_ptr()),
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
        fmi2FreeInstance(c);
    }
}

#[test]
fn do_step_does_not_allocate_during_a_run_up() {
    // A ramp crosses many refactorisation thresholds: the factorisations are refactored in
    // place. Speeds ramp through fmi2SetRealInputDerivatives and through fmi2SetReal at every
    // communication point (as a master interpolating an input table does).
    let c = start("runup", [10.0, -17.0]);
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
        fmi2FreeInstance(c);
    }
}
