//! Full-order check without modal truncation: the lowest eigenvalues of
//! (K + β Ka) φ = ω² M φ in dense shift-invert form, θ = 1/(ω² − σ) of
//! (K + βKa − σM)⁻¹ M, bisected for the first complex pair near the modal β_cr.

use super::Flow;
use crate::aero::flow_stiffness;
use crate::error::{Error, Result};
use crate::model::Model;
use faer::Mat;
use faer::linalg::solvers::Solve;

/// Largest model the dense full-order check takes (its cost grows as the cube).
const MAX_DOFS: usize = 2500;

/// The lowest eigenvalues looked at for a complex pair.
const LOWEST: usize = 12;

/// The bracket around the modal β_cr, as factors on it.
const BRACKET: [f64; 2] = [0.8, 1.2];

/// Relative precision of the full-order β_cr.
const TOLERANCE: f64 = 1e-5;

/// Does the full-order system have a complex pair among its [`LOWEST`] eigenvalues at β
/// ([`super::march::is_complex`])?
fn has_complex(k: &Mat<f64>, ka: &Mat<f64>, m: &Mat<f64>, sigma: f64, beta: f64) -> Result<bool> {
    let n = k.nrows();
    let a = Mat::from_fn(n, n, |i, j| {
        k[(i, j)] + beta * ka[(i, j)] - sigma * m[(i, j)]
    });
    let x = a.partial_piv_lu().solve(m);
    let mut th = x
        .eigenvalues()
        .map_err(|e| Error::linalg("full-order flutter eigenproblem", e))?;
    th.sort_by(|p, q| q.norm().total_cmp(&p.norm()));
    let lam: Vec<_> = th.iter().take(LOWEST).map(|t| t.inv()).collect();
    let scale = super::march::complex_scale(&lam);
    Ok(lam.iter().any(|&z| super::march::is_complex(z, scale)))
}

/// β_cr of the full-order system, bracketed within [`BRACKET`] × `beta_modal` and refined
/// to [`TOLERANCE`].
pub(crate) fn full_order_beta(model: &Model, flow: &Flow, beta_modal: f64) -> Result<Option<f64>> {
    if model.dofs() > MAX_DOFS {
        return Err(Error::invalid(
            "full_order_check",
            model.dofs(),
            format!("used on models of at most {MAX_DOFS} DOFs"),
        ));
    }
    let k = model.stiffness().to_dense();
    let m = model.mass().to_dense();
    let ka = flow_stiffness(
        model.aero_operators(),
        flow.flow_angle_deg,
        flow.curvature_mach,
    )
    .to_dense();
    let sigma = crate::eigen::default_shift(model.stiffness(), model.mass());
    let (mut lo, mut hi) = (BRACKET[0] * beta_modal, BRACKET[1] * beta_modal);
    if has_complex(&k, &ka, &m, sigma, lo)? || !has_complex(&k, &ka, &m, sigma, hi)? {
        return Ok(None);
    }
    while hi - lo > TOLERANCE * hi {
        let mid = 0.5 * (lo + hi);
        if has_complex(&k, &ka, &m, sigma, mid)? {
            hi = mid
        } else {
            lo = mid
        }
    }
    Ok(Some(hi))
}
