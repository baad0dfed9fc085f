//! Sparse (CSC) times dense products, Y = A X.
//!
//! faer's general kernel is built for other shapes; these plain loops are several times
//! faster on the thin blocks (1–200 columns) that the eigen-solvers and the modal
//! reduction multiply by. Both kernels stream A once per group of [`GROUP`] columns of
//! X (instead of once per column), so the index and value arrays of A are read a
//! quarter as often.

use faer::sparse::SparseColMat;
use faer::{Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Columns of X handled in one pass over A.
const GROUP: usize = 4;

/// Y = A X.
pub fn spmm(a: &SparseColMat<usize, f64>, x: MatRef<'_, f64>) -> Mat<f64> {
    let mut y = Mat::<f64>::zeros(a.nrows(), x.ncols());
    spmm_into(a, x, y.as_mut());
    y
}

/// Y = A X into a preallocated Y (scatter form, any A).
pub(crate) fn spmm_into(a: &SparseColMat<usize, f64>, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
    let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    let n = a.nrows();
    let mut acc = vec![0.0; GROUP * n];
    let mut c0 = 0;
    while c0 < x.ncols() {
        let g = GROUP.min(x.ncols() - c0);
        acc[..g * n].iter_mut().for_each(|t| *t = 0.0);
        for j in 0..a.ncols() {
            let mut xj = [0.0; GROUP];
            for (l, xl) in xj.iter_mut().enumerate().take(g) {
                *xl = x[(j, c0 + l)];
            }
            if xj.iter().all(|&t| t == 0.0) {
                continue;
            }
            let (rows, vals) = (&ri[cp[j]..cp[j + 1]], &v[cp[j]..cp[j + 1]]);
            for (l, &xl) in xj.iter().enumerate().take(g) {
                let yl = &mut acc[l * n..(l + 1) * n];
                for (&r, &a) in rows.iter().zip(vals) {
                    yl[r] += a * xl;
                }
            }
        }
        for l in 0..g {
            y.rb_mut()
                .col_mut(c0 + l)
                .iter_mut()
                .zip(&acc[l * n..(l + 1) * n])
                .for_each(|(o, t)| *o = *t);
        }
        c0 += g;
    }
}

/// Y = Aᵀ X (= A X for symmetric A such as K and M) into a preallocated Y, in gather
/// form: y_jc = Σ_p a_pj x_(r_p, c) over column j of A. Groups of up to 8 columns of
/// X are interleaved row-major (one cache line holds a row of the group), so A is
/// streamed once per group and each gathered row of X feeds 8 FMAs. With `par` not
/// `Seq`, row ranges of Y run on rayon's pool; every entry is summed by one thread in
/// the fixed order of A's column, so the result is bitwise the same for any thread
/// count.
pub(crate) fn spmm_t_into(
    a: &SparseColMat<usize, f64>,
    x: MatRef<'_, f64>,
    mut y: MatMut<'_, f64>,
    par: Par,
) {
    assert_eq!(x.nrows(), a.nrows());
    assert_eq!((y.nrows(), y.ncols()), (a.ncols(), x.ncols()));
    let mut c0 = 0;
    while c0 < x.ncols() {
        let g = x.ncols() - c0;
        if g >= 5 {
            let g = g.min(8);
            gather::<8>(a, x.subcols(c0, g), y.rb_mut().subcols_mut(c0, g), par);
            c0 += g;
        } else if g >= 2 {
            gather::<4>(a, x.subcols(c0, g), y.rb_mut().subcols_mut(c0, g), par);
            c0 += g;
        } else {
            gather::<1>(a, x.subcols(c0, 1), y.rb_mut().subcols_mut(c0, 1), par);
            c0 += 1;
        }
    }
}

/// Rows of Y per parallel task.
const ROW_CHUNK: usize = 4096;

/// The g ≤ L columns of X interleaved row-major, L per row (zero-padded): one cache line
/// holds a row of the group.
fn interleave<const L: usize>(x: MatRef<'_, f64>) -> Vec<f64> {
    let mut xi = vec![0.0; x.nrows() * L];
    for l in 0..x.ncols() {
        for (r, &t) in x.col(l).iter().enumerate() {
            xi[r * L + l] = t;
        }
    }
    xi
}

/// One group of g ≤ L columns of [`spmm_t_into`].
fn gather<const L: usize>(
    a: &SparseColMat<usize, f64>,
    x: MatRef<'_, f64>,
    y: MatMut<'_, f64>,
    par: Par,
) {
    let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    let g = x.ncols();
    let xi = interleave::<L>(x);
    let rows = |j0: usize, mut y: MatMut<'_, f64>| {
        for jj in 0..y.nrows() {
            let j = j0 + jj;
            let mut acc = [0.0; L];
            for p in cp[j]..cp[j + 1] {
                let (r, w) = (ri[p], v[p]);
                let xr = &xi[r * L..r * L + L];
                for l in 0..L {
                    acc[l] += w * xr[l];
                }
            }
            for l in 0..g {
                y[(jj, l)] = acc[l];
            }
        }
    };
    if matches!(par, Par::Seq) || y.nrows() <= ROW_CHUNK {
        rows(0, y);
    } else {
        y.par_row_chunks_mut(ROW_CHUNK)
            .enumerate()
            .for_each(|(c, yc)| rows(c * ROW_CHUNK, yc));
    }
}

/// (Aᵀ X, Bᵀ X) for two matrices of one sparsity pattern (K and M of a model), in one
/// pass: the indices and the gathered rows of X serve both, which makes the pair
/// ≈ 1.5× cheaper than two [`spmm_t_into`] calls. Falls back to two calls when the
/// patterns differ. Same summation order as [`spmm_t_into`]: bitwise equal results.
pub(crate) fn spmm_t_pair_into(
    a: &SparseColMat<usize, f64>,
    b: &SparseColMat<usize, f64>,
    x: MatRef<'_, f64>,
    mut ya: MatMut<'_, f64>,
    mut yb: MatMut<'_, f64>,
    par: Par,
) {
    let same = a.symbolic().col_ptr() == b.symbolic().col_ptr()
        && a.symbolic().row_idx() == b.symbolic().row_idx();
    if !same {
        spmm_t_into(a, x, ya, par);
        spmm_t_into(b, x, yb, par);
        return;
    }
    let mut c0 = 0;
    while c0 < x.ncols() {
        let g = (x.ncols() - c0).min(8);
        let (xs, ysa, ysb) = (
            x.subcols(c0, g),
            ya.rb_mut().subcols_mut(c0, g),
            yb.rb_mut().subcols_mut(c0, g),
        );
        // The group widths of spmm_t_into, so that each column is summed the same way.
        if g >= 5 {
            gather_pair::<8>(a, b, xs, ysa, ysb, par);
        } else if g >= 2 {
            gather_pair::<4>(a, b, xs, ysa, ysb, par);
        } else {
            gather_pair::<1>(a, b, xs, ysa, ysb, par);
        }
        c0 += g;
    }
}

/// One group of g ≤ L columns of [`spmm_t_pair_into`].
fn gather_pair<const L: usize>(
    a: &SparseColMat<usize, f64>,
    b: &SparseColMat<usize, f64>,
    x: MatRef<'_, f64>,
    ya: MatMut<'_, f64>,
    yb: MatMut<'_, f64>,
    par: Par,
) {
    let (cp, ri) = (a.symbolic().col_ptr(), a.symbolic().row_idx());
    let (va, vb) = (a.val(), b.val());
    let g = x.ncols();
    let xi = interleave::<L>(x);
    let rows = |j0: usize, mut ya: MatMut<'_, f64>, mut yb: MatMut<'_, f64>| {
        for jj in 0..ya.nrows() {
            let j = j0 + jj;
            let (mut sa, mut sb) = ([0.0; L], [0.0; L]);
            for p in cp[j]..cp[j + 1] {
                let (r, wa, wb) = (ri[p], va[p], vb[p]);
                let xr = &xi[r * L..r * L + L];
                for l in 0..L {
                    sa[l] += wa * xr[l];
                    sb[l] += wb * xr[l];
                }
            }
            for l in 0..g {
                ya[(jj, l)] = sa[l];
                yb[(jj, l)] = sb[l];
            }
        }
    };
    if matches!(par, Par::Seq) || ya.nrows() <= ROW_CHUNK {
        rows(0, ya, yb);
    } else {
        ya.par_row_chunks_mut(ROW_CHUNK)
            .zip(yb.par_row_chunks_mut(ROW_CHUNK))
            .enumerate()
            .for_each(|(c, (ya, yb))| rows(c * ROW_CHUNK, ya, yb));
    }
}

use faer::reborrow::ReborrowMut;

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// A symmetric random sparse pattern with two value sets.
    fn pair(n: usize) -> (SparseColMat<usize, f64>, SparseColMat<usize, f64>) {
        let mut ta = Vec::new();
        let mut tb = Vec::new();
        for i in 0..n {
            for j in 0..=i {
                if (i * 7 + j * 13) % 5 == 0 || i == j {
                    let a = ((i * 31 + j * 17) % 97) as f64 / 97.0 - 0.3;
                    let b = ((i * 11 + j * 29) % 89) as f64 / 89.0 + 0.1;
                    ta.push(Triplet::new(i, j, a));
                    tb.push(Triplet::new(i, j, b));
                    if i != j {
                        ta.push(Triplet::new(j, i, a));
                        tb.push(Triplet::new(j, i, b));
                    }
                }
            }
        }
        (
            SparseColMat::try_new_from_triplets(n, n, &ta).unwrap(),
            SparseColMat::try_new_from_triplets(n, n, &tb).unwrap(),
        )
    }

    #[test]
    fn pair_product_equals_two_gathers_bitwise_and_the_dense_product() {
        let n = 300;
        let (a, b) = pair(n);
        for cols in [1, 3, 4, 7, 8, 13] {
            let x = Mat::from_fn(n, cols, |i, j| ((i * 5 + j * 3) % 23) as f64 - 11.0);
            for par in [Par::Seq, Par::rayon(2)] {
                let mut ya = Mat::zeros(n, cols);
                let mut yb = Mat::zeros(n, cols);
                spmm_t_pair_into(&a, &b, x.as_ref(), ya.as_mut(), yb.as_mut(), par);
                let mut za = Mat::zeros(n, cols);
                let mut zb = Mat::zeros(n, cols);
                spmm_t_into(&a, x.as_ref(), za.as_mut(), par);
                spmm_t_into(&b, x.as_ref(), zb.as_mut(), par);
                assert!(ya == za && yb == zb, "not bitwise equal ({cols} columns)");
                let dense = a.to_dense() * &x;
                let err = (0..n)
                    .flat_map(|i| (0..cols).map(move |j| (i, j)))
                    .map(|(i, j)| (dense[(i, j)] - ya[(i, j)]).abs())
                    .fold(0.0, f64::max);
                assert!(err < 1e-10, "{err}");
            }
        }
    }

    #[test]
    fn pair_product_splits_rows_over_threads_with_the_same_bits() {
        let n: usize = 9000;
        let mut ta = Vec::new();
        let mut tb = Vec::new();
        for i in 0..n {
            for j in i.saturating_sub(3)..(i + 4).min(n) {
                ta.push(Triplet::new(i, j, 1.0 / (1.0 + (i + j) as f64)));
                tb.push(Triplet::new(i, j, 2.0 + ((i * j) % 7) as f64));
            }
        }
        let a = SparseColMat::try_new_from_triplets(n, n, &ta).unwrap();
        let b = SparseColMat::try_new_from_triplets(n, n, &tb).unwrap();
        let x = Mat::from_fn(n, 6, |i, j| ((i * 3 + j) % 17) as f64 - 8.0);
        let run = |par| {
            let mut ya = Mat::zeros(n, 6);
            let mut yb = Mat::zeros(n, 6);
            spmm_t_pair_into(&a, &b, x.as_ref(), ya.as_mut(), yb.as_mut(), par);
            (ya, yb)
        };
        let (sa, sb) = run(Par::Seq);
        let (pa, pb) = run(Par::rayon(2));
        let mut za = Mat::zeros(n, 6);
        spmm_t_into(&a, x.as_ref(), za.as_mut(), Par::Seq);
        assert!(sa == pa && sb == pb && sa == za);
    }
}
