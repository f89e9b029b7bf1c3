//! THE variable table of the FMU: names, value references, types, causality, variability,
//! units and start values. `build.rs` renders `modelDescription.xml` and the GUID from it; the
//! FMI layer dispatches get/set on it. Dependency-free apart from the geometry module (for the
//! start values), so that `build.rs` can compile it too.
//!
//! Value-reference policy: value references are the position in this table, counted from 1.
//! Append only: a new variable goes at the end; never reorder, rename or remove (importers and
//! saved experiments refer to value references). The committed `modelDescription/` copy makes
//! any change visible in review.

use super::geometry::Geometry;
use super::value::Value;

/// Sizes of the interface, fixed by the default geometry; a user geometry must match them.
pub const LP_NODES: usize = 14;
pub const HP_NODES: usize = 7;
pub const CASING_NODES: usize = 16;
pub const DISCS: usize = 4;
pub const BEARINGS: usize = 6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
    Discrete,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    /// An enumeration declared in `<TypeDefinitions>`, accessed as Integer.
    Enumeration(&'static str),
}

impl Type {
    /// Whether a value is of this type (enumerations take integers).
    pub fn accepts(self, v: &Value) -> bool {
        matches!(
            (self, v),
            (Type::Real, Value::Real(_))
                | (Type::Integer | Type::Enumeration(_), Value::Integer(_))
                | (Type::Boolean, Value::Boolean(_))
                | (Type::String, Value::Str(_))
        )
    }

    /// The zero of this type: the value of a variable without a start value.
    pub fn zero(self) -> Value {
        match self {
            Type::Real => Value::Real(0.0),
            Type::Integer | Type::Enumeration(_) => Value::Integer(0),
            Type::Boolean => Value::Boolean(false),
            Type::String => Value::Str(String::new()),
        }
    }
}

/// The enumeration types: (name, [(item name, value, description)]).
#[allow(clippy::type_complexity)]
pub const ENUMERATIONS: &[(&str, &[(&str, i32, &str)])] = &[
    (
        "CasingModel",
        &[
            ("beam", 1, "15-element Timoshenko beam casing on two mounts"),
            (
                "point_mass",
                2,
                "one lumped mass at the rub plane; rotor bearings to ground",
            ),
        ],
    ),
    (
        "TorsionBoundary",
        &[
            (
                "drive_clamped",
                1,
                "torsion held at each rotor's turbine disc",
            ),
            ("free_free", 2, "free-free torsion with inertia relief"),
        ],
    ),
];

/// A rotor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rotor {
    Lp,
    Hp,
}

/// Which structure a node output belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Lp,
    Hp,
    Casing,
}

/// A node or disc quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Comp {
    /// Lateral displacement x (m).
    Ux,
    Uy,
    /// Torsional twist (rad).
    Rz,
    /// Lateral acceleration x (m/s2).
    Ax,
    Ay,
}

/// x or y.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
}

/// What a variable means: the key of the get/set dispatch, grouped the way the FMU treats
/// variables (an input, a tunable or a fixed parameter, an output). Indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    Input(Input),
    Tunable(Tunable),
    Fixed(Fixed),
    Output(Output),
}

/// The inputs: continuous, with derivatives from fmi2SetRealInputDerivatives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    Speed(Rotor),
    Unbalance(usize),
}

/// The tunable parameters: the rub law, settable between communication steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tunable {
    RubEnabled,
    RubStiffness,
    RubFriction,
    RubClearance,
    RubOffset(Axis),
    RubRegularisation,
}

/// The fixed parameters: settable only before initialization.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fixed {
    UnbalancePhase(usize),
    BearingStiffness(usize, Axis),
    BearingDamping(usize, Axis),
    RayleighAlpha,
    RayleighBeta,
    SolverStep,
    SolverHhtAlpha,
    SolverStartSteady,
    CasingModel,
    TorsionBoundary,
    Geometry,
}

/// The outputs, computed from the simulation's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    Node(Part, usize, Comp),
    Disc(usize, Comp),
    RubPenetration,
    RubNormalForce,
    RubFrictionForce,
    RubDiscForce(Axis),
    RubContact,
    RubSlidingVelocity,
    BearingForce(usize, Axis),
    RubTorque(Rotor),
    DriveTorque(Rotor),
    Angle(Rotor),
    VibrationEnergy,
}

#[derive(Debug, Clone, PartialEq)]
pub struct VarSpec {
    pub name: String,
    /// Position in the table (and in `<ModelVariables>`), from 0.
    pub index: usize,
    /// Value reference (1-based position in the table).
    pub vr: u32,
    pub var: Var,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    /// `Some` for parameters and inputs; outputs are calculated.
    pub start: Option<Value>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
}

/// Unit definitions: (name, SI base-unit exponents kg, m, s, A, K, mol, cd, rad, display units
/// (name, factor)).
pub type UnitDef = (&'static str, [i32; 8], &'static [(&'static str, f64)]);

pub const UNITS: &[UnitDef] = &[
    ("m", [0, 1, 0, 0, 0, 0, 0, 0], &[("um", 1e6), ("mm", 1e3)]),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[]),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[("g", 1.0 / 9.80665)]),
    (
        "rad",
        [0, 0, 0, 0, 0, 0, 0, 1],
        &[("deg", 57.29577951308232)],
    ),
    (
        "rad/s",
        [0, 0, -1, 0, 0, 0, 0, 1],
        &[("rpm", 9.549296585513721)],
    ),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0], &[("ms", 1e3)]),
    ("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
    ("N", [1, 1, -2, 0, 0, 0, 0, 0], &[]),
    ("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[("N/um", 1e-6)]),
    ("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
    ("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
    ("kg.m", [1, 1, 0, 0, 0, 0, 0, 0], &[("g.mm", 1e6)]),
    ("J", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
];

/// Log categories: (name, description).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "errors: a call failed (always logged)"),
    (
        "logStatusWarning",
        "warnings: a call succeeded with a caveat",
    ),
    ("logStatusDiscard", "steps refused with fmi2Discard"),
    ("logEvents", "contact onset and release, refactorisations"),
    ("logAll", "every category"),
];

/// Default experiment: start, stop, tolerance-free fixed communication step.
pub const DEFAULT_STOP_TIME: f64 = 1.0;
pub const DEFAULT_STEP_SIZE: f64 = 1e-4;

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
        let vr = index as u32 + 1;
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

/// The whole table, start values from `g` (the default geometry).
pub fn table(g: &Geometry) -> Vec<VarSpec> {
    let mut b = Builder { vars: Vec::new() };
    let rub = g.rub.as_ref();
    let r = |f: fn(&super::geometry::RubSpec) -> f64, default: f64| rub.map_or(default, f);

    // Inputs.
    for (rotor, name, what) in [
        (
            Rotor::Lp,
            "lp.speed",
            "LP spool speed about +z, >= 0 (the LP spin defines +z)",
        ),
        (
            Rotor::Hp,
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
            Some(Value::Real(0.0)),
            Some("rad/s"),
            Some("rpm"),
            what.to_string(),
        );
    }
    for k in 0..DISCS {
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
        "casing centre offset x_m",
    );
    b.param(
        "rub.casing_offset_y",
        Var::Tunable(Tunable::RubOffset(Axis::Y)),
        true,
        r(|x| x.casing_offset_y_m, 0.0),
        Some("m"),
        Some("um"),
        "casing centre offset y_m",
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
    for k in 0..DISCS {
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
    for j in 0..BEARINGS {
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
        crate_default_step(),
        Some("s"),
        Some("ms"),
        "largest internal step of the implicit integrator",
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
        Some(Value::Str("default-geometry.json".into())),
        None,
        None,
        "geometry file: a name in the FMU's resources/ or an absolute path".into(),
    );

    // Outputs.
    for (part, prefix, nodes) in [(Part::Lp, "lp", LP_NODES), (Part::Hp, "hp", HP_NODES)] {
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
    for i in 0..CASING_NODES {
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
    for k in 0..DISCS {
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
    for j in 0..BEARINGS {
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
    b.vars
}

/// The default `solver.step` (s), from the convergence study.
pub const fn crate_default_step() -> f64 {
    1e-4
}
