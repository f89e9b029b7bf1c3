//! THE variable table of the FMU: one entry per variable with its name, value reference,
//! type, causality, variability, unit, range and start value. `build.rs` renders
//! `modelDescription.xml` and the GUID from it; the FMI layer dispatches get/set on it.
//! Dependency-free apart from the sibling modules that `build.rs` compiles too (the geometry
//! for the start values, the limits, the value references and the ranges).
//!
//! Value references are explicit and stable (see [`super::vr`]): a new node, disc or bearing
//! shifts no other variable's reference. The order of the entries is that of
//! `<ModelVariables>`, whose 1-based indices `<ModelStructure>` uses; new variables go at the
//! end of their group. The committed `modelDescription/` copy makes any change visible in
//! review.

use super::geometry::Geometry;
use super::limits::DEFAULT_STEP;
use super::ranges::range;
use super::value::Value;
use super::vr::value_reference;

pub use super::spec::{
    Axis, BEARINGS, CASING_NODES, Causality, Comp, DEFAULT_STOP_TIME, DISCS, ENUMERATIONS, Fixed,
    HP_NODES, INTERFACE, Input, LOG_CATEGORIES, LP_NODES, MODEL_IDENTIFIER, Output, Part, Rotor,
    START_SPEEDS, Sizes, Tunable, Type, UNITS, UnitDef, Var, VarSpec, Variability,
};

struct Builder {
    vars: Vec<VarSpec>,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: String,
        var: Var,
        ty: Type,
        causality: Causality,
        variability: Variability,
        start: Option<Value>,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        description: String,
    ) {
        let index = self.vars.len();
        let vr = value_reference(var);
        self.vars.push(VarSpec {
            name,
            index,
            vr,
            var,
            ty,
            causality,
            variability,
            start,
            unit,
            display_unit,
            range: if matches!(ty, Type::Real | Type::Integer) {
                range(var)
            } else {
                None
            },
            description,
        });
    }
    #[allow(clippy::too_many_arguments)]
    fn param(
        &mut self,
        name: &str,
        var: Var,
        tunable: bool,
        start: f64,
        unit: Option<&'static str>,
        du: Option<&'static str>,
        d: &str,
    ) {
        let v = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name.into(),
            var,
            Type::Real,
            Causality::Parameter,
            v,
            Some(Value::Real(start)),
            unit,
            du,
            d.into(),
        );
    }
    fn out(
        &mut self,
        name: String,
        var: Var,
        unit: Option<&'static str>,
        du: Option<&'static str>,
        d: String,
    ) {
        self.push(
            name,
            var,
            Type::Real,
            Causality::Output,
            Variability::Continuous,
            None,
            unit,
            du,
            d,
        );
    }
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::X => "x",
        Axis::Y => "y",
    }
}

/// The whole table for an interface of these sizes, start values from `g` (the default
/// geometry; items beyond its sizes start at zero).
pub fn table(g: &Geometry, sizes: &Sizes) -> Vec<VarSpec> {
    let mut b = Builder { vars: Vec::new() };
    let rub = g.rub.as_ref();
    let r = |f: fn(&super::geometry::RubSpec) -> f64, default: f64| rub.map_or(default, f);

    // Inputs.
    for (rotor, start, name, what) in [
        (
            Rotor::Lp,
            START_SPEEDS[0],
            "lp.speed",
            "LP spool speed about +z, >= 0 (the LP spin defines +z)",
        ),
        (
            Rotor::Hp,
            START_SPEEDS[1],
            "hp.speed",
            "HP spool speed about +z (negative: counter-rotation)",
        ),
    ] {
        b.push(
            name.into(),
            Var::Input(Input::Speed(rotor)),
            Type::Real,
            Causality::Input,
            Variability::Continuous,
            Some(Value::Real(start)),
            Some("rad/s"),
            Some("rpm"),
            what.to_string(),
        );
    }
    for k in 0..sizes.discs {
        let start = g.discs.get(k).map_or(0.0, |d| d.unbalance_kg_m);
        b.push(
            format!("disc[{}].unbalance", k + 1),
            Var::Input(Input::Unbalance(k)),
            Type::Real,
            Causality::Input,
            Variability::Continuous,
            Some(Value::Real(start)),
            Some("kg.m"),
            None,
            format!(
                "unbalance m e of disc {} ({})",
                k + 1,
                g.discs.get(k).map_or("", |d| d.name.as_str())
            ),
        );
    }

    // Tunable rub parameters.
    b.push(
        "rub.enabled".into(),
        Var::Tunable(Tunable::RubEnabled),
        Type::Boolean,
        Causality::Parameter,
        Variability::Tunable,
        Some(Value::Boolean(rub.is_some())),
        None,
        None,
        "rub law between disc 1 and the casing on or off".into(),
    );
    b.param(
        "rub.stiffness",
        Var::Tunable(Tunable::RubStiffness),
        true,
        r(|x| x.stiffness_N_per_m, 8e6),
        Some("N/m"),
        None,
        "contact stiffness k_r",
    );
    b.param(
        "rub.friction",
        Var::Tunable(Tunable::RubFriction),
        true,
        r(|x| x.friction_coefficient, 0.3),
        None,
        None,
        "Coulomb friction coefficient mu",
    );
    b.param(
        "rub.clearance",
        Var::Tunable(Tunable::RubClearance),
        true,
        r(|x| x.clearance_m, 1e-4),
        Some("m"),
        Some("um"),
        "minimum gap c = R_c - R_d - e",
    );
    b.param(
        "rub.casing_offset_x",
        Var::Tunable(Tunable::RubOffset(Axis::X)),
        true,
        r(|x| x.casing_offset_x_m, 8e-5),
        Some("m"),
        Some("um"),
        "casing centre offset x_m: the bore centre sits at -(x_m, y_m) from the casing node, so the gap is smallest (c) towards +(x_m, y_m)",
    );
    b.param(
        "rub.casing_offset_y",
        Var::Tunable(Tunable::RubOffset(Axis::Y)),
        true,
        r(|x| x.casing_offset_y_m, 0.0),
        Some("m"),
        Some("um"),
        "casing centre offset y_m: the bore centre sits at -(x_m, y_m) from the casing node, so the gap is smallest (c) towards +(x_m, y_m)",
    );
    b.param(
        "rub.friction_regularisation",
        Var::Tunable(Tunable::RubRegularisation),
        true,
        r(|x| x.friction_regularisation_m_per_s, 0.01),
        Some("m/s"),
        None,
        "velocity scale v_eps of the friction sign v / sqrt(v^2 + v_eps^2)",
    );

    // Fixed structural parameters.
    for k in 0..sizes.discs {
        let start = g.discs.get(k).map_or(0.0, |d| d.unbalance_phase_rad);
        b.param(
            &format!("disc[{}].unbalance_phase", k + 1),
            Var::Fixed(Fixed::UnbalancePhase(k)),
            false,
            start,
            Some("rad"),
            Some("deg"),
            &format!(
                "phase of disc {}'s unbalance relative to its spool angle",
                k + 1
            ),
        );
    }
    for j in 0..sizes.bearings {
        let br = g.bearings.get(j);
        let name = br.map_or(String::new(), |x| x.name.clone());
        for a in [Axis::X, Axis::Y] {
            let k = br.map_or(0.0, |x| {
                if a == Axis::X {
                    x.kxx_N_per_m
                } else {
                    x.kyy_N_per_m
                }
            });
            b.param(
                &format!("bearing[{}].k{}{}", j + 1, axis_name(a), axis_name(a)),
                Var::Fixed(Fixed::BearingStiffness(j, a)),
                false,
                k,
                Some("N/m"),
                None,
                &format!(
                    "stiffness of bearing {} ({name}) in {}",
                    j + 1,
                    axis_name(a)
                ),
            );
        }
        for a in [Axis::X, Axis::Y] {
            let c = br.map_or(0.0, |x| {
                if a == Axis::X {
                    x.cxx_N_s_per_m
                } else {
                    x.cyy_N_s_per_m
                }
            });
            b.param(
                &format!("bearing[{}].c{}{}", j + 1, axis_name(a), axis_name(a)),
                Var::Fixed(Fixed::BearingDamping(j, a)),
                false,
                c,
                Some("N.s/m"),
                None,
                &format!("damping of bearing {} ({name}) in {}", j + 1, axis_name(a)),
            );
        }
    }
    b.param(
        "damping.alpha",
        Var::Fixed(Fixed::RayleighAlpha),
        false,
        g.damping.rayleigh_alpha_per_s,
        Some("1/s"),
        None,
        "Rayleigh damping alpha (C += alpha M)",
    );
    b.param(
        "damping.beta",
        Var::Fixed(Fixed::RayleighBeta),
        false,
        g.damping.rayleigh_beta_s,
        Some("s"),
        None,
        "Rayleigh damping beta (C += beta K)",
    );
    b.param(
        "solver.step",
        Var::Fixed(Fixed::SolverStep),
        false,
        DEFAULT_STEP,
        Some("s"),
        Some("ms"),
        "largest internal step of the implicit integrator (second order); at the default 1e-4 \
         s the Table 2 case's steady rub statistics are within 0.81 % of a 4x finer step and \
         its impact peaks from rest within 0.5 % of 1e-6 s (scripts/convergence.py)",
    );
    b.param(
        "solver.hht_alpha",
        Var::Fixed(Fixed::SolverHhtAlpha),
        false,
        0.0,
        None,
        None,
        "HHT alpha in [-1/3, 0]; 0 = Newmark average acceleration",
    );
    b.push(
        "solver.start_steady".into(),
        Var::Fixed(Fixed::SolverStartSteady),
        Type::Boolean,
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Boolean(false)),
        None,
        None,
        "start from the linear steady unbalance response instead of rest".into(),
    );
    b.push(
        "solver.modes".into(),
        Var::Fixed(Fixed::SolverModes),
        Type::Integer,
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Integer(0)),
        None,
        None,
        "reduced-order model: the number of fixed-interface modes of a Craig-Bampton model that \
         keeps every disc's ux, uy, rz, the rub casing node's ux, uy and the bearings' ends \
         physical; 0 = the full model (default); more modes than the model's interior DOFs is \
         an error; 24 reproduces the default geometry's Table 2 rub within 0.015 %"
            .into(),
    );
    b.push(
        "model.unbalance_coupling".into(),
        Var::Fixed(Fixed::UnbalanceCoupling),
        Type::Boolean,
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Boolean(true)),
        None,
        None,
        "the unbalances turn with their discs' twist and drive torsion, T_z = U (x'' sin psi - y'' cos psi); false: known loads on the rigid spool angle".into(),
    );
    b.push(
        "casing.model".into(),
        Var::Fixed(Fixed::CasingModel),
        Type::Enumeration("CasingModel"),
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Integer(1)),
        None,
        None,
        "casing variant".into(),
    );
    b.push(
        "torsion.boundary".into(),
        Var::Fixed(Fixed::TorsionBoundary),
        Type::Enumeration("TorsionBoundary"),
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Integer(
            if g.torsion == super::geometry::TorsionBc::FreeFree {
                2
            } else {
                1
            },
        )),
        None,
        None,
        "torsional boundary condition of the rotors".into(),
    );
    b.push(
        "model.geometry".into(),
        Var::Fixed(Fixed::Geometry),
        Type::String,
        Causality::Parameter,
        Variability::Fixed,
        Some(Value::Str(super::geometry::DEFAULT_GEOMETRY_FILE.into())),
        None,
        None,
        "geometry file: a name in the FMU's resources/ or an absolute path; shipped: \
         default-geometry.json (paper-fit: reproduces the paper's rub study), \
         engine-scale-geometry.json (engine-scale sections and masses, rubs only near 3000 rev/min)"
            .into(),
    );

    // Outputs.
    for (part, prefix, nodes) in [
        (Part::Lp, "lp", sizes.lp_nodes),
        (Part::Hp, "hp", sizes.hp_nodes),
    ] {
        for i in 0..nodes {
            for (c, s, unit, du, what) in [
                (Comp::Ux, "ux", "m", Some("um"), "lateral displacement x"),
                (Comp::Uy, "uy", "m", Some("um"), "lateral displacement y"),
                (
                    Comp::Rz,
                    "rz",
                    "rad",
                    Some("deg"),
                    "torsional twist relative to the spool angle",
                ),
            ] {
                b.out(
                    format!("{prefix}.node[{}].{s}", i + 1),
                    Var::Output(Output::Node(part, i, c)),
                    Some(unit),
                    du,
                    format!("{what} of {prefix} node {}", i + 1),
                );
            }
        }
    }
    for i in 0..sizes.casing_nodes {
        for (c, s, unit, du, what) in [
            (Comp::Ux, "ux", "m", Some("um"), "displacement x"),
            (Comp::Uy, "uy", "m", Some("um"), "displacement y"),
            (Comp::Ax, "ax", "m/s2", Some("g"), "acceleration x"),
            (Comp::Ay, "ay", "m/s2", Some("g"), "acceleration y"),
        ] {
            b.out(
                format!("casing.node[{}].{s}", i + 1),
                Var::Output(Output::Node(Part::Casing, i, c)),
                Some(unit),
                du,
                format!("casing node {} {what}", i + 1),
            );
        }
    }
    for k in 0..sizes.discs {
        for (c, s, unit, du) in [
            (Comp::Ux, "ux", "m", Some("um")),
            (Comp::Uy, "uy", "m", Some("um")),
            (Comp::Rz, "rz", "rad", Some("deg")),
        ] {
            b.out(
                format!("disc[{}].{s}", k + 1),
                Var::Output(Output::Disc(k, c)),
                Some(unit),
                du,
                format!("disc {} {s}", k + 1),
            );
        }
        b.out(
            format!("disc[{}].unbalance_torque", k + 1),
            Var::Output(Output::UnbalanceTorque(k)),
            Some("N.m"),
            None,
            format!(
                "unbalance torque on disc {} about +z, T_z = U x'' sin psi - U y'' cos psi; 0 without model.unbalance_coupling",
                k + 1
            ),
        );
    }
    b.out(
        "rub.penetration".into(),
        Var::Output(Output::RubPenetration),
        Some("m"),
        Some("um"),
        "penetration delta = xi - e - c (0 out of contact)".into(),
    );
    b.out(
        "rub.normal_force".into(),
        Var::Output(Output::RubNormalForce),
        Some("N"),
        None,
        "normal rub force F_N = k_r delta".into(),
    );
    b.out(
        "rub.friction_force".into(),
        Var::Output(Output::RubFrictionForce),
        Some("N"),
        None,
        "friction force F_T = mu F_N s(v_s), signed like the sliding velocity".into(),
    );
    b.out(
        "rub.disc_fx".into(),
        Var::Output(Output::RubDiscForce(Axis::X)),
        Some("N"),
        None,
        "rub force on disc 1, x".into(),
    );
    b.out(
        "rub.disc_fy".into(),
        Var::Output(Output::RubDiscForce(Axis::Y)),
        Some("N"),
        None,
        "rub force on disc 1, y".into(),
    );
    b.push(
        "rub.contact".into(),
        Var::Output(Output::RubContact),
        Type::Boolean,
        Causality::Output,
        Variability::Discrete,
        None,
        None,
        None,
        "disc 1 touches the casing".into(),
    );
    b.out(
        "rub.sliding_velocity".into(),
        Var::Output(Output::RubSlidingVelocity),
        Some("m/s"),
        None,
        "sliding velocity of the disc rim on the casing".into(),
    );
    for j in 0..sizes.bearings {
        for a in [Axis::X, Axis::Y] {
            b.out(
                format!("bearing[{}].f{}", j + 1, axis_name(a)),
                Var::Output(Output::BearingForce(j, a)),
                Some("N"),
                None,
                format!(
                    "load carried by bearing {}, {}: K (u_a - u_b) + C (v_a - v_b)",
                    j + 1,
                    axis_name(a)
                ),
            );
        }
    }
    for (rotor, p) in [(Rotor::Lp, "lp"), (Rotor::Hp, "hp")] {
        b.out(
            format!("{p}.rub_torque"),
            Var::Output(Output::RubTorque(rotor)),
            Some("N.m"),
            None,
            format!("rub torque about +z on the {p} rotor (negative opposes positive spin)"),
        );
    }
    for (rotor, p) in [(Rotor::Lp, "lp"), (Rotor::Hp, "hp")] {
        b.out(
            format!("{p}.drive_torque"),
            Var::Output(Output::DriveTorque(rotor)),
            Some("N.m"),
            None,
            format!("reaction torque of the {p} drive clamp about +z (0 for free-free torsion)"),
        );
    }
    for (rotor, p) in [(Rotor::Lp, "lp"), (Rotor::Hp, "hp")] {
        b.out(
            format!("{p}.angle"),
            Var::Output(Output::Angle(rotor)),
            Some("rad"),
            None,
            format!("{p} spool angle, the integral of its speed"),
        );
    }
    b.out(
        "model.vibration_energy".into(),
        Var::Output(Output::VibrationEnergy),
        Some("J"),
        None,
        "kinetic plus strain energy of the vibration, v^T M v / 2 + u^T K u / 2".into(),
    );
    b.out(
        "model.damping_power".into(),
        Var::Output(Output::DampingPower),
        Some("W"),
        None,
        "power dissipated by all damping, v^T C v".into(),
    );
    b.vars
}
