//! The FMU's variable table (see [`table`]) and the interface constants built from it.

pub use crate::model::geometry;
pub use crate::sim::limits;

pub mod access;
pub mod config;
pub mod params;
pub mod table;
pub mod value;

use std::sync::OnceLock;

use geometry::{DEFAULT_GEOMETRY_JSON, Geometry};
pub use table::{Causality, Type, Var, VarSpec, Variability};
pub use value::Value;

/// The rendered `modelDescription.xml` (written by `build.rs` from [`table::table`]).
pub const MODEL_DESCRIPTION: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));

include!(concat!(env!("OUT_DIR"), "/guid.rs"));

/// The table and the default geometry: immutable, built once per process.
fn interface() -> &'static (Vec<VarSpec>, Geometry) {
    static TABLE: OnceLock<(Vec<VarSpec>, Geometry)> = OnceLock::new();
    TABLE.get_or_init(|| {
        let g = Geometry::from_json(DEFAULT_GEOMETRY_JSON)
            .expect("the bundled default geometry is valid");
        (table::table(&g), g)
    })
}

/// Every variable of the FMU, in the order of `modelDescription.xml`.
pub fn variables() -> &'static [VarSpec] {
    &interface().0
}

/// The variable of that name, the one lookup by name (tests, examples, tools).
pub fn by_name(name: &str) -> Option<&'static VarSpec> {
    variables().iter().find(|s| s.name == name)
}

/// The variable with this value reference.
pub fn by_vr(vr: u32) -> Option<&'static VarSpec> {
    let vars = variables();
    vr.checked_sub(1)
        .and_then(|i| vars.get(i as usize))
        .filter(|s| s.vr == vr)
}

/// The table entry of a variable (`None` for a `Var` beyond the interface's sizes).
pub fn spec_of(var: Var) -> Option<&'static VarSpec> {
    variables().iter().find(|s| s.var == var)
}

/// The default geometry bundled in the binary (`data/default-geometry.json`).
pub fn default_geometry() -> &'static Geometry {
    &interface().1
}
