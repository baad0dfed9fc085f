//! The membrane prestress state: the uniform membrane resultants of the loads, no solve.
//!
//! Plates and panels: N = (nx, ny, nxy) − N_T (the thermal expansion fully held in the
//! plane, ε = 0), plus the pressure's membrane N11 k1 + N22 k2 = −p (N22 = −p R on a
//! cylindrical panel, N11 = N22 = −p R/2 on a spherical one). Shells of revolution:
//! N11 = [r1 P − p (r² − r1²)/2] / (r cos α) (P = `axial_load`, equilibrium of the
//! frustum between the small end and s), N22 = −p r / cos α, N12 = 0, and the thermal
//! state of a closed membrane: hoop equilibrium leaves no thermal N22 (the radius grows
//! freely), and the ends hold the meridional expansion only where both hold u (and the
//! thermal twist where both hold v). The ends' axial reaction C and torque T give
//! N11 = C/(r cos α), N12 = T/r², with ε = A⁻¹ (N + N_T) and (C, T) from
//! ∫ ε11 ds = 0 (u(L) = u(0)) and ∫ γ12/r ds = 0 (γ12 = r (v/r)′, so v/r equal at both
//! ends); an end that leaves u (v) free gives C = 0 (T = 0). On a cylinder of ends that
//! hold u: N11 = −N_T1 + A12/A22 N_T2 (−E α h ΔT when isotropic).

use super::axisymmetric::{along_generator, axial_resultant};
use super::{Prestress, Resultants};
use crate::Model;
use crate::element::{FIELD_U, FIELD_V, gauss_legendre};
use crate::laminate::ThermalResultants;
use crate::surface::{Metric, Surface};
use nalgebra::{Matrix2, Vector2};

/// The pressure's membrane resultants (N11, N22) on a surface of curvatures k1, k2
/// (checked by [`Prestress::validate`]: a plate or unequal double curvature carries none).
fn pressure_membrane(met: &Metric, p: f64) -> (f64, f64) {
    if p == 0.0 {
        (0.0, 0.0)
    } else if met.k1 == 0.0 {
        (0.0, -p / met.k2)
    } else if met.k2 == 0.0 {
        (-p / met.k1, 0.0)
    } else {
        let k = 0.5 * (met.k1 + met.k2);
        (-p / (2.0 * k), -p / (2.0 * k))
    }
}

/// N11, N22, N12 of the membrane state at every Gauss point of `model`.
pub(super) fn membrane_resultants(
    model: &Model,
    load: &Prestress,
    thermal: &ThermalResultants,
) -> Resultants {
    let surface = model.surface();
    let nt = thermal.n;
    if model.geometry().is_revolution() {
        let mesh = model.mesh();
        let (c, t) = end_reactions(model, thermal);
        return along_generator(model, |i, xi| {
            let s = mesh.x[i] + 0.5 * (xi + 1.0) * (mesh.x[i + 1] - mesh.x[i]);
            let met = surface.metric(s, 0.0);
            let r = met.a2;
            [
                axial_resultant(surface, load, s) + c / (met.k2 * r * r),
                -load.pressure / met.k2,
                t / (r * r),
            ]
        });
    }
    let (mesh, order) = (model.mesh(), model.quadrature_order());
    let rule = gauss_legendre(order);
    let mut values = Vec::with_capacity(mesh.element_count() * order * order);
    for e in 0..mesh.element_count() {
        let rect = mesh.element_rect(e);
        for &(xi, _) in &rule {
            for &(eta, _) in &rule {
                let (p1, p2) = rect.point(xi, eta);
                let (p11, p22) = pressure_membrane(&surface.metric(p1, p2), load.pressure);
                values.push([
                    load.nx + p11 - nt[0],
                    load.ny + p22 - nt[1],
                    load.nxy - nt[2],
                ]);
            }
        }
    }
    Resultants {
        order,
        per_element: order * order,
        values,
    }
}

/// The axial reaction C and torque T (per radian) of a shell of revolution's ends on the
/// free thermal expansion of its membrane (module docs): the solution of
/// [∫ a11/(r cos α), ∫ a16/r²; ∫ a61/(r² cos α), ∫ a66/r³] (C, T) = −(∫ ε_T1, ∫ γ_T/r)
/// over the generator, ε_T = A⁻¹ N_T the free thermal strain, each row kept only where
/// both ends hold that displacement (u, v).
fn end_reactions(model: &Model, thermal: &ThermalResultants) -> (f64, f64) {
    let bc = model.boundary();
    let holds = |field: usize| {
        [bc.x0, bc.x1]
            .iter()
            .all(|c| c.constrained(true).contains(&field))
    };
    let (axial, twist) = (holds(FIELD_U), holds(FIELD_V));
    if !(axial || twist) || thermal.n.abs().max() == 0.0 {
        return (0.0, 0.0);
    }
    let Some(a) = model.laminate().abd().a.try_inverse() else {
        return (0.0, 0.0);
    };
    let free = a * thermal.n;
    let surface: &dyn Surface = model.surface();
    let mesh = model.mesh();
    let rule = gauss_legendre(model.quadrature_order());
    let (mut m, mut f) = (Matrix2::<f64>::zeros(), Vector2::<f64>::zeros());
    for i in 0..mesh.nx() {
        let (s0, h) = (mesh.x[i], mesh.x[i + 1] - mesh.x[i]);
        for &(xi, wq) in &rule {
            let met = surface.metric(s0 + 0.5 * (xi + 1.0) * h, 0.0);
            let (r, w) = (met.a2, 0.5 * h * wq);
            let rc = met.k2 * r * r;
            m += w * Matrix2::new(
                a[(0, 0)] / rc,
                a[(0, 2)] / (r * r),
                a[(2, 0)] / (rc * r),
                a[(2, 2)] / (r * r * r),
            );
            f -= w * Vector2::new(free[0], free[2] / r);
        }
    }
    match (axial, twist) {
        (true, false) => (f[0] / m[(0, 0)], 0.0),
        (false, true) => (0.0, f[1] / m[(1, 1)]),
        _ => m.try_inverse().map_or((0.0, 0.0), |inv| {
            let x = inv * f;
            (x[0], x[1])
        }),
    }
}
