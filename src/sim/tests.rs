//! Unit tests of the simulation that need its private constructor.

use super::*;
use crate::model::Geometry;

/// A DOF with no mass, stiffness or damping (its rows and columns zeroed in a crafted
/// model) makes the effective matrix singular there: the message names its node and DOF.
#[test]
fn a_singular_effective_matrix_names_the_node_and_dof() {
    let config = SimConfig::new(Geometry::default_model());
    let mut model = Model::build(
        &config.geometry,
        ModelOptions {
            casing: config.casing,
            torsion: config.torsion,
        },
    )
    .unwrap();
    let i = model.layout.free_dof(Structure::Lp, 4, Dof::Uy).unwrap();
    for a in [
        &mut model.m,
        &mut model.k,
        &mut model.c,
        &mut model.g_lp,
        &mut model.g_hp,
    ] {
        for j in 0..a.ncols() {
            a[(i, j)] = 0.0;
            a[(j, i)] = 0.0;
        }
    }
    let inputs = InputValues::from_geometry(&config.geometry, [100.0, -170.0]);
    let Err(e) = Simulation::with_model(config, model, 0.0, inputs) else {
        panic!("a singular effective matrix must be refused");
    };
    let SimError::SingularPivot {
        structure,
        node,
        dof,
        value,
        ..
    } = e
    else {
        panic!("not a pivot error: {e}");
    };
    assert_eq!(
        (structure, node, dof, value),
        (Structure::Lp, 4, Dof::Uy, 0.0)
    );
    let msg = e.to_string();
    assert!(msg.contains("(LP node 5, uy) is 0.000e0"), "{msg}");
    assert!(msg.contains("`solver.step`"), "{msg}");
}
