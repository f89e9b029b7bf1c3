//! Canonical models shared by tests, benchmarks and docs: the default dual-rotor-casing system
//! and small single-rotor cases with published or closed-form answers.

use std::collections::BTreeMap;

use super::geometry::{
    Attachment, BeamSpec, BearingSpec, DampingSpec, DiscSpec, ElementSpec, EndSpec, Geometry,
    MaterialSpec, Structure, TorsionBc,
};

/// Density of [`DISC_MATERIAL`], the steel of the sample discs that give no envelope of their
/// own (kg/m^3).
pub const DISC_STEEL_DENSITY: f64 = 7850.0;

/// Name of the material entry that [`single_rotor`] adds for the discs of [`disc`].
pub const DISC_MATERIAL: &str = "disc steel";

/// A geometry with only an LP rotor: uniform elements, no damping, free-free torsion.
/// Add discs and bearings with [`disc`] and [`bearing_to_ground`]. The shaft's material is
/// `m`; the materials also hold [`DISC_MATERIAL`] (steel, 7850 kg/m^3) for the discs.
pub fn single_rotor(
    e: f64,
    g: f64,
    rho: f64,
    element_length: f64,
    elements: usize,
    od: f64,
    id: f64,
) -> Geometry {
    let mut materials = BTreeMap::new();
    materials.insert(
        "m".to_string(),
        MaterialSpec {
            e_pa: e,
            nu: None,
            g_pa: Some(g),
            rho_kg_per_m3: rho,
        },
    );
    materials.insert(
        DISC_MATERIAL.to_string(),
        MaterialSpec {
            e_pa: 206e9,
            nu: Some(0.3),
            g_pa: None,
            rho_kg_per_m3: DISC_STEEL_DENSITY,
        },
    );
    Geometry {
        title: "single rotor".into(),
        notes: Vec::new(),
        materials,
        lp: BeamSpec {
            material: "m".into(),
            z_start_m: 0.0,
            drive_node: None,
            elements: vec![ElementSpec {
                count: elements,
                length_m: element_length,
                outer_diameter_m: od,
                inner_diameter_m: id,
            }],
        },
        hp: None,
        casing: None,
        discs: Vec::new(),
        bearings: Vec::new(),
        damping: DampingSpec {
            rayleigh_alpha_per_s: 0.0,
            rayleigh_beta_s: 0.0,
        },
        torsion: TorsionBc::FreeFree,
        rub: None,
    }
}

/// A rigid disc on the LP rotor at 1-based `node`. Its envelope is that of the uniform steel
/// ([`DISC_MATERIAL`]) disc with this mass and polar inertia: Ip = m R_o^2 / 2 gives the outer
/// radius, m = rho pi R_o^2 w the width (so a disc with Ip <= 2 Id meets every bound). Give a
/// published envelope with [`with_envelope`].
pub fn disc(node: usize, mass: f64, id: f64, ip: f64) -> DiscSpec {
    let outer_radius = (2.0 * ip / mass).sqrt();
    DiscSpec {
        name: format!("disc at node {node}"),
        structure: Structure::Lp,
        node,
        mass_kg: mass,
        id_kg_m2: id,
        ip_kg_m2: ip,
        outer_radius_m: outer_radius,
        width_m: mass / (DISC_STEEL_DENSITY * std::f64::consts::PI * outer_radius * outer_radius),
        material: DISC_MATERIAL.into(),
        unbalance_kg_m: 0.0,
        unbalance_phase_rad: 0.0,
    }
}

/// The disc `d` with the envelope outer radius, width and material (a name in the geometry's
/// `materials`).
pub fn with_envelope(d: DiscSpec, outer_radius: f64, width: f64, material: &str) -> DiscSpec {
    DiscSpec {
        outer_radius_m: outer_radius,
        width_m: width,
        material: material.into(),
        ..d
    }
}

/// An undamped bearing from LP `node` to ground with stiffnesses kxx, kyy.
pub fn bearing_to_ground(node: usize, kxx: f64, kyy: f64) -> BearingSpec {
    BearingSpec {
        name: format!("bearing at node {node}"),
        a: EndSpec {
            structure: Attachment::Lp,
            node: Some(node),
        },
        b: EndSpec {
            structure: Attachment::Ground,
            node: None,
        },
        kxx_N_per_m: kxx,
        kyy_N_per_m: kyy,
        kxy_N_per_m: 0.0,
        kyx_N_per_m: 0.0,
        cxx_N_s_per_m: 0.0,
        cyy_N_s_per_m: 0.0,
        cxy_N_s_per_m: 0.0,
        cyx_N_s_per_m: 0.0,
    }
}

/// The 0.28 m disc of Friswell et al. (2010), section 5.9: Do 0.28, Di 0.05, width 0.07 m, of
/// the shaft's steel (material `m`), m 32.59 kg, Ip 0.3296, Id 0.1781 kg m^2.
fn friswell_small_disc(node: usize) -> DiscSpec {
    with_envelope(disc(node, 32.59, 0.1781, 0.3296), 0.14, 0.07, "m")
}

/// The 0.35 m disc of Friswell et al. (2010), section 5.9: Do 0.35, Di 0.05, width 0.07 m, of
/// the shaft's steel (material `m`), m 51.52 kg, Ip 0.805, Id 0.4235 kg m^2.
fn friswell_large_disc(node: usize) -> DiscSpec {
    with_envelope(disc(node, 51.52, 0.4235, 0.805), 0.175, 0.07, "m")
}

/// Friswell, Penny, Garvey, Lees, "Dynamics of Rotating Machines" (2010), example 5.9.1:
/// shaft 1.5 m, d = 0.05 m, 6 elements, E = 211 GPa, G = 81.2 GPa, rho = 7810 kg/m^3; discs at
/// 0.5 m (Do 0.28 m, m 32.59 kg, Ip 0.3296, Id 0.1781) and 1.0 m (Do 0.35 m, 51.52 kg, 0.805,
/// 0.4235), both 0.07 m wide; bearings of 1 MN/m at both ends. `elements` must be a multiple of
/// 3 (the discs sit on nodes).
pub fn friswell_5_9_1(elements: usize, kxx: f64, kyy: f64) -> Geometry {
    assert!(
        elements.is_multiple_of(3),
        "elements must be a multiple of 3"
    );
    let mut g = single_rotor(
        211e9,
        81.2e9,
        7810.0,
        1.5 / elements as f64,
        elements,
        0.05,
        0.0,
    );
    g.discs.push(friswell_small_disc(elements / 3 + 1));
    g.discs.push(friswell_large_disc(2 * elements / 3 + 1));
    g.bearings.push(bearing_to_ground(1, kxx, kyy));
    g.bearings.push(bearing_to_ground(elements + 1, kxx, kyy));
    g
}

/// Friswell et al. (2010) example 5.9.9, the overhung rotor: the 5.9.1 shaft with bearings of
/// 10 MN/m at 0 and 1.0 m and one disc, the 0.35 m disc (51.52 kg, Ip 0.805, Id 0.4235), at
/// the free end 1.5 m. 6 elements.
pub fn friswell_5_9_9() -> Geometry {
    let mut g = single_rotor(211e9, 81.2e9, 7810.0, 0.25, 6, 0.05, 0.0);
    g.discs.push(friswell_large_disc(7));
    g.bearings.push(bearing_to_ground(1, 10e6, 10e6));
    g.bearings.push(bearing_to_ground(5, 10e6, 10e6));
    g
}
