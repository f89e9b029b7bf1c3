//! Eight instances stepping at once on eight threads give bit-identical results to the same
//! eight runs done one after another: the FMU keeps no global mutable state.

use std::sync::Barrier;

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::fmi2SetRealInputDerivatives;
use dual_rotor_casing::fmi2::harness::{Fmu, W3000, vr};

/// Communication steps per run (of 1e-3 s, ten internal steps each).
const STEPS: usize = 300;

const RECORDED: [&str; 6] = [
    "disc[1].ux",
    "disc[1].uy",
    "rub.normal_force",
    "lp.rub_torque",
    "casing.node[2].ax",
    "hp.node[3].rz",
];

/// The eight runs: (name, real settings, boolean settings, LP speed ramp in rad/s^2).
type Case = (
    &'static str,
    Vec<(&'static str, f64)>,
    Vec<(&'static str, bool)>,
    f64,
);

fn cases() -> Vec<Case> {
    let table2 = |extra: &[(&'static str, f64)]| {
        let mut v = vec![("lp.speed", W3000), ("hp.speed", -1.7 * W3000)];
        v.extend_from_slice(extra);
        v
    };
    let steady = vec![("solver.start_steady", true)];
    vec![
        // The paper's Table 2 case (3000 rev/min, eta = -1.7): it rubs.
        ("table2", table2(&[]), steady.clone(), 0.0),
        (
            "table2 without rub",
            table2(&[]),
            vec![("solver.start_steady", true), ("rub.enabled", false)],
            0.0,
        ),
        (
            "table2 mu 0.2",
            table2(&[("rub.friction", 0.2)]),
            steady.clone(),
            0.0,
        ),
        (
            "table2 double unbalance",
            table2(&[("disc[1].unbalance", 3.12e-4)]),
            steady.clone(),
            0.0,
        ),
        (
            "co-rotation",
            vec![("lp.speed", W3000), ("hp.speed", 1.7 * W3000)],
            steady,
            0.0,
        ),
        (
            "half speed from rest",
            vec![("lp.speed", 0.5 * W3000), ("hp.speed", -0.85 * W3000)],
            vec![],
            0.0,
        ),
        (
            "stiffer rub",
            table2(&[("rub.stiffness", 2e7), ("rub.clearance", 8e-5)]),
            vec![],
            0.0,
        ),
        ("run-up", vec![], vec![], W3000 / 0.3),
    ]
}

/// One run: instantiate, set, initialise, step; every recorded output after every step, as bits.
fn run(case: &Case, start: Option<&Barrier>) -> Vec<u64> {
    let (name, reals, bools, ramp) = case;
    let f = Fmu::new(name);
    for (n, v) in reals {
        assert_eq!(f.set(n, *v), Fmi2Status::Ok, "{name}: {n}");
    }
    for (n, v) in bools {
        assert_eq!(f.set_bool(n, *v), Fmi2Status::Ok, "{name}: {n}");
    }
    if *ramp != 0.0 {
        let st = unsafe { fmi2SetRealInputDerivatives(f.c, &vr("lp.speed"), 1, &1, ramp) };
        assert_eq!(st, Fmi2Status::Ok);
    }
    f.init(0.0, None);
    let vrs: Vec<u32> = RECORDED.iter().map(|n| vr(n)).collect();
    if let Some(b) = start {
        b.wait();
    }
    let mut out = Vec::with_capacity(STEPS * vrs.len());
    for k in 0..STEPS {
        assert_eq!(
            f.step(k as f64 * 1e-3, 1e-3),
            Fmi2Status::Ok,
            "{name} step {k}"
        );
        out.extend(f.get_all(&vrs).iter().map(|x| x.to_bits()));
    }
    out
}

#[test]
fn eight_threads_match_eight_runs_in_sequence_bit_for_bit() {
    let cases = cases();
    assert_eq!(cases.len(), 8);
    let t0 = std::time::Instant::now();
    let sequential: Vec<Vec<u64>> = cases.iter().map(|c| run(c, None)).collect();
    let t_seq = t0.elapsed();
    let barrier = Barrier::new(cases.len());
    let t0 = std::time::Instant::now();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = cases
            .iter()
            .map(|c| s.spawn(|| run(c, Some(&barrier))))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let t_par = t0.elapsed();
    eprintln!("8 runs of {STEPS} steps: in sequence {t_seq:?}, on 8 threads {t_par:?}");
    for (c, (a, b)) in cases.iter().zip(sequential.iter().zip(&parallel)) {
        assert_eq!(a.len(), STEPS * RECORDED.len());
        let first = a.iter().zip(b).position(|(x, y)| x != y);
        assert!(
            first.is_none(),
            "{}: first difference at value {first:?}",
            c.0
        );
    }
    // The runs are really different, and the rub cases really rub.
    for i in 0..cases.len() {
        for j in 0..i {
            assert_ne!(
                sequential[i], sequential[j],
                "{} = {}",
                cases[i].0, cases[j].0
            );
        }
    }
    let peak_normal_force = |r: &[u64]| {
        r.chunks(RECORDED.len())
            .map(|row| f64::from_bits(row[2]))
            .fold(0.0, f64::max)
    };
    for (i, c) in cases.iter().enumerate() {
        let peak = peak_normal_force(&sequential[i]);
        eprintln!("{}: peak normal force {peak:.2} N", c.0);
        if c.0.starts_with("table2") && c.0 != "table2 without rub" {
            assert!(peak > 1.0, "{}: no rub ({peak} N)", c.0);
        }
    }
    assert_eq!(peak_normal_force(&sequential[1]), 0.0);
}
