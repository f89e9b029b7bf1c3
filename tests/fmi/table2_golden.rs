//! The Table 2 case's outputs pinned bit for bit: every recorded Real output of the FMU, by
//! name, every 20 ms over 0.6 s and at the first ten other 1 ms steps in contact, through the
//! C API, each case against its own file in `tests/data/`, written with
//! `GOLDEN_RECORD=1 cargo test --release --test fmi table2_golden`. A restructuring that
//! changes no physics must reproduce them exactly; a change of physics must re-record them
//! deliberately, saying in its commit which physics changed and why the new bits are right.
//! Two cases are pinned: the engine-scale geometry with the coupling off (the first
//! recording's case) and the default geometry with the coupling on.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::harness::{Fmu, output_names};

/// One pinned case: its settings, the outputs it records and its file.
struct Case {
    /// `model.geometry`.
    geometry: &'static str,
    /// `model.unbalance_coupling`.
    coupling: bool,
    /// Whether a Real output is left out of the recording.
    skip: fn(&str) -> bool,
    /// The recording, relative to the crate root.
    file: &'static str,
    /// The fewest pinned instants in contact.
    min_contacts: usize,
}

/// The engine-scale geometry (`engine-scale-geometry.json`, the default before the paper-fit
/// design) with `model.unbalance_coupling` false, as the first recording, made before the
/// code was restructured into its current layers, did; outputs added since that recording
/// (the coupling's torques, the damping power) are not in it.
///
/// Re-recorded when the engine-scale geometry's physics changed (issue 19): its casing got a
/// bore that encloses the rub disc (a stepped 4 mm tube, 66.6 kg instead of 43.7 kg, mounts
/// scaled with it), its discs their own Id = Ip/2 + m w^2/12, and its bearings were refitted
/// to Table 1. With that casing the 20 ms instants of the first recording hold one contact
/// only (at 0.58 s), so the first ten other steps in contact are pinned too.
#[test]
fn table2_outputs_are_bit_identical_to_the_recording() {
    check(&Case {
        geometry: "engine-scale-geometry.json",
        coupling: false,
        skip: added_since,
        file: "tests/data/table2-golden.csv",
        min_contacts: 2,
    });
}

/// The default geometry (`data/default-geometry.json`, the paper-fit design with disc 1 at
/// 0.8 of its rim radius) with `model.unbalance_coupling` true, the defaults of both, and
/// every Real output, the coupling's torques and the damping power included: 169 outputs at
/// 40 instants, 6760 values. Recorded from the physics of main at 6104ff1; a change of physics
/// must re-record it deliberately. At that recording 35 of the 40 instants are in contact (25
/// of the 30 at 20 ms, in contact from 0.14 s on, and the ten others); at least 30 must be.
#[test]
fn default_table2_outputs_are_bit_identical_to_the_recording() {
    check(&Case {
        geometry: "default-geometry.json",
        coupling: true,
        skip: |_| false,
        file: "tests/data/table2-golden-default.csv",
        min_contacts: 30,
    });
}

/// The outputs added after the first recording.
fn added_since(name: &str) -> bool {
    name.ends_with(".unbalance_torque") || name == "model.damping_power"
}

/// (time, name) -> f64 bits of every recorded Real output, and how many of those instants are
/// in contact.
fn run(case: &Case) -> (BTreeMap<(String, String), u64>, usize) {
    let names: Vec<String> = output_names()
        .into_iter()
        .filter(|n| !(case.skip)(n))
        .collect();
    let fmu = Fmu::table2("golden");
    assert_eq!(
        fmu.set_string("model.geometry", case.geometry),
        Fmi2Status::Ok
    );
    assert_eq!(
        fmu.set_bool("model.unbalance_coupling", case.coupling),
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

/// Run the case and compare it with its recording bit for bit, or write the recording when
/// `GOLDEN_RECORD` is set.
fn check(case: &Case) {
    let file = format!("{}/{}", env!("CARGO_MANIFEST_DIR"), case.file);
    let (got, contacts) = run(case);
    assert!(
        contacts >= case.min_contacts,
        "the pinned instants of {} must include {} in contact: {contacts}",
        case.file,
        case.min_contacts
    );
    if std::env::var_os("GOLDEN_RECORD").is_some() {
        let mut s = String::from("time,name,bits,value\n");
        for ((t, n), b) in &got {
            writeln!(s, "{t},{n},{b:016x},{:e}", f64::from_bits(*b)).unwrap();
        }
        std::fs::write(&file, s).unwrap();
        return;
    }
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", case.file));
    let mut want = BTreeMap::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        want.insert(
            (f[0].to_string(), f[1].to_string()),
            u64::from_str_radix(f[2], 16).unwrap(),
        );
    }
    assert_eq!(want.len(), got.len(), "number of values in {}", case.file);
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
        "{}: {} of {} values differ, first: {:?}",
        case.file,
        bad.len(),
        want.len(),
        &bad[..bad.len().min(5)]
    );
}
