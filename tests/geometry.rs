//! Loading and validating geometry files: every error names the field and the value.

use dual_rotor_casing::model::bounds::{self, BOUND_TOLERANCE, BoundsError, DiscBound};
use dual_rotor_casing::model::geometry::{
    DEFAULT_GEOMETRY_JSON, DiscSpec, ENGINE_SCALE_GEOMETRY_JSON, MAX_ELEMENTS, MAX_FILE_BYTES,
};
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

/// Beam elements of all three structures together.
fn element_count(g: &Geometry) -> usize {
    [
        &g.lp,
        g.hp.as_ref().unwrap(),
        &g.casing.as_ref().unwrap().beam,
    ]
    .iter()
    .flat_map(|b| b.elements.iter().map(|e| e.count))
    .sum()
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
    let total = element_count(&g);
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
    // The casing's last entry gets the spare elements: its length grows, every existing node
    // (the rub node, the mounts, the bearings) keeps its position, so the geometry is valid.
    let at_limit = edit(|v| {
        let last = v["casing"]["elements"].as_array().unwrap().len() - 1;
        v["casing"]["elements"][last]["count"] = (casing_last + room).into()
    })
    .expect("MAX_ELEMENTS elements in all are allowed");
    assert_eq!(element_count(&at_limit), MAX_ELEMENTS);
    let m = message(edit(|v| {
        let last = v["casing"]["elements"].as_array().unwrap().len() - 1;
        v["casing"]["elements"][last]["count"] = (casing_last + room + 1).into()
    }));
    assert!(
        m.contains("casing.elements[") && m.contains("more than 1000 elements in all"),
        "{m}"
    );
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

// ---------------------------------------------------------------------------------------------
// Physical bounds (src/model/bounds.rs): discs that cannot exist, the rub radius, the bore.
// ---------------------------------------------------------------------------------------------

/// The engine-scale geometry with an edit (its discs, rub radius and bore meet every bound).
fn edit_engine(f: impl FnOnce(&mut Value)) -> Result<Geometry, GeometryError> {
    let mut v: Value = serde_json::from_str(ENGINE_SCALE_GEOMETRY_JSON).unwrap();
    f(&mut v);
    Geometry::from_json(&v.to_string())
}

fn engine_disc(k: usize) -> DiscSpec {
    Geometry::engine_scale().discs[k].clone()
}

fn bounds_error(r: Result<Geometry, GeometryError>) -> BoundsError {
    match r {
        Err(GeometryError::Bounds(b)) => *b,
        other => panic!("expected a bounds error, got {other:?}"),
    }
}

#[test]
fn a_disc_with_ip_above_twice_id_is_refused_naming_disc_bound_and_values() {
    let d = engine_disc(2);
    let ip = 2.5 * d.id_kg_m2;
    let r = edit_engine(|v| v["discs"][2]["Ip_kg_m2"] = ip.into());
    let m = message(r.clone());
    for needle in [
        "disc 3",
        &d.name,
        "Ip <= 2 Id",
        &format!("Ip = {ip} kg m^2"),
        &format!("2 Id = {} kg m^2", 2.0 * d.id_kg_m2),
    ] {
        assert!(m.contains(needle), "`{needle}` not in: {m}");
    }
    let e = bounds_error(r);
    assert!(matches!(
        e,
        BoundsError::Disc {
            disc: 3,
            bound: DiscBound::PolarAtMostTwiceDiametral,
            ..
        }
    ));
}

#[test]
fn a_disc_whose_mass_lies_outside_its_outer_radius_is_refused() {
    // R_o 10 % below the gyration radius sqrt(Ip / m): Ip = m R_o^2 / 0.81 > m R_o^2.
    let d = engine_disc(1);
    let r_o = 0.9 * (d.ip_kg_m2 / d.mass_kg).sqrt();
    let r = edit_engine(|v| v["discs"][1]["outer_radius_m"] = r_o.into());
    let m = message(r.clone());
    for needle in [
        "disc 2",
        &d.name,
        "Ip <= m R_o^2",
        &format!("Ip = {} kg m^2", d.ip_kg_m2),
        &format!("m R_o^2 = {} kg m^2", d.mass_kg * r_o * r_o),
        &format!("R_o = {r_o} m"),
    ] {
        assert!(m.contains(needle), "`{needle}` not in: {m}");
    }
    assert!(matches!(
        bounds_error(r),
        BoundsError::Disc {
            disc: 2,
            bound: DiscBound::PolarWithinOuterRadius,
            ..
        }
    ));
}

#[test]
fn a_disc_heavier_than_its_envelope_of_material_is_refused() {
    // Half the width of the uniform disc of this mass: m = 2 rho pi R_o^2 w.
    let g = Geometry::engine_scale();
    let d = &g.discs[3];
    let rho = g.materials[&d.material].rho_kg_per_m3;
    let full = d.mass_kg / (rho * std::f64::consts::PI * d.outer_radius_m.powi(2));
    let w = 0.5 * full;
    let r = edit_engine(|v| v["discs"][3]["width_m"] = w.into());
    let m = message(r.clone());
    let limit = rho * std::f64::consts::PI * d.outer_radius_m.powi(2) * w;
    for needle in [
        "disc 4",
        d.name.as_str(),
        "m <= rho pi R_o^2 w",
        &format!("m = {} kg", d.mass_kg),
        &format!("rho pi R_o^2 w = {limit} kg"),
        &format!("w = {w} m"),
        &d.material,
    ] {
        assert!(m.contains(needle), "`{needle}` not in: {m}");
    }
    assert!(matches!(
        bounds_error(r),
        BoundsError::Disc {
            disc: 4,
            bound: DiscBound::MassWithinEnvelope,
            ..
        }
    ));
    // A lighter material for the same envelope: titanium (4430 kg/m^3) instead of the
    // nickel alloy (8200) puts the disc's mass outside it too.
    let m = message(edit_engine(|v| {
        v["discs"][3]["material"] = "titanium".into()
    }));
    assert!(
        m.contains("m <= rho pi R_o^2 w") && m.contains("4430"),
        "{m}"
    );
}

#[test]
fn a_thin_disc_with_ip_exactly_twice_id_passes() {
    // The tolerance is relative and tiny: Ip = 2 Id exactly passes, 1e-8 above it does not.
    for k in 0..4 {
        let d = engine_disc(k);
        edit_engine(|v| v["discs"][k]["Ip_kg_m2"] = (2.0 * d.id_kg_m2).into()).unwrap();
        let e = bounds_error(edit_engine(|v| {
            v["discs"][k]["Ip_kg_m2"] = (2.0 * d.id_kg_m2 * (1.0 + 1e-8)).into()
        }));
        assert!(
            matches!(e, BoundsError::Disc { bound: DiscBound::PolarAtMostTwiceDiametral, disc, .. } if disc == k + 1),
            "{e}"
        );
    }
    assert_eq!(BOUND_TOLERANCE, 1e-9);
}

#[test]
fn the_rub_radius_is_the_rub_discs_outer_radius() {
    let g = Geometry::engine_scale();
    let rub = g.rub.as_ref().unwrap();
    assert_eq!(rub.disc_radius_m, g.discs[rub.disc - 1].outer_radius_m);
    let r = edit_engine(|v| v["rub"]["disc_radius_m"] = 0.2.into());
    let m = message(r.clone());
    assert!(
        m.contains("rub.disc_radius_m = 0.2 m")
            && m.contains("disc 1")
            && m.contains(&format!("outer_radius_m = {} m", g.discs[0].outer_radius_m)),
        "{m}"
    );
    assert!(matches!(
        bounds_error(r),
        BoundsError::RubRadius { disc: 1, .. }
    ));
    // A rub disc larger than the rub radius is refused the same way.
    let m = message(edit_engine(|v| {
        v["discs"][0]["outer_radius_m"] = 0.25.into()
    }));
    assert!(m.contains("outer_radius_m = 0.25 m"), "{m}");
}

#[test]
fn a_casing_bore_that_does_not_enclose_the_rub_disc_is_refused() {
    let g = Geometry::engine_scale();
    let rub = g.rub.clone().unwrap();
    let circle =
        rub.disc_radius_m + rub.clearance_m + rub.casing_offset_x_m.hypot(rub.casing_offset_y_m);
    // The shipped bore at the rub node is the rub circle itself (within the tolerance).
    let bore = bounds::bore_radius(&g, rub.casing_node).unwrap();
    assert!((bore - circle).abs() <= 1e-9 * circle, "{bore} vs {circle}");
    // The old engine-scale casing: a 145 mm bore around the 233.1 mm rub disc.
    let r = edit_engine(|v| {
        v["casing"]["elements"][0]["outer_diameter_m"] = 0.3.into();
        v["casing"]["elements"][0]["inner_diameter_m"] = 0.29.into();
    });
    let m = message(r.clone());
    for needle in [
        "rub casing node 2",
        "inner radius 0.145 m",
        &format!("R_d + c + e = {circle} m"),
        "R_d = 0.2331 m",
        "c = 0.0001 m",
        "e = 0.00008 m",
    ] {
        assert!(m.contains(needle), "`{needle}` not in: {m}");
    }
    match bounds_error(r) {
        BoundsError::CasingBore {
            casing_node,
            bore_radius,
            ..
        } => assert_eq!((casing_node, bore_radius), (2, 0.145)),
        e => panic!("{e}"),
    }
    // The rub law's bore R_d + c + e is the rub parameters': a larger clearance (as a sweep or
    // a liner sets it) is not refused, a bore just below the disc's radius is.
    edit_engine(|v| v["rub"]["clearance_m"] = 2e-3.into()).unwrap();
    let m = message(edit_engine(|v| {
        v["casing"]["elements"][0]["inner_diameter_m"] = (2.0 * 0.2330).into();
    }));
    assert!(m.contains("does not enclose the rub disc"), "{m}");
    assert!(m.contains("R_d = 0.2331 m"), "{m}");
    // The point-mass variant has no bore: removing it changes nothing; the beam casing that
    // every file carries is what is checked.
    edit_engine(|v| {
        v["casing"].as_object_mut().unwrap().remove("point_mass");
    })
    .unwrap();
}

#[test]
fn every_geometry_file_in_data_passes_the_bounds() {
    // Every JSON file in data/ with the keys of a geometry (`lp`, `discs`) loads: the shipped
    // geometries, whatever their number.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data");
    let mut checked = Vec::new();
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "json") {
            continue;
        }
        let v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
        if v.get("lp").is_none() || v.get("discs").is_none() {
            continue;
        }
        if let Err(e) = Geometry::from_file(&p) {
            panic!("{}: {e}", p.display());
        }
        checked.push(p.file_name().unwrap().to_string_lossy().into_owned());
    }
    checked.sort();
    for shipped in ["default-geometry.json", "engine-scale-geometry.json"] {
        assert!(checked.iter().any(|c| c == shipped), "{checked:?}");
    }
}
