//! The fuzz targets' seed corpora (`fuzz/corpus/`), run as regular tests: `ok-*` inputs are
//! accepted, `bad-*` rejected, and every input, the crash regressions `crash-*` included, goes
//! through the same calls as in its fuzz target without a panic or `fmi2Fatal`.

use std::path::{Path, PathBuf};

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::{Fmu, reals, vr};
use dual_rotor_casing::fmi2::state;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::model::{CasingModel, Geometry, Model, ModelOptions, TorsionBc};

const REGENERATE: &str = "if the interface or the state format changed, regenerate the seeds \
                          with `cargo run --release --example fuzz_seeds`";

fn corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// Deserialize, set, step ten internal steps, read every Real: the statuses on the way.
fn run_state(bytes: &[u8]) -> Vec<Fmi2Status> {
    let reals = reals();
    let step_vr = vr("solver.step");
    let f = Fmu::quiet("corpus");
    let c = f.c;
    let mut statuses = Vec::new();
    let mut st: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: valid buffers; the state belongs to `c`, which `f` frees on drop.
    unsafe {
        let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut st);
        statuses.push(s);
        if s == Fmi2Status::Ok {
            let s = fmi2SetFMUstate(c, st);
            statuses.push(s);
            let mut h = f64::NAN;
            if s == Fmi2Status::Ok && fmi2GetReal(c, &step_vr, 1, &mut h) == Fmi2Status::Ok {
                let t = state::decode(bytes).unwrap().time;
                let s = fmi2DoStep(c, t, 10.0 * h, 0);
                statuses.push(s);
                let mut y = vec![0.0; reals.len()];
                let g = fmi2GetReal(c, reals.as_ptr(), reals.len(), y.as_mut_ptr());
                statuses.push(g);
                if s == Fmi2Status::Ok && g == Fmi2Status::Ok {
                    for (vr, v) in reals.iter().zip(&y) {
                        assert!(v.is_finite(), "value reference {vr} = {v}");
                    }
                }
            }
            statuses.push(fmi2FreeFMUstate(c, &mut st));
        } else {
            assert!(st.is_null());
        }
    }
    statuses
}

#[test]
fn serialized_state_seeds() {
    let files = corpus("deserialize_state");
    assert!(files.iter().filter(|(n, _)| n.starts_with("ok-")).count() >= 3);
    assert!(files.iter().filter(|(n, _)| n.starts_with("bad-")).count() >= 5);
    for (name, bytes) in &files {
        let statuses = run_state(bytes);
        assert!(
            !statuses.contains(&Fmi2Status::Fatal),
            "{name}: {statuses:?}"
        );
        if name.starts_with("ok-") {
            assert!(
                statuses.iter().all(|s| *s == Fmi2Status::Ok),
                "{name}: {statuses:?}; {REGENERATE}"
            );
        } else if name.starts_with("bad-") {
            assert_eq!(statuses, [Fmi2Status::Error], "{name}");
        }
    }
    // The in-contact seed really is in contact, so that the fuzzer starts from the rub.
    let (_, bytes) = files
        .iter()
        .find(|(n, _)| n == "ok-in-contact.bin")
        .unwrap();
    let saved = state::decode(bytes).expect(REGENERATE);
    assert!(saved.time > 0.0 && matches!(saved.run, state::Run::Simulation(_)));
}

#[test]
fn geometry_seeds() {
    let files = corpus("geometry");
    assert!(files.iter().any(|(n, _)| n == "ok-default.json"));
    for (name, bytes) in &files {
        let parsed = std::str::from_utf8(bytes)
            .map_err(|e| e.to_string())
            .and_then(|t| Geometry::from_json(t).map_err(|e| e.to_string()));
        if name.starts_with("ok-") {
            let g = parsed.unwrap_or_else(|e| panic!("{name}: {e}"));
            let model = Model::build(&g, ModelOptions::from_geometry(&g));
            assert!(model.is_ok(), "{name}: {:?}", model.err());
        } else if name.starts_with("bad-") {
            assert!(parsed.is_err(), "{name} was accepted");
        } else if let Ok(g) = parsed {
            for casing in [CasingModel::Beam, CasingModel::PointMass] {
                for torsion in [TorsionBc::DriveClamped, TorsionBc::FreeFree] {
                    let _ = Model::build(&g, ModelOptions { casing, torsion });
                }
            }
        }
    }
}
