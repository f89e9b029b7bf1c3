//! The FMI 2.0 Co-Simulation C API: 34 thin `extern "C"` exports.
//!
//! Each export checks its pointers, converts them to slices and strings, and calls the safe
//! [`Instance`] inside one panic boundary; no panic crosses into the host (a caught panic is
//! `fmi2Fatal`). The state machine is [`fsm`]: a call in the wrong state returns `fmi2Error` and
//! changes nothing; an error while executing a call puts the instance into the error state, from
//! which `fmi2Reset` (or `fmi2SetFMUstate`) recovers.

mod boundary;
pub mod errors;
mod exports;
pub mod ffi;
pub mod fsm;
pub mod harness;
pub mod instance;
pub mod logger;
mod persist;
pub mod state;
pub mod uri;

pub use exports::*;
