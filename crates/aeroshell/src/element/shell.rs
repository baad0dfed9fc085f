//! Element stiffness and consistent mass, K = ∫ Bᵀ C B dA, M = I0 ∫ Nᵀ N dA, with
//! dA = A1 A2 dα1 dα2 and C = [[A, B], [B, D]] from classical lamination theory.

use super::{
    ELEMENT_DOFS, FIELD_U, FIELD_V, FIELD_W, dof, gauss_legendre, shape_jets, strain_matrix,
};
use crate::surface::Surface;
use nalgebra::{Matrix6, SMatrix};

/// An element's parameter rectangle [a1_0, a1_1] × [a2_0, a2_1].
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct Rect {
    pub a1_0: f64,
    pub a1_1: f64,
    pub a2_0: f64,
    pub a2_1: f64,
}

impl Rect {
    /// Sizes (h1, h2).
    pub(crate) fn size(&self) -> (f64, f64) {
        (self.a1_1 - self.a1_0, self.a2_1 - self.a2_0)
    }
    /// Parameters of the point (ξ, η) ∈ [−1, 1]².
    pub(crate) fn point(&self, xi: f64, eta: f64) -> (f64, f64) {
        let (h1, h2) = self.size();
        (
            self.a1_0 + 0.5 * (xi + 1.0) * h1,
            self.a2_0 + 0.5 * (eta + 1.0) * h2,
        )
    }
}

/// 48 × 48 stiffness and mass of one element.
#[derive(Debug, Clone)]
pub struct ElementMatrices {
    /// Stiffness.
    pub k: Box<SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>>,
    /// Consistent mass, in-plane inertia included, rotary inertia neglected.
    pub m: Box<SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>>,
}

/// K and M of the element on `rect`, with laminate stiffness `c` ([[A,B],[B,D]]), mass
/// per area `i0`, and an `order`-point Gauss rule in each direction.
pub fn element_matrices(
    surface: &dyn Surface,
    rect: &Rect,
    c: &Matrix6<f64>,
    i0: f64,
    order: usize,
) -> ElementMatrices {
    let (h1, h2) = rect.size();
    let rule = gauss_legendre(order);
    let mut k = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    let mut m16 = SMatrix::<f64, 16, 16>::zeros();
    let jac = 0.25 * h1 * h2;
    for &(xi, wx) in &rule {
        for &(eta, wy) in &rule {
            let (p1, p2) = rect.point(xi, eta);
            let met = surface.metric(p1, p2);
            let jets = shape_jets(xi, eta, h1, h2);
            let w = wx * wy * jac * met.a1 * met.a2;
            let b = strain_matrix(&jets, &met);
            let cb = c * b;
            k.gemm_tr(w, &b, &cb, 1.0);
            let n = SMatrix::<f64, 16, 1>::from_fn(|i, _| jets[i].f);
            m16.ger(w * i0, &n, &n, 1.0);
        }
    }
    let mut m = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    for field in [FIELD_U, FIELD_V, FIELD_W] {
        for i in 0..16 {
            for j in 0..16 {
                m[(dof(i / 4, field, i % 4), dof(j / 4, field, j % 4))] = m16[(i, j)];
            }
        }
    }
    ElementMatrices { k, m }
}
