//! What describes a variable of the FMU: its type, causality and variability, what it means
//! ([`Var`]), its table entry ([`VarSpec`]), and the interface's sizes, units, log categories
//! and enumerations. Import-free apart from [`Value`], so that `build.rs` compiles it too.

use super::value::Value;

/// The model identifier: the name of the binary and of the FMU.
pub const MODEL_IDENTIFIER: &str = "DualRotorCasing";

/// The interface's sizes: how many nodes, discs and bearings have variables. A user geometry
/// must have these sizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sizes {
    pub lp_nodes: usize,
    pub hp_nodes: usize,
    pub casing_nodes: usize,
    pub discs: usize,
    pub bearings: usize,
}

/// The sizes of this FMU's interface, those of the default geometry.
pub const INTERFACE: Sizes = Sizes {
    lp_nodes: 14,
    hp_nodes: 7,
    casing_nodes: 16,
    discs: 4,
    bearings: 6,
};

pub const LP_NODES: usize = INTERFACE.lp_nodes;
pub const HP_NODES: usize = INTERFACE.hp_nodes;
pub const CASING_NODES: usize = INTERFACE.casing_nodes;
pub const DISCS: usize = INTERFACE.discs;
pub const BEARINGS: usize = INTERFACE.bearings;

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
    SolverModes,
    UnbalanceCoupling,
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
    DampingPower,
    UnbalanceTorque(usize),
}

#[derive(Debug, Clone, PartialEq)]
pub struct VarSpec {
    pub name: String,
    /// Position in the table (and in `<ModelVariables>`), from 0.
    pub index: usize,
    /// Value reference, by the block scheme of [`super::vr`].
    pub vr: u32,
    pub var: Var,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    /// `Some` for parameters and inputs; outputs are calculated.
    pub start: Option<Value>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// `[min, max]` for Real parameters and inputs (`min`/`max` in the XML; the setter refuses
    /// values outside), from [`super::ranges`].
    pub range: Option<(f64, f64)>,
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
    ("W", [1, 2, -3, 0, 0, 0, 0, 0], &[]),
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

/// The default experiment's stop time (s); its step is [`super::limits::DEFAULT_STEP`]. From rest
/// at the start speeds ([`START_SPEEDS`]) the default geometry first touches the casing at about
/// 0.025 s and settles into full annular rub (contact in every step) by about 0.4 s.
pub const DEFAULT_STOP_TIME: f64 = 1.0;

/// The paper's Table 2 case: the LP spool at 3000 rev/min, in rad/s.
pub const TABLE2_LP_SPEED: f64 = 3000.0 * std::f64::consts::PI / 30.0;

/// The paper's Table 2 speed ratio eta = HP speed / LP speed (counter-rotation).
pub const TABLE2_SPEED_RATIO: f64 = -1.7;

/// The inputs' start values (rad/s), [LP, HP]: the Table 2 case, so that a simulation with the
/// defaults shows the paper's rub.
pub const START_SPEEDS: [f64; 2] = [TABLE2_LP_SPEED, TABLE2_SPEED_RATIO * TABLE2_LP_SPEED];
