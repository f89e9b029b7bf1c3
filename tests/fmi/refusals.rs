//! What the FMU refuses, with a message that says why:
//! - a value outside a Real parameter's or input's range (the `min` and `max` of
//!   `modelDescription.xml`), naming the variable and the range; the bounds are accepted;
//! - fmi2GetFMUstate in the error state (the state would restore the error);
//! - serialized states whose last successful time differs from their time.

use dual_rotor_casing::fmi2::ffi::{Fmi2FmuState, Fmi2Status};
use dual_rotor_casing::fmi2::harness::{Fmu, W3000, logged};
use dual_rotor_casing::fmi2::{fmi2GetFMUstate, state};
use dual_rotor_casing::vars::value::Number;
use dual_rotor_casing::vars::{Causality, Type, variables};

#[test]
fn huge_damping_and_bearing_stiffness_are_refused_naming_the_range() {
    for (name, needles) in [
        (
            "damping.alpha",
            &["fmi2SetReal", "`damping.alpha` = 1e300", "[0, 1000] 1/s"][..],
        ),
        (
            "bearing[1].kxx",
            &[
                "fmi2SetReal",
                "`bearing[1].kxx` = 1e300",
                "[1000, 1e10] N/m",
            ][..],
        ),
    ] {
        let f = Fmu::new(name);
        let m = f.mark();
        assert_eq!(f.set(name, 1e300), Fmi2Status::Error, "{name}");
        let log = f.since(m);
        assert!(logged(&log, Fmi2Status::Error, needles), "{log:?}");
        // The instance is in the error state until reset; then it runs as if nothing was set.
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Error);
        assert_eq!(f.reset(), Fmi2Status::Ok);
        assert_eq!(f.set("lp.speed", W3000), Fmi2Status::Ok);
        f.init(0.0, None);
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    }
}

#[test]
fn every_real_parameter_and_input_accepts_its_bounds_and_nothing_beyond() {
    let f = Fmu::new("ranges");
    let reals = variables()
        .iter()
        .filter(|s| s.ty == Type::Real && s.causality != Causality::Output);
    let mut n = 0;
    for s in reals {
        let (min, max) = s.range.unwrap_or_else(|| panic!("{} has no range", s.name));
        for x in [min, max] {
            assert_eq!(f.set(&s.name, x), Fmi2Status::Ok, "{} = {x}", s.name);
        }
        let beyond = [max + max.abs().max(1.0), min - min.abs().max(1.0)];
        for x in beyond {
            let m = f.mark();
            assert_eq!(f.set(&s.name, x), Fmi2Status::Error, "{} = {x}", s.name);
            let range = format!("[{}, {}]", Number(min), Number(max));
            let needles = [s.name.as_str(), range.as_str()];
            assert!(
                logged(&f.since(m), Fmi2Status::Error, &needles),
                "{:?}",
                f.since(m)
            );
            assert_eq!(f.reset(), Fmi2Status::Ok);
        }
        n += 1;
    }
    assert!(n > 40, "{n} Real parameters and inputs");
}

#[test]
fn no_state_is_taken_in_the_error_state() {
    let f = Fmu::new("error state");
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    let before = f.save();
    assert_eq!(f.step(0.5, 1e-3), Fmi2Status::Error, "not contiguous");
    let m = f.mark();
    let mut p: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut p) }, Fmi2Status::Error);
    assert!(p.is_null());
    // Overwriting a state in place is refused too, and leaves it as it was.
    let mut q = before;
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut q) }, Fmi2Status::Error);
    let needles = ["fmi2GetFMUstate", "not allowed in state Error", "fmi2Reset"];
    assert!(
        logged(&f.since(m), Fmi2Status::Error, &needles),
        "{:?}",
        f.since(m)
    );
    // A state saved before the error restores the instance.
    assert_eq!(f.restore(before), Fmi2Status::Ok);
    assert_eq!(f.step(1e-3, 1e-3), Fmi2Status::Ok);
}

#[test]
fn a_state_whose_two_times_differ_is_refused() {
    let f = Fmu::new("times");
    f.init(0.0, None);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    let s = f.save();
    let bytes: Vec<u8> = f.serialize(s).iter().map(|b| *b as u8).collect();
    let mut saved = state::decode(&bytes).unwrap();
    assert_eq!(saved.time, 1e-3);
    assert_eq!(saved.last_successful_time, saved.time);
    saved.last_successful_time = 0.5e-3;
    let crafted: Vec<std::ffi::c_char> = state::encode(&saved).iter().map(|b| *b as _).collect();
    let m = f.mark();
    let (st, p) = f.deserialize(&crafted);
    assert_eq!(st, Fmi2Status::Error);
    assert!(p.is_null());
    let needles = [
        "fmi2DeSerializeFMUstate",
        "last successful time 0.0005 s differs from its time 0.001 s",
    ];
    assert!(
        logged(&f.since(m), Fmi2Status::Error, &needles),
        "{:?}",
        f.since(m)
    );
    // Both times moved together still disagree with the simulation's own time: refused when
    // the state is set.
    saved.time = 0.5e-3;
    let crafted: Vec<std::ffi::c_char> = state::encode(&saved).iter().map(|b| *b as _).collect();
    let (st, p) = f.deserialize(&crafted);
    assert_eq!(st, Fmi2Status::Ok, "well framed");
    let m = f.mark();
    assert_eq!(f.restore(p), Fmi2Status::Error);
    let needles = [
        "fmi2SetFMUstate",
        "its time 0.0005 s is not its simulation's time 0.001 s",
    ];
    assert!(
        logged(&f.since(m), Fmi2Status::Error, &needles),
        "{:?}",
        f.since(m)
    );
    assert_eq!(f.restore(s), Fmi2Status::Ok);
}
