//! The linear buckling problem (K + μ K_G) φ = 0: the lowest positive load factors μ.
//!
//! K is definite (the structure constrained), K_G indefinite (compression in one place,
//! tension in another) and singular (it acts on w only). So the pencil is solved as
//! K_G φ = ν K φ in the K inner product, ν = −1/μ: the buckling factors are the most
//! negative ν.
//!
//! - Dense (up to [`EigenOptions::dense_limit`] DOFs): K = L Lᵀ, C = L⁻¹ (−K_G) L⁻ᵀ,
//!   the largest eigenvalues θ = 1/μ of C (tridiagonalisation, inverse iteration for
//!   the wanted vectors only), φ = L⁻ᵀ y. They are the largest of C, so they come out
//!   with full accuracy relative to ‖C‖.
//! - Sparse: the block shift-invert Lanczos of the natural modes on (K_G − σK)⁻¹ K in
//!   the K inner product, with σ = −1/μ_s: K_G − σK = (K + μ_s K_G)/μ_s is definite
//!   exactly when μ_s lies below the first buckling factor, and S φ = θ φ with
//!   θ = 1/(ν − σ) = μ μ_s/(μ − μ_s), largest for the μ just above μ_s. μ_s starts at 1
//!   (the load as given) and is divided by 4 until the factorization succeeds; when the
//!   first pass finds μ₁ above 2 μ_s (θ then crowds near μ_s, the value of K_G's null
//!   space), a second pass at μ_s = 0.8 μ₁ separates the wanted θ (θ₁ = 4 μ₁, the null
//!   space at 0.8 μ₁). A Rayleigh–Ritz projection of (K_G, K) on the Lanczos vectors
//!   gives the final pairs.
//!
//! Both work on the Jacobi-scaled pencil (D = diag(K)^(−1/2)). Residuals
//! ‖(K + μ K_G) φ‖ / ‖K φ‖ are checked against [`EigenOptions::residual_tolerance`]; a
//! sparse result that misses it is solved again densely up to 4000 DOFs.

use super::block::{cholesky_lower, sym_times};
use super::dense::TopEigen;
use super::factor::ShiftInvert;
use super::lanczos::{Operator, block_lanczos, pseudo_random};
use super::ritz::rayleigh_ritz_par;
use super::{EigenMethod, EigenOptions, diagonal, scaled};
use crate::error::{Error, Result};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::sparse::SparseColMat;
use faer::{Mat, Par};

/// The lowest buckling factors and their modes.
#[derive(Debug, Clone)]
pub(crate) struct BucklingModes {
    /// μ ascending (positive only: the loads as given, scaled by μ, buckle the structure).
    pub(crate) factors: Vec<f64>,
    /// Buckling modes, one per column, K-normalised (φᵀ K φ = 1).
    pub(crate) vectors: Mat<f64>,
    /// ‖(K + μ K_G) φ‖ / ‖K φ‖ of each pair.
    pub(crate) residuals: Vec<f64>,
    /// The path that gave them.
    pub(crate) method: EigenMethod,
}

/// Largest system re-solved densely when the sparse path misses its residual check.
const DENSE_FALLBACK: usize = 4000;

/// Relative Krylov residual of a converged Lanczos pair (that of the natural modes).
const KRYLOV_TOL: f64 = 1e-10;

/// The lowest `count` positive buckling factors μ of (K + μ K_G) φ = 0, K symmetric
/// positive definite and K_G symmetric on K's pattern. Fewer are returned when fewer
/// are positive; an error names the prestress when none is (no compression anywhere).
pub(crate) fn buckling_modes(
    k: &SparseColMat<usize, f64>,
    kg: &SparseColMat<usize, f64>,
    count: usize,
    opts: &EigenOptions,
) -> Result<BucklingModes> {
    let n = k.nrows();
    if count == 0 || count > n {
        return Err(Error::invalid(
            "buckling.count",
            count,
            format!("in 1..={n} (the number of free DOFs)"),
        ));
    }
    let dk = diagonal(k);
    if let Some(j) = dk.iter().position(|&x| x.is_nan() || x <= 0.0) {
        return Err(Error::linalg(
            "buckling: K must be positive definite",
            format!("diagonal entry {j} is {}", dk[j]),
        ));
    }
    let d: Vec<f64> = dk.iter().map(|x| 1.0 / x.sqrt()).collect();
    let (ks, gs) = (scaled(k, &d), scaled(kg, &d));
    let dense = match opts.method {
        EigenMethod::Auto => n <= opts.dense_limit,
        m => m == EigenMethod::Dense,
    };
    let mut out = if dense {
        dense_buckling(&ks, &gs, count, opts.par)?
    } else {
        match sparse_buckling(&ks, &gs, count, opts.par) {
            Ok(out) => out,
            Err(_) if opts.method == EigenMethod::Auto && n <= DENSE_FALLBACK => {
                dense_buckling(&ks, &gs, count, opts.par)?
            }
            Err(e) => return Err(e),
        }
    };
    out.residuals = residuals(&ks, &gs, &out, opts.par);
    let worst = largest(&out.residuals);
    if !dense
        && opts.method == EigenMethod::Auto
        && n <= DENSE_FALLBACK
        && (worst.is_nan() || worst > opts.residual_tolerance)
    {
        let mut alt = dense_buckling(&ks, &gs, count, opts.par)?;
        alt.residuals = residuals(&ks, &gs, &alt, opts.par);
        out = alt;
    }
    if out.factors.is_empty() {
        return Err(no_compression());
    }
    let worst = largest(&out.residuals);
    if worst.is_nan() || worst > opts.residual_tolerance {
        return Err(Error::EigenNotConverged {
            requested: count,
            converged: out
                .residuals
                .iter()
                .filter(|&&r| r <= opts.residual_tolerance)
                .count(),
            residual: worst,
        });
    }
    for j in 0..out.factors.len() {
        for i in 0..n {
            out.vectors[(i, j)] *= d[i];
        }
    }
    Ok(out)
}

/// The error of a pencil with no positive buckling factor.
fn no_compression() -> Error {
    Error::invalid(
        "prestress",
        "a state without compression",
        "a state that compresses the structure somewhere (this one has no positive buckling factor)",
    )
}

/// Dense path on the scaled pencil.
fn dense_buckling(
    ks: &SparseColMat<usize, f64>,
    gs: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
) -> Result<BucklingModes> {
    let n = ks.nrows();
    let kd = ks.to_dense();
    let l = cholesky_lower(
        kd.as_ref(),
        par,
        "dense Cholesky of K in the buckling problem (is the structure constrained?)",
    )?;
    drop(kd);
    let mut c = gs.to_dense();
    c *= -1.0;
    solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), par);
    let mut c = c.transpose().to_owned();
    solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), par);
    let scale = (0..n)
        .map(|j| (0..n).map(|i| c[(i, j)] * c[(i, j)]).sum::<f64>())
        .sum::<f64>()
        .sqrt();
    let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let top = TopEigen::new(c, count)?;
    let theta = top.values().to_vec();
    let positive = theta.iter().take_while(|&&t| t > 1e-12 * scale).count();
    if positive == 0 {
        return Err(no_compression());
    }
    let mut y = top.vectors(top.of_t(0..positive), par);
    solve_upper_triangular_in_place(l.as_ref().transpose(), y.as_mut(), par);
    Ok(BucklingModes {
        factors: theta[..positive].iter().map(|t| 1.0 / t).collect(),
        vectors: y,
        residuals: Vec::new(),
        method: EigenMethod::Dense,
    })
}

/// Sparse path on the scaled pencil (see the module notes).
fn sparse_buckling(
    ks: &SparseColMat<usize, f64>,
    gs: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
) -> Result<BucklingModes> {
    // A factorization of K_G + K/μ_s, i.e. μ_s below the first buckling factor.
    let factor = |mu: f64| ShiftInvert::new(gs, ks, Some(-1.0 / mu), par);
    let mut mu_s = 1.0;
    let si = loop {
        match factor(mu_s) {
            Ok(si) => break si,
            Err(_) if mu_s > 1e-30 => mu_s *= 0.25,
            Err(e) => return Err(e),
        }
    };
    let mut pass = lanczos_pass(&si, ks, gs, count, par)?;
    let first = pass.factors.first().copied().ok_or_else(no_compression)?;
    if first > 2.0 * mu_s {
        // Move the shift up under μ₁ (known to ≈ 1e-6 here); back off towards the last
        // definite shift if it is not definite after all.
        let mut target = 0.8 * first;
        for _ in 0..8 {
            if let Ok(moved) = factor(target) {
                pass = lanczos_pass(&moved, ks, gs, count, par)?;
                break;
            }
            target = 0.5 * (target + mu_s);
        }
    }
    Ok(pass)
}

/// One Lanczos run on (K_G − σK)⁻¹ K (σ = `si`'s shift) for `count` + 4 pairs and the
/// Rayleigh–Ritz of (K_G, K) on its vectors; the positive buckling factors among the
/// lowest `count` ν = −1/μ.
fn lanczos_pass(
    si: &ShiftInvert,
    ks: &SparseColMat<usize, f64>,
    gs: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
) -> Result<BucklingModes> {
    let n = ks.nrows();
    let nev = (count + 4).min(n);
    let b = 8.min(n);
    let empty = Mat::<f64>::zeros(n, 0);
    let op = Operator {
        si,
        m: ks,
        z: empty.as_ref(),
        mz: empty.as_ref(),
        par,
    };
    let start = pseudo_random(n, b, 101);
    let out = block_lanczos(&op, start, nev, count.min(nev), KRYLOV_TOL, 4 * nev + 8 * b)?;
    let gx = sym_times(gs, out.vectors.as_ref(), par);
    let want = count.min(out.vectors.ncols());
    let ritz = rayleigh_ritz_par(
        out.vectors,
        out.m_vectors,
        gx,
        |v| sym_times(gs, v.as_ref(), par),
        |v| sym_times(ks, v.as_ref(), par),
        want,
        par,
    )?;
    // ν = −1/μ ascending: the negative ones are the buckling factors, lowest μ first.
    let scale = ritz.omega2.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let positive = ritz
        .omega2
        .iter()
        .take_while(|&&nu| nu < -1e-12 * scale)
        .count();
    Ok(BucklingModes {
        factors: ritz.omega2[..positive].iter().map(|nu| -1.0 / nu).collect(),
        vectors: ritz.vectors.subcols(0, positive).to_owned(),
        residuals: Vec::new(),
        method: EigenMethod::Sparse,
    })
}

/// The largest residual, NaN when one is.
fn largest(r: &[f64]) -> f64 {
    r.iter().fold(0.0, |m: f64, &x| {
        if m.is_nan() || x.is_nan() {
            f64::NAN
        } else {
            m.max(x)
        }
    })
}

/// ‖(K + μ K_G) φ‖ / ‖K φ‖ per pair (scaled pencil).
fn residuals(
    ks: &SparseColMat<usize, f64>,
    gs: &SparseColMat<usize, f64>,
    out: &BucklingModes,
    par: Par,
) -> Vec<f64> {
    let kx = sym_times(ks, out.vectors.as_ref(), par);
    let gx = sym_times(gs, out.vectors.as_ref(), par);
    (0..out.factors.len())
        .map(|j| {
            let mu = out.factors[j];
            let (mut r, mut kn) = (0.0, 0.0);
            for i in 0..kx.nrows() {
                let d = kx[(i, j)] + mu * gx[(i, j)];
                r += d * d;
                kn += kx[(i, j)] * kx[(i, j)];
            }
            if kn > 0.0 {
                (r / kn).sqrt()
            } else {
                f64::INFINITY
            }
        })
        .collect()
}
