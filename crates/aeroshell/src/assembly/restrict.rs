//! An operator restricted to a subset of its equations (point supports applied to an
//! assembled matrix).

use faer::sparse::{SparseColMat, SymbolicSparseColMat};

/// The rows and columns of `a` whose equations `keep` marks, renumbered in order (rows
/// stay sorted within each column).
pub(crate) fn restricted(a: &SparseColMat<usize, f64>, keep: &[bool]) -> SparseColMat<usize, f64> {
    let mut new = vec![usize::MAX; keep.len()];
    let mut count = 0;
    for (i, &k) in keep.iter().enumerate() {
        if k {
            new[i] = count;
            count += 1;
        }
    }
    let (cp, ri, v) = (a.symbolic().col_ptr(), a.symbolic().row_idx(), a.val());
    let mut col_ptr = vec![0usize; count + 1];
    let mut row_idx = Vec::new();
    let mut val = Vec::new();
    let mut c = 0;
    for j in 0..a.ncols() {
        if !keep[j] {
            continue;
        }
        for p in cp[j]..cp[j + 1] {
            if keep[ri[p]] {
                row_idx.push(new[ri[p]]);
                val.push(v[p]);
            }
        }
        c += 1;
        col_ptr[c] = row_idx.len();
    }
    let symbolic = SymbolicSparseColMat::new_checked(count, count, col_ptr, None, row_idx);
    SparseColMat::new(symbolic, val)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Dropping the middle equation of a tridiagonal matrix leaves the corner entries.
    #[test]
    fn drops_rows_and_columns() {
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(
            3,
            3,
            &[
                faer::sparse::Triplet::new(0, 0, 2.0),
                faer::sparse::Triplet::new(1, 0, -1.0),
                faer::sparse::Triplet::new(0, 1, -1.0),
                faer::sparse::Triplet::new(1, 1, 2.0),
                faer::sparse::Triplet::new(2, 1, -1.0),
                faer::sparse::Triplet::new(1, 2, -1.0),
                faer::sparse::Triplet::new(2, 2, 3.0),
            ],
        )
        .unwrap();
        let r = restricted(&a, &[true, false, true]).to_dense();
        assert_eq!(r[(0, 0)], 2.0);
        assert_eq!(r[(1, 1)], 3.0);
        assert_eq!(r[(0, 1)], 0.0);
    }
}
