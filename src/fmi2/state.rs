//! FMU states: the serialized format (versioned, self-checking bytes) and the registry of the
//! states an instance handed out.
//!
//! Each piece of state is stored once. Before the simulation exists (instantiated,
//! initialization mode) the parameter store owns every value: the state holds the fixed
//! parameters and the inputs' and tunable parameters' values with the inputs' rates. From
//! initialization on the simulation owns time, inputs and rub settings: the state holds the
//! fixed parameters and the simulation's snapshot, and nothing of what the snapshot holds.
//!
//! Layout (little endian): magic `DRCSTATE`, format version (u32), GUID (u32 length + UTF-8),
//! the FSM state (u8), start time, stop time flag (u8) and value, time and last successful
//! time (f64; both the time of the last completed step, written twice and checked equal), the
//! fixed parameters (u32 count, then per value a tag byte and its payload; u32 count and one
//! byte per explicit flag), then a tag byte: 0 and the pending inputs and tunable parameters
//! (values and flags as before, u32 count + f64 rates), or 1 and the simulation's snapshot
//! (u32 count + f64s); a trailing FNV-1a 64-bit checksum of everything before it.

use std::collections::HashMap;
use std::ffi::c_void;
use std::fmt;

use super::fsm::Fsm;
use crate::vars::params::Values;
use crate::vars::{GUID, MODEL_IDENTIFIER, Value};

const MAGIC: &[u8; 8] = b"DRCSTATE";
/// 4: the simulation's snapshot holds the rub pair's state (version 3 re-evaluated it on
/// restore); 3: it ends with its cached factorisations' keys (version 2 did not have them;
/// version 1 held every value and the simulation's copy).
const VERSION: u32 = 4;
/// Upper bound on any count in the bytes, against absurd allocations from garbage.
const MAX_COUNT: u32 = 1 << 20;

/// The contents of an FMU state.
#[derive(Debug, Clone, PartialEq)]
pub struct Saved {
    pub guid: String,
    pub fsm: Fsm,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The state's time and its last successful time: both the time of the last completed
    /// step (the start time before the simulation exists).
    pub time: f64,
    pub last_successful_time: f64,
    /// The fixed parameters, which the simulation is built from.
    pub fixed: Values,
    pub run: Run,
}

/// Who owned time, inputs and rub settings when the state was saved.
#[derive(Debug, Clone, PartialEq)]
pub enum Run {
    /// No simulation yet (instantiated, initialization mode): the inputs' and tunable
    /// parameters' values, and the inputs' rates.
    Pending { owned: Values, rates: Vec<f64> },
    /// The simulation's snapshot: time, state, inputs and their rates, rub settings.
    Simulation(Vec<f64>),
}

/// Why bytes or a pointer are not a usable FMU state.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    TooShort {
        len: usize,
    },
    BadMagic,
    Version {
        found: u32,
    },
    Checksum,
    /// The bytes end before the field being read.
    EndsEarly,
    ImplausibleCount {
        count: u32,
    },
    NotUtf8,
    ForeignGuid {
        guid: String,
    },
    FsmCode {
        code: u8,
    },
    ValueTag {
        tag: u8,
    },
    SimulationFlag {
        flag: u8,
    },
    StrayBytes {
        count: usize,
    },
    NotFinite {
        what: &'static str,
    },
    /// A state saved in the error or fatal state (fmi2GetFMUstate refuses to take one).
    SavedInError,
    /// A last successful time other than the time: the FMU never saves one.
    TimesDiffer {
        time: f64,
        last: f64,
    },
    /// Pending values in a state after initialization, or a snapshot before it.
    RunMismatch {
        fsm: Fsm,
    },
    /// Pending values whose time is not the start time.
    PendingTime {
        time: f64,
        start: f64,
    },
    /// A time other than that of the simulation's snapshot (found when it is restored).
    SnapshotTime {
        time: f64,
        snapshot: f64,
    },
    /// A NULL `fmi2FMUstate`.
    Null,
    /// A pointer that is not a live state of this instance.
    Unknown,
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::TooShort { len } => {
                write!(f, "{len} bytes are too few to be an FMU state")
            }
            StateError::BadMagic => {
                write!(
                    f,
                    "not an FMU state of {MODEL_IDENTIFIER} (bad magic number)"
                )
            }
            StateError::Version { found } => {
                write!(
                    f,
                    "format version {found}, this FMU reads version {VERSION}"
                )
            }
            StateError::Checksum => write!(f, "checksum mismatch: the bytes are corrupt"),
            StateError::EndsEarly => write!(f, "the bytes end early"),
            StateError::ImplausibleCount { count } => write!(f, "implausible count {count}"),
            StateError::NotUtf8 => write!(f, "a string is not UTF-8"),
            StateError::ForeignGuid { guid } => {
                write!(f, "made by another model (GUID {guid}, this FMU is {GUID})")
            }
            StateError::FsmCode { code } => write!(f, "bad FSM state code {code}"),
            StateError::ValueTag { tag } => write!(f, "bad value tag {tag}"),
            StateError::SimulationFlag { flag } => write!(f, "bad simulation flag {flag}"),
            StateError::StrayBytes { count } => write!(f, "{count} stray bytes after the state"),
            StateError::NotFinite { what } => write!(f, "the {what} is not finite"),
            StateError::SavedInError => write!(f, "it was saved in an error state"),
            StateError::RunMismatch { fsm } => write!(
                f,
                "a state saved in {fsm:?} must hold {}",
                if matches!(fsm, Fsm::Instantiated | Fsm::InitializationMode) {
                    "the pending values, not a simulation"
                } else {
                    "a simulation, not pending values"
                }
            ),
            StateError::SnapshotTime { time, snapshot } => write!(
                f,
                "its time {time} s is not its simulation's time {snapshot} s"
            ),
            StateError::PendingTime { time, start } => write!(
                f,
                "its time {time} s is not its start time {start} s, yet it holds no simulation"
            ),
            StateError::TimesDiffer { time, last } => write!(
                f,
                "its last successful time {last} s differs from its time {time} s"
            ),
            StateError::Null => write!(f, "FMUstate is NULL"),
            StateError::Unknown => {
                write!(f, "FMUstate was not made by this instance or was freed")
            }
        }
    }
}

impl std::error::Error for StateError {}

/// The trailing checksum: FNV-1a, 64 bit, of the bytes before it. Public so that tools that
/// build test inputs (the fuzz targets) can make corrupt contents pass the framing check and
/// reach the decoder's deeper checks.
pub fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

fn put_u32(out: &mut Vec<u8>, v: usize) {
    out.extend_from_slice(&(v as u32).to_le_bytes());
}

fn put_values(out: &mut Vec<u8>, part: &Values) {
    put_u32(out, part.values.len());
    for v in &part.values {
        match v {
            Value::Real(x) => {
                out.push(0);
                out.extend_from_slice(&x.to_le_bytes());
            }
            Value::Integer(x) => {
                out.push(1);
                out.extend_from_slice(&x.to_le_bytes());
            }
            Value::Boolean(x) => {
                out.push(2);
                out.push(u8::from(*x));
            }
            Value::Str(x) => {
                out.push(3);
                put_u32(out, x.len());
                out.extend_from_slice(x.as_bytes());
            }
        }
    }
    put_u32(out, part.explicit.len());
    out.extend(part.explicit.iter().map(|b| u8::from(*b)));
}

fn put_reals(out: &mut Vec<u8>, x: &[f64]) {
    put_u32(out, x.len());
    for v in x {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

pub fn encode(s: &Saved) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    put_u32(&mut out, s.guid.len());
    out.extend_from_slice(s.guid.as_bytes());
    out.push(s.fsm.code());
    out.extend_from_slice(&s.start_time.to_le_bytes());
    out.push(u8::from(s.stop_time.is_some()));
    out.extend_from_slice(&s.stop_time.unwrap_or(0.0).to_le_bytes());
    out.extend_from_slice(&s.time.to_le_bytes());
    out.extend_from_slice(&s.last_successful_time.to_le_bytes());
    put_values(&mut out, &s.fixed);
    match &s.run {
        Run::Pending { owned, rates } => {
            out.push(0);
            put_values(&mut out, owned);
            put_reals(&mut out, rates);
        }
        Run::Simulation(x) => {
            out.push(1);
            put_reals(&mut out, x);
        }
    }
    let sum = checksum(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or(StateError::EndsEarly)?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
    fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn count(&mut self) -> Result<usize, StateError> {
        let n = self.u32()?;
        if n > MAX_COUNT {
            return Err(StateError::ImplausibleCount { count: n });
        }
        Ok(n as usize)
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn i32(&mut self) -> Result<i32, StateError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    fn string(&mut self) -> Result<String, StateError> {
        let n = self.count()?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| StateError::NotUtf8)
    }
    fn values(&mut self) -> Result<Values, StateError> {
        let n = self.count()?;
        let mut values = Vec::with_capacity(n);
        for _ in 0..n {
            values.push(match self.u8()? {
                0 => Value::Real(self.f64()?),
                1 => Value::Integer(self.i32()?),
                2 => Value::Boolean(self.u8()? != 0),
                3 => Value::Str(self.string()?),
                tag => return Err(StateError::ValueTag { tag }),
            });
        }
        let n = self.count()?;
        let explicit = self.take(n)?.iter().map(|b| *b != 0).collect();
        Ok(Values { values, explicit })
    }
    fn reals(&mut self) -> Result<Vec<f64>, StateError> {
        let n = self.count()?;
        (0..n).map(|_| self.f64()).collect()
    }
}

/// Check and decode serialized bytes: magic, version, GUID, checksum and exact length.
pub fn decode(bytes: &[u8]) -> Result<Saved, StateError> {
    if bytes.len() < MAGIC.len() + 4 + 8 {
        return Err(StateError::TooShort { len: bytes.len() });
    }
    if &bytes[..8] != MAGIC {
        return Err(StateError::BadMagic);
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { b: body, at: 8 };
    let version = r.u32()?;
    if version != VERSION {
        return Err(StateError::Version { found: version });
    }
    let mut trailer = [0; 8];
    trailer.copy_from_slice(sum);
    if checksum(body) != u64::from_le_bytes(trailer) {
        return Err(StateError::Checksum);
    }
    let guid = r.string()?;
    if guid != GUID {
        return Err(StateError::ForeignGuid { guid });
    }
    let code = r.u8()?;
    let fsm = Fsm::from_code(code).ok_or(StateError::FsmCode { code })?;
    if matches!(fsm, Fsm::Error | Fsm::Fatal) {
        return Err(StateError::SavedInError);
    }
    let start_time = r.f64()?;
    let has_stop = r.u8()? != 0;
    let stop = r.f64()?;
    let time = r.f64()?;
    let last_successful_time = r.f64()?;
    let fixed = r.values()?;
    let run = match r.u8()? {
        0 => {
            let owned = r.values()?;
            let rates = r.reals()?;
            Run::Pending { owned, rates }
        }
        1 => Run::Simulation(r.reals()?),
        flag => return Err(StateError::SimulationFlag { flag }),
    };
    if r.at != body.len() {
        return Err(StateError::StrayBytes {
            count: body.len() - r.at,
        });
    }
    for (what, v) in [
        ("start time", start_time),
        ("stop time", stop),
        ("time", time),
        ("last time", last_successful_time),
    ] {
        if !v.is_finite() {
            return Err(StateError::NotFinite { what });
        }
    }
    // Both are the time of the state's last completed step when it was saved.
    if last_successful_time != time {
        return Err(StateError::TimesDiffer {
            time,
            last: last_successful_time,
        });
    }
    let before_start = matches!(fsm, Fsm::Instantiated | Fsm::InitializationMode);
    match &run {
        Run::Pending { rates, .. } => {
            if !before_start {
                return Err(StateError::RunMismatch { fsm });
            }
            if rates.iter().any(|v| !v.is_finite()) {
                return Err(StateError::NotFinite { what: "input rate" });
            }
            if time != start_time {
                return Err(StateError::PendingTime {
                    time,
                    start: start_time,
                });
            }
        }
        Run::Simulation(_) if before_start => return Err(StateError::RunMismatch { fsm }),
        Run::Simulation(_) => {}
    }
    Ok(Saved {
        guid,
        fsm,
        start_time,
        stop_time: has_stop.then_some(stop),
        time,
        last_successful_time,
        fixed,
        run,
    })
}

/// An `fmi2FMUstate` as the importer holds it: an opaque pointer.
pub type Handle = *mut c_void;

/// The FMU states an instance handed out and has not freed, by their handles. The registry
/// owns the serialized bytes; the handle is the address of their box, unique in the process
/// while the box lives (so a state of another instance is recognised as foreign), and is never
/// dereferenced.
#[derive(Debug, Default)]
pub struct Registry {
    // The box is the point: its address is the handle, also for an empty state.
    #[allow(clippy::box_collection)]
    states: HashMap<usize, Box<Vec<u8>>>,
}

impl Registry {
    /// Keep `bytes` as a new state and hand out its handle.
    pub fn add(&mut self, bytes: Vec<u8>) -> Handle {
        let b = Box::new(bytes);
        let key = &*b as *const Vec<u8> as usize;
        self.states.insert(key, b);
        key as Handle
    }

    /// The bytes of a live state.
    pub fn get(&self, h: Handle) -> Result<&[u8], StateError> {
        self.find(h).map(|k| self.states[&k].as_slice())
    }

    /// Overwrite a live state in place (fmi2GetFMUstate with `*state != NULL`).
    pub fn replace(&mut self, h: Handle, bytes: Vec<u8>) -> Result<(), StateError> {
        let k = self.find(h)?;
        if let Some(b) = self.states.get_mut(&k) {
            **b = bytes;
        }
        Ok(())
    }

    /// Drop a live state; its handle becomes unknown.
    pub fn free(&mut self, h: Handle) -> Result<(), StateError> {
        let k = self.find(h)?;
        self.states.remove(&k);
        Ok(())
    }

    fn find(&self, h: Handle) -> Result<usize, StateError> {
        if h.is_null() {
            Err(StateError::Null)
        } else if self.states.contains_key(&(h as usize)) {
            Ok(h as usize)
        } else {
            Err(StateError::Unknown)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Saved {
        Saved {
            guid: GUID.into(),
            fsm: Fsm::StepComplete,
            start_time: 0.0,
            stop_time: Some(2.0),
            time: 0.5,
            last_successful_time: 0.5,
            fixed: Values {
                values: vec![
                    Value::Real(3.5),
                    Value::Integer(2),
                    Value::Boolean(true),
                    Value::Str("a#b".into()),
                ],
                explicit: vec![true, false, true, false],
            },
            run: Run::Simulation(vec![1.0, 2.0, 3.0]),
        }
    }

    fn pending() -> Saved {
        Saved {
            fsm: Fsm::InitializationMode,
            time: 0.0,
            last_successful_time: 0.0,
            run: Run::Pending {
                owned: Values {
                    values: vec![Value::Real(1.0), Value::Boolean(false)],
                    explicit: vec![true, false],
                },
                rates: vec![1.0, -2.0],
            },
            ..sample()
        }
    }

    #[test]
    fn round_trip() {
        for s in [sample(), pending()] {
            assert_eq!(decode(&encode(&s)).unwrap(), s);
        }
    }

    #[test]
    fn the_run_fits_the_state_machine() {
        let s = Saved {
            fsm: Fsm::Instantiated,
            time: 0.0,
            last_successful_time: 0.0,
            ..sample()
        };
        let e = decode(&encode(&s)).unwrap_err();
        assert_eq!(
            e,
            StateError::RunMismatch {
                fsm: Fsm::Instantiated
            }
        );
        let s = Saved {
            fsm: Fsm::StepFailed,
            ..pending()
        };
        assert!(matches!(
            decode(&encode(&s)),
            Err(StateError::RunMismatch { .. })
        ));
        let s = Saved {
            time: 0.5,
            last_successful_time: 0.5,
            ..pending()
        };
        assert!(matches!(
            decode(&encode(&s)),
            Err(StateError::PendingTime { .. })
        ));
    }

    #[test]
    fn every_corruption_is_caught() {
        let bytes = encode(&sample());
        // Flip each byte in turn: magic, version, checksum or content must complain.
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            assert!(decode(&b).is_err(), "flipping byte {i} went unnoticed");
        }
        for len in 0..bytes.len() {
            assert!(
                decode(&bytes[..len]).is_err(),
                "truncation to {len} went unnoticed"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode(&longer).is_err());
    }

    #[test]
    fn states_saved_in_an_error_or_with_two_times_are_refused() {
        for fsm in [Fsm::Error, Fsm::Fatal] {
            let s = Saved { fsm, ..sample() };
            assert_eq!(decode(&encode(&s)), Err(StateError::SavedInError));
        }
        let s = Saved {
            last_successful_time: 0.25,
            ..sample()
        };
        let e = decode(&encode(&s)).unwrap_err();
        assert_eq!(
            e,
            StateError::TimesDiffer {
                time: 0.5,
                last: 0.25
            }
        );
        assert!(e.to_string().contains("differs from its time"), "{e}");
    }

    #[test]
    fn foreign_guid_is_rejected() {
        let mut s = sample();
        s.guid = "{00000000-0000-0000-0000-000000000000}".into();
        let e = decode(&encode(&s)).unwrap_err();
        assert!(e.to_string().contains("another model"), "{e}");
    }

    #[test]
    fn the_registry_knows_its_states() {
        let mut r = Registry::default();
        let a = r.add(vec![1, 2]);
        let b = r.add(vec![3]);
        assert_ne!(a, b);
        assert_eq!(r.get(a).unwrap(), [1, 2]);
        r.replace(a, vec![4]).unwrap();
        assert_eq!(r.get(a).unwrap(), [4]);
        r.free(a).unwrap();
        assert_eq!(r.get(a), Err(StateError::Unknown));
        assert_eq!(r.free(a), Err(StateError::Unknown));
        assert_eq!(r.get(std::ptr::null_mut()), Err(StateError::Null));
        assert_eq!(r.get(b).unwrap(), [3]);
    }
}
