//! Block shift-invert Lanczos in the M inner product with full reorthogonalisation.
//!
//! The operator S = P (K − σM)⁻¹ M (P = I − Z Zᵀ M projects out known zero modes Z)
//! is self-adjoint in ⟨x, y⟩_M = xᵀ M y. Block Lanczos grows an M-orthonormal basis
//! Q = [Q₀ Q₁ …] block by block: W = S Q_j, W −= Q (Qᵀ M W) twice (full
//! reorthogonalisation, the coefficients accumulate into T = Qᵀ M S Q), then
//! W = Q_(j+1) B_(j+1) by SVQB. A Ritz pair (θ, Q s) of T gives ω² = σ + 1/θ; it has
//! converged when ‖S x − θ x‖_M = ‖B_(j+1) s_last‖ ≤ tol·θ (s_last: the rows of s on
//! the last block). Blocks of b vectors turn the work into one b-column sparse solve,
//! one b-column M product and level-3 dense products per step, and resolve clusters
//! of up to b repeated frequencies directly.

use super::ShiftInvert;
use super::block::{add_prod, gram, mul, prod, solve_block, sym_eigen, sym_times};
use super::dense::TopEigen;
use crate::error::Result;
use faer::sparse::SparseColMat;
use faer::{Mat, MatMut, MatRef, Par};

/// The deflated shift-invert operator S = P (K − σM)⁻¹ M.
pub(crate) struct Operator<'a> {
    /// Factorization of K − σM.
    pub(crate) si: &'a ShiftInvert,
    /// M (the scaled one the factorization was built with).
    pub(crate) m: &'a SparseColMat<usize, f64>,
    /// Zero modes to project out, M-orthonormal (n × nz), and M Z.
    pub(crate) z: MatRef<'a, f64>,
    /// M Z.
    pub(crate) mz: MatRef<'a, f64>,
    /// Parallelism of the solves and products.
    pub(crate) par: Par,
}

impl Operator<'_> {
    /// P (K − σM)⁻¹ (M X), given M X.
    pub(crate) fn solve(&self, mx: MatRef<'_, f64>) -> Mat<f64> {
        let mut y = mx.to_owned();
        solve_block(self.si, y.as_mut(), self.par);
        self.deflate(y.as_mut());
        y
    }
    /// X ← P X = X − Z (Zᵀ M X).
    pub(crate) fn deflate(&self, mut x: MatMut<'_, f64>) {
        if self.z.ncols() > 0 {
            let c = gram(self.mz, x.as_ref(), self.par);
            add_prod(x.as_mut(), self.z, c.as_ref(), -1.0, self.par);
        }
    }
    /// M X.
    pub(crate) fn m_times(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        sym_times(self.m, x, self.par)
    }
}

/// The wanted Ritz pairs, largest θ first.
pub(crate) struct LanczosOutput {
    /// Ritz vectors X, one per column.
    pub(crate) vectors: Mat<f64>,
    /// M X.
    pub(crate) m_vectors: Mat<f64>,
    /// Pairs (from the top) that met the tolerance.
    pub(crate) converged: usize,
}

/// The basis built so far: blocks Q_i, M Q_i and the projected T.
struct Basis {
    q: Vec<Mat<f64>>,
    mq: Vec<Mat<f64>>,
    /// Offset of each block in T.
    off: Vec<usize>,
    /// T = Qᵀ M S Q in its leading dim() × dim() block (zero beyond).
    t: Mat<f64>,
}

impl Basis {
    fn dim(&self) -> usize {
        self.off.last().copied().unwrap_or(0) + self.q.last().map_or(0, |b| b.ncols())
    }
    /// W −= Q (Qᵀ M W), twice; returns the accumulated coefficients. `local_first`:
    /// the first pass runs over the last two blocks only. A Lanczos step's W = S Q_j
    /// lies mostly in span(Q_j, Q_(j−1)) (the block three-term recurrence: T's
    /// diagonal and sub-diagonal blocks); after that local pass its components along
    /// the older blocks are round-off, and one full pass removes them as well as the
    /// second of two full passes does ("twice is enough": the large cancellation
    /// happens in the first pass, wherever it runs). It halves the reorthogonalisation,
    /// the largest part of a step on the shell strips. A fresh (random) block has
    /// components along every block and gets two full passes.
    fn reorthogonalise(&self, w: &mut Mat<f64>, par: Par, local_first: bool) -> Mat<f64> {
        let mut coef = Mat::<f64>::zeros(self.dim(), w.ncols());
        for pass in 0..2 {
            let from = match (pass, local_first) {
                (0, true) => self.q.len().saturating_sub(2),
                _ => 0,
            };
            for ((q, mq), &o) in self.q.iter().zip(&self.mq).zip(&self.off).skip(from) {
                let c = gram(mq.as_ref(), w.as_ref(), par);
                add_prod(w.as_mut(), q.as_ref(), c.as_ref(), -1.0, par);
                let mut dst = coef.as_mut().subrows_mut(o, q.ncols());
                dst += &c;
            }
        }
        coef
    }
    /// Σ_i Q_i S_i (and the same with M Q_i) for the rows S_i of `s` on block i.
    fn combine(&self, s: MatRef<'_, f64>, par: Par) -> (Mat<f64>, Mat<f64>) {
        let n = self.q[0].nrows();
        let mut x = Mat::<f64>::zeros(n, s.ncols());
        let mut mx = Mat::<f64>::zeros(n, s.ncols());
        for ((q, mq), &o) in self.q.iter().zip(&self.mq).zip(&self.off) {
            let si = s.subrows(o, q.ncols());
            add_prod(x.as_mut(), q.as_ref(), si, 1.0, par);
            add_prod(mx.as_mut(), mq.as_ref(), si, 1.0, par);
        }
        (x, mx)
    }
}

/// W = Q_new B by SVQB in the M inner product (`mw` = M W); directions of M-norm
/// below `floor` are dropped (numerically in span(Q) already). A second pass with a
/// fresh M Q_new runs when the block was ill-conditioned (κ > 10³).
fn orthonormal_block(
    op: &Operator<'_>,
    w: Mat<f64>,
    mw: Mat<f64>,
    floor: f64,
) -> Result<(Mat<f64>, Mat<f64>, Mat<f64>)> {
    let (mut q, mut mq, mut b) = (w, mw, Mat::<f64>::identity(0, 0));
    for pass in 0..2 {
        let p = q.ncols();
        let g = gram(q.as_ref(), mq.as_ref(), op.par);
        let g = Mat::from_fn(p, p, |i, j| 0.5 * (g[(i, j)] + g[(j, i)]));
        let (lam, u) = sym_eigen(g.as_ref(), Par::Seq, "block Lanczos orthonormalisation")?;
        let floor = if pass == 0 { floor } else { 1e-6 };
        let keep: Vec<usize> = (0..p).filter(|&i| lam[i] > floor * floor).collect();
        let w = Mat::from_fn(p, keep.len(), |i, c| u[(i, keep[c])] / lam[keep[c]].sqrt());
        let bi = Mat::from_fn(keep.len(), p, |r, j| lam[keep[r]].sqrt() * u[(j, keep[r])]);
        b = if pass == 0 {
            bi
        } else {
            mul(bi.as_ref(), b.as_ref())
        };
        let cond = keep.first().map_or(1.0, |&i| (lam[p - 1] / lam[i]).sqrt());
        q = prod(q.as_ref(), w.as_ref(), op.par);
        if pass == 0 && cond > 1e3 && !keep.is_empty() {
            mq = op.m_times(q.as_ref());
            // within the block only; the next pass re-measures the Gram matrix
            continue;
        }
        mq = prod(mq.as_ref(), w.as_ref(), op.par);
        break;
    }
    Ok((q, mq, b))
}

/// Pseudo-random, deterministic start/refill vectors.
pub(crate) fn pseudo_random(n: usize, cols: usize, seed: usize) -> Mat<f64> {
    Mat::from_fn(n, cols, |i, j| {
        let h = (i.wrapping_mul(2654435761) ^ (j + seed).wrapping_mul(40503))
            .wrapping_mul(2246822519)
            % 1_000_003;
        h as f64 / 1_000_003.0 - 0.5
    })
}

/// Block Lanczos on `op` from the block `start` for the `nev` largest θ, of which the
/// top `need` must converge (the rest are guard vectors for the final projection;
/// `tol` on the
/// relative Krylov residual); at most `max_dim` basis vectors.
pub(crate) fn block_lanczos(
    op: &Operator<'_>,
    start: Mat<f64>,
    nev: usize,
    need: usize,
    tol: f64,
    max_dim: usize,
) -> Result<LanczosOutput> {
    let n = start.nrows();
    let room = (n - op.z.ncols()).min(max_dim.max(nev));
    let bsize = start.ncols().min(room).max(1);
    // T at its largest size at once (room + one block; the basis never grows past
    // room): growing a copy step by step would zero and copy Σ e² entries.
    let cap = room + bsize;
    let mut basis = Basis {
        q: Vec::new(),
        mq: Vec::new(),
        off: Vec::new(),
        t: Mat::zeros(cap, cap),
    };
    let mut x = start.subcols(0, bsize).to_owned();
    op.deflate(x.as_mut());
    let mx = op.m_times(x.as_ref());
    let floor0 = 1e-10
        * (0..bsize)
            .map(|j| {
                x.col(j)
                    .iter()
                    .zip(mx.col(j).iter())
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
            })
            .fold(0.0, f64::max)
            .sqrt();
    let (q0, mq0, _) = orthonormal_block(op, x, mx, floor0)?;
    basis.off.push(0);
    basis.q.push(q0);
    basis.mq.push(mq0);
    let mut seed = 1;
    let need = need.min(nev);
    // The first check: 3 × need, but at most need + 12 blocks. A check costs an e × e
    // eigensolve (2–3 steps' worth at e ≈ 300), so it waits until convergence is
    // likely. The top `need` pairs of a shell strip (b = 16) converge at about
    // need + 130…280 dimensions whatever need, so 3 × need alone would check a large
    // count long after it has converged: hence the cap at need + 12 blocks.
    let mut next_check = (nev + 2 * bsize.min(nev)).max((3 * need).min(need + 12 * bsize));
    let mut prev: Option<(usize, f64)> = None;
    let mut last_b: Mat<f64>;
    let mut last_off: usize;
    let mut final_check: Option<(usize, Mat<f64>)> = None;
    loop {
        let j = basis.q.len() - 1;
        let (s, bj) = (basis.off[j], basis.q[j].ncols());
        let e = s + bj;
        let mut w = op.solve(basis.mq[j].as_ref());
        let coef = basis.reorthogonalise(&mut w, op.par, true);
        op.deflate(w.as_mut());
        for c in 0..bj {
            for i in 0..e {
                basis.t[(i, s + c)] += coef[(i, c)];
            }
        }
        let theta_max = (0..e).map(|i| basis.t[(i, i)].abs()).fold(0.0, f64::max);
        let mw = op.m_times(w.as_ref());
        let (mut qn, mut mqn, b) = orthonormal_block(op, w, mw, 1e-11 * theta_max)?;
        last_b = b;
        last_off = s;
        // Converged, exhausted or out of room: stop here.
        let grow = (room - e).min(bsize);
        let check = e >= next_check || grow == 0 || qn.ncols() == 0;
        if check {
            // The vectors of all `nev` pairs when this check ends the iteration: they
            // are the result (a second e × e eigensolve cost as much as the check).
            let last = grow == 0;
            let t = basis.t.as_ref().submatrix(0, 0, e, e);
            let (conv, worst, s) = convergence(t, &last_b, last_off, need, nev, tol, last)?;
            if let Some(s) = s.filter(|_| conv >= need.min(e) || last) {
                final_check = Some((conv, s));
                break;
            }
            // Each check costs an e × e eigensolve: skip ahead by the dimensions the
            // observed geometric decay of the worst relative residual still needs.
            next_check = e + bsize;
            if let Some((e0, w0)) = prev {
                let rate = (worst.ln() - f64::ln(w0)) / (e - e0) as f64;
                if rate < 0.0 {
                    let need = ((tol.ln() - worst.ln()) / rate * 0.8) as usize;
                    next_check = e + need.clamp(bsize, 4 * bsize);
                }
            }
            prev = Some((e, worst));
        }
        if qn.ncols() > grow {
            qn = qn.subcols(0, grow).to_owned();
            mqn = mqn.subcols(0, grow).to_owned();
            last_b = last_b.subrows(0, grow).to_owned();
        }
        // Refill a shrunken block with fresh directions (zero coupling to the basis).
        if qn.ncols() < grow {
            let need = grow - qn.ncols();
            let mut r = pseudo_random(n, need, 7919 * seed);
            seed += 1;
            op.deflate(r.as_mut());
            let tmp = Basis {
                q: vec![qn.clone()],
                mq: vec![mqn.clone()],
                off: vec![0],
                t: Mat::zeros(0, 0),
            };
            basis.reorthogonalise(&mut r, op.par, false);
            tmp.reorthogonalise(&mut r, op.par, false);
            let mr = op.m_times(r.as_ref());
            let (qr, mqr, _) = orthonormal_block(op, r, mr, 1e-6)?;
            let k = qn.ncols();
            let (m1, m2) = (qn.ncols() + qr.ncols(), n);
            qn = Mat::from_fn(
                m2,
                m1,
                |i, c| if c < k { qn[(i, c)] } else { qr[(i, c - k)] },
            );
            mqn = Mat::from_fn(
                m2,
                m1,
                |i, c| {
                    if c < k { mqn[(i, c)] } else { mqr[(i, c - k)] }
                },
            );
            if qn.ncols() == 0 {
                break;
            }
        }
        // coupling block T[e.., s..e] = B (T is symmetrised when used)
        for r in 0..last_b.nrows() {
            for c in 0..bj {
                // the upper block Bᵀ arrives as the next step's coefficients
                basis.t[(e + r, s + c)] = last_b[(r, c)];
            }
        }
        basis.off.push(e);
        basis.q.push(qn);
        basis.mq.push(mqn);
    }
    let (conv, s) = match final_check {
        Some(done) => done,
        None => {
            let e = basis.dim();
            let t = basis.t.as_ref().submatrix(0, 0, e, e);
            let (conv, _, s) = convergence(t, &last_b, last_off, need, nev.min(e), tol, true)?;
            (conv, s.expect("vectors were asked for"))
        }
    };
    let (vectors, m_vectors) = basis.combine(s.as_ref(), op.par);
    Ok(LanczosOutput {
        vectors,
        m_vectors,
        converged: conv,
    })
}

/// How many of the `nev` largest Ritz values of T (the leading block of the basis)
/// have converged, ‖B s_last‖ ≤ tol·θ, the largest ‖B s_last‖ / θ among them, and —
/// when they all have, or `vectors` asks for them — the eigenvectors of T for its
/// `want` (≥ `nev`) largest eigenvalues, largest first. Only those vectors are
/// computed (tridiagonalisation, inverse iteration); faer's full decomposition would
/// take divide and conquer above 128, whose vectors lose digits on these graded
/// spectra. Unless `vectors`, the lowest b of the `nev` pairs (the last to converge:
/// the Krylov space reaches the largest θ first) are tried first, on their rows on the
/// last block only; while one of them has not converged the check ends there, its
/// count and worst residual those of the subset (at e ≈ 300–450 that skips the
/// inverse iteration and back-transformation of 120–240 vectors, about half a check).
fn convergence(
    t: MatRef<'_, f64>,
    b: &Mat<f64>,
    last_off: usize,
    nev: usize,
    want: usize,
    tol: f64,
    vectors: bool,
) -> Result<(usize, f64, Option<Mat<f64>>)> {
    let e = t.nrows();
    let ts = Mat::from_fn(e, e, |i, j| 0.5 * (t[(i, j)] + t[(j, i)]));
    let nev = nev.min(e);
    let want = want.max(nev).min(e);
    let top = TopEigen::new(ts, want)?;
    let bj = b.ncols();
    let lam = top.values();
    // relative residuals of the pairs `first..` whose eigenvectors of T are `v`
    let residuals = |first: usize, v: MatRef<'_, f64>| -> Vec<f64> {
        let u = top.rows(last_off, bj, v);
        (0..v.ncols())
            .map(|c| {
                let mut r2 = 0.0;
                for r in 0..b.nrows() {
                    let mut s = 0.0;
                    for l in 0..bj {
                        s += b[(r, l)] * u[(l, c)];
                    }
                    r2 += s * s;
                }
                r2.sqrt() / lam[first + c].abs()
            })
            .collect()
    };
    let summary = |rel: &[f64]| {
        (
            rel.iter().filter(|&&r| r <= tol).count(),
            rel.iter().copied().fold(f64::MIN_POSITIVE, f64::max),
        )
    };
    let low = nev.saturating_sub(bj);
    if !vectors && low > 0 {
        let rel = residuals(low, top.of_t(low..nev).as_ref());
        let (conv, worst) = summary(&rel);
        if conv < rel.len() {
            return Ok((low + conv, worst, None));
        }
    }
    let v = top.of_t(0..want);
    let rel = residuals(0, v.as_ref().subcols(0, nev));
    let (conv, worst) = summary(&rel);
    let s = (vectors || conv >= nev).then(|| top.vectors(v, Par::Seq));
    Ok((conv, worst, s))
}
