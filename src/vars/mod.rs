//! The FMU's variable table (see [`table`]) and the interface constants built from it.

pub use crate::model::geometry;

pub mod table;

pub use table::{Causality, Type, Var, VarSpec, Variability};

/// The rendered `modelDescription.xml` (written by `build.rs` from [`table::table`]).
pub const MODEL_DESCRIPTION: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));

include!(concat!(env!("OUT_DIR"), "/guid.rs"));
