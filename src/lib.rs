//! DualRotorCasing: rub-impact dynamics of a dual-rotor aero-engine with its casing.
//!
//! Layers, each using only those below it: [`fmi2`] (the FMI 2.0 C API) -> [`vars`] (the
//! variable table and what a parameter means, FFI-free) -> [`sim`] (the simulation, sole owner
//! of time, inputs and rub settings) -> [`solver`] (the HHT-alpha step) / [`contact`] (the rub
//! law, a nonlinear element of the solver) / [`model`] (geometry file, DOF numbering,
//! assembly) -> [`fe`] (element matrices). [`analysis`] (modal, Campbell, unbalance response)
//! sits beside [`sim`], on [`model`]. The map of the files: `docs/architecture.md`.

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
pub mod unbalance;
pub mod vars;
