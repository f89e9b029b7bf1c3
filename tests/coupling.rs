//! The unbalance's lateral-torsional coupling against independent truths (MODEL.md, "Unbalance,
//! and the lateral-torsional coupling it carries"):
//!
//! - with no unbalance it leaves the model as it was, bit for bit (free vibration with rub from
//!   a steady orbit, against the uncoupled model, whose outputs `tests/fmi/table2_golden.rs`
//!   pins to a recording made before the coupling existed);
//! - with rub off at constant speed, the drive clamps' mean power equals the mean power all
//!   damping dissipates (energy conservation: the unbalance forces are no longer an external
//!   source of work; the spin that carries them is);
//! - for the steady synchronous whirl, the mean unbalance torque is `-U Omega^2 r sin(lambda)`
//!   for the whirl's forward component of radius r lagging the unbalance by lambda.
//!
//! The tangent against finite differences is a unit test of `src/unbalance.rs`.

use std::f64::consts::PI;

use dual_rotor_casing::model::{CasingModel, Dof, Geometry, Structure, TorsionBc};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};

/// The paper's Table 2 speeds: LP 3000 rev/min, HP -1.7 x LP (rad/s).
const LP: f64 = 3000.0 * PI / 30.0;
const HP: f64 = -1.7 * LP;
/// The paper's unbalance on each disc (kg m).
const U: f64 = 156e-6;

fn config(casing: CasingModel, torsion: TorsionBc, rub: bool) -> SimConfig {
    let mut cfg = SimConfig::new(Geometry::default_model());
    cfg.casing = casing;
    cfg.torsion = torsion;
    cfg.rub_enabled = rub;
    cfg.start_steady = true;
    cfg
}

fn start(cfg: SimConfig, unbalance: [f64; 4]) -> Simulation {
    let mut inputs = InputValues::from_geometry(&cfg.geometry, [LP, HP]);
    inputs.unbalance = unbalance.to_vec();
    Simulation::new(cfg, 0.0, inputs).expect("the simulation builds")
}

/// Every value a user can read, as bits: u, v, a of every node DOF, the rub state, the torques
/// and the bearing forces.
fn readings(s: &Simulation) -> Vec<u64> {
    let m = s.model();
    let mut out = Vec::new();
    for st in [Structure::Lp, Structure::Hp, Structure::Casing] {
        let nodes = m.layout.structure(st).map_or(0, |l| l.nodes());
        assert!(nodes > 0, "{st:?} has nodes");
        for node in 0..nodes {
            for dof in [Dof::Ux, Dof::Uy, Dof::Rz] {
                for which in 0..3 {
                    out.push(s.node_value(st, node, dof, which).to_bits());
                }
            }
        }
    }
    let r = s.rub_state();
    out.extend(r.force.iter().map(|f| f.to_bits()));
    out.push(r.normal_force.to_bits());
    for rotor in [Structure::Lp, Structure::Hp] {
        out.push(s.drive_torque(rotor).to_bits());
        out.push(s.rub_torque(rotor).to_bits());
    }
    for j in 0..m.bearings.len() {
        out.extend(s.bearing_force(j).map(f64::to_bits));
    }
    out
}

/// Free vibration with rub (clearance 20 um) from the Table 2 steady orbit, every unbalance
/// set to zero at the start: the coupled model's every reading equals the uncoupled one's, bit for bit, in each
/// casing variant and torsion condition.
#[test]
fn without_unbalance_the_coupling_changes_nothing() {
    for (casing, torsion) in [
        (CasingModel::Beam, TorsionBc::DriveClamped),
        (CasingModel::PointMass, TorsionBc::FreeFree),
    ] {
        let run = |coupled: bool| {
            let mut cfg = config(casing, torsion, true);
            cfg.unbalance_coupling = coupled;
            let mut s = start(cfg, [U; 4]);
            // A clearance small enough that the free orbit rubs repeatedly in both variants.
            let mut rub = s.rub_settings();
            rub.law.clearance = 2e-5;
            s.set_rub_settings(rub).unwrap();
            for k in 0..4 {
                s.set_unbalance(k, 0.0).unwrap();
            }
            let mut out = Vec::new();
            let mut contacts = 0;
            for _ in 0..300 {
                s.advance(1e-3).unwrap();
                contacts += usize::from(s.rub_state().in_contact);
                out.extend(readings(&s));
            }
            (out, contacts)
        };
        let (coupled, contacts) = run(true);
        let (plain, _) = run(false);
        assert!(
            contacts >= 3,
            "{casing:?}/{torsion:?}: the case must rub ({contacts} of 300 instants)"
        );
        let differ = coupled.iter().zip(&plain).filter(|(a, b)| a != b).count();
        assert_eq!(
            (differ, coupled.len()),
            (0, plain.len()),
            "{casing:?}/{torsion:?}: {differ} readings differ"
        );
    }
}

/// Means over a window of whole periods of one spool, sampled at every internal step.
struct Window {
    steps: usize,
    h: f64,
}

impl Window {
    /// `periods` turns of a spool at speed `omega`, in steps no longer than 1e-4 s.
    fn of(omega: f64, periods: usize) -> Self {
        let turn = 2.0 * PI / omega.abs();
        let per_turn = (turn / 1e-4).ceil() as usize;
        Self {
            steps: per_turn * periods,
            h: turn / per_turn as f64,
        }
    }

    fn mean(&self, s: &mut Simulation, f: impl Fn(&Simulation) -> Vec<f64>) -> Vec<f64> {
        let mut sum: Vec<f64> = Vec::new();
        for _ in 0..self.steps {
            s.advance(self.h).unwrap();
            let v = f(s);
            sum.resize(v.len(), 0.0);
            for (a, b) in sum.iter_mut().zip(v) {
                *a += b;
            }
        }
        sum.iter().map(|a| a / self.steps as f64).collect()
    }
}

/// Rub off, constant speeds, one spool's discs unbalanced at a time: over whole periods of that
/// spool, once the torsional transient has died out, the clamps' power
/// `T_LP Omega_LP + T_HP Omega_HP` equals the mean of `v^T C v` within 1 %. Without the
/// coupling the clamps would carry no mean torque at all.
#[test]
fn the_drives_supply_what_the_damping_dissipates() {
    for (name, unbalance, omega) in [
        ("LP discs", [U, U, 0.0, 0.0], LP),
        ("HP discs", [0.0, 0.0, U, U], HP),
    ] {
        let mut s = start(
            config(CasingModel::Beam, TorsionBc::DriveClamped, false),
            unbalance,
        );
        s.advance(1.5).unwrap();
        let m = Window::of(omega, 50).mean(&mut s, |s| {
            let drive = s.drive_torque(Structure::Lp) * LP + s.drive_torque(Structure::Hp) * HP;
            vec![drive, s.damping_power()]
        });
        let (drive, dissipated) = (m[0], m[1]);
        assert!(dissipated > 0.0, "{name}: no dissipation ({dissipated} W)");
        let rel = (drive - dissipated).abs() / dissipated;
        eprintln!("{name}: drive {drive:.6e} W, damping {dissipated:.6e} W");
        assert!(
            rel <= 0.01,
            "{name}: mean drive power {drive:.6e} W against damping {dissipated:.6e} W ({:.3} %)",
            100.0 * rel
        );
    }
}

/// Disc 1 alone unbalanced, rub off, constant speeds: over whole LP periods its mean unbalance
/// torque equals `-U Omega^2 r sin(lambda)` within 1 %, with `r e^(-i lambda)` the forward
/// synchronous component `mean((x + i y) e^(-i psi))` of its orbit, in each casing variant
/// and torsion condition.
#[test]
fn the_mean_unbalance_torque_is_the_whirl_drag() {
    for (casing, torsion) in [
        (CasingModel::Beam, TorsionBc::DriveClamped),
        (CasingModel::Beam, TorsionBc::FreeFree),
        (CasingModel::PointMass, TorsionBc::DriveClamped),
        (CasingModel::PointMass, TorsionBc::FreeFree),
    ] {
        let mut s = start(config(casing, torsion, false), [U, 0.0, 0.0, 0.0]);
        let d = s.model().discs[0].clone();
        let phase = d.unbalance_phase_rad;
        s.advance(1.0).unwrap();
        let m = Window::of(LP, 20).mean(&mut s, |s| {
            let x = s.node_value(d.structure, d.node, Dof::Ux, 0);
            let y = s.node_value(d.structure, d.node, Dof::Uy, 0);
            let (sn, cs) = (s.angle(d.structure) + phase).sin_cos();
            // (x + i y) e^(-i psi)
            vec![x * cs + y * sn, y * cs - x * sn, s.unbalance_torque(0)]
        });
        let (re, im, torque) = (m[0], m[1], m[2]);
        let (r, lambda) = (re.hypot(im), -im.atan2(re));
        let want = -U * LP * LP * r * lambda.sin();
        let rel = (torque - want).abs() / want.abs();
        eprintln!("{casing:?}/{torsion:?}: T_z {torque:.6e}, want {want:.6e}");
        assert!(
            rel <= 0.01,
            "{casing:?}/{torsion:?}: mean T_z {torque:.6e} N m against -U Omega^2 r sin(lambda) \
             {want:.6e} (r = {:.3} um, lambda = {:.2} deg): {:.3} %",
            r * 1e6,
            lambda.to_degrees(),
            100.0 * rel
        );
    }
}

/// A restart of the loads (an input set to the value it has) solves `M a = B p(a) - D v - K u`
/// with the coupling's acceleration-dependent forces, so it continues the trajectory the step
/// left: the twists and whirl after another 0.1 s match an uninterrupted run's. A restart that
/// left the unbalance torque out would jump the twist accelerations by `T_z / I_p`.
#[test]
fn a_restart_continues_the_coupled_motion() {
    let run = |restart: bool| {
        let mut s = start(
            config(CasingModel::Beam, TorsionBc::DriveClamped, true),
            [U; 4],
        );
        s.advance(0.1).unwrap();
        if restart {
            for k in 0..4 {
                s.set_unbalance(k, U).unwrap();
            }
        }
        s.advance(0.1).unwrap();
        let m = s.model();
        let disc = |k: usize, dof: Dof, which: usize| {
            let d = &m.discs[k];
            s.node_value(d.structure, d.node, dof, which)
        };
        [
            disc(0, Dof::Rz, 0),
            disc(2, Dof::Rz, 0),
            disc(0, Dof::Ux, 0),
            disc(0, Dof::Rz, 2),
            disc(2, Dof::Rz, 2),
        ]
    };
    let (plain, restarted) = (run(false), run(true));
    for (i, (a, b)) in plain.iter().zip(&restarted).enumerate() {
        assert!(
            (a - b).abs() <= 1e-6 * a.abs(),
            "reading {i}: {a:e} uninterrupted, {b:e} after a restart"
        );
    }
}
