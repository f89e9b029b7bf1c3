//! The C API called in-process, as an importer would: lifecycle, state machine, bad input,
//! FMU state round trips, discarded steps, several instances.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::instance::interface;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars::GUID;

/// Messages logged through the callback: (status, category, text).
static LOG: Mutex<Vec<(i32, String, String)>> = Mutex::new(Vec::new());

/// The logger. The FMI logger type is variadic; this non-variadic function has the same
/// calling convention for the pointer arguments actually passed ("%s" and one string) on the
/// x86_64 System V ABI these tests run on.
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    unsafe {
        assert_eq!(CStr::from_ptr(fmt).to_str().unwrap(), "%s");
        let text = CStr::from_ptr(arg).to_string_lossy().into_owned();
        let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
        let tag = if env.is_null() {
            String::new()
        } else {
            format!("[{}] ", *(env as *const u32))
        };
        LOG.lock()
            .unwrap()
            .push((status, cat, format!("{tag}{text}")));
    }
}

fn callbacks(env: *mut c_void) -> Fmi2CallbackFunctions {
    type Plain = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    let plain: Plain = logger;
    Fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<
                Plain,
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(plain)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env,
    }
}

fn vr(name: &str) -> u32 {
    interface()
        .0
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn logged_since(mark: usize) -> Vec<(i32, String, String)> {
    LOG.lock().unwrap()[mark..].to_vec()
}

fn mark() -> usize {
    LOG.lock().unwrap().len()
}

struct Fmu(Fmi2Component);

impl Fmu {
    fn new(name: &str) -> Self {
        let cb = callbacks(std::ptr::null_mut());
        let n = CString::new(name).unwrap();
        let g = CString::new(GUID).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                n.as_ptr(),
                FMI2_COSIMULATION,
                g.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu(c)
    }
    fn init(&self, start: f64, stop: Option<f64>) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(
                    self.0,
                    0,
                    0.0,
                    start,
                    i32::from(stop.is_some()),
                    stop.unwrap_or(0.0)
                ),
                Fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(self.0), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.0), Fmi2Status::Ok);
        }
    }
    fn set(&self, name: &str, v: f64) -> Fmi2Status {
        let r = [vr(name)];
        unsafe { fmi2SetReal(self.0, r.as_ptr(), 1, &v) }
    }
    fn get(&self, name: &str) -> f64 {
        let r = [vr(name)];
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.0, r.as_ptr(), 1, &mut v) },
            Fmi2Status::Ok,
            "get {name}"
        );
        v
    }
    fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.0, t, h, 0) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}

const W3000: f64 = 3000.0 * std::f64::consts::PI / 30.0;

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn instantiate_checks_its_arguments() {
    let cb = callbacks(std::ptr::null_mut());
    let name = CString::new("x").unwrap();
    let empty = CString::new("").unwrap();
    let guid = CString::new(GUID).unwrap();
    let bad = CString::new("{not-the-guid}").unwrap();
    let m = mark();
    unsafe {
        assert!(
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_COSIMULATION,
                bad.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                empty.as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                std::ptr::null(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_MODEL_EXCHANGE,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_COSIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null()
        );
        fmi2FreeInstance(std::ptr::null_mut());
    }
    let log = logged_since(m);
    assert!(
        log.iter()
            .any(|(s, _, t)| *s == 3 && t.contains("does not match")),
        "{log:?}"
    );
    assert!(
        log.iter().any(|(_, _, t)| t.contains("instanceName")),
        "{log:?}"
    );
    assert!(
        log.iter().any(|(_, _, t)| t.contains("Co-Simulation only")),
        "{log:?}"
    );
}

#[test]
fn lifecycle_and_outputs() {
    let f = Fmu::new("life");
    assert_eq!(f.set("lp.speed", W3000), Fmi2Status::Ok);
    assert_eq!(f.set("hp.speed", -1.7 * W3000), Fmi2Status::Ok);
    f.init(0.0, Some(0.1));
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    let x = f.get("disc[1].ux");
    assert!(x.is_finite() && x != 0.0);
    assert!((f.get("lp.angle") - W3000 * 0.1).abs() < 1e-9);
    assert!((f.get("hp.angle") + 1.7 * W3000 * 0.1).abs() < 1e-9);
    // Past the stop time.
    let m = mark();
    assert_eq!(f.step(0.1, 1e-3), Fmi2Status::Error);
    assert!(
        logged_since(m)
            .iter()
            .any(|(_, _, t)| t.contains("stopTime"))
    );
    unsafe {
        assert_eq!(fmi2Reset(f.0), Fmi2Status::Ok);
    }
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    unsafe {
        assert_eq!(fmi2Terminate(f.0), Fmi2Status::Ok);
    }
}

#[test]
fn wrong_state_calls_are_errors_that_change_nothing() {
    let f = Fmu::new("state");
    let m = mark();
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Error);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(f.0), Fmi2Status::Error);
        assert_eq!(fmi2Terminate(f.0), Fmi2Status::Error);
    }
    assert!(
        logged_since(m)
            .iter()
            .filter(|(s, _, t)| *s == 3 && t.contains("not allowed"))
            .count()
            >= 3
    );
    // Still usable without a reset.
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    // A fixed parameter after initialisation.
    let m = mark();
    assert_eq!(f.set("solver.step", 5e-5), Fmi2Status::Error);
    assert!(
        logged_since(m)
            .iter()
            .any(|(_, _, t)| t.contains("solver.step") && t.contains("fixed"))
    );
}

#[test]
fn bad_values_references_and_pointers() {
    let f = Fmu::new("bad");
    f.init(0.0, None);
    type Call<'a> = Box<dyn Fn() -> Fmi2Status + 'a>;
    let cases: Vec<(Call, &str)> = vec![
        (Box::new(|| f.set("lp.speed", f64::NAN)), "lp.speed"),
        (Box::new(|| f.set("lp.speed", -1.0)), "lp.speed"),
        (Box::new(|| f.set("hp.speed", f64::INFINITY)), "hp.speed"),
        (
            Box::new(|| f.set("disc[2].unbalance", -1e-3)),
            "disc[2].unbalance",
        ),
        (Box::new(|| f.set("rub.clearance", 0.0)), "rub.clearance"),
        (Box::new(|| f.set("rub.friction", -0.1)), "rub.friction"),
        (
            Box::new(|| unsafe { fmi2SetReal(f.0, [99_999u32].as_ptr(), 1, &1.0) }),
            "unknown value reference 99999",
        ),
        (
            Box::new(|| unsafe { fmi2SetReal(f.0, [0u32].as_ptr(), 1, &1.0) }),
            "unknown value reference 0",
        ),
        (
            Box::new(|| unsafe { fmi2SetReal(f.0, std::ptr::null(), 1, &1.0) }),
            "vr is NULL",
        ),
        (
            Box::new(|| unsafe {
                fmi2GetReal(f.0, [vr("disc[1].ux")].as_ptr(), 1, std::ptr::null_mut())
            }),
            "value is NULL",
        ),
        (
            Box::new(|| unsafe { fmi2SetInteger(f.0, [vr("lp.speed")].as_ptr(), 1, &3) }),
            "is of type Real",
        ),
        (Box::new(|| f.step(0.0, 0.0)), "communicationStepSize"),
        (Box::new(|| f.step(0.0, -1e-3)), "communicationStepSize"),
        (Box::new(|| f.step(0.0, f64::NAN)), "communicationStepSize"),
        (Box::new(|| f.step(0.5, 1e-3)), "does not match"),
        (
            Box::new(|| unsafe {
                fmi2SetDebugLogging(f.0, 1, 1, [c"noSuchCategory".as_ptr()].as_ptr())
            }),
            "unknown log category",
        ),
        (
            Box::new(|| unsafe {
                fmi2GetDirectionalDerivative(
                    f.0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                )
            }),
            "directional",
        ),
        (Box::new(|| unsafe { fmi2CancelStep(f.0) }), "cancel"),
    ];
    for (call, needle) in cases {
        let m = mark();
        assert_eq!(call(), Fmi2Status::Error, "{needle}");
        let log = logged_since(m);
        assert!(
            log.iter().any(|(s, _, t)| *s == 3 && t.contains(needle)),
            "{needle}: {log:?}"
        );
        // After an error: only reset helps, and it does.
        unsafe {
            assert_eq!(fmi2Reset(f.0), Fmi2Status::Ok);
        }
        f.init(0.0, None);
    }
    // NULL component: an error, no crash.
    unsafe {
        assert_eq!(
            fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0),
            Fmi2Status::Error
        );
        assert_eq!(fmi2Reset(std::ptr::null_mut()), Fmi2Status::Error);
    }
}

#[test]
fn fmu_state_round_trip_continues_exactly() {
    let f = Fmu::new("roundtrip");
    f.set("lp.speed", W3000);
    f.set("hp.speed", -1.7 * W3000);
    f.init(0.0, None);
    for k in 0..50 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    let mut s: Fmi2FmuState = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.0, &mut s), Fmi2Status::Ok) };
    let run = |f: &Fmu| -> Vec<f64> {
        let mut out = Vec::new();
        for k in 50..120 {
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
            out.push(f.get("disc[1].ux"));
            out.push(f.get("rub.normal_force"));
            out.push(f.get("lp.node[5].rz"));
        }
        out
    };
    let first = run(&f);
    unsafe { assert_eq!(fmi2SetFMUstate(f.0, s), Fmi2Status::Ok) };
    assert_eq!(run(&f), first, "set state");
    // Serialize, deserialize into another instance, continue there.
    let mut size = 0usize;
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(f.0, s, &mut size),
            Fmi2Status::Ok
        )
    };
    let mut bytes = vec![0 as c_char; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.0, s, bytes.as_mut_ptr(), size),
            Fmi2Status::Ok
        )
    };
    let g = Fmu::new("other");
    let mut s2: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(g.0, bytes.as_ptr(), size, &mut s2),
            Fmi2Status::Ok
        );
        assert_eq!(fmi2SetFMUstate(g.0, s2), Fmi2Status::Ok);
    }
    assert_eq!(run(&g), first, "deserialised in another instance");
    // Corrupt bytes are refused with a message, never a crash.
    for i in [0usize, 9, size / 2, size - 1] {
        let mut b = bytes.clone();
        b[i] ^= 0x21;
        let mut s3: Fmi2FmuState = std::ptr::null_mut();
        let m = mark();
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(g.0, b.as_ptr(), size, &mut s3),
                Fmi2Status::Error
            )
        };
        assert!(
            logged_since(m)
                .iter()
                .any(|(_, _, t)| t.contains("rejected"))
        );
        unsafe { assert_eq!(fmi2Reset(g.0), Fmi2Status::Ok) };
    }
    unsafe {
        let garbage = [7 as c_char; 40];
        let mut s4: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(g.0, garbage.as_ptr(), 40, &mut s4),
            Fmi2Status::Error
        );
        assert_eq!(fmi2Reset(g.0), Fmi2Status::Ok);
        // A state pointer this instance did not make.
        assert_eq!(fmi2SetFMUstate(g.0, s), Fmi2Status::Error);
        assert_eq!(fmi2Reset(g.0), Fmi2Status::Ok);
        assert_eq!(fmi2FreeFMUstate(f.0, &mut s), Fmi2Status::Ok);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(g.0, &mut s2), Fmi2Status::Ok);
    }
}

#[test]
fn diverging_step_is_discarded_with_last_successful_time() {
    let f = Fmu::new("discard");
    f.set("lp.speed", W3000);
    f.set("hp.speed", -1.7 * W3000);
    f.set("disc[1].unbalance", 1.0);
    f.init(0.0, None);
    let mut status = Fmi2Status::Ok;
    let mut t = 0.0;
    for _ in 0..1000 {
        status = f.step(t, 1e-3);
        if status != Fmi2Status::Ok {
            break;
        }
        t += 1e-3;
    }
    assert_eq!(
        status,
        Fmi2Status::Discard,
        "an unbalance of 1 kg m must end in a refused step"
    );
    let mut last = f64::NAN;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(f.0, FMI2_LAST_SUCCESSFUL_TIME, &mut last),
            Fmi2Status::Ok
        )
    };
    assert!(last >= t && last < t + 1e-3, "{last} vs {t}");
    // Outputs are still finite.
    for name in ["disc[1].ux", "rub.normal_force", "casing.node[2].ax"] {
        assert!(f.get(name).is_finite(), "{name}");
    }
}

#[test]
fn instances_are_independent() {
    let a = Fmu::new("a");
    let b = Fmu::new("b");
    a.set("lp.speed", W3000);
    b.set("lp.speed", 0.5 * W3000);
    a.init(0.0, None);
    b.init(0.0, None);
    for k in 0..20 {
        assert_eq!(a.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
        assert_eq!(b.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    let c = Fmu::new("c");
    c.set("lp.speed", W3000);
    c.init(0.0, None);
    for k in 0..20 {
        assert_eq!(c.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    assert_eq!(a.get("disc[1].ux"), c.get("disc[1].ux"));
    assert_ne!(a.get("disc[1].ux"), b.get("disc[1].ux"));
}
