//! The FMI tests, in one test binary (`cargo test --release --test fmi`; one module with e.g.
//! `cargo test --release --test fmi proptest_api::`). The C API is called in-process through
//! the crate's harness, `dual_rotor_casing::fmi2::harness`; `import` loads the packed FMU with
//! a third-party importer instead. `tests/no_alloc.rs` stays a binary of its own: it installs a
//! counting global allocator.

mod api;
mod divergence;
mod fuzz_corpus;
mod geometry_bounds;
mod hosts;
mod import;
mod model_description;
mod proptest_api;
mod refusals;
mod resources;
mod table2_golden;
mod threads;
