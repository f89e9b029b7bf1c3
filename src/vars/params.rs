//! The values of the FMU's parameters and inputs as the importer sets them, with what each
//! accepts and when it may be set: the store the simulation is built from ([`super::config`]).
//! No FFI here: errors are [`ParamError`]s, which the FMI layer turns into a status and a
//! message.

use std::fmt;

use super::table::{
    Causality, DISCS, ENUMERATIONS, Fixed, Input, Rotor, Tunable, Type, Var, VarSpec, Variability,
};
use super::value::{Number, Value};
use super::{by_vr, spec_of, variables};
use crate::sim::InputValues;
use crate::sim::limits::MAX_SPEED;

/// When a value is set, as far as settability goes (FMI 2.0 section 4.2.4 and table 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated or in initialization mode: every parameter and input (all parameters are
    /// `initial="exact"`).
    Configuring,
    /// Between communication steps: inputs and tunable parameters.
    Stepping,
}

/// Why a value cannot be set.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// No variable has this value reference.
    UnknownReference { vr: u32 },
    /// The value is not of the variable's type.
    WrongType { name: String, vr: u32, ty: Type },
    /// An output, or a fixed parameter after initialization.
    NotSettable {
        name: String,
        causality: Causality,
        variability: Variability,
    },
    /// The value is not one the variable accepts.
    Invalid {
        name: String,
        value: Value,
        reason: Reason,
    },
    /// A derivative for a variable that is not a Real input.
    NoDerivative { name: String },
    /// A derivative of an order other than 1.
    DerivativeOrder { name: String, order: i32 },
    /// A derivative that is not a finite number.
    DerivativeNotFinite { name: String, value: f64 },
    /// Saved values that do not fit this interface (another number of variables or rates).
    Interface { values: usize, rates: usize },
}

/// What is wrong with a value.
#[derive(Debug, Clone, PartialEq)]
pub enum Reason {
    NotFinite,
    /// Outside `[min, max]`; `note` says what the range stands for.
    OutOfRange {
        min: f64,
        max: f64,
        unit: Option<&'static str>,
        note: Option<String>,
    },
    /// An integer that is no item of the enumeration.
    NotAnItem {
        ty: &'static str,
    },
    /// An empty file name.
    Empty,
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Reason::NotFinite => write!(f, "must be a finite number"),
            Reason::OutOfRange {
                min,
                max,
                unit,
                note,
            } => {
                write!(f, "must lie in [{}, {}]", Number(*min), Number(*max))?;
                if let Some(u) = unit {
                    // Units in messages read as text: kg m, N s/m.
                    write!(f, " {}", u.replace('.', " "))?;
                }
                if let Some(n) = note {
                    write!(f, " ({n})")?;
                }
                Ok(())
            }
            Reason::NotAnItem { ty } => {
                write!(f, "must be one of")?;
                let items = ENUMERATIONS
                    .iter()
                    .find(|e| e.0 == *ty)
                    .map_or(&[][..], |e| e.1);
                for (i, (name, value, _)) in items.iter().enumerate() {
                    let sep = if i == 0 { "" } else { "," };
                    write!(f, "{sep} {value} ({name})")?;
                }
                write!(f, " (the items of {ty})")
            }
            Reason::Empty => write!(f, "must name a geometry file"),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::UnknownReference { vr } => write!(
                f,
                "unknown value reference {vr} (see modelDescription.xml for the valid ones)"
            ),
            ParamError::WrongType { name, vr, ty } => {
                write!(f, "`{name}` (value reference {vr}) is of type {ty:?}")
            }
            ParamError::NotSettable {
                name, causality, ..
            } => match causality {
                Causality::Output => write!(f, "`{name}` is an output and cannot be set"),
                Causality::Parameter | Causality::Input => write!(
                    f,
                    "`{name}` is a fixed parameter: it can be set only before \
                     fmi2ExitInitializationMode"
                ),
            },
            ParamError::Invalid {
                name,
                value,
                reason,
            } => write!(f, "`{name}` = {value}: {reason}"),
            ParamError::NoDerivative { name } => write!(f, "`{name}` is not a Real input"),
            ParamError::DerivativeOrder { name, order } => write!(
                f,
                "derivative order {order} of `{name}`: only order 1 is supported"
            ),
            ParamError::DerivativeNotFinite { name, value } => {
                write!(f, "derivative of `{name}` = {value}: must be finite")
            }
            ParamError::Interface { .. } => {
                write!(f, "it was made by another version of the interface")
            }
        }
    }
}

impl std::error::Error for ParamError {}

/// The table entry of a value reference.
pub fn spec(vr: u32) -> Result<&'static VarSpec, ParamError> {
    by_vr(vr).ok_or(ParamError::UnknownReference { vr })
}

/// Whether `s` may be set in `phase`.
pub fn settable(s: &VarSpec, phase: Phase) -> Result<(), ParamError> {
    let ok = match (phase, s.causality, s.variability) {
        (_, Causality::Output, _) => false,
        (Phase::Configuring, Causality::Parameter | Causality::Input, _) => true,
        (Phase::Stepping, Causality::Input, _) => true,
        (Phase::Stepping, Causality::Parameter, Variability::Tunable) => true,
        (
            Phase::Stepping,
            Causality::Parameter,
            Variability::Fixed | Variability::Continuous | Variability::Discrete,
        ) => false,
    };
    if ok {
        Ok(())
    } else {
        Err(ParamError::NotSettable {
            name: s.name.clone(),
            causality: s.causality,
            variability: s.variability,
        })
    }
}

/// The largest speed in rev/min, for messages.
fn max_rpm() -> f64 {
    (MAX_SPEED * 30.0 / std::f64::consts::PI).round()
}

/// What a variable's range stands for, in a refusal's message.
fn note(var: Var) -> Option<String> {
    let text = match var {
        Var::Input(i) => match i {
            Input::Speed(Rotor::Lp) => {
                return Some(format!(
                    "the LP speed defines +z; up to {} rev/min",
                    max_rpm()
                ));
            }
            Input::Speed(Rotor::Hp) => {
                return Some(format!(
                    "+-{} rev/min; negative: counter-rotation",
                    max_rpm()
                ));
            }
            Input::Unbalance(_) => "the direction is the unbalance phase",
        },
        Var::Tunable(t) => match t {
            Tunable::RubEnabled => return None,
            Tunable::RubStiffness => {
                "rubbing contacts: about 1e6 to 1e9 N/m; the paper's Table 2: 8e6 N/m"
            }
            Tunable::RubFriction => "dry metal pairs: about 0.1 to 1; the paper's Table 2: 0.3",
            Tunable::RubClearance => "a gap > 0, from 0.1 um to 1 cm; the paper's Table 2: 1e-4 m",
            Tunable::RubOffset(_) => "the paper's Table 2: 8e-5 m in x",
            Tunable::RubRegularisation => "a velocity scale > 0 well below the rim speed",
        },
        Var::Fixed(f) => match f {
            Fixed::UnbalancePhase(_) => "one turn either way",
            Fixed::BearingStiffness(..) => "bearings and mounts: about 1e6 to 1e9 N/m",
            Fixed::BearingDamping(..) => "bearing dampers: about 1e2 to 1e5 N s/m",
            Fixed::RayleighAlpha | Fixed::RayleighBeta => {
                "the defaults give 2 % of critical damping at 35 Hz and at 300 Hz"
            }
            Fixed::SolverStep => "default 1e-4 s, from the convergence study",
            Fixed::SolverHhtAlpha => "HHT alpha: -1/3 to 0; 0 is Newmark's average acceleration",
            Fixed::SolverModes => "fixed-interface modes of the reduced model; 0 is the full model",
            Fixed::SolverStartSteady
            | Fixed::UnbalanceCoupling
            | Fixed::CasingModel
            | Fixed::TorsionBoundary
            | Fixed::Geometry => return None,
        },
        Var::Output(_) => return None,
    };
    Some(text.into())
}

/// What is wrong with `v`, of the right type, for the parameter or input `s`, if anything.
fn reason(s: &VarSpec, v: &Value) -> Option<Reason> {
    if let (Value::Integer(n), Type::Integer, Some((min, max))) = (v, s.ty, s.range)
        && !(min..=max).contains(&f64::from(*n))
    {
        return Some(Reason::OutOfRange {
            min,
            max,
            unit: s.unit,
            note: note(s.var),
        });
    }
    if let Value::Real(x) = v {
        if !x.is_finite() {
            return Some(Reason::NotFinite);
        }
        if let Some((min, max)) = s.range
            && !(min..=max).contains(x)
        {
            return Some(Reason::OutOfRange {
                min,
                max,
                unit: s.unit,
                note: note(s.var),
            });
        }
    }
    match (s.var, s.ty, v) {
        (
            Var::Fixed(Fixed::CasingModel | Fixed::TorsionBoundary),
            Type::Enumeration(ty),
            Value::Integer(n),
        ) => ENUMERATIONS
            .iter()
            .find(|e| e.0 == ty)
            .is_none_or(|e| e.1.iter().all(|item| item.1 != *n))
            .then_some(Reason::NotAnItem { ty }),
        (Var::Fixed(Fixed::Geometry), _, Value::Str(x)) => x.is_empty().then_some(Reason::Empty),
        (Var::Fixed(f), ..) => match f {
            Fixed::UnbalancePhase(_)
            | Fixed::BearingStiffness(..)
            | Fixed::BearingDamping(..)
            | Fixed::RayleighAlpha
            | Fixed::RayleighBeta
            | Fixed::SolverStep
            | Fixed::SolverHhtAlpha
            | Fixed::SolverModes
            | Fixed::SolverStartSteady
            | Fixed::UnbalanceCoupling
            | Fixed::CasingModel
            | Fixed::TorsionBoundary
            | Fixed::Geometry => None,
        },
        (Var::Input(_) | Var::Tunable(_) | Var::Output(_), ..) => None,
    }
}

/// Whether `v` is a value of the right type that `s` accepts.
pub fn validate(s: &VarSpec, v: &Value) -> Result<(), ParamError> {
    if !s.ty.accepts(v) {
        return Err(ParamError::WrongType {
            name: s.name.clone(),
            vr: s.vr,
            ty: s.ty,
        });
    }
    match reason(s, v) {
        None => Ok(()),
        Some(reason) => Err(ParamError::Invalid {
            name: s.name.clone(),
            value: v.clone(),
            reason,
        }),
    }
}

/// Whether `rate` may be the derivative of order `order` of `s`: a Real input, order 1, a
/// finite number. Returns the input.
pub fn check_rate(s: &VarSpec, order: i32, rate: f64) -> Result<Input, ParamError> {
    let input = match s.var {
        Var::Input(i) if s.ty == Type::Real => i,
        Var::Input(_) | Var::Tunable(_) | Var::Fixed(_) | Var::Output(_) => {
            return Err(ParamError::NoDerivative {
                name: s.name.clone(),
            });
        }
    };
    if order != 1 {
        return Err(ParamError::DerivativeOrder {
            name: s.name.clone(),
            order,
        });
    }
    if !rate.is_finite() {
        return Err(ParamError::DerivativeNotFinite {
            name: s.name.clone(),
            value: rate,
        });
    }
    Ok(input)
}

/// The slot of an input's rate in [`Params::rates`].
fn rate_slot(var: Var) -> Option<usize> {
    match var {
        Var::Input(Input::Speed(Rotor::Lp)) => Some(0),
        Var::Input(Input::Speed(Rotor::Hp)) => Some(1),
        Var::Input(Input::Unbalance(k)) => (k < DISCS).then_some(2 + k),
        Var::Tunable(_) | Var::Fixed(_) | Var::Output(_) => None,
    }
}

/// The number of input rates: the two speeds, then one unbalance per disc.
pub const RATES: usize = 2 + DISCS;

/// Values of a group of variables in table order, and whether the importer set each.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Values {
    pub values: Vec<Value>,
    pub explicit: Vec<bool>,
}

/// The two groups of settable variables, as FMU states keep them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Group {
    /// The fixed parameters, which a simulation is built from.
    Fixed,
    /// The inputs and tunable parameters, which a running simulation owns.
    Owned,
}

impl Group {
    fn has(self, s: &VarSpec) -> bool {
        match (self, s.var) {
            (Group::Fixed, Var::Fixed(_)) | (Group::Owned, Var::Input(_) | Var::Tunable(_)) => true,
            (Group::Fixed, Var::Input(_) | Var::Tunable(_) | Var::Output(_))
            | (Group::Owned, Var::Fixed(_) | Var::Output(_)) => false,
        }
    }
}

/// The value of every parameter and input, whether the importer set it, and the inputs' rates
/// from fmi2SetRealInputDerivatives. Indexed like [`variables`]; outputs hold their zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    values: Vec<Value>,
    explicit: Vec<bool>,
    rates: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Self::new()
    }
}

impl Params {
    /// The start values, nothing set.
    pub fn new() -> Self {
        let vars = variables();
        Self {
            values: vars
                .iter()
                .map(|s| s.start.clone().unwrap_or_else(|| s.ty.zero()))
                .collect(),
            explicit: vec![false; vars.len()],
            rates: vec![0.0; RATES],
        }
    }

    /// A store from saved parts, checked like set values: the fixed parameters, and the
    /// inputs' and tunable parameters' values with the inputs' rates (`None`: their start
    /// values, as when a simulation's snapshot holds them).
    pub fn from_parts(
        fixed: Values,
        pending: Option<(Values, Vec<f64>)>,
    ) -> Result<Self, ParamError> {
        let mut p = Self::new();
        let (owned, rates) = match pending {
            Some((v, r)) => (Some(v), r),
            None => (None, vec![0.0; RATES]),
        };
        let groups = [(Group::Fixed, Some(fixed)), (Group::Owned, owned)];
        for (group, part) in groups {
            let Some(part) = part else { continue };
            let specs: Vec<&VarSpec> = variables().iter().filter(|s| group.has(s)).collect();
            if part.values.len() != specs.len() || part.explicit.len() != specs.len() {
                return Err(ParamError::Interface {
                    values: part.values.len(),
                    rates: rates.len(),
                });
            }
            for ((s, v), e) in specs.iter().zip(part.values).zip(part.explicit) {
                validate(s, &v)?;
                p.values[s.index] = v;
                p.explicit[s.index] = e;
            }
        }
        if rates.len() != RATES {
            return Err(ParamError::Interface {
                values: 0,
                rates: rates.len(),
            });
        }
        if let Some(x) = rates.iter().find(|x| !x.is_finite()) {
            return Err(ParamError::DerivativeNotFinite {
                name: "an input".into(),
                value: *x,
            });
        }
        p.rates = rates;
        Ok(p)
    }

    /// The fixed parameters, in table order: what a simulation is built from.
    pub fn fixed(&self) -> Values {
        self.part(Group::Fixed)
    }

    /// The inputs and tunable parameters, in table order: what a running simulation owns.
    pub fn owned(&self) -> Values {
        self.part(Group::Owned)
    }

    fn part(&self, group: Group) -> Values {
        let specs = variables().iter().filter(|s| group.has(s));
        let (values, explicit) = specs
            .map(|s| (self.values[s.index].clone(), self.explicit[s.index]))
            .unzip();
        Values { values, explicit }
    }

    /// The inputs' rates: the two speeds (rad/s^2), then the unbalances (kg m/s).
    pub fn rates(&self) -> &[f64] {
        &self.rates
    }

    /// The value of a variable (the zero Real for a `Var` beyond the interface).
    pub fn value(&self, var: Var) -> &Value {
        const NONE: &Value = &Value::Real(0.0);
        spec_of(var).map_or(NONE, |s| &self.values[s.index])
    }

    /// A Real value (NaN for a variable of another type).
    pub fn real(&self, var: Var) -> f64 {
        self.value(var).real().unwrap_or(f64::NAN)
    }

    pub fn boolean(&self, var: Var) -> bool {
        matches!(self.value(var), Value::Boolean(true))
    }

    pub fn integer(&self, var: Var) -> i32 {
        match self.value(var) {
            Value::Integer(v) => *v,
            Value::Real(_) | Value::Boolean(_) | Value::Str(_) => 0,
        }
    }

    pub fn string(&self, var: Var) -> &str {
        match self.value(var) {
            Value::Str(s) => s,
            Value::Real(_) | Value::Integer(_) | Value::Boolean(_) => "",
        }
    }

    /// Whether the importer set the variable (an explicit parameter overrides the geometry).
    pub fn is_explicit(&self, var: Var) -> bool {
        spec_of(var).is_some_and(|s| self.explicit[s.index])
    }

    /// The rate of an input (0 for other variables).
    pub fn rate(&self, var: Var) -> f64 {
        rate_slot(var).map_or(0.0, |i| self.rates[i])
    }

    /// Set `s` to `v` in `phase`: the type, the settability and the value are checked first.
    /// An input set holds from now on: its rate is zeroed.
    pub fn set(&mut self, s: &VarSpec, v: Value, phase: Phase) -> Result<(), ParamError> {
        validate(s, &v)?;
        settable(s, phase)?;
        self.values[s.index] = v;
        self.explicit[s.index] = true;
        if let Some(i) = rate_slot(s.var) {
            self.rates[i] = 0.0;
        }
        Ok(())
    }

    /// Set the rate of the Real input `s` (fmi2SetRealInputDerivatives, order 1 only).
    pub fn set_rate(&mut self, s: &VarSpec, order: i32, rate: f64) -> Result<(), ParamError> {
        let input = check_rate(s, order, rate)?;
        if let Some(i) = rate_slot(Var::Input(input)) {
            self.rates[i] = rate;
        }
        Ok(())
    }

    /// Whether the fixed parameters (values and explicit flags) are those of `other`: then a
    /// simulation built from either is the same.
    pub fn same_fixed(&self, other: &Params) -> bool {
        self.fixed() == other.fixed()
    }

    /// The inputs and their rates, as a simulation starts from them.
    pub fn inputs(&self) -> InputValues {
        InputValues {
            speed: self.speeds(),
            speed_rate: self.speed_rates(),
            unbalance: self.unbalances(),
            unbalance_rate: self.unbalance_rates(),
        }
    }

    /// The speeds, LP and HP (rad/s).
    pub fn speeds(&self) -> [f64; 2] {
        [Rotor::Lp, Rotor::Hp].map(|r| self.real(Var::Input(Input::Speed(r))))
    }

    /// The speeds' rates, LP and HP (rad/s^2).
    pub fn speed_rates(&self) -> [f64; 2] {
        [self.rates[0], self.rates[1]]
    }

    /// The unbalances, one per disc (kg m).
    pub fn unbalances(&self) -> Vec<f64> {
        (0..DISCS)
            .map(|k| self.real(Var::Input(Input::Unbalance(k))))
            .collect()
    }

    /// The unbalances' rates, one per disc (kg m/s).
    pub fn unbalance_rates(&self) -> Vec<f64> {
        self.rates[2..].to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::by_name;

    fn set(p: &mut Params, name: &str, v: Value, phase: Phase) -> Result<(), ParamError> {
        p.set(by_name(name).unwrap(), v, phase)
    }

    #[test]
    fn values_are_checked_and_kept() {
        let mut p = Params::new();
        let ok = |p: &mut Params, n: &str, x: f64| set(p, n, Value::Real(x), Phase::Configuring);
        assert!(ok(&mut p, "lp.speed", 300.0).is_ok());
        assert_eq!(p.real(Var::Input(Input::Speed(Rotor::Lp))), 300.0);
        assert!(p.is_explicit(Var::Input(Input::Speed(Rotor::Lp))));
        let e = ok(&mut p, "lp.speed", 1e5).unwrap_err();
        assert!(e.to_string().contains("[0, 10000] rad/s"), "{e}");
        let e = ok(&mut p, "rub.stiffness", 1e12).unwrap_err();
        assert!(matches!(
            e,
            ParamError::Invalid {
                reason: Reason::OutOfRange { max, .. },
                ..
            } if max == crate::sim::limits::MAX_RUB_STIFFNESS
        ));
        assert!(matches!(
            ok(&mut p, "disc[1].unbalance", f64::NAN),
            Err(ParamError::Invalid {
                reason: Reason::NotFinite,
                ..
            })
        ));
        let e = set(&mut p, "lp.speed", Value::Integer(3), Phase::Configuring).unwrap_err();
        assert!(e.to_string().contains("is of type Real"), "{e}");
        let e = set(
            &mut p,
            "casing.model",
            Value::Integer(3),
            Phase::Configuring,
        )
        .unwrap_err();
        assert!(e.to_string().contains("1 (beam), 2 (point_mass)"), "{e}");
        // The refused values left the store as it was.
        assert_eq!(p.real(Var::Input(Input::Speed(Rotor::Lp))), 300.0);
        assert!(!p.is_explicit(Var::Tunable(Tunable::RubStiffness)));
    }

    #[test]
    fn fixed_parameters_only_before_initialisation() {
        let mut p = Params::new();
        let step = Value::Real(5e-5);
        assert!(set(&mut p, "solver.step", step.clone(), Phase::Configuring).is_ok());
        let e = set(&mut p, "solver.step", step, Phase::Stepping).unwrap_err();
        assert!(matches!(e, ParamError::NotSettable { .. }));
        assert!(e.to_string().contains("fixed"), "{e}");
        assert!(set(&mut p, "rub.friction", Value::Real(0.2), Phase::Stepping).is_ok());
        assert!(set(&mut p, "hp.speed", Value::Real(-10.0), Phase::Stepping).is_ok());
        let e = set(&mut p, "disc[1].ux", Value::Real(0.0), Phase::Configuring).unwrap_err();
        assert!(e.to_string().contains("is an output"), "{e}");
    }

    #[test]
    fn a_set_input_drops_its_rate() {
        let mut p = Params::new();
        let lp = by_name("lp.speed").unwrap();
        p.set_rate(lp, 1, 50.0).unwrap();
        assert_eq!(p.rate(Var::Input(Input::Speed(Rotor::Lp))), 50.0);
        assert!(p.set_rate(lp, 2, 1.0).is_err());
        assert!(
            p.set_rate(by_name("rub.friction").unwrap(), 1, 1.0)
                .is_err()
        );
        p.set(lp, Value::Real(10.0), Phase::Stepping).unwrap();
        assert_eq!(p.rate(Var::Input(Input::Speed(Rotor::Lp))), 0.0);
    }

    #[test]
    fn saved_values_are_checked() {
        let mut p = Params::new();
        set(
            &mut p,
            "damping.alpha",
            Value::Real(3.0),
            Phase::Configuring,
        )
        .unwrap();
        set(&mut p, "lp.speed", Value::Real(30.0), Phase::Configuring).unwrap();
        let back = Params::from_parts(p.fixed(), Some((p.owned(), p.rates().to_vec())));
        assert_eq!(back.as_ref(), Ok(&p));
        // Without the owned part: the start values, nothing set.
        let fixed_only = Params::from_parts(p.fixed(), None).unwrap();
        assert!(fixed_only.same_fixed(&p));
        assert!(!fixed_only.is_explicit(Var::Input(Input::Speed(Rotor::Lp))));
        let mut fixed = p.fixed();
        let alpha = variables()
            .iter()
            .filter(|s| matches!(s.var, Var::Fixed(_)))
            .position(|s| s.name == "damping.alpha")
            .unwrap();
        fixed.values[alpha] = Value::Real(-1.0);
        assert!(Params::from_parts(fixed, None).is_err());
        let e = Params::from_parts(Values::default(), None).unwrap_err();
        assert!(matches!(e, ParamError::Interface { .. }));
    }
}
