//! Dense path, in shift-invert form for accuracy: K − σM = L Lᵀ,
//! C = L⁻¹ M L⁻ᵀ, C y = θ y, ω² = σ + 1/θ, φ = L⁻ᵀ y (M-normalised).
//!
//! Reducing by the Cholesky factor of M instead loses the lowest modes to the
//! ill-conditioning of a Hermite mass matrix; here they are the largest θ and come out
//! with full relative accuracy.
//!
//! Only the wanted vectors are computed: C = Q T Qᵀ (Householder tridiagonalisation),
//! all θ of T by implicit QR without vectors (O(n²)), the wanted eigenvectors of T by
//! inverse iteration (O(n) each), and only those are transformed back, y = Q v. A
//! full eigen-decomposition would spend most of its time on the n − count vectors
//! nobody asked for (and faer's divide and conquer, which it takes above 128, loses
//! 7 digits on these graded spectra: residuals 4e-5 instead of 1e-12 for 120 modes
//! of a 388-DOF plate).

use super::block::{cholesky_lower, gram, mul, prod};
use super::{Modes, ritz::rayleigh_ritz_par};
use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Accum, Conj, Mat, MatMut, MatRef, Par};

/// Residual ‖Kφ − ω²Mφ‖ / ‖Kφ‖ (Jacobi-scaled K, M) above which the pairs are
/// refined (see [`dense_modes_with`]).
const REFINE_ABOVE: f64 = 1e-10;

/// The lowest `count` pairs of symmetric K, M (Jacobi-scaled by the caller) with K − σM
/// positive definite, the products by K and M supplied (sparse in [`super::modes`]);
/// returns the modes and the σ finally used.
///
/// The `count` pairs straight from the tridiagonal route have residuals ≈ 1e-12 on
/// plates. Zero modes spoil them: θ_max = 1/|σ| then dwarfs the elastic θ, which lose
/// ω²_low / |σ| (≈ 10 digits) of relative accuracy — residuals 1e-7 for the cylinder
/// strips, which have one; so when a residual exceeds [`REFINE_ABOVE`] and zero modes
/// are present, K − σM is refactored at σ = −ω²_low / 10, as on the sparse path. If a
/// residual still exceeds it, one inverse-iteration step Z = (K − σM)⁻¹ M Φ on
/// count + 8 + count/2 vectors follows (it damps the error component along a stiff
/// mode j by ω²_i / ω²_j; the guard vectors keep the modes just above the wanted ones
/// out of the top pairs), then Rayleigh–Ritz on span(Z) in shift-invert form
/// ([`projected`]). A second step would not help: S² Y loses the stiff columns to
/// round-off.
pub(crate) fn dense_modes_with(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    count: usize,
    shift: f64,
    par: Par,
    k_times: impl Fn(&Mat<f64>) -> Mat<f64>,
    m_times: impl Fn(&Mat<f64>) -> Mat<f64>,
) -> Result<(Modes, f64)> {
    let n = k.nrows();
    // K − σM = L Lᵀ, C = L⁻¹ M L⁻ᵀ = Q T Qᵀ
    let reduce = |shift: f64| -> Result<(Mat<f64>, Tridiagonal)> {
        let a = Mat::from_fn(n, n, |i, j| {
            if i >= j {
                k[(i, j)] - shift * m[(i, j)]
            } else {
                0.0
            }
        });
        let l = cholesky_lower(
            a.as_ref(),
            par,
            "dense Cholesky of K - sigma M (is the structure constrained?)",
        )?;
        drop(a);
        let mut c = m.to_owned();
        solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), par);
        let mut c = c.transpose().to_owned();
        solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), par);
        Ok((l, Tridiagonal::new(c)?))
    };
    let mut shift = shift;
    let mut refactored = false;
    let (l, tri) = loop {
        let (l, tri) = reduce(shift)?;
        let mut y = tri.vectors(count, par);
        solve_upper_triangular_in_place(l.as_ref().transpose(), y.as_mut(), par);
        let omega2: Vec<f64> = tri.theta[..count].iter().map(|t| shift + 1.0 / t).collect();
        let (ky, my) = (k_times(&y), m_times(&y));
        // the residual measure of `modes` (zero modes against 10⁻³ ω²_max ‖Mφ‖)
        let wmax = omega2.iter().copied().fold(0.0, f64::max);
        let worst = (0..count)
            .map(|j| {
                let (mut r, mut kn, mut mn) = (0.0, 0.0, 0.0);
                for i in 0..n {
                    let d = ky[(i, j)] - omega2[j] * my[(i, j)];
                    r += d * d;
                    kn += ky[(i, j)] * ky[(i, j)];
                    mn += my[(i, j)] * my[(i, j)];
                }
                let scale = kn.sqrt().max(1e-3 * wmax * mn.sqrt());
                if scale > 0.0 { r.sqrt() / scale } else { 0.0 }
            })
            .fold(0.0, f64::max);
        if worst <= REFINE_ABOVE {
            // φᵀ M φ = yᵀ C y = θ: scale to unit M-norm (measured, not 1/√θ).
            for j in 0..count {
                let q: f64 = (0..n).map(|i| y[(i, j)] * my[(i, j)]).sum();
                let s = 1.0 / q.sqrt();
                for i in 0..n {
                    y[(i, j)] *= s;
                }
            }
            return Ok((Modes { omega2, vectors: y }, shift));
        }
        // Zero modes (|ω²| < 100 |σ|) make θ_max = 1/|σ| huge beside the elastic θ,
        // whose relative accuracy ε θ_max / θ_i then drops by ω²_low / |σ| (10 digits
        // for the default σ; the strips have one): refactor at σ = −ω²_low / 10 as the
        // sparse path does.
        let w2 = |t: f64| shift + 1.0 / t;
        let zeros = tri
            .theta
            .iter()
            .filter(|&&t| w2(t).abs() < 100.0 * shift.abs())
            .count();
        if !refactored && zeros > 0 && zeros < n {
            let low = w2(tri.theta[zeros]);
            if shift.abs() < 1e-3 * low {
                shift = -0.1 * low;
                refactored = true;
                continue;
            }
        }
        break (l, tri);
    };
    let l = l.as_ref();
    // Z = (K − σM)⁻¹ M Y on count + 8 + count/2 vectors (the guard vectors keep the
    // components along the modes just above the wanted ones out of the top pairs);
    // its K Z is measured, not taken as M Y + σ M Z (the solve's round-off would
    // enter the projection).
    let extra = (count + 8 + count / 2).min(n);
    let mut z = tri.vectors(extra, par);
    solve_upper_triangular_in_place(l.transpose(), z.as_mut(), par);
    z = m_times(&z);
    solve_lower_triangular_in_place(l, z.as_mut(), par);
    solve_upper_triangular_in_place(l.transpose(), z.as_mut(), par);
    let (mz, kz) = (m_times(&z), k_times(&z));
    let modes = match projected(&z, &mz, &kz, shift, count)? {
        Some(modes) => modes,
        None => rayleigh_ritz_par(z, mz, kz, &k_times, &m_times, count, Par::Seq)?,
    };
    Ok((modes, shift))
}

/// Rayleigh–Ritz on span(Z) in shift-invert form, as the dense path itself:
/// with D = diag(H)^(−1/2) for H = Zᵀ (K − σM) Z and G = Zᵀ M Z, D H D = R Rᵀ,
/// C = R⁻¹ D G D R⁻ᵀ, C v = θ v, ω² = σ + 1/θ, φ = Z D R⁻ᵀ v / √θ. D H D is I up to
/// the small errors of Z, so the reduction is well conditioned, and the wanted pairs
/// are the largest θ (full relative accuracy, unlike the lowest ω² of a
/// Zᵀ K Z reduction). `None` when D H D is not numerically definite.
fn projected(
    z: &Mat<f64>,
    mz: &Mat<f64>,
    kz: &Mat<f64>,
    shift: f64,
    count: usize,
) -> Result<Option<Modes>> {
    let p = z.ncols();
    let mut az = kz.clone();
    az -= shift * mz;
    let h = gram(z.as_ref(), az.as_ref(), Par::Seq);
    let g = gram(z.as_ref(), mz.as_ref(), Par::Seq);
    let d: Vec<f64> = (0..p).map(|j| 1.0 / h[(j, j)].sqrt()).collect();
    if !d.iter().all(|x| x.is_finite()) {
        return Ok(None);
    }
    let hs = Mat::from_fn(p, p, |i, j| 0.5 * d[i] * d[j] * (h[(i, j)] + h[(j, i)]));
    let gs = Mat::from_fn(p, p, |i, j| 0.5 * d[i] * d[j] * (g[(i, j)] + g[(j, i)]));
    let Ok(r) = cholesky_lower(hs.as_ref(), Par::Seq, "projected K - sigma M") else {
        return Ok(None);
    };
    let mut c = gs.clone();
    solve_lower_triangular_in_place(r.as_ref(), c.as_mut(), Par::Seq);
    let mut c = c.transpose().to_owned();
    solve_lower_triangular_in_place(r.as_ref(), c.as_mut(), Par::Seq);
    let (theta, mut v) = top_eigen(c, count, Par::Seq)?;
    solve_upper_triangular_in_place(r.as_ref().transpose(), v.as_mut(), Par::Seq);
    for j in 0..count {
        for i in 0..p {
            v[(i, j)] *= d[i];
        }
    }
    // unit M-norm from the small matrices: xᵀ G x
    let gv = mul(g.as_ref(), v.as_ref());
    for j in 0..count {
        let q: f64 = (0..p).map(|i| v[(i, j)] * gv[(i, j)]).sum();
        if q.is_nan() || q <= 0.0 {
            return Ok(None);
        }
        let s = 1.0 / q.sqrt();
        for i in 0..p {
            v[(i, j)] *= s;
        }
    }
    Ok(Some(Modes {
        omega2: theta.iter().map(|t| shift + 1.0 / t).collect(),
        vectors: prod(z.as_ref(), v.as_ref(), Par::Seq),
    }))
}

/// The `count` largest eigenpairs (θ descending, vectors n × count) of the symmetric
/// matrix `c` (lower triangle read): see [`Tridiagonal`].
fn top_eigen(c: Mat<f64>, count: usize, par: Par) -> Result<(Vec<f64>, Mat<f64>)> {
    let t = TopEigen::new(c, count)?;
    let v = t.of_t(0..t.count);
    Ok((t.values().to_vec(), t.vectors(v, par)))
}

/// The `count` largest eigenpairs of a symmetric C: the tridiagonalisation C = Q T Qᵀ
/// and the eigenvalues at once, the eigenvectors on demand — of T for a range of the
/// pairs (inverse iteration), then a few of their rows in C (O(n² · rows),
/// [`TopEigen::rows`]) or the whole vectors (O(n² · count), [`TopEigen::vectors`]).
/// A Lanczos convergence check that does not end the iteration needs only the rows
/// on the last block, of the pairs that converge last.
pub(crate) struct TopEigen {
    t: Tridiagonal,
    count: usize,
}

impl TopEigen {
    /// Tridiagonalises `c` and finds its eigenvalues.
    pub(crate) fn new(c: Mat<f64>, count: usize) -> Result<Self> {
        let t = Tridiagonal::new(c)?;
        let count = count.min(t.theta.len());
        Ok(Self { t, count })
    }

    /// The `count` largest eigenvalues, descending.
    pub(crate) fn values(&self) -> &[f64] {
        &self.t.theta[..self.count]
    }

    /// Eigenvectors of T for the pairs `pairs` (of the `count` largest; a cluster of
    /// repeated eigenvalues is orthogonalised within the range only).
    pub(crate) fn of_t(&self, pairs: std::ops::Range<usize>) -> Mat<f64> {
        tridiagonal_vectors(&self.t.d, &self.t.e, &self.t.theta[pairs])
    }

    /// Rows `first .. first + rows` of the eigenvectors of C whose eigenvectors of T
    /// are `v`: Eᵀ Q V with E those unit vectors, Qᵀ E by the Householder sequence on
    /// `rows` columns.
    pub(crate) fn rows(&self, first: usize, rows: usize, v: MatRef<'_, f64>) -> Mat<f64> {
        let mut x = Mat::<f64>::zeros(self.t.d.len(), rows);
        for l in 0..rows {
            x[(first + l, l)] = 1.0;
        }
        self.t.apply_q(x.as_mut(), true, Par::Seq);
        x.transpose() * v
    }

    /// The eigenvectors of C whose eigenvectors of T are `v` (n × v.ncols()).
    pub(crate) fn vectors(&self, v: Mat<f64>, par: Par) -> Mat<f64> {
        self.t.back_transform(v, par)
    }
}

/// A symmetric matrix reduced to C = Q T Qᵀ (Householder), with all eigenvalues of T
/// (implicit QR without vectors, O(n²)); eigenvectors on demand for the largest ones
/// only: inverse iteration on T (O(n) each) and y = Q v.
struct Tridiagonal {
    /// T on the diagonal and subdiagonal, the Householder vectors below.
    c: Mat<f64>,
    /// Householder block factors.
    h: Mat<f64>,
    d: Vec<f64>,
    e: Vec<f64>,
    /// Eigenvalues, descending.
    theta: Vec<f64>,
}

impl Tridiagonal {
    fn new(mut c: Mat<f64>) -> Result<Self> {
        // sequential: faer's parallel tridiagonalisation splits its reductions by the
        // thread count, which would change the bits
        let par = Par::Seq;
        use faer::linalg::evd::tridiag;
        let n = c.nrows();
        let bs = faer::linalg::qr::no_pivoting::factor::recommended_block_size::<f64>(n, n);
        let mut h = Mat::<f64>::zeros(bs, n.saturating_sub(1));
        if n > 1 {
            let mut mem = MemBuffer::new(tridiag::tridiag_in_place_scratch::<f64>(
                n,
                par,
                Default::default(),
            ));
            tridiag::tridiag_in_place(
                c.as_mut(),
                h.as_mut(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            );
        }
        let d: Vec<f64> = (0..n).map(|i| c[(i, i)]).collect();
        let e: Vec<f64> = (0..n.saturating_sub(1)).map(|i| c[(i + 1, i)]).collect();
        let theta = match super::tridiagonal::eigenvalues(&d, &e) {
            Some(mut asc) => {
                asc.reverse();
                asc
            }
            None => faer_eigenvalues(&d, &e)?,
        };
        Ok(Self { c, h, d, e, theta })
    }

    /// Eigenvectors of C for the `count` largest eigenvalues (n × count).
    fn vectors(&self, count: usize, par: Par) -> Mat<f64> {
        let v = tridiagonal_vectors(&self.d, &self.e, &self.theta[..count]);
        self.back_transform(v, par)
    }

    /// Q V: eigenvectors of T (n × count) to those of C.
    fn back_transform(&self, mut v: Mat<f64>, par: Par) -> Mat<f64> {
        self.apply_q(v.as_mut(), false, par);
        v
    }

    /// X ← Q X, or Qᵀ X with `transpose` (Q = the Householder sequence of the reduction,
    /// acting on rows 1.. of X).
    fn apply_q(&self, x: MatMut<'_, f64>, transpose: bool, par: Par) {
        use faer::linalg::householder as hh;
        let n = self.d.len();
        if n < 2 {
            return;
        }
        let (bs, cols) = (self.h.nrows(), x.ncols());
        let basis = self.c.as_ref().submatrix(1, 0, n - 1, n - 1);
        let x = x.subrows_mut(1, n - 1);
        let mut mem = MemBuffer::new(if transpose {
            hh::apply_block_householder_sequence_transpose_on_the_left_in_place_scratch::<f64>(
                n - 1,
                bs,
                cols,
            )
        } else {
            hh::apply_block_householder_sequence_on_the_left_in_place_scratch::<f64>(
                n - 1,
                bs,
                cols,
            )
        });
        let stack = MemStack::new(&mut mem);
        let h = self.h.as_ref();
        if transpose {
            hh::apply_block_householder_sequence_transpose_on_the_left_in_place_with_conj(
                basis,
                h,
                Conj::No,
                x,
                par,
                stack,
            );
        } else {
            hh::apply_block_householder_sequence_on_the_left_in_place_with_conj(
                basis,
                h,
                Conj::No,
                x,
                par,
                stack,
            );
        }
    }
}

/// Eigenvalues of the tridiagonal (d, e), descending, by faer's general QR: the
/// fallback of [`super::tridiagonal::eigenvalues`].
pub(crate) fn faer_eigenvalues(d: &[f64], e: &[f64]) -> Result<Vec<f64>> {
    use faer::linalg::evd;
    let par = Par::Seq;
    let n = d.len();
    let mut dd = faer::diag::Diag::<f64>::zeros(n);
    let mut ee = faer::diag::Diag::<f64>::zeros(n);
    for i in 0..n {
        dd[i] = d[i];
        if i + 1 < n {
            ee[i] = e[i];
        }
    }
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut mem = MemBuffer::new(evd::self_adjoint_evd_scratch::<f64>(
        n,
        evd::ComputeEigenvectors::No,
        par,
        Default::default(),
    ));
    evd::tridiagonal_self_adjoint_evd(
        dd.as_ref(),
        ee.as_ref(),
        s.as_mut(),
        None,
        par,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|err| Error::linalg("tridiagonal eigenvalues", err))?;
    Ok((0..n).map(|j| s[n - 1 - j]).collect())
}

/// Eigenvectors of the symmetric tridiagonal T (diagonal `d`, off-diagonal `e`) for
/// the eigenvalues `lam` (descending), by inverse iteration as in LAPACK's dstein:
/// three solves (T − λI) x ← x with partial pivoting from a fixed pseudo-random
/// start; λ of a (near-)repeated pair nudged apart by 10 ε |λ|, and each iterate
/// orthogonalised against the earlier vectors of its cluster (relative gap
/// < 10⁻³), so that repeated frequencies get an orthonormal basis.
fn tridiagonal_vectors(d: &[f64], e: &[f64], lam: &[f64]) -> Mat<f64> {
    let n = d.len();
    let norm = (0..n)
        .map(|i| {
            d[i].abs()
                + if i > 0 { e[i - 1].abs() } else { 0.0 }
                + e.get(i).map_or(0.0, |x| x.abs())
        })
        .fold(0.0, f64::max);
    let tiny = f64::EPSILON * norm.max(f64::MIN_POSITIVE);
    let ortol = 1e-6 * norm;
    let mut v = Mat::<f64>::zeros(n, lam.len());
    let (mut dg, mut up, mut u2, mut l) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut piv = vec![false; n];
    let mut x = vec![0.0; n];
    let mut start = 0; // first vector of the current cluster
    let mut prev = f64::INFINITY;
    for (j, &lam0) in lam.iter().enumerate() {
        let mut lj = lam0;
        if j > 0 {
            if (lam[j - 1] - lam0).abs() > ortol {
                start = j;
            }
            let pert = 10.0 * f64::EPSILON * lj.abs().max(tiny);
            if prev - lj < pert {
                lj = prev - pert;
            }
        }
        prev = lj;
        // LU with partial pivoting of T − λI: U has diagonals dg, up, u2.
        for i in 0..n {
            dg[i] = d[i] - lj;
            up[i] = if i + 1 < n { e[i] } else { 0.0 };
            u2[i] = 0.0;
        }
        for i in 0..n - 1 {
            let sub = e[i];
            if dg[i].abs() >= sub.abs() {
                if dg[i] == 0.0 {
                    dg[i] = tiny;
                }
                let mult = sub / dg[i];
                l[i] = mult;
                piv[i] = false;
                dg[i + 1] -= mult * up[i];
            } else {
                let mult = dg[i] / sub;
                l[i] = mult;
                piv[i] = true;
                let (a1, a2) = (dg[i + 1], if i + 2 < n { up[i + 1] } else { 0.0 });
                let b1 = up[i];
                dg[i] = sub;
                up[i] = a1;
                u2[i] = a2;
                dg[i + 1] = b1 - mult * a1;
                if i + 2 < n {
                    up[i + 1] = -mult * a2;
                }
            }
        }
        if dg[n - 1] == 0.0 {
            dg[n - 1] = tiny;
        }
        for (i, xi) in x.iter_mut().enumerate() {
            let h = (i.wrapping_mul(2654435761) ^ (j + 17).wrapping_mul(40503))
                .wrapping_mul(2246822519)
                % 1_000_003;
            *xi = h as f64 / 1_000_003.0 - 0.5;
        }
        for it in 0..3 {
            for i in 0..n - 1 {
                if piv[i] {
                    x.swap(i, i + 1);
                }
                x[i + 1] -= l[i] * x[i];
            }
            for i in (0..n).rev() {
                let mut t = x[i];
                if i + 1 < n {
                    t -= up[i] * x[i + 1];
                }
                if i + 2 < n {
                    t -= u2[i] * x[i + 2];
                }
                x[i] = t / dg[i];
            }
            // Gram–Schmidt against the cluster (classical; none on the first iterate,
            // which only has to land in the cluster's invariant subspace, twice on the
            // last), then normalise
            if j > start && it > 0 {
                let vc = v.as_ref().subcols(start, j - start);
                let mut xm = faer::ColMut::from_slice_mut(&mut x);
                for _ in 0..it {
                    let c = vc.transpose() * xm.as_ref();
                    matmul(xm.as_mut(), Accum::Add, vc, c.as_ref(), -1.0, Par::Seq);
                }
            }
            let nrm = x.iter().map(|t| t * t).sum::<f64>().sqrt();
            let inv = if nrm > 0.0 { 1.0 / nrm } else { 0.0 };
            for xi in x.iter_mut() {
                *xi *= inv;
            }
        }
        for (i, &xi) in x.iter().enumerate() {
            v[(i, j)] = xi;
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric banded matrix with a graded spectrum, like a Lanczos T.
    fn graded(n: usize) -> Mat<f64> {
        Mat::from_fn(n, n, |i, j| {
            let d = i.abs_diff(j);
            match d {
                0 => 1.0 / (1.0 + i as f64).powi(2),
                1..=3 => {
                    1e-3 * ((i.min(j) * 7 + i.max(j) * 13) % 11) as f64 / (1.0 + (i + j) as f64)
                }
                _ => 0.0,
            }
        })
    }

    /// The rows of a subset of pairs, back-transformed by the Householder sequence on
    /// a few unit vectors, are those rows of the full eigenvectors; and the full
    /// vectors are eigenvectors of C (faer's decomposition, an independent solver,
    /// agrees on the eigenvalues).
    #[test]
    fn rows_of_a_subset_are_the_rows_of_the_full_vectors() {
        let n = 150;
        let c = graded(n);
        let top = TopEigen::new(c.clone(), 40).unwrap();
        let full = top.vectors(top.of_t(0..40), Par::Seq);
        for c_ in 0..40 {
            let (lam, v) = (top.values()[c_], full.col(c_));
            let r = &c * v - v * lam;
            assert!(r.norm_l2() < 1e-13, "pair {c_}: residual {:e}", r.norm_l2());
        }
        let reference = c.self_adjoint_eigenvalues(faer::Side::Lower).unwrap();
        for (k, lam) in top.values().iter().enumerate() {
            let want = reference[n - 1 - k];
            assert!((lam - want).abs() < 1e-14, "{k}: {lam} vs {want}");
        }
        let rows = top.rows(120, 16, top.of_t(24..40).as_ref());
        for l in 0..16 {
            for c_ in 0..16 {
                // an eigenvector's sign is fixed by its inverse-iteration start, the
                // same in both
                let (a, b) = (rows[(l, c_)], full[(120 + l, 24 + c_)]);
                assert!((a - b).abs() < 1e-13, "row {l} pair {c_}: {a} vs {b}");
            }
        }
    }
}
