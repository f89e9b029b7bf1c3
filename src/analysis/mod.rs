//! Linear analyses of an assembled model: modes, Campbell diagrams, unbalance response.

pub mod campbell;
pub mod modal;
pub mod response;
