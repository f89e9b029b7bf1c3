//! The C API called in-process, as an importer would: lifecycle, state machine, bad input,
//! FMU state round trips, discarded steps, several instances.

use std::ffi::{CStr, c_char};

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::*;

use dual_rotor_casing::fmi2::harness::{Args, Fmu, Log, W3000, instantiate, logged, vr};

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
    let cases = [
        (
            Args {
                guid: Some("{not-the-guid}"),
                ..Args::default()
            },
            "does not match",
        ),
        (
            Args {
                name: Some(""),
                ..Args::default()
            },
            "instanceName",
        ),
        (
            Args {
                name: None,
                ..Args::default()
            },
            "instanceName",
        ),
        (
            Args {
                fmu_type: FMI2_MODEL_EXCHANGE,
                ..Args::default()
            },
            "Co-Simulation only",
        ),
    ];
    for (args, needle) in cases {
        let log = Log::default();
        assert!(instantiate(&args, &log).is_null(), "{needle}");
        let log = log.into_inner().unwrap();
        assert!(logged(&log, Fmi2Status::Error, &[needle]), "{log:?}");
    }
    // No callbacks: nowhere to log, and no instance.
    let log = Log::default();
    let args = Args {
        callbacks: false,
        ..Args::default()
    };
    assert!(instantiate(&args, &log).is_null());
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

#[test]
fn lifecycle_and_outputs() {
    let f = Fmu::table2("life");
    f.init(0.0, Some(0.1));
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    let x = f.get("disc[1].ux");
    assert!(x.is_finite() && x != 0.0);
    assert!((f.get("lp.angle") - W3000 * 0.1).abs() < 1e-9);
    assert!((f.get("hp.angle") + 1.7 * W3000 * 0.1).abs() < 1e-9);
    // Past the stop time.
    let m = f.mark();
    assert_eq!(f.step(0.1, 1e-3), Fmi2Status::Error);
    assert!(f.since(m).iter().any(|e| e.text.contains("stopTime")));
    unsafe {
        assert_eq!(fmi2Reset(f.c), Fmi2Status::Ok);
    }
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    unsafe {
        assert_eq!(fmi2Terminate(f.c), Fmi2Status::Ok);
    }
}

#[test]
fn wrong_state_calls_are_errors_that_change_nothing() {
    let f = Fmu::new("state");
    let m = f.mark();
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Error);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(f.c), Fmi2Status::Error);
        assert_eq!(fmi2Terminate(f.c), Fmi2Status::Error);
    }
    assert!(
        f.since(m)
            .iter()
            .filter(|e| e.status == 3 && e.text.contains("not allowed"))
            .count()
            >= 3
    );
    // Still usable without a reset.
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    // A fixed parameter after initialisation.
    let m = f.mark();
    assert_eq!(f.set("solver.step", 5e-5), Fmi2Status::Error);
    assert!(
        f.since(m)
            .iter()
            .any(|e| e.text.contains("solver.step") && e.text.contains("fixed"))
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
            Box::new(|| unsafe { fmi2SetReal(f.c, [99_999u32].as_ptr(), 1, &1.0) }),
            "unknown value reference 99999",
        ),
        (
            Box::new(|| unsafe { fmi2SetReal(f.c, [0u32].as_ptr(), 1, &1.0) }),
            "unknown value reference 0",
        ),
        (
            Box::new(|| unsafe { fmi2SetReal(f.c, std::ptr::null(), 1, &1.0) }),
            "vr is NULL",
        ),
        (
            Box::new(|| unsafe {
                fmi2GetReal(f.c, [vr("disc[1].ux")].as_ptr(), 1, std::ptr::null_mut())
            }),
            "value is NULL",
        ),
        (
            Box::new(|| unsafe { fmi2SetInteger(f.c, [vr("lp.speed")].as_ptr(), 1, &3) }),
            "is of type Real",
        ),
        (Box::new(|| f.step(0.0, 0.0)), "communicationStepSize"),
        (Box::new(|| f.step(0.0, -1e-3)), "communicationStepSize"),
        (Box::new(|| f.step(0.0, f64::NAN)), "communicationStepSize"),
        (Box::new(|| f.step(0.5, 1e-3)), "does not match"),
        (
            Box::new(|| unsafe {
                fmi2SetDebugLogging(f.c, 1, 1, [c"noSuchCategory".as_ptr()].as_ptr())
            }),
            "unknown log category",
        ),
        (
            Box::new(|| unsafe {
                fmi2GetDirectionalDerivative(
                    f.c,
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
        (Box::new(|| unsafe { fmi2CancelStep(f.c) }), "cancel"),
    ];
    for (call, needle) in cases {
        let m = f.mark();
        assert_eq!(call(), Fmi2Status::Error, "{needle}");
        let log = f.since(m);
        assert!(
            log.iter().any(|e| e.status == 3 && e.text.contains(needle)),
            "{needle}: {log:?}"
        );
        // After an error: only reset helps, and it does.
        unsafe {
            assert_eq!(fmi2Reset(f.c), Fmi2Status::Ok);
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
    let f = Fmu::table2("roundtrip");
    f.init(0.0, None);
    for k in 0..50 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    let mut s = f.save();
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
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), Fmi2Status::Ok) };
    assert_eq!(run(&f), first, "set state");
    // Serialize, deserialize into another instance, continue there.
    let bytes = f.serialize(s);
    let size = bytes.len();
    let g = Fmu::new("other");
    let (r, mut s2) = g.deserialize(&bytes);
    assert_eq!(r, Fmi2Status::Ok);
    assert_eq!(g.restore(s2), Fmi2Status::Ok);
    assert_eq!(run(&g), first, "deserialised in another instance");
    // Corrupt bytes are refused with a message, never a crash.
    for i in [0usize, 9, size / 2, size - 1] {
        let mut b = bytes.clone();
        b[i] ^= 0x21;
        let m = g.mark();
        assert_eq!(g.deserialize(&b).0, Fmi2Status::Error);
        assert!(logged(&g.since(m), Fmi2Status::Error, &["rejected"]));
        assert_eq!(g.reset(), Fmi2Status::Ok);
    }
    let garbage = [7 as c_char; 40];
    assert_eq!(g.deserialize(&garbage).0, Fmi2Status::Error);
    assert_eq!(g.reset(), Fmi2Status::Ok);
    // A state pointer this instance did not make.
    assert_eq!(g.restore(s), Fmi2Status::Error);
    assert_eq!(g.reset(), Fmi2Status::Ok);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), Fmi2Status::Ok);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), Fmi2Status::Ok);
    }
}

#[test]
fn diverging_step_is_discarded_with_last_successful_time() {
    let f = Fmu::table2("discard");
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
    let last = f.last_successful_time();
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

#[test]
fn an_input_reads_back_as_set_while_its_derivative_ramps_the_simulation() {
    let f = Fmu::new("ramp");
    f.init(0.0, None);
    let rate = 50.0;
    assert_eq!(f.set("lp.speed", W3000), Fmi2Status::Ok);
    let r = unsafe { fmi2SetRealInputDerivatives(f.c, &vr("lp.speed"), 1, &1, &rate) };
    assert_eq!(r, Fmi2Status::Ok);
    let before = f.get("lp.angle");
    assert_eq!(f.step(0.0, 0.1), Fmi2Status::Ok);
    // The input reads back as fmi2SetReal gave it ...
    assert_eq!(f.get("lp.speed"), W3000);
    // ... while the spool turned at the ramped speed: angle = W t + rate t^2 / 2.
    let turned = f.get("lp.angle") - before;
    let want = W3000 * 0.1 + 0.5 * rate * 0.1 * 0.1;
    assert!((turned - want).abs() < 1e-9 * want, "{turned} vs {want}");
}
