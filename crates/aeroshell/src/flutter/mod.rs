//! Flutter in the normal-modes basis (seed eq. 12–16, formulation.md "Flutter").
//!
//! With Q = Φ q and M-orthonormal modes the equations reduce to
//! s² q + s C̄ q + (Ω² + β K̄a) q = 0. Undamped, flutter is the lowest β at which two
//! real eigenvalues ω² of Ω² + β K̄a coalesce and turn complex; with damping it is
//! where a root s crosses into Re s > 0.
//!
//! One entry point per use:
//! - [`Model::flutter`](crate::Model::flutter): one structure in one flow, on its own mesh,
//!   the mode count raised until the boundary settles;
//! - [`FlutterBases::flutter_at`]: many flows or structural dampings of one structure,
//!   sharing its natural modes and their projections (a sweep);
//! - [`Model::flutter_with_modes`](crate::Model::flutter_with_modes): on natural modes
//!   the caller has computed (a fixed basis);
//! - [`Model::flutter_converged`](crate::Model::flutter_converged): the mesh study
//!   ([`crate::study`]), the case runner's converged answer.

mod bases;
mod blocks;
mod count;
mod damped;
mod flow;
mod full_order;
mod march;
mod modal;
mod options;
mod required_damping;
mod result;
mod shells;
mod tracking;

pub use bases::FlutterBases;
pub use flow::{AeroDamping, Flow};
pub use march::MarchOptions;
pub use modal::{KeptModes, Reduced};
pub use options::{
    BasisOptions, DEFAULT_STRUCTURAL_DAMPING_G, FlutterOptions, check_structural_damping_g,
};
pub use result::{
    Coalescence, DampedBoundary, Divergence, FlutterInfo, FlutterMode, FlutterResult, Loci,
    ModeCountStep,
};
pub use shells::{NScan, min_over_n};
