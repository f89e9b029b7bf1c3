//! A geometry file with a body that cannot exist is refused through `model.geometry`: the
//! loader's bounds (src/model/bounds.rs) reach the FMU, which returns fmi2Error from
//! fmi2ExitInitializationMode and logs the loader's message.

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::harness::{Fmu, logged};
use dual_rotor_casing::fmi2::{fmi2EnterInitializationMode, fmi2ExitInitializationMode};
use dual_rotor_casing::model::Geometry;

/// Initialise with `model.geometry` = `path`: the status of fmi2ExitInitializationMode.
fn start(f: &Fmu, path: &std::path::Path) -> Fmi2Status {
    assert_eq!(
        f.set_string("model.geometry", path.to_str().unwrap()),
        Fmi2Status::Ok
    );
    assert_eq!(f.setup(0.0, None), Fmi2Status::Ok);
    // SAFETY: a live component in the state these calls expect.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), Fmi2Status::Ok);
        fmi2ExitInitializationMode(f.c)
    }
}

#[test]
fn an_impossible_disc_or_bore_is_refused_with_the_loaders_message() {
    let dir = std::env::temp_dir().join(format!("drc-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = Geometry::engine_scale();
    let mut ip = good.clone();
    ip.discs[2].ip_kg_m2 = 3.0 * ip.discs[2].id_kg_m2;
    let mut mass = good.clone();
    mass.discs[3].width_m *= 0.5;
    let mut bore = good.clone();
    bore.casing.as_mut().unwrap().beam.elements[0].inner_diameter_m = 0.29;
    let cases = [
        (
            "ip.json",
            ip.to_json(),
            vec!["disc 3", "HP compressor", "Ip <= 2 Id"],
        ),
        (
            "mass.json",
            mass.to_json(),
            vec!["disc 4", "HP turbine", "m <= rho pi R_o^2 w"],
        ),
        (
            "bore.json",
            bore.to_json(),
            vec!["rub casing node 2", "inner radius 0.145 m", "R_d + c + e"],
        ),
        ("good.json", good.to_json(), vec![]),
    ];
    for (name, text, needles) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let f = Fmu::table2("bounds");
        let st = start(&f, &path);
        let log = f.since(0);
        if needles.is_empty() {
            assert_eq!(st, Fmi2Status::Ok, "{name}: {log:?}");
            assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
            continue;
        }
        assert_eq!(st, Fmi2Status::Error, "{name}: {log:?}");
        assert!(
            logged(
                &log,
                Fmi2Status::Error,
                &[&["fmi2ExitInitializationMode", name][..], &needles].concat()
            ),
            "{name}: {log:?}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
