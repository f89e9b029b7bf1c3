//! Writes the seed corpora of the fuzz targets (`fuzz/corpus/<target>/`): FMU states serialized
//! by the FMU itself at three points of the Table 2 run, damaged copies of them, and geometry
//! files. Files named `ok-*` must be accepted and `bad-*` rejected (`tests/fmi/fuzz_corpus.rs`
//! checks both). Rerun after a change of the interface (the GUID) or of the state format:
//!
//! ```sh
//! cargo run --release --example fuzz_seeds
//! ```

use std::path::Path;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::harness::Fmu;
use dual_rotor_casing::fmi2::state;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::model::geometry::{DEFAULT_GEOMETRY_JSON, ENGINE_SCALE_GEOMETRY_JSON};
use dual_rotor_casing::model::samples::{friswell_5_9_1, friswell_5_9_9};
use dual_rotor_casing::model::{Geometry, TorsionBc};
use dual_rotor_casing::vars::GUID;

/// States of the Table 2 case (3000 rev/min, eta = -1.7, rub on, from the linear steady state):
/// right after instantiation, after initialisation, and in contact.
fn states() -> Vec<(&'static str, Vec<u8>)> {
    let f = Fmu::quiet("seeds").with_table2_speeds();
    assert_eq!(f.set_bool("solver.start_steady", true), Fmi2Status::Ok);
    let mut out = vec![("ok-instantiated.bin", f.state_bytes())];
    f.init(0.0, Some(10.0));
    out.push(("ok-initialised.bin", f.state_bytes()));
    let mut t = 0.0;
    loop {
        // SAFETY: a live component.
        let st = unsafe { fmi2DoStep(f.c, t, 1e-3, 1) };
        assert_eq!(st, Fmi2Status::Ok, "step at {t} s");
        t += 1e-3;
        let touching = f.get_bool("rub.contact");
        assert!(t < 1.0, "no contact within 1 s");
        if touching {
            break;
        }
    }
    out.push(("ok-in-contact.bin", f.state_bytes()));
    out
}

/// Re-seal damaged contents with a valid checksum, so that they test the deeper checks.
fn sealed(mut body: Vec<u8>) -> Vec<u8> {
    let sum = state::checksum(&body);
    body.extend_from_slice(&sum.to_le_bytes());
    body
}

fn damaged(good: &[u8]) -> Vec<(&'static str, Vec<u8>)> {
    let body = &good[..good.len() - 8];
    let mut flipped = good.to_vec();
    flipped[good.len() / 2] ^= 0x5a;
    let mut magic = good.to_vec();
    magic[0] = b'X';
    let mut version = body.to_vec();
    version[8] = 99;
    // The GUID follows magic and version as a u32 length and its bytes.
    let guid_at = 8 + 4 + 4;
    let mut guid = body.to_vec();
    guid[guid_at + 1] = if guid[guid_at + 1] == b'0' {
        b'1'
    } else {
        b'0'
    };
    let mut longer = body.to_vec();
    longer.push(0);
    // The FSM state code right after the GUID.
    let fsm_at = guid_at + GUID.len();
    let mut fsm = body.to_vec();
    fsm[fsm_at] = 200;
    vec![
        ("bad-empty.bin", Vec::new()),
        ("bad-magic-only.bin", b"DRCSTATE".to_vec()),
        ("bad-truncated-half.bin", good[..good.len() / 2].to_vec()),
        (
            "bad-truncated-last-byte.bin",
            good[..good.len() - 1].to_vec(),
        ),
        ("bad-flipped-byte.bin", flipped),
        ("bad-magic.bin", magic),
        ("bad-version.bin", sealed(version)),
        ("bad-foreign-guid.bin", sealed(guid)),
        ("bad-stray-byte.bin", sealed(longer)),
        ("bad-fsm-code.bin", sealed(fsm)),
    ]
}

fn geometries() -> Vec<(&'static str, String)> {
    let g = Geometry::default_model();
    let mut free_free = g.clone();
    free_free.torsion = TorsionBc::FreeFree;
    free_free.lp.drive_node = None;
    free_free.hp.as_mut().unwrap().drive_node = None;
    let mut no_point_mass = g.clone();
    no_point_mass.casing.as_mut().unwrap().point_mass = None;
    let truncated = &DEFAULT_GEOMETRY_JSON[..DEFAULT_GEOMETRY_JSON.len() / 2];
    let negative = DEFAULT_GEOMETRY_JSON.replacen("\"length_m\": 0.08", "\"length_m\": -0.08", 1);
    assert_ne!(negative, DEFAULT_GEOMETRY_JSON);
    vec![
        ("ok-default.json", DEFAULT_GEOMETRY_JSON.to_string()),
        (
            "ok-engine-scale.json",
            ENGINE_SCALE_GEOMETRY_JSON.to_string(),
        ),
        ("ok-free-free.json", free_free.to_json()),
        ("ok-no-point-mass.json", no_point_mass.to_json()),
        ("ok-refined.json", g.refined(2).to_json()),
        (
            "ok-friswell-5-9-1.json",
            friswell_5_9_1(6, 1e6, 1e6).to_json(),
        ),
        ("ok-friswell-5-9-9.json", friswell_5_9_9().to_json()),
        ("bad-truncated.json", truncated.to_string()),
        ("bad-negative-length.json", negative),
    ]
}

fn write(dir: &Path, files: &[(&str, Vec<u8>)]) {
    std::fs::create_dir_all(dir).unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
        println!("{} ({} bytes)", dir.join(name).display(), bytes.len());
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus");
    let mut files = states();
    let good = files.last().unwrap().1.clone();
    files.extend(damaged(&good));
    write(&root.join("deserialize_state"), &files);
    let geometry: Vec<_> = geometries()
        .into_iter()
        .map(|(n, s)| (n, s.into_bytes()))
        .collect();
    write(&root.join("geometry"), &geometry);
}
