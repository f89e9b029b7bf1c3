//! Absurd inputs never produce NaN outputs: the set call is an fmi2Error, or the step an
//! fmi2Discard, with a message that names what to change; after fmi2Discard the outputs are the
//! last good ones, fmi2LastSuccessfulTime says when that was, and a saved FMU state restores
//! a usable instance.

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::{Fmu, W3000, logged, real_outputs, vr};
use dual_rotor_casing::fmi2::*;

/// An initialised instance in the Table 2 case (3000 rev/min, eta = -1.7) with `reals` set.
fn table2(name: &str, reals: &[(&str, f64)], steady: bool) -> Fmu {
    let f = Fmu::table2(name);
    assert_eq!(f.set_bool("solver.start_steady", steady), Fmi2Status::Ok);
    for (n, v) in reals {
        assert_eq!(f.set(n, *v), Fmi2Status::Ok, "{n}");
    }
    f.init(0.0, None);
    f
}

/// Steps of `h` from t = 0 until one is not fmi2OK (at most `n`), saving the FMU state before
/// each step in `saved`. Returns the status, the time of the refused step, and the outputs
/// (as bits) read just before it.
fn run_until_refused(
    f: &Fmu,
    h: f64,
    n: usize,
    saved: Fmi2FmuState,
) -> (Fmi2Status, f64, Vec<u64>) {
    let outputs = real_outputs();
    let mut saved = saved;
    let mut t = 0.0;
    for _ in 0..n {
        let before: Vec<u64> = f.get_all(&outputs).iter().map(|x| x.to_bits()).collect();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, Fmi2Status::Ok);
        let st = f.step(t, h);
        if st != Fmi2Status::Ok {
            return (st, t, before);
        }
        t += h;
    }
    (Fmi2Status::Ok, t, Vec::new())
}

/// After a refused step: the outputs are finite, reading them is allowed, stepping is not.
fn assert_refused_state_is_sane(f: &Fmu, t: f64, h: f64) -> f64 {
    let last = f.last_successful_time();
    assert!(
        last >= t && last < t + h,
        "last successful time {last} for a step [{t}, {})",
        t + h
    );
    let y = f.get_all(&real_outputs());
    assert!(
        y.iter().all(|x| x.is_finite()),
        "non-finite outputs after fmi2Discard"
    );
    let m = f.mark();
    assert_eq!(f.step(last, h), Fmi2Status::Error);
    assert!(logged(
        &f.since(m),
        Fmi2Status::Error,
        &["fmi2DoStep", "not allowed", "StepFailed"]
    ));
    last
}

#[test]
fn absurd_values_are_refused_when_set_with_the_range_in_the_message() {
    let cases: [(&str, f64, &[&str]); 6] = [
        (
            "rub.stiffness",
            1e12,
            &["`rub.stiffness` = 1e12", "[0, 1e10] N/m", "8e6"],
        ),
        (
            "lp.speed",
            1e5,
            &["`lp.speed` = 100000", "[0, 10000] rad/s", "95493 rev/min"],
        ),
        (
            "hp.speed",
            -1e5,
            &["`hp.speed` = -100000", "[-10000, 10000] rad/s"],
        ),
        (
            "disc[1].unbalance",
            2.0,
            &["`disc[1].unbalance` = 2", "[0, 1] kg m"],
        ),
        (
            "solver.step",
            1e-300,
            &["`solver.step` = 1e-300", "[1e-6, 0.01] s"],
        ),
        ("rub.clearance", -1e-4, &["`rub.clearance` = -1e-4", "> 0"]),
    ];
    for (name, value, needles) in cases {
        // Before initialisation, and (for inputs and tunable parameters) while stepping; after
        // each refusal fmi2Reset gives a usable instance.
        let f = Fmu::new(name);
        let refused = |when: &str| {
            let m = f.mark();
            assert_eq!(f.set(name, value), Fmi2Status::Error, "{name} {when}");
            let log = f.since(m);
            assert!(logged(&log, Fmi2Status::Error, needles), "{log:?}");
            assert_eq!(f.reset(), Fmi2Status::Ok);
            f.init(0.0, None);
        };
        refused("before initialisation");
        if name != "solver.step" {
            refused("while stepping");
        }
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    }
    // The largest accepted rub stiffness runs the Table 2 case with finite outputs with the
    // engine-scale geometry. The default geometry's rub disc is 20 times lighter (0.42 kg):
    // with k_r = 1e10 N/m its full annular rub diverges within 4 ms (at 1e-4 s and at 1e-5 s
    // steps), and the step is refused with fmi2Discard, the outputs still finite.
    let f = Fmu::table2("k1e10");
    assert_eq!(
        f.set_string("model.geometry", "engine-scale-geometry.json"),
        Fmi2Status::Ok
    );
    assert_eq!(f.set_bool("solver.start_steady", true), Fmi2Status::Ok);
    assert_eq!(f.set("rub.stiffness", 1e10), Fmi2Status::Ok);
    f.init(0.0, None);
    for k in 0..300 {
        let st = f.step(k as f64 * 1e-3, 1e-3);
        assert_eq!(st, Fmi2Status::Ok, "step {k}: {:?}", f.all());
        assert!(f.get_all(&real_outputs()).iter().all(|x| x.is_finite()));
    }
    let f = table2("k1e10 default", &[("rub.stiffness", 1e10)], true);
    let m = f.mark();
    let (st, t, _) = run_until_refused(&f, 1e-3, 300, std::ptr::null_mut());
    assert_eq!(st, Fmi2Status::Discard, "{:?}", f.since(m));
    assert!(
        logged(&f.since(m), Fmi2Status::Discard, &["diverged"]),
        "{:?}",
        f.since(m)
    );
    let last = assert_refused_state_is_sane(&f, t, 1e-3);
    eprintln!("k_r = 1e10 N/m, default geometry: refused from t = {t} s, last good {last} s");
    assert!(last < 4e-3, "diverged at {last} s, documented within 4 ms");
}

#[test]
fn an_unbalance_of_1_kg_m_is_discarded_at_the_last_good_internal_step() {
    // Communication step = internal step: the refused step leaves everything as it was.
    let f = table2("u1", &[("disc[1].unbalance", 1.0)], false);
    let start = f.save();
    let m = f.mark();
    let (st, t, before) = run_until_refused(&f, 1e-4, 1000, std::ptr::null_mut());
    assert_eq!(st, Fmi2Status::Discard);
    eprintln!("1 kg m: refused at t = {t} s");
    let log = f.since(m);
    assert!(
        logged(
            &log,
            Fmi2Status::Discard,
            &[
                "fmi2DoStep",
                "penetration",
                "`disc[1].unbalance` = 1 kg m",
                "rub.stiffness",
                "restore an FMU state",
            ]
        ),
        "{log:?}"
    );
    let last = assert_refused_state_is_sane(&f, t, 1e-4);
    assert_eq!(last, t);
    let after: Vec<u64> = f
        .get_all(&real_outputs())
        .iter()
        .map(|x| x.to_bits())
        .collect();
    assert_eq!(after, before, "outputs changed by a refused step");
    // The state saved at the start restores a usable instance; with the Table 2 unbalance it
    // goes on.
    assert_eq!(f.restore(start), Fmi2Status::Ok);
    assert_eq!(f.set("disc[1].unbalance", 1.56e-4), Fmi2Status::Ok);
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-4, 1e-4), Fmi2Status::Ok);
    }
    assert!(f.get_all(&real_outputs()).iter().all(|x| x.is_finite()));

    // Communication steps of ten internal steps: the state stays at the last good one inside.
    let f = table2("u1 coarse", &[("disc[1].unbalance", 1.0)], false);
    let (st, t, _) = run_until_refused(&f, 1e-3, 1000, std::ptr::null_mut());
    assert_eq!(st, Fmi2Status::Discard);
    let last = assert_refused_state_is_sane(&f, t, 1e-3);
    eprintln!("1 kg m, 1 ms steps: refused from t = {t} s, last successful time {last} s");
    assert!(
        last > t,
        "the first internal steps of the refused step were good"
    );
}

#[test]
fn a_runaway_without_rub_is_discarded_with_the_values_to_change() {
    let f = table2("runaway", &[("disc[1].unbalance", 1.0)], false);
    assert_eq!(f.set_bool("rub.enabled", false), Fmi2Status::Ok);
    let m = f.mark();
    let (st, t, _) = run_until_refused(&f, 1e-3, 1000, std::ptr::null_mut());
    assert_eq!(st, Fmi2Status::Discard);
    let last = assert_refused_state_is_sane(&f, t, 1e-3);
    eprintln!("1 kg m without rub: refused from t = {t} s, last successful time {last} s");
    assert!(
        logged(
            &f.since(m),
            Fmi2Status::Discard,
            &[
                "diverged",
                "`disc[1].unbalance` = 1 kg m",
                "`solver.step` = 1e-4 s",
            ]
        ),
        "{:?}",
        f.since(m)
    );
}

#[test]
fn a_failed_contact_iteration_is_discarded_and_a_saved_state_restores() {
    // A stiff, grippy, sharply regularised contact: Newton on the rub DOFs fails.
    let absurd = [
        ("rub.stiffness", 1e10),
        ("rub.friction", 2.0),
        ("rub.friction_regularisation", 1e-6),
    ];
    let f = table2("newton", &absurd, true);
    let mut saved: Fmi2FmuState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut saved) }, Fmi2Status::Ok);
    let m = f.mark();
    let (st, t, _) = run_until_refused(&f, 1e-3, 300, saved);
    assert_eq!(st, Fmi2Status::Discard);
    let message = [
        "contact iteration did not converge",
        "`rub.stiffness` = 1e10 N/m",
        "`solver.step` = 1e-4 s",
    ];
    assert!(
        logged(&f.since(m), Fmi2Status::Discard, &message),
        "{:?}",
        f.since(m)
    );
    let last = assert_refused_state_is_sane(&f, t, 1e-3);
    eprintln!("contact iteration: refused from t = {t} s, last successful time {last} s");
    // The same step again from the saved state fails the same way, and nothing worse.
    assert_eq!(f.restore(saved), Fmi2Status::Ok);
    let m = f.mark();
    assert_eq!(f.step(t, 1e-3), Fmi2Status::Discard);
    assert!(logged(&f.since(m), Fmi2Status::Discard, &message));
    assert_eq!(f.last_successful_time(), last);
    // With the paper's contact it goes on.
    assert_eq!(f.restore(saved), Fmi2Status::Ok);
    for (n, v) in [("rub.stiffness", 8e6), ("rub.friction", 0.3)] {
        assert_eq!(f.set(n, v), Fmi2Status::Ok);
    }
    for k in 0..50 {
        assert_eq!(f.step(t + k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    assert!(f.get_all(&real_outputs()).iter().all(|x| x.is_finite()));
}

#[test]
fn a_speed_ramp_out_of_range_is_discarded_where_it_leaves_the_range() {
    let f = table2("ramp", &[], false);
    let rate = 1e6;
    let st = unsafe { fmi2SetRealInputDerivatives(f.c, &vr("lp.speed"), 1, &1, &rate) };
    assert_eq!(st, Fmi2Status::Ok);
    let m = f.mark();
    let (st, t, _) = run_until_refused(&f, 1e-3, 100, std::ptr::null_mut());
    assert_eq!(st, Fmi2Status::Discard);
    let last = assert_refused_state_is_sane(&f, t, 1e-3);
    // 314 rad/s + 1e6 rad/s^2 t passes 1e4 rad/s after 9.69 ms: the internal step ending at
    // 9.7 ms is the first one refused.
    assert!((last - 9.6e-3).abs() < 1e-12, "{last}");
    assert!((f.get("lp.angle") - (W3000 * last + 0.5 * rate * last * last)).abs() < 1e-9);
    assert!(
        logged(
            &f.since(m),
            Fmi2Status::Discard,
            &[
                "`lp.speed`",
                "10000 rad/s",
                "fmi2SetRealInputDerivatives",
                "1e6 and 0 rad/s^2",
            ]
        ),
        "{:?}",
        f.since(m)
    );
}

#[test]
fn communication_steps_beyond_what_the_integrator_takes_are_errors() {
    let cases: [(f64, f64, &[&str]); 2] = [
        (
            0.0,
            1e5,
            &[
                "1e5 s",
                "1.000e9 internal steps",
                "shorter communication steps",
            ],
        ),
        (1e300, 1e-3, &["1e-3 s", "below the resolution of the time"]),
    ];
    for (start, h, needles) in cases {
        let f = Fmu::new("h");
        f.init(start, None);
        let m = f.mark();
        let t0 = std::time::Instant::now();
        assert_eq!(f.step(start, h), Fmi2Status::Error, "{h}");
        assert!(
            t0.elapsed().as_secs_f64() < 1.0,
            "refusing took {:?}",
            t0.elapsed()
        );
        let log = f.since(m);
        assert!(logged(&log, Fmi2Status::Error, needles), "{log:?}");
        assert_eq!(f.reset(), Fmi2Status::Ok);
        f.init(0.0, None);
        assert_eq!(
            f.step(0.0, 1e-13),
            Fmi2Status::Ok,
            "a step too short to integrate"
        );
    }
}

#[test]
fn a_restored_state_with_absurd_numbers_is_refused() {
    use dual_rotor_casing::fmi2::state::{self, Run};
    let f = table2("crafted", &[], true);
    assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    let s = f.save();
    let bytes: Vec<u8> = f.serialize(s).iter().map(|b| *b as u8).collect();
    let good = state::decode(&bytes).unwrap();
    // A displacement of 1e300 m, then a velocity of 1e200 m/s, in well-framed bytes. The
    // numbers are those of Simulation::snapshot: t, two angles, two speeds, u, v, a (n
    // each), 13 loads, 5 speed inputs, 3 x 4 unbalance inputs, 8 rub settings.
    let Run::Simulation(snapshot) = &good.run else {
        panic!("a state after initialisation holds the simulation")
    };
    let n = (snapshot.len() - 43) / 3;
    for (index, value, needle) in [
        (5, 1e300, "beyond 1 m"),
        (5 + n + 3, 1e200, "implausibly large"),
    ] {
        let mut crafted = good.clone();
        if let Run::Simulation(x) = &mut crafted.run {
            x[index] = value;
        }
        let b: Vec<std::ffi::c_char> = state::encode(&crafted).iter().map(|x| *x as _).collect();
        let (st, p) = f.deserialize(&b);
        assert_eq!(st, Fmi2Status::Ok, "the framing is valid");
        let m = f.mark();
        assert_eq!(f.restore(p), Fmi2Status::Error);
        assert!(
            logged(&f.since(m), Fmi2Status::Error, &["fmi2SetFMUstate", needle]),
            "{:?}",
            f.since(m)
        );
        assert_eq!(
            f.restore(s),
            Fmi2Status::Ok,
            "a good state recovers from the error"
        );
        assert!(f.get_all(&real_outputs()).iter().all(|x| x.is_finite()));
    }
}
