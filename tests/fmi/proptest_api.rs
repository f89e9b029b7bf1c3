//! Random sequences of C API calls, legal and illegal, checked against a model of the FMI 2.0
//! Co-Simulation state machine (section 4.2.4) and of the FMU's documented argument checks.
//!
//! Properties, for every call: it returns a valid status and never fmi2Fatal (a caught panic);
//! a call the model knows to be illegal returns fmi2Error and logs an error naming the function;
//! a call the model knows to be legal succeeds without logging an error; every fmi2Discard is
//! logged; every value fmi2GetReal returns is finite; fmi2GetRealStatus(fmi2LastSuccessfulTime)
//! is the model's time. After the sequence, fmi2Reset gives an instance on which a full legal
//! run succeeds with finite outputs.
//!
//! The model marks the instance "risky" once it accepted a value outside the sane set (a huge
//! stiffness, a missing geometry file, a crafted FMU state): from then on initialisation and
//! steps may also fail, but only with a logged fmi2Error or fmi2Discard.
//!
//! More cases: `PROPTEST_CASES=2000 cargo test --release --test fmi proptest_api`.

use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char};
use std::sync::Mutex;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::fsm::Fsm;
use dual_rotor_casing::fmi2::harness::{self, Args, Entry, Fmu, W3000, real_outputs, vr};
use dual_rotor_casing::fmi2::state::{self, Run};
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars;
use dual_rotor_casing::vars::Value;
use dual_rotor_casing::vars::table::{Causality, LOG_CATEGORIES, Type, Variability};
use proptest::prelude::*;

/// Cases per run unless PROPTEST_CASES says otherwise.
const CASES: u32 = 48;

/// Values that are never sane for any variable: not finite, extreme, or zero and negative.
const SPECIAL: &[f64] = &[
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    1e300,
    -1e300,
    1e12,
    1e5,
    -1.0,
    0.0,
    -0.0,
    1e-300,
    5e-324,
];

/// A Real value: one of [`SPECIAL`], or a sane value (the start value scaled by a factor).
#[derive(Debug, Clone, Copy)]
enum Real {
    Special(f64),
    Sane(f64),
}

#[derive(Debug, Clone)]
enum Str {
    /// The start value `default-geometry.json`.
    Default,
    /// The absolute path of `data/default-geometry.json`.
    Absolute,
    /// A file that does not exist.
    Missing,
    Empty,
    Null,
    Text(String),
}

/// The communication point passed to fmi2DoStep, relative to the model's time.
#[derive(Debug, Clone, Copy)]
enum Tc {
    Exact,
    /// Within the FMU's relative tolerance of 1e-9.
    Near,
    Far,
    Nan,
}

/// How serialized bytes are damaged before fmi2DeSerializeFMUstate.
#[derive(Debug, Clone)]
enum Damage {
    Intact,
    Flip(usize, u8),
    Truncate(usize),
    Extend(u8),
    Garbage(Vec<u8>),
    /// A buffer one byte too short for fmi2SerializeFMUstate.
    ShortBuffer,
    /// Well-framed bytes (valid magic, version, GUID and checksum) with hostile content.
    Craft(Craft),
}

#[derive(Debug, Clone)]
enum Craft {
    Fsm(u8),
    Time(f64),
    Stop(f64),
    Value(usize, f64),
    SimNumber(usize, f64),
    SimTruncate(usize),
    NoSim,
    DropValue,
}

#[derive(Debug, Clone)]
enum Op {
    Setup(Real, Option<Real>),
    Enter,
    Exit,
    Terminate,
    Reset,
    SetReal(u32, Real),
    SetInteger(u32, i32),
    SetBoolean(u32, i32),
    SetString(u32, Str),
    GetReal(Vec<u32>),
    GetInteger(u32),
    GetBoolean(u32),
    GetString(u32),
    Derivative(u32, i32, Real),
    Step(Tc, Real),
    GetState,
    Overwrite(usize),
    SetState(usize),
    FreeState(usize),
    RoundTrip(usize, Damage),
    Status(u8, i32),
    DebugLogging(bool, Vec<usize>),
    NullArgument(u8),
    Unsupported(u8),
    /// The legal next call in the current state (set up and enter, exit, a step, recover from a
    /// failed step or an error), so that sequences get far into the state machine.
    Legal(usize),
}

fn real() -> impl Strategy<Value = Real> {
    prop_oneof![
        1 => proptest::sample::select(SPECIAL).prop_map(Real::Special),
        3 => (0.9..1.1f64).prop_map(Real::Sane),
    ]
}

/// Value references: mostly parameters and inputs, also any variable, 0 and unknown ones.
fn value_reference() -> impl Strategy<Value = u32> {
    let table = vars::variables();
    let all: Vec<u32> = table.iter().map(|s| s.vr).collect();
    let max = all.iter().copied().max().unwrap_or(0);
    let settable: Vec<u32> = table
        .iter()
        .filter(|s| s.causality != Causality::Output)
        .map(|s| s.vr)
        .collect();
    prop_oneof![
        4 => proptest::sample::select(settable),
        3 => proptest::sample::select(all),
        1 => prop_oneof![Just(0), (max + 1)..=u32::MAX],
    ]
}

fn string() -> impl Strategy<Value = Str> {
    prop_oneof![
        3 => Just(Str::Default),
        2 => Just(Str::Absolute),
        1 => Just(Str::Missing),
        1 => Just(Str::Empty),
        1 => Just(Str::Null),
        1 => "[a-z#%/ .]{0,12}".prop_map(Str::Text),
    ]
}

fn damage() -> impl Strategy<Value = Damage> {
    let craft = prop_oneof![
        (0u8..10).prop_map(Craft::Fsm),
        proptest::sample::select(SPECIAL).prop_map(Craft::Time),
        proptest::sample::select(SPECIAL).prop_map(Craft::Stop),
        (any::<usize>(), proptest::sample::select(SPECIAL)).prop_map(|(i, x)| Craft::Value(i, x)),
        (any::<usize>(), proptest::sample::select(SPECIAL))
            .prop_map(|(i, x)| Craft::SimNumber(i, x)),
        any::<usize>().prop_map(Craft::SimTruncate),
        Just(Craft::NoSim),
        Just(Craft::DropValue),
    ];
    prop_oneof![
        2 => Just(Damage::Intact),
        2 => (any::<usize>(), 1u8..=255).prop_map(|(i, x)| Damage::Flip(i, x)),
        1 => any::<usize>().prop_map(Damage::Truncate),
        1 => any::<u8>().prop_map(Damage::Extend),
        1 => proptest::collection::vec(any::<u8>(), 0..64).prop_map(Damage::Garbage),
        1 => Just(Damage::ShortBuffer),
        3 => craft.prop_map(Damage::Craft),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    let tc = prop_oneof![
        6 => Just(Tc::Exact),
        2 => Just(Tc::Near),
        1 => Just(Tc::Far),
        1 => Just(Tc::Nan),
    ];
    let ints = proptest::sample::select(vec![1, 2, 0, 3, -1, i32::MIN, i32::MAX]);
    prop_oneof![
        2 => (real(), proptest::option::of(real())).prop_map(|(a, b)| Op::Setup(a, b)),
        2 => Just(Op::Enter),
        3 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        6 => (value_reference(), real()).prop_map(|(v, x)| Op::SetReal(v, x)),
        1 => (value_reference(), ints).prop_map(|(v, x)| Op::SetInteger(v, x)),
        1 => (value_reference(), any::<i32>()).prop_map(|(v, x)| Op::SetBoolean(v, x)),
        1 => (value_reference(), string()).prop_map(|(v, x)| Op::SetString(v, x)),
        3 => proptest::collection::vec(value_reference(), 1..4).prop_map(Op::GetReal),
        1 => value_reference().prop_map(Op::GetInteger),
        1 => value_reference().prop_map(Op::GetBoolean),
        1 => value_reference().prop_map(Op::GetString),
        1 => (value_reference(), proptest::sample::select(vec![1, 0, 2, -1]), real())
            .prop_map(|(v, o, x)| Op::Derivative(v, o, x)),
        8 => (tc, real()).prop_map(|(t, h)| Op::Step(t, h)),
        2 => Just(Op::GetState),
        1 => any::<usize>().prop_map(Op::Overwrite),
        2 => any::<usize>().prop_map(Op::SetState),
        1 => any::<usize>().prop_map(Op::FreeState),
        3 => (any::<usize>(), damage()).prop_map(|(i, d)| Op::RoundTrip(i, d)),
        1 => (0u8..5, -1i32..5).prop_map(|(w, k)| Op::Status(w, k)),
        1 => (any::<bool>(), proptest::collection::vec(0..=LOG_CATEGORIES.len(), 0..3))
            .prop_map(|(on, c)| Op::DebugLogging(on, c)),
        1 => (0u8..9).prop_map(Op::NullArgument),
        1 => (0u8..3).prop_map(Op::Unsupported),
        25 => any::<usize>().prop_map(Op::Legal),
    ]
}

/// The model's view of the FMU state (stepCanceled never occurs: no asynchronous steps).
#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

use S::*;

const ALL: &[S] = &[
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const GET: &[S] = &[Init, StepComplete, StepFailed, Terminated, Error];
/// fmi2GetFMUstate: not in the error state (a state taken there would restore the error).
const TAKE: &[S] = &[Instantiated, Init, StepComplete, StepFailed, Terminated];
const SET: &[S] = &[Instantiated, Init, StepComplete];
const STATUS: &[S] = &[StepComplete, StepFailed, Terminated];

/// What the model expects of a call.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Expect {
    /// fmi2OK and no error logged.
    Ok,
    /// fmi2Error and an error logged; the instance goes to the error state if `to_error`.
    Error { to_error: bool },
    /// fmi2OK, or a logged fmi2Error that puts the instance into the error state.
    OkOrError,
    /// fmi2Discard, logged unless the category is off; the state does not change.
    Discard,
    /// A step: fmi2OK, or if risky a logged fmi2Discard or fmi2Error.
    Step { risky: bool },
}

/// An FMU state handed out by the instance, with what the model knew when it was made.
#[derive(Debug, Clone)]
struct Saved {
    ptr: Fmi2FmuState,
    s: S,
    time: f64,
    stop: Option<f64>,
    risky: bool,
}

struct Model {
    s: S,
    time: f64,
    stop: Option<f64>,
    risky: bool,
    /// Whether fmi2Discard and warnings of each log category reach the logger.
    categories: Vec<bool>,
    states: Vec<Saved>,
    freed: Vec<Fmi2FmuState>,
}

fn spec(v: u32) -> Option<&'static dual_rotor_casing::vars::table::VarSpec> {
    vars::by_vr(v)
}

/// The sane value of a Real variable for a factor in [0.9, 1.1].
fn sane(name: &str, start: f64, f: f64) -> f64 {
    match name {
        "lp.speed" => 300.0 * f,
        "hp.speed" => -510.0 * f,
        _ => start * f,
    }
}

fn real_start(v: u32) -> f64 {
    match spec(v).and_then(|s| s.start.as_ref()) {
        Some(Value::Real(x)) => *x,
        _ => 0.0,
    }
}

fn absolute_default() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/data/default-geometry.json").into()
}

impl Model {
    fn new() -> Self {
        Model {
            s: Instantiated,
            time: 0.0,
            stop: None,
            risky: false,
            categories: vec![true; LOG_CATEGORIES.len()],
            states: Vec::new(),
            freed: Vec::new(),
        }
    }

    fn live(&self, p: Fmi2FmuState) -> Option<usize> {
        self.states.iter().position(|s| s.ptr == p)
    }

    /// A state pointer: one of the live ones, or one freed before (and not reused since).
    fn pick(&self, i: usize) -> Option<Fmi2FmuState> {
        let dead: Vec<_> = self
            .freed
            .iter()
            .filter(|p| self.live(**p).is_none())
            .collect();
        let n = self.states.len() + dead.len();
        if n == 0 {
            return None;
        }
        let i = i % n;
        Some(if i < self.states.len() {
            self.states[i].ptr
        } else {
            *dead[i - self.states.len()]
        })
    }

    /// Checks before a variable access in an allowed state: unknown reference, wrong type.
    fn typed(
        &self,
        v: u32,
        ty: &[Type],
    ) -> Result<&'static dual_rotor_casing::vars::table::VarSpec, Expect> {
        match spec(v) {
            Some(s)
                if ty
                    .iter()
                    .any(|t| std::mem::discriminant(t) == std::mem::discriminant(&s.ty)) =>
            {
                Ok(s)
            }
            _ => Err(Expect::Error { to_error: true }),
        }
    }

    /// Whether a variable may be set in the current state (FMI 2.0 section 4.2.4).
    fn settable(&self, s: &dual_rotor_casing::vars::table::VarSpec) -> bool {
        match self.s {
            Instantiated | Init => s.causality != Causality::Output,
            StepComplete => {
                s.causality == Causality::Input
                    || (s.causality == Causality::Parameter
                        && s.variability == Variability::Tunable)
            }
            _ => false,
        }
    }
}

const NAMES: [&str; 5] = [
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "",
];

/// How often each function returned each status, over all cases (printed with --nocapture).
static TALLY: Mutex<BTreeMap<(String, i32), usize>> = Mutex::new(BTreeMap::new());

/// Runs one call against the FMU and the model, and checks what came back.
struct Runner {
    f: Fmu,
    m: Model,
}

impl Runner {
    /// Check a status and the messages logged with it against the expectation, then move the
    /// model on. Returns the status.
    fn check(
        &mut self,
        name: &str,
        status: Fmi2Status,
        mark: usize,
        expect: Expect,
        allowed: &[S],
    ) -> Result<Fmi2Status, TestCaseError> {
        let log = self.f.since(mark);
        let code = status as i32;
        *TALLY
            .lock()
            .unwrap()
            .entry((name.to_string(), code))
            .or_default() += 1;
        prop_assert!(
            (0..=3).contains(&code),
            "{name}: status {code} (fatal or pending); log {log:?}"
        );
        let errors: Vec<&Entry> = log.iter().filter(|e| e.status == 3).collect();
        if status == Fmi2Status::Error {
            prop_assert!(
                errors
                    .iter()
                    .any(|e| e.text.contains(name) && e.category == "logStatusError"),
                "{name}: fmi2Error without an error message naming the function: {log:?}"
            );
        } else {
            prop_assert!(
                errors.is_empty(),
                "{name}: {status:?} with errors logged: {log:?}"
            );
        }
        if status == Fmi2Status::Discard {
            let on = self.m.categories[LOG_CATEGORIES
                .iter()
                .position(|c| c.0 == "logStatusDiscard")
                .unwrap()];
            prop_assert!(
                !on || log.iter().any(|e| e.status == 2 && e.text.contains(name)),
                "{name}: fmi2Discard not logged: {log:?}"
            );
        }
        let in_allowed = allowed.contains(&self.m.s);
        let expect = if in_allowed {
            expect
        } else {
            Expect::Error { to_error: false }
        };
        match expect {
            Expect::Ok => prop_assert_eq!(status, Fmi2Status::Ok, "{}: {:?}", name, log),
            Expect::Error { to_error } => {
                prop_assert_eq!(status, Fmi2Status::Error, "{} must fail: {:?}", name, log);
                if !in_allowed {
                    prop_assert!(
                        log.iter().any(|e| e.text.contains("not allowed")),
                        "{name} in {:?}: {log:?}",
                        self.m.s
                    );
                }
                if to_error {
                    self.m.s = Error;
                }
            }
            Expect::OkOrError => {
                prop_assert!(
                    matches!(status, Fmi2Status::Ok | Fmi2Status::Error),
                    "{name}: {status:?}"
                );
                if status == Fmi2Status::Error {
                    self.m.s = Error;
                }
            }
            Expect::Discard => prop_assert_eq!(status, Fmi2Status::Discard, "{}", name),
            Expect::Step { risky } => {
                if !risky {
                    prop_assert_eq!(status, Fmi2Status::Ok, "{}: {:?}", name, log);
                }
                match status {
                    Fmi2Status::Error => self.m.s = Error,
                    Fmi2Status::Discard => {
                        self.m.s = StepFailed;
                        let t = self.f.last_successful_time();
                        prop_assert!(
                            t.is_finite() && t >= self.m.time,
                            "last successful time {t} before {}",
                            self.m.time
                        );
                        self.m.time = t;
                    }
                    _ => {}
                }
            }
        }
        Ok(status)
    }

    /// [`Self::check`] a call that moves the state machine to `to` when it succeeds.
    fn transition(
        &mut self,
        name: &str,
        status: Fmi2Status,
        mark: usize,
        expect: Expect,
        allowed: &[S],
        to: S,
    ) -> Result<(), TestCaseError> {
        if self.check(name, status, mark, expect, allowed)? == Fmi2Status::Ok {
            self.m.s = to;
        }
        Ok(())
    }

    fn run(&mut self, op: &Op) -> Result<(), TestCaseError> {
        let c = self.f.c;
        let mark = self.f.mark();
        let m = &self.m;
        match op {
            Op::Setup(start, stop) => {
                let start = match start {
                    Real::Special(x) => *x,
                    Real::Sane(f) => f - 0.9,
                };
                let stop = stop.map(|s| match s {
                    Real::Special(x) => x,
                    Real::Sane(f) => start + 0.5 * (f - 0.9),
                });
                let ok = start.is_finite() && stop.is_none_or(|s| s.is_finite() && s >= start);
                let expect = if ok {
                    Expect::Ok
                } else {
                    Expect::Error { to_error: true }
                };
                let st = self.f.setup(start, stop);
                self.check("fmi2SetupExperiment", st, mark, expect, &[Instantiated])?;
                if st == Fmi2Status::Ok {
                    self.m.time = start;
                    self.m.stop = stop;
                }
            }
            Op::Enter => {
                let st = unsafe { fmi2EnterInitializationMode(c) };
                let (name, to) = ("fmi2EnterInitializationMode", Init);
                self.transition(name, st, mark, Expect::Ok, &[Instantiated], to)?;
            }
            Op::Exit => {
                let expect = if m.risky {
                    Expect::OkOrError
                } else {
                    Expect::Ok
                };
                let st = unsafe { fmi2ExitInitializationMode(c) };
                let (name, to) = ("fmi2ExitInitializationMode", StepComplete);
                self.transition(name, st, mark, expect, &[Init], to)?;
            }
            Op::Terminate => {
                let st = unsafe { fmi2Terminate(c) };
                let allowed = &[StepComplete, StepFailed];
                self.transition("fmi2Terminate", st, mark, Expect::Ok, allowed, Terminated)?;
            }
            Op::Reset => {
                let st = self.f.reset();
                self.check("fmi2Reset", st, mark, Expect::Ok, ALL)?;
                self.m.s = Instantiated;
                self.m.time = 0.0;
                self.m.stop = None;
                self.m.risky = false;
            }
            Op::SetReal(v, x) => {
                let x_val = match x {
                    Real::Special(x) => *x,
                    Real::Sane(f) => {
                        sane(spec(*v).map_or("", |s| s.name.as_str()), real_start(*v), *f)
                    }
                };
                let (expect, risky) = match m.typed(*v, &[Type::Real]) {
                    Err(e) => (e, false),
                    Ok(s) if !m.settable(s) => (Expect::Error { to_error: true }, false),
                    Ok(_) if !x_val.is_finite() => (Expect::Error { to_error: true }, false),
                    Ok(_) => match x {
                        Real::Sane(_) => (Expect::Ok, false),
                        Real::Special(_) => (Expect::OkOrError, true),
                    },
                };
                let st = unsafe { fmi2SetReal(c, v, 1, &x_val) };
                if self.check("fmi2SetReal", st, mark, expect, SET)? == Fmi2Status::Ok {
                    self.m.risky |= risky;
                }
            }
            Op::SetInteger(v, x) => {
                let expect = match m.typed(*v, &[Type::Integer, Type::Enumeration("")]) {
                    Err(e) => e,
                    Ok(s) if !m.settable(s) => Expect::Error { to_error: true },
                    Ok(_) if (1..=2).contains(x) => Expect::Ok,
                    Ok(_) => Expect::Error { to_error: true },
                };
                let st = unsafe { fmi2SetInteger(c, v, 1, x) };
                self.check("fmi2SetInteger", st, mark, expect, SET)?;
            }
            Op::SetBoolean(v, x) => {
                let expect = match m.typed(*v, &[Type::Boolean]) {
                    Err(e) => e,
                    Ok(s) if !m.settable(s) => Expect::Error { to_error: true },
                    Ok(_) => Expect::Ok,
                };
                let st = unsafe { fmi2SetBoolean(c, v, 1, x) };
                self.check("fmi2SetBoolean", st, mark, expect, SET)?;
            }
            Op::SetString(v, x) => {
                let text = match x {
                    Str::Default => Some("default-geometry.json".to_string()),
                    Str::Absolute => Some(absolute_default()),
                    Str::Missing => Some("/no/such/dir/geometry.json".into()),
                    Str::Empty => Some(String::new()),
                    Str::Null => None,
                    Str::Text(t) => Some(t.clone()),
                };
                let (expect, risky) = match m.typed(*v, &[Type::String]) {
                    Err(e) => (e, false),
                    Ok(s) if !m.settable(s) => (Expect::Error { to_error: true }, false),
                    Ok(_) => match x {
                        Str::Default | Str::Absolute => (Expect::Ok, false),
                        Str::Missing => (Expect::Ok, true),
                        Str::Empty | Str::Null => (Expect::Error { to_error: true }, false),
                        Str::Text(t) if t.is_empty() => (Expect::Error { to_error: true }, false),
                        Str::Text(_) => (Expect::Ok, true),
                    },
                };
                let cs = text.map(|t| CString::new(t).unwrap());
                let p = cs.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
                let st = unsafe { fmi2SetString(c, v, 1, &p) };
                if self.check("fmi2SetString", st, mark, expect, SET)? == Fmi2Status::Ok {
                    self.m.risky |= risky;
                }
            }
            Op::GetReal(vrs) => {
                let all_real = vrs.iter().all(|v| m.typed(*v, &[Type::Real]).is_ok());
                let expect = if !all_real {
                    Expect::Error { to_error: true }
                } else if m.risky {
                    Expect::OkOrError
                } else {
                    Expect::Ok
                };
                let mut out = vec![f64::NAN; vrs.len()];
                let st = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
                if self.check("fmi2GetReal", st, mark, expect, GET)? == Fmi2Status::Ok {
                    for (v, x) in vrs.iter().zip(&out) {
                        prop_assert!(x.is_finite(), "{} = {x}", spec(*v).unwrap().name);
                    }
                }
            }
            Op::GetInteger(v) | Op::GetBoolean(v) | Op::GetString(v) => {
                let (which, ty) = match op {
                    Op::GetInteger(_) => (1, vec![Type::Integer, Type::Enumeration("")]),
                    Op::GetBoolean(_) => (2, vec![Type::Boolean]),
                    _ => (3, vec![Type::String]),
                };
                let expect = match m.typed(*v, &ty) {
                    Err(e) => e,
                    Ok(s) if s.causality == Causality::Output && m.risky => Expect::OkOrError,
                    Ok(_) => Expect::Ok,
                };
                let st = unsafe {
                    match which {
                        1 => fmi2GetInteger(c, v, 1, &mut 0),
                        2 => fmi2GetBoolean(c, v, 1, &mut 0),
                        _ => {
                            let mut p: *const c_char = std::ptr::null();
                            let st = fmi2GetString(c, v, 1, &mut p);
                            if st == Fmi2Status::Ok {
                                prop_assert!(!p.is_null());
                                let _ = CStr::from_ptr(p).to_str();
                            }
                            st
                        }
                    }
                };
                self.check(NAMES[which], st, mark, expect, GET)?;
            }
            Op::Derivative(v, order, x) => {
                let x_val = match x {
                    Real::Special(x) => *x,
                    // Rates that change a speed by a few rad/s or an unbalance by a few
                    // per cent over a sequence.
                    Real::Sane(f) => {
                        (f - 1.0)
                            * if real_start(*v) == 0.0 {
                                100.0
                            } else {
                                0.1 * real_start(*v)
                            }
                    }
                };
                let expect = match spec(*v) {
                    Some(s)
                        if s.causality == Causality::Input && *order == 1 && x_val.is_finite() =>
                    {
                        Expect::Ok
                    }
                    _ => Expect::Error { to_error: true },
                };
                let st = unsafe { fmi2SetRealInputDerivatives(c, v, 1, order, &x_val) };
                if self.check("fmi2SetRealInputDerivatives", st, mark, expect, SET)?
                    == Fmi2Status::Ok
                {
                    self.m.risky |= matches!(x, Real::Special(_));
                }
            }
            Op::Step(tc, h) => {
                let t = m.time;
                let h = match h {
                    Real::Special(x) => *x,
                    Real::Sane(f) => (f - 0.9) * 4.5e-3 + 1e-4,
                };
                let tc = match tc {
                    Tc::Exact => t,
                    Tc::Near => t + 1e-10 * t.abs().max(1.0),
                    Tc::Far => t + 0.5,
                    Tc::Nan => f64::NAN,
                };
                let t1 = t + h;
                // The special steps above 1 s need more than MAX_SUBSTEPS internal steps.
                let ok = h > 0.0
                    && h <= 1.0
                    && (tc - t).abs() <= 1e-9 * t.abs().max(1.0)
                    && t1 != t
                    && m.stop.is_none_or(|s| t1 <= s + 1e-9 * s.abs().max(1.0));
                let expect = if ok {
                    Expect::Step { risky: m.risky }
                } else {
                    Expect::Error { to_error: true }
                };
                let st = self.f.step(tc, h);
                if self.check("fmi2DoStep", st, mark, expect, &[StepComplete])? == Fmi2Status::Ok {
                    self.m.time = t1;
                }
            }
            Op::GetState | Op::Overwrite(_) => {
                let target = match op {
                    Op::Overwrite(i) => m.pick(*i),
                    _ => None,
                };
                let expect = match target {
                    Some(p) if m.live(p).is_none() => Expect::Error { to_error: true },
                    _ if m.risky && matches!(m.s, StepComplete | StepFailed) => Expect::OkOrError,
                    _ => Expect::Ok,
                };
                let mut p = target.unwrap_or(std::ptr::null_mut());
                let st = unsafe { fmi2GetFMUstate(c, &mut p) };
                if self.check("fmi2GetFMUstate", st, mark, expect, TAKE)? == Fmi2Status::Ok {
                    let saved = Saved {
                        ptr: p,
                        s: self.m.s,
                        time: self.m.time,
                        stop: self.m.stop,
                        risky: self.m.risky,
                    };
                    match self.m.live(p) {
                        Some(i) => self.m.states[i] = saved,
                        None => self.m.states.push(saved),
                    }
                }
            }
            Op::SetState(i) => {
                let target = m.pick(*i);
                let saved = target.and_then(|p| m.live(p)).map(|k| m.states[k].clone());
                let expect = match &saved {
                    None => Expect::Error { to_error: true },
                    Some(s) if s.s == Error => Expect::Error { to_error: true },
                    Some(s) if s.risky => Expect::OkOrError,
                    Some(_) => Expect::Ok,
                };
                let st = self.f.restore(target.unwrap_or(std::ptr::null_mut()));
                if self.check("fmi2SetFMUstate", st, mark, expect, ALL)? == Fmi2Status::Ok {
                    let s = saved.unwrap();
                    self.m.s = if s.s == StepFailed { StepComplete } else { s.s };
                    self.m.time = s.time;
                    self.m.stop = s.stop;
                    self.m.risky = s.risky;
                }
            }
            Op::FreeState(i) => {
                let mut target = m.pick(*i).unwrap_or(std::ptr::null_mut());
                let live = m.live(target);
                let expect = if target.is_null() || live.is_some() {
                    Expect::Ok
                } else {
                    Expect::Error { to_error: true }
                };
                let st = unsafe { fmi2FreeFMUstate(c, &mut target) };
                if self.check("fmi2FreeFMUstate", st, mark, expect, ALL)? == Fmi2Status::Ok
                    && let Some(k) = live
                {
                    prop_assert!(target.is_null());
                    let s = self.m.states.remove(k);
                    self.m.freed.push(s.ptr);
                }
            }
            Op::RoundTrip(i, damage) => self.round_trip(*i, damage)?,
            Op::Status(which, kind) => {
                let names = [
                    "fmi2GetStatus",
                    "fmi2GetRealStatus",
                    "fmi2GetIntegerStatus",
                    "fmi2GetBooleanStatus",
                    "fmi2GetStringStatus",
                ];
                let available = matches!((which, kind), (1, 2) | (3, 3));
                let expect = if available {
                    Expect::Ok
                } else {
                    Expect::Discard
                };
                let mut real = f64::NAN;
                let st = unsafe {
                    match which {
                        0 => fmi2GetStatus(c, *kind, &mut 0),
                        1 => fmi2GetRealStatus(c, *kind, &mut real),
                        2 => fmi2GetIntegerStatus(c, *kind, &mut 0),
                        3 => fmi2GetBooleanStatus(c, *kind, &mut 0),
                        _ => fmi2GetStringStatus(c, *kind, &mut std::ptr::null()),
                    }
                };
                let name = names[*which as usize];
                // A crafted state may hold a last successful time other than its time.
                if self.check(name, st, mark, expect, STATUS)? == Fmi2Status::Ok
                    && *which == 1
                    && !self.m.risky
                {
                    prop_assert_eq!(real, self.m.time, "fmi2LastSuccessfulTime");
                }
            }
            Op::DebugLogging(on, cats) => {
                let names: Vec<&str> = cats
                    .iter()
                    .map(|&k| LOG_CATEGORIES.get(k).map_or("noSuchCategory", |c| c.0))
                    .collect();
                let known = names.iter().all(|n| *n != "noSuchCategory");
                let expect = if known {
                    Expect::Ok
                } else {
                    Expect::Error { to_error: true }
                };
                let cs: Vec<CString> = names.iter().map(|n| CString::new(*n).unwrap()).collect();
                let ps: Vec<*const c_char> = cs.iter().map(|s| s.as_ptr()).collect();
                let st = unsafe { fmi2SetDebugLogging(c, i32::from(*on), ps.len(), ps.as_ptr()) };
                if self.check("fmi2SetDebugLogging", st, mark, expect, ALL)? == Fmi2Status::Ok {
                    let all = names.is_empty() || names.contains(&"logAll");
                    for (k, cat) in LOG_CATEGORIES.iter().enumerate() {
                        if all || names.contains(&cat.0) {
                            self.m.categories[k] = *on;
                        }
                    }
                }
            }
            Op::NullArgument(which) => self.null_argument(*which)?,
            Op::Legal(k) => {
                let next = match m.s {
                    Instantiated => vec![Op::Setup(Real::Sane(0.9), None), Op::Enter],
                    Init => vec![Op::Exit],
                    StepComplete => vec![Op::Step(
                        Tc::Exact,
                        Real::Sane(0.9 + 0.2 * (k % 8) as f64 / 8.0),
                    )],
                    StepFailed => match m.states.iter().position(|s| s.s != Error) {
                        Some(i) => vec![Op::SetState(i)],
                        None => vec![Op::Reset],
                    },
                    Terminated | Error => vec![Op::Reset],
                };
                for op in next {
                    self.run(&op)?;
                }
            }
            Op::Unsupported(which) => {
                let (name, allowed, st): (&str, &[S], Fmi2Status) = unsafe {
                    match which {
                        0 => (
                            "fmi2GetDirectionalDerivative",
                            GET,
                            fmi2GetDirectionalDerivative(
                                c,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            ),
                        ),
                        1 => (
                            "fmi2GetRealOutputDerivatives",
                            &[StepComplete, StepFailed, Terminated, Error],
                            fmi2GetRealOutputDerivatives(
                                c,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            ),
                        ),
                        _ => (
                            "fmi2CancelStep",
                            &[StepComplete, StepFailed],
                            fmi2CancelStep(c),
                        ),
                    }
                };
                self.check(name, st, mark, Expect::Error { to_error: true }, allowed)?;
            }
        }
        Ok(())
    }

    fn round_trip(&mut self, i: usize, damage: &Damage) -> Result<(), TestCaseError> {
        let c = self.f.c;
        let Some(p) = self.m.pick(i) else {
            return Ok(());
        };
        let Some(k) = self.m.live(p) else {
            return Ok(());
        };
        let origin = self.m.states[k].clone();
        let mark = self.f.mark();
        let mut size = 0usize;
        let st = unsafe { fmi2SerializedFMUstateSize(c, p, &mut size) };
        self.check("fmi2SerializedFMUstateSize", st, mark, Expect::Ok, ALL)?;
        let mut bytes = vec![0u8; size];
        let short = matches!(damage, Damage::ShortBuffer);
        let n = if short { size - 1 } else { size };
        let mark = self.f.mark();
        let st = unsafe { fmi2SerializeFMUstate(c, p, bytes.as_mut_ptr() as *mut c_char, n) };
        let expect = if short {
            Expect::Error { to_error: true }
        } else {
            Expect::Ok
        };
        if self.check("fmi2SerializeFMUstate", st, mark, expect, ALL)? != Fmi2Status::Ok {
            return Ok(());
        }
        let mut meta = origin.clone();
        let mut framed = false;
        match damage {
            Damage::Intact | Damage::ShortBuffer => framed = true,
            Damage::Flip(i, x) => bytes[i % size] ^= x,
            Damage::Truncate(n) => bytes.truncate(n % size),
            Damage::Extend(x) => bytes.push(*x),
            Damage::Garbage(g) => bytes = g.clone(),
            Damage::Craft(craft) => {
                let mut s = state::decode(&bytes).expect("the FMU's own bytes decode");
                match craft {
                    Craft::Fsm(code) => s.fsm = Fsm::from_code(*code).unwrap_or(Fsm::Fatal),
                    Craft::Time(t) => s.time = *t,
                    Craft::Stop(t) => s.stop_time = Some(*t),
                    Craft::Value(i, x) => {
                        let i = i % s.fixed.values.len();
                        s.fixed.values[i] = Value::Real(*x);
                    }
                    Craft::SimNumber(i, x) => {
                        if let Run::Simulation(v) = &mut s.run {
                            let i = i % v.len();
                            v[i] = *x;
                        }
                    }
                    Craft::SimTruncate(n) => {
                        if let Run::Simulation(v) = &mut s.run {
                            v.truncate(n % v.len());
                        }
                    }
                    Craft::NoSim => {
                        if let Run::Simulation(_) = s.run {
                            s.run = Run::Pending {
                                owned: Default::default(),
                                rates: Vec::new(),
                            };
                        }
                    }
                    Craft::DropValue => {
                        s.fixed.values.pop();
                    }
                }
                bytes = state::encode(&s);
                framed = state::decode(&bytes).is_ok();
                meta.s = match s.fsm {
                    Fsm::Instantiated => Instantiated,
                    Fsm::InitializationMode => Init,
                    Fsm::StepComplete | Fsm::StepCanceled => StepComplete,
                    Fsm::StepFailed => StepFailed,
                    Fsm::Terminated => Terminated,
                    _ => Error,
                };
                meta.time = s.time;
                meta.stop = s.stop_time;
                meta.risky = true;
            }
        }
        let expect = if framed {
            Expect::Ok
        } else {
            Expect::Error { to_error: true }
        };
        let mark = self.f.mark();
        let mut q: Fmi2FmuState = std::ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut q)
        };
        if self.check("fmi2DeSerializeFMUstate", st, mark, expect, ALL)? == Fmi2Status::Ok {
            prop_assert!(!q.is_null());
            meta.ptr = q;
            self.m.states.push(meta);
        }
        Ok(())
    }

    fn null_argument(&mut self, which: u8) -> Result<(), TestCaseError> {
        let c = self.f.c;
        let mark = self.f.mark();
        let null = std::ptr::null_mut();
        let e = Expect::Error { to_error: true };
        let (name, allowed, expect, st): (&str, &[S], Expect, Fmi2Status) = unsafe {
            match which {
                0 => (
                    "fmi2SetReal",
                    SET,
                    e,
                    fmi2SetReal(c, std::ptr::null(), 1, &1.0),
                ),
                1 => (
                    "fmi2GetReal",
                    GET,
                    e,
                    fmi2GetReal(c, &vr("lp.speed"), 1, null as *mut f64),
                ),
                2 => (
                    "fmi2GetFMUstate",
                    TAKE,
                    e,
                    fmi2GetFMUstate(c, null as *mut Fmi2FmuState),
                ),
                3 => {
                    let b = [0 as c_char; 4];
                    let st = fmi2DeSerializeFMUstate(c, b.as_ptr(), 4, null as *mut Fmi2FmuState);
                    ("fmi2DeSerializeFMUstate", ALL, e, st)
                }
                4 => {
                    let st = fmi2SerializedFMUstateSize(c, null, null as *mut usize);
                    ("fmi2SerializedFMUstateSize", ALL, e, st)
                }
                5 => {
                    let st = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, null as *mut f64);
                    ("fmi2GetRealStatus", STATUS, e, st)
                }
                6 => (
                    "fmi2SetDebugLogging",
                    ALL,
                    e,
                    fmi2SetDebugLogging(c, 1, 1, std::ptr::null()),
                ),
                7 => (
                    "fmi2SetReal",
                    SET,
                    Expect::Ok,
                    fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null()),
                ),
                _ => {
                    // No instance, so nowhere to log: an error all the same.
                    let st = fmi2DoStep(null, 0.0, 1e-3, 0);
                    prop_assert_eq!(st, Fmi2Status::Error);
                    return Ok(());
                }
            }
        };
        self.check(name, st, mark, expect, allowed)?;
        Ok(())
    }

    /// After anything: reset, then a full legal run with finite outputs.
    fn recover(&mut self) -> Result<(), TestCaseError> {
        let f = &self.f;
        let tail = f.mark().saturating_sub(10);
        prop_assert_eq!(f.reset(), Fmi2Status::Ok, "{:?}", f.since(tail));
        prop_assert_eq!(f.set("lp.speed", W3000), Fmi2Status::Ok);
        prop_assert_eq!(f.set("hp.speed", -1.7 * W3000), Fmi2Status::Ok);
        let mark = f.mark();
        f.init(0.0, None);
        for k in 0..20 {
            prop_assert_eq!(f.step(k as f64 * 5e-4, 5e-4), Fmi2Status::Ok);
        }
        let outputs: Vec<u32> = real_outputs();
        let y = f.get_all(&outputs);
        prop_assert!(y.iter().all(|x| x.is_finite()), "{y:?}");
        prop_assert!(y.iter().any(|x| *x != 0.0));
        prop_assert!((f.get("lp.angle") - W3000 * 0.01).abs() < 1e-9);
        prop_assert_eq!(unsafe { fmi2Terminate(f.c) }, Fmi2Status::Ok);
        let errors: Vec<Entry> = f
            .since(mark)
            .into_iter()
            .filter(|e| e.status >= 3)
            .collect();
        prop_assert!(errors.is_empty(), "{errors:?}");
        for s in std::mem::take(&mut self.m.states) {
            let mut p = s.ptr;
            prop_assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut p) }, Fmi2Status::Ok);
        }
        Ok(())
    }
}

/// A bad instantiation (it must fail and say why), then a good one with a random resource
/// location and logging on or off.
fn instantiate(bad: u8, resources: u8, logging_on: bool) -> Result<Fmu, TestCaseError> {
    let bad_args = match bad {
        0 => Some(Args {
            guid: Some("{00000000-0000-0000-0000-000000000000}"),
            ..Args::default()
        }),
        1 => Some(Args {
            name: Some(""),
            ..Args::default()
        }),
        2 => Some(Args {
            guid: None,
            ..Args::default()
        }),
        3 => Some(Args {
            fmu_type: 7,
            ..Args::default()
        }),
        _ => None,
    };
    if let Some(a) = bad_args {
        let log = harness::Log::default();
        prop_assert!(harness::instantiate(&a, &log).is_null());
        let log = log.into_inner().unwrap();
        prop_assert!(
            log.iter()
                .any(|e| e.status == 3 && e.text.contains("fmi2Instantiate")),
            "{log:?}"
        );
    }
    let uri = [
        "file:///tmp",
        "http://example.org/x",
        "not a uri",
        "",
        "file:///no%zzdir",
    ];
    let f = Fmu::with(&Args {
        name: Some("prop"),
        resources: uri.get(resources as usize).copied(),
        logging_on,
        ..Args::default()
    });
    Ok(f)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(CASES),
        max_shrink_iters: 2000,
        source_file: Some(file!()),
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
        )),
        ..ProptestConfig::default()
    }
}

#[test]
fn random_call_sequences_keep_the_fmi_contract() {
    let sequences = (
        0u8..6,
        0u8..7,
        any::<bool>(),
        proptest::collection::vec(op(), 1..60),
    );
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let result = runner.run(&sequences, |(bad, resources, logging_on, ops)| {
        let f = instantiate(bad, resources, logging_on)?;
        let mut r = Runner { f, m: Model::new() };
        for op in &ops {
            r.run(op)?;
        }
        r.recover()
    });
    let tally = TALLY.lock().unwrap().clone();
    for ((name, status), n) in &tally {
        eprintln!("{name:32} {status} {n:6}");
    }
    if let Err(e) = result {
        panic!("{e}");
    }
}
