//! The simulation core directly: speed ramps with lagged gyroscopic correction against
//! refactorising at every step; sub-steps that land exactly on the communication points.

use dual_rotor_casing::model::{Dof, Geometry, Structure};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

fn run_up(refactor_relative: f64) -> Vec<f64> {
    let mut cfg = SimConfig::new(Geometry::default_model());
    cfg.refactor_relative = refactor_relative;
    // 0 -> 3000 rev/min in 0.3 s, HP at -1.7 x LP.
    let rate = 3000.0 * std::f64::consts::PI / 30.0 / 0.3;
    let mut inputs = InputValues::from_geometry(&cfg.geometry, [0.0, 0.0]);
    inputs.speed_rate = [rate, -1.7 * rate];
    let mut s = Simulation::new(cfg, 0.0, inputs).unwrap();
    let mut out = Vec::new();
    for _ in 0..300 {
        s.advance(1e-3).unwrap();
        out.push(s.node_value(Structure::Lp, 0, Dof::Ux, 0));
    }
    assert!((s.inputs().speed[0] - rate * 0.3).abs() < 1e-9);
    out
}

#[test]
fn ramp_with_lagged_gyroscopics_matches_refactorising_every_step() {
    let exact = run_up(0.0);
    let default = run_up(dual_rotor_casing::sim::REFACTOR_RELATIVE);
    let amp = exact.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let diff = exact
        .iter()
        .zip(&default)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    // The correction's error is about (dOmega/Omega)(omega h)^2/2 of the gyroscopic force;
    // 1e-3 of the amplitude leaves a wide margin.
    assert!(amp > 1e-6);
    assert!(
        diff < 1e-3 * amp,
        "max difference {diff} against amplitude {amp}"
    );
}

#[test]
fn sub_steps_land_on_the_communication_points() {
    let g = Geometry::default_model();
    let inputs = InputValues::from_geometry(&g, [100.0, 170.0]);
    let mut s = Simulation::new(SimConfig::new(g), 0.25, inputs).unwrap();
    let mut t = 0.25;
    for h in [3.3e-4, 1e-5, 7.77e-4, 1e-4, 2.5e-3] {
        s.advance(h).unwrap();
        t += h;
        assert_eq!(s.time(), t);
    }
}

#[test]
fn a_speed_set_at_a_communication_point_holds_over_the_step() {
    // FMI 2.0 holds an input constant over a step: after a jump from w to 2w at t = 0.1 s the
    // spool angle grows by exactly 2w per second from then on.
    let w = 314.159;
    let g = Geometry::default_model();
    let inputs = InputValues::from_geometry(&g, [w, -1.7 * w]);
    let mut s = Simulation::new(SimConfig::new(g), 0.0, inputs).unwrap();
    for _ in 0..100 {
        s.advance(1e-3).unwrap();
    }
    let phi = [s.angle(Structure::Lp), s.angle(Structure::Hp)];
    s.set_speed(Structure::Lp, 2.0 * w).unwrap();
    s.set_speed(Structure::Hp, -3.4 * w).unwrap();
    s.advance(1e-3).unwrap();
    assert!((s.angle(Structure::Lp) - phi[0] - 2.0 * w * 1e-3).abs() < 1e-12);
    assert!((s.angle(Structure::Hp) - phi[1] + 3.4 * w * 1e-3).abs() < 1e-12);
}

#[test]
fn message_times_hide_binary_rounding() {
    use dual_rotor_casing::sim::time;
    assert_eq!(time(0.6384000000000004), "0.6384");
    assert_eq!(time(9.999999999998899e-5), "0.0001");
    assert_eq!(time(3599.9999), "3599.9999");
    assert_eq!(time(0.0), "0");
    assert_eq!(time(1e-12), "1e-12");
    assert_eq!(time(2.5e9), "2.5e9");
}

/// A snapshot restored into a simulation built at other speeds (within the refactorisation
/// threshold, so that its cached effective matrix would otherwise stand) continues bit for bit:
/// the snapshot carries which speeds the cached factorisations were made for.
#[test]
fn a_restored_snapshot_continues_bit_for_bit_whatever_the_cache_held() {
    let g = Geometry::default_model();
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    let build = |lp: f64| {
        let mut cfg = SimConfig::new(g.clone());
        cfg.start_steady = true;
        Simulation::new(cfg, 0.0, InputValues::from_geometry(&g, [lp, -1.7 * lp])).unwrap()
    };
    let trace = |s: &mut Simulation| {
        let mut out = Vec::new();
        for _ in 0..50 {
            s.advance(1e-3).unwrap();
            out.push(s.node_value(Structure::Lp, 0, Dof::Ux, 0).to_bits());
            out.push(s.node_value(Structure::Hp, 0, Dof::Rz, 0).to_bits());
        }
        out
    };
    let mut a = build(w);
    a.advance(0.1).unwrap();
    let saved = a.snapshot();
    let want = trace(&mut a);
    let mut b = build(1.01 * w);
    b.restore(&saved).unwrap();
    assert_eq!(trace(&mut b), want);
}
