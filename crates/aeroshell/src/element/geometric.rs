//! Geometric stiffness K_G of the surface and ring elements under a membrane prestress
//! N = (N11, N22, N12) (formulation.md, "Prestress and geometric stiffness").
//!
//! The prestress does work on the rotations of the normal:
//! U_G = ½ ∫ [N11 β1² + N22 β2² + 2 N12 β1 β2] dA, with Donnell's rotations
//! β1 = −∂1w/A1 and β2 = −∂2w/A2 (Sanders would add u1/R1, u2/R2 and the in-plane
//! rotation φ). They leave out the slope of the tangential displacement, which long
//! waves of low n carry: the column mode of a long cylinder (n = 1, its lateral motion
//! tangential on the flanks) gets half the prestress work, so twice Euler's load (the
//! reference crate's `axial_buckling_limits`); shell modes of n ≥ 2 and every plate mode
//! are what it is for. K_G is the Hessian, so it couples the w DOFs only:
//! K_G,ij = ∫ [N11 g1i g1j + N22 g2i g2j + N12 (g1i g2j + g2i g1j)] dA, gk = ∂kN/Ak.
//! It is linear in N: the K_G of μ N is μ K_G.

use super::ring::{for_each_ring_point, ring_dof};
use super::{ELEMENT_DOFS, FIELD_W, Jet, Rect, dof, gauss_legendre, shape_jets};
use crate::surface::Surface;
use nalgebra::SMatrix;

/// The 16 × 16 (or 8 × 8 on a ring) w–w block of K_G at one point, added with weight `w`.
fn add_point<const D: usize>(
    kg: &mut SMatrix<f64, D, D>,
    jets: &[Jet],
    a1: f64,
    a2: f64,
    [n11, n22, n12]: [f64; 3],
    w: f64,
) {
    let g1 = SMatrix::<f64, D, 1>::from_fn(|i, _| jets[i].d1 / a1);
    let g2 = SMatrix::<f64, D, 1>::from_fn(|i, _| jets[i].d2 / a2);
    kg.ger(w * n11, &g1, &g1, 1.0);
    kg.ger(w * n22, &g2, &g2, 1.0);
    kg.ger(w * n12, &g1, &g2, 1.0);
    kg.ger(w * n12, &g2, &g1, 1.0);
}

/// K_G (48 × 48, the w–w entries only) of the surface element on `rect` with an
/// `order`-point Gauss rule in each direction; `resultants(p)` gives (N11, N22, N12) at
/// Gauss point p = i1 · order + i2 (i1 along α1, i2 along α2, the loop order of
/// [`super::element_matrices`]).
pub(crate) fn geometric_matrix(
    surface: &dyn Surface,
    rect: &Rect,
    order: usize,
    resultants: impl Fn(usize) -> [f64; 3],
) -> Box<SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>> {
    let (h1, h2) = rect.size();
    let rule = gauss_legendre(order);
    let jac = 0.25 * h1 * h2;
    let mut kg16 = SMatrix::<f64, 16, 16>::zeros();
    for (i1, &(xi, wx)) in rule.iter().enumerate() {
        for (i2, &(eta, wy)) in rule.iter().enumerate() {
            let (p1, p2) = rect.point(xi, eta);
            let met = surface.metric(p1, p2);
            let jets = shape_jets(xi, eta, h1, h2);
            let w = wx * wy * jac * met.a1 * met.a2;
            add_point(
                &mut kg16,
                &jets,
                met.a1,
                met.a2,
                resultants(i1 * order + i2),
                w,
            );
        }
    }
    let mut kg = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    for i in 0..16 {
        for j in 0..16 {
            kg[(dof(i / 4, FIELD_W, i % 4), dof(j / 4, FIELD_W, j % 4))] = kg16[(i, j)];
        }
    }
    kg
}

/// K_G of the ring element on the generator interval [rect.a1_0, rect.a1_1] with n
/// circumferential waves, under an axisymmetric prestress: `resultants(p)` gives
/// (N11, N22, N12) at Gauss point p of the `order`-point rule along s. The θ integral
/// of each product of two fields a(s) cos nθ + b(s) sin nθ (frequencies 0 and 2n only)
/// is exact by the two-point rule π [g(0) + g(π/2n)], as for K and M
/// ([`super::ring_matrices`]); in the 48-slot layout, the last two nodes' entries zero.
pub(crate) fn ring_geometric_matrix(
    surface: &dyn Surface,
    rect: &Rect,
    n: usize,
    order: usize,
    resultants: impl Fn(usize) -> [f64; 3],
) -> Box<SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>> {
    let mut kg8 = SMatrix::<f64, 8, 8>::zeros();
    for_each_ring_point(surface, rect, n, order, |p, met, w, jets| {
        add_point(&mut kg8, jets, met.a1, met.a2, resultants(p), w);
    });
    let mut kg = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    for i in 0..8 {
        for j in 0..8 {
            kg[(ring_dof(i, FIELD_W), ring_dof(j, FIELD_W))] = kg8[(i, j)];
        }
    }
    kg
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::{Cylinder, Plate};
    use std::f64::consts::PI;

    /// On a plate under uniform N11 the energy of w = x² (nodal data exact: w, ∂1w = 2x)
    /// is ½ N11 ∫ (2x)² dA = ½ N11 · 4 h1³/3 · h2 over [0, h1] × [0, h2].
    #[test]
    fn uniform_n11_energy_of_a_quadratic() {
        let plate = Plate::new(3.0, 2.0).unwrap();
        let rect = Rect {
            a1_0: 0.0,
            a1_1: 1.5,
            a2_0: 0.0,
            a2_1: 0.5,
        };
        let kg = geometric_matrix(&plate, &rect, 4, |_| [-7.0, 0.0, 0.0]);
        let mut q = SMatrix::<f64, ELEMENT_DOFS, 1>::zeros();
        for node in 0..4 {
            let x = if node % 2 == 0 { 0.0 } else { 1.5 };
            q[dof(node, FIELD_W, 0)] = x * x;
            q[dof(node, FIELD_W, 1)] = 2.0 * x;
        }
        let e = (q.transpose() * *kg * q)[(0, 0)];
        let want = -7.0 * 4.0 * 1.5f64.powi(3) / 3.0 * 0.5;
        assert!((e - want).abs() < 1e-12 * want.abs(), "{e} vs {want}");
    }

    /// The ring's K_G equals the surface element's on a cylinder strip carrying the same
    /// field: w = a(s) cos nθ sampled as nodal values and derivatives, integrated over the
    /// whole circumference with a fine θ mesh of surface elements is the ring's energy.
    #[test]
    fn ring_matches_surface_element_energy() {
        let cyl = Cylinder::new(4.0, 2.0).unwrap();
        let n = 3usize;
        let nres = |_: usize| [-2.0, -5.0, 0.0];
        let rect = Rect {
            a1_0: 1.0,
            a1_1: 2.0,
            a2_0: 0.0,
            a2_1: 2.0 * PI,
        };
        // a(s) = s², on the ring: cos-part value and slope at the two nodes
        let kr = ring_geometric_matrix(&cyl, &rect, n, 4, nres);
        let mut qr = SMatrix::<f64, ELEMENT_DOFS, 1>::zeros();
        for node in 0..2 {
            let s = 1.0 + node as f64;
            qr[dof(node, FIELD_W, 0)] = s * s;
            qr[dof(node, FIELD_W, 1)] = 2.0 * s;
        }
        let ering = (qr.transpose() * *kr * qr)[(0, 0)];
        // surface elements around the circumference: w, ∂1w, ∂2w, ∂12w of s² cos nθ
        let parts = 192;
        let mut esurf = 0.0;
        for j in 0..parts {
            let (t0, t1) = (
                2.0 * PI * j as f64 / parts as f64,
                2.0 * PI * (j + 1) as f64 / parts as f64,
            );
            let r = Rect {
                a1_0: 1.0,
                a1_1: 2.0,
                a2_0: t0,
                a2_1: t1,
            };
            let k = geometric_matrix(&cyl, &r, 6, nres);
            let mut q = SMatrix::<f64, ELEMENT_DOFS, 1>::zeros();
            for node in 0..4 {
                let s = 1.0 + (node % 2) as f64;
                let t = if node / 2 == 0 { t0 } else { t1 };
                let (sn, cs) = (n as f64 * t).sin_cos();
                let nn = n as f64;
                q[dof(node, FIELD_W, 0)] = s * s * cs;
                q[dof(node, FIELD_W, 1)] = 2.0 * s * cs;
                q[dof(node, FIELD_W, 2)] = -nn * s * s * sn;
                q[dof(node, FIELD_W, 3)] = -2.0 * nn * s * sn;
            }
            esurf += (q.transpose() * *k * q)[(0, 0)];
        }
        // the θ interpolation of cos nθ by cubic Hermite, O((n Δθ)⁴): 4.1e-6 on 96
        // elements, 2.6e-7 on 192
        println!(
            "ring K_G energy {ering}, surface {esurf}: {:.2e}",
            ering / esurf - 1.0
        );
        assert!(
            (ering - esurf).abs() < 1e-6 * ering.abs(),
            "{ering} vs {esurf}"
        );
    }
}
