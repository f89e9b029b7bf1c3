//! Resource locations and geometry files: the URI forms importers pass (`file:///abs`,
//! `file:/abs`, `file://localhost/abs`, `%20` for spaces, a trailing slash or none, NULL), a
//! resources folder without the geometry file, a missing or malformed geometry file.

use std::path::{Path, PathBuf};

use dual_rotor_casing::fmi2::ffi::Fmi2Status;
use dual_rotor_casing::fmi2::fmi2ExitInitializationMode;
use dual_rotor_casing::fmi2::harness::{Args, Entry, Fmu, logged};
use dual_rotor_casing::model::Geometry;

/// A fresh folder `<tmp>/drc resources <tag> <pid>/with space/resources` (spaces on purpose),
/// removed on drop.
struct Dir(PathBuf);

impl Dir {
    fn new(tag: &str) -> Self {
        let root = std::env::temp_dir().join(format!("drc resources {tag} {}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let dir = root.join("with space").join("resources");
        std::fs::create_dir_all(&dir).unwrap();
        Dir(dir)
    }
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(self.0.parent().unwrap().parent().unwrap());
    }
}

/// The default geometry with stiffer bearings: its response differs from the bundled one, so a
/// run shows which file was read.
fn stiffer_geometry() -> String {
    let mut g = Geometry::default_model();
    for b in &mut g.bearings {
        b.kxx_N_per_m *= 1.5;
        b.kyy_N_per_m *= 1.5;
    }
    g.to_json()
}

fn encode(p: &Path) -> String {
    p.to_str().unwrap().replace(' ', "%20")
}

/// Instantiate with `uri`, set `geometry` if given, initialise; the status of
/// fmi2ExitInitializationMode and the instance.
fn start(uri: Option<&str>, geometry: Option<&str>) -> (Fmi2Status, Fmu) {
    let f = Fmu::with(&Args {
        name: Some("resources"),
        resources: uri,
        ..Args::default()
    })
    .with_table2_speeds();
    if let Some(g) = geometry {
        assert_eq!(f.set_string("model.geometry", g), Fmi2Status::Ok);
    }
    assert_eq!(f.setup(0.0, None), Fmi2Status::Ok);
    unsafe {
        assert_eq!(
            dual_rotor_casing::fmi2::fmi2EnterInitializationMode(f.c),
            Fmi2Status::Ok
        );
        (fmi2ExitInitializationMode(f.c), f)
    }
}

/// 50 steps of 1 ms; disc 1's ux at the end, as bits.
fn response(f: &Fmu) -> u64 {
    for k in 0..50 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), Fmi2Status::Ok);
    }
    f.get("disc[1].ux").to_bits()
}

fn run(uri: Option<&str>, geometry: Option<&str>) -> (u64, Vec<Entry>) {
    let (st, f) = start(uri, geometry);
    assert_eq!(st, Fmi2Status::Ok, "{uri:?} {geometry:?}: {:?}", f.since(0));
    (response(&f), f.since(0))
}

#[test]
fn every_uri_form_reads_the_geometry_in_resources() {
    let dir = Dir::new("forms");
    dir.write("default-geometry.json", &stiffer_geometry());
    let (bundled, _) = run(None, None);
    let p = dir.0.to_str().unwrap().to_string();
    let e = encode(&dir.0);
    let forms = [
        format!("file://{e}"),
        format!("file://{e}/"),
        format!("file:{e}"),
        format!("file:{e}/"),
        format!("file://localhost{e}"),
        format!("file://localhost{e}/"),
        // Unencoded spaces, as some importers pass them.
        format!("file://{p}/"),
    ];
    let mut first = None;
    for uri in &forms {
        let (r, log) = run(Some(uri), None);
        assert!(!logged(&log, Fmi2Status::Warning, &[]), "{uri}: {log:?}");
        assert_ne!(r, bundled, "{uri}: the bundled geometry was used");
        assert_eq!(*first.get_or_insert(r), r, "{uri}");
    }
}

#[test]
fn without_a_geometry_file_the_bundled_default_serves_unless_another_is_named() {
    let (bundled, log) = run(None, None);
    assert!(log.is_empty(), "NULL resource location: {log:?}");
    let (r, log) = run(Some(""), None);
    assert_eq!(r, bundled);
    assert!(log.is_empty(), "empty resource location: {log:?}");
    let dir = Dir::new("empty");
    let uri = format!("file://{}", encode(&dir.0));
    // With a warning: a resources folder without the file (the FMU was repacked without it),
    // a URI that is no file URI (warned at instantiation and when the geometry is needed).
    for (uri, needles) in [
        (
            uri.as_str(),
            ["default-geometry.json does not exist", "bundled"],
        ),
        (
            "http://example.org/resources",
            ["fmi2Instantiate", "not a file: URI"],
        ),
    ] {
        let (r, log) = run(Some(uri), None);
        assert_eq!(r, bundled, "{uri}");
        assert!(logged(&log, Fmi2Status::Warning, &needles), "{log:?}");
    }
    // An absolute path needs no resource location.
    let (r, _) = run(
        None,
        Some(
            &dir.write("mine.json", &stiffer_geometry())
                .to_string_lossy(),
        ),
    );
    assert_ne!(r, bundled);
    // Another file name does need one, or the file.
    for (uri, needles) in [
        (
            None,
            &[
                "`model.geometry` = \"mine.json\"",
                "fmuResourceLocation is NULL",
                "absolute path",
            ][..],
        ),
        (
            Some("http://example.org/r"),
            &["`model.geometry` = \"mine.json\"", "not a file: URI"][..],
        ),
    ] {
        let (st, f) = start(uri, Some("mine.json"));
        assert_eq!(st, Fmi2Status::Error, "{uri:?}");
        let log = f.since(0);
        assert!(logged(&log, Fmi2Status::Error, needles), "{log:?}");
        assert_eq!(f.reset(), Fmi2Status::Ok);
    }
}

#[test]
fn a_missing_or_malformed_geometry_file_is_an_error_that_names_it() {
    let dir = Dir::new("bad");
    let uri = format!("file://{}/", encode(&dir.0));
    dir.write("broken.json", "{ \"lp\": [1, 2");
    let mut wrong_size = Geometry::default_model();
    wrong_size.discs.pop();
    dir.write("three-discs.json", &wrong_size.to_json());
    let absent = dir.0.join("absent.json");
    let cases: [(Option<&str>, String, &[&str]); 5] = [
        (
            Some(&uri),
            "absent.json".into(),
            &[
                "`model.geometry` = \"absent.json\"",
                "cannot read",
                "with space/resources/absent.json",
            ],
        ),
        (
            None,
            absent.to_string_lossy().into(),
            &["cannot read", "absent.json"],
        ),
        (
            Some(&uri),
            "broken.json".into(),
            &[
                "`model.geometry` = \"broken.json\"",
                "not valid",
                "broken.json",
            ],
        ),
        (
            Some(&uri),
            "three-discs.json".into(),
            &["three-discs.json", "4 discs"],
        ),
        (Some(&uri), "default-geometry.json".into(), &[]),
    ];
    for (uri, name, needles) in cases {
        let (st, f) = start(uri, Some(&name));
        let log = f.since(0);
        if needles.is_empty() {
            // The default name in a folder without it: the bundled copy.
            assert_eq!(st, Fmi2Status::Ok, "{log:?}");
            continue;
        }
        assert_eq!(st, Fmi2Status::Error, "{name}");
        assert!(
            logged(
                &log,
                Fmi2Status::Error,
                &[&["fmi2ExitInitializationMode"], needles].concat()
            ),
            "{log:?}"
        );
        // The error state is left with fmi2Reset; the default geometry then serves.
        assert_eq!(f.reset(), Fmi2Status::Ok);
        f.init(0.0, None);
        assert_eq!(f.step(0.0, 1e-3), Fmi2Status::Ok);
    }
    // A malformed default-geometry.json in resources is not replaced silently.
    dir.write("default-geometry.json", "not json");
    let (st, f) = start(Some(&uri), None);
    assert_eq!(st, Fmi2Status::Error);
    assert!(logged(
        &f.since(0),
        Fmi2Status::Error,
        &["default-geometry.json", "not valid"]
    ));
}
