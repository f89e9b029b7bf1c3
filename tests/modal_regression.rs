//! Modal analysis at rest of a geometry whose state matrix has exactly repeated complex
//! eigenvalue pairs (isotropic bearings: every lateral mode is a double one at 0 rev/min).
//!
//! The geometry, tests/data/modal-hang-geometry.json, made faer's default blocked QR
//! (aggressive early deflation) exchange two 2x2 blocks of one repeated pair back and forth
//! forever at exactly 0 rev/min; at 1e-3 rev/min the gyroscopic split of the pairs let it
//! finish. The modes at rest must agree with those at 1e-3 rev/min, where each pair is split by
//! about 1e-7 relative, within 1e-6 relative.

use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

use dual_rotor_casing::analysis::modal::{Mode, Speeds, first_modes};
use dual_rotor_casing::model::{Geometry, Model, ModelOptions};
use faer::{Mat, Side};

/// Far above the fraction of a second the six-mode analysis takes; a hang fails here instead of
/// stalling the test run.
const LIMIT: Duration = Duration::from_secs(30);

fn model() -> Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/modal-hang-geometry.json");
    let g = Geometry::from_file(&path).unwrap();
    Model::build(&g, ModelOptions::from_geometry(&g)).unwrap()
}

/// The first six modes at `lp_rpm` and HP = `eta` LP, computed on a thread so that a solver
/// that never returns fails the test after [`LIMIT`].
fn first_six(lp_rpm: f64, eta: f64) -> Vec<Mode> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let modes = first_modes(&model(), Speeds::from_rpm_ratio(lp_rpm, eta), 6);
        let _ = tx.send(modes);
    });
    let modes = rx
        .recv_timeout(LIMIT)
        .unwrap_or_else(|e| panic!("modal analysis at {lp_rpm} rev/min: no answer ({e})"))
        .unwrap();
    assert_eq!(modes.len(), 6);
    modes
}

fn check_rest_against_tiny_speed(eta: f64) {
    let rest = first_six(0.0, eta);
    let tiny = first_six(1e-3, eta);
    for (k, (a, b)) in rest.iter().zip(&tiny).enumerate() {
        let rel = (a.frequency_hz - b.frequency_hz).abs() / b.frequency_hz;
        assert!(
            rel < 1e-6,
            "eta {eta}, mode {}: {} Hz at rest, {} Hz at 1e-3 rev/min (relative {rel:e})",
            k + 1,
            a.frequency_hz,
            b.frequency_hz
        );
        assert_eq!(
            (a.mode_type, a.structure, a.whirl),
            (b.mode_type, b.structure, b.whirl),
            "eta {eta}, mode {}",
            k + 1
        );
    }
}

#[test]
fn modes_at_rest_match_a_tiny_speed_co_rotating() {
    check_rest_against_tiny_speed(1.0);
}

#[test]
fn modes_at_rest_match_a_tiny_speed_counter_rotating() {
    check_rest_against_tiny_speed(-1.7);
}

/// Without damping, the modes at rest are the square roots of the eigenvalues of the symmetric
/// pencil (K, M), here from faer's self-adjoint eigensolver on L^-1 K L^-T (M = L L^T): an
/// algorithm independent of the state-space QR the modal analysis uses.
#[test]
fn undamped_modes_at_rest_match_the_symmetric_eigenproblem() {
    let mut undamped = model();
    undamped.c = Mat::zeros(undamped.n(), undamped.n());
    let (m, k) = (undamped.m.clone(), undamped.k.clone());
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(first_modes(&undamped, Speeds::from_rpm_ratio(0.0, 1.0), 6));
    });
    let modes = rx.recv_timeout(LIMIT).unwrap().unwrap();

    let llt = m.llt(Side::Lower).unwrap();
    let l = llt.L();
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut y = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(y.as_mut());
    let mut omega2 = y.self_adjoint_eigenvalues(Side::Lower).unwrap();
    omega2.sort_by(f64::total_cmp);
    assert!(
        omega2[0] > 0.0,
        "torsion is drive-clamped: no rigid-body mode"
    );
    for (i, (mode, w2)) in modes.iter().zip(&omega2).enumerate() {
        let f = w2.sqrt() / (2.0 * std::f64::consts::PI);
        let rel = (mode.frequency_hz - f).abs() / f;
        assert!(
            rel < 1e-6,
            "mode {}: {} Hz, (K, M) gives {f} Hz",
            i + 1,
            mode.frequency_hz
        );
        assert!(mode.damping_ratio.abs() < 1e-9, "mode {}", i + 1);
    }
}
