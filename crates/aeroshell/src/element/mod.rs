//! The 48-DOF doubly curved bicubic-Hermite thin-shell element (seed eq. 1–2).
//!
//! 4 nodes × 12 DOF: (u, u,1, u,2, u,12, v, …, w, …, w,12), each field bicubic Hermite.
//! Nodal derivatives are taken with respect to the surface parameters (α1, α2), not the
//! element's (ξ, η), so elements of different size join C1.

mod geometric;
mod hermite;
mod kinematics;
mod quadrature;
mod ring;
mod shell;

pub(crate) use geometric::{geometric_matrix, ring_geometric_matrix};
pub(crate) use hermite::hermite_1d;
pub(crate) use hermite::{Jet, ShapeJets, shape_jets};
pub(crate) use kinematics::{strain_matrix, strains};
pub use quadrature::gauss_legendre;
pub(crate) use ring::{STANDING_HELD, ring_aero_blocks, ring_matrices};
pub use shell::{ElementMatrices, Rect, element_matrices};

/// DOFs per node.
pub const NODE_DOFS: usize = 12;
/// DOFs per element.
pub(crate) const ELEMENT_DOFS: usize = 48;
/// Offset of the u, v, w fields inside a node's 12 DOFs.
pub(crate) const FIELD_U: usize = 0;
/// Offset of v.
pub(crate) const FIELD_V: usize = 4;
/// Offset of w.
pub(crate) const FIELD_W: usize = 8;

/// Element DOF index of `field` (0, 4, 8), Hermite component `k` (0 value, 1 ∂1, 2 ∂2,
/// 3 ∂12) at local node `node` (0..4, node = a + 2b for corner (a, b)).
pub(crate) const fn dof(node: usize, field: usize, k: usize) -> usize {
    node * NODE_DOFS + field + k
}
