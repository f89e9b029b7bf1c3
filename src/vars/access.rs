//! Get and set by variable on a running simulation: outputs, and the inputs and tunable rub
//! settings it owns, through its accessors and setters. Exhaustive matches, so that a new
//! variable needs its accessor.

use super::default_geometry;
use super::table::{Axis, Comp, Input, Output, Part, Rotor, Tunable};
use super::value::Value;
use crate::model::{Dof, Structure};
use crate::sim::{SimError, Simulation};

fn structure(r: Rotor) -> Structure {
    match r {
        Rotor::Lp => Structure::Lp,
        Rotor::Hp => Structure::Hp,
    }
}

fn spool(r: Rotor) -> usize {
    match r {
        Rotor::Lp => 0,
        Rotor::Hp => 1,
    }
}

fn axis(a: Axis) -> usize {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
    }
}

/// The value of an output now.
pub fn output(sim: &Simulation, o: Output) -> Value {
    let node = |s: Structure, n: usize, c: Comp| match c {
        Comp::Ux => sim.node_value(s, n, Dof::Ux, 0),
        Comp::Uy => sim.node_value(s, n, Dof::Uy, 0),
        Comp::Rz => sim.node_value(s, n, Dof::Rz, 0),
        Comp::Ax => sim.node_value(s, n, Dof::Ux, 2),
        Comp::Ay => sim.node_value(s, n, Dof::Uy, 2),
    };
    let rub = sim.rub_state();
    Value::Real(match o {
        Output::Node(p, n, c) => {
            let s = match p {
                Part::Lp => Structure::Lp,
                Part::Hp => Structure::Hp,
                Part::Casing => Structure::Casing,
            };
            node(s, n, c)
        }
        Output::Disc(k, c) => sim
            .model()
            .discs
            .get(k)
            .map_or(0.0, |d| node(d.structure, d.node, c)),
        Output::RubPenetration => rub.penetration,
        Output::RubNormalForce => rub.normal_force,
        Output::RubFrictionForce => rub.friction_force,
        Output::RubDiscForce(a) => rub.force[axis(a)],
        Output::RubContact => return Value::Boolean(rub.in_contact),
        Output::RubSlidingVelocity => rub.sliding_velocity,
        Output::BearingForce(j, a) => {
            // The interface numbers the bearings of the default geometry; the model may
            // order them otherwise.
            let name = default_geometry().bearings.get(j).map(|b| &b.name);
            sim.model()
                .bearings
                .iter()
                .position(|b| Some(&b.name) == name)
                .map_or(0.0, |i| sim.bearing_force(i)[axis(a)])
        }
        Output::RubTorque(r) => sim.rub_torque(structure(r)),
        Output::DriveTorque(r) => sim.drive_torque(structure(r)),
        Output::Angle(r) => sim.angle(structure(r)),
        Output::VibrationEnergy => sim.energy(),
        Output::DampingPower => sim.damping_power(),
        Output::UnbalanceTorque(k) => sim.unbalance_torque(k),
    })
}

/// An input's value as the importer set it (the start of its ramp when a derivative was set:
/// fmi2GetReal of an input returns what fmi2SetReal gave, not an extrapolation).
pub fn input(sim: &Simulation, i: Input) -> Value {
    let now = sim.held_inputs();
    Value::Real(match i {
        Input::Speed(r) => now.speed[spool(r)],
        Input::Unbalance(k) => now.unbalance.get(k).copied().unwrap_or(0.0),
    })
}

/// A tunable rub setting's value now.
pub fn tunable(sim: &Simulation, t: Tunable) -> Value {
    let rub = sim.rub_settings();
    let law = &rub.law;
    Value::Real(match t {
        Tunable::RubEnabled => return Value::Boolean(rub.enabled),
        Tunable::RubStiffness => law.stiffness,
        Tunable::RubFriction => law.friction,
        Tunable::RubClearance => law.clearance,
        Tunable::RubOffset(a) => law.offset[axis(a)],
        Tunable::RubRegularisation => law.regularisation,
    })
}

/// Set an input from the simulation's time on (a set value holds: its rate is zeroed).
pub fn set_input(sim: &mut Simulation, i: Input, v: &Value) -> Result<(), SimError> {
    let x = v.real().unwrap_or(f64::NAN);
    match i {
        Input::Speed(r) => sim.set_speed(structure(r), x),
        Input::Unbalance(k) => sim.set_unbalance(k, x),
    }
}

/// Set an input's rate from the simulation's time on.
pub fn set_rate(sim: &mut Simulation, i: Input, rate: f64) -> Result<(), SimError> {
    match i {
        Input::Speed(r) => sim.set_speed_rate(structure(r), rate),
        Input::Unbalance(k) => sim.set_unbalance_rate(k, rate),
    }
}

/// Set a tunable rub setting from the simulation's time on.
pub fn set_tunable(sim: &mut Simulation, t: Tunable, v: &Value) -> Result<(), SimError> {
    let mut rub = sim.rub_settings();
    let x = v.real().unwrap_or(f64::NAN);
    let law = &mut rub.law;
    match t {
        Tunable::RubEnabled => rub.enabled = matches!(v, Value::Boolean(true)),
        Tunable::RubStiffness => law.stiffness = x,
        Tunable::RubFriction => law.friction = x,
        Tunable::RubClearance => law.clearance = x,
        Tunable::RubOffset(a) => law.offset[axis(a)] = x,
        Tunable::RubRegularisation => law.regularisation = x,
    }
    sim.set_rub_settings(rub)
}
