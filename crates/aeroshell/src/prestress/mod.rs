//! Prestress and linear buckling (formulation.md, "Prestress and geometric stiffness").
//!
//! A [`Prestress`] (a temperature change ΔT with a through-thickness gradient, edge
//! resultants nx, ny, nxy, an axial load and an external pressure) gives a membrane
//! state N = (N11, N22, N12) at every Gauss point ([`Model::prestress_field`]): by a
//! linear static solve on the structure's own mesh and edge conditions, or as the
//! uniform membrane state of the loads ([`PrestressState`]). Its geometric stiffness
//! K_G (Donnell's rotations, `crate::element::geometric_matrix`) enters
//!
//! - [`Model::prestressed`]: the model of stiffness K + K_G, on which every analysis of
//!   a model runs unchanged (natural modes, flutter at any flow angle, damping, the
//!   required-damping boundary, n-scans, mesh studies), refused at or beyond buckling;
//! - [`Model::buckling`]: the lowest load factors μ of (K + μ K_G) φ = 0, μ scaling the
//!   whole prestress, with ΔT_cr = μ₁ ΔT.
//!
//! [`Model`]: crate::Model
//! [`Model::prestress_field`]: crate::Model::prestress_field
//! [`Model::prestressed`]: crate::Model::prestressed
//! [`Model::buckling`]: crate::Model::buckling

mod axisymmetric;
mod buckling;
mod field;
mod load;
mod membrane;
mod static_solve;
mod stiffness;

pub use buckling::{Buckling, BucklingOptions};
pub use field::{PrestressField, Resultants};
pub use load::{Prestress, PrestressState};
