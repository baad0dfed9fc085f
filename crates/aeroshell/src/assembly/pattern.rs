//! The sparsity pattern of the assembled operators, built once from the mesh, and the
//! scatter of element matrices into it.
//!
//! Every operator (K, M, the aerodynamic matrices) shares this one pattern, so a
//! symbolic factorization computed on it serves them all.

use super::DofMap;
use crate::element::ELEMENT_DOFS;
use crate::mesh::Mesh;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};

const NONE: u32 = u32::MAX;

/// Full (both triangles) CSC pattern plus, per element, the value slot of each of its
/// 48 × 48 entries (`NONE` where a DOF is constrained).
#[derive(Debug, Clone)]
pub struct Pattern {
    symbolic: SymbolicSparseColMat<usize>,
    slots: Vec<u32>,
}

impl Pattern {
    /// Builds the pattern of `mesh` with numbering `dofs`.
    pub fn new(mesh: &Mesh, dofs: &DofMap) -> Self {
        let n = dofs.len();
        let ne = mesh.element_count();
        // Node adjacency through elements, then DOF columns from it.
        let nn = mesh.node_count();
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nn];
        for e in 0..ne {
            let nodes = mesh.element_nodes(e);
            for &a in &nodes {
                adj[a].extend_from_slice(&nodes);
            }
        }
        for a in &mut adj {
            a.sort_unstable();
            a.dedup();
        }
        let node_free: Vec<Vec<usize>> = (0..nn)
            .map(|p| (0..12).filter_map(|l| dofs.global(p, l)).collect())
            .collect();
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        let mut col_of = vec![usize::MAX; n];
        for p in 0..nn {
            for &g in &node_free[p] {
                col_of[g] = p;
            }
        }
        for (g, &p) in col_of.iter().enumerate() {
            for &q in &adj[p] {
                row_idx.extend_from_slice(&node_free[q]);
            }
            col_ptr[g + 1] = row_idx.len();
        }
        assert!(
            row_idx.len() < NONE as usize,
            "pattern too large for u32 slots"
        );
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let cp = symbolic.col_ptr();
        let ri = symbolic.row_idx();
        let mut slots = vec![NONE; ne * ELEMENT_DOFS * ELEMENT_DOFS];
        for e in 0..ne {
            let g = dofs.element(&mesh.element_nodes(e));
            let s =
                &mut slots[e * ELEMENT_DOFS * ELEMENT_DOFS..(e + 1) * ELEMENT_DOFS * ELEMENT_DOFS];
            for b in 0..ELEMENT_DOFS {
                let Some(col) = g[b] else { continue };
                let rows = &ri[cp[col]..cp[col + 1]];
                for a in 0..ELEMENT_DOFS {
                    if let Some(row) = g[a] {
                        let k = rows.binary_search(&row).expect("row in pattern");
                        s[b * ELEMENT_DOFS + a] = (cp[col] + k) as u32;
                    }
                }
            }
        }
        Self { symbolic, slots }
    }

    /// Stored entries.
    pub fn nnz(&self) -> usize {
        self.symbolic.row_idx().len()
    }

    /// Adds a column-major 48 × 48 element matrix of element `e` into `values`.
    pub fn scatter(&self, e: usize, ke: &[f64], values: &mut [f64]) {
        let s = &self.slots[e * ELEMENT_DOFS * ELEMENT_DOFS..(e + 1) * ELEMENT_DOFS * ELEMENT_DOFS];
        for (&slot, &v) in s.iter().zip(ke) {
            if slot != NONE {
                values[slot as usize] += v;
            }
        }
    }

    /// Assembles Σe ke(e) in element order (deterministic for any thread count): the
    /// element matrices are computed in parallel chunks and scattered serially.
    pub(crate) fn assemble<F>(&self, element_count: usize, ke: F) -> SparseColMat<usize, f64>
    where
        F: Fn(usize) -> Vec<f64> + Sync,
    {
        self.assemble_many::<1, _>(element_count, |e| [ke(e)])
            .into_iter()
            .next()
            .expect("one")
    }

    /// Assembles `N` operators at once from one element computation.
    pub fn assemble_many<const N: usize, F>(
        &self,
        element_count: usize,
        ke: F,
    ) -> [SparseColMat<usize, f64>; N]
    where
        F: Fn(usize) -> [Vec<f64>; N] + Sync,
    {
        use rayon::prelude::*;
        let mut values: [Vec<f64>; N] = std::array::from_fn(|_| vec![0.0; self.nnz()]);
        const CHUNK: usize = 256;
        for start in (0..element_count).step_by(CHUNK) {
            let end = (start + CHUNK).min(element_count);
            let mats: Vec<[Vec<f64>; N]> = (start..end).into_par_iter().map(&ke).collect();
            for (e, m) in (start..end).zip(mats) {
                for k in 0..N {
                    self.scatter(e, &m[k], &mut values[k]);
                }
            }
        }
        values.map(|v| SparseColMat::new(self.symbolic.clone(), v))
    }
}
