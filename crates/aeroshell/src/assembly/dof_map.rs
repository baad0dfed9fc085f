//! Global DOF numbering after eliminating constrained DOFs.

use crate::element::{ELEMENT_DOFS, NODE_DOFS};
use crate::mesh::{Boundary, Mesh};

/// Maps (node, local DOF) to a global equation number, or none when constrained.
/// Equations are numbered node by node, so a column's rows come out sorted.
#[derive(Debug, Clone, PartialEq)]
pub struct DofMap {
    map: Vec<Option<usize>>,
    free: usize,
}

impl DofMap {
    /// Numbers the mesh's DOFs with the edge conditions of `bc` eliminated. For periodic
    /// meshes the α2 edges carry no condition.
    pub fn new(mesh: &Mesh, bc: &Boundary) -> Self {
        Self::holding(mesh, bc, &[])
    }

    /// As [`DofMap::new`], also holding the node-local slots `every_node` at every node
    /// (a one-family ring's other family, [`crate::element::STANDING_HELD`]).
    pub(crate) fn holding(mesh: &Mesh, bc: &Boundary, every_node: &[usize]) -> Self {
        let nn = mesh.node_count();
        let mut fixed = vec![false; nn * NODE_DOFS];
        for p in 0..nn {
            for &d in every_node {
                fixed[p * NODE_DOFS + d] = true;
            }
        }
        let (nx, ny) = (mesh.nx(), mesh.ny());
        let mut hold = |i: usize, j: usize, dofs: &[usize]| {
            let n = mesh.node(i, j);
            for &d in dofs {
                fixed[n * NODE_DOFS + d] = true;
            }
        };
        for (i, c) in [(0, bc.x0), (nx, bc.x1)] {
            let dofs = c.constrained(true);
            for j in 0..=ny {
                hold(i, j, &dofs);
            }
        }
        if !mesh.periodic {
            for (j, c) in [(0, bc.y0), (ny, bc.y1)] {
                let dofs = c.constrained(false);
                for i in 0..=nx {
                    hold(i, j, &dofs);
                }
            }
        }
        Self::numbering(fixed)
    }

    /// Equations for the slots not `fixed`, in slot order.
    fn numbering(fixed: Vec<bool>) -> Self {
        let mut free = 0;
        let map = fixed
            .into_iter()
            .map(|f| {
                (!f).then(|| {
                    free += 1;
                    free - 1
                })
            })
            .collect();
        Self { map, free }
    }

    /// This numbering with the node-local slots `points` (node, slot) held as well (the
    /// point supports of movable edges), the others renumbered in the same order.
    pub(crate) fn holding_points(&self, points: &[(usize, usize)]) -> Self {
        let mut fixed: Vec<bool> = self.map.iter().map(Option::is_none).collect();
        for &(node, slot) in points {
            fixed[node * NODE_DOFS + slot] = true;
        }
        Self::numbering(fixed)
    }

    /// Number of free DOFs (equations).
    pub fn len(&self) -> usize {
        self.free
    }
    /// True when everything is constrained.
    pub fn is_empty(&self) -> bool {
        self.free == 0
    }
    /// Global equation of a node-local DOF.
    pub(crate) fn global(&self, node: usize, local: usize) -> Option<usize> {
        self.map[node * NODE_DOFS + local]
    }
    /// All (node, local) slots, with their equation or none.
    pub fn slots(&self) -> &[Option<usize>] {
        &self.map
    }
    /// Equations of an element's 48 DOFs.
    pub(crate) fn element(&self, nodes: &[usize; 4]) -> [Option<usize>; ELEMENT_DOFS] {
        std::array::from_fn(|a| self.global(nodes[a / NODE_DOFS], a % NODE_DOFS))
    }
}
