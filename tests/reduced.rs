//! The reduced-order option (`solver.modes`, [`dual_rotor_casing::model::reduced`]) against the
//! full model on the default geometry: the Table 2 case's rub and spectrum lines, the Campbell
//! frequencies below 200 Hz, a run-up through the first critical speed, and FMU-state
//! snapshots.

mod common;

use std::f64::consts::PI;

use dual_rotor_casing::analysis::modal::OVERDAMPED;
use dual_rotor_casing::model::reduced::{boundary_dofs, reduce};
use dual_rotor_casing::model::{Dof, Geometry, Model, ModelOptions};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};
use faer::Mat;

/// The number of fixed-interface modes the documentation recommends for the default geometry.
const MODES: usize = 24;

/// The accuracy of MODES modes that the README and `solver.modes`'s description state, each the
/// largest error these tests print on the default geometry, rounded up to the stated figure
/// (measured: 1.20e-4 for the 2f1-f2 line, 3.66e-5 for the 196.5 Hz mode at 3000 rev/min,
/// 4.75e-6 without rub): the Table 2 case's RMS normal force and disc-1 lines within 0.015 %,
/// the frequencies below 200 Hz within 0.004 %, the run-up's peak whirl within 0.0005 %.
const TABLE2_WITHIN: f64 = 1.5e-4;
const CAMPBELL_WITHIN: f64 = 4e-5;
const RUN_UP_WITHIN: f64 = 5e-6;

/// LP speed of the Table 2 case (rad/s) and the speed ratio.
const LP: f64 = 3000.0 * PI / 30.0;
const ETA: f64 = -1.7;
/// Communication step (s): the sampling of the spectra.
const DT: f64 = 1e-3;

fn config(modes: usize) -> SimConfig {
    let mut c = SimConfig::new(Geometry::default_model());
    c.modes = modes;
    c
}

fn sim(cfg: SimConfig, speeds: [f64; 2]) -> Simulation {
    let inputs = InputValues::from_geometry(&cfg.geometry, speeds);
    Simulation::new(cfg, 0.0, inputs).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Amplitude of x (sampled every DT) at f Hz, Hann-windowed (the lines sit on bins of the
/// 1 s window).
fn amplitude(x: &[f64], f: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let (mut re, mut im, mut ws) = (0.0, 0.0, 0.0);
    for (i, &xi) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos();
        let ph = 2.0 * PI * f * DT * i as f64;
        re += (xi - mean) * w * ph.cos();
        im -= (xi - mean) * w * ph.sin();
        ws += w;
    }
    2.0 * (re * re + im * im).sqrt() / ws
}

/// The Table 2 case (coupled, with rub) from the linear steady start: RMS normal force over
/// the last second of 2 s and the disc-1 ux line amplitudes at f1, f2, f2-f1, 2f1-f2, f1+f2.
fn table2(modes: usize) -> (f64, [f64; 5]) {
    let mut cfg = config(modes);
    cfg.start_steady = true;
    let mut s = sim(cfg, [LP, ETA * LP]);
    let d = s.model().discs[0].clone();
    let (mut x, mut fn2) = (Vec::new(), 0.0);
    for k in 1..=2000 {
        s.advance(DT).unwrap();
        if k > 1000 {
            x.push(s.node_value(d.structure, d.node, Dof::Ux, 0));
            fn2 += s.rub_state().normal_force.powi(2);
        }
    }
    let (f1, f2) = (LP / (2.0 * PI), (ETA * LP / (2.0 * PI)).abs());
    let lines = [f1, f2, f2 - f1, 2.0 * f1 - f2, f1 + f2].map(|f| amplitude(&x, f));
    ((fn2 / 1000.0).sqrt(), lines)
}

const LINES: [&str; 5] = ["f1", "f2", "f2-f1", "2f1-f2", "f1+f2"];

#[test]
fn table2_case_within_the_documented_0_015_percent_of_the_full_model() {
    let (rms0, lines0) = table2(0);
    let (rms, lines) = table2(MODES);
    assert!(
        rms0 > 100.0,
        "the Table 2 case rubs: RMS normal force {rms0} N"
    );
    assert!(
        rel(rms, rms0) < TABLE2_WITHIN,
        "RMS normal force {rms} N, full model {rms0} N"
    );
    eprintln!(
        "RMS normal force: {rms} N, full {rms0} N, error {:.2e}",
        rel(rms, rms0)
    );
    for ((name, a), a0) in LINES.iter().zip(lines).zip(lines0) {
        eprintln!("{name}: {a:e} m, full {a0:e} m, error {:.2e}", rel(a, a0));
        assert!(
            rel(a, a0) < TABLE2_WITHIN,
            "{name} line of disc 1: {a:e} m, full model {a0:e} m"
        );
    }
}

#[test]
#[ignore = "a sweep over solver.modes, for choosing MODES: cargo test --release --test reduced -- --ignored --nocapture"]
fn sweep_modes() {
    let (rms, lines) = table2(0);
    println!("full: rms {rms:.6} N, lines {lines:?}");
    for modes in [4, 8, 12, 16, 20, 24, 32, 40, 60] {
        let t = std::time::Instant::now();
        let (r, l) = table2(modes);
        let errs: Vec<String> = l
            .iter()
            .zip(&lines)
            .map(|(a, b)| format!("{:.2e}", rel(*a, *b)))
            .collect();
        println!(
            "modes {modes:>3}: rms err {:.2e}, line errs {:?}, {:.2} s",
            rel(r, rms),
            errs,
            t.elapsed().as_secs_f64()
        );
    }
}

/// Damped frequencies (Hz) of the modes with `|lambda|` below `2 pi limit`, overdamped ones
/// left out as in [`dual_rotor_casing::analysis::modal`], of `M q'' + (C + W_L G_LP + W_H G_HP) q' + K q = 0`.
fn frequencies(
    m: &Mat<f64>,
    k: &Mat<f64>,
    c: &Mat<f64>,
    g: [&Mat<f64>; 2],
    speeds: [f64; 2],
    limit: f64,
) -> Vec<f64> {
    let d = Mat::from_fn(m.nrows(), m.ncols(), |i, j| {
        c[(i, j)] + speeds[0] * g[0][(i, j)] + speeds[1] * g[1][(i, j)]
    });
    let mut f: Vec<f64> = common::eigen::quadratic_eigen(m, &d, k)
        .into_iter()
        .filter(|(l, _)| l.im > 0.0 && l.norm() < 2.0 * PI * limit && -l.re / l.norm() < OVERDAMPED)
        .map(|(l, _)| l.im / (2.0 * PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn default_model() -> Model {
    let g = Geometry::default_model();
    Model::build(&g, ModelOptions::from_geometry(&g)).unwrap()
}

/// The Campbell frequencies below 200 Hz, full and reduced with `modes`, at LP `rpm`.
fn campbell(model: &Model, modes: usize, rpm: f64) -> (Vec<f64>, Vec<f64>) {
    let w = rpm * PI / 30.0;
    let speeds = [w, ETA * w];
    let full = frequencies(
        &model.m,
        &model.k,
        &model.c,
        [&model.g_lp, &model.g_hp],
        speeds,
        200.0,
    );
    let r = reduce(model, &boundary_dofs(model), modes).unwrap();
    // Reduced frequencies just above 200 Hz may belong to a full one just below.
    let red = frequencies(&r.m, &r.k, &r.c, [&r.g_lp, &r.g_hp], speeds, 210.0);
    (full, red)
}

/// Peak whirl radius of disc 1 during an LP ramp from 1800 to 2900 rev/min in 2 s (HP at
/// eta x LP), from the steady state at 1800 rev/min, through the first critical speed (the LP
/// line crossing the first forward pair near 2374 rev/min).
fn run_up(modes: usize, rub: bool) -> (f64, f64) {
    let (w0, w1, secs) = (1800.0 * PI / 30.0, 2900.0 * PI / 30.0, 2.0);
    let rate = (w1 - w0) / secs;
    let mut cfg = config(modes);
    cfg.start_steady = true;
    cfg.rub_enabled = rub;
    let mut inputs = InputValues::from_geometry(&cfg.geometry, [w0, ETA * w0]);
    inputs.speed_rate = [rate, ETA * rate];
    let mut s = Simulation::new(cfg, 0.0, inputs).unwrap();
    let d = s.model().discs[0].clone();
    let (mut peak, mut at) = (0.0_f64, 0.0);
    for _ in 0..(secs / DT).round() as usize {
        s.advance(DT).unwrap();
        let r = s
            .node_value(d.structure, d.node, Dof::Ux, 0)
            .hypot(s.node_value(d.structure, d.node, Dof::Uy, 0));
        if r > peak {
            peak = r;
            at = s.inputs().speed[0] * 30.0 / PI;
        }
    }
    (peak, at)
}

#[test]
fn campbell_frequencies_below_200_hz_within_the_documented_0_004_percent() {
    let model = default_model();
    for rpm in [0.0, 3000.0, 6000.0] {
        let (full, red) = campbell(&model, MODES, rpm);
        assert!(full.len() >= 10, "{rpm} rev/min: {full:?}");
        let red_below: Vec<f64> = red.iter().copied().filter(|&f| f < 200.0).collect();
        assert!(
            red_below.len().abs_diff(full.len()) <= 1,
            "{rpm} rev/min: full {full:?}, reduced {red:?}"
        );
        let mut worst: f64 = 0.0;
        let mut worst_at = 0.0;
        for f in &full {
            let near = red.iter().fold(f64::INFINITY, |b, g| b.min((g - f).abs()));
            if near / f > worst {
                worst = near / f;
                worst_at = *f;
            }
        }
        eprintln!(
            "{rpm} rev/min: {} frequencies below 200 Hz, worst relative error {worst:.2e} \
             (at {worst_at:.3} Hz)",
            full.len()
        );
        assert!(
            worst < CAMPBELL_WITHIN,
            "{rpm} rev/min: the {worst_at} Hz mode's nearest reduced frequency is {worst:e} off \
             ({red:?})"
        );
    }
}

#[test]
fn run_up_through_the_first_critical_speed_within_the_documented_0_0005_percent() {
    // Without rub the peak is the first critical speed; with it, the rub near 2900 rev/min.
    for rub in [false, true] {
        let (p0, at0) = run_up(0, rub);
        let (p, at) = run_up(MODES, rub);
        eprintln!(
            "run-up, rub {rub}: peak {p:e} m at {at:.0} rev/min, full {p0:e} m at {at0:.0}, \
             error {:.2e}",
            rel(p, p0)
        );
        if !rub {
            assert!(
                (2300.0..2700.0).contains(&at0),
                "the peak at {at0} rev/min is not the first critical speed"
            );
        }
        assert!(
            rel(p, p0) < RUN_UP_WITHIN,
            "rub {rub}: peak whirl {p:e} m at {at} rev/min, full model {p0:e} m at {at0}"
        );
    }
}

/// u of disc 1 and the normal force over `steps` communication steps, as bits.
fn trace(s: &mut Simulation, steps: usize) -> Vec<u64> {
    let d = s.model().discs[0].clone();
    let mut out = Vec::new();
    for _ in 0..steps {
        s.advance(DT).unwrap();
        out.push(s.node_value(d.structure, d.node, Dof::Ux, 0).to_bits());
        out.push(s.node_value(d.structure, d.node, Dof::Ux, 2).to_bits());
        out.push(s.rub_state().normal_force.to_bits());
        out.push(s.energy().to_bits());
        out.push(
            s.drive_torque(dual_rotor_casing::model::Structure::Hp)
                .to_bits(),
        );
    }
    out
}

#[test]
fn snapshots_continue_bit_for_bit_and_another_modes_snapshot_is_refused() {
    let mut a = sim(config(MODES), [LP, ETA * LP]);
    trace(&mut a, 120);
    let snap = a.snapshot();
    let expected = trace(&mut a, 80);
    // The same instance, rolled back, and a fresh one of the same configuration.
    a.restore(&snap).unwrap();
    assert_eq!(trace(&mut a, 80), expected);
    let mut b = sim(config(MODES), [LP, ETA * LP]);
    b.restore(&snap).unwrap();
    assert_eq!(trace(&mut b, 80), expected);
    // The full model and another number of modes refuse it, and it them.
    let mut full = sim(config(0), [LP, ETA * LP]);
    let mut other = sim(config(MODES - 4), [LP, ETA * LP]);
    for s in [&mut full, &mut other] {
        let e = s.restore(&snap).unwrap_err().to_string();
        assert!(e.contains("solver.modes"), "{e}");
        assert!(e.contains(&format!("{} coordinates", 26 + MODES)), "{e}");
    }
    let e = a.restore(&full.snapshot()).unwrap_err().to_string();
    assert!(e.contains("`solver.modes` = 24"), "{e}");
}

#[test]
fn too_many_modes_are_refused_with_the_limit() {
    let model = default_model();
    let interior = model.n() - boundary_dofs(&model).len();
    let inputs = InputValues::from_geometry(&Geometry::default_model(), [LP, ETA * LP]);
    let Err(e) = Simulation::new(config(interior + 1), 0.0, inputs) else {
        panic!("more modes than interior DOFs must be refused");
    };
    let msg = e.to_string();
    assert!(msg.contains("solver.modes"), "{msg}");
    assert!(msg.contains(&format!("at most {interior}")), "{msg}");
    let inputs = InputValues::from_geometry(&Geometry::default_model(), [LP, ETA * LP]);
    let s = Simulation::new(config(interior), 0.0, inputs).unwrap();
    assert_eq!(s.reduction().map(|r| r.modes()), Some(interior));
}

// ---- Through the FMI interface -------------------------------------------------------------

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::harness::{Fmu, logged};
use dual_rotor_casing::fmi2::{fmi2EnterInitializationMode, fmi2ExitInitializationMode};

/// Some outputs of an instance over `steps` communication steps from `t`, as bits.
fn fmu_trace(f: &Fmu, t: f64, steps: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for k in 0..steps {
        assert_eq!(f.step(t + k as f64 * DT, DT), Fmi2Status::Ok);
        for n in [
            "disc[1].ux",
            "lp.node[3].uy",
            "rub.normal_force",
            "bearing[1].fx",
            "model.vibration_energy",
        ] {
            out.push(f.get(n).to_bits());
        }
    }
    out
}

#[test]
fn fmu_state_of_the_reduced_model_round_trips_and_carries_its_modes() {
    let a = Fmu::table2("reduced-a");
    assert_eq!(a.set_int("solver.modes", MODES as i32), Fmi2Status::Ok);
    a.init(0.0, None);
    fmu_trace(&a, 0.0, 100);
    let bytes = a.state_bytes();
    let expected = fmu_trace(&a, 0.1, 50);
    // Rolled back in place, and in an instance of the full model: the state holds the fixed
    // parameters, so that one continues with the reduced model too.
    a.restore_bytes(&bytes);
    assert_eq!(fmu_trace(&a, 0.1, 50), expected);
    let b = Fmu::table2("reduced-b");
    b.init(0.0, None);
    fmu_trace(&b, 0.0, 10);
    b.restore_bytes(&bytes);
    assert_eq!(fmu_trace(&b, 0.1, 50), expected);
    // The full model differs.
    let c = Fmu::table2("full");
    c.init(0.0, None);
    assert_ne!(fmu_trace(&c, 0.0, 150)[250..], expected[..]);
}

#[test]
fn fmu_refuses_modes_out_of_range_and_beyond_the_interior() {
    let f = Fmu::table2("modes");
    assert_eq!(f.set_int("solver.modes", -1), Fmi2Status::Error);
    assert_eq!(f.set_int("solver.modes", 201), Fmi2Status::Error);
    assert!(logged(
        &f.all(),
        Fmi2Status::Error,
        &["solver.modes", "[0, 200]"]
    ));
    let f = Fmu::table2("modes-interior");
    assert_eq!(f.set_int("solver.modes", 200), Fmi2Status::Ok);
    assert_eq!(f.setup(0.0, None), Fmi2Status::Ok);
    // SAFETY: a live component.
    let status = unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), Fmi2Status::Ok);
        fmi2ExitInitializationMode(f.c)
    };
    assert_eq!(status, Fmi2Status::Error);
    assert!(
        logged(
            &f.all(),
            Fmi2Status::Error,
            &["solver.modes", "at most 141"]
        ),
        "{:?}",
        f.all()
    );
}

#[test]
fn every_interior_mode_reproduces_the_full_model_in_every_variant() {
    // With all interior modes the reduction is a change of basis: the same trajectory to
    // rounding, with the point-mass casing and free-free torsion (inertia relief) too.
    use dual_rotor_casing::model::{CasingModel, Structure, TorsionBc};
    for (casing, torsion) in [
        (CasingModel::Beam, TorsionBc::DriveClamped),
        (CasingModel::PointMass, TorsionBc::DriveClamped),
        (CasingModel::Beam, TorsionBc::FreeFree),
    ] {
        let run = |modes: usize| {
            let mut cfg = config(modes);
            (cfg.casing, cfg.torsion, cfg.start_steady) = (casing, torsion, true);
            let mut s = sim(cfg, [LP, ETA * LP]);
            let d = s.model().discs[0].clone();
            let mut out = Vec::new();
            for _ in 0..300 {
                s.advance(DT).unwrap();
                out.push([
                    s.node_value(d.structure, d.node, Dof::Ux, 0),
                    s.node_value(Structure::Lp, 3, Dof::Uy, 2),
                    s.rub_state().normal_force,
                    s.drive_torque(Structure::Hp),
                    s.energy(),
                    s.bearing_force(0)[1],
                ]);
            }
            (out, s.model().clone())
        };
        let (full, model) = run(0);
        let interior = model.n() - boundary_dofs(&model).len();
        let (red, _) = run(interior);
        for j in 0..6 {
            let scale = full.iter().fold(0.0_f64, |m, r| m.max(r[j].abs()));
            let diff = full
                .iter()
                .zip(&red)
                .fold(0.0_f64, |m, (a, b)| m.max((a[j] - b[j]).abs()));
            assert!(
                diff <= 1e-9 * scale,
                "{casing:?} {torsion:?} output {j}: difference {diff:e}, scale {scale:e}"
            );
        }
    }
}

#[test]
fn a_refused_step_of_the_reduced_model_is_discarded_and_a_saved_state_restores() {
    use dual_rotor_casing::fmi2::harness::real_outputs;
    let f = Fmu::table2("reduced-discard");
    assert_eq!(f.set_int("solver.modes", MODES as i32), Fmi2Status::Ok);
    assert_eq!(f.set("disc[1].unbalance", 1.0), Fmi2Status::Ok);
    f.init(0.0, None);
    let start = f.save();
    let bits = |f: &Fmu| -> Vec<u64> {
        f.get_all(&real_outputs())
            .iter()
            .map(|x| x.to_bits())
            .collect()
    };
    let h = 1e-4;
    let mut t = 0.0;
    let (status, before) = loop {
        let before = bits(&f);
        let st = f.step(t, h);
        if st != Fmi2Status::Ok || t > 0.5 {
            break (st, before);
        }
        t += h;
    };
    assert_eq!(status, Fmi2Status::Discard, "{:?}", f.all());
    assert!(logged(&f.all(), Fmi2Status::Discard, &["penetration"]));
    assert_eq!(f.last_successful_time(), t);
    assert_eq!(bits(&f), before, "outputs changed by a refused step");
    assert_eq!(f.restore(start), Fmi2Status::Ok);
    assert_eq!(f.set("disc[1].unbalance", 1.56e-4), Fmi2Status::Ok);
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * h, h), Fmi2Status::Ok);
    }
    assert!(f.get_all(&real_outputs()).iter().all(|x| x.is_finite()));
}

// ---- The divergence limit and the restore range check on physical displacements -----------

/// The reduced model with 24 modes at rest in the Table 2 case (rub off, no unbalance), and
/// the fixed-interface mode that moves the model least per unit of its coordinate (the
/// largest `|T_ij|` over the free DOFs i the smallest): its column j and that largest entry.
fn quiet_mode() -> (Simulation, usize, f64) {
    let mut cfg = config(MODES);
    cfg.rub_enabled = false;
    let mut inputs = InputValues::from_geometry(&cfg.geometry, [LP, ETA * LP]);
    inputs.unbalance = vec![0.0; inputs.unbalance.len()];
    let s = Simulation::new(cfg, 0.0, inputs).unwrap();
    let r = s.reduction().unwrap();
    let reach = |j: usize| {
        r.t.col_as_slice(j)
            .iter()
            .fold(0.0_f64, |m, x| m.max(x.abs()))
    };
    let j = (r.boundary.len()..r.n())
        .min_by(|&a, &b| reach(a).total_cmp(&reach(b)))
        .unwrap();
    let c = reach(j);
    (s, j, c)
}

/// `snapshot` with reduced displacement coordinate j set to `q` and velocity coordinate j to
/// `qd` (n coordinates; u starts at 5, v after it), the pending-restart flag set so that the
/// next step first restarts the accelerations from them.
fn with_coordinate(snapshot: &[f64], n: usize, j: usize, q: f64, qd: f64) -> Vec<f64> {
    let mut x = snapshot.to_vec();
    x[5 + j] = q;
    x[5 + n + j] = qd;
    let flag = x.len() - 7 - 1;
    x[flag] = 1.0;
    x
}

#[test]
fn a_restored_reduced_state_is_range_checked_on_its_physical_displacements() {
    let (mut s, j, c) = quiet_mode();
    let n = s.reduction().unwrap().n();
    // A mode that moves no DOF by more than c < 1 m per unit of its coordinate: the coordinate
    // (in m sqrt(kg)) can exceed 1 while every displacement stays below 1 m.
    assert!(c < 0.5, "the quietest mode moves a DOF by {c} m per unit");
    let rest = s.snapshot();
    let inside = with_coordinate(&rest, n, j, 0.9 / c, 0.0);
    s.restore(&inside).unwrap();
    let largest = (0..s.model().n())
        .map(|i| {
            let (st, node, dof) = s.model().layout.describe_free(i).unwrap();
            s.node_value(st, node, dof, 0).abs()
        })
        .fold(0.0, f64::max);
    assert!((largest - 0.9).abs() < 1e-12, "{largest} m");
    // 1.1 m is refused, with the first DOF beyond 1 m and its physical displacement.
    let beyond = with_coordinate(&rest, n, j, 1.1 / c, 0.0);
    let e = s.restore(&beyond).unwrap_err().to_string();
    assert!(
        e.contains("displacement") && e.contains("beyond 1 m"),
        "{e}"
    );
}

#[test]
fn a_reduced_step_is_discarded_on_its_physical_displacements() {
    let (mut s, j, c) = quiet_mode();
    let n = s.reduction().unwrap().n();
    let rest = s.snapshot();
    let omega = s.reduction().unwrap().frequencies[j - s.reduction().unwrap().boundary.len()];
    // At 0.9 m at its turning point (coordinate 0.9 / c > 1 m sqrt(kg)): one short step stays
    // below 1 m and is taken.
    s.restore(&with_coordinate(&rest, n, j, 0.9 / c, 0.0))
        .unwrap();
    s.advance(1e-5).unwrap();
    let x = s.snapshot();
    assert!(x[5 + j] > 1.0, "the coordinate {} m sqrt(kg)", x[5 + j]);
    // Moving outwards at 0.9 m with the speed of a 2 m oscillation of the mode: the step
    // that carries it past 1 m is refused, the state left at the last good step.
    let qd = 2.0 / c * omega;
    s.restore(&with_coordinate(&rest, n, j, 0.9 / c, qd))
        .unwrap();
    let mut t = 0.0;
    let err = loop {
        // u and v of the reduced state, 2 n numbers after time, angles and speeds.
        let before = s.snapshot()[..5 + 2 * n].to_vec();
        match s.advance(1e-5) {
            Ok(()) => t += 1e-5,
            Err(e) => {
                assert_eq!(
                    s.snapshot()[..5 + 2 * n],
                    before,
                    "a refused step moved the state"
                );
                break e.to_string();
            }
        }
        assert!(t < 1e-2, "no divergence refused within 10 ms");
    };
    assert!(err.contains("diverged"), "{err}");
    assert_eq!(s.time(), t);
    eprintln!("mode {j} (reach {c:.3} m per unit, {omega:.0} rad/s): refused after {t} s: {err}");
}
