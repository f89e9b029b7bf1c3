//! The C API called in-process, as an importer would: an instance with its own message log
//! (the logger's component environment points to it, so tests on parallel threads never see
//! each other's messages) and typed helpers for the calls the tests make.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use dual_rotor_casing::fmi2::ffi::*;
use dual_rotor_casing::fmi2::*;
use dual_rotor_casing::vars::GUID;
use dual_rotor_casing::vars::variables;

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
/// System V ABI these tests run on. `env` is the instance's [`Log`].
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    unsafe {
        assert_eq!(CStr::from_ptr(fmt).to_str().unwrap(), "%s");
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

/// The value reference of a variable.
pub fn vr(name: &str) -> u32 {
    variables()
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// The names of every Real output, in table order.
pub fn output_names() -> Vec<String> {
    use dual_rotor_casing::vars::{Causality, Type};
    variables()
        .iter()
        .filter(|s| s.causality == Causality::Output && s.ty == Type::Real)
        .map(|s| s.name.clone())
        .collect()
}

/// The arguments of fmi2Instantiate, valid ones by default.
pub struct Args<'a> {
    pub name: Option<&'a str>,
    pub fmu_type: c_int,
    pub guid: Option<&'a str>,
    pub resources: Option<&'a str>,
    pub callbacks: bool,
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
            logging_on: false,
        }
    }
}

/// Call fmi2Instantiate; the log receives its messages and must outlive the instance.
pub fn instantiate(a: &Args, log: &Log) -> Fmi2Component {
    let cs = |s: Option<&str>| s.map(|s| CString::new(s).unwrap());
    let ptr = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
    let (name, guid, res) = (cs(a.name), cs(a.guid), cs(a.resources));
    let cb = callbacks(log);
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
    pub fn new(name: &str) -> Self {
        Self::with(&Args {
            name: Some(name),
            ..Args::default()
        })
    }

    /// Instantiate with these arguments; panics if fmi2Instantiate returns NULL.
    pub fn with(a: &Args) -> Self {
        let log = Box::new(Log::default());
        let c = instantiate(a, &log);
        assert!(
            !c.is_null(),
            "fmi2Instantiate failed: {:?}",
            log.lock().unwrap()
        );
        Fmu { c, log }
    }

    /// The number of messages logged so far, to pass to [`Self::since`].
    pub fn mark(&self) -> usize {
        self.log.lock().unwrap().len()
    }

    /// The messages logged after `mark`.
    pub fn since(&self, mark: usize) -> Vec<Entry> {
        self.log.lock().unwrap()[mark..].to_vec()
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Fmi2Status {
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
        unsafe {
            assert_eq!(self.setup(start, stop), Fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Fmi2Status::Ok);
            assert_eq!(
                fmi2ExitInitializationMode(self.c),
                Fmi2Status::Ok,
                "{:?}",
                self.log.lock().unwrap()
            );
        }
    }

    pub fn set(&self, name: &str, v: f64) -> Fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &v) }
    }

    pub fn set_bool(&self, name: &str, v: bool) -> Fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr(name), 1, &i32::from(v)) }
    }

    pub fn set_string(&self, name: &str, v: &str) -> Fmi2Status {
        let s = CString::new(v).unwrap();
        unsafe { fmi2SetString(self.c, &vr(name), 1, &s.as_ptr()) }
    }

    /// fmi2GetReal of one variable; the call must succeed.
    pub fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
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
            unsafe { fmi2GetBoolean(self.c, &vr(name), 1, &mut v) },
            Fmi2Status::Ok,
            "get {name}"
        );
        v != 0
    }

    /// fmi2GetReal of value references `vrs`; the call must succeed.
    pub fn get_all(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            Fmi2Status::Ok
        );
        out
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }

    pub fn reset(&self) -> Fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime); the call must succeed.
    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
            Fmi2Status::Ok
        );
        t
    }

    /// A new FMU state; the call must succeed.
    pub fn save(&self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi2GetFMUstate(self.c, &mut s) },
            Fmi2Status::Ok,
            "{:?}",
            self.log.lock().unwrap()
        );
        s
    }

    pub fn restore(&self, s: Fmi2FmuState) -> Fmi2Status {
        unsafe { fmi2SetFMUstate(self.c, s) }
    }

    /// The serialized bytes of an FMU state; the calls must succeed.
    pub fn serialize(&self, s: Fmi2FmuState) -> Vec<c_char> {
        let mut size = 0usize;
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
        let r = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        (r, s)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Whether a message of `status` containing every one of `needles` was logged.
pub fn logged(log: &[Entry], status: Fmi2Status, needles: &[&str]) -> bool {
    log.iter()
        .any(|e| e.status == status as i32 && needles.iter().all(|n| e.text.contains(n)))
}

/// 3000 rev/min in rad/s: the LP speed of the paper's Table 2 case (eta = -1.7).
pub const W3000: f64 = 3000.0 * std::f64::consts::PI / 30.0;
