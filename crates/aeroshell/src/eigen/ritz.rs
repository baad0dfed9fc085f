//! Rayleigh–Ritz on a trial basis B: M-orthonormalise it, then solve the small
//! symmetric problem Qᵀ K Q y = ω² y.
//!
//! The orthonormalisation is SVQB (Stathopoulos & Wu 2002) in the M inner product:
//! with the columns scaled to unit M-norm, G = Bᵀ M B = V Λ Vᵀ and Q = B V Λ^(−1/2),
//! dropping directions with λ < 10⁻¹² λ_max (dependent trial vectors). A second pass
//! with a fresh M Q and the Cholesky factor of Qᵀ M Q = L Lᵀ (the reduction
//! C = L⁻¹ Qᵀ K Q L⁻ᵀ) removes the O(ε κ) loss of orthogonality of the first. Working
//! in the M inner product keeps the projected problem well conditioned even though
//! the Hermite DOFs (values and derivatives) have very different scales.

use super::Modes;
use super::block::{cholesky_lower, gram, mul, sym_eigen, sym_eigen_qr};
use crate::error::{Error, Result};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatRef, Par};

/// The M-Gram matrix G = Bᵀ M B of a trial basis, its column scaling D = diag(G)^(−1/2)
/// (0 for a null column) and the eigenpairs (Λ, V) of D G D: the common start of
/// [`svqb`] and [`rayleigh_ritz_par`].
struct ScaledGram {
    g: Mat<f64>,
    d: Vec<f64>,
    lam: Vec<f64>,
    u: Mat<f64>,
}

fn scaled_gram(b: MatRef<'_, f64>, mb: MatRef<'_, f64>, par: Par) -> Result<ScaledGram> {
    let g = gram(b, mb, par);
    let p = g.nrows();
    let d: Vec<f64> = (0..p)
        .map(|j| {
            let x = g[(j, j)];
            if x.is_finite() && x > 0.0 {
                1.0 / x.sqrt()
            } else {
                0.0
            }
        })
        .collect();
    let gs = Mat::from_fn(p, p, |i, j| 0.5 * d[i] * d[j] * (g[(i, j)] + g[(j, i)]));
    let (lam, u) = sym_eigen(
        gs.as_ref(),
        Par::Seq,
        "M-orthonormalisation of a trial basis",
    )?;
    Ok(ScaledGram { g, d, lam, u })
}

/// M-orthonormal basis of span(B) by one SVQB pass: Q = B D V Λ^(−1/2), with `mb` =
/// M B. Returns Q and M Q (both n × rank).
pub(crate) fn svqb(
    b: MatRef<'_, f64>,
    mb: MatRef<'_, f64>,
    drop_below: f64,
    par: Par,
) -> Result<(Mat<f64>, Mat<f64>)> {
    let ScaledGram { d, lam, u, .. } = scaled_gram(b, mb, par)?;
    let p = d.len();
    let lmax = lam.iter().copied().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..p).filter(|&i| lam[i] > drop_below * lmax).collect();
    let w = Mat::from_fn(p, keep.len(), |i, c| {
        d[i] * u[(i, keep[c])] / lam[keep[c]].sqrt()
    });
    Ok((
        super::block::prod(b, w.as_ref(), par),
        super::block::prod(mb, w.as_ref(), par),
    ))
}

/// The lowest `count` Ritz pairs of (K, M) on the span of `basis`, given M B and
/// K B, with the tall products spread over `par`
/// (deterministically). For a well-conditioned basis (κ(B D) < 10³, D the column
/// scaling) the projection works on the small matrices only: with W = D V Λ^(−1/2),
/// Qᵀ M Q = Wᵀ G W and Qᵀ K Q = Wᵀ (Bᵀ K B) W, and Φ = B W y. An ill-conditioned
/// basis is orthonormalised explicitly, Q = B W, and K Q, M Q are recomputed
/// (`k_times`, `m_times`) so that the O(ε κ²) error of the small route cannot spoil
/// Φᵀ M Φ = I.
pub(crate) fn rayleigh_ritz_par(
    basis: Mat<f64>,
    mb: Mat<f64>,
    kb: Mat<f64>,
    k_times: impl Fn(&Mat<f64>) -> Mat<f64>,
    m_times: impl Fn(&Mat<f64>) -> Mat<f64>,
    count: usize,
    par: Par,
) -> Result<Modes> {
    let ScaledGram { g, d, lam, u } = scaled_gram(basis.as_ref(), mb.as_ref(), par)?;
    let p = d.len();
    let lmax = lam.iter().copied().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..p).filter(|&i| lam[i] > 1e-12 * lmax).collect();
    let k = keep.len();
    if k < count {
        return Err(Error::LinearAlgebra {
            context: "Rayleigh-Ritz".into(),
            message: format!(
                "the trial basis spans {k} independent directions, {count} pairs wanted"
            ),
        });
    }
    let w = Mat::from_fn(p, k, |i, c| d[i] * u[(i, keep[c])] / lam[keep[c]].sqrt());
    let well = lam[keep[0]] > 1e-6 * lmax;
    let sym = |a: Mat<f64>| Mat::from_fn(k, k, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let (mr, kr, q, w) = if well {
        drop(mb);
        let kg = gram(basis.as_ref(), kb.as_ref(), par);
        drop(kb);
        let mr = mul(mul(w.transpose(), g.as_ref()).as_ref(), w.as_ref());
        let kr = mul(mul(w.transpose(), kg.as_ref()).as_ref(), w.as_ref());
        (sym(mr), sym(kr), basis, w)
    } else {
        drop((mb, kb));
        let q = super::block::prod(basis.as_ref(), w.as_ref(), par);
        drop(basis);
        let mq = m_times(&q);
        let mr = gram(q.as_ref(), mq.as_ref(), par);
        drop(mq);
        let kq = k_times(&q);
        let kr = gram(q.as_ref(), kq.as_ref(), par);
        (sym(mr), sym(kr), q, Mat::<f64>::identity(k, k))
    };
    // Qᵀ M Q is I up to round-off; reducing by its Cholesky factor removes even that.
    let l = cholesky_lower(mr.as_ref(), Par::Seq, "Cholesky of the projected mass")?;
    let l = l.as_ref();
    let mut c = kr;
    solve_lower_triangular_in_place(l, c.as_mut(), Par::Seq);
    let mut c = c.transpose().to_owned();
    solve_lower_triangular_in_place(l, c.as_mut(), Par::Seq);
    let c = sym(c);
    let (lam, u) = sym_eigen_qr(c.as_ref(), Par::Seq, "Rayleigh-Ritz eigensolve")?;
    let mut y = u.subcols(0, count).to_owned();
    solve_upper_triangular_in_place(l.transpose(), y.as_mut(), Par::Seq);
    let y = mul(w.as_ref(), y.as_ref());
    Ok(Modes {
        omega2: lam[..count].to_vec(),
        vectors: super::block::prod(q.as_ref(), y.as_ref(), par),
    })
}
