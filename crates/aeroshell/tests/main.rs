//! One integration-test binary for the core: a module per concept.
mod eigen;
mod errors;
mod flutter;
mod laminate;
mod panels;
mod plates;
mod prestress;
mod properties;
mod required_damping;
mod ring;
/// The independent solutions the tests compare with (`crates/aeroshell-reference`).
use aeroshell_reference as reference;
mod shells;
mod support;
