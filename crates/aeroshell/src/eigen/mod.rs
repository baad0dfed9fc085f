//! The generalised symmetric eigenproblem K φ = ω² M φ for the lowest pairs.
//!
//! Two paths behind one entry point: dense (shift-invert reduction by the Cholesky
//! factor of K − σM, tridiagonalisation, inverse iteration) for small systems or many
//! modes, sparse shift-invert block Lanczos over a reused
//! sparse Cholesky factorization of K − σM for large ones. Either way the returned
//! modes are M-orthonormal Ritz vectors whose residuals are checked.

pub(crate) mod block;
mod buckling;
mod dense;
mod factor;
mod lanczos;
pub mod nonsymmetric;
mod ritz;
mod shift_invert;
mod tridiagonal;

pub(crate) use buckling::buckling_modes;
pub use factor::ShiftInvert;
pub(crate) use shift_invert::sparse_modes;

use crate::error::{Error, Result};
use faer::sparse::SparseColMat;
use faer::{Mat, Par};

/// Which algorithm solves the eigenproblem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EigenMethod {
    /// Dense up to [`EigenOptions::dense_limit`] equations, and above it (up to 1200)
    /// when many modes are wanted (count ≥ n² / 3500: 43 modes of 388 DOFs, 143 of
    /// 708, 272 of 976, see [`EigenOptions::dense_limit`]); sparse otherwise.
    #[default]
    Auto,
    /// Dense shift-invert reduction, tridiagonalisation, inverse iteration for the
    /// wanted vectors.
    Dense,
    /// Sparse shift-invert block Lanczos.
    Sparse,
}

/// Knobs of the eigen-solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EigenOptions {
    /// Algorithm.
    pub method: EigenMethod,
    /// Largest system always solved densely by `Auto` (default 250: the dense solve
    /// wins there for any count); larger ones go dense when count ≥ n² / 3500.
    pub dense_limit: usize,
    /// Largest accepted relative residual ‖Kφ − ω²Mφ‖ / ‖Kφ‖.
    pub residual_tolerance: f64,
    /// Parallelism of factorizations and products.
    pub par: Par,
}

impl Default for EigenOptions {
    fn default() -> Self {
        Self {
            method: EigenMethod::Auto,
            dense_limit: 250,
            residual_tolerance: 1e-5,
            par: Par::Seq,
        }
    }
}

/// Natural modes: ω² ascending and M-orthonormal vectors (one per column).
#[derive(Debug, Clone)]
pub struct Modes {
    /// ω² of each mode, ascending.
    pub omega2: Vec<f64>,
    /// Mode shapes, ndof × count, Φᵀ M Φ = I.
    pub vectors: Mat<f64>,
}

impl Modes {
    /// Circular frequencies ω (negative round-off in ω² clipped to 0).
    pub fn frequencies(&self) -> Vec<f64> {
        self.omega2.iter().map(|&w| w.max(0.0).sqrt()).collect()
    }
    /// Number of modes.
    pub fn len(&self) -> usize {
        self.omega2.len()
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.omega2.is_empty()
    }
}

/// What the eigen-solve did.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EigenInfo {
    /// The path taken.
    pub method: EigenMethod,
    /// Equations.
    pub dofs: usize,
    /// Relative residual of each returned pair.
    pub residuals: Vec<f64>,
    /// Largest of them.
    pub max_residual: f64,
    /// Shift σ of the factorization K − σM.
    pub shift: f64,
    /// Krylov pairs converged (sparse path) or pairs computed (dense).
    pub converged: usize,
}

/// The lowest `count` eigenpairs of K φ = ω² M φ.
pub fn modes(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    opts: &EigenOptions,
) -> Result<(Modes, EigenInfo)> {
    let n = k.nrows();
    if n == 0 {
        return Err(Error::invalid(
            "model",
            "no free DOFs",
            "left with at least one free DOF by the boundary conditions",
        ));
    }
    if count == 0 || count > n {
        return Err(Error::invalid(
            "modes.count",
            count,
            format!("in 1..={n} (the number of free DOFs)"),
        ));
    }
    let mut method = match opts.method {
        EigenMethod::Auto if auto_dense(n, count, opts.dense_limit) => EigenMethod::Dense,
        EigenMethod::Auto => EigenMethod::Sparse,
        m => m,
    };
    // Jacobi scaling D = diag(K)^(-1/2) (diag(M) where K vanishes) puts value and
    // derivative DOFs on one scale: K̃ = DKD, M̃ = DMD, φ = D φ̃. Without it the
    // Euclidean orthogonalisations and the solves lose digits.
    let d = jacobi_scaling(k, m);
    let (ks, ms) = (scaled(k, &d), scaled(m, &d));
    let (mut modes, mut shift, mut converged) = match method {
        EigenMethod::Sparse => match sparse_modes(&ks, &ms, count, opts.par) {
            Ok((modes, conv, shift)) => (modes, shift, conv),
            // e.g. a Krylov space exhausted before `count` pairs: dense instead
            Err(_) if opts.method == EigenMethod::Auto && n <= DENSE_FALLBACK => {
                method = EigenMethod::Dense;
                let (modes, shift) = dense_sparse(&ks, &ms, count, opts.par)?;
                (modes, shift, count)
            }
            Err(e) => return Err(e),
        },
        _ => {
            let (modes, shift) = dense_sparse(&ks, &ms, count, opts.par)?;
            (modes, shift, count)
        }
    };
    for j in 0..count {
        for i in 0..n {
            modes.vectors[(i, j)] *= d[i];
        }
    }
    let mut residuals = residuals(k, m, &modes, opts.par);
    let mut max_residual = residuals.iter().copied().fold(0.0, f64::max);
    // A path that missed its residual check gets a second chance: the Lanczos with
    // 16 guard pairs (its top wanted pairs then converge further); under `Auto` the
    // other path too — the dense solve for a sparse miss (affordable up to
    // DENSE_FALLBACK DOFs), the Lanczos for a dense miss. The best result is kept.
    let mut tries: Vec<EigenMethod> = Vec::new();
    if method == EigenMethod::Sparse {
        tries.push(EigenMethod::Sparse);
    }
    if opts.method == EigenMethod::Auto {
        match method {
            EigenMethod::Sparse if n <= DENSE_FALLBACK => tries.push(EigenMethod::Dense),
            EigenMethod::Dense => tries.push(EigenMethod::Sparse),
            _ => {}
        }
    }
    for other in tries {
        if !(max_residual.is_nan() || max_residual > opts.residual_tolerance) {
            break;
        }
        let alt = match other {
            EigenMethod::Dense => {
                dense_sparse(&ks, &ms, count, opts.par).map(|(m, s)| (m, s, count))
            }
            _ => shift_invert::sparse_modes_guarded(&ks, &ms, count, opts.par, 16)
                .map(|(m, c, s)| (m, s, c)),
        };
        if let Ok((mut alt, alt_shift, alt_conv)) = alt {
            for j in 0..count {
                for i in 0..n {
                    alt.vectors[(i, j)] *= d[i];
                }
            }
            let alt_res = self::residuals(k, m, &alt, opts.par);
            let alt_max = alt_res.iter().copied().fold(0.0, f64::max);
            if alt_max < max_residual || max_residual.is_nan() {
                modes = alt;
                residuals = alt_res;
                max_residual = alt_max;
                method = other;
                shift = alt_shift;
                converged = alt_conv;
            }
        }
    }
    if max_residual.is_nan() || max_residual > opts.residual_tolerance {
        return Err(Error::EigenNotConverged {
            requested: count,
            converged: residuals
                .iter()
                .filter(|&&r| r <= opts.residual_tolerance)
                .count(),
            residual: max_residual,
        });
    }
    Ok((
        modes,
        EigenInfo {
            method,
            dofs: n,
            residuals,
            max_residual,
            shift,
            converged,
        },
    ))
}

/// The lowest `count` eigenpairs of K φ = ω² M φ, extending `prior`, the lowest
/// `prior.len()` < `count` pairs of the same problem (accurate, residuals ≈ 1e-10,
/// M-orthonormal: an earlier result of [`modes`]).
///
/// On the sparse path the prior vectors, mapped into the Jacobi-scaled space
/// (φ̃ = D⁻¹ φ; M̃-orthonormality is kept), are deflated from the Lanczos operator
/// like zero modes and joined into the final Rayleigh–Ritz, so only the
/// `count − prior.len()` new pairs converge (the Lanczos basis is that of the new
/// pairs plus a tail of ≈ 230–280 vectors that does not shrink with them: extending
/// pays where many pairs are kept, 120 → 240, more than for a small prior). The
/// `strip/extend120to240` bench of `benches/benches/eigen.rs` measures it against
/// `strip/fresh240`. The result passes the same residual check;
/// when it misses (or fails) the fresh [`modes`] solve, with its retries, runs
/// instead. Other paths (dense, or a prior not smaller than `count`) are [`modes`].
pub(crate) fn modes_extending(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    opts: &EigenOptions,
    prior: &Modes,
) -> Result<(Modes, EigenInfo)> {
    let n = k.nrows();
    let sparse = match opts.method {
        EigenMethod::Auto => !auto_dense(n, count, opts.dense_limit),
        m => m == EigenMethod::Sparse,
    };
    let p = prior.len();
    if !sparse || p == 0 || p >= count || count > n || prior.vectors.nrows() != n {
        return modes(k, m, count, opts);
    }
    let d = jacobi_scaling(k, m);
    let (ks, ms) = (scaled(k, &d), scaled(m, &d));
    let z = Mat::from_fn(n, p, |i, j| prior.vectors[(i, j)] / d[i]);
    let ext = shift_invert::sparse_modes_extending(
        &ks,
        &ms,
        count,
        opts.par,
        4,
        z.as_ref(),
        &prior.omega2,
    );
    if let Ok((mut modes, converged, shift)) = ext {
        for j in 0..count {
            for i in 0..n {
                modes.vectors[(i, j)] *= d[i];
            }
        }
        let residuals = residuals(k, m, &modes, opts.par);
        let max_residual = residuals.iter().copied().fold(0.0, f64::max);
        if max_residual <= opts.residual_tolerance {
            return Ok((
                modes,
                EigenInfo {
                    method: EigenMethod::Sparse,
                    dofs: n,
                    residuals,
                    max_residual,
                    shift,
                    converged,
                },
            ));
        }
    }
    modes(k, m, count, opts)
}

/// The `Auto` rule: dense for n ≤ `dense_limit`, and for larger n up to
/// [`DENSE_AUTO_MAX`] when count ≥ n² / [`DENSE_COUNT_DIVISOR`].
///
/// The dense solve costs ≈ n³ whatever the count (the tridiagonalisation of C
/// dominates), the Lanczos grows with the count (basis ≈ 2–4 × count, full
/// reorthogonalisation). The single-core crossovers lie near 27 modes of a 6 × 6 plate
/// (388 DOFs), 120 of an 8 × 8 plate (708 DOFs) and beyond 240 of a 20 × 4 cylinder
/// strip (976 DOFs, whose zero-frequency mode costs the dense path a second
/// factorization); count = n² / 3500 (43, 143, 272 modes) stays on the safe side of
/// all three, and up to 250 DOFs the dense path wins at every count.
pub(crate) fn auto_dense(n: usize, count: usize, dense_limit: usize) -> bool {
    n <= dense_limit || (n <= DENSE_AUTO_MAX && count * DENSE_COUNT_DIVISOR >= n * n)
}

/// See [`auto_dense`].
const DENSE_COUNT_DIVISOR: usize = 3500;
/// Largest system `Auto` solves densely for many modes (the crossovers are known up to
/// 976 DOFs).
const DENSE_AUTO_MAX: usize = 1200;

/// [`dense::dense_modes_with`] of sparse K, M at the default σ (products with the sparse
/// matrices); returns the modes and the σ finally used.
fn dense_sparse(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
) -> Result<(Modes, f64)> {
    dense::dense_modes_with(
        k.to_dense().as_ref(),
        m.to_dense().as_ref(),
        count,
        default_shift(k, m),
        par,
        |x| block::sym_times(k, x.as_ref(), par),
        |x| block::sym_times(m, x.as_ref(), par),
    )
}

/// σ = −10⁻¹⁰ · max(Kii / Mii): small against any physical ω², yet enough to make
/// K − σM definite when K has legitimate zero modes.
pub(crate) fn default_shift(k: &SparseColMat<usize, f64>, m: &SparseColMat<usize, f64>) -> f64 {
    let (dk, dm) = (diagonal(k), diagonal(m));
    -1e-10
        * dk.iter()
            .zip(&dm)
            .filter(|(_, b)| **b > 0.0)
            .map(|(a, b)| a / b)
            .fold(0.0, f64::max)
}

/// D_ii = 1/√K_ii, or 1/√M_ii where K_ii = 0.
fn jacobi_scaling(k: &SparseColMat<usize, f64>, m: &SparseColMat<usize, f64>) -> Vec<f64> {
    let (dk, dm) = (diagonal(k), diagonal(m));
    dk.iter()
        .zip(&dm)
        .map(|(&a, &b)| {
            if a > 0.0 {
                1.0 / a.sqrt()
            } else if b > 0.0 {
                1.0 / b.sqrt()
            } else {
                1.0
            }
        })
        .collect()
}

/// D A D.
fn scaled(a: &SparseColMat<usize, f64>, d: &[f64]) -> SparseColMat<usize, f64> {
    let mut out = a.clone();
    let cp = a.symbolic().col_ptr().to_vec();
    let ri = a.symbolic().row_idx().to_vec();
    let v = out.val_mut();
    for j in 0..cp.len() - 1 {
        for p in cp[j]..cp[j + 1] {
            v[p] *= d[ri[p]] * d[j];
        }
    }
    out
}

/// The diagonal of a sparse matrix.
fn diagonal(a: &SparseColMat<usize, f64>) -> Vec<f64> {
    let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    (0..a.ncols())
        .map(|j| {
            (cp[j]..cp[j + 1])
                .find(|&p| ri[p] == j)
                .map_or(0.0, |p| v[p])
        })
        .collect()
}

/// Largest system re-solved densely when the sparse path misses its residual check.
const DENSE_FALLBACK: usize = 4000;

/// ‖Kφ − ω²Mφ‖ / max(‖Kφ‖, ω²‖Mφ‖) for each pair; zero modes are measured against
/// ‖Mφ‖·max ω² and 10⁻⁸ max |Kii| ‖φ‖.
fn residuals(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    modes: &Modes,
    par: Par,
) -> Vec<f64> {
    let (kp, mp) = block::sym_times_pair(k, m, modes.vectors.as_ref(), par);
    let wmax = modes.omega2.iter().copied().fold(0.0, f64::max);
    // Zero modes have Kφ ≈ 0: measure them against the stiffness scale max |Kii| ‖φ‖.
    let kscale = diagonal(k).iter().fold(0.0f64, |a, b| a.max(b.abs()));
    (0..modes.len())
        .map(|j| {
            let w2 = modes.omega2[j];
            let (mut r, mut kn, mut mn) = (0.0, 0.0, 0.0);
            for i in 0..kp.nrows() {
                let d = kp[(i, j)] - w2 * mp[(i, j)];
                r += d * d;
                kn += kp[(i, j)] * kp[(i, j)];
                mn += mp[(i, j)] * mp[(i, j)];
            }
            let pn: f64 = modes
                .vectors
                .col(j)
                .iter()
                .map(|x| x * x)
                .sum::<f64>()
                .sqrt();
            let scale = kn
                .sqrt()
                .max(w2.abs() * mn.sqrt())
                .max(1e-3 * wmax * mn.sqrt())
                .max(1e-8 * kscale * pn);
            if scale > 0.0 { r.sqrt() / scale } else { 0.0 }
        })
        .collect()
}
