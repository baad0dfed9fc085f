//! Deterministic tall-skinny kernels of the block eigen-solvers.
//!
//! Inner products Aᵀ B over n ≫ k rows are summed in fixed row chunks of [`ROWS`]
//! (partial products in chunk order), updates W −= Q C run per row chunk, and block
//! solves run per fixed group of [`SOLVE_COLS`] columns. Rayon only distributes the
//! chunks, so every result is bitwise the same for any thread count (and for `Seq`).

use super::ShiftInvert;
use crate::assembly::spmm_t_into;
use crate::error::{Error, Result};
use faer::linalg::matmul::matmul;
use faer::sparse::SparseColMat;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Rows per chunk of the tall-skinny products.
const ROWS: usize = 8192;
/// Right-hand sides per sparse triangular solve.
pub(crate) const SOLVE_COLS: usize = 8;

/// True when `par` asks for more than one thread.
fn parallel(par: Par) -> bool {
    !matches!(par, Par::Seq) && par.degree() > 1
}

/// Aᵀ B (k × l) for tall A (n × k) and B (n × l).
pub(crate) fn gram(a: MatRef<'_, f64>, b: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let n = a.nrows();
    let chunk = |i: usize| -> Mat<f64> {
        let r = ROWS.min(n - i);
        let mut c = Mat::<f64>::zeros(a.ncols(), b.ncols());
        matmul(
            c.as_mut(),
            Accum::Replace,
            a.subrows(i, r).transpose(),
            b.subrows(i, r),
            1.0,
            Par::Seq,
        );
        c
    };
    if n <= ROWS {
        return chunk(0);
    }
    let starts: Vec<usize> = (0..n).step_by(ROWS).collect();
    let parts: Vec<Mat<f64>> = if parallel(par) {
        starts.par_iter().map(|&i| chunk(i)).collect()
    } else {
        starts.iter().map(|&i| chunk(i)).collect()
    };
    let mut out = Mat::<f64>::zeros(a.ncols(), b.ncols());
    for p in &parts {
        out += p;
    }
    out
}

/// W ← W + α Q C for tall W (n × l), Q (n × k) and small C (k × l).
pub(crate) fn add_prod(
    w: MatMut<'_, f64>,
    q: MatRef<'_, f64>,
    c: MatRef<'_, f64>,
    alpha: f64,
    par: Par,
) {
    if parallel(par) && w.nrows() > ROWS {
        w.par_row_chunks_mut(ROWS)
            .zip(q.par_row_chunks(ROWS))
            .for_each(|(w, q)| matmul(w, Accum::Add, q, c, alpha, Par::Seq));
    } else {
        let mut w = w;
        let n = w.nrows();
        let mut i = 0;
        while i < n {
            let r = ROWS.min(n - i);
            matmul(
                w.rb_mut().subrows_mut(i, r),
                Accum::Add,
                q.subrows(i, r),
                c,
                alpha,
                Par::Seq,
            );
            i += r;
        }
    }
}

/// Q C for tall Q (n × k) and small C (k × l).
pub(crate) fn prod(q: MatRef<'_, f64>, c: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(q.nrows(), c.ncols());
    add_prod(out.as_mut(), q, c, 1.0, par);
    out
}

/// A X for symmetric sparse A (gather kernel, deterministic).
pub(crate) fn sym_times(a: &SparseColMat<usize, f64>, x: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let mut y = Mat::<f64>::zeros(a.nrows(), x.ncols());
    spmm_t_into(a, x, y.as_mut(), par);
    y
}

/// (A X, B X) for symmetric sparse A, B of one pattern, in one pass.
pub(crate) fn sym_times_pair(
    a: &SparseColMat<usize, f64>,
    b: &SparseColMat<usize, f64>,
    x: MatRef<'_, f64>,
    par: Par,
) -> (Mat<f64>, Mat<f64>) {
    let mut ya = Mat::<f64>::zeros(a.nrows(), x.ncols());
    let mut yb = Mat::<f64>::zeros(b.nrows(), x.ncols());
    crate::assembly::spmm_t_pair_into(a, b, x, ya.as_mut(), yb.as_mut(), par);
    (ya, yb)
}

/// (K − σM)⁻¹ B in place, [`SOLVE_COLS`] columns per solve, the groups spread over
/// rayon's pool when `par` is parallel (each solve itself sequential).
pub(crate) fn solve_block(si: &ShiftInvert, rhs: MatMut<'_, f64>, par: Par) {
    if parallel(par) && rhs.ncols() > SOLVE_COLS {
        rhs.par_col_chunks_mut(SOLVE_COLS)
            .for_each(|c| si.solve_in_place(c, Par::Seq));
    } else {
        let mut rhs = rhs;
        let mut c0 = 0;
        while c0 < rhs.ncols() {
            let g = SOLVE_COLS.min(rhs.ncols() - c0);
            si.solve_in_place(rhs.rb_mut().subcols_mut(c0, g), Par::Seq);
            c0 += g;
        }
    }
}

use faer::reborrow::ReborrowMut;

/// Eigen-decomposition of a symmetric matrix (lower triangle read) with explicit
/// parallelism (faer's high-level `self_adjoint_eigen` follows the process-wide
/// setting, whose thread count would change the bits): λ ascending, U.
pub(crate) fn sym_eigen(a: MatRef<'_, f64>, par: Par, what: &str) -> Result<(Vec<f64>, Mat<f64>)> {
    sym_eigen_with(a, par, what, false)
}

/// [`sym_eigen`] by implicit QR at every size. faer switches to divide and conquer
/// above 128, whose eigenvectors lose up to 7 digits on graded spectra (nearly
/// diagonal projected matrices spanning ω² over 10⁵): the pairs of Rayleigh–Ritz
/// projections must come from here.
pub(crate) fn sym_eigen_qr(
    a: MatRef<'_, f64>,
    par: Par,
    what: &str,
) -> Result<(Vec<f64>, Mat<f64>)> {
    sym_eigen_with(a, par, what, true)
}

fn sym_eigen_with(
    a: MatRef<'_, f64>,
    par: Par,
    what: &str,
    qr: bool,
) -> Result<(Vec<f64>, Mat<f64>)> {
    use faer::Auto;
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::SelfAdjointEvdParams;
    use faer::linalg::evd::{ComputeEigenvectors, self_adjoint_evd, self_adjoint_evd_scratch};
    let n = a.nrows();
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut params = <SelfAdjointEvdParams as Auto<f64>>::auto();
    if qr {
        params.recursion_threshold = usize::MAX;
    }
    let mut mem = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        par,
        params.into(),
    ));
    self_adjoint_evd(
        a,
        s.as_mut(),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut mem),
        params.into(),
    )
    .map_err(|e| Error::linalg(what, e))?;
    Ok(((0..n).map(|i| s[i]).collect(), u))
}

/// Lower Cholesky factor L of a symmetric positive definite matrix, A = L Lᵀ, with
/// explicit parallelism.
pub(crate) fn cholesky_lower(a: MatRef<'_, f64>, par: Par, what: &str) -> Result<Mat<f64>> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch};
    let n = a.nrows();
    let mut l = a.to_owned();
    let mut mem = MemBuffer::new(cholesky_in_place_scratch::<f64>(n, par, Default::default()));
    cholesky_in_place(
        l.as_mut(),
        Default::default(),
        par,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|e| Error::linalg(what, e))?;
    for j in 0..n {
        for i in 0..j {
            l[(i, j)] = 0.0;
        }
    }
    Ok(l)
}

/// A B for small dense matrices, sequential.
pub(crate) fn mul(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let mut c = Mat::<f64>::zeros(a.nrows(), b.ncols());
    matmul(c.as_mut(), Accum::Replace, a, b, 1.0, Par::Seq);
    c
}
