//! Point supports: the fewest single in-plane DOFs whose removal takes out the rigid
//! in-plane motion that the edge conditions leave.
//!
//! Movable edges ([`crate::mesh::EdgeCondition::is_movable`]) hold w only, so a plate on
//! them can translate and turn in its plane, a cylindrical panel slide along and turn
//! about its axis, a strip of a shell of revolution slide along its axis. Those motions
//! are the zero-stiffness modes Z of K that carry no w. They are found numerically (the
//! lowest modes of K φ = ω² M φ), so every surface, strip and ring is treated alike and
//! only the motions the discrete model really has are removed; then value DOFs of u and
//! v are chosen greedily (largest rigid displacement first, each time in the part of
//! span(Z) the chosen ones do not yet hold) until Z is held: one DOF per rigid motion.
//! A rigid motion does no work against a self-equilibrated load and has no strain, so
//! such supports change neither a static state of balanced loads nor any buckling or
//! bending mode; they only make K definite.

use crate::assembly::{DofMap, spmm};
use crate::eigen::{EigenOptions, modes};
use crate::element::{FIELD_U, FIELD_V, NODE_DOFS};
use crate::error::Result;
use faer::Mat;
use faer::sparse::SparseColMat;
use nalgebra::{DMatrix, SymmetricEigen};

/// Lowest modes examined for rigid motion (a body in space has 6).
const PROBE: usize = 12;

/// |ω²| / max Kii/Mii below which a mode is rigid: the exact rigid motions come out at
/// round-off, ≈ 1e-17, while a near-rigid one that a curvature stiffens is a real mode
/// (the in-plane turn of a 10 × 10 cylindrical panel of R = 100 on S4 edges: 5.8e-10,
/// its first bending mode 3.2e-6) and keeps no point support.
const ZERO: f64 = 1e-12;

/// Share of a zero mode's M-norm on w below which it is an in-plane motion (as the
/// flutter basis's test of a legitimate zero mode).
const NO_W: f64 = 1e-6;

/// The rigid motions of K that carry no w, and how many zero modes carry w.
pub(crate) struct RigidMotions {
    /// The in-plane rigid motions, M-orthonormal, one per column.
    pub(crate) in_plane: Mat<f64>,
    /// Zero modes that carry w (an unconstrained structure).
    pub(crate) with_w: usize,
}

/// The zero modes of K (|ω²| below [`ZERO`] max Kii/Mii among the lowest [`PROBE`]),
/// split into the in-plane combinations and the rest.
pub(crate) fn rigid_motions(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    dofs: &DofMap,
) -> Result<RigidMotions> {
    let n = dofs.len();
    let (md, _) = modes(k, m, PROBE.min(n), &EigenOptions::default())?;
    let scale = diagonal_ratio(k, m);
    let zero: Vec<usize> = (0..md.len())
        .filter(|&j| md.omega2[j].abs() < ZERO * scale)
        .collect();
    let r = zero.len();
    if r == 0 {
        return Ok(RigidMotions {
            in_plane: Mat::zeros(n, 0),
            with_w: 0,
        });
    }
    let z = Mat::from_fn(n, r, |i, c| md.vectors[(i, zero[c])]);
    // G = Z_wᵀ M Z_w: the w share of each combination (Z is M-orthonormal).
    let mut is_w = vec![false; n];
    for (slot, g) in dofs.slots().iter().enumerate() {
        if let Some(g) = g {
            is_w[*g] = slot % NODE_DOFS >= 8;
        }
    }
    let zw = Mat::from_fn(n, r, |i, c| if is_w[i] { z[(i, c)] } else { 0.0 });
    let mzw = spmm(m, zw.as_ref());
    let g = DMatrix::from_fn(r, r, |a, b| {
        let s: f64 = (0..n).map(|i| zw[(i, a)] * mzw[(i, b)]).sum();
        let t: f64 = (0..n).map(|i| zw[(i, b)] * mzw[(i, a)]).sum();
        0.5 * (s + t)
    });
    let eig = SymmetricEigen::new(g);
    let keep: Vec<usize> = (0..r).filter(|&c| eig.eigenvalues[c] < NO_W).collect();
    let in_plane = Mat::from_fn(n, keep.len(), |i, c| {
        (0..r)
            .map(|a| z[(i, a)] * eig.eigenvectors[(a, keep[c])])
            .sum()
    });
    Ok(RigidMotions {
        in_plane,
        with_w: r - keep.len(),
    })
}

/// The node-local (node, slot) value DOFs of u and v that hold the in-plane rigid
/// motions `rigid` (one per motion): the greedy pivoted choice of rows of `rigid` among
/// those DOFs, ties to the lowest equation. A motion no such DOF holds is left.
pub(crate) fn point_supports(rigid: &Mat<f64>, dofs: &DofMap) -> Vec<(usize, usize)> {
    let candidates: Vec<(usize, usize, usize)> = dofs
        .slots()
        .iter()
        .enumerate()
        .filter(|(slot, _)| matches!(slot % NODE_DOFS, FIELD_U | FIELD_V))
        .filter_map(|(slot, g)| g.map(|g| (slot / NODE_DOFS, slot % NODE_DOFS, g)))
        .collect();
    pivot_rows(rigid, &candidates.iter().map(|c| c.2).collect::<Vec<_>>())
        .into_iter()
        .map(|i| (candidates[i].0, candidates[i].1))
        .collect()
}

/// Indices into `rows` (equations of `z`) chosen greedily so that z restricted to them
/// has full column rank: the largest remaining row first, then the next in the part of
/// the row space the chosen ones do not span. Stops when the rest are below 10⁻⁶ of the
/// largest row.
pub(crate) fn pivot_rows(z: &Mat<f64>, rows: &[usize]) -> Vec<usize> {
    let p = z.ncols();
    let mut r: Vec<Vec<f64>> = rows
        .iter()
        .map(|&i| (0..p).map(|c| z[(i, c)]).collect())
        .collect();
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let first = r.iter().map(|v| norm(v)).fold(0.0, f64::max);
    let mut chosen = Vec::new();
    for _ in 0..p {
        let norms: Vec<f64> = r.iter().map(|v| norm(v)).collect();
        let best = norms.iter().copied().fold(0.0, f64::max);
        if best.is_nan() || best <= 1e-6 * first {
            break;
        }
        let i = norms
            .iter()
            .position(|&x| x >= (1.0 - 1e-9) * best)
            .expect("a row reaches the maximum");
        let dir: Vec<f64> = r[i].iter().map(|x| x / norms[i]).collect();
        for v in r.iter_mut() {
            let d: f64 = v.iter().zip(&dir).map(|(a, b)| a * b).sum();
            for (a, b) in v.iter_mut().zip(&dir) {
                *a -= d * b;
            }
        }
        chosen.push(i);
    }
    chosen
}

/// max Kii / Mii over the DOFs with mass: the top of the mesh's spectrum, the scale of
/// the eigen-solver's zero-mode test.
fn diagonal_ratio(k: &SparseColMat<usize, f64>, m: &SparseColMat<usize, f64>) -> f64 {
    let diag = |a: &SparseColMat<usize, f64>, j: usize| {
        let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
        (cp[j]..cp[j + 1])
            .find(|&p| ri[p] == j)
            .map_or(0.0, |p| v[p])
    };
    (0..k.ncols())
        .filter_map(|j| {
            let mj = diag(m, j);
            (mj > 0.0).then(|| diag(k, j) / mj)
        })
        .fold(0.0, f64::max)
}

/// The equations kept when the in-plane rigid motions of K are held by point supports
/// (`true` = kept; all of them when K has none), and those motions. K with a zero mode
/// that carries w is an unconstrained structure ([`crate::Error::Unconstrained`]).
pub(crate) fn without_rigid_motion(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    dofs: &DofMap,
) -> Result<(Vec<bool>, Mat<f64>)> {
    let rigid = rigid_motions(k, m, dofs)?;
    if rigid.with_w > 0 {
        return Err(crate::Error::Unconstrained {
            count: rigid.with_w + rigid.in_plane.ncols(),
        });
    }
    let mut keep = vec![true; dofs.len()];
    for (node, slot) in point_supports(&rigid.in_plane, dofs) {
        if let Some(g) = dofs.global(node, slot) {
            keep[g] = false;
        }
    }
    Ok((keep, rigid.in_plane))
}
