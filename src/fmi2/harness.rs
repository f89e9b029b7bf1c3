//! The C API called in-process, as an importer calls it: the one harness of the tests,
//! examples, benchmarks and fuzz targets.
//!
//! - [`Fmu`] owns one instance (freed on drop) and its message log: the logger's component
//!   environment points to that instance's [`Log`], so instances on parallel threads never see
//!   each other's messages. [`Fmu::quiet`] passes no logger at all (long runs, the allocation
//!   count, fuzzing), so nothing accumulates.
//! - [`Fmu::table2`] is the paper's Table 2 case (LP 3000 rev/min, HP = -1.7 x LP, every other
//!   variable at its start value), instantiated and not yet initialised so that a caller can
//!   set more before [`Fmu::init`].
//! - Value references are looked up by name through [`crate::vars::by_name`] ([`vr`]).
//!
//! This is test support: every helper that says "must succeed" panics with the instance's log
//! when the call does not, as a test assertion does. Nothing in the FMU's exports calls it.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use super::ffi::{
    FMI2_COSIMULATION, FMI2_LAST_SUCCESSFUL_TIME, Fmi2CallbackFunctions, Fmi2Component,
    Fmi2FmuState, Fmi2Status,
};
use super::{
    fmi2DeSerializeFMUstate, fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode,
    fmi2FreeFMUstate, fmi2FreeInstance, fmi2GetBoolean, fmi2GetFMUstate, fmi2GetReal,
    fmi2GetRealStatus, fmi2Instantiate, fmi2Reset, fmi2SerializeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SetBoolean, fmi2SetFMUstate, fmi2SetInteger, fmi2SetReal,
    fmi2SetString, fmi2SetupExperiment,
};
use crate::vars::{self, Causality, GUID, Type};

/// 3000 rev/min in rad/s: the LP speed of the paper's Table 2 case.
pub const W3000: f64 = vars::spec::TABLE2_LP_SPEED;

/// The speed ratio HP / LP of the Table 2 case (counter-rotation).
pub const TABLE2_ETA: f64 = vars::spec::TABLE2_SPEED_RATIO;

/// The spool speeds of the Table 2 case, rad/s: [`lp.speed`, `hp.speed`], also the inputs'
/// start values.
pub const TABLE2_SPEEDS: [f64; 2] = vars::spec::START_SPEEDS;

/// One message received through the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub status: i32,
    pub category: String,
    pub text: String,
}

/// Where the logger puts the messages of one instance.
pub type Log = Mutex<Vec<Entry>>;

/// The logger. The FMI logger type is variadic; this non-variadic function has the same
/// calling convention for the arguments actually passed ("%s" and one string) on the x86_64
/// System V ABI the tests run on. `env` is the instance's [`Log`] (or NULL: dropped).
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings and the format "%s" with one string
    // argument; `env` is NULL or the `Log` of a live `Fmu`.
    unsafe {
        assert_eq!(CStr::from_ptr(fmt).to_str().ok(), Some("%s"));
        let entry = Entry {
            status,
            category: CStr::from_ptr(category).to_string_lossy().into_owned(),
            text: CStr::from_ptr(arg).to_string_lossy().into_owned(),
        };
        if let Some(log) = (env as *const Log).as_ref() {
            log.lock().unwrap_or_else(|e| e.into_inner()).push(entry);
        }
    }
}

/// Callbacks whose logger writes into `log` (NULL: messages are dropped).
pub fn callbacks(log: *const Log) -> Fmi2CallbackFunctions {
    type Plain = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    let plain: Plain = logger;
    Fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<
                Plain,
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(plain)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *mut c_void,
    }
}

/// Callbacks without a logger: the FMU has nowhere to write and drops every message.
pub fn quiet_callbacks() -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// The value reference of a variable; panics if there is none of that name.
pub fn vr(name: &str) -> u32 {
    vars::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// The names of every Real output, in table order.
pub fn output_names() -> Vec<String> {
    vars::variables()
        .iter()
        .filter(|s| s.causality == Causality::Output && s.ty == Type::Real)
        .map(|s| s.name.clone())
        .collect()
}

/// The value references of every Real output, in table order.
pub fn real_outputs() -> Vec<u32> {
    vars::variables()
        .iter()
        .filter(|s| s.causality == Causality::Output && s.ty == Type::Real)
        .map(|s| s.vr)
        .collect()
}

/// The value references of every Real variable (parameters, inputs and outputs), in table order.
pub fn reals() -> Vec<u32> {
    vars::variables()
        .iter()
        .filter(|s| s.ty == Type::Real)
        .map(|s| s.vr)
        .collect()
}

/// The arguments of fmi2Instantiate, valid ones by default.
pub struct Args<'a> {
    pub name: Option<&'a str>,
    pub fmu_type: c_int,
    pub guid: Option<&'a str>,
    pub resources: Option<&'a str>,
    /// Pass the callback functions (false: NULL, which the FMU refuses).
    pub callbacks: bool,
    /// Pass a logger in the callbacks (false: [`quiet_callbacks`]).
    pub logger: bool,
    pub logging_on: bool,
}

impl Default for Args<'_> {
    fn default() -> Self {
        Args {
            name: Some("test"),
            fmu_type: FMI2_COSIMULATION,
            guid: Some(GUID),
            resources: None,
            callbacks: true,
            logger: true,
            logging_on: false,
        }
    }
}

/// Call fmi2Instantiate; the log receives its messages and must outlive the instance.
pub fn instantiate(a: &Args, log: &Log) -> Fmi2Component {
    let cs = |s: Option<&str>| s.map(|s| CString::new(s).expect("no NUL in the argument"));
    let ptr = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
    let (name, guid, res) = (cs(a.name), cs(a.guid), cs(a.resources));
    let cb = if a.logger {
        callbacks(log)
    } else {
        quiet_callbacks()
    };
    // SAFETY: NUL-terminated strings or NULL, and callbacks valid during the call.
    unsafe {
        fmi2Instantiate(
            ptr(&name),
            a.fmu_type,
            ptr(&guid),
            ptr(&res),
            if a.callbacks { &cb } else { std::ptr::null() },
            0,
            i32::from(a.logging_on),
        )
    }
}

/// An instance and its message log; freed on drop.
pub struct Fmu {
    pub c: Fmi2Component,
    pub log: Box<Log>,
}

impl Fmu {
    /// An instance named `name` with a logger into [`Fmu::log`].
    pub fn new(name: &str) -> Self {
        Self::with(&Args {
            name: Some(name),
            ..Args::default()
        })
    }

    /// An instance named `name` without a logger (the FMU drops its messages).
    pub fn quiet(name: &str) -> Self {
        Self::with(&Args {
            name: Some(name),
            logger: false,
            ..Args::default()
        })
    }

    /// The Table 2 case: [`Fmu::new`] with [`TABLE2_SPEEDS`] set, not yet initialised.
    pub fn table2(name: &str) -> Self {
        Self::new(name).with_table2_speeds()
    }

    /// Instantiate with these arguments; panics if fmi2Instantiate returns NULL.
    pub fn with(a: &Args) -> Self {
        let log = Box::new(Log::default());
        let c = instantiate(a, &log);
        assert!(!c.is_null(), "fmi2Instantiate failed: {:?}", log_of(&log));
        Fmu { c, log }
    }

    /// This instance with the Table 2 speeds set (`lp.speed`, then `hp.speed`); each set must
    /// succeed.
    pub fn with_table2_speeds(self) -> Self {
        for (name, w) in ["lp.speed", "hp.speed"].into_iter().zip(TABLE2_SPEEDS) {
            assert_eq!(
                self.set(name, w),
                Fmi2Status::Ok,
                "{name}: {:?}",
                self.all()
            );
        }
        self
    }

    /// Every message logged so far.
    pub fn all(&self) -> Vec<Entry> {
        log_of(&self.log)
    }

    /// The number of messages logged so far, to pass to [`Self::since`].
    pub fn mark(&self) -> usize {
        self.log.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    /// The messages logged after `mark`.
    pub fn since(&self, mark: usize) -> Vec<Entry> {
        self.log.lock().unwrap_or_else(|e| e.into_inner())[mark..].to_vec()
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Fmi2Status {
        // SAFETY: a live component.
        unsafe {
            fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// Set up, enter and exit initialisation mode; each must succeed.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), Fmi2Status::Ok, "{:?}", self.all());
        // SAFETY: a live component.
        unsafe {
            assert_eq!(
                fmi2EnterInitializationMode(self.c),
                Fmi2Status::Ok,
                "{:?}",
                self.all()
            );
            assert_eq!(
                fmi2ExitInitializationMode(self.c),
                Fmi2Status::Ok,
                "{:?}",
                self.all()
            );
        }
    }

    pub fn set(&self, name: &str, v: f64) -> Fmi2Status {
        // SAFETY: one value reference, one value.
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &v) }
    }

    pub fn set_bool(&self, name: &str, v: bool) -> Fmi2Status {
        // SAFETY: as above.
        unsafe { fmi2SetBoolean(self.c, &vr(name), 1, &i32::from(v)) }
    }

    pub fn set_int(&self, name: &str, v: i32) -> Fmi2Status {
        // SAFETY: as above.
        unsafe { fmi2SetInteger(self.c, &vr(name), 1, &v) }
    }

    pub fn set_string(&self, name: &str, v: &str) -> Fmi2Status {
        let s = CString::new(v).expect("no NUL in the value");
        // SAFETY: as above; the string outlives the call.
        unsafe { fmi2SetString(self.c, &vr(name), 1, &s.as_ptr()) }
    }

    /// fmi2GetReal of one variable; the call must succeed.
    pub fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            // SAFETY: one value reference, one value.
            unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) },
            Fmi2Status::Ok,
            "get {name}"
        );
        v
    }

    /// fmi2GetBoolean of one variable; the call must succeed.
    pub fn get_bool(&self, name: &str) -> bool {
        let mut v = -1;
        assert_eq!(
            // SAFETY: as above.
            unsafe { fmi2GetBoolean(self.c, &vr(name), 1, &mut v) },
            Fmi2Status::Ok,
            "get {name}"
        );
        v != 0
    }

    /// fmi2GetReal of value references `vrs` into `out` (of the same length), allocating
    /// nothing; the call must succeed.
    pub fn get_into(&self, vrs: &[u32], out: &mut [f64]) {
        assert_eq!(vrs.len(), out.len(), "as many values as value references");
        assert_eq!(
            // SAFETY: arrays of equal length.
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            Fmi2Status::Ok
        );
    }

    /// fmi2GetReal of value references `vrs`; the call must succeed.
    pub fn get_all(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        self.get_into(vrs, &mut out);
        out
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }

    pub fn reset(&self) -> Fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2Reset(self.c) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime); the call must succeed.
    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            // SAFETY: a live component and an out-pointer.
            unsafe { fmi2GetRealStatus(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
            Fmi2Status::Ok
        );
        t
    }

    /// A new FMU state; the call must succeed.
    pub fn save(&self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            // SAFETY: a live component and an out-pointer.
            unsafe { fmi2GetFMUstate(self.c, &mut s) },
            Fmi2Status::Ok,
            "{:?}",
            self.all()
        );
        s
    }

    /// fmi2SetFMUstate of `s` (a state of this instance, or any pointer to test the checks).
    // The FMU looks `s` up in the instance's registry of states before it reads through it.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn restore(&self, s: Fmi2FmuState) -> Fmi2Status {
        // SAFETY: a live component; the FMU checks `s` before reading it.
        unsafe { fmi2SetFMUstate(self.c, s) }
    }

    /// fmi2FreeFMUstate of `*s`, which becomes NULL.
    pub fn free_state(&self, s: &mut Fmi2FmuState) -> Fmi2Status {
        // SAFETY: as for `restore`.
        unsafe { fmi2FreeFMUstate(self.c, s) }
    }

    /// The serialized bytes of an FMU state; the calls must succeed.
    #[allow(clippy::not_unsafe_ptr_arg_deref)] // as for `restore`
    pub fn serialize(&self, s: Fmi2FmuState) -> Vec<c_char> {
        let mut size = 0usize;
        // SAFETY: a buffer of the size the FMU asked for.
        unsafe {
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, s, &mut size),
                Fmi2Status::Ok
            );
            let mut bytes = vec![0 as c_char; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr(), size),
                Fmi2Status::Ok
            );
            bytes
        }
    }

    /// fmi2DeSerializeFMUstate of `bytes` into a new state.
    pub fn deserialize(&self, bytes: &[c_char]) -> (Fmi2Status, Fmi2FmuState) {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: a buffer of its length and an out-pointer.
        let r = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        (r, s)
    }

    /// The instance's state now, serialized: get, size, serialize and free an FMU state; each
    /// call must succeed.
    pub fn state_bytes(&self) -> Vec<u8> {
        let mut s = self.save();
        let mut n = 0usize;
        // SAFETY: a state of this instance and a buffer of the size the FMU asked for.
        let bytes = unsafe {
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, s, &mut n),
                Fmi2Status::Ok
            );
            let mut bytes = vec![0u8; n];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), n),
                Fmi2Status::Ok
            );
            bytes
        };
        assert_eq!(self.free_state(&mut s), Fmi2Status::Ok);
        bytes
    }

    /// Continue from serialized `bytes`: deserialize, set and free an FMU state; each call must
    /// succeed.
    pub fn restore_bytes(&self, bytes: &[u8]) {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: a buffer of its length and an out-pointer.
        let st =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        assert_eq!(st, Fmi2Status::Ok, "deserialize: {:?}", self.all());
        assert_eq!(self.restore(s), Fmi2Status::Ok, "set: {:?}", self.all());
        assert_eq!(self.free_state(&mut s), Fmi2Status::Ok);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the component of this `Fmu`, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn log_of(log: &Log) -> Vec<Entry> {
    log.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

/// Whether a message of `status` containing every one of `needles` was logged.
pub fn logged(log: &[Entry], status: Fmi2Status, needles: &[&str]) -> bool {
    log.iter()
        .any(|e| e.status == status as i32 && needles.iter().all(|n| e.text.contains(n)))
}
