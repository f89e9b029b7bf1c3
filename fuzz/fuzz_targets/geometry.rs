//! Arbitrary bytes into the geometry loader. Whatever the validator accepts must build: every
//! casing variant and torsion condition either assembles or returns an error, and a small
//! accepted model also starts a simulation at the Table 2 speeds and takes ten internal steps,
//! without a panic (libfuzzer-sys aborts on any panic, so it is reported as a crash).
//!
//! The validator bounds the element count ([`MAX_ELEMENTS`]); the assembly is dense, so the
//! builds here are limited further to keep each run short: models above [`BUILD_ELEMENTS`]
//! elements are only validated, above [`SIM_ELEMENTS`] not simulated.

#![no_main]

use dual_rotor_casing::model::geometry::MAX_ELEMENTS;
use dual_rotor_casing::model::{CasingModel, Geometry, Model, ModelOptions, Structure, TorsionBc};
use dual_rotor_casing::sim::{InputValues, SimConfig, Simulation};
use libfuzzer_sys::fuzz_target;

/// Largest model assembled here (the default has 34 elements).
const BUILD_ELEMENTS: usize = 120;
/// Largest model simulated here.
const SIM_ELEMENTS: usize = 60;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(g) = Geometry::from_json(text) else {
        return;
    };
    let elements: usize = Structure::ALL
        .iter()
        .filter_map(|&s| g.beam(s))
        .flat_map(|b| b.elements.iter().map(|e| e.count))
        .sum();
    assert!(elements <= MAX_ELEMENTS, "{elements} elements validated");
    if elements > BUILD_ELEMENTS {
        return;
    }
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    for casing in [CasingModel::Beam, CasingModel::PointMass] {
        for torsion in [TorsionBc::DriveClamped, TorsionBc::FreeFree] {
            let Ok(model) = Model::build(&g, ModelOptions { casing, torsion }) else {
                continue;
            };
            assert!(model.n() > 0);
            if elements > SIM_ELEMENTS {
                continue;
            }
            let mut cfg = SimConfig::new(g.clone());
            cfg.casing = casing;
            cfg.torsion = torsion;
            let inputs = InputValues::from_geometry(&cfg.geometry, [w, -1.7 * w]);
            if let Ok(mut sim) = Simulation::new(cfg, 0.0, inputs) {
                let _ = sim.advance(10.0 * sim.config().step);
            }
        }
    }
});
