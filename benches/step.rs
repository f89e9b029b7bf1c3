//! Cost of the time stepping at the Table 2 case (LP 3000 rev/min, HP = -1.7 x LP, default
//! parameters and default internal step `solver.step`):
//! - `step/no_contact`: one internal step with the rub law disabled, after a warm-up;
//! - `step/in_contact`: one internal step with the rub law, from a state in contact found after
//!   a warm-up from the steady start, saved and restored before each step outside the timing;
//! - `one_second/rub`: one second of simulated time with the rub law, as 1000 communication
//!   steps of 1e-3 s from rest; `one_second/rub_uncoupled` the same without the unbalance
//!   coupling (`model.unbalance_coupling` false).

use std::cell::RefCell;
use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, SamplingMode, criterion_group, criterion_main};
use dual_rotor_casing::model::{Dof, Geometry, Structure};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

/// LP speed of the Table 2 case: 3000 rev/min in rad/s.
const LP_SPEED: f64 = 3000.0 * std::f64::consts::PI / 30.0;
/// HP / LP speed ratio of the Table 2 case.
const ETA: f64 = -1.7;
/// Communication step (s) of the one-second benchmark.
const COMM_STEP: f64 = 1e-3;
/// Simulated time (s) before a step is measured or a contact state is searched for.
const WARM_UP: f64 = 0.1;
/// Longest simulated time (s) searched for a state in contact.
const CONTACT_SEARCH: f64 = 2.0;
/// Consecutive internal steps in contact before the state is saved (inside a contact arc,
/// not at its onset).
const CONTACT_STEPS: usize = 3;

fn simulation(rub: bool, steady: bool) -> Simulation {
    simulation_with(rub, steady, true)
}

fn simulation_with(rub: bool, steady: bool, coupled: bool) -> Simulation {
    let mut config = SimConfig::new(Geometry::default_model());
    config.rub_enabled = rub;
    config.unbalance_coupling = coupled;
    config.start_steady = steady;
    let inputs = InputValues::from_geometry(&config.geometry, [LP_SPEED, ETA * LP_SPEED]);
    Simulation::new(config, 0.0, inputs).expect("Table 2 case builds")
}

fn step_no_contact(c: &mut Criterion) {
    let mut sim = simulation(false, false);
    let step = sim.config().step;
    sim.advance(WARM_UP).expect("warm-up");
    c.bench_function("step/no_contact", |b| {
        b.iter(|| {
            sim.advance(step).expect("step");
            black_box(sim.node_value(Structure::Lp, 0, Dof::Ux, 0))
        })
    });
    assert!(!sim.rub_state().in_contact, "rub disabled, no contact");
}

/// Step from the steady start past the warm-up, then until the rub has been in contact for
/// `CONTACT_STEPS` internal steps in a row; returns the saved state.
fn contact_state(sim: &mut Simulation) -> Vec<f64> {
    let step = sim.config().step;
    sim.advance(WARM_UP).expect("warm-up");
    let mut run = 0;
    while run < CONTACT_STEPS {
        let t = sim.time();
        assert!(
            t < CONTACT_SEARCH,
            "no contact within {CONTACT_SEARCH} s of the steady start"
        );
        sim.advance(step).expect("warm-up step");
        run = if sim.rub_state().in_contact {
            run + 1
        } else {
            0
        };
    }
    sim.snapshot()
}

fn step_in_contact(c: &mut Criterion) {
    let mut sim = simulation(true, true);
    let step = sim.config().step;
    let saved = contact_state(&mut sim);
    let t0 = sim.time();
    let normal_before = sim.rub_state().normal_force;
    // The measured step: does it end in contact?
    sim.advance(step).expect("step in contact");
    let after = *sim.rub_state();
    println!(
        "step/in_contact: state saved at t = {t0:.4} s (normal force {normal_before:.3} N); \
         the measured step ends {} (normal force {:.3} N, penetration {:.3e} m)",
        if after.in_contact {
            "in contact"
        } else {
            "OUT of contact"
        },
        after.normal_force,
        after.penetration,
    );
    let sim = RefCell::new(sim);
    c.bench_function("step/in_contact", |b| {
        b.iter_batched(
            || {
                sim.borrow_mut()
                    .restore(&saved)
                    .expect("restore the saved state")
            },
            |()| {
                let mut s = sim.borrow_mut();
                s.advance(step).expect("step in contact");
                black_box(s.rub_state().normal_force)
            },
            BatchSize::PerIteration,
        )
    });
    let s = sim.borrow();
    assert_eq!(
        s.rub_state().in_contact,
        after.in_contact,
        "same step each time"
    );
}

fn one_second(c: &mut Criterion) {
    let comm_points = (1.0 / COMM_STEP).round() as usize;
    let mut group = c.benchmark_group("one_second");
    group
        .sampling_mode(SamplingMode::Flat)
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    // With the unbalance coupling (the default) and without it, in one run.
    for (name, coupled) in [("rub", true), ("rub_uncoupled", false)] {
        group.bench_function(name, |b| {
            b.iter_batched(
                || simulation_with(true, false, coupled),
                |mut sim| {
                    for _ in 0..comm_points {
                        sim.advance(COMM_STEP).expect("communication step");
                    }
                    // Returned, so that dropping it is not timed.
                    sim
                },
                BatchSize::PerIteration,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, step_no_contact, step_in_contact, one_second);
criterion_main!(benches);
