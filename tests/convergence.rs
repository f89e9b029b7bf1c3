//! The integrator's order of convergence in `solver.step`, observed by Richardson's rule: for
//! steps h, h/2 and h/4 of a second-order method the differences `x_h - x_{h/2}` and
//! `x_{h/2} - x_{h/4}` (here the largest over the samples of a trajectory, every 1e-4 s) shrink
//! by `2^p` with p = 2. HHT-alpha is second order for any alpha in [-1/3, 0] (Hilber, Hughes
//! and Taylor 1977); the nonlinear elements, solved implicitly at the end of each step, must
//! keep it so.
//!
//! - Lateral motion (rub and coupling off), the twist the unbalance coupling drives (rub off),
//!   and the full default case (rub and coupling on) before its first contact, at the default
//!   step and below: 1e-4, 5e-5 and 2.5e-5 s.
//! - The twist at fine steps, 1e-5 down to 1.25e-6 s, where references are computed: two
//!   observed orders, one over 1e-5 .. 2.5e-6 s and one over 5e-6 .. 1.25e-6 s; and disc 1's
//!   mean unbalance torque, the same at 17 and at 19 internal steps per 1e-4 s.
//!
//! Each case starts from rest at the Table 2 speeds (LP 3000 rev/min, HP -1.7 x LP) with the
//! paper's unbalance, so that the start transient excites every mode the step must resolve.

use std::f64::consts::PI;

use dual_rotor_casing::model::{Dof, Geometry};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

/// The Table 2 speeds (rad/s).
const LP: f64 = 3000.0 * PI / 30.0;
const HP: f64 = -1.7 * LP;
/// Communication step: a multiple of every step tried.
const COMM: f64 = 1e-4;
/// Largest distance of an observed order from 2.
const ORDER_TOLERANCE: f64 = 0.1;

#[derive(Clone, Copy, Debug)]
enum Reading {
    /// Disc 1's lateral displacement ux (m).
    Ux,
    /// Disc 1's torsional twist rz (rad).
    Twist,
}

/// The samples of `reading` every [`COMM`] over `seconds` from rest, with internal step `step`;
/// also whether the rub was in contact at any sample.
fn trajectory(
    rub: bool,
    coupling: bool,
    step: f64,
    seconds: f64,
    reading: Reading,
) -> (Vec<f64>, bool) {
    let mut cfg = SimConfig::new(Geometry::default_model());
    cfg.rub_enabled = rub;
    cfg.unbalance_coupling = coupling;
    cfg.start_steady = false;
    cfg.step = step;
    let inputs = InputValues::from_geometry(&cfg.geometry, [LP, HP]);
    let mut s = Simulation::new(cfg, 0.0, inputs).expect("the simulation builds");
    let d = s.model().discs[0].clone();
    let dof = match reading {
        Reading::Ux => Dof::Ux,
        Reading::Twist => Dof::Rz,
    };
    let n = (seconds / COMM).round() as usize;
    let mut out = Vec::with_capacity(n);
    let mut contact = false;
    for _ in 0..n {
        s.advance(COMM).expect("the step succeeds");
        contact |= s.rub_state().in_contact;
        out.push(s.node_value(d.structure, d.node, dof, 0));
    }
    (out, contact)
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

/// The observed orders over each three successive steps of `steps` (each half the one before),
/// after checking that none of the runs touched the casing.
fn orders(rub: bool, coupling: bool, steps: &[f64], seconds: f64, reading: Reading) -> Vec<f64> {
    let runs: Vec<Vec<f64>> = steps
        .iter()
        .map(|&h| {
            let (x, contact) = trajectory(rub, coupling, h, seconds, reading);
            assert!(
                !contact,
                "step {h:e}: the window must end before the first contact"
            );
            x
        })
        .collect();
    let diffs: Vec<f64> = runs
        .windows(2)
        .map(|w| largest_difference(&w[0], &w[1]))
        .collect();
    let amplitude = runs[runs.len() - 1]
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    diffs
        .windows(2)
        .zip(steps)
        .map(|(d, h)| {
            let p = (d[0] / d[1]).log2();
            eprintln!(
                "{reading:?} (rub {rub}, coupling {coupling}): steps {h:e}, {:e}, {:e}: \
                 differences {:.3e}, {:.3e} (of {amplitude:.3e}), order {p:.3}",
                h / 2.0,
                h / 4.0,
                d[0],
                d[1]
            );
            p
        })
        .collect()
}

fn assert_second_order(what: &str, orders: &[f64]) {
    for p in orders {
        assert!(
            (p - 2.0).abs() <= ORDER_TOLERANCE,
            "{what}: observed order {p:.3}, not 2 within {ORDER_TOLERANCE} (all: {orders:.3?})"
        );
    }
}

const DEFAULT_STEPS: [f64; 3] = [1e-4, 5e-5, 2.5e-5];

#[test]
fn the_lateral_motion_converges_with_order_two() {
    let p = orders(false, false, &DEFAULT_STEPS, 0.1, Reading::Ux);
    assert_second_order("disc-1 ux, rub and coupling off", &p);
}

#[test]
fn the_twist_converges_with_order_two() {
    let p = orders(false, true, &DEFAULT_STEPS, 0.1, Reading::Twist);
    assert_second_order("disc-1 twist, coupling on, rub off", &p);
}

#[test]
fn with_rub_the_motion_before_the_first_contact_converges_with_order_two() {
    let p = orders(true, true, &DEFAULT_STEPS, 0.015, Reading::Ux);
    assert_second_order("disc-1 ux, rub and coupling on, before contact", &p);
}

/// Fine steps, where a reference run is made: the twist converges as h^2 from 1e-5 to
/// 1.25e-6 s. From 19 internal steps per 1e-4 s on, the Newton iteration once accepted its
/// start unchanged, the last step's forces: the unbalance torque carried a one-step lag, a bias
/// proportional to h, and the observed orders here were 1.03 and 0.97.
#[test]
fn the_twist_converges_as_h_squared_at_fine_steps() {
    let p = orders(
        false,
        true,
        &[1e-5, 5e-6, 2.5e-6, 1.25e-6],
        0.02,
        Reading::Twist,
    );
    assert_second_order("disc-1 twist at fine steps", &p);
}

/// Disc 1's mean unbalance torque over 10 ms of the Table 2 case from its linear steady state
/// (rub off) with `step`.
fn mean_unbalance_torque(step: f64) -> f64 {
    let mut cfg = SimConfig::new(Geometry::default_model());
    cfg.rub_enabled = false;
    cfg.start_steady = true;
    cfg.step = step;
    let inputs = InputValues::from_geometry(&cfg.geometry, [LP, HP]);
    let mut s = Simulation::new(cfg, 0.0, inputs).expect("the simulation builds");
    s.advance(0.01).expect("the step succeeds");
    let n = 100;
    (0..n)
        .map(|_| {
            s.advance(COMM).expect("the step succeeds");
            s.unbalance_torque(0)
        })
        .sum::<f64>()
        / n as f64
}

/// 6e-6 and 5.5e-6 s, 17 and 19 internal steps per 1e-4 s: the mean unbalance torques agree
/// within 1e-7 N m, where the one-step lag at 19 internal steps shifted it by 8e-6 N m (a bias
/// of U^2-order proportional to the step).
#[test]
fn the_unbalance_torque_has_no_bias_at_fine_steps() {
    let (coarse, fine) = (mean_unbalance_torque(6e-6), mean_unbalance_torque(5.5e-6));
    eprintln!("mean T_z of disc 1: {coarse:.9e} N m at 6e-6 s, {fine:.9e} N m at 5.5e-6 s");
    assert!(
        (coarse - fine).abs() <= 1e-7,
        "mean T_z of disc 1: {coarse:.9e} N m at 6e-6 s, {fine:.9e} N m at 5.5e-6 s"
    );
}
