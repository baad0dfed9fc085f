//! The aerodynamic operators on their w–w block, assembled for the modal projections.
//!
//! K1, K2, Kc and C0 act on w only, but share the pattern of K and M, on which about 8
//! in 9 of their stored entries are zeros. The flutter basis needs just Φᵀ A Φ, and for
//! that the w–w entries: [`AeroWBlock`] assembles them alone (a fraction of the work of
//! [`crate::Model::aero_operators`]) and stores each operator
//! transposed, so that A Φ is a gather along the rows of A ([`spmm_t_into`], vectorised
//! over columns of Φ). Every entry of A Φ is the sum of the full-pattern scatter
//! product without its zero terms, in the same order: the projections are bit for bit
//! those of the full-pattern operators.

use crate::assembly::{DofMap, RowShared, spmm_t_into};
use crate::element::FIELD_W;
use crate::mesh::Mesh;
use crate::surface::Surface;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Mat, MatRef, Par};

/// One of the four parameter-free aerodynamic operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum AeroOperator {
    /// ∫ N (∂1N/A1)ᵀ dA.
    K1 = 0,
    /// ∫ N (∂2N/A2)ᵀ dA.
    K2 = 1,
    /// ∫ N Nᵀ / R2 dA.
    Kc = 2,
    /// ∫ N Nᵀ dA.
    C0 = 3,
}

/// Aᵀ of K1, K2, Kc and C0 on the model's DOF numbering, with entries on w rows and
/// columns only (the columns of u and v DOFs are empty).
#[derive(Debug, Clone)]
pub(crate) struct AeroWBlock {
    transposed: [SparseColMat<usize, f64>; 4],
}

impl AeroWBlock {
    /// Assembles the w–w blocks `blocks` of each element rectangle on `mesh` numbered by
    /// `dofs` (as [`crate::Model::aero_operators`]: the same element matrices summed in
    /// the same element order).
    pub(crate) fn new<F>(surface: &dyn Surface, mesh: &Mesh, dofs: &DofMap, blocks: F) -> Self
    where
        F: Fn(&crate::element::Rect) -> [nalgebra::SMatrix<f64, 16, 16>; 4] + Sync,
    {
        use rayon::prelude::*;
        let n = dofs.len();
        let nn = mesh.node_count();
        let ne = mesh.element_count();
        // w equations per node (ascending: equations are numbered node by node) and the
        // nodes sharing an element with each node.
        let w: Vec<Vec<usize>> = (0..nn)
            .map(|p| (0..4).filter_map(|k| dofs.global(p, FIELD_W + k)).collect())
            .collect();
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nn];
        for e in 0..ne {
            let nodes = mesh.element_nodes(e);
            for &a in &nodes {
                adj[a].extend_from_slice(&nodes);
            }
        }
        adj.iter_mut().for_each(|a| {
            a.sort_unstable();
            a.dedup();
        });
        let mut node_of = vec![None; n];
        for (p, wp) in w.iter().enumerate() {
            for &g in wp {
                node_of[g] = Some(p);
            }
        }
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        for (g, p) in node_of.iter().enumerate() {
            if let Some(p) = *p {
                for &q in &adj[p] {
                    row_idx.extend_from_slice(&w[q]);
                }
            }
            col_ptr[g + 1] = row_idx.len();
        }
        let mut values: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; row_idx.len()]);
        let elements = RowShared::new(surface, mesh, blocks);
        const CHUNK: usize = 256;
        for start in (0..ne).step_by(CHUNK) {
            let end = (start + CHUNK).min(ne);
            let blocks: Vec<_> = (start..end)
                .into_par_iter()
                .map(|e| elements.get(e))
                .collect();
            for (e, b) in (start..end).zip(blocks) {
                let nodes = mesh.element_nodes(e);
                let g: [Option<usize>; 16] =
                    std::array::from_fn(|i| dofs.global(nodes[i / 4], FIELD_W + i % 4));
                // A(g_i, g_j) is Aᵀ's entry in column g_i, row g_j.
                for (i, gi) in g.iter().enumerate() {
                    let Some(gi) = *gi else { continue };
                    let (c0, c1) = (col_ptr[gi], col_ptr[gi + 1]);
                    for (j, gj) in g.iter().enumerate() {
                        let Some(gj) = gj else { continue };
                        if let Ok(k) = row_idx[c0..c1].binary_search(gj) {
                            for (v, bk) in values.iter_mut().zip(&b) {
                                v[c0 + k] += bk[(i, j)];
                            }
                        }
                    }
                }
            }
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        Self {
            transposed: values.map(|v| SparseColMat::new(symbolic.clone(), v)),
        }
    }

    /// Φᵀ A Φ for the operator `op` and the DOF-space basis `phi`.
    pub(crate) fn project(&self, op: AeroOperator, phi: MatRef<'_, f64>) -> Mat<f64> {
        let mut y = Mat::zeros(phi.nrows(), phi.ncols());
        spmm_t_into(&self.transposed[op as usize], phi, y.as_mut(), Par::Seq);
        phi.transpose() * y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::spmm;
    use crate::laminate::{Laminate, Material};
    use crate::mesh::{Boundary, EdgeCondition};
    use crate::model::{CircumferentialModel, Geometry, Model, ModelOptions};

    /// On a curved panel (all four operators non-zero) and a cyclic strip (periodic
    /// adjacency), Φᵀ A Φ from the w–w blocks is bit for bit Φᵀ (A Φ) from the
    /// full-pattern operators.
    #[test]
    fn projections_match_full_operators() {
        let mat = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
        let lam = Laminate::from_layup(mat, "[0/±θ/90]s", 0.04, &[("θ", 40.0)]).unwrap();
        let panel = Model::new(
            Geometry::CylindricalPanel {
                length: 10.0,
                width: 8.0,
                radius: 20.0,
            },
            lam.clone(),
            Boundary::all(EdgeCondition::Clamped),
            ModelOptions {
                nx: Some(6),
                ny: Some(5),
                ..Default::default()
            },
        )
        .unwrap();
        let strip = Model::new(
            Geometry::Cylinder {
                length: 40.0,
                radius: 20.0,
            },
            lam,
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(8),
                circumferential: CircumferentialModel::CyclicStrip,
                nx: Some(6),
                ny: Some(3),
                ..Default::default()
            },
        )
        .unwrap();
        for model in [&panel, &strip] {
            let n = model.dofs();
            // 11 columns: a group of 8 and a tail; a few exact zeros.
            let phi = Mat::from_fn(n, 11, |i, j| match (7 * i + 13 * j) % 29 {
                0 => 0.0,
                r => (r as f64 - 14.5) / (1.0 + (i % 7) as f64),
            });
            let full = model.aero_operators();
            let w = model.aero_w_block();
            for (op, a) in [
                (AeroOperator::K1, &full.k1),
                (AeroOperator::K2, &full.k2),
                (AeroOperator::Kc, &full.kc),
                (AeroOperator::C0, &full.c0),
            ] {
                let reference = phi.transpose() * spmm(a, phi.as_ref());
                let got = w.project(op, phi.as_ref());
                assert!(reference.norm_l2() > 0.0, "{op:?}");
                for j in 0..11 {
                    for i in 0..11 {
                        assert_eq!(
                            got[(i, j)].to_bits(),
                            reference[(i, j)].to_bits(),
                            "{op:?} ({i}, {j})"
                        );
                    }
                }
            }
        }
    }
}
