//! The FMU's interface: the variable table ([`table`], its entries described in [`spec`], its
//! value references in [`vr`]), what each parameter and input accepts and when ([`params`]),
//! how they configure the simulation ([`config`]), and get/set by variable ([`access`]).
//! Below the FMI layer and free of FFI.

pub use crate::model::geometry;
pub use crate::sim::limits;

pub mod access;
pub mod config;
pub mod params;
pub mod ranges;
pub mod spec;
pub mod table;
pub mod value;
pub mod vr;

use std::sync::OnceLock;

use geometry::{DEFAULT_GEOMETRY_JSON, Geometry};
pub use spec::{Causality, MODEL_IDENTIFIER, Type, Var, VarSpec, Variability};
pub use value::Value;

/// The rendered `modelDescription.xml` (written by `build.rs` from [`table::table`]).
pub const MODEL_DESCRIPTION: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));

include!(concat!(env!("OUT_DIR"), "/guid.rs"));

/// The table, its indices by value reference and by name, and the default geometry.
struct Interface {
    vars: Vec<VarSpec>,
    /// (value reference, position), sorted.
    by_vr: Vec<(u32, usize)>,
    geometry: Geometry,
}

/// The interface: immutable, built once per process.
fn interface() -> &'static Interface {
    static INTERFACE: OnceLock<Interface> = OnceLock::new();
    INTERFACE.get_or_init(|| {
        // build.rs parsed the same text: the build fails before a binary with a bad one exists.
        let geometry = Geometry::from_json(DEFAULT_GEOMETRY_JSON)
            .expect("the bundled default geometry is valid");
        let vars = table::table(&geometry, &spec::INTERFACE);
        let mut by_vr: Vec<(u32, usize)> = vars.iter().map(|s| (s.vr, s.index)).collect();
        by_vr.sort_unstable();
        Interface {
            vars,
            by_vr,
            geometry,
        }
    })
}

/// The sorted names, built on first use (the names borrow from the process-wide table).
fn names() -> &'static [(&'static str, usize)] {
    static NAMES: OnceLock<Vec<(&'static str, usize)>> = OnceLock::new();
    NAMES.get_or_init(|| {
        let mut v: Vec<(&'static str, usize)> = variables()
            .iter()
            .map(|s| (s.name.as_str(), s.index))
            .collect();
        v.sort_unstable();
        v
    })
}

/// Every variable of the FMU, in the order of `modelDescription.xml`.
pub fn variables() -> &'static [VarSpec] {
    &interface().vars
}

/// The variable of that name, the one lookup by name (tests, examples, tools).
pub fn by_name(name: &str) -> Option<&'static VarSpec> {
    let names = names();
    names
        .binary_search_by(|(n, _)| (*n).cmp(name))
        .ok()
        .map(|i| &variables()[names[i].1])
}

/// The variable with this value reference.
pub fn by_vr(vr: u32) -> Option<&'static VarSpec> {
    let i = interface();
    i.by_vr
        .binary_search_by_key(&vr, |(v, _)| *v)
        .ok()
        .map(|k| &i.vars[i.by_vr[k].1])
}

/// The table entry of a variable (`None` for a `Var` beyond the interface's sizes).
pub fn spec_of(var: Var) -> Option<&'static VarSpec> {
    by_vr(vr::value_reference(var)).filter(|s| s.var == var)
}

/// The default geometry bundled in the binary (`data/default-geometry.json`).
pub fn default_geometry() -> &'static Geometry {
    &interface().geometry
}

/// The engine-scale geometry bundled in the binary (`data/engine-scale-geometry.json`).
pub fn engine_scale_geometry() -> &'static Geometry {
    static ENGINE_SCALE: OnceLock<Geometry> = OnceLock::new();
    // build.rs parsed the same text: the build fails before a binary with a bad one exists.
    ENGINE_SCALE.get_or_init(|| {
        Geometry::from_json(geometry::ENGINE_SCALE_GEOMETRY_JSON)
            .expect("the bundled engine-scale geometry is valid")
    })
}
