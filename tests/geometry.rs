//! Loading and validating geometry files: every error names the field and the value.

use dual_rotor_casing::model::geometry::{DEFAULT_GEOMETRY_JSON, MAX_ELEMENTS, MAX_FILE_BYTES};
use dual_rotor_casing::model::{Geometry, GeometryError};
use serde_json::Value;

fn edit(f: impl FnOnce(&mut Value)) -> Result<Geometry, GeometryError> {
    let mut v: Value = serde_json::from_str(DEFAULT_GEOMETRY_JSON).unwrap();
    f(&mut v);
    Geometry::from_json(&v.to_string())
}

fn message(r: Result<Geometry, GeometryError>) -> String {
    r.expect_err("the edit must be rejected").to_string()
}

#[test]
fn default_geometry_loads_and_round_trips() {
    let g = Geometry::default_model();
    assert_eq!(g.node_count(dual_rotor_casing::model::Structure::Lp), 14);
    assert_eq!(g.node_count(dual_rotor_casing::model::Structure::Hp), 7);
    assert_eq!(
        g.node_count(dual_rotor_casing::model::Structure::Casing),
        16
    );
    let again = Geometry::from_json(&g.to_json()).unwrap();
    assert_eq!(g, again);
}

#[test]
fn negative_diameter_names_field_and_value() {
    let m = message(edit(|v| {
        v["lp"]["elements"][1]["outer_diameter_m"] = (-0.1).into()
    }));
    assert!(
        m.contains("lp.elements[1].outer_diameter_m") && m.contains("-0.1"),
        "{m}"
    );
}

#[test]
fn inner_diameter_not_below_outer() {
    let m = message(edit(|v| {
        v["hp"]["elements"][0]["inner_diameter_m"] = 0.5.into()
    }));
    assert!(
        m.contains("hp.elements[0].inner_diameter_m") && m.contains("0.5"),
        "{m}"
    );
}

#[test]
fn node_out_of_range() {
    let m = message(edit(|v| v["discs"][2]["node"] = 99.into()));
    assert!(
        m.contains("discs[2].node") && m.contains("99") && m.contains("1..=7"),
        "{m}"
    );
    let m = message(edit(|v| v["bearings"][0]["b"]["node"] = 0.into()));
    assert!(m.contains("bearings[0].b.node") && m.contains('0'), "{m}");
}

#[test]
fn bearing_across_planes_is_rejected() {
    // b1 joins LP node 2 (z = 0.08 m) to casing node 3 (z = 0.08 m); casing node 4 is elsewhere.
    let m = message(edit(|v| v["bearings"][0]["b"]["node"] = 4.into()));
    assert!(
        m.contains("bearings[0].b.node") && m.contains("z = 0.16"),
        "{m}"
    );
}

#[test]
fn unknown_and_missing_fields_are_named() {
    let m = message(edit(|v| v["lp"]["elements"][0]["lenght_m"] = 0.08.into()));
    assert!(m.contains("lenght_m"), "{m}");
    let m = message(edit(|v| {
        v["damping"]
            .as_object_mut()
            .unwrap()
            .remove("rayleigh_beta_s");
    }));
    assert!(m.contains("rayleigh_beta_s"), "{m}");
}

#[test]
fn nan_like_and_bad_material_values() {
    let m = message(edit(|v| v["materials"]["steel"]["E_Pa"] = 0.into()));
    assert!(m.contains("materials.steel.E_Pa") && m.contains('0'), "{m}");
    let m = message(edit(|v| v["materials"]["steel"]["nu"] = 0.7.into()));
    assert!(m.contains("materials.steel.nu") && m.contains("0.7"), "{m}");
    let m = message(edit(|v| v["lp"]["material"] = "unobtainium".into()));
    assert!(
        m.contains("lp.material") && m.contains("unobtainium"),
        "{m}"
    );
}

#[test]
fn rub_pair_checks() {
    let m = message(edit(|v| v["rub"]["casing_node"] = 5.into()));
    assert!(m.contains("rub.casing_node") && m.contains('5'), "{m}");
    let m = message(edit(|v| v["rub"]["clearance_m"] = (-1e-4).into()));
    assert!(
        m.contains("rub.clearance_m") && m.contains("-0.0001"),
        "{m}"
    );
    let m = message(edit(|v| v["rub"]["disc"] = 9.into()));
    assert!(m.contains("rub.disc") && m.contains('9'), "{m}");
}

#[test]
fn drive_clamped_torsion_needs_drive_node() {
    let m = message(edit(|v| {
        v["hp"].as_object_mut().unwrap().remove("drive_node");
    }));
    assert!(m.contains("hp.drive_node"), "{m}");
}

#[test]
fn syntax_error_and_missing_file() {
    let e = Geometry::from_json("{ \"title\": ").unwrap_err();
    assert!(matches!(e, GeometryError::Parse { .. }), "{e}");
    let e = Geometry::from_file(std::path::Path::new("/nonexistent/geometry.json")).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/geometry.json"), "{e}");
}

#[test]
fn refinement_maps_nodes() {
    let g = Geometry::default_model();
    let f = g.refined(2);
    let z = g.node_z(dual_rotor_casing::model::Structure::Lp);
    let zf = f.node_z(dual_rotor_casing::model::Structure::Lp);
    assert_eq!(zf.len(), 2 * z.len() - 1);
    for (i, zi) in z.iter().enumerate() {
        assert!((zf[2 * i] - zi).abs() < 1e-12);
    }
    // Discs, bearings and the rub pair keep their axial positions.
    f.validate().unwrap();
    for (a, b) in g.discs.iter().zip(&f.discs) {
        let za = g.node_z(a.structure)[a.node - 1];
        let zb = f.node_z(b.structure)[b.node - 1];
        assert!((za - zb).abs() < 1e-12);
    }
}

#[test]
fn absurd_element_counts_are_rejected_before_any_allocation() {
    // 10^15 elements would be 10^15 node coordinates in `node_z`; the count is refused first.
    let m = message(edit(|v| {
        v["lp"]["elements"][1]["count"] = 1_000_000_000_000_000_u64.into()
    }));
    assert!(
        m.contains("lp.elements[1].count") && m.contains("1000000000000000") && m.contains("1000"),
        "{m}"
    );
    // Counts that overflow usize when added up are caught too.
    let m = message(edit(|v| {
        v["lp"]["elements"][0]["count"] = (usize::MAX as u64).into();
        v["lp"]["elements"][1]["count"] = (usize::MAX as u64).into();
    }));
    assert!(m.contains("count"), "{m}");
    // The limit counts all structures together: 1000 elements are allowed, 1001 are not.
    let g = Geometry::default_model();
    let total: usize = [
        &g.lp,
        g.hp.as_ref().unwrap(),
        &g.casing.as_ref().unwrap().beam,
    ]
    .iter()
    .flat_map(|b| b.elements.iter().map(|e| e.count))
    .sum();
    let casing_last = g
        .casing
        .as_ref()
        .unwrap()
        .beam
        .elements
        .last()
        .unwrap()
        .count;
    let room = MAX_ELEMENTS - total;
    let at_limit = edit(|v| v["casing"]["elements"][0]["count"] = (casing_last + room).into());
    // The casing gets longer, so its rub node may move; only the count check matters here.
    if let Err(e) = &at_limit {
        assert!(!e.to_string().contains("elements in all"), "{e}");
    }
    let m = message(edit(|v| {
        v["casing"]["elements"][0]["count"] = (casing_last + room + 1).into()
    }));
    assert!(m.contains("casing.elements[0].count"), "{m}");
}

#[test]
fn only_regular_files_of_bounded_size_are_read() {
    let e = Geometry::from_file(std::path::Path::new("/dev/zero")).unwrap_err();
    assert!(e.to_string().contains("not a regular file"), "{e}");
    let e = Geometry::from_file(std::path::Path::new("/tmp")).unwrap_err();
    assert!(e.to_string().contains("not a regular file"), "{e}");
    let dir = std::env::temp_dir().join(format!("drc-geometry-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.json");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(MAX_FILE_BYTES + 1).unwrap();
    let e = Geometry::from_file(&big).unwrap_err();
    assert!(e.to_string().contains("larger than"), "{e}");
    let ok = dir.join("ok.json");
    std::fs::write(&ok, DEFAULT_GEOMETRY_JSON).unwrap();
    assert_eq!(Geometry::from_file(&ok).unwrap(), Geometry::default_model());
    std::fs::remove_dir_all(&dir).unwrap();
}
