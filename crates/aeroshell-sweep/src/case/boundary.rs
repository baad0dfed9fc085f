//! `[boundary]`: the condition on each edge.

use super::CaseError;
use super::GeometryKind;
use super::check::{invalid, quoted};
use aeroshell::mesh::EdgeCondition;
use serde::{Deserialize, Serialize};

/// An edge: α1 = 0 (`X0`), α1 = a (`X1`), α2 = 0 (`Y0`), α2 = b (`Y1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Edge {
    /// α1 = 0 (a shell's small or first end).
    X0,
    /// α1 = a.
    X1,
    /// α2 = 0 (plates and panels only).
    Y0,
    /// α2 = b (plates and panels only).
    Y1,
}

/// `edges` applies to every edge; `x0`, `x1`, `y0`, `y1` override single edges.
/// Addition: `edges` may be left out when every edge is given.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundarySpec {
    /// Condition on every edge not overridden.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub edges: Option<EdgeCondition>,
    /// Override at α1 = 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x0: Option<EdgeCondition>,
    /// Override at α1 = a.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x1: Option<EdgeCondition>,
    /// Override at α2 = 0 (not for cylinders and cones).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y0: Option<EdgeCondition>,
    /// Override at α2 = b (not for cylinders and cones).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y1: Option<EdgeCondition>,
}

impl BoundarySpec {
    /// The condition on `edge` (`None` only for an edge that is not given; never after
    /// [`BoundarySpec::validate`] for the edges the kind has).
    pub fn edge(&self, edge: Edge) -> Option<EdgeCondition> {
        let own = match edge {
            Edge::X0 => self.x0,
            Edge::X1 => self.x1,
            Edge::Y0 => self.y0,
            Edge::Y1 => self.y1,
        };
        own.or(self.edges)
    }

    /// The edges a kind has: x0, x1 for shells of revolution, all four otherwise.
    pub fn edges_of(kind: GeometryKind) -> &'static [Edge] {
        if kind.is_revolution() {
            &[Edge::X0, Edge::X1]
        } else {
            &[Edge::X0, Edge::X1, Edge::Y0, Edge::Y1]
        }
    }

    /// Every edge of `kind` has a condition; y0/y1 are rejected on shells of revolution.
    pub fn validate(&self, kind: GeometryKind) -> Result<(), CaseError> {
        if kind.is_revolution() {
            for (k, v) in [("y0", self.y0), ("y1", self.y1)] {
                if let Some(c) = v {
                    let rule = format!(
                        "absent for kind = \"{}\" (it has only the ends x0, x1)",
                        kind.name()
                    );
                    return Err(invalid(format!("boundary.{k}"), quoted(c.name()), rule));
                }
            }
        }
        for &e in Self::edges_of(kind) {
            if self.edge(e).is_none() {
                let k = format!("{e:?}").to_lowercase();
                return Err(invalid(
                    "boundary.edges",
                    "nothing",
                    format!("given when boundary.{k} is not"),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_and_rules() {
        let b = BoundarySpec {
            edges: Some(EdgeCondition::Clamped),
            y1: Some(EdgeCondition::Free),
            ..Default::default()
        };
        assert_eq!(b.edge(Edge::X0), Some(EdgeCondition::Clamped));
        assert_eq!(b.edge(Edge::Y1), Some(EdgeCondition::Free));
        b.validate(GeometryKind::Plate).unwrap();
        assert_eq!(
            b.validate(GeometryKind::Cone).unwrap_err().to_string(),
            "boundary.y1 must be absent for kind = \"cone\" (it has only the ends x0, x1), got \"free\""
        );
        let ends = BoundarySpec {
            x0: Some(EdgeCondition::SimplySupported),
            x1: Some(EdgeCondition::Clamped),
            ..Default::default()
        };
        ends.validate(GeometryKind::Cylinder).unwrap();
        assert_eq!(
            ends.validate(GeometryKind::Plate).unwrap_err().to_string(),
            "boundary.edges must be given when boundary.y0 is not, got nothing"
        );
    }
}
