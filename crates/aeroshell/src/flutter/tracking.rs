//! Following eigenvalue branches through a β march by continuity: each new eigenvalue
//! is matched to the branch whose linear prediction lies nearest, so branches that
//! cross without interacting keep their identity (sorting alone would swap them).

use faer::c64;

/// Reorders `new` so that entry i continues branch i, given predictions `pred`.
///
/// Each prediction takes its nearest eigenvalue; only when two predictions claim the
/// same one (branches close together) is the globally greedy assignment over all
/// pairs, nearest first, made instead.
pub(crate) fn match_branches(pred: &[c64], new: &[c64]) -> Vec<c64> {
    let n = pred.len();
    let mut claim = vec![usize::MAX; n];
    let mut taken = vec![false; n];
    let mut clash = false;
    for (i, p) in pred.iter().enumerate() {
        let j = nearest(p, new);
        clash |= std::mem::replace(&mut taken[j], true);
        claim[i] = j;
    }
    if !clash {
        return claim.iter().map(|&j| new[j]).collect();
    }
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(n * n);
    for (i, p) in pred.iter().enumerate() {
        for (j, q) in new.iter().enumerate() {
            pairs.push(((p - q).norm(), i, j));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut out = vec![c64::new(f64::NAN, 0.0); n];
    let (mut used_i, mut used_j) = (vec![false; n], vec![false; n]);
    for (_, i, j) in pairs {
        if !used_i[i] && !used_j[j] {
            out[i] = new[j];
            used_i[i] = true;
            used_j[j] = true;
        }
    }
    out
}

/// Index of the entry of `new` nearest to `p` (the first on a tie).
fn nearest(p: &c64, new: &[c64]) -> usize {
    let mut best = (f64::INFINITY, 0);
    for (j, q) in new.iter().enumerate() {
        let d = (p - q).norm_sqr();
        if d < best.0 {
            best = (d, j);
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn crossing_branches_keep_identity() {
        // Branch 0 rising through branch 1: sorted order would swap them.
        let pred = [c64::new(2.1, 0.0), c64::new(1.9, 0.0)];
        let new = [c64::new(1.88, 0.0), c64::new(2.12, 0.0)];
        let m = match_branches(&pred, &new);
        assert_eq!(m[0].re, 2.12);
        assert_eq!(m[1].re, 1.88);
    }
    #[test]
    fn contested_eigenvalue_goes_to_the_nearest_prediction() {
        // Both predictions lie nearest to 1.0; the closer one (0) takes it.
        let pred = [c64::new(1.01, 0.0), c64::new(1.1, 0.0)];
        let new = [c64::new(1.0, 0.0), c64::new(2.0, 0.0)];
        let m = match_branches(&pred, &new);
        assert_eq!(m[0].re, 1.0);
        assert_eq!(m[1].re, 2.0);
    }
}
