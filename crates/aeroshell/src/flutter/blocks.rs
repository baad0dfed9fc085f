//! Decoupled blocks of the reduced flutter matrix Ω² + β K̄a.
//!
//! Ω² is diagonal, so branches i and j interact only through K̄a_ij and K̄a_ji. Where a
//! symmetry of the structure and the flow makes a set of those vanish (a simply supported
//! orthotropic plate in flow along x couples only modes of the same spanwise wave number;
//! a clamped one only modes of the same spanwise parity), a permutation makes
//! Ω² + β K̄a block diagonal for every β, and its spectrum is the union of the blocks'.
//! The march then solves the blocks, Σ nₖ³ instead of n³ (a 90-mode simply supported
//! plate: ≈ 20 blocks), with the same eigenvalues.
//!
//! "Vanishes" is |K̄a_ij| + |K̄a_ji| ≤ 10⁻¹⁰ max |K̄a|: the projections leave round-off of
//! ≤ 10⁻¹² there, and the physical couplings measured on plates, panels and shell strips
//! are ≥ 10⁻⁸ (mostly ≥ 10⁻⁵) of the largest. A coupling δ that small could only join two
//! branches whose gap is below 2δβ — a coalescence of strength far below any
//! `min_strength` — and shifts the others by O(δ²β²/gap).

use crate::eigen::nonsymmetric::{NonsymmetricWork, eigenvalues_into};
use crate::error::Result;
use faer::{Mat, MatRef, c64};

/// Relative size below which a coupling K̄a_ij counts as zero.
const DECOUPLED: f64 = 1e-10;

/// The groups of branches of K̄a that interact (connected components of the graph with
/// an edge where |K̄a_ij| + |K̄a_ji| > 10⁻¹⁰ max |K̄a|), each ascending, ordered by their
/// first branch.
pub(crate) fn groups(ka: MatRef<'_, f64>) -> Vec<Vec<usize>> {
    let n = ka.nrows();
    let mut max = 0.0f64;
    for j in 0..n {
        for i in 0..n {
            max = max.max(ka[(i, j)].abs());
        }
    }
    let tol = DECOUPLED * max;
    // Union–find with path halving; the root of a set is its smallest member.
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for j in 0..n {
        for i in j + 1..n {
            if ka[(i, j)].abs() + ka[(j, i)].abs() > tol {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = out.len();
            out.push(Vec::new());
        }
        out[slot[r]].push(i);
    }
    out
}

/// Eigenvalues of Ω² + β K̄a block by block, with reusable buffers.
#[derive(Debug, Clone)]
pub(crate) struct BlockSolver {
    groups: Vec<Vec<usize>>,
    /// The block of each branch.
    block_of: Vec<usize>,
    /// One buffer per block for its n × n matrix.
    mats: Vec<Mat<f64>>,
    work: NonsymmetricWork,
    part: Vec<c64>,
}

impl BlockSolver {
    /// The solver for the coupling pattern of `ka`.
    pub(crate) fn new(ka: MatRef<'_, f64>) -> Self {
        let groups = groups(ka);
        let mut block_of = vec![0; ka.nrows()];
        for (k, g) in groups.iter().enumerate() {
            for &i in g {
                block_of[i] = k;
            }
        }
        let mats = groups
            .iter()
            .map(|g| Mat::zeros(g.len(), g.len()))
            .collect();
        Self {
            groups,
            block_of,
            mats,
            work: NonsymmetricWork::new(),
            part: Vec::new(),
        }
    }

    /// Number of decoupled blocks.
    pub(crate) fn blocks(&self) -> usize {
        self.groups.len()
    }

    /// The branches of each block, ascending; [`BlockSolver::eigenvalues`] returns the
    /// blocks' eigenvalues in this order, block after block.
    pub(crate) fn groups(&self) -> &[Vec<usize>] {
        &self.groups
    }

    /// The block that holds branch `i`.
    pub(crate) fn block_of(&self, i: usize) -> usize {
        self.block_of[i]
    }

    /// The eigenvalues of block `k` alone (as many as its branches, in no branch order).
    pub(crate) fn block_eigenvalues(
        &mut self,
        k: usize,
        omega2: &[f64],
        ka: MatRef<'_, f64>,
        beta: f64,
    ) -> Result<Vec<c64>> {
        self.solve_block(k, omega2, ka, beta)?;
        Ok(self.part.clone())
    }

    /// Block `k`'s eigenvalues into `self.part`.
    fn solve_block(
        &mut self,
        k: usize,
        omega2: &[f64],
        ka: MatRef<'_, f64>,
        beta: f64,
    ) -> Result<()> {
        let (g, a) = (&self.groups[k], &mut self.mats[k]);
        for (jj, &j) in g.iter().enumerate() {
            for (ii, &i) in g.iter().enumerate() {
                a[(ii, jj)] = beta * ka[(i, j)];
            }
            a[(jj, jj)] += omega2[j];
        }
        eigenvalues_into(a.as_ref(), &mut self.work, &mut self.part)
    }

    /// The eigenvalues ω² of Ω² + β K̄a (n of them, a complex pair as two adjacent
    /// conjugates), block after block; the order is not that of the branches.
    pub(crate) fn eigenvalues(
        &mut self,
        omega2: &[f64],
        ka: MatRef<'_, f64>,
        beta: f64,
    ) -> Result<Vec<c64>> {
        let mut lam = Vec::with_capacity(omega2.len());
        for k in 0..self.groups.len() {
            self.solve_block(k, omega2, ka, beta)?;
            lam.extend_from_slice(&self.part);
        }
        Ok(lam)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eigen::nonsymmetric::nonsymmetric_eigenvalues;

    /// Sorted by real, then imaginary part.
    fn sorted(mut v: Vec<c64>) -> Vec<c64> {
        v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        v
    }

    /// A K̄a coupling {0, 3, 5} and {1, 2, 4} (and a lone 6), with round-off of 1e-14
    /// elsewhere: three blocks, and the same spectrum as the whole matrix.
    #[test]
    fn permuted_blocks_are_found_and_keep_the_spectrum() {
        let n = 7;
        let set = [0usize, 1, 1, 0, 1, 0, 2];
        let ka = Mat::from_fn(n, n, |i, j| {
            if i == j || set[i] != set[j] || set[i] == 2 {
                1e-14 * ((i * 7 + j) % 5) as f64
            } else if i < j {
                (1 + i + j) as f64
            } else {
                -((1 + i + j) as f64) * 0.8
            }
        });
        assert_eq!(
            groups(ka.as_ref()),
            vec![vec![0, 3, 5], vec![1, 2, 4], vec![6]]
        );
        let omega2: Vec<f64> = (1..=n).map(|k| (k * k) as f64).collect();
        let mut s = BlockSolver::new(ka.as_ref());
        assert_eq!(s.blocks(), 3);
        for beta in [0.0, 0.3, 1.7, 6.0] {
            let full = Mat::from_fn(n, n, |i, j| {
                beta * ka[(i, j)] + if i == j { omega2[i] } else { 0.0 }
            });
            let want = sorted(nonsymmetric_eigenvalues(full.as_ref()).unwrap());
            let got = sorted(s.eigenvalues(&omega2, ka.as_ref(), beta).unwrap());
            assert_eq!(got.len(), n);
            let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).norm() <= 1e-12 * scale, "beta {beta}: {g} vs {w}");
            }
        }
    }

    /// A fully coupled K̄a stays one block.
    #[test]
    fn coupled_matrix_is_one_block() {
        let ka = Mat::from_fn(5, 5, |i, j| {
            if i == j {
                0.0
            } else {
                1.0 + (i as f64) - (j as f64) * 0.5
            }
        });
        assert_eq!(groups(ka.as_ref()), vec![vec![0, 1, 2, 3, 4]]);
    }
}
