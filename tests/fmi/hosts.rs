//! What foreign hosts do that the other tests did not: a last step that repeated addition of
//! the step size leaves 1e-13 s long, inputs set again to their unchanged values before every
//! step, and outputs read right after an FMU state was restored. Each runs into the rub
//! (first contact at about 0.025 s from rest in the Table 2 case).

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::{Fmu, output_names, real_outputs, vr};
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars::{self, Causality, Type, Variability};

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// The names of the outputs whose bits differ between two readings of every Real output.
fn differing(a: &[f64], b: &[f64]) -> Vec<String> {
    output_names()
        .into_iter()
        .zip(a.iter().zip(b))
        .filter(|(_, (x, y))| x.to_bits() != y.to_bits())
        .map(|(n, (x, y))| format!("{n}: {x:e} vs {y:e}"))
        .collect()
}

/// `steps` steps of `h` from 0, the time summed by repeated addition as a host does; returns
/// the time reached.
fn run(f: &Fmu, h: f64, steps: usize) -> f64 {
    let mut t = 0.0;
    for _ in 0..steps {
        assert_eq!(f.step(t, h), Fmi2Status::Ok, "at {t}: {:?}", f.all());
        t += h;
    }
    t
}

#[test]
fn a_last_step_of_9_4e_14_s_after_summed_steps_lands_on_the_stop_time() {
    // OMSimulator's pattern on the DefaultExperiment: 10 000 steps of 1e-4 s, the time summed
    // step by step, then a last step to the stop time.
    let f = Fmu::table2("omsimulator");
    f.init(0.0, Some(1.0));
    let t = run(&f, 1e-4, 10_000);
    let h = 1.0 - t;
    assert!((9e-14..1e-13).contains(&h), "the last step is {h:e} s");
    assert!(f.get_bool("rub.contact"), "the run rubs at the stop time");
    let outputs = real_outputs();
    let before = f.get_all(&outputs);
    assert_eq!(f.step(t, h), Fmi2Status::Ok, "{:?}", f.all());
    assert_eq!(f.last_successful_time(), 1.0);
    // The state is held: every output but the spool angles is unchanged, bit for bit, and the
    // angles turned by the spool speeds over the step (to the rounding of the angle).
    let after = f.get_all(&outputs);
    let names = output_names();
    for ((name, b), a) in names.iter().zip(&before).zip(&after) {
        match name.as_str() {
            "lp.angle" | "hp.angle" => {
                let w = f.get(&name.replace("angle", "speed"));
                let ulp = f64::EPSILON * b.abs();
                assert!(((a - b) - w * h).abs() <= 2.0 * ulp, "{name}: {a} - {b}");
            }
            _ => assert_eq!(a.to_bits(), b.to_bits(), "{name}: {a:e} vs {b:e}"),
        }
    }
    // A step past the stop time is still refused.
    assert_eq!(f.step(1.0, 1e-4), Fmi2Status::Error);
}

#[test]
fn the_run_continues_after_a_step_too_short_to_integrate() {
    // From the state OMSimulator's last step starts in, 20 steps of 1e-4 s after the 9.4e-14 s
    // step against 20 steps without it: the same trajectory, 9.4e-14 s later, so each output
    // within omega H of its range over the window, for the fastest oscillation the internal
    // step resolves, omega = pi / solver.step (2.9e-9; measured: 6.1e-10, casing.node[1].ay;
    // 3e-11 at the 53.0 Hz whirl).
    let f = Fmu::table2("continues");
    f.init(0.0, None);
    let t = run(&f, 1e-4, 10_000);
    let h = 1.0 - t;
    let mut s = f.save();
    let outputs = real_outputs();
    let window = |f: &Fmu, mut t: f64| {
        let mut rows = Vec::new();
        for _ in 0..20 {
            assert_eq!(f.step(t, 1e-4), Fmi2Status::Ok, "at {t}: {:?}", f.all());
            t += 1e-4;
            rows.push(f.get_all(&outputs));
        }
        assert!(f.get_bool("rub.contact"), "the window rubs");
        rows
    };
    assert_eq!(f.step(t, h), Fmi2Status::Ok);
    assert_eq!(f.last_successful_time(), 1.0);
    let with = window(&f, 1.0);
    assert_eq!(f.restore(s), Fmi2Status::Ok);
    let without = window(&f, t);
    for (j, name) in output_names().iter().enumerate() {
        let range = without
            .iter()
            .map(|r| r[j].abs())
            .fold(f64::MIN_POSITIVE, f64::max);
        let err = with
            .iter()
            .zip(&without)
            .map(|(a, b)| (a[j] - b[j]).abs())
            .fold(0.0, f64::max);
        let omega = std::f64::consts::PI / 1e-4;
        assert!(err <= omega * h * range, "{name}: {err:e} of {range:e}");
    }
    assert_eq!(f.free_state(&mut s), Fmi2Status::Ok);
}

#[test]
fn steps_that_are_not_positive_are_still_refused() {
    for h in [0.0, -1e-14, f64::NAN, f64::NEG_INFINITY] {
        let f = Fmu::table2("not positive");
        f.init(0.0, None);
        assert_eq!(f.step(0.0, h), Fmi2Status::Error, "{h}");
    }
}

/// Every input and tunable parameter (Real or Boolean) by value reference.
fn settable() -> (Vec<u32>, Vec<u32>) {
    let specs = vars::variables();
    let is = |s: &&vars::VarSpec| {
        s.causality == Causality::Input
            || (s.causality == Causality::Parameter && s.variability == Variability::Tunable)
    };
    let of = |ty: Type| -> Vec<u32> {
        specs
            .iter()
            .filter(is)
            .filter(|s| s.ty == ty)
            .map(|s| s.vr)
            .collect()
    };
    (of(Type::Real), of(Type::Boolean))
}

/// Set every input and tunable parameter again to the value it reads back, except an input
/// given a derivative: that one's derivative again (a value set holds an input, it stops its
/// ramp).
fn set_again(f: &Fmu, rates: &[(u32, f64)]) {
    let (mut reals, booleans) = settable();
    reals.retain(|v| rates.iter().all(|r| r.0 != *v));
    let values = f.get_all(&reals);
    let mut flags = vec![0; booleans.len()];
    unsafe {
        assert_eq!(
            fmi2GetBoolean(f.c, booleans.as_ptr(), booleans.len(), flags.as_mut_ptr()),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmi2SetReal(f.c, reals.as_ptr(), reals.len(), values.as_ptr()),
            Fmi2Status::Ok,
            "{:?}",
            f.all()
        );
        assert_eq!(
            fmi2SetBoolean(f.c, booleans.as_ptr(), booleans.len(), flags.as_ptr()),
            Fmi2Status::Ok
        );
        for &(v, rate) in rates {
            assert_eq!(
                fmi2SetRealInputDerivatives(f.c, &v, 1, &1, &rate),
                Fmi2Status::Ok
            );
        }
    }
}

#[test]
fn re_setting_unchanged_inputs_before_every_step_changes_no_output_bit() {
    // Held inputs (the Table 2 case), then the LP speed ramping at 50 rad/s^2 with its
    // derivative given again before every step too.
    for rates in [vec![], vec![(vr("lp.speed"), 50.0)]] {
        let once = Fmu::table2("once");
        let every = Fmu::table2("every");
        let outputs = real_outputs();
        for f in [&once, &every] {
            f.init(0.0, None);
            for &(v, rate) in &rates {
                let st = unsafe { fmi2SetRealInputDerivatives(f.c, &v, 1, &1, &rate) };
                assert_eq!(st, Fmi2Status::Ok);
            }
        }
        let mut contact = false;
        for k in 0..60 {
            let t = k as f64 * 1e-3;
            set_again(&every, &rates);
            assert_eq!(once.step(t, 1e-3), Fmi2Status::Ok);
            assert_eq!(every.step(t, 1e-3), Fmi2Status::Ok);
            let (a, b) = (once.get_all(&outputs), every.get_all(&outputs));
            assert!(
                bits(&a) == bits(&b),
                "at {t} s, rates {rates:?}: {:?}",
                differing(&a, &b)
            );
            contact |= once.get_bool("rub.contact");
        }
        assert!(contact, "the run rubs");
    }
}

#[test]
fn outputs_right_after_a_restored_state_equal_those_when_it_was_taken() {
    let f = Fmu::table2("restore");
    f.init(0.0, None);
    // On to the first 1 ms instant in contact after 50 ms (the rub is intermittent then).
    let mut t = run(&f, 1e-3, 50);
    while !f.get_bool("rub.contact") && t < 0.3 {
        assert_eq!(f.step(t, 1e-3), Fmi2Status::Ok, "at {t}: {:?}", f.all());
        t += 1e-3;
    }
    assert!(f.get_bool("rub.contact"), "the state is in contact");
    let outputs = real_outputs();
    let taken = f.get_all(&outputs);
    let mut s = f.save();
    let bytes = f.serialize(s);
    run_on(&f, t, 10);
    assert_eq!(f.restore(s), Fmi2Status::Ok);
    let restored = f.get_all(&outputs);
    assert!(
        bits(&restored) == bits(&taken),
        "fmi2SetFMUstate: {:?}",
        differing(&restored, &taken)
    );
    assert!(f.get_bool("rub.contact"));
    // Deserialized into a new instance.
    let g = Fmu::new("deserialized");
    let (st, mut s2) = g.deserialize(&bytes);
    assert_eq!(st, Fmi2Status::Ok, "{:?}", g.all());
    assert_eq!(g.restore(s2), Fmi2Status::Ok, "{:?}", g.all());
    let there = g.get_all(&outputs);
    assert!(
        bits(&there) == bits(&taken),
        "fmi2DeSerializeFMUstate: {:?}",
        differing(&there, &taken)
    );
    assert!(g.get_bool("rub.contact"));
    // And both continue as the run did.
    run_on(&f, t, 10);
    run_on(&g, t, 10);
    let (a, b) = (f.get_all(&outputs), g.get_all(&outputs));
    assert!(bits(&a) == bits(&b), "{:?}", differing(&a, &b));
    assert_eq!(f.free_state(&mut s), Fmi2Status::Ok);
    assert_eq!(g.free_state(&mut s2), Fmi2Status::Ok);
}

/// `n` steps of 1 ms from `t`.
fn run_on(f: &Fmu, t: f64, n: usize) {
    for k in 0..n {
        let tc = t + k as f64 * 1e-3;
        assert_eq!(f.step(tc, 1e-3), Fmi2Status::Ok, "{:?}", f.all());
    }
}
