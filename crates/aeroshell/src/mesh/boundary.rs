//! Edge conditions (formulation.md, "Boundary conditions") as constrained nodal DOFs.
//!
//! On an edge α1 = const the tangential derivative is ∂2 (Hermite component 2) and the
//! normal one ∂1 (component 1); on α2 = const the roles swap. "f = 0 along the edge"
//! removes f and its tangential derivative; "∂f/∂n = 0" removes ∂n f and ∂12 f.

use crate::element::{FIELD_U, FIELD_V, FIELD_W};
use crate::error::{Error, Result};

/// What an edge is held by. Serialized by its case-file name; `Symmetry` and
/// `Antisymmetry` are set by the model on strip edges and never read from input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeCondition {
    /// u = v = w = ∂w/∂n = 0.
    Clamped,
    /// w = 0 and the tangential in-plane displacement = 0; normal in-plane free (S2).
    SimplySupported,
    /// u = v = w = 0 (S1).
    SimplySupportedImmovable,
    /// Nothing held.
    Free,
    /// w = 0 only, the in-plane displacements free (Hoff's S4: N_n = N_nt = 0), the
    /// support of the classical plate-buckling solutions. The rigid in-plane motion the
    /// edges then leave is removed by a minimal set of point supports
    /// ([`crate::Model::point_supports`]).
    SimplySupportedMovable,
    /// w = ∂w/∂n = 0, the in-plane displacements free (point supports as
    /// [`EdgeCondition::SimplySupportedMovable`]).
    ClampedMovable,
    /// Plane of symmetry: ∂u_t/∂n = ∂w/∂n = 0 and the normal in-plane displacement = 0
    /// (the straight edges of a symmetric shell strip).
    #[serde(skip_deserializing)]
    Symmetry,
    /// Plane of antisymmetry: w = 0 and the tangential in-plane displacement = 0 along
    /// the edge, ∂u_n/∂n = 0 (the far edge θ = π/2n of a quarter-wave strip: u and w are
    /// odd about it, v even).
    #[serde(skip_deserializing)]
    Antisymmetry,
}

impl EdgeCondition {
    /// Parses the case-file name.
    pub fn parse(key: &str, s: &str) -> Result<Self> {
        Ok(match s {
            "clamped" => Self::Clamped,
            "simply_supported" => Self::SimplySupported,
            "simply_supported_immovable" => Self::SimplySupportedImmovable,
            "free" => Self::Free,
            "simply_supported_movable" => Self::SimplySupportedMovable,
            "clamped_movable" => Self::ClampedMovable,
            _ => {
                return Err(Error::invalid(
                    key,
                    format!("\"{s}\""),
                    "one of clamped, simply_supported, simply_supported_immovable, free, \
                     simply_supported_movable, clamped_movable",
                ));
            }
        })
    }

    /// The case-file name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Clamped => "clamped",
            Self::SimplySupported => "simply_supported",
            Self::SimplySupportedImmovable => "simply_supported_immovable",
            Self::Free => "free",
            Self::SimplySupportedMovable => "simply_supported_movable",
            Self::ClampedMovable => "clamped_movable",
            Self::Symmetry => "symmetry",
            Self::Antisymmetry => "antisymmetry",
        }
    }

    /// True for the conditions that leave both in-plane displacements free
    /// ([`EdgeCondition::SimplySupportedMovable`], [`EdgeCondition::ClampedMovable`]),
    /// whose model removes the rigid in-plane motion by point supports.
    pub(crate) fn is_movable(&self) -> bool {
        matches!(self, Self::SimplySupportedMovable | Self::ClampedMovable)
    }

    /// Node-local DOFs (0..12) removed on an edge whose normal is α1 (`normal_is_1`) or α2.
    pub(crate) fn constrained(&self, normal_is_1: bool) -> Vec<usize> {
        let (tan, nrm) = if normal_is_1 { (2, 1) } else { (1, 2) };
        let (u_normal, u_tangent) = if normal_is_1 {
            (FIELD_U, FIELD_V)
        } else {
            (FIELD_V, FIELD_U)
        };
        let zero = |f: usize| [f, f + tan];
        let zero_dn = |f: usize| [f + nrm, f + 3];
        let mut out = Vec::new();
        match self {
            Self::Clamped => {
                out.extend(zero(FIELD_U));
                out.extend(zero(FIELD_V));
                out.extend(zero(FIELD_W));
                out.extend(zero_dn(FIELD_W));
            }
            Self::SimplySupported => {
                out.extend(zero(FIELD_W));
                out.extend(zero(u_tangent));
            }
            Self::SimplySupportedImmovable => {
                out.extend(zero(FIELD_U));
                out.extend(zero(FIELD_V));
                out.extend(zero(FIELD_W));
            }
            Self::Free => {}
            Self::SimplySupportedMovable => out.extend(zero(FIELD_W)),
            Self::ClampedMovable => {
                out.extend(zero(FIELD_W));
                out.extend(zero_dn(FIELD_W));
            }
            Self::Symmetry => {
                out.extend(zero(u_normal));
                out.extend(zero_dn(u_tangent));
                out.extend(zero_dn(FIELD_W));
            }
            Self::Antisymmetry => {
                out.extend(zero(u_tangent));
                out.extend(zero_dn(u_normal));
                out.extend(zero(FIELD_W));
            }
        }
        out
    }
}

/// Conditions on the four edges: α1 = 0 (x0), α1 = ℓ1 (x1), α2 = 0 (y0), α2 = ℓ2 (y1).
/// Shells of revolution use only x0 and x1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[allow(missing_docs)]
pub struct Boundary {
    pub x0: EdgeCondition,
    pub x1: EdgeCondition,
    pub y0: EdgeCondition,
    pub y1: EdgeCondition,
}

impl Boundary {
    /// True when an edge of `revolution` (only x0, x1) or of a plate or panel (all four)
    /// is movable ([`EdgeCondition::is_movable`]).
    pub(crate) fn has_movable(&self, revolution: bool) -> bool {
        let edges: &[EdgeCondition] = if revolution {
            &[self.x0, self.x1]
        } else {
            &[self.x0, self.x1, self.y0, self.y1]
        };
        edges.iter().any(EdgeCondition::is_movable)
    }

    /// The same condition on every edge.
    pub fn all(c: EdgeCondition) -> Self {
        Self {
            x0: c,
            x1: c,
            y0: c,
            y1: c,
        }
    }
}
