//! Sanders–Koiter thin-shell strains in lines-of-curvature coordinates (formulation.md).
//!
//! ε1 = u,1/A1 + v A1,2/(A1A2) + k1 w, ε2 = v,2/A2 + u A2,1/(A1A2) + k2 w,
//! γ12 = v,1/A1 − v A2,1/(A1A2) + u,2/A2 − u A1,2/(A1A2);
//! β1 = −w,1/A1 + k1 u, β2 = −w,2/A2 + k2 v, φ = [∂1(A2v) − ∂2(A1u)]/(2A1A2);
//! κ1 = β1,1/A1 + β2 A1,2/(A1A2), κ2 = β2,2/A2 + β1 A2,1/(A1A2),
//! 2κ12 = β2,1/A1 − β2 A2,1/(A1A2) + β1,2/A2 − β1 A1,2/(A1A2) + (k2 − k1) φ.

use super::{ELEMENT_DOFS, FIELD_U, FIELD_V, FIELD_W, Jet, ShapeJets, dof};
use crate::surface::Metric;
use nalgebra::SMatrix;

/// The six generalised strains (ε1, ε2, γ12, κ1, κ2, 2κ12) of a displacement field given
/// by the jets of u, v and w at one point.
pub(crate) fn strains(m: &Metric, u: &Jet, v: &Jet, w: &Jet) -> [f64; 6] {
    let aa = m.a1 * m.a2;
    let e1 = u.d1 / m.a1 + v.f * m.a1_2 / aa + m.k1 * w.f;
    let e2 = v.d2 / m.a2 + u.f * m.a2_1 / aa + m.k2 * w.f;
    let g12 = v.d1 / m.a1 - v.f * m.a2_1 / aa + u.d2 / m.a2 - u.f * m.a1_2 / aa;
    let b1 = -w.d1 / m.a1 + m.k1 * u.f;
    let b2 = -w.d2 / m.a2 + m.k2 * v.f;
    let b1_1 = -w.d11 / m.a1 + w.d1 * m.a1_1 / (m.a1 * m.a1) + m.k1_1 * u.f + m.k1 * u.d1;
    let b1_2 = -w.d12 / m.a1 + w.d1 * m.a1_2 / (m.a1 * m.a1) + m.k1_2 * u.f + m.k1 * u.d2;
    let b2_1 = -w.d12 / m.a2 + w.d2 * m.a2_1 / (m.a2 * m.a2) + m.k2_1 * v.f + m.k2 * v.d1;
    let b2_2 = -w.d22 / m.a2 + w.d2 * m.a2_2 / (m.a2 * m.a2) + m.k2_2 * v.f + m.k2 * v.d2;
    let phi = (m.a2_1 * v.f + m.a2 * v.d1 - m.a1_2 * u.f - m.a1 * u.d2) / (2.0 * aa);
    let k1 = b1_1 / m.a1 + b2 * m.a1_2 / aa;
    let k2 = b2_2 / m.a2 + b1 * m.a2_1 / aa;
    let k12 = b2_1 / m.a1 - b2 * m.a2_1 / aa + b1_2 / m.a2 - b1 * m.a1_2 / aa + (m.k2 - m.k1) * phi;
    [e1, e2, g12, k1, k2, k12]
}

/// The 6 × 48 strain–displacement matrix B at one point: strains = B q.
pub(crate) fn strain_matrix(jets: &ShapeJets, m: &Metric) -> SMatrix<f64, 6, ELEMENT_DOFS> {
    let z = Jet::default();
    let mut b = SMatrix::<f64, 6, ELEMENT_DOFS>::zeros();
    for node in 0..4 {
        for k in 0..4 {
            let s = &jets[node * 4 + k];
            for (field, col) in [
                (FIELD_U, strains(m, s, &z, &z)),
                (FIELD_V, strains(m, &z, s, &z)),
                (FIELD_W, strains(m, &z, &z, s)),
            ] {
                let c = dof(node, field, k);
                for r in 0..6 {
                    b[(r, c)] = col[r];
                }
            }
        }
    }
    b
}
