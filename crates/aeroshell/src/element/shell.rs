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

/// K and M of the element on `rect`, with laminate stiffness `c` (`[[A, B], [B, D]]`), mass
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

#[cfg(test)]
mod tests {
    //! The 48-DOF element: symmetry, definiteness, rigid-body modes.
    use super::*;
    use crate::element::{ELEMENT_DOFS, FIELD_V, FIELD_W, dof};
    use crate::laminate::{Laminate, Material};
    use crate::surface::{CylindricalPanel, Plate};
    use faer::{Mat, Side};

    /// The seed's boron–epoxy (Table 2).
    fn boron_epoxy() -> Material {
        Material::new(31.0e6, 2.7e6, 0.75e6, 0.28, 0.192e-3).unwrap()
    }

    type M48 = SMatrix<f64, ELEMENT_DOFS, ELEMENT_DOFS>;

    fn to_faer(m: &M48) -> Mat<f64> {
        Mat::from_fn(ELEMENT_DOFS, ELEMENT_DOFS, |i, j| m[(i, j)])
    }

    fn unsymmetric_laminate() -> Laminate {
        Laminate::from_layup(boron_epoxy(), "[0/45/90/-30]", 0.1, &[]).unwrap()
    }

    fn rect(a1: f64, a2: f64, h1: f64, h2: f64) -> Rect {
        Rect {
            a1_0: a1,
            a1_1: a1 + h1,
            a2_0: a2,
            a2_1: a2 + h2,
        }
    }

    #[test]
    fn stiffness_and_mass_are_symmetric_and_mass_is_definite() {
        let lam = unsymmetric_laminate();
        let surfaces: Vec<Box<dyn Surface>> = vec![
            Box::new(Plate::new(2.0, 3.0).unwrap()),
            Box::new(CylindricalPanel::new(2.0, 3.0, 5.0).unwrap()),
        ];
        for s in &surfaces {
            let em = element_matrices(
                s.as_ref(),
                &rect(0.3, 0.7, 0.9, 1.3),
                &lam.abd().matrix(),
                lam.areal_density(),
                4,
            );
            let kmax = em.k.amax();
            let mmax = em.m.amax();
            assert!(
                (*em.k - em.k.transpose()).amax() <= 1e-12 * kmax,
                "K not symmetric"
            );
            assert!(
                (*em.m - em.m.transpose()).amax() <= 1e-14 * mmax,
                "M not symmetric"
            );
            let ev = to_faer(&em.m)
                .self_adjoint_eigenvalues(Side::Lower)
                .unwrap();
            assert!(
                ev[0] > 1e-12 * ev[ELEMENT_DOFS - 1],
                "M not positive definite: {}",
                ev[0]
            );
        }
    }

    /// A free flat element has exactly the six rigid-body modes: three in-plane, three out of plane.
    #[test]
    fn free_flat_element_has_six_zero_energy_modes() {
        let lam = unsymmetric_laminate();
        let em = element_matrices(
            &Plate::new(1.0, 1.0).unwrap(),
            &rect(0.0, 0.0, 1.0, 1.0),
            &lam.abd().matrix(),
            lam.areal_density(),
            4,
        );
        // Scale DOFs to unit diagonal so that the zero threshold is meaningful.
        let d: Vec<f64> = (0..ELEMENT_DOFS)
            .map(|i| 1.0 / em.k[(i, i)].sqrt())
            .collect();
        let k = Mat::from_fn(ELEMENT_DOFS, ELEMENT_DOFS, |i, j| {
            d[i] * em.k[(i, j)] * d[j]
        });
        let ev = k.self_adjoint_eigenvalues(Side::Lower).unwrap();
        let top = ev[ELEMENT_DOFS - 1];
        let zeros = ev.iter().filter(|&&e| e.abs() < 1e-10 * top).count();
        assert_eq!(zeros, 6, "eigenvalues {:?}", &ev[..8]);
        assert!(
            ev[6] > 1e-6 * top,
            "seventh eigenvalue {} is not clearly elastic",
            ev[6]
        );
    }

    /// Strain energy of a rigid translation normal to a cylindrical panel at its centre:
    /// v = −sin t, w = cos t with t = (y − b/2)/R. The element represents it only
    /// approximately, so the energy must fall quickly as the mesh is refined.
    #[test]
    fn curved_rigid_body_energy_falls_under_refinement() {
        let mat = Material::isotropic(1.0e7, 0.3, 2.5e-4).unwrap();
        let lam = Laminate::single(mat, 0.1).unwrap();
        let (a, b, r) = (4.0, 4.0, 5.0);
        let surf = CylindricalPanel::new(a, b, r).unwrap();
        let c = lam.abd().matrix();
        let energy = |k: usize| -> f64 {
            let h = b / k as f64;
            (0..k)
                .map(|e| {
                    let rc = rect(0.0, e as f64 * h, a, h);
                    let em = element_matrices(&surf, &rc, &c, lam.areal_density(), 5);
                    let mut q = SMatrix::<f64, ELEMENT_DOFS, 1>::zeros();
                    for node in 0..4 {
                        let y = rc.a2_0 + (node / 2) as f64 * h;
                        let t = (y - 0.5 * b) / r;
                        q[dof(node, FIELD_V, 0)] = -t.sin();
                        q[dof(node, FIELD_V, 2)] = -t.cos() / r;
                        q[dof(node, FIELD_W, 0)] = t.cos();
                        q[dof(node, FIELD_W, 2)] = -t.sin() / r;
                    }
                    0.5 * (q.transpose() * *em.k * q)[(0, 0)]
                })
                .sum()
        };
        // Reference: energy of a unit bending field w = (x/a)² over the panel, order 1.
        let e: Vec<f64> = [1, 2, 4, 8].iter().map(|&k| energy(k)).collect();
        println!("rigid-body energies {e:?}");
        for w in e.windows(2) {
            assert!(
                w[1] < w[0] / 16.0,
                "energy did not fall by h^4 at least: {e:?}"
            );
        }
    }
}
