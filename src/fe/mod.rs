//! Finite elements: beam, torsion, disc and bearing matrices. No assembly here.

pub mod bearing;
pub mod disc;
pub mod section;
pub mod timoshenko;

pub use bearing::BearingCoefficients;
pub use disc::RigidDisc;
pub use section::{Material, Section};
pub use timoshenko::BeamElement;
