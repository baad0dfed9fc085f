//! All eigenvalues of a symmetric tridiagonal matrix by the root-free implicit QL/QR
//! iteration of Pal, Walker and Kahan (the algorithm of LAPACK's `dsterf`).
//!
//! The iteration works on the squared off-diagonals e²ᵢ and needs no square root per
//! rotation, so it costs ≈ 10 n² flops for all n eigenvalues; faer's general
//! tridiagonal QR (Givens rotations built for the eigenvector case) took 3–4× longer
//! on the Lanczos projections T of 100–400 rows that every convergence check of the
//! sparse path reduces. Each unreduced block is iterated from the end with the
//! larger diagonal entry (QL from the top or, on the reversed block, QR), which keeps
//! graded matrices accurate.

/// The eigenvalues of the symmetric tridiagonal matrix with diagonal `d` and
/// off-diagonal `e` (`e.len() + 1 == d.len()`), ascending; `None` when the iteration
/// did not converge in 30 n sweeps (the caller then takes a slower, general route).
pub(crate) fn eigenvalues(d: &[f64], e: &[f64]) -> Option<Vec<f64>> {
    let n = d.len();
    if n == 0 {
        return Some(Vec::new());
    }
    debug_assert_eq!(e.len() + 1, n);
    let mut d = d.to_vec();
    let mut e2: Vec<f64> = e.iter().map(|x| x * x).collect();
    if !d.iter().chain(&e2).all(|x| x.is_finite()) {
        return None;
    }
    let eps = f64::EPSILON;
    let eps2 = eps * eps;
    let max_sweeps = 30 * n;
    let mut sweeps = 0;
    let mut start = 0;
    while start < n {
        // The unreduced block [l, lend]: split where |e_m| ≤ ε √|d_m d_m+1|.
        let mut lend = start;
        while lend + 1 < n {
            let t = e2[lend];
            if t == 0.0 || t <= eps2 * (d[lend] * d[lend + 1]).abs() {
                e2[lend] = 0.0;
                break;
            }
            lend += 1;
        }
        let l0 = start;
        start = lend + 1;
        if lend == l0 {
            continue;
        }
        // QL chases from the top; a block whose last diagonal is the smaller one is
        // reversed (QR on the original) so the bulge starts at the larger end.
        if d[lend].abs() < d[l0].abs() {
            d[l0..=lend].reverse();
            e2[l0..lend].reverse();
        }
        if !ql_block(&mut d, &mut e2, l0, lend, &mut sweeps, max_sweeps) {
            return None;
        }
    }
    d.sort_by(f64::total_cmp);
    Some(d)
}

/// Root-free implicit QL on the block [l, lend] of (d, e²), deflating from the top.
fn ql_block(
    d: &mut [f64],
    e2: &mut [f64],
    mut l: usize,
    lend: usize,
    sweeps: &mut usize,
    max_sweeps: usize,
) -> bool {
    let eps2 = f64::EPSILON * f64::EPSILON;
    while l <= lend {
        // A negligible off-diagonal below l splits the block.
        let mut m = l;
        while m < lend {
            if e2[m].abs() <= eps2 * (d[m] * d[m + 1]).abs() {
                break;
            }
            m += 1;
        }
        if m < lend {
            e2[m] = 0.0;
        }
        if m == l {
            l += 1;
            continue;
        }
        if m == l + 1 {
            let (r1, r2) = eigenvalues_2x2(d[l], e2[l].sqrt(), d[l + 1]);
            d[l] = r1;
            d[l + 1] = r2;
            e2[l] = 0.0;
            l += 2;
            continue;
        }
        if *sweeps == max_sweeps {
            return false;
        }
        *sweeps += 1;
        // Wilkinson-like shift from the leading 2 × 2.
        let p = d[l];
        let rte = e2[l].sqrt();
        let mut sigma = (d[l + 1] - p) / (2.0 * rte);
        let r = sigma.hypot(1.0);
        sigma = p - rte / (sigma + r.copysign(sigma));
        let (mut c, mut s) = (1.0, 0.0);
        let mut gamma = d[m] - sigma;
        let mut pp = gamma * gamma;
        for i in (l..m).rev() {
            let bb = e2[i];
            let r = pp + bb;
            if i != m - 1 {
                e2[i + 1] = s * r;
            }
            let oldc = c;
            c = pp / r;
            s = bb / r;
            let oldgam = gamma;
            let alpha = d[i];
            gamma = c * (alpha - sigma) - s * oldgam;
            d[i + 1] = oldgam + (alpha - gamma);
            pp = if c != 0.0 {
                gamma * gamma / c
            } else {
                oldc * bb
            };
        }
        e2[l] = s * pp;
        d[l] = sigma + gamma;
    }
    true
}

/// Eigenvalues of [[a, b], [b, c]], larger first, as LAPACK's `dlae2` (the smaller one
/// from the determinant, so it keeps its relative accuracy).
fn eigenvalues_2x2(a: f64, b: f64, c: f64) -> (f64, f64) {
    let sm = a + c;
    let df = a - c;
    let adf = df.abs();
    let tb = b + b;
    let ab = tb.abs();
    let (acmx, acmn) = if a.abs() > c.abs() { (a, c) } else { (c, a) };
    let rt = if adf > ab {
        adf * (1.0 + (ab / adf).powi(2)).sqrt()
    } else if adf < ab {
        ab * (1.0 + (adf / ab).powi(2)).sqrt()
    } else {
        ab * std::f64::consts::SQRT_2
    };
    if sm < 0.0 {
        let rt1 = 0.5 * (sm - rt);
        (acmx / rt1 * acmn - b / rt1 * b, rt1)
    } else if sm > 0.0 {
        let rt1 = 0.5 * (sm + rt);
        (rt1, acmx / rt1 * acmn - b / rt1 * b)
    } else {
        (0.5 * rt, -0.5 * rt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: faer's tridiagonal QR (the fallback of the dense path), ascending.
    fn reference(d: &[f64], e: &[f64]) -> Vec<f64> {
        let mut v = super::super::dense::faer_eigenvalues(d, e).unwrap();
        v.reverse();
        v
    }

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    }

    fn check(d: &[f64], e: &[f64], tol: f64) {
        let got = eigenvalues(d, e).expect("converged");
        let want = reference(d, e);
        let scale = want.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() <= tol * scale,
                "{g} vs {w} (scale {scale}, n = {})",
                d.len()
            );
        }
    }

    #[test]
    fn matches_the_general_qr_on_random_graded_and_clustered_matrices() {
        let mut seed = 7;
        for &n in &[1usize, 2, 3, 5, 17, 64, 250] {
            // random
            let d: Vec<f64> = (0..n).map(|_| lcg(&mut seed)).collect();
            let e: Vec<f64> = (1..n).map(|_| lcg(&mut seed)).collect();
            check(&d, &e, 1e-13);
            // graded over 12 orders (a Lanczos T of 1/(ω² − σ)), both directions
            let d: Vec<f64> = (0..n)
                .map(|i| 10f64.powf(-12.0 * i as f64 / n as f64))
                .collect();
            let e: Vec<f64> = (1..n)
                .map(|i| 0.3 * 10f64.powf(-12.0 * (i as f64 - 0.5) / n as f64))
                .collect();
            check(&d, &e, 1e-13);
            let dr: Vec<f64> = d.iter().rev().copied().collect();
            let er: Vec<f64> = e.iter().rev().copied().collect();
            check(&dr, &er, 1e-13);
            // (nearly) repeated eigenvalues: a Wilkinson-type matrix and zero couplings
            let d: Vec<f64> = (0..n).map(|i| (i as f64 - n as f64 / 2.0).abs()).collect();
            let e = vec![1.0; n.saturating_sub(1)];
            check(&d, &e, 1e-13);
            let e: Vec<f64> = (1..n)
                .map(|i| if i % 4 == 0 { 0.0 } else { 1e-3 })
                .collect();
            check(&vec![2.0; n], &e, 1e-13);
        }
    }

    #[test]
    fn the_trace_and_a_known_spectrum_are_reproduced() {
        // The second-difference matrix: λ_k = 2 − 2 cos(kπ/(n + 1)).
        let n = 40;
        let got = eigenvalues(&vec![2.0; n], &vec![-1.0; n - 1]).unwrap();
        for (k, g) in got.iter().enumerate() {
            let exact = 2.0 - 2.0 * ((k + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
            assert!((g - exact).abs() < 1e-14 * 4.0, "{g} vs {exact}");
        }
    }

    #[test]
    fn non_finite_input_is_refused() {
        assert!(eigenvalues(&[1.0, f64::NAN], &[0.5]).is_none());
    }
}
