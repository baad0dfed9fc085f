//! The membrane prestress state: the uniform membrane resultants of the loads, no solve.
//!
//! Plates and panels: N = (nx, ny, nxy) − N_T (the thermal expansion fully held in the
//! plane, ε = 0), plus the pressure's membrane N11 k1 + N22 k2 = −p (N22 = −p R on a
//! cylindrical panel, N11 = N22 = −p R/2 on a spherical one). Shells of revolution:
//! N11 = [r1 P − p (r² − r1²)/2] / (r cos α) (P = `axial_load`, equilibrium of the
//! frustum between the small end and s), N22 = −p r / cos α, N12 = 0, minus N_T.

use super::axisymmetric::{along_generator, axial_resultant};
use super::{Prestress, Resultants};
use crate::Model;
use crate::element::gauss_legendre;
use crate::laminate::ThermalResultants;
use crate::surface::Metric;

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
        return along_generator(model, |i, xi| {
            let s = mesh.x[i] + 0.5 * (xi + 1.0) * (mesh.x[i + 1] - mesh.x[i]);
            let met = surface.metric(s, 0.0);
            [
                axial_resultant(surface, load, s) - nt[0],
                -load.pressure / met.k2 - nt[1],
                -nt[2],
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
