//! The assembled dual-rotor-casing model: geometry file, DOF numbering, global matrices.

pub mod assembly;
pub mod bounds;
pub mod geometry;
pub mod layout;
pub mod reduced;
pub mod samples;

pub use assembly::{Model, ModelError, ModelOptions};
pub use bounds::BoundsError;
pub use geometry::{CasingModel, Geometry, GeometryError, Structure, TorsionBc};
pub use layout::{Dof, Layout};
pub use reduced::{Reduction, ReductionError};
