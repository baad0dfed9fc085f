//! Sparse path: block Lanczos on the operator (K − σM)⁻¹ M.
//!
//! σ < 0 makes K − σM positive definite even when K has legitimate zero modes, so a
//! sparse Cholesky serves; its symbolic analysis is built once. The eigenvalues θ of
//! the operator give ω² = σ + 1/θ. The Krylov vectors are then refined by a
//! Rayleigh–Ritz projection on (K, M), which also M-orthonormalises clusters of
//! repeated frequencies.

use super::Modes;
use super::block::{add_prod, gram, solve_block, sym_times, sym_times_pair};
use super::factor::ShiftInvert;
use super::lanczos::{Operator, block_lanczos, pseudo_random};
use super::ritz::{rayleigh_ritz_par, svqb};
use crate::error::Result;
use faer::matrix_free::LinOp;
use faer::sparse::SparseColMat;
use faer::{Mat, MatRef, Par};

/// Block size of the Lanczos and of the zero-mode probe for `count` wanted pairs of
/// an n-DOF problem: large problems take 16 (two solve groups, one per core, and a
/// solve per column ≈ 6× cheaper than single right-hand sides); small ones 8 for up to
/// 24 pairs (faster than 12–16 there), count / 2 up to 16 beyond (smaller blocks there
/// cost margin on the residuals of the top pairs).
fn block_size(count: usize, n: usize) -> usize {
    if n > 20_000 {
        16
    } else if count <= 24 {
        8
    } else {
        (count / 2).clamp(8, 16)
    }
}

/// Relative Krylov residual ‖S x − θ x‖_M / θ at which a Lanczos pair has converged
/// (after the sharpening step the residuals of `modes` come out ≈ 1e-11…1e-7).
const KRYLOV_TOL: f64 = 1e-10;

/// Zero-frequency modes (|ω²| < 100 |σ|) found by 2 steps of block inverse iteration
/// on b vectors and Rayleigh–Ritz (4 steps when zero modes show up; b doubles while
/// all b Ritz values are zero), an estimate of the lowest non-zero ω², and the
/// probe's non-zero Ritz vectors (a good start block for the Lanczos). Each step is
/// Y = (K − σM)⁻¹ (M X) and an M-orthonormalisation (SVQB); K Y = M X + σ M Y comes
/// for free, so the Rayleigh–Ritz needs no product with K.
fn zero_modes(
    si: &ShiftInvert,
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    b0: usize,
    par: Par,
) -> Result<(Mat<f64>, f64, Mat<f64>)> {
    let n = si.nrows();
    let mut b = b0.max(8).min(n);
    loop {
        let x = pseudo_random(n, b, 0);
        let mut mx = sym_times(m, x.as_ref(), par);
        let (mut y, mut my) = (x, Mat::<f64>::zeros(0, 0));
        let (mut done, mut steps) = (0, 2);
        loop {
            while done < steps {
                if done > 0 {
                    (_, mx) = svqb(y.as_ref(), my.as_ref(), 1e-13, par)?;
                }
                y = mx.clone();
                solve_block(si, y.as_mut(), par);
                my = sym_times(m, y.as_ref(), par);
                done += 1;
            }
            let mut ky = mx.clone();
            ky += si.shift() * &my;
            let cols = y.ncols();
            let probe = rayleigh_ritz_par(
                y.clone(),
                my.clone(),
                ky,
                |v| sym_times(k, v.as_ref(), par),
                |v| sym_times(m, v.as_ref(), par),
                cols,
                par,
            )?;
            let nz = probe
                .omega2
                .iter()
                .filter(|w| w.abs() < 100.0 * si.shift().abs())
                .count();
            if nz > 0 && steps == 2 {
                // zero modes present: two more steps make them accurate enough to
                // deflate (each step shrinks their error by ≥ ω²_low / |σ|)
                steps = 4;
                continue;
            }
            if nz < cols || b == n {
                let lowest = probe.omega2.get(nz).copied().unwrap_or(f64::INFINITY);
                return Ok((
                    probe.vectors.subcols(0, nz).to_owned(),
                    lowest,
                    probe.vectors.subcols(nz, cols - nz).to_owned(),
                ));
            }
            break;
        }
        b = (2 * b).min(n);
    }
}

/// The lowest `count` pairs by block shift-invert Lanczos, then Rayleigh–Ritz on (K, M).
///
/// A probe by block inverse iteration finds zero modes and the lowest non-zero ω²
/// first. When zero modes exist and the default σ is tiny beside that ω² (K − σM is
/// then nearly singular and the solves lose digits), K − σM is refactored at
/// σ = −ω²_low / 10. Zero modes are deflated from the operator. The converged Ritz
/// vectors X are sharpened by one more application, Y = S X (S x = θ x + r becomes
/// S² x = θ S x + S r: the residual loses its stiff components), and Rayleigh–Ritz
/// on span(Z, Y) with (K, M) gives the final pairs. Returns the modes, the number of
/// pairs that met the Krylov tolerance, and σ.
pub(crate) fn sparse_modes(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
) -> Result<(Modes, usize, f64)> {
    sparse_modes_guarded(k, m, count, par, 4)
}

/// With `nz` zero modes and the default σ tiny beside the lowest non-zero ω² (K − σM is
/// then nearly singular and the solves lose digits), refactors K − σM at σ = −ω²_low / 10.
fn move_shift_off_zero_modes(
    si: &mut ShiftInvert,
    k: &SparseColMat<usize, f64>,
    nz: usize,
    lowest: f64,
    par: Par,
) -> Result<()> {
    if nz > 0 && lowest.is_finite() && si.shift().abs() < 1e-3 * lowest {
        si.refactor(k, -0.1 * lowest, par)?;
    }
    Ok(())
}

/// [`sparse_modes`] converging `guard` pairs beyond the wanted ones (more guard pairs
/// sharpen the top wanted pairs: the retry of [`super::modes`] when a pair missed
/// the residual check).
pub(crate) fn sparse_modes_guarded(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
    guard: usize,
) -> Result<(Modes, usize, f64)> {
    let mut si = ShiftInvert::new(k, m, None, par)?;
    let n = si.nrows();
    let b = block_size(count, n).min(n);
    let (z, lowest, probe) = zero_modes(&si, k, m, b, par)?;
    move_shift_off_zero_modes(&mut si, k, z.ncols(), lowest, par)?;
    deflated_modes(&si, k, m, z, Known::ZeroModes, probe, count, par, guard, b)
}

/// The lowest `count` pairs of a problem whose `prior` lowest pairs (vectors M-
/// orthonormal in the scaled space, ω² ascending, residuals ≈ 1e-10) are known: they
/// are deflated from the Lanczos operator as zero modes are, so that only the
/// `count − prior` new pairs converge, and kept as they are beside the Rayleigh–Ritz
/// pairs of the new block (see [`deflated_modes`]). The
/// probe of [`sparse_modes_guarded`] is skipped: the prior pairs say whether zero
/// modes exist and where the lowest non-zero ω² lies (the shift follows the same
/// rule). The Lanczos starts from a pseudo-random block.
pub(crate) fn sparse_modes_extending(
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    count: usize,
    par: Par,
    guard: usize,
    prior: MatRef<'_, f64>,
    prior_omega2: &[f64],
) -> Result<(Modes, usize, f64)> {
    let mut si = ShiftInvert::new(k, m, None, par)?;
    let n = si.nrows();
    let b = block_size(count, n).min(n);
    let nz = prior_omega2
        .iter()
        .filter(|w| w.abs() < 100.0 * si.shift().abs())
        .count();
    let lowest = prior_omega2.get(nz).copied().unwrap_or(f64::INFINITY);
    move_shift_off_zero_modes(&mut si, k, nz, lowest, par)?;
    let probe = Mat::<f64>::zeros(n, 0);
    let known = Known::Pairs(prior_omega2);
    deflated_modes(
        &si,
        k,
        m,
        prior.to_owned(),
        known,
        probe,
        count,
        par,
        guard,
        b,
    )
}

/// The pairs (Z, ω²_Z) and `new` in one set, ω² ascending (stable: equal ω² keep Z
/// first).
fn merge(z: Mat<f64>, omega2: &[f64], new: Modes) -> Modes {
    let nz = z.ncols();
    let all: Vec<f64> = omega2[..nz].iter().chain(&new.omega2).copied().collect();
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by(|&a, &b| all[a].total_cmp(&all[b]));
    let vectors = Mat::from_fn(z.nrows(), all.len(), |i, c| match order[c] {
        j if j < nz => z[(i, j)],
        j => new.vectors[(i, j - nz)],
    });
    Modes {
        omega2: order.iter().map(|&j| all[j]).collect(),
        vectors,
    }
}

/// What the deflated vectors Z of [`deflated_modes`] are.
enum Known<'a> {
    /// Zero modes from the probe's few inverse-iteration steps: they join the final
    /// Rayleigh–Ritz, which sharpens them.
    ZeroModes,
    /// Converged pairs with these ω² (a prior basis, residuals ≤ 1e-8): kept as they
    /// are.
    Pairs(&'a [f64]),
}

/// Block Lanczos on the operator with the known pairs Z deflated, sharpening, and
/// Rayleigh–Ritz: the common end of [`sparse_modes_guarded`] (Z = the zero modes,
/// projected with Y on span(Z, Y)) and [`sparse_modes_extending`] (Z = the prior
/// pairs: the projection runs on the M-complement P Y alone and the prior pairs are
/// merged in by ω²). P Y ⟂_M Z exactly, and Zᵀ K P Y = Rᵀ P Y with R the prior
/// residuals, so dropping that coupling moves the new ω² by O(‖R‖²/gap) and leaves
/// them residuals of order ‖R‖ (≤ 1e-8), while the projection of count + guard
/// vectors instead of 2 count + guard costs about a quarter.
#[allow(clippy::too_many_arguments)]
fn deflated_modes(
    si: &ShiftInvert,
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
    z: Mat<f64>,
    known: Known<'_>,
    probe: Mat<f64>,
    count: usize,
    par: Par,
    guard: usize,
    b: usize,
) -> Result<(Modes, usize, f64)> {
    let n = si.nrows();
    let nz = z.ncols();
    let kx = |x: &Mat<f64>| sym_times(k, x.as_ref(), par);
    let mx = |x: &Mat<f64>| sym_times(m, x.as_ref(), par);
    if nz >= count {
        let (kz, mz) = sym_times_pair(k, m, z.as_ref(), par);
        let modes = rayleigh_ritz_par(z, mz, kz, kx, mx, count, par)?;
        return Ok((modes, count, si.shift()));
    }
    let (kz, mz) = sym_times_pair(k, m, z.as_ref(), par);
    let op = Operator {
        si,
        m,
        z: z.as_ref(),
        mz: mz.as_ref(),
        par,
    };
    let want = count - nz;
    let nev = (want + guard).min(n - nz);
    let need = want;
    let b = b.min(n - nz);
    let fill = pseudo_random(n, b, 101);
    let start = Mat::from_fn(n, b, |i, j| {
        if j < probe.ncols() {
            probe[(i, j)]
        } else {
            fill[(i, j)]
        }
    });
    let out = block_lanczos(&op, start, nev, need, KRYLOV_TOL, 4 * nev + 8 * b)?;
    // Y = S X; K Y = M X + σ M Y since (K − σM) Y = M X (before the deflation,
    // which only removes zero-mode components: K Z ≈ 0 and M Z is known).
    let mut y = out.m_vectors.clone();
    solve_block(si, y.as_mut(), par);
    let my0 = mx(&y);
    let mut ky = out.m_vectors;
    ky += si.shift() * &my0;
    drop(out.vectors);
    let (mut y, mut my) = (y, my0);
    if nz > 0 {
        // P Y = Y − Z C, C = Zᵀ M Y: M P Y = M Y − M Z C, K P Y = K Y − K Z C.
        let c = gram(z.as_ref(), my.as_ref(), par);
        add_prod(y.as_mut(), z.as_ref(), c.as_ref(), -1.0, par);
        add_prod(my.as_mut(), mz.as_ref(), c.as_ref(), -1.0, par);
        add_prod(ky.as_mut(), kz.as_ref(), c.as_ref(), -1.0, par);
        if let Known::Pairs(omega2) = known {
            let new = rayleigh_ritz_par(y, my, ky, kx, mx, count - nz, par)?;
            return Ok((
                merge(z, omega2, new),
                out.converged.min(want) + nz,
                si.shift(),
            ));
        }
        let join = |a: &Mat<f64>, b: &Mat<f64>| {
            Mat::from_fn(n, a.ncols() + b.ncols(), |i, j| {
                if j < a.ncols() {
                    a[(i, j)]
                } else {
                    b[(i, j - a.ncols())]
                }
            })
        };
        y = join(&z, &y);
        my = join(&mz, &my);
        ky = join(&kz, &ky);
    }
    let modes = rayleigh_ritz_par(y, my, ky, kx, mx, count, par)?;
    Ok((modes, out.converged.min(want) + nz, si.shift()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A prior pair above a new one (a pair the prior solve had missed) moves behind
    /// it, and each vector follows its ω².
    #[test]
    fn merge_orders_prior_and_new_pairs_by_frequency() {
        let z = Mat::from_fn(3, 2, |i, j| (10 * j + i) as f64);
        let new = Modes {
            omega2: vec![1.5, 4.0],
            vectors: Mat::from_fn(3, 2, |i, j| (100 + 10 * j + i) as f64),
        };
        let all = merge(z, &[1.0, 2.0], new);
        assert_eq!(all.omega2, vec![1.0, 1.5, 2.0, 4.0]);
        let first_rows: Vec<f64> = (0..4).map(|c| all.vectors[(0, c)]).collect();
        assert_eq!(first_rows, vec![0.0, 100.0, 10.0, 110.0]);
    }
}
