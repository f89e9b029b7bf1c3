//! The Table 2 case's outputs pinned bit for bit: every Real output of the FMU, by name, every
//! 20 ms over 0.6 s and at the first ten other 1 ms steps in contact, through the C API (`tests/data/table2-golden.csv`,
//! written with `GOLDEN_RECORD=1 cargo test --release --test fmi table2_golden`); a
//! restructuring that changes no physics must reproduce them exactly. The case runs the
//! engine-scale geometry (`model.geometry` = `engine-scale-geometry.json`, the default before
//! the paper-fit design) with `model.unbalance_coupling` false, as the first recording, made
//! before the code was restructured into its current layers, did; outputs added since that
//! recording (the coupling's torques, the damping power) are not in it.
//!
//! Re-recorded when the engine-scale geometry's physics changed (issue 19): its casing got a
//! bore that encloses the rub disc (a stepped 4 mm tube, 66.6 kg instead of 43.7 kg, mounts
//! scaled with it), its discs their own Id = Ip/2 + m w^2/12, and its bearings were refitted
//! to Table 1. With that casing the 20 ms instants of the first recording hold one contact
//! only (at 0.58 s), so the first ten other steps in contact are pinned too.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::harness::{Fmu, output_names};

const FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/table2-golden.csv");

/// (time, name) -> f64 bits of every Real output, and how many of those instants are in contact.
fn run() -> (BTreeMap<(String, String), u64>, usize) {
    let names: Vec<String> = output_names()
        .into_iter()
        .filter(|n| !added_since(n))
        .collect();
    let fmu = Fmu::table2("golden");
    assert_eq!(
        fmu.set_string("model.geometry", "engine-scale-geometry.json"),
        Fmi2Status::Ok
    );
    assert_eq!(
        fmu.set_bool("model.unbalance_coupling", false),
        Fmi2Status::Ok
    );
    fmu.init(0.0, None);
    let mut out = BTreeMap::new();
    let mut contacts = 0;
    let mut extras = 0;
    let h = 1e-3;
    for k in 1..=600 {
        let t = (k - 1) as f64 * h;
        assert_eq!(fmu.step(t, h), Fmi2Status::Ok, "step at {t}");
        let touching = fmu.get_bool("rub.contact");
        let extra = touching && k % 20 != 0 && extras < 10;
        extras += usize::from(extra);
        if k % 20 == 0 || extra {
            contacts += usize::from(touching);
            for n in &names {
                out.insert(
                    (format!("{:.3}", k as f64 * h), n.clone()),
                    fmu.get(n).to_bits(),
                );
            }
        }
    }
    (out, contacts)
}

/// The outputs added after the recording.
fn added_since(name: &str) -> bool {
    name.ends_with(".unbalance_torque") || name == "model.damping_power"
}

#[test]
fn table2_outputs_are_bit_identical_to_the_recording() {
    let (got, contacts) = run();
    assert!(
        contacts >= 2,
        "the pinned instants must include contact: {contacts}"
    );
    if std::env::var_os("GOLDEN_RECORD").is_some() {
        let mut s = String::from("time,name,bits,value\n");
        for ((t, n), b) in &got {
            writeln!(s, "{t},{n},{b:016x},{:e}", f64::from_bits(*b)).unwrap();
        }
        std::fs::write(FILE, s).unwrap();
        return;
    }
    let text = std::fs::read_to_string(FILE).expect("tests/data/table2-golden.csv");
    let mut want = BTreeMap::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        want.insert(
            (f[0].to_string(), f[1].to_string()),
            u64::from_str_radix(f[2], 16).unwrap(),
        );
    }
    assert_eq!(want.len(), got.len(), "number of recorded values");
    let mut bad = Vec::new();
    for (key, w) in &want {
        match got.get(key) {
            Some(g) if g == w => {}
            Some(g) => bad.push(format!(
                "{key:?}: {:e} != {:e}",
                f64::from_bits(*g),
                f64::from_bits(*w)
            )),
            None => bad.push(format!("{key:?}: missing")),
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {} values differ, first: {:?}",
        bad.len(),
        want.len(),
        &bad[..bad.len().min(5)]
    );
}
