//! The solved prestress state of a plate or panel: a linear static solve K u = f on the
//! model's own mesh, numbering and edge conditions.
//!
//! f = ∫ Bᵀ [N_T; M_T] dA (the thermal loads) − p ∫ N_w dA (the pressure) + the edge
//! tractions: on an α1 edge N11 = nx along its outward normal and N12 = nxy along it,
//! on an α2 edge N22 = ny and N12 = nxy, each integrated against the shape functions of
//! the edge with ds = A2 dα2 or A1 dα1. A traction on a held DOF does no work: it goes
//! into that support. Rigid in-plane motion that the edges leave (not held by point
//! supports already) is held by point supports for the solve ([`crate::supports`]);
//! a load with a resultant along it is taken there, with a warning. Then
//! N = A ε + B κ − N_T at every Gauss point, ε and κ of the element's strain matrix.

use super::{Prestress, Resultants};
use crate::Model;
use crate::assembly::restricted;
use crate::eigen::ShiftInvert;
use crate::element::{
    ELEMENT_DOFS, FIELD_U, FIELD_V, FIELD_W, dof, gauss_legendre, shape_jets, strain_matrix,
};
use crate::error::{Error, Result};
use crate::laminate::ThermalResultants;
use crate::mesh::EdgeCondition;
use faer::{Mat, Par};
use nalgebra::SMatrix;

/// N11, N22, N12 of the static solve at every Gauss point of a plate or panel model;
/// warnings are appended to `warnings`.
pub(super) fn solved_resultants(
    model: &Model,
    load: &Prestress,
    thermal: &ThermalResultants,
    warnings: &mut Vec<String>,
) -> Result<Resultants> {
    let f = load_vector(model, load, thermal, warnings);
    let k = model.base_stiffness();
    let m = model.mass();
    let dofs = model.dof_map();
    let n = dofs.len();
    let (keep, rigid) = if model.boundary().has_movable(false) {
        // the model's point supports hold its rigid motion already
        (vec![true; n], Mat::<f64>::zeros(n, 0))
    } else {
        crate::supports::without_rigid_motion(k, m, dofs)?
    };
    for c in 0..rigid.ncols() {
        let (dot, size) = (0..n).fold((0.0, 0.0), |(d, s), i| {
            (d + rigid[(i, c)] * f[i], s + (rigid[(i, c)] * f[i]).abs())
        });
        if dot.abs() > 1e-8 * size {
            warnings.push(
                "the loads have a resultant along a rigid in-plane motion the edges leave free: \
                 a point support takes it"
                    .into(),
            );
            break;
        }
    }
    let x = solve(k, m, &f, &keep)?;
    Ok(resultants_of(model, &x, thermal))
}

/// The load vector f of the thermal loads, the pressure and the edge tractions.
fn load_vector(
    model: &Model,
    load: &Prestress,
    thermal: &ThermalResultants,
    warnings: &mut Vec<String>,
) -> Vec<f64> {
    let (mesh, dofs, surface) = (model.mesh(), model.dof_map(), model.surface());
    let order = model.quadrature_order();
    let rule = gauss_legendre(order);
    let nt = SMatrix::<f64, 6, 1>::from_fn(|i, _| {
        if i < 3 {
            thermal.n[i]
        } else {
            thermal.m[i - 3]
        }
    });
    let mut f = vec![0.0; dofs.len()];
    let mut add = |e: usize, fe: &[f64; ELEMENT_DOFS]| {
        for (a, g) in dofs.element(&mesh.element_nodes(e)).iter().enumerate() {
            if let Some(g) = g {
                f[*g] += fe[a];
            }
        }
    };
    let surface_loads = nt.abs().max() > 0.0 || load.pressure != 0.0;
    for e in 0..mesh.element_count() {
        if !surface_loads {
            break;
        }
        let rect = mesh.element_rect(e);
        let (h1, h2) = rect.size();
        let mut fe = [0.0; ELEMENT_DOFS];
        for &(xi, wx) in &rule {
            for &(eta, wy) in &rule {
                let (p1, p2) = rect.point(xi, eta);
                let met = surface.metric(p1, p2);
                let jets = shape_jets(xi, eta, h1, h2);
                let w = wx * wy * 0.25 * h1 * h2 * met.a1 * met.a2;
                let bt = strain_matrix(&jets, &met).transpose() * nt;
                for a in 0..ELEMENT_DOFS {
                    fe[a] += w * bt[a];
                }
                for (i, j) in jets.iter().enumerate() {
                    fe[dof(i / 4, FIELD_W, i % 4)] -= w * load.pressure * j.f;
                }
            }
        }
        add(e, &fe);
    }
    // Edge tractions: (normal along α1, at the far end, normal load).
    let bc = model.boundary();
    let (nx, ny) = (mesh.nx(), mesh.ny());
    let edges = [
        (true, false, load.nx),
        (true, true, load.nx),
        (false, false, load.ny),
        (false, true, load.ny),
    ];
    for (normal_is_1, far, normal) in edges {
        if normal == 0.0 && load.nxy == 0.0 {
            continue;
        }
        let sign = if far { 1.0 } else { -1.0 };
        let (nfield, tfield) = if normal_is_1 {
            (FIELD_U, FIELD_V)
        } else {
            (FIELD_V, FIELD_U)
        };
        let along = if normal_is_1 { ny } else { nx };
        for k in 0..along {
            let (i, j) = match (normal_is_1, far) {
                (true, false) => (0, k),
                (true, true) => (nx - 1, k),
                (false, false) => (k, 0),
                (false, true) => (k, ny - 1),
            };
            let e = j * nx + i;
            let rect = mesh.element_rect(e);
            let (h1, h2) = rect.size();
            let mut fe = [0.0; ELEMENT_DOFS];
            for &(t, wt) in &rule {
                let (xi, eta) = if normal_is_1 { (sign, t) } else { (t, sign) };
                let (p1, p2) = rect.point(xi, eta);
                let met = surface.metric(p1, p2);
                let jets = shape_jets(xi, eta, h1, h2);
                let ds = if normal_is_1 {
                    0.5 * h2 * wt * met.a2
                } else {
                    0.5 * h1 * wt * met.a1
                };
                for (a, jet) in jets.iter().enumerate() {
                    fe[dof(a / 4, nfield, a % 4)] += sign * normal * jet.f * ds;
                    fe[dof(a / 4, tfield, a % 4)] += sign * load.nxy * jet.f * ds;
                }
            }
            add(e, &fe);
        }
    }
    let holds = |c: EdgeCondition, normal_is_1: bool, field: usize| {
        c.constrained(normal_is_1).contains(&field)
    };
    if load.nx != 0.0 && holds(bc.x0, true, FIELD_U) && holds(bc.x1, true, FIELD_U) {
        warnings.push(
            "prestress.nx acts on edges x0 and x1, which both hold the normal displacement: \
             it goes into the supports"
                .into(),
        );
    }
    if load.ny != 0.0 && holds(bc.y0, false, FIELD_V) && holds(bc.y1, false, FIELD_V) {
        warnings.push(
            "prestress.ny acts on edges y0 and y1, which both hold the normal displacement: \
             it goes into the supports"
                .into(),
        );
    }
    if load.nxy != 0.0
        && holds(bc.x0, true, FIELD_V)
        && holds(bc.x1, true, FIELD_V)
        && holds(bc.y0, false, FIELD_U)
        && holds(bc.y1, false, FIELD_U)
    {
        warnings.push(
            "prestress.nxy acts on edges that all hold the tangential displacement: \
             it goes into the supports"
                .into(),
        );
    }
    f
}

/// K x = f on the equations `keep` (the others held at 0), by a sparse Cholesky factor
/// and one step of iterative refinement.
fn solve(
    k: &faer::sparse::SparseColMat<usize, f64>,
    m: &faer::sparse::SparseColMat<usize, f64>,
    f: &[f64],
    keep: &[bool],
) -> Result<Vec<f64>> {
    let all = keep.iter().all(|&x| x);
    let (kr, mr) = if all {
        (k.clone(), m.clone())
    } else {
        (restricted(k, keep), restricted(m, keep))
    };
    let fr: Vec<f64> = f
        .iter()
        .zip(keep)
        .filter(|(_, k)| **k)
        .map(|(x, _)| *x)
        .collect();
    let si = ShiftInvert::new(&kr, &mr, Some(0.0), Par::Seq).map_err(|_| {
        Error::linalg(
            "prestress: the static solve",
            "K is not positive definite (is the structure constrained?)",
        )
    })?;
    let nr = fr.len();
    let mut x = Mat::from_fn(nr, 1, |i, _| fr[i]);
    si.solve_in_place(x.as_mut(), Par::Seq);
    let kx = crate::assembly::spmm(&kr, x.as_ref());
    let mut r = Mat::from_fn(nr, 1, |i, _| fr[i] - kx[(i, 0)]);
    si.solve_in_place(r.as_mut(), Par::Seq);
    let mut out = vec![0.0; keep.len()];
    let mut c = 0;
    for (i, &kp) in keep.iter().enumerate() {
        if kp {
            out[i] = x[(c, 0)] + r[(c, 0)];
            c += 1;
        }
    }
    Ok(out)
}

/// N = A ε + B κ − N_T at every Gauss point of the surface mesh for the DOF vector `x`.
fn resultants_of(model: &Model, x: &[f64], thermal: &ThermalResultants) -> Resultants {
    let (mesh, dofs, surface) = (model.mesh(), model.dof_map(), model.surface());
    let order = model.quadrature_order();
    let rule = gauss_legendre(order);
    let c = model.laminate().abd().matrix();
    let mut values = Vec::with_capacity(mesh.element_count() * order * order);
    for e in 0..mesh.element_count() {
        let rect = mesh.element_rect(e);
        let (h1, h2) = rect.size();
        let eqs = dofs.element(&mesh.element_nodes(e));
        let q = SMatrix::<f64, ELEMENT_DOFS, 1>::from_fn(|a, _| eqs[a].map_or(0.0, |g| x[g]));
        for &(xi, _) in &rule {
            for &(eta, _) in &rule {
                let (p1, p2) = rect.point(xi, eta);
                let met = surface.metric(p1, p2);
                let jets = shape_jets(xi, eta, h1, h2);
                let nm = c * (strain_matrix(&jets, &met) * q);
                values.push(std::array::from_fn(|i| nm[i] - thermal.n[i]));
            }
        }
    }
    Resultants {
        order,
        per_element: order * order,
        values,
    }
}
