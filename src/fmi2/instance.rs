//! A safe FMU instance: the state machine, the variable values, the simulation, logging.
//! The `extern "C"` layer ([`super`]) converts pointers and calls these methods.

use std::collections::HashSet;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use super::ffi::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use super::state;
use crate::model::geometry::{CasingModel, Geometry, TorsionBc};
use crate::model::{Dof, Structure};
use crate::sim::{
    self, InputValues, MAX_RUB_STIFFNESS, MAX_SPEED, MIN_STEP, SimConfig, SimError, Simulation,
};
use crate::vars::GUID;
use crate::vars::table::{
    Axis, BEARINGS, CASING_NODES, Causality, Comp, DISCS, HP_NODES, LOG_CATEGORIES, LP_NODES, Part,
    Rotor, Start, Type, Var, VarSpec, Variability,
};

/// FMI 2.0 Co-Simulation states (section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fsm {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl Fsm {
    /// Every state, in the order of their codes.
    const ALL: [Fsm; 8] = [
        Fsm::Instantiated,
        Fsm::InitializationMode,
        Fsm::StepComplete,
        Fsm::StepFailed,
        Fsm::StepCanceled,
        Fsm::Terminated,
        Fsm::Error,
        Fsm::Fatal,
    ];

    pub fn code(self) -> u8 {
        self as u8
    }
    pub fn from_code(c: u8) -> Option<Self> {
        Self::ALL.get(c as usize).copied()
    }
}

/// The API functions whose calls depend on the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeSerializeFmuState,
    DirectionalDerivative,
    SetInputDerivatives,
    GetOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

/// The table of section 4.2.4: in which states each function may be called.
pub fn allowed(api: Api) -> &'static [Fsm] {
    use Fsm::*;
    const ALL_BUT_FATAL: &[Fsm] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ];
    match api {
        Api::SetDebugLogging | Api::Reset | Api::FreeFmuState => ALL_BUT_FATAL,
        Api::SetupExperiment | Api::EnterInitializationMode => &[Instantiated],
        Api::ExitInitializationMode => &[InitializationMode],
        Api::Terminate => &[StepComplete, StepFailed, StepCanceled],
        Api::Get => &[
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        Api::Set => &[Instantiated, InitializationMode, StepComplete],
        Api::GetFmuState | Api::SetFmuState | Api::SerializeFmuState | Api::DeSerializeFmuState => {
            ALL_BUT_FATAL
        }
        Api::DirectionalDerivative => &[
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        Api::SetInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        Api::GetOutputDerivatives => &[StepComplete, StepFailed, StepCanceled, Terminated, Error],
        Api::DoStep => &[StepComplete],
        Api::CancelStep => &[StepComplete, StepFailed, StepCanceled],
        Api::GetStatus => &[StepComplete, StepFailed, StepCanceled, Terminated],
    }
}

/// The variable table and the default geometry (see [`crate::vars::variables`]).
pub fn interface() -> (&'static [VarSpec], &'static Geometry) {
    (crate::vars::variables(), crate::vars::default_geometry())
}

/// A variable's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    Str(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            // Plain for everyday magnitudes, scientific otherwise (1e12, 1e-9, 1e300).
            Value::Real(x) if *x == 0.0 || (1e-3..1e6).contains(&x.abs()) => write!(f, "{x}"),
            Value::Real(x) => write!(f, "{x:e}"),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::Str(x) => write!(f, "{x:?}"),
        }
    }
}

/// Copied logger callback and the debug-logging settings.
pub struct Logger {
    pub callback: Fmi2CallbackLogger,
    pub env: Fmi2ComponentEnvironment,
    pub name: CString,
    pub debug: bool,
    pub categories: Vec<bool>,
}

impl Logger {
    /// Whether a message of this status and category would be passed on. Errors and fatals
    /// always go out; warnings and discards unless their category was switched off with
    /// fmi2SetDebugLogging (they say why a call did not fully succeed); the rest only with
    /// debug logging on and the category enabled.
    pub fn enabled(&self, status: Fmi2Status, category: &str) -> bool {
        let on = || {
            LOG_CATEGORIES
                .iter()
                .position(|(c, _)| *c == category)
                .is_some_and(|i| self.categories[i])
        };
        self.callback.is_some()
            && (status >= Fmi2Status::Error
                || (matches!(status, Fmi2Status::Warning | Fmi2Status::Discard) && on())
                || (self.debug && on()))
    }

    /// Log `message` under `category` if [`Self::enabled`]. `#` is FMI's escape: written `##`.
    pub fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        if !self.enabled(status, category) {
            return;
        }
        let text = message.replace('#', "##").replace('\0', " ");
        let (Ok(msg), Ok(cat)) = (CString::new(text), CString::new(category)) else {
            return;
        };
        // SAFETY: the importer gave us this callback and promised it stays valid for the
        // instance's lifetime; "%s" consumes exactly the one string argument we pass.
        unsafe {
            cb(
                self.env,
                self.name.as_ptr(),
                status as i32,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}

pub struct Instance {
    pub logger: Logger,
    pub fsm: Fsm,
    pub values: Vec<Value>,
    /// Whether the importer set each variable (explicit parameters override the geometry file).
    pub explicit: Vec<bool>,
    pub resources: Result<Option<PathBuf>, String>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub last_successful_time: f64,
    /// Rates of the inputs from fmi2SetRealInputDerivatives (speeds, then unbalances).
    pub rates: [f64; 2 + DISCS],
    pub sim: Option<Simulation>,
    /// The simulation must be rebuilt from the values before it is used.
    pub dirty: bool,
    /// FMU states this instance handed out and has not freed.
    pub states: HashSet<usize>,
}

type R<T> = Result<T, (Fmi2Status, String)>;

fn error<T>(msg: impl Into<String>) -> R<T> {
    Err((Fmi2Status::Error, msg.into()))
}

fn start_value(s: &VarSpec) -> Value {
    match &s.start {
        Some(Start::Real(v)) => Value::Real(*v),
        Some(Start::Integer(v)) => Value::Integer(*v),
        Some(Start::Boolean(v)) => Value::Boolean(*v),
        Some(Start::String(v)) => Value::Str(v.clone()),
        None => match s.ty {
            Type::Real => Value::Real(0.0),
            Type::Integer | Type::Enumeration(_) => Value::Integer(0),
            Type::Boolean => Value::Boolean(false),
            Type::String => Value::Str(String::new()),
        },
    }
}

fn rotor_structure(r: Rotor) -> Structure {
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

impl Instance {
    pub fn new(logger: Logger, resources: Result<Option<PathBuf>, String>) -> Self {
        let (vars, _) = interface();
        let values = vars.iter().map(start_value).collect();
        Self {
            logger,
            fsm: Fsm::Instantiated,
            values,
            explicit: vec![false; vars.len()],
            resources,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            last_successful_time: 0.0,
            rates: [0.0; 2 + DISCS],
            sim: None,
            dirty: true,
            states: HashSet::new(),
        }
    }

    /// Check the state for `api`; on failure the call is an error and says which states allow it.
    pub fn check(&self, api: Api, name: &str) -> R<()> {
        if allowed(api).contains(&self.fsm) {
            Ok(())
        } else if self.fsm == Fsm::Fatal {
            Err((
                Fmi2Status::Fatal,
                format!("{name}: the instance is unusable after a fatal error"),
            ))
        } else {
            error(format!(
                "{name} is not allowed in state {:?} (allowed: {:?}); after an error call fmi2Reset",
                self.fsm,
                allowed(api)
            ))
        }
    }

    /// Reset to the state right after instantiation.
    pub fn reset(&mut self) {
        let (vars, _) = interface();
        self.values = vars.iter().map(start_value).collect();
        self.explicit = vec![false; vars.len()];
        self.fsm = Fsm::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.rates = [0.0; 2 + DISCS];
        self.sim = None;
        self.dirty = true;
    }

    fn spec(&self, vr: u32) -> R<&'static VarSpec> {
        let (vars, _) = interface();
        vr.checked_sub(1)
            .and_then(|i| vars.get(i as usize))
            .ok_or_else(|| {
                (
                    Fmi2Status::Error,
                    format!("unknown value reference {vr} (valid: 1..={})", vars.len()),
                )
            })
    }

    fn real(&self, vr: u32) -> f64 {
        match &self.values[vr as usize - 1] {
            Value::Real(v) => *v,
            _ => f64::NAN,
        }
    }

    fn var_real(&self, var: Var) -> f64 {
        let (vars, _) = interface();
        let s = vars
            .iter()
            .find(|s| s.var == var)
            .expect("every Var is in the table");
        self.real(s.vr)
    }

    fn var_spec(var: Var) -> &'static VarSpec {
        interface()
            .0
            .iter()
            .find(|s| s.var == var)
            .expect("every Var is in the table")
    }

    fn var_bool(&self, var: Var) -> bool {
        matches!(
            self.values[Self::var_spec(var).vr as usize - 1],
            Value::Boolean(true)
        )
    }

    fn var_int(&self, var: Var) -> i32 {
        match self.values[Self::var_spec(var).vr as usize - 1] {
            Value::Integer(v) => v,
            _ => 0,
        }
    }

    fn is_explicit(&self, var: Var) -> bool {
        self.explicit[Self::var_spec(var).vr as usize - 1]
    }

    /// Validate a value for a variable; the message names the variable.
    fn validate(s: &VarSpec, v: &Value) -> R<()> {
        let name = &s.name;
        let bad = |why: &str| error(format!("`{name}` = {v}: {why}"));
        match (s.var, v) {
            (_, Value::Real(x)) if !x.is_finite() => bad("must be a finite number"),
            (Var::Speed(Rotor::Lp), Value::Real(x)) if *x < 0.0 || *x > MAX_SPEED => bad(&format!(
                "the LP speed defines +z: it must lie in [0, {MAX_SPEED}] rad/s ({:.0} rev/min)",
                MAX_SPEED * 30.0 / std::f64::consts::PI
            )),
            (Var::Speed(Rotor::Hp), Value::Real(x)) if x.abs() > MAX_SPEED => bad(&format!(
                "must lie in [-{MAX_SPEED}, {MAX_SPEED}] rad/s (+-{:.0} rev/min; negative: \
                 counter-rotation)",
                MAX_SPEED * 30.0 / std::f64::consts::PI
            )),
            (Var::Unbalance(_), Value::Real(x)) if *x < 0.0 || *x > 1.0 => {
                bad("must lie in [0, 1] kg m (the direction is the unbalance phase)")
            }
            (Var::RubStiffness, Value::Real(x)) if !(0.0..=MAX_RUB_STIFFNESS).contains(x) => {
                bad(&format!(
                    "must lie in [0, {MAX_RUB_STIFFNESS:e}] N/m (rubbing contacts: about 1e6 to \
                     1e9 N/m; the paper's Table 2: 8e6 N/m)"
                ))
            }
            (Var::RubFriction, Value::Real(x)) if *x < 0.0 => bad("must be >= 0"),
            (Var::RubClearance | Var::RubRegularisation, Value::Real(x)) if *x <= 0.0 => {
                bad("must be > 0")
            }
            (Var::BearingStiffness(..), Value::Real(x)) if *x <= 0.0 => bad("must be > 0"),
            (Var::BearingDamping(..) | Var::RayleighAlpha | Var::RayleighBeta, Value::Real(x))
                if *x < 0.0 =>
            {
                bad("must be >= 0")
            }
            (Var::SolverStep, Value::Real(x)) if !(MIN_STEP..=1e-2).contains(x) => bad(&format!(
                "must lie in [{MIN_STEP:e}, 0.01] s (default 1e-4 s)"
            )),
            (Var::SolverHhtAlpha, Value::Real(x)) if !(-1.0 / 3.0..=0.0).contains(x) => {
                bad("must lie in [-1/3, 0]")
            }
            (Var::CasingModel | Var::TorsionBoundary, Value::Integer(x))
                if !(1..=2).contains(x) =>
            {
                bad("must be 1 or 2 (see the enumeration)")
            }
            (Var::Geometry, Value::Str(x)) if x.is_empty() => bad("must name a geometry file"),
            _ => Ok(()),
        }
    }

    /// Which variables may be set now (FMI 2.0 section 4.2.4 and table 2.2.7).
    fn settable(&self, s: &VarSpec) -> R<()> {
        let ok = matches!(
            (self.fsm, s.causality, s.variability),
            (
                Fsm::Instantiated | Fsm::InitializationMode,
                Causality::Parameter | Causality::Input,
                _
            ) | (Fsm::StepComplete, Causality::Input, _)
                | (
                    Fsm::StepComplete,
                    Causality::Parameter,
                    Variability::Tunable
                )
        );
        if ok {
            Ok(())
        } else if s.causality == Causality::Output {
            error(format!("`{}` is an output and cannot be set", s.name))
        } else {
            error(format!(
                "`{}` is a fixed parameter: it can be set only before fmi2ExitInitializationMode",
                s.name
            ))
        }
    }

    /// Set one variable.
    pub fn set(&mut self, vr: u32, v: Value) -> R<()> {
        let s = self.spec(vr)?;
        let type_ok = matches!(
            (s.ty, &v),
            (Type::Real, Value::Real(_))
                | (Type::Integer | Type::Enumeration(_), Value::Integer(_))
                | (Type::Boolean, Value::Boolean(_))
                | (Type::String, Value::Str(_))
        );
        if !type_ok {
            return error(format!(
                "`{}` (value reference {vr}) is of type {:?}",
                s.name, s.ty
            ));
        }
        self.settable(s)?;
        Self::validate(s, &v)?;
        let i = vr as usize - 1;
        self.values[i] = v.clone();
        self.explicit[i] = true;
        match self.fsm {
            Fsm::StepComplete => self.apply_live(s.var, &v)?,
            _ => {
                self.dirty = true;
                // A speed set with fmi2SetReal holds from now on: its derivative is dropped.
                match s.var {
                    Var::Speed(r) => self.rates[r as usize] = 0.0,
                    Var::Unbalance(k) => self.rates[2 + k] = 0.0,
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// Apply an input or tunable parameter to the running simulation.
    fn apply_live(&mut self, var: Var, v: &Value) -> R<()> {
        let Some(sim) = self.sim.as_mut() else {
            return Ok(());
        };
        let sim_error = |e: SimError| (Fmi2Status::Error, e.to_string());
        let mut rub = sim.rub_settings();
        match (var, v) {
            (Var::Speed(r), Value::Real(x)) => {
                self.rates[r as usize] = 0.0;
                return sim.set_speed(rotor_structure(r), *x).map_err(sim_error);
            }
            (Var::Unbalance(k), Value::Real(x)) => {
                self.rates[2 + k] = 0.0;
                return sim.set_unbalance(k, *x).map_err(sim_error);
            }
            (Var::RubEnabled, Value::Boolean(b)) => rub.enabled = *b,
            (Var::RubStiffness, Value::Real(x)) => rub.law.stiffness = *x,
            (Var::RubFriction, Value::Real(x)) => rub.law.friction = *x,
            (Var::RubClearance, Value::Real(x)) => rub.law.clearance = *x,
            (Var::RubOffset(a), Value::Real(x)) => rub.law.offset[axis(a)] = *x,
            (Var::RubRegularisation, Value::Real(x)) => rub.law.regularisation = *x,
            _ => return Ok(()),
        }
        sim.set_rub_settings(rub).map_err(sim_error)
    }

    /// fmi2SetRealInputDerivatives for one input (order 1 only).
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> R<()> {
        let s = self.spec(vr)?;
        if s.causality != Causality::Input || s.ty != Type::Real {
            return error(format!("`{}` is not a Real input", s.name));
        }
        if order != 1 {
            return error(format!(
                "derivative order {order} of `{}`: only order 1 is supported",
                s.name
            ));
        }
        if !value.is_finite() {
            return error(format!(
                "derivative of `{}` = {value}: must be finite",
                s.name
            ));
        }
        let slot = match s.var {
            Var::Speed(r) => r as usize,
            Var::Unbalance(k) => 2 + k,
            _ => return error(format!("`{}` has no derivative", s.name)),
        };
        self.rates[slot] = value;
        if self.fsm == Fsm::StepComplete
            && let Some(sim) = self.sim.as_mut()
        {
            let done = match s.var {
                Var::Speed(r) => sim.set_speed_rate(rotor_structure(r), value),
                _ => sim.set_unbalance_rate(slot - 2, value),
            };
            done.map_err(|e| (Fmi2Status::Error, e.to_string()))?;
        } else {
            self.dirty = true;
        }
        Ok(())
    }

    /// Get one variable.
    pub fn get(&mut self, vr: u32) -> R<Value> {
        let s = self.spec(vr)?;
        if s.causality != Causality::Output {
            return Ok(self.values[vr as usize - 1].clone());
        }
        self.ensure_sim()?;
        let sim = self.sim.as_ref().expect("built by ensure_sim");
        let node = |st: Structure, n: usize, c: Comp| match c {
            Comp::Ux => sim.node_value(st, n, Dof::Ux, 0),
            Comp::Uy => sim.node_value(st, n, Dof::Uy, 0),
            Comp::Rz => sim.node_value(st, n, Dof::Rz, 0),
            Comp::Ax => sim.node_value(st, n, Dof::Ux, 2),
            Comp::Ay => sim.node_value(st, n, Dof::Uy, 2),
        };
        let rub = sim.rub_state();
        let v = match s.var {
            Var::Node(p, n, c) => {
                let st = match p {
                    Part::Lp => Structure::Lp,
                    Part::Hp => Structure::Hp,
                    Part::Casing => Structure::Casing,
                };
                node(st, n, c)
            }
            Var::Disc(k, c) => {
                let d = &sim.model().discs[k];
                node(d.structure, d.node, c)
            }
            Var::RubPenetration => rub.penetration,
            Var::RubNormalForce => rub.normal_force,
            Var::RubFrictionForce => rub.friction_force,
            Var::RubDiscForce(a) => rub.force[axis(a)],
            Var::RubContact => return Ok(Value::Boolean(rub.in_contact)),
            Var::RubSlidingVelocity => rub.sliding_velocity,
            Var::BearingForce(j, a) => {
                let (_, g) = interface();
                let name = &g.bearings[j].name;
                sim.model()
                    .bearings
                    .iter()
                    .position(|b| &b.name == name)
                    .map_or(0.0, |i| sim.bearing_force(i)[axis(a)])
            }
            Var::RubTorque(r) => sim.rub_torque(rotor_structure(r)),
            Var::DriveTorque(r) => sim.drive_torque(rotor_structure(r)),
            Var::Angle(r) => sim.angle(rotor_structure(r)),
            Var::VibrationEnergy => sim.energy(),
            _ => return Ok(self.values[vr as usize - 1].clone()),
        };
        Ok(Value::Real(v))
    }

    /// Build the simulation from the current values if anything changed.
    pub fn ensure_sim(&mut self) -> R<()> {
        if self.dirty || self.sim.is_none() {
            let sim = self.build()?;
            self.sim = Some(sim);
            self.dirty = false;
        }
        Ok(())
    }

    /// The geometry named by `model.geometry`, with explicitly set parameters applied.
    fn geometry(&self) -> R<Geometry> {
        let name = match &self.values[Self::var_spec(Var::Geometry).vr as usize - 1] {
            Value::Str(s) => s.clone(),
            _ => String::new(),
        };
        // The default name needs no file: the same geometry is bundled in the binary.
        let default =
            matches!(&Self::var_spec(Var::Geometry).start, Some(Start::String(d)) if *d == name);
        let bundled = |why: String| {
            self.logger.log(
                Fmi2Status::Warning,
                "logStatusWarning",
                &format!("{why}; using the bundled default geometry"),
            );
            interface().1.clone()
        };
        let load = |file: &Path| {
            Geometry::from_file(file).map_err(|e| {
                (
                    Fmi2Status::Error,
                    format!("`model.geometry` = \"{name}\" ({}): {e}", file.display()),
                )
            })
        };
        let path = PathBuf::from(&name);
        let mut g = if path.is_absolute() {
            load(&path)?
        } else {
            match &self.resources {
                Ok(Some(dir)) => {
                    let file = dir.join(&path);
                    if default && !file.is_file() {
                        bundled(format!("{} does not exist", file.display()))
                    } else {
                        load(&file)?
                    }
                }
                // Without resources (fmusim passes NULL) the bundled default serves.
                Ok(None) if default => interface().1.clone(),
                Ok(None) => {
                    return error(format!(
                        "`model.geometry` = \"{name}\" names a file in the FMU's resources/, but \
                         the importer gave no resource location (fmuResourceLocation is NULL): \
                         give the file's absolute path instead"
                    ));
                }
                Err(e) if default => bundled(e.clone()),
                Err(e) => {
                    return error(format!(
                        "`model.geometry` = \"{name}\" names a file in the FMU's resources/, but \
                         {e}: give the file's absolute path instead"
                    ));
                }
            }
        };
        // The interface is fixed: the geometry must have its sizes.
        let counts = [
            (Structure::Lp, LP_NODES),
            (Structure::Hp, HP_NODES),
            (Structure::Casing, CASING_NODES),
        ];
        for (s, n) in counts {
            if g.node_count(s) != n {
                return error(format!(
                    "model.geometry `{name}`: {s} has {} nodes, the FMU's interface needs {n}",
                    g.node_count(s)
                ));
            }
        }
        if g.discs.len() != DISCS || g.bearings.len() != BEARINGS || g.rub.is_none() {
            return error(format!(
                "model.geometry `{name}`: the FMU needs {DISCS} discs, {BEARINGS} bearings and a rub pair"
            ));
        }
        for j in 0..BEARINGS {
            for a in [Axis::X, Axis::Y] {
                if self.is_explicit(Var::BearingStiffness(j, a)) {
                    let v = self.var_real(Var::BearingStiffness(j, a));
                    let b = &mut g.bearings[j];
                    if a == Axis::X {
                        b.kxx_N_per_m = v
                    } else {
                        b.kyy_N_per_m = v
                    }
                }
                if self.is_explicit(Var::BearingDamping(j, a)) {
                    let v = self.var_real(Var::BearingDamping(j, a));
                    let b = &mut g.bearings[j];
                    if a == Axis::X {
                        b.cxx_N_s_per_m = v
                    } else {
                        b.cyy_N_s_per_m = v
                    }
                }
            }
        }
        for k in 0..DISCS {
            if self.is_explicit(Var::UnbalancePhase(k)) {
                g.discs[k].unbalance_phase_rad = self.var_real(Var::UnbalancePhase(k));
            }
        }
        if self.is_explicit(Var::RayleighAlpha) {
            g.damping.rayleigh_alpha_per_s = self.var_real(Var::RayleighAlpha);
        }
        if self.is_explicit(Var::RayleighBeta) {
            g.damping.rayleigh_beta_s = self.var_real(Var::RayleighBeta);
        }
        let rub = g.rub.as_mut().expect("checked above");
        for (var, slot) in [
            (Var::RubStiffness, &mut rub.stiffness_N_per_m),
            (Var::RubFriction, &mut rub.friction_coefficient),
            (Var::RubClearance, &mut rub.clearance_m),
            (Var::RubOffset(Axis::X), &mut rub.casing_offset_x_m),
            (Var::RubOffset(Axis::Y), &mut rub.casing_offset_y_m),
            (
                Var::RubRegularisation,
                &mut rub.friction_regularisation_m_per_s,
            ),
        ] {
            if self.is_explicit(var) {
                *slot = self.var_real(var);
            }
        }
        g.validate()
            .map_err(|e| (Fmi2Status::Error, e.to_string()))?;
        Ok(g)
    }

    fn build(&self) -> R<Simulation> {
        let g = self.geometry()?;
        let mut cfg = SimConfig::new(g);
        cfg.casing = if self.var_int(Var::CasingModel) == 2 {
            CasingModel::PointMass
        } else {
            CasingModel::Beam
        };
        if self.is_explicit(Var::TorsionBoundary) {
            cfg.torsion = if self.var_int(Var::TorsionBoundary) == 2 {
                TorsionBc::FreeFree
            } else {
                TorsionBc::DriveClamped
            };
        }
        cfg.step = self.var_real(Var::SolverStep);
        cfg.hht_alpha = self.var_real(Var::SolverHhtAlpha);
        cfg.start_steady = self.var_bool(Var::SolverStartSteady);
        cfg.rub_enabled = self.var_bool(Var::RubEnabled);
        let speed = [
            self.var_real(Var::Speed(Rotor::Lp)),
            self.var_real(Var::Speed(Rotor::Hp)),
        ];
        let unbalance: Vec<f64> = (0..DISCS)
            .map(|k| self.var_real(Var::Unbalance(k)))
            .collect();
        let inputs = InputValues {
            speed,
            speed_rate: [self.rates[0], self.rates[1]],
            unbalance,
            unbalance_rate: self.rates[2..].to_vec(),
        };
        Simulation::new(cfg, self.start_time, inputs)
            .map_err(|e| (Fmi2Status::Error, e.to_string()))
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> R<()> {
        if !start.is_finite() {
            return error(format!("startTime = {start} is not finite"));
        }
        if let Some(s) = stop
            && !(s.is_finite() && s >= start)
        {
            return error(format!(
                "stopTime = {s} must be finite and not before startTime = {start}"
            ));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        self.dirty = true;
        Ok(())
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> R<()> {
        if !(h.is_finite() && h > 0.0) {
            return error(format!(
                "communicationStepSize = {h}: must be a finite number > 0"
            ));
        }
        if !tc.is_finite() || (tc - self.time).abs() > 1e-9 * self.time.abs().max(1.0) {
            return error(format!(
                "currentCommunicationPoint = {tc} does not match the FMU's time {} (steps must be contiguous; \
                 use fmi2SetFMUstate to go back)",
                self.time
            ));
        }
        let t1 = self.time + h;
        if let Some(stop) = self.stop_time
            && t1 > stop + 1e-9 * stop.abs().max(1.0)
        {
            return error(format!(
                "the step to t = {t1} s goes past stopTime = {stop} s"
            ));
        }
        let from = self.time;
        if from + h == from {
            return error(format!(
                "communicationStepSize = {h:e} s is below the resolution of the time t = {from:e} s"
            ));
        }
        self.ensure_sim()?;
        let sim = self.sim.as_mut().expect("built");
        let was_in_contact = sim.rub_state().in_contact;
        match sim.advance(h) {
            Ok(()) => {
                self.time = from + h;
                self.last_successful_time = self.time;
                let now = sim.rub_state().in_contact;
                if now != was_in_contact && self.logger.enabled(Fmi2Status::Ok, "logEvents") {
                    let what = if now {
                        "contact onset"
                    } else {
                        "contact release"
                    };
                    self.logger.log(
                        Fmi2Status::Ok,
                        "logEvents",
                        &format!("{what} by t = {} s", sim::time(self.time)),
                    );
                }
                Ok(())
            }
            // Refused before anything changed: the step is an error, not a discard.
            Err(e @ (SimError::StepTooShort { .. } | SimError::TooManySubsteps { .. })) => {
                Err((Fmi2Status::Error, e.to_string()))
            }
            Err(e) => {
                self.last_successful_time = sim.time();
                self.time = sim.time();
                self.fsm = Fsm::StepFailed;
                Err((
                    Fmi2Status::Discard,
                    format!(
                        "step from t = {} s by {} s refused at t = {} s (the state stays \
                         there: fmi2GetRealStatus(fmi2LastSuccessfulTime)): {e}{}; restore an FMU \
                         state saved before to go on",
                        sim::time(from),
                        sim::time(h),
                        sim::time(self.last_successful_time),
                        self.hint(&e)
                    ),
                ))
            }
        }
    }

    /// The current values behind a refused step, so that the message says what to change.
    fn hint(&self, e: &SimError) -> String {
        let largest_unbalance = || {
            (0..DISCS)
                .map(|k| (k, self.var_real(Var::Unbalance(k))))
                .fold((0, f64::NEG_INFINITY), |m, x| if x.1 > m.1 { x } else { m })
        };
        let speeds = format!(
            "`lp.speed` = {} rad/s, `hp.speed` = {} rad/s",
            Value::Real(self.var_real(Var::Speed(Rotor::Lp))),
            Value::Real(self.var_real(Var::Speed(Rotor::Hp)))
        );
        let (k, u) = largest_unbalance();
        let unbalance = format!(
            "largest unbalance `{}` = {} kg m (the paper's Table 2: 1.56e-4 kg m)",
            Self::var_spec(Var::Unbalance(k)).name,
            Value::Real(u)
        );
        let step = format!(
            "`solver.step` = {} s",
            Value::Real(self.var_real(Var::SolverStep))
        );
        match e {
            SimError::Diverged { .. } | SimError::Penetration { .. } => {
                format!(" (now {speeds}, {unbalance}, {step})")
            }
            SimError::NewtonDiverged { .. } => format!(
                " (now `rub.stiffness` = {} N/m, {step})",
                Value::Real(self.var_real(Var::RubStiffness))
            ),
            SimError::Config { name, .. } if name.ends_with("speed") => format!(
                " (the ramp from fmi2SetRealInputDerivatives, {} and {} rad/s^2, leaves the \
                 speed range: lower the rates or shorten the ramp)",
                Value::Real(self.rates[0]),
                Value::Real(self.rates[1])
            ),
            _ => String::new(),
        }
    }

    /// Serialise everything needed to continue exactly: values, times, rates, and the
    /// simulation state.
    pub fn save(&mut self) -> R<Vec<u8>> {
        if self.fsm == Fsm::StepComplete || self.fsm == Fsm::StepFailed {
            self.ensure_sim()?;
        }
        let sim_state = if self.dirty {
            None
        } else {
            self.sim.as_ref().map(|s| s.snapshot())
        };
        Ok(state::encode(&state::Saved {
            guid: GUID.to_string(),
            fsm: self.fsm,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            last_successful_time: self.last_successful_time,
            rates: self.rates.to_vec(),
            values: self.values.clone(),
            explicit: self.explicit.clone(),
            sim: sim_state,
        }))
    }

    /// Restore a saved state (bytes already validated for framing by [`state::decode`]).
    pub fn restore(&mut self, bytes: &[u8]) -> R<()> {
        let saved = state::decode(bytes)
            .map_err(|e| (Fmi2Status::Error, format!("FMU state rejected: {e}")))?;
        let (vars, _) = interface();
        if saved.values.len() != vars.len()
            || saved.explicit.len() != vars.len()
            || saved.rates.len() != 2 + DISCS
        {
            return error("FMU state rejected: it was made by another version of the interface");
        }
        for (s, v) in vars.iter().zip(&saved.values) {
            let type_ok = matches!(
                (s.ty, v),
                (Type::Real, Value::Real(_))
                    | (Type::Integer | Type::Enumeration(_), Value::Integer(_))
                    | (Type::Boolean, Value::Boolean(_))
                    | (Type::String, Value::Str(_))
            );
            if !type_ok {
                return error(format!(
                    "FMU state rejected: `{}` has the wrong type",
                    s.name
                ));
            }
            if s.causality != Causality::Output {
                Self::validate(s, v).map_err(|(st, m)| (st, format!("FMU state rejected: {m}")))?;
            }
        }
        if !matches!(
            saved.fsm,
            Fsm::Instantiated
                | Fsm::InitializationMode
                | Fsm::StepComplete
                | Fsm::StepFailed
                | Fsm::StepCanceled
                | Fsm::Terminated
        ) {
            return error("FMU state rejected: it was saved in an error state");
        }
        // Rebuild if the fixed parameters differ from the running simulation's.
        let old_values = std::mem::replace(&mut self.values, saved.values);
        let old_explicit = std::mem::replace(&mut self.explicit, saved.explicit);
        let same_fixed = vars.iter().enumerate().all(|(i, s)| {
            s.causality == Causality::Output
                || s.variability == Variability::Tunable
                || s.causality == Causality::Input
                || (old_values[i] == self.values[i] && old_explicit[i] == self.explicit[i])
        });
        let rebuild = !same_fixed || self.sim.is_none() || self.dirty;
        let prev = (self.start_time, self.stop_time, self.rates);
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.rates.copy_from_slice(&saved.rates);
        if let Some(x) = &saved.sim {
            if rebuild {
                match self.build() {
                    Ok(sim) => self.sim = Some(sim),
                    Err(e) => {
                        self.values = old_values;
                        self.explicit = old_explicit;
                        (self.start_time, self.stop_time, self.rates) = prev;
                        return Err(e);
                    }
                }
            }
            let sim = self.sim.as_mut().expect("built");
            if let Err(e) = sim.restore(x) {
                return error(format!("FMU state rejected: {e}"));
            }
            self.dirty = false;
        } else {
            self.sim = None;
            self.dirty = true;
        }
        self.time = saved.time;
        self.last_successful_time = saved.last_successful_time;
        self.fsm = match saved.fsm {
            Fsm::StepFailed | Fsm::StepCanceled => Fsm::StepComplete,
            f => f,
        };
        Ok(())
    }
}
