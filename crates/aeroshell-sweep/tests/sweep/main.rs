//! Integration tests of the sweep: the library API and the `sweep` binary on tiny cases.

mod cli;
mod cylinder;
mod determinism;
mod errors;
mod fuzz;
mod panel;
mod plate;
mod resume;
mod support;
