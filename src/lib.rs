//! DualRotorCasing: rub-impact dynamics of a dual-rotor aero-engine with its casing.
//!
//! Layers, each using only those below it: [`analysis`] (modal, Campbell, unbalance
//! response) -> [`model`] (geometry file, DOF numbering, assembly) -> [`fe`] (element matrices).

// Only the FMI layer, which talks to C, is unsafe.
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod analysis;
pub mod contact;
pub mod fe;
#[allow(unsafe_code)]
pub mod fmi2;
pub mod model;
pub mod sim;
pub mod solver;
pub mod vars;
