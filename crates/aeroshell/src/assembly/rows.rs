//! Element matrices computed once per axial row where the mesh repeats them.

use crate::element::Rect;
use crate::mesh::Mesh;
use crate::surface::Surface;

/// Element matrices of a mesh, computed once per axial row where they repeat along it.
///
/// An element's matrices depend on its rectangle only through the metric at its
/// quadrature points and the rectangle's size; on a shell of revolution the metric does
/// not depend on θ (α2), and the uniform mesh's elements of one axial row have one size,
/// so they share their matrices (a 20 × 4 strip computes 20 sets, not 80; β_cr and ω²
/// move by round-off). Elsewhere each element is computed when the assembly asks for it
/// (the assembly holds a few hundred at a time, not the mesh's). Every assembly of a
/// model goes through it, so its operators stay bit for bit consistent with each other
/// (the aerodynamic w–w blocks with the full-pattern operators).
pub(crate) struct RowShared<'a, T, F> {
    mesh: &'a Mesh,
    compute: F,
    /// The rows' sets on a shell of revolution.
    rows: Option<Vec<T>>,
}

impl<'a, T, F> RowShared<'a, T, F>
where
    T: Clone + Send,
    F: Fn(&Rect) -> T + Sync,
{
    /// The sets of `mesh` on `surface` by `compute`: the rows' first elements at once on
    /// a shell of revolution, nothing yet elsewhere.
    pub(crate) fn new(surface: &dyn Surface, mesh: &'a Mesh, compute: F) -> Self {
        use rayon::prelude::*;
        // element e = (i, j) is e = j·nx + i: the first nx are the rows' first elements
        let rows = surface.is_revolution().then(|| {
            (0..mesh.nx())
                .into_par_iter()
                .map(|i| compute(&mesh.element_rect(i)))
                .collect()
        });
        Self {
            mesh,
            compute,
            rows,
        }
    }

    /// The matrices of element `e`.
    pub(crate) fn get(&self, e: usize) -> T {
        match &self.rows {
            Some(rows) => rows[e % self.mesh.nx()].clone(),
            None => (self.compute)(&self.mesh.element_rect(e)),
        }
    }
}
