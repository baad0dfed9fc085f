//! A structured nx × ny mesh of the parameter rectangle [0, ℓ1] × [α2_0, α2_0 + ℓ2].

use crate::element::Rect;
use crate::error::{Error, Result, finite, positive};

/// Structured grid of rectangles in (α1, α2); optionally periodic in α2 (the last
/// node column is the first one again).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node coordinates along α1 (nx + 1 values).
    pub x: Vec<f64>,
    /// Node coordinates along α2 (ny + 1 values).
    pub y: Vec<f64>,
    /// α2 = y[ny] is identified with α2 = y[0].
    pub periodic: bool,
}

impl Mesh {
    /// Uniform nx × ny mesh of [0, l1] × [y0, y0 + l2]; nx, ny ≥ 1, l1, l2 > 0 and y0
    /// finite (errors name `mesh.nx`, `mesh.ny`, `mesh.l1`, `mesh.y0`, `mesh.l2`).
    pub fn uniform(
        nx: usize,
        ny: usize,
        l1: f64,
        y0: f64,
        l2: f64,
        periodic: bool,
    ) -> Result<Self> {
        if nx == 0 {
            return Err(Error::invalid("mesh.nx", nx, ">= 1"));
        }
        if ny == 0 {
            return Err(Error::invalid("mesh.ny", ny, ">= 1"));
        }
        positive("mesh.l1", l1)?;
        finite("mesh.y0", y0)?;
        positive("mesh.l2", l2)?;
        let x = (0..=nx).map(|i| l1 * i as f64 / nx as f64).collect();
        let y = (0..=ny).map(|j| y0 + l2 * j as f64 / ny as f64).collect();
        Ok(Self { x, y, periodic })
    }

    /// Elements along α1.
    pub fn nx(&self) -> usize {
        self.x.len() - 1
    }
    /// Elements along α2.
    pub fn ny(&self) -> usize {
        self.y.len() - 1
    }
    /// Number of elements.
    pub fn element_count(&self) -> usize {
        self.nx() * self.ny()
    }
    /// Distinct nodes (periodic columns counted once).
    pub fn node_count(&self) -> usize {
        (self.nx() + 1) * self.node_rows()
    }
    /// Distinct node rows along α2.
    fn node_rows(&self) -> usize {
        if self.periodic {
            self.ny()
        } else {
            self.ny() + 1
        }
    }
    /// Node id of grid point (i, j).
    pub(crate) fn node(&self, i: usize, j: usize) -> usize {
        let j = if self.periodic { j % self.ny() } else { j };
        j * (self.nx() + 1) + i
    }
    /// Grid indices (i, j) of a node id (j < node rows).
    pub fn grid(&self, node: usize) -> (usize, usize) {
        (node % (self.nx() + 1), node / (self.nx() + 1))
    }
    /// The element (ex, ey) with ex fastest.
    pub(crate) fn element_index(&self, e: usize) -> (usize, usize) {
        (e % self.nx(), e / self.nx())
    }
    /// Node ids of element e: corners (i, j), (i+1, j), (i, j+1), (i+1, j+1).
    pub fn element_nodes(&self, e: usize) -> [usize; 4] {
        let (i, j) = self.element_index(e);
        [
            self.node(i, j),
            self.node(i + 1, j),
            self.node(i, j + 1),
            self.node(i + 1, j + 1),
        ]
    }
    /// Parameter rectangle of element e.
    pub fn element_rect(&self, e: usize) -> Rect {
        let (i, j) = self.element_index(e);
        Rect {
            a1_0: self.x[i],
            a1_1: self.x[i + 1],
            a2_0: self.y[j],
            a2_1: self.y[j + 1],
        }
    }
}
