//! The default dual-rotor-casing model against the paper (Ma et al. 2018) and against itself:
//! Table 1 frequencies (a calibration: the shipped geometries were fitted to them), the Table 2
//! rub case, Campbell behaviour and mesh convergence. Claims
//! that hold for both shipped geometries (the default paper-fit one and the engine-scale one)
//! are checked on both, each with its own design tolerance.

use dual_rotor_casing::analysis::campbell::{campbell, speed_range};
use dual_rotor_casing::analysis::modal::{ModeType, Speeds, Whirl, first_modes, modes};
use dual_rotor_casing::analysis::response::unbalance_response;
use dual_rotor_casing::model::{CasingModel, Geometry, Model, ModelOptions, Structure, TorsionBc};

/// Ma et al. (2018), Table 1, MATLAB column (Hz, 0 rev/min).
const TABLE1: [f64; 6] = [24.277, 35.002, 35.002, 74.714, 94.122, 94.122];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The shipped geometries with their undamped Table 1 design tolerance: the default
/// (paper-fit) design is within 0.14 %, under the 0.3 % it was designed to; the engine-scale
/// design within 0.04 %, under 0.1 %.
fn shipped() -> [(&'static str, Geometry, f64); 2] {
    [
        ("default", Geometry::default_model(), 3e-3),
        ("engine-scale", Geometry::engine_scale(), 1e-3),
    ]
}

fn build(g: &Geometry) -> Model {
    Model::build(g, ModelOptions::from_geometry(g)).unwrap()
}

#[test]
fn first_six_frequencies_match_table1_within_3_percent() {
    for (name, g, undamped_tol) in shipped() {
        first_six_match_table1(name, &build(&g), undamped_tol);
    }
}

fn first_six_match_table1(name: &str, model: &Model, undamped_tol: f64) {
    let m = first_modes(model, Speeds::from_rpm_ratio(0.0, -1.7), 6).unwrap();
    assert_eq!(m.len(), 6);
    // The same model without damping gives the undamped natural frequencies.
    let mut undamped_model = model.clone();
    undamped_model.c = faer::Mat::zeros(model.n(), model.n());
    let u = first_modes(&undamped_model, Speeds::from_rpm_ratio(0.0, -1.7), 6).unwrap();
    for ((mode, undamped), paper) in m.iter().zip(&u).zip(TABLE1) {
        // The paper's 3 % is its own MATLAB-versus-ANSYS agreement; the shipped geometries were
        // designed to land far closer, so 3 % is the spec for the damped frequencies and
        // `undamped_tol` the design for the undamped ones.
        assert!(
            rel(mode.frequency_hz, paper) < 0.03,
            "{name}: {} vs {paper}",
            mode.frequency_hz
        );
        assert!(
            rel(undamped.frequency_hz, paper) < undamped_tol,
            "{name}: undamped {} vs {paper}",
            undamped.frequency_hz
        );
        assert_eq!(
            (mode.mode_type, mode.structure),
            (undamped.mode_type, undamped.structure)
        );
    }
    // Single modes are the torsion modes of LP and HP.
    assert_eq!(
        (m[0].mode_type, m[0].structure, m[0].whirl),
        (ModeType::Torsional, Structure::Lp, Whirl::None)
    );
    assert_eq!(
        (m[3].mode_type, m[3].structure, m[3].whirl),
        (ModeType::Torsional, Structure::Hp, Whirl::None)
    );
    // Pairs are pairs: equal frequency at rest (isotropic bearings), one forward, one backward.
    for (a, b) in [(1, 2), (4, 5)] {
        assert_eq!(m[a].mode_type, ModeType::Lateral);
        assert_eq!(m[b].mode_type, ModeType::Lateral);
        assert!(rel(m[a].frequency_hz, m[b].frequency_hz) < 1e-8);
        let mut w = [m[a].whirl, m[b].whirl];
        w.sort_by_key(|x| *x as u8);
        assert_eq!(w, [Whirl::Forward, Whirl::Backward]);
    }
}

#[test]
fn rub_disc_is_not_tied_to_the_casing_node_opposite_it() {
    let model = Model::default_model();
    let rub = model.rub.expect("the default model has a rub pair");
    let disc = &model.discs[rub.disc];
    assert_eq!(disc.structure, Structure::Lp);
    assert_eq!(disc.node, 0, "disc 1 is the LP compressor at the front");
    for b in &model.bearings {
        let ends = [Some(b.a), b.b];
        assert!(
            !ends.contains(&Some((disc.structure, disc.node))),
            "bearing {} sits on the rub disc's node",
            b.name
        );
    }
}

#[test]
fn table2_case_rubs_in_the_linear_response() {
    // Ma et al. (2018) Table 2: 3000 rev/min, eta = -1.7, U = 156e-6 kg m on every disc,
    // clearance c = 1e-4 m. The linear whirl of disc 1 relative to the casing must exceed c.
    let model = Model::default_model();
    let r = unbalance_response(&model, Speeds::from_rpm_ratio(3000.0, -1.7)).unwrap();
    let (amp, z) = r.rub_relative_amplitude(&model).unwrap();
    let c = model.geometry.rub.as_ref().unwrap().clearance_m;
    assert_eq!(c, 1e-4);
    assert!(
        amp > c,
        "relative amplitude {amp} m does not exceed the clearance {c} m"
    );
    assert_eq!(z, 0.0);
}

#[test]
fn torsion_frequencies_are_flat_and_whirl_splits_with_speed() {
    // How far the first pair splits by 3000 rev/min depends on the discs' polar inertia: the
    // default design has weak gyroscopics (it puts the LP line's first forward resonance near
    // 2300 rev/min): with eta = -1.7 its forward mode rises from 35.00 Hz to a maximum of
    // 38.73 Hz at 2500 rev/min and then falls to 38.59 Hz at 3000 (the counter-rotating HP
    // turbine disc's gyroscopics, Ip 0.142 kg m2, take over), so there it rises monotonically
    // only up to 2500 rev/min; the engine-scale discs rise over the whole range.
    for (name, g, rise, forward_rises_to) in [
        ("default", Geometry::default_model(), 1.1, 2500.0),
        ("engine-scale", Geometry::engine_scale(), 1.2, 3000.0),
    ] {
        flat_torsion_and_whirl_split(name, &build(&g), rise, forward_rises_to);
    }
}

/// `forward_rises_to`: the speed (rev/min) up to which the first forward mode must rise
/// monotonically with eta = -1.7 (with +1.7 it must rise over the whole range).
fn flat_torsion_and_whirl_split(name: &str, model: &Model, rise: f64, forward_rises_to: f64) {
    for eta in [1.7, -1.7] {
        let pts = campbell(model, eta, &speed_range(0.0, 3000.0, 250.0), 8).unwrap();
        let torsion = |k: usize, s: Structure| -> Vec<f64> {
            pts.iter()
                .map(|p| {
                    p.modes
                        .iter()
                        .filter(|m| m.mode_type == ModeType::Torsional && m.structure == s)
                        .map(|m| m.frequency_hz)
                        .nth(k)
                        .unwrap()
                })
                .collect()
        };
        for s in [Structure::Lp, Structure::Hp] {
            let f = torsion(0, s);
            for v in &f {
                // Linear torsion does not couple to the gyroscopic (lateral) terms at all.
                assert!(rel(*v, f[0]) < 1e-9, "{name}: {s} torsion moves: {f:?}");
            }
        }
        // The first lateral pair: backward falls, forward rises, monotonically with speed.
        let first = |w: Whirl| -> Vec<f64> {
            pts.iter()
                .map(|p| {
                    p.modes
                        .iter()
                        .find(|m| m.mode_type == ModeType::Lateral && m.whirl == w)
                        .unwrap()
                        .frequency_hz
                })
                .collect()
        };
        let (fw, bw) = (first(Whirl::Forward), first(Whirl::Backward));
        let rises_to = if eta < 0.0 { forward_rises_to } else { 3000.0 };
        for i in 1..pts.len() {
            assert!(
                fw[i] > fw[i - 1] || 250.0 * i as f64 > rises_to,
                "{name} eta {eta}: forward not rising up to {rises_to} rev/min: {fw:?}"
            );
            assert!(
                bw[i] < bw[i - 1],
                "{name} eta {eta}: backward not falling: {bw:?}"
            );
        }
        assert!(
            fw.last().unwrap() / fw[0] > rise && bw.last().unwrap() / bw[0] < 0.8,
            "{name} eta {eta}: forward {fw:?}, backward {bw:?}"
        );
    }
}

#[test]
fn co_and_counter_rotation_give_different_diagrams() {
    let model = Model::default_model();
    let rpm = [3000.0];
    let co = campbell(&model, 1.7, &rpm, 10).unwrap();
    let counter = campbell(&model, -1.7, &rpm, 10).unwrap();
    let diff = co[0]
        .modes
        .iter()
        .zip(&counter[0].modes)
        .map(|(a, b)| rel(a.frequency_hz, b.frequency_hz))
        .fold(0.0, f64::max);
    assert!(diff > 0.05, "largest relative difference {diff}");
    // At rest the speed ratio cannot matter.
    let a = campbell(&model, 1.7, &[0.0], 10).unwrap();
    let b = campbell(&model, -1.7, &[0.0], 10).unwrap();
    for (x, y) in a[0].modes.iter().zip(&b[0].modes) {
        assert!(rel(x.frequency_hz, y.frequency_hz) < 1e-9);
    }
}

/// What the README states for splitting every element of the default geometry in two: the
/// first six frequencies change by less than 0.001 % (the largest change this test prints,
/// 2.6e-6 when it was written, rounded up).
const MESH_WITHIN: f64 = 1e-5;

#[test]
fn mesh_refinement_changes_first_six_by_less_than_the_documented_0_001_percent() {
    let g = Geometry::default_model();
    let coarse = Model::build(&g, ModelOptions::from_geometry(&g)).unwrap();
    let fine_g = g.refined(2);
    let fine = Model::build(&fine_g, ModelOptions::from_geometry(&fine_g)).unwrap();
    assert_eq!(fine.elements.len(), 2 * coarse.elements.len());
    let mut worst: f64 = 0.0;
    for speed in [0.0, 3000.0] {
        let s = Speeds::from_rpm_ratio(speed, -1.7);
        let a = first_modes(&coarse, s, 6).unwrap();
        let b = first_modes(&fine, s, 6).unwrap();
        for (x, y) in a.iter().zip(&b) {
            let d = rel(x.frequency_hz, y.frequency_hz);
            worst = worst.max(d);
            assert!(
                d < MESH_WITHIN,
                "{speed} rpm: {} -> {} Hz",
                x.frequency_hz,
                y.frequency_hz
            );
            assert_eq!((x.mode_type, x.structure), (y.mode_type, y.structure));
        }
    }
    eprintln!("splitting every element in two: largest change of the first six {worst:.2e}");
}

#[test]
fn free_free_torsion_option_has_no_rigid_body_mode() {
    for (name, g, _) in shipped() {
        free_free_torsion(name, &g);
    }
}

fn free_free_torsion(name: &str, g: &Geometry) {
    let model = Model::build(
        g,
        ModelOptions {
            casing: CasingModel::Beam,
            torsion: TorsionBc::FreeFree,
        },
    )
    .unwrap();
    let m = modes(&model, Speeds::from_rpm_ratio(0.0, 1.7)).unwrap();
    assert!(
        m[0].frequency_hz > 1.0,
        "{name}: a rigid-body mode survived: {} Hz",
        m[0].frequency_hz
    );
    // Independent estimates: the two LP discs on the massless shaft, torsional stiffness of the
    // elements in series, omega^2 = k (1/Ip1 + 1/Ip2). The shaft's own polar inertia lowers the
    // FE value, so the FE lies below that estimate, and above the same estimate with the
    // shaft's whole polar inertia lumped half on each disc (more inertia where the mode moves
    // most). The engine-scale discs carry far more inertia than the shaft, so there the FE
    // lies within 3 % of the first estimate; the default's light LP turbine drum (Ip
    // 0.00085 kg m2, the shaft 0.00047) puts it 3.4 % below.
    let steel = &g.materials["steel"];
    let shear = steel.e_pa / (2.0 * (1.0 + steel.nu.unwrap()));
    let polar = |e: &dual_rotor_casing::model::geometry::ElementSpec| {
        std::f64::consts::PI / 32.0 * (e.outer_diameter_m.powi(4) - e.inner_diameter_m.powi(4))
    };
    let flexibility: f64 =
        g.lp.elements
            .iter()
            .map(|e| e.count as f64 * e.length_m / (shear * polar(e)))
            .sum();
    let shaft: f64 =
        g.lp.elements
            .iter()
            .map(|e| e.count as f64 * e.length_m * steel.rho_kg_per_m3 * polar(e))
            .sum();
    let (ip1, ip2) = (g.discs[0].ip_kg_m2, g.discs[1].ip_kg_m2);
    let hz = |a: f64, b: f64| ((1.0 / a + 1.0 / b) / flexibility).sqrt() / std::f64::consts::TAU;
    let (estimate, lumped) = (hz(ip1, ip2), hz(ip1 + shaft / 2.0, ip2 + shaft / 2.0));
    let lp_t = m
        .iter()
        .find(|x| x.mode_type == ModeType::Torsional && x.structure == Structure::Lp)
        .unwrap();
    let f = lp_t.eigenvalue.norm() / (2.0 * std::f64::consts::PI);
    assert!(
        f < estimate && f > lumped,
        "{name}: LP free-free torsion {f} Hz, estimates {lumped} and {estimate} Hz"
    );
    if name == "engine-scale" {
        assert!(
            f > 0.97 * estimate,
            "{name}: LP free-free torsion {f} Hz, estimate {estimate} Hz"
        );
    }
    assert_eq!(model.n(), build(g).n() + 2);
}

#[test]
fn point_mass_casing_variant() {
    let g = Geometry::default_model();
    let model = Model::build(
        &g,
        ModelOptions {
            casing: CasingModel::PointMass,
            torsion: TorsionBc::DriveClamped,
        },
    )
    .unwrap();
    let casing = model.layout.structure(Structure::Casing).unwrap();
    assert_eq!((casing.nodes(), casing.dofs_per_node), (1, 2));
    // The rotor bearings go to ground; only the point mass's own mount touches the casing.
    for b in &model.bearings {
        if b.a.0 != Structure::Casing {
            assert!(
                b.b.is_none() || b.b.unwrap().0 != Structure::Casing,
                "{}",
                b.name
            );
        }
    }
    // The point mass's translational mode: m = 43.65 kg on 2 x 119.2 MN/m, sqrt(k/m)/2pi.
    let pm = g.casing.as_ref().unwrap().point_mass.as_ref().unwrap();
    let expect = (pm.kxx_N_per_m / pm.mass_kg).sqrt() / (2.0 * std::f64::consts::PI);
    let m = modes(&model, Speeds::from_rpm_ratio(0.0, 1.7)).unwrap();
    let casing_modes: Vec<f64> = m
        .iter()
        .filter(|x| x.structure == Structure::Casing)
        .map(|x| x.eigenvalue.norm() / (2.0 * std::f64::consts::PI))
        .collect();
    assert_eq!(casing_modes.len(), 2);
    for f in casing_modes {
        // Nothing but the point mass's own springs acts on it.
        assert!(rel(f, expect) < 1e-6, "{f} vs {expect}");
    }
    let r = unbalance_response(&model, Speeds::from_rpm_ratio(3000.0, -1.7)).unwrap();
    assert!(r.rub_relative_amplitude(&model).unwrap().0.is_finite());
}

#[test]
fn assembled_matrices_have_the_expected_symmetries() {
    let model = Model::default_model();
    let n = model.n();
    let scale = |a: &faer::Mat<f64>| (0..n).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
    let (sm, sk, sc) = (scale(&model.m), scale(&model.k), scale(&model.c));
    let sg = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| model.g_lp[(i, j)].abs())
        .fold(0.0, f64::max);
    for i in 0..n {
        for j in 0..n {
            assert!((model.m[(i, j)] - model.m[(j, i)]).abs() <= 1e-14 * sm);
            assert!((model.k[(i, j)] - model.k[(j, i)]).abs() <= 1e-14 * sk);
            assert!((model.c[(i, j)] - model.c[(j, i)]).abs() <= 1e-14 * sc);
            assert!((model.g_lp[(i, j)] + model.g_lp[(j, i)]).abs() <= 1e-14 * sg);
            assert!((model.g_hp[(i, j)] + model.g_hp[(j, i)]).abs() <= 1e-14 * sg);
        }
    }
    assert!(
        model.m.llt(faer::Side::Lower).is_ok(),
        "M is not positive definite"
    );
    assert!(
        model.k.llt(faer::Side::Lower).is_ok(),
        "K is not positive definite (grounded, clamped)"
    );
    // The DOF count: LP 14 x 5 + HP 7 x 5 + casing 16 x 4 = 169, less the two clamped torsion DOFs.
    assert_eq!(model.layout.n_full, 169);
    assert_eq!(n, 167);
}
