//! Frequency-domain unbalance response against the closed-form Jeffcott rotor.

mod common;
use common::analytic::jeffcott_unbalance_amplitude;

use dual_rotor_casing::analysis::modal::Speeds;
use dual_rotor_casing::analysis::response::{peak_radius, unbalance_response};
use dual_rotor_casing::fe::Section;
use dual_rotor_casing::model::{Model, ModelOptions, Structure, samples};
use faer::c64;

const E: f64 = 211e9;
const G: f64 = 81.2e9;
const L: f64 = 1.0;
const D: f64 = 0.03;
const MASS: f64 = 10.0;
const KB: f64 = 5e7;
const ALPHA: f64 = 2.0;
const U: f64 = 1e-4;

/// Jeffcott rotor: near-massless shaft (rho = 1e-3 kg/m^3, 5.6e-4 g in all), disc of 10 kg at
/// mid-span, bearings of 50 MN/m at the ends, mass-proportional damping only, so the disc sees
/// c = alpha m.
fn jeffcott() -> (Model, f64) {
    let mut g = samples::single_rotor(E, G, 1e-3, L / 4.0, 4, D, 0.0);
    let mut d = samples::disc(3, MASS, 1e-6, 2e-6);
    d.unbalance_kg_m = U;
    g.discs.push(d);
    g.bearings.push(samples::bearing_to_ground(1, KB, KB));
    g.bearings.push(samples::bearing_to_ground(5, KB, KB));
    g.damping.rayleigh_alpha_per_s = ALPHA;
    let model = Model::build(&g, ModelOptions::from_geometry(&g)).unwrap();
    // Static stiffness at the disc: Timoshenko shaft under a central load (bending + shear,
    // Roark Table 8.1) in series with the two bearings, each carrying half the load.
    let s = Section { od: D, id: 0.0 };
    let kappa = s.cowper_kappa(E / (2.0 * G) - 1.0);
    let shaft = 1.0 / (L.powi(3) / (48.0 * E * s.inertia()) + L / (4.0 * kappa * G * s.area()));
    let k = 1.0 / (1.0 / shaft + 1.0 / (2.0 * KB));
    (model, k)
}

#[test]
fn jeffcott_unbalance_amplitude_matches_closed_form() {
    let (model, k) = jeffcott();
    let wn = (k / MASS).sqrt();
    for ratio in [0.3, 0.9, 1.0, 1.1, 2.5] {
        for sign in [1.0, -1.0] {
            let spin = sign * ratio * wn;
            let r = unbalance_response(&model, Speeds { lp: spin, hp: 0.0 }).unwrap();
            let rows = r.node_amplitudes(&model);
            let disc = rows
                .iter()
                .find(|x| x.structure == Structure::Lp && x.node == 3)
                .unwrap();
            let expect = jeffcott_unbalance_amplitude(k, MASS, ALPHA * MASS, U, spin.abs());
            // Shaft mass 5.6e-7 kg against 10 kg, and Rayleigh damping on the shaft's negligible
            // mass: the FE and the closed form agree to ~1e-6; 1e-4 leaves room for sampling
            // the peak (720 samples per revolution of a circular orbit: exact at t = 0).
            assert!(
                (disc.amplitude - expect).abs() < 1e-4 * expect,
                "Omega/wn = {ratio}, sign {sign}: {} vs {expect}",
                disc.amplitude
            );
        }
    }
}

#[test]
fn jeffcott_orbit_is_a_forward_circle_lagging_the_force() {
    let (model, k) = jeffcott();
    let wn = (k / MASS).sqrt();
    let n = model
        .layout
        .free_dof(Structure::Lp, 2, dual_rotor_casing::model::Dof::Ux)
        .unwrap();
    for spin in [0.5 * wn, 2.0 * wn] {
        let r = unbalance_response(&model, Speeds { lp: spin, hp: 0.0 }).unwrap();
        let (x, y) = (r.lp.x[n], r.lp.x[n + 1]);
        // Circular forward orbit: y = -i x.
        assert!((y + c64::new(0.0, 1.0) * x).norm() < 1e-9 * x.norm());
        // Phase lag of the response behind the force (phase 0): 0..pi, pi/2 at resonance.
        let lag = -x.arg();
        let expect = (ALPHA * MASS * spin).atan2(k - MASS * spin * spin);
        assert!((lag - expect).abs() < 1e-4, "{lag} vs {expect}");
    }
}

#[test]
fn peak_of_two_circular_whirls_is_the_sum_of_radii() {
    // Both orbits start at angle 0, so they line up at t = 0: the peak is r1 + r2.
    let a1 = [c64::new(2.0, 0.0), c64::new(0.0, -2.0)];
    let a2 = [c64::new(0.5, 0.0), c64::new(0.0, 0.5)];
    assert!((peak_radius(100.0, a1, 170.0, a2) - 2.5).abs() < 1e-12);
    // A single ellipse: the semi-major axis.
    let e = [c64::new(3.0, 0.0), c64::new(0.0, -1.0)];
    let p = peak_radius(50.0, e, 0.0, [c64::new(0.0, 0.0); 2]);
    assert!((p - 3.0).abs() < 1e-12);
}
