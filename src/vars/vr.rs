//! Value references: explicit and stable, one block per family of variables, so that adding a
//! node, a disc or a bearing shifts no other variable's reference (`modelDescription/README.md`
//! states the same policy for users). Numbers are 1-based like the names (`lp.node[3]`).
//!
//! | block | variables | reference |
//! |---|---|---|
//! | 1-9 | `lp.speed`, `hp.speed` | 1, 2 |
//! | 11-99 | `disc[k].unbalance` | 10 + k |
//! | 100-199 | tunable parameters (the rub law) | 100 + item |
//! | 200-299 | fixed scalar parameters (damping, solver, casing, torsion, geometry, coupling) | 200 + item |
//! | 301-399 | `disc[k].unbalance_phase` | 300 + k |
//! | 410-999 | `bearing[j].kxx, kyy, cxx, cyy` | 400 + 10 j + 0..3 |
//! | 1010-1999 | `lp.node[i].ux, uy, rz` | 1000 + 10 i + component |
//! | 2010-2999 | `hp.node[i].ux, uy, rz` | 2000 + 10 i + component |
//! | 3010-3999 | `casing.node[i].ux, uy, ax, ay` | 3000 + 10 i + component |
//! | 4010-4999 | `disc[k].ux, uy, rz`, `.unbalance_torque` | 4000 + 10 k + component, + 5 |
//! | 5000-5099 | rub outputs | 5000 + item |
//! | 5100-5199 | `lp/hp.rub_torque`, `.drive_torque`, `.angle` | 5100 + 10 family + spool |
//! | 5200-5299 | `model.vibration_energy`, `model.damping_power` | 5200, 5201 |
//! | 6010-6999 | `bearing[j].fx, fy` | 6000 + 10 j + axis |
//!
//! Components: ux 0, uy 1, rz 2, ax 3, ay 4. Axes: x 0, y 1. Spools: LP 0, HP 1. Within a
//! block new items take the next free number; existing numbers never change. Import-free apart
//! from the variable kinds, so that `build.rs` compiles it too.

use super::spec::{Axis, Comp, Fixed, Input, Output, Part, Rotor, Sizes, Tunable, Var};

/// The largest sizes whose variables the blocks hold.
pub const CAPACITY: Sizes = Sizes {
    lp_nodes: 99,
    hp_nodes: 99,
    casing_nodes: 99,
    discs: 89,
    bearings: 59,
};

/// Whether every variable of an interface of these sizes has a reference in its block.
pub fn fits(s: &Sizes) -> bool {
    s.lp_nodes <= CAPACITY.lp_nodes
        && s.hp_nodes <= CAPACITY.hp_nodes
        && s.casing_nodes <= CAPACITY.casing_nodes
        && s.discs <= CAPACITY.discs
        && s.bearings <= CAPACITY.bearings
}

fn spool(r: Rotor) -> u32 {
    match r {
        Rotor::Lp => 0,
        Rotor::Hp => 1,
    }
}

fn axis(a: Axis) -> u32 {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
    }
}

fn component(c: Comp) -> u32 {
    match c {
        Comp::Ux => 0,
        Comp::Uy => 1,
        Comp::Rz => 2,
        Comp::Ax => 3,
        Comp::Ay => 4,
    }
}

/// The 1-based number of a 0-based index, as in the names.
fn nr(i: usize) -> u32 {
    i as u32 + 1
}

/// The value reference of a variable.
pub fn value_reference(var: Var) -> u32 {
    match var {
        Var::Input(i) => match i {
            Input::Speed(r) => 1 + spool(r),
            Input::Unbalance(k) => 10 + nr(k),
        },
        Var::Tunable(t) => {
            100 + match t {
                Tunable::RubEnabled => 0,
                Tunable::RubStiffness => 1,
                Tunable::RubFriction => 2,
                Tunable::RubClearance => 3,
                Tunable::RubOffset(a) => 4 + axis(a),
                Tunable::RubRegularisation => 6,
            }
        }
        Var::Fixed(f) => match f {
            Fixed::RayleighAlpha => 200,
            Fixed::RayleighBeta => 201,
            Fixed::SolverStep => 202,
            Fixed::SolverHhtAlpha => 203,
            Fixed::SolverStartSteady => 204,
            Fixed::CasingModel => 205,
            Fixed::TorsionBoundary => 206,
            Fixed::Geometry => 207,
            Fixed::UnbalanceCoupling => 208,
            Fixed::SolverModes => 209,
            Fixed::UnbalancePhase(k) => 300 + nr(k),
            Fixed::BearingStiffness(j, a) => 400 + 10 * nr(j) + axis(a),
            Fixed::BearingDamping(j, a) => 400 + 10 * nr(j) + 2 + axis(a),
        },
        Var::Output(o) => match o {
            Output::Node(p, i, c) => {
                let block = match p {
                    Part::Lp => 1000,
                    Part::Hp => 2000,
                    Part::Casing => 3000,
                };
                block + 10 * nr(i) + component(c)
            }
            Output::Disc(k, c) => 4000 + 10 * nr(k) + component(c),
            Output::RubPenetration => 5000,
            Output::RubNormalForce => 5001,
            Output::RubFrictionForce => 5002,
            Output::RubDiscForce(a) => 5003 + axis(a),
            Output::RubContact => 5005,
            Output::RubSlidingVelocity => 5006,
            Output::RubTorque(r) => 5100 + spool(r),
            Output::DriveTorque(r) => 5110 + spool(r),
            Output::Angle(r) => 5120 + spool(r),
            Output::VibrationEnergy => 5200,
            Output::DampingPower => 5201,
            Output::UnbalanceTorque(k) => 4000 + 10 * nr(k) + 5,
            Output::BearingForce(j, a) => 6000 + 10 * nr(j) + axis(a),
        },
    }
}
