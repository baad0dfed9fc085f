//! Piston theory: load per area f = −β [cos ψ ∂1w/A1 + sin ψ ∂2w/A2 − c w/(2R2√(M∞²−1))] − μ ẇ.
//!
//! δW = ∫ f δw dA gives the operators, kept linear in their parameters so a sweep
//! assembles them once:
//! Ka = β [cos ψ K1 + sin ψ K2 − c/(2√(M∞²−1)) Kc], Ca = μ C0, with
//! K1 = ∫ N (∂1N/A1)ᵀ dA, K2 = ∫ N (∂2N/A2)ᵀ dA, Kc = ∫ N Nᵀ/R2 dA, C0 = ∫ N Nᵀ dA
//! over the w shape functions N.

use crate::element::{FIELD_W, Rect, dof, gauss_legendre, shape_jets};
use crate::surface::Surface;
use faer::sparse::SparseColMat;
use nalgebra::SMatrix;

/// The four assembled parameter-free aerodynamic operators.
#[derive(Debug, Clone)]
pub struct AeroOperators {
    /// ∫ N (∂1N/A1)ᵀ dA: flow along α1.
    pub k1: SparseColMat<usize, f64>,
    /// ∫ N (∂2N/A2)ᵀ dA: flow along α2.
    pub k2: SparseColMat<usize, f64>,
    /// ∫ N Nᵀ / R2 dA: the curvature correction.
    pub kc: SparseColMat<usize, f64>,
    /// ∫ N Nᵀ dA: aerodynamic damping per unit μ.
    pub c0: SparseColMat<usize, f64>,
}

/// Element versions of (K1, K2, Kc, C0), each 48 × 48 column-major with entries on w DOFs only.
#[cfg(test)]
pub(crate) fn aero_element(surface: &dyn Surface, rect: &Rect, order: usize) -> [Vec<f64>; 4] {
    element_from_w_blocks(aero_blocks(surface, rect, order))
}

/// The 48 × 48 column-major element operators of four w–w blocks (entry (i, j) of a
/// block couples the element's w terms i = 4 node + k and j).
pub(crate) fn element_from_w_blocks(blocks: [SMatrix<f64, 16, 16>; 4]) -> [Vec<f64>; 4] {
    blocks.map(|b| {
        let mut out = vec![0.0; 48 * 48];
        for i in 0..16 {
            for j in 0..16 {
                out[dof(j / 4, FIELD_W, j % 4) * 48 + dof(i / 4, FIELD_W, i % 4)] = b[(i, j)];
            }
        }
        out
    })
}

/// The w–w blocks of [`aero_element`]: entry (i, j) couples the element's w terms
/// i = 4 node + k and j (the order of [`shape_jets`]).
pub(crate) fn aero_blocks(
    surface: &dyn Surface,
    rect: &Rect,
    order: usize,
) -> [SMatrix<f64, 16, 16>; 4] {
    let (h1, h2) = rect.size();
    let rule = gauss_legendre(order);
    let mut blocks = [SMatrix::<f64, 16, 16>::zeros(); 4];
    for &(xi, wx) in &rule {
        for &(eta, wy) in &rule {
            let (p1, p2) = rect.point(xi, eta);
            let m = surface.metric(p1, p2);
            let jets = shape_jets(xi, eta, h1, h2);
            let w = wx * wy * 0.25 * h1 * h2 * m.a1 * m.a2;
            let n = SMatrix::<f64, 16, 1>::from_fn(|i, _| jets[i].f);
            let d1 = SMatrix::<f64, 16, 1>::from_fn(|i, _| jets[i].d1 / m.a1);
            let d2 = SMatrix::<f64, 16, 1>::from_fn(|i, _| jets[i].d2 / m.a2);
            blocks[0].ger(w, &n, &d1, 1.0);
            blocks[1].ger(w, &n, &d2, 1.0);
            blocks[2].ger(w * m.k2, &n, &n, 1.0);
            blocks[3].ger(w, &n, &n, 1.0);
        }
    }
    blocks
}

/// The β-free aerodynamic stiffness per unit β for flow angle ψ (degrees):
/// cos ψ K1 + sin ψ K2 − c/(2√(M∞²−1)) Kc, with `curvature = Some(M∞)` switching c on.
pub fn flow_stiffness(
    ops: &AeroOperators,
    flow_angle_deg: f64,
    curvature: Option<f64>,
) -> SparseColMat<usize, f64> {
    let [c, s, cc] = flow_coefficients(flow_angle_deg, curvature);
    let mut out = ops.k1.clone();
    for ((o, b), k) in out.val_mut().iter_mut().zip(ops.k2.val()).zip(ops.kc.val()) {
        *o = c * *o + s * b + cc * k;
    }
    out
}

/// The coefficients (cos ψ, sin ψ, c) of K1, K2 and Kc in Ka per unit β, with
/// c = −1 / (2 √(M∞² − 1)) when the curvature correction is on and 0 otherwise.
pub(crate) fn flow_coefficients(flow_angle_deg: f64, curvature: Option<f64>) -> [f64; 3] {
    let (s, c) = flow_angle_deg.to_radians().sin_cos();
    let cc = curvature.map_or(0.0, |mach| -1.0 / (2.0 * (mach * mach - 1.0).sqrt()));
    [c, s, cc]
}
