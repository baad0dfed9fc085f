//! The solved prestress state of a shell of revolution: its axisymmetric (n = 0) static
//! solve along the model's generator mesh with the model's end conditions.
//!
//! Thermal, axial and pressure loads are axisymmetric, so their state is a function of
//! s alone, whatever the circumferential model (a ring of harmonic n cannot carry the
//! n = 0 state; a quarter-wave strip holds w = 0 at its far edge): one cubic Hermite
//! element per element of the generator, u, v, w each a(s) (v the torsion an angle-ply
//! wall's extension–twist coupling gives), the Sanders–Koiter strains of the surface
//! element with ∂/∂θ = 0, K = 2π ∫ Bᵀ C B A1 A2 ds. Loads: f = 2π ∫ Bᵀ [N_T; M_T] A1 A2 ds,
//! −2π p ∫ N_w A1 A2 ds, and at the ends the membrane traction of the axial load along
//! the generator, 2π r N11(end) with N11 = [r1 P − p (r² − r1²)/2] / (r cos α)
//! (P = `axial_load`; the second term carries the pressure's axial resultant on a cone
//! to the large end; both ends balance). An end condition holds the slots it holds on
//! the surface element's value and slope DOFs; a rigid motion the ends leave free (the
//! axial translation u = c cos α, w = −c sin α of a cylinder whose ends leave u free,
//! or of a cone whose ends leave u and w free; the rotation about the axis where no end
//! holds v) is held at the first node. Dense: the generator has at most a few hundred
//! DOFs.

use super::{Prestress, Resultants};
use crate::Model;
use crate::element::{Jet, gauss_legendre, hermite_1d, strains};
use crate::error::{Error, Result};
use crate::laminate::ThermalResultants;
use crate::surface::Surface;
use nalgebra::{DMatrix, DVector, SMatrix};
use std::f64::consts::PI;

/// DOFs per node: (u, u′, v, v′, w, w′).
const NODE: usize = 6;

/// The 6 × 12 strain matrix of the axisymmetric element at ξ (element length h).
fn strain_matrix(met: &crate::surface::Metric, xi: f64, h: f64) -> SMatrix<f64, 6, 12> {
    let z = Jet::default();
    let mut b = SMatrix::<f64, 6, 12>::zeros();
    for side in 0..2 {
        for k in 0..2 {
            let [g, g1, g11] = hermite_1d(side, k, xi, h);
            let j = Jet {
                f: g,
                d1: g1,
                d11: g11,
                ..Jet::default()
            };
            for (field, col) in [
                strains(met, &j, &z, &z),
                strains(met, &z, &j, &z),
                strains(met, &z, &z, &j),
            ]
            .into_iter()
            .enumerate()
            {
                let l = side * NODE + field * 2 + k;
                for r in 0..6 {
                    b[(r, l)] = col[r];
                }
            }
        }
    }
    b
}

/// The membrane N11 of the axial load and pressure at s: [r1 P − p (r² − r1²)/2] / (r cos α).
pub(super) fn axial_resultant(surface: &dyn Surface, load: &Prestress, s: f64) -> f64 {
    let r1 = surface.metric(0.0, 0.0).a2;
    let met = surface.metric(s, 0.0);
    let r = met.a2;
    // r cos α = k2 r²
    (r1 * load.axial_load - 0.5 * load.pressure * (r * r - r1 * r1)) / (met.k2 * r * r)
}

/// N11, N22, N12 of the axisymmetric solve at every Gauss point of the model (a ring:
/// `order` points per element; a strip or full mesh: `order`² per element, the same N
/// along each parallel); warnings are appended to `warnings`.
pub(super) fn axisymmetric_resultants(
    model: &Model,
    load: &Prestress,
    thermal: &ThermalResultants,
    warnings: &mut Vec<String>,
) -> Result<Resultants> {
    let (surface, mesh) = (model.surface(), model.mesh());
    let order = model.quadrature_order();
    let rule = gauss_legendre(order);
    let c = model.laminate().abd().matrix();
    let nt = SMatrix::<f64, 6, 1>::from_fn(|i, _| {
        if i < 3 {
            thermal.n[i]
        } else {
            thermal.m[i - 3]
        }
    });
    let nx = mesh.nx();
    let nd = NODE * (nx + 1);
    let mut k = DMatrix::<f64>::zeros(nd, nd);
    let mut f = DVector::<f64>::zeros(nd);
    for i in 0..nx {
        let (s0, h) = (mesh.x[i], mesh.x[i + 1] - mesh.x[i]);
        for &(xi, wq) in &rule {
            let met = surface.metric(s0 + 0.5 * (xi + 1.0) * h, 0.0);
            let w = 2.0 * PI * wq * 0.5 * h * met.a1 * met.a2;
            let b = strain_matrix(&met, xi, h);
            let ke = b.transpose() * c * b * w;
            let fe = b.transpose() * nt * w;
            for a in 0..12 {
                let ga = i * NODE + a;
                f[ga] += fe[a];
                if a % NODE >= 4 {
                    // the w slots (value, slope): the pressure, along −w
                    let g = hermite_1d(a / NODE, a % NODE - 4, xi, h)[0];
                    f[ga] -= w * load.pressure * g;
                }
                for bb in 0..12 {
                    k[(ga, i * NODE + bb)] += ke[(a, bb)];
                }
            }
        }
    }
    let length = mesh.x[nx];
    if load.axial_load != 0.0 || load.pressure != 0.0 {
        for (node, s, sign) in [(0, 0.0, -1.0), (nx, length, 1.0)] {
            let r = surface.metric(s, 0.0).a2;
            f[node * NODE] += sign * 2.0 * PI * r * axial_resultant(surface, load, s);
        }
    }
    // End conditions on the value (a) and slope (a′) slots; the sin parts do not exist.
    let bc = model.boundary();
    let mut held = vec![false; nd];
    for (node, cond) in [(0, bc.x0), (nx, bc.x1)] {
        for l in cond.constrained(true) {
            let (field, slot) = (l / 4, l % 4);
            if slot < 2 {
                held[node * NODE + field * 2 + slot] = true;
            }
        }
    }
    if load.axial_load != 0.0 && held[0] && held[nx * NODE] {
        warnings.push(
            "prestress.axial_load acts on ends that both hold u: it goes into the supports".into(),
        );
    }
    // The rigid axial translation (u = c cos α, w = −c sin α) and rotation about the axis
    // (v = Ω r, v′ = Ω sin α), exact in the cubic Hermite fields: held at the first node
    // where the end conditions leave them free.
    let mut axial = vec![0.0; nd];
    let mut torsion = vec![0.0; nd];
    for (node, &s) in mesh.x.iter().enumerate() {
        let met = surface.metric(s, 0.0);
        let (sin_a, cos_a) = (met.a2_1, met.k2 * met.a2);
        axial[node * NODE] = cos_a;
        axial[node * NODE + 4] = -sin_a;
        torsion[node * NODE + 2] = met.a2;
        torsion[node * NODE + 3] = sin_a;
    }
    for (rigid, slot) in [(axial, 0), (torsion, 2)] {
        if (0..nd).all(|i| !held[i] || rigid[i] == 0.0) {
            held[slot] = true;
        }
    }
    let free: Vec<usize> = (0..nd).filter(|&i| !held[i]).collect();
    let kf = DMatrix::from_fn(free.len(), free.len(), |a, b| k[(free[a], free[b])]);
    let ff = DVector::from_fn(free.len(), |a, _| f[free[a]]);
    let chol = kf.cholesky().ok_or_else(|| {
        Error::linalg(
            "prestress: the axisymmetric static solve",
            "K is not positive definite (is the shell supported?)",
        )
    })?;
    let xf = chol.solve(&ff);
    let mut x = vec![0.0; nd];
    for (a, &g) in free.iter().enumerate() {
        x[g] = xf[a];
    }
    // N at the Gauss points of element i along the generator
    let n_at = |i: usize, xi: f64| -> [f64; 3] {
        let (s0, h) = (mesh.x[i], mesh.x[i + 1] - mesh.x[i]);
        let met = surface.metric(s0 + 0.5 * (xi + 1.0) * h, 0.0);
        let q = SMatrix::<f64, 12, 1>::from_fn(|a, _| x[i * NODE + a]);
        let nm = c * (strain_matrix(&met, xi, h) * q);
        std::array::from_fn(|r| nm[r] - thermal.n[r])
    };
    Ok(along_generator(model, n_at))
}

/// Resultants of a state N(s) (given per generator element i and Gauss abscissa ξ) at
/// every Gauss point of `model`: its rings' `order` points, or its surface elements'
/// `order`² (the same along α2).
pub(super) fn along_generator(model: &Model, n_at: impl Fn(usize, f64) -> [f64; 3]) -> Resultants {
    let mesh = model.mesh();
    let order = model.quadrature_order();
    let rule = gauss_legendre(order);
    let nx = mesh.nx();
    let rows: Vec<Vec<[f64; 3]>> = (0..nx)
        .map(|i| rule.iter().map(|&(xi, _)| n_at(i, xi)).collect())
        .collect();
    let ring = model.ring_waves().is_some();
    let per_element = if ring { order } else { order * order };
    let mut values = Vec::with_capacity(mesh.element_count() * per_element);
    for e in 0..mesh.element_count() {
        let row = &rows[e % nx];
        if ring {
            values.extend_from_slice(row);
        } else {
            for v in row {
                values.extend(std::iter::repeat_n(*v, order));
            }
        }
    }
    Resultants {
        order,
        per_element,
        values,
    }
}
