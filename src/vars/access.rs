//! Get and set by variable: outputs read from the simulation, inputs and tunable parameters
//! applied to a running one. Exhaustive matches, so that a new variable needs its accessor.

use super::default_geometry;
use super::table::{Axis, Comp, Input, Output, Part, Rotor, Tunable, Var};
use super::value::Value;
use crate::model::{Dof, Structure};
use crate::sim::Simulation;

fn structure(r: Rotor) -> Structure {
    match r {
        Rotor::Lp => Structure::Lp,
        Rotor::Hp => Structure::Hp,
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
            .model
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
            sim.model
                .bearings
                .iter()
                .position(|b| Some(&b.name) == name)
                .map_or(0.0, |i| sim.bearing_force(i)[axis(a)])
        }
        Output::RubTorque(r) => sim.rub_torque(structure(r)),
        Output::DriveTorque(r) => sim.drive_torque(structure(r)),
        Output::Angle(r) => sim.state.phi[axis_of(r)],
        Output::VibrationEnergy => sim.energy(),
    })
}

fn axis_of(r: Rotor) -> usize {
    match r {
        Rotor::Lp => 0,
        Rotor::Hp => 1,
    }
}

/// Apply an input or a tunable parameter to a running simulation at time `t`. A set input
/// holds from `t` on; the other spool's ramp is re-based at `t`.
pub fn apply(sim: &mut Simulation, t: f64, var: Var, v: &Value) {
    match (var, v) {
        (Var::Input(Input::Speed(r)), Value::Real(x)) => {
            let mut speed = sim.inputs.speed;
            let mut rate = sim.inputs.speed_rate;
            for k in 0..2 {
                speed[k] += rate[k] * (t - sim.inputs.t_set);
            }
            speed[axis_of(r)] = *x;
            rate[axis_of(r)] = 0.0;
            sim.set_speeds(t, speed, rate);
        }
        (Var::Input(Input::Unbalance(k)), Value::Real(x)) => sim.set_unbalance(k, t, *x),
        (Var::Tunable(p), v) => {
            let x = v.real().unwrap_or(f64::NAN);
            let law = &mut sim.rub.law;
            match p {
                Tunable::RubEnabled => {
                    sim.rub.enabled = matches!(v, Value::Boolean(true)) && sim.model.rub.is_some()
                }
                Tunable::RubStiffness => law.stiffness = x,
                Tunable::RubFriction => law.friction = x,
                Tunable::RubClearance => law.clearance = x,
                Tunable::RubOffset(a) => law.offset[axis(a)] = x,
                Tunable::RubRegularisation => law.regularisation = x,
            }
        }
        (Var::Input(_), Value::Integer(_) | Value::Boolean(_) | Value::Str(_))
        | (Var::Fixed(_) | Var::Output(_), _) => return,
    }
    sim.mark_inputs_changed();
}

/// Apply a new rate of an input to a running simulation at time `t`.
pub fn apply_rate(sim: &mut Simulation, t: f64, input: Input, rate: f64) {
    match input {
        Input::Speed(r) => {
            let mut speed = sim.inputs.speed;
            let mut rates = sim.inputs.speed_rate;
            for k in 0..2 {
                speed[k] += rates[k] * (t - sim.inputs.t_set);
            }
            rates[axis_of(r)] = rate;
            sim.set_speeds(t, speed, rates);
        }
        Input::Unbalance(k) => sim.set_unbalance_rate(k, t, rate),
    }
}
