//! The 34 `extern "C"` exports of FMI 2.0 Co-Simulation, by group. Each converts its
//! pointers and calls the instance inside the panic boundary ([`super::boundary::with`]).

#![allow(non_snake_case)]

mod cosim;
mod fmu_state;
mod lifecycle;
mod values;

pub use cosim::*;
pub use fmu_state::*;
pub use lifecycle::*;
pub use values::*;
