//! Small numerical kit shared by the reference solutions: Gauss–Legendre rules, bubble-weighted
//! Jacobi bases, the symmetric generalised eigenproblem and the undamped coalescence search.
//! Nothing here touches the core crate.

use faer::{Mat, Side};

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    assert!(n >= 1);
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { z } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (z * pn - pm) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        w[n - 1 - i] = w[i];
    }
    (x, w)
}

/// Values and first/second ξ-derivatives of the bubble basis g_j(ξ) = (1 − ξ²)^k P_j^{(2k,2k)}(ξ),
/// j < p, at the quadrature points `xi`, each g_j scaled to unit ∫ g_j² dξ under `weights`.
/// The Jacobi weight (1 − ξ²)^{2k} makes the 1-D Gram matrix diagonal, which keeps the Ritz mass
/// matrix well conditioned at high p (plain Legendre × bubble would not be).
/// Returned as `[value, d/dξ, d²/dξ²]`, each `xi.len() × p`.
pub fn bubble_basis(k: u32, p: usize, xi: &[f64], weights: &[f64]) -> [Mat<f64>; 3] {
    let a = (2 * k) as f64;
    let nq = xi.len();
    let mut g = [
        Mat::<f64>::zeros(nq, p),
        Mat::<f64>::zeros(nq, p),
        Mat::<f64>::zeros(nq, p),
    ];
    for (q, &x) in xi.iter().enumerate() {
        // Jacobi P_j^{(a,a)} and derivatives by the three-term recurrence.
        let mut pv = vec![0.0; p];
        let mut p1 = vec![0.0; p];
        let mut p2 = vec![0.0; p];
        for j in 0..p {
            if j == 0 {
                pv[0] = 1.0;
            } else if j == 1 {
                pv[1] = (a + 1.0) * x;
                p1[1] = a + 1.0;
            } else {
                let n = j as f64;
                let c0 = 2.0 * n * (n + 2.0 * a) * (2.0 * n + 2.0 * a - 2.0);
                let c1 =
                    (2.0 * n + 2.0 * a - 1.0) * (2.0 * n + 2.0 * a) * (2.0 * n + 2.0 * a - 2.0);
                let c2 = 2.0 * (n + a - 1.0) * (n + a - 1.0) * (2.0 * n + 2.0 * a);
                pv[j] = (c1 * x * pv[j - 1] - c2 * pv[j - 2]) / c0;
                p1[j] = (c1 * (pv[j - 1] + x * p1[j - 1]) - c2 * p1[j - 2]) / c0;
                p2[j] = (c1 * (2.0 * p1[j - 1] + x * p2[j - 1]) - c2 * p2[j - 2]) / c0;
            }
        }
        let s = 1.0 - x * x;
        let (f, f1, f2) = match k {
            0 => (1.0, 0.0, 0.0),
            1 => (s, -2.0 * x, -2.0),
            2 => (s * s, -4.0 * x * s, -4.0 + 12.0 * x * x),
            _ => panic!("bubble exponent {k} not supported"),
        };
        for j in 0..p {
            g[0][(q, j)] = f * pv[j];
            g[1][(q, j)] = f1 * pv[j] + f * p1[j];
            g[2][(q, j)] = f2 * pv[j] + 2.0 * f1 * p1[j] + f * p2[j];
        }
    }
    for j in 0..p {
        let norm: f64 = (0..nq)
            .map(|q| weights[q] * g[0][(q, j)].powi(2))
            .sum::<f64>()
            .sqrt();
        for m in g.iter_mut() {
            for q in 0..nq {
                m[(q, j)] /= norm;
            }
        }
    }
    g
}

/// K φ = ω² M φ for symmetric K and SPD M: ascending ω² and M-orthonormal modes (columns).
pub fn sym_gen_eig(k: &Mat<f64>, m: &Mat<f64>) -> (Vec<f64>, Mat<f64>) {
    let n = k.nrows();
    let llt = m
        .llt(Side::Lower)
        .expect("mass matrix not positive definite");
    let l = llt.L();
    let mut y = k.clone();
    l.solve_lower_triangular_in_place(&mut y);
    let mut x = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(&mut x);
    let xs = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (x[(i, j)] + x[(j, i)]));
    let evd = xs
        .self_adjoint_eigen(Side::Lower)
        .expect("symmetric eigensolver failed");
    let s = evd.S().column_vector();
    let lam: Vec<f64> = (0..n).map(|i| s[i]).collect();
    let mut phi = evd.U().to_owned();
    l.transpose().solve_upper_triangular_in_place(&mut phi);
    (lam, phi)
}

/// The lowest `count` eigenpairs of K φ = ω² M φ (K, M SPD) by a shift-invert transform:
/// with K = L Lᵀ, the symmetric Y = L⁻¹ M L⁻ᵀ has eigenvalues 1/ω², so the round-off of the
/// dense eigensolver is relative to 1/ω1² and the *lowest* modes come out accurate even when
/// the Ritz spectrum spans many decades (in-plane modes of a coupled laminate). Returns
/// ascending ω² and M-orthonormal modes.
pub fn sym_gen_eig_lowest(k: &Mat<f64>, m: &Mat<f64>, count: usize) -> (Vec<f64>, Mat<f64>) {
    let n = k.nrows();
    let count = count.min(n);
    let llt = k
        .llt(Side::Lower)
        .expect("stiffness matrix not positive definite");
    let l = llt.L();
    let mut y = m.clone();
    l.solve_lower_triangular_in_place(&mut y);
    let mut x = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(&mut x);
    let xs = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (x[(i, j)] + x[(j, i)]));
    let evd = xs
        .self_adjoint_eigen(Side::Lower)
        .expect("symmetric eigensolver failed");
    let s = evd.S().column_vector();
    // largest 1/ω² first
    let mut z = Mat::<f64>::zeros(n, count);
    let mut lam = Vec::with_capacity(count);
    for c in 0..count {
        let src = n - 1 - c;
        lam.push(1.0 / s[src]);
        let sc = 1.0 / s[src].sqrt();
        for r in 0..n {
            z[(r, c)] = evd.U()[(r, src)] * sc;
        }
    }
    l.transpose().solve_upper_triangular_in_place(&mut z);
    (lam, z)
}

/// Ascending natural frequencies ω = √(ω²) (rad/s) of K φ = ω² M φ.
pub fn frequencies(k: &Mat<f64>, m: &Mat<f64>, count: usize) -> Vec<f64> {
    let (lam, _) = sym_gen_eig(k, m);
    lam.iter().take(count).map(|&l| l.max(0.0).sqrt()).collect()
}

/// Eigenvalues of a real nonsymmetric matrix, single-threaded (the many small solves of a
/// β march are much faster without thread hand-off).
pub fn eigenvalues_seq(a: &Mat<f64>) -> Vec<faer::c64> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd;
    let n = a.nrows();
    let mut re = faer::diag::Diag::<f64>::zeros(n);
    let mut im = faer::diag::Diag::<f64>::zeros(n);
    let par = faer::Par::Seq;
    let no = evd::ComputeEigenvectors::No;
    let scratch = evd::evd_scratch::<f64>(n, no, no, par, Default::default());
    let mut buf = MemBuffer::new(scratch);
    let stack = MemStack::new(&mut buf);
    evd::evd_real(
        a.as_ref(),
        re.as_mut(),
        im.as_mut(),
        None,
        None,
        par,
        stack,
        Default::default(),
    )
    .expect("nonsymmetric eigensolver failed");
    (0..n).map(|i| faer::c64::new(re[i], im[i])).collect()
}

/// The rows and columns `idx` of a square matrix.
pub fn select(a: &Mat<f64>, idx: &[usize]) -> Mat<f64> {
    Mat::<f64>::from_fn(idx.len(), idx.len(), |i, j| a[(idx[i], idx[j])])
}

/// Relative size of Im λ above which an eigenvalue counts as complex (coalesced).
pub const COMPLEX_TOL: f64 = 1e-9;

/// The undamped aeroelastic system M q̈ + (K + β Ka) q = 0 in the coordinates of its own
/// natural modes: Λ + β Φᵀ Ka Φ, with Λ = diag(ω²) and Φ M-orthonormal. With all modes kept
/// this has exactly the eigenvalues of M⁻¹(K + β Ka), i.e. the full Ritz space.
pub struct ModalFlutter {
    /// ω² of the retained modes, ascending.
    pub omega2: Vec<f64>,
    /// Φᵀ Ka Φ for β = 1 (retained modes).
    pub kabar: Mat<f64>,
    /// Eigenvalues with Re λ at or above this are left out of every search (∞: none);
    /// see [`ModalFlutter::coalescence_at_least`].
    pub ignore_above: f64,
}

/// Result of a coalescence search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coalescence {
    /// Critical β (midpoint of the final bracket).
    pub beta: f64,
    /// √(Re ω²) of the coalesced pair just above `beta`.
    pub omega: f64,
    /// Index (0-based, ascending ω at β = 0) of the lower mode of the pair: the pair's ω² lies
    /// between the natural ω² of modes `pair.0` and `pair.1`.
    pub pair: (usize, usize),
}

impl ModalFlutter {
    /// Builds the modal system from K, M, Ka (per unit β). `n_modes = None` keeps every mode
    /// (the full Ritz space, same eigenvalues as M⁻¹(K + β Ka)); `Some(n)` keeps the lowest n,
    /// computed by [`sym_gen_eig_lowest`].
    pub fn new(k: &Mat<f64>, m: &Mat<f64>, ka: &Mat<f64>, n_modes: Option<usize>) -> Self {
        let (lam, phi) = match n_modes {
            None => sym_gen_eig(k, m),
            Some(nm) => sym_gen_eig_lowest(k, m, nm),
        };
        let t = ka * &phi;
        let kabar = phi.transpose() * &t;
        Self {
            omega2: lam,
            kabar,
            ignore_above: f64::INFINITY,
        }
    }

    /// Eigenvalues ω² (complex) of Λ + β K̄a.
    pub fn eigs(&self, beta: f64) -> Vec<faer::c64> {
        let n = self.omega2.len();
        let a = Mat::<f64>::from_fn(n, n, |i, j| {
            beta * self.kabar[(i, j)] + if i == j { self.omega2[i] } else { 0.0 }
        });
        let mut e = eigenvalues_seq(&a);
        e.retain(|z| z.re < self.ignore_above);
        e
    }

    /// True if any eigenvalue at β has |Im| > COMPLEX_TOL · |λ|.
    pub fn is_complex(&self, beta: f64) -> bool {
        self.eigs(beta)
            .iter()
            .any(|z| z.im.abs() > COMPLEX_TOL * z.norm())
    }

    /// The system restricted to its lowest `nm` modes.
    pub fn truncated(&self, nm: usize) -> Self {
        let nm = nm.min(self.omega2.len());
        Self {
            omega2: self.omega2[..nm].to_vec(),
            kabar: self.kabar.submatrix(0, 0, nm, nm).to_owned(),
            ignore_above: self.ignore_above,
        }
    }

    /// Squared relative gaps (λ_{i+1} − λ_i)² / (λ_{i+1} + λ_i)² of the ascending real
    /// eigenvalues; `None` if any eigenvalue is complex.
    fn gaps(&self, beta: f64) -> Option<Vec<f64>> {
        let e = self.eigs(beta);
        if e.iter().any(|z| z.im.abs() > COMPLEX_TOL * z.norm()) {
            return None;
        }
        let mut re: Vec<f64> = e.iter().map(|z| z.re).collect();
        re.sort_by(f64::total_cmp);
        Some(
            re.windows(2)
                .map(|w| ((w[1] - w[0]) / (w[1].abs() + w[0].abs())).powi(2))
                .collect(),
        )
    }

    /// Lowest β > 0 at which two real ω² coalesce, by an adaptive march from `beta_start`
    /// (or from 0) up to `beta_max`, then bisection of the first bracket [all real, some complex]
    /// to 1e-7 relative. The step is half the smallest predicted distance to a coalescence
    /// (linear extrapolation of each squared relative gap between adjacent eigenvalues, which
    /// vanishes linearly at a coalescence), at most 10 % and at least `min_step` of the current β.
    /// `beta_start` must be a β at which all eigenvalues are real. `None` if nothing
    /// coalesces below `beta_max`.
    pub fn coalescence_from(
        &self,
        beta_start: f64,
        beta_first: f64,
        min_step: f64,
        beta_max: f64,
    ) -> Option<Coalescence> {
        let mut lo = beta_start;
        let mut g_lo = self
            .gaps(lo)
            .expect("march must start where all eigenvalues are real");
        let mut hi = if beta_start > 0.0 {
            beta_start * (1.0 + min_step)
        } else {
            beta_first
        };
        loop {
            if hi > beta_max {
                return None;
            }
            let Some(g_hi) = self.gaps(hi) else { break };
            let mut dist = f64::INFINITY;
            for (a, b) in g_lo.iter().zip(&g_hi) {
                if b < a {
                    dist = dist.min(b * (hi - lo) / (a - b));
                }
            }
            let step = (0.5 * dist).min(0.1 * hi).max(min_step * hi);
            lo = hi;
            g_lo = g_hi;
            hi += step;
        }
        Some(self.bisect(lo, hi))
    }

    /// [`ModalFlutter::coalescence_from`] from β = 0, first step 1e-3 `beta_scale` (any rough
    /// scale: the step adapts), minimum step 0.1 %, up to 1e10 `beta_scale`.
    pub fn coalescence(&self, beta_scale: f64) -> Option<Coalescence> {
        self.coalescence_from(0.0, 1e-3 * beta_scale, 1e-3, 1e10 * beta_scale)
    }

    /// As [`ModalFlutter::coalescence`], guided by the same march on the lowest `n_coarse`
    /// modes: the truncated system locates the first coalescence β_c; the full system is
    /// checked to be real at 8 points below 0.98 β_c (moving lower while complex), marched from
    /// there and bisected; if a check fails it falls back to the plain march. The result is
    /// that of the full system; only the search is accelerated.
    pub fn coalescence_guided(&self, n_coarse: usize, beta_scale: f64) -> Option<Coalescence> {
        if n_coarse >= self.omega2.len() {
            return self.coalescence(beta_scale);
        }
        let Some(coarse) = self.truncated(n_coarse).coalescence(beta_scale) else {
            return self.coalescence(beta_scale);
        };
        let mut lo = 0.98 * coarse.beta;
        while self.is_complex(lo) {
            lo *= 0.98;
            if lo < 1e-3 * beta_scale {
                return self.coalescence(beta_scale);
            }
        }
        if (1..=8).any(|i| self.is_complex(lo * i as f64 / 9.0)) {
            return self.coalescence(beta_scale);
        }
        self.coalescence_from(lo, lo, 1e-3, 1e10 * beta_scale)
    }

    /// Growth rate over frequency, |Im √λ| / Re √λ, of the complex pair nearest the
    /// coalescence just past its onset (1 % in β): the core's measure of a coalescence's
    /// strength, computed here on the reference system.
    pub fn strength(&self, c: &Coalescence) -> f64 {
        let target = c.omega * c.omega;
        self.eigs(1.01 * c.beta)
            .into_iter()
            .filter(|z| z.im.abs() > COMPLEX_TOL * z.norm())
            .min_by(|x, y| (x.re - target).abs().total_cmp(&(y.re - target).abs()))
            .map_or(0.0, |z| {
                let r = z.sqrt();
                if r.re > 0.0 { r.im.abs() / r.re } else { 0.0 }
            })
    }

    /// The first coalescence of strength at least `min_strength` (the core's
    /// `FlutterOptions::min_strength` leaves weaker ones out of β_cr) whose pair lies
    /// below `omega2_trusted` (a truncated basis's top modes coalesce as artefacts: the
    /// core's `trusted_fraction`; eigenvalues above it are left out of the search): as
    /// [`ModalFlutter::coalescence_guided`] while the first one qualifies; past a weaker
    /// one the march goes on pair by pair ([`ModalFlutter::coalescence_tracked`]), so a
    /// coalescence that opens while the weak pair is still complex is found. `None` if
    /// nothing qualifies below 1e10 `beta_scale`.
    pub fn coalescence_at_least(
        &self,
        n_coarse: usize,
        beta_scale: f64,
        min_strength: f64,
        omega2_trusted: f64,
    ) -> Option<Coalescence> {
        let this = Self {
            omega2: self.omega2.clone(),
            kabar: self.kabar.clone(),
            ignore_above: omega2_trusted.min(self.ignore_above),
        };
        let c = this.coalescence_guided(n_coarse, beta_scale)?;
        let qualifies = |c: &Coalescence| {
            (min_strength <= 0.0 || this.strength(c) >= min_strength)
                && c.omega * c.omega < omega2_trusted
        };
        if qualifies(&c) {
            return Some(c);
        }
        this.coalescence_tracked(c.beta * (1.0 + 1e-6), 1e10 * beta_scale, &qualifies)
    }

    /// The complex pairs of `e` (one eigenvalue of each conjugate pair, Im > 0).
    fn complex_pairs(e: &[faer::c64]) -> Vec<faer::c64> {
        e.iter()
            .copied()
            .filter(|z| z.im > COMPLEX_TOL * z.norm())
            .collect()
    }

    /// Squared relative gaps of the adjacent real eigenvalues of `e` (ascending).
    fn real_gaps(e: &[faer::c64]) -> Vec<f64> {
        let mut re: Vec<f64> = e
            .iter()
            .filter(|z| z.im.abs() <= COMPLEX_TOL * z.norm())
            .map(|z| z.re)
            .collect();
        re.sort_by(f64::total_cmp);
        re.windows(2)
            .map(|w| ((w[1] - w[0]) / (w[1].abs() + w[0].abs())).powi(2))
            .collect()
    }

    /// The first coalescence above `beta_start` that `accept`s, tracking pairs: the march
    /// counts the complex pairs, so a pair that opens while others are complex is seen
    /// (the plain march stops at the first complex eigenvalue). Steps as
    /// [`ModalFlutter::coalescence_from`] on the real eigenvalues' gaps (at least 0.1 %,
    /// at most 10 % of β); a step where the count grows is bisected to 1e-7 on "more
    /// pairs complex than at its start"; the new pair is the complex one at the top of
    /// the bracket farthest (in Re λ) from those at its bottom, and the coalescence is
    /// reported at its onset with ω = √Re λ of that pair. Rejected ones are marched past.
    /// A pair closing and another opening within one step are not told apart.
    pub fn coalescence_tracked(
        &self,
        beta_start: f64,
        beta_max: f64,
        accept: &dyn Fn(&Coalescence) -> bool,
    ) -> Option<Coalescence> {
        let mut lo = beta_start;
        let mut e_lo = self.eigs(lo);
        let mut hi = lo * 1.001;
        while hi <= beta_max {
            let e_hi = self.eigs(hi);
            let n_lo = Self::complex_pairs(&e_lo).len();
            if Self::complex_pairs(&e_hi).len() > n_lo {
                let (mut a, mut b) = (lo, hi);
                let (mut e_a, mut e_b) = (e_lo.clone(), e_hi.clone());
                while b - a > 1e-7 * b {
                    let mid = 0.5 * (a + b);
                    let e = self.eigs(mid);
                    if Self::complex_pairs(&e).len() > n_lo {
                        (b, e_b) = (mid, e);
                    } else {
                        (a, e_a) = (mid, e);
                    }
                }
                let below = Self::complex_pairs(&e_a);
                let new = Self::complex_pairs(&e_b).into_iter().max_by(|x, y| {
                    let d = |z: &faer::c64| {
                        below
                            .iter()
                            .map(|w| (w.re - z.re).abs())
                            .fold(f64::INFINITY, f64::min)
                    };
                    d(x).total_cmp(&d(y))
                })?;
                let c = Coalescence {
                    beta: 0.5 * (a + b),
                    omega: new.re.max(0.0).sqrt(),
                    pair: (0, 0),
                };
                if accept(&c) {
                    return Some(c);
                }
                (lo, e_lo) = (b, e_b);
                hi = lo * 1.001;
                continue;
            }
            let (g_lo, g_hi) = (Self::real_gaps(&e_lo), Self::real_gaps(&e_hi));
            let mut dist = f64::INFINITY;
            if g_lo.len() == g_hi.len() {
                for (x, y) in g_lo.iter().zip(&g_hi) {
                    if y < x {
                        dist = dist.min(y * (hi - lo) / (x - y));
                    }
                }
            }
            let step = (0.5 * dist).min(0.1 * hi).max(1e-3 * hi);
            (lo, e_lo) = (hi, e_hi);
            hi += step;
        }
        None
    }

    /// Signed closeness of the coalescing pair near `center` (the real part of the pair once
    /// it is complex): (gap / sum)² of the adjacent real eigenvalues around `center`, or
    /// −(Im / |λ|)² of the complex one nearest `center`. Near a coalescence the pair is
    /// μ ± √δ with δ linear in β, and this measure is ≈ δ/μ² on both sides.
    fn closeness(e: &[faer::c64], center: f64) -> f64 {
        let complex = e.iter().filter(|z| z.im.abs() > COMPLEX_TOL * z.norm());
        if let Some(z) =
            complex.min_by(|x, y| (x.re - center).abs().total_cmp(&(y.re - center).abs()))
        {
            return -(z.im / z.norm()).powi(2);
        }
        let mut re: Vec<f64> = e.iter().map(|z| z.re).collect();
        re.sort_by(f64::total_cmp);
        re.windows(2)
            .min_by(|x, y| {
                let dx = (0.5 * (x[0] + x[1]) - center).abs();
                let dy = (0.5 * (y[0] + y[1]) - center).abs();
                dx.total_cmp(&dy)
            })
            .map(|w| ((w[1] - w[0]) / (w[1].abs() + w[0].abs())).powi(2))
            .unwrap_or(0.0)
    }

    /// Shrinks a bracket [lo all real, hi some complex] to (hi − lo) ≤ 1e-7 hi. Regula falsi
    /// on the pair's [`closeness`](Self::closeness) (nearly linear in β), each estimate
    /// confirmed by a tight real/complex pair of evaluations around it; plain bisection
    /// whenever that does not shrink the bracket.
    pub fn bisect(&self, mut lo: f64, mut hi: f64) -> Coalescence {
        let is_c = |e: &[faer::c64]| e.iter().any(|z| z.im.abs() > COMPLEX_TOL * z.norm());
        let e_hi = self.eigs(hi);
        let center = e_hi
            .iter()
            .filter(|z| z.im.abs() > COMPLEX_TOL * z.norm())
            .map(|z| z.re)
            .min_by(f64::total_cmp)
            .expect("bracket top is not complex");
        let mut f_hi = Self::closeness(&e_hi, center);
        let mut f_lo = Self::closeness(&self.eigs(lo), center);
        let tight = 4e-8;
        while hi - lo > 1e-7 * hi {
            let width = hi - lo;
            let secant = if f_lo > 0.0 && f_hi < 0.0 {
                hi - f_hi * width / (f_hi - f_lo)
            } else {
                f64::NAN
            };
            let mut shrunk = false;
            if secant.is_finite() {
                let x = secant.clamp(lo + 1e-3 * width, hi - 1e-3 * width);
                for y in [x * (1.0 - tight), x * (1.0 + tight)] {
                    if y <= lo || y >= hi {
                        continue;
                    }
                    let e = self.eigs(y);
                    if is_c(&e) {
                        hi = y;
                        f_hi = Self::closeness(&e, center);
                    } else {
                        lo = y;
                        f_lo = Self::closeness(&e, center);
                    }
                    shrunk |= hi - lo < 0.5 * width;
                }
            }
            if !shrunk {
                let mid = 0.5 * (lo + hi);
                let e = self.eigs(mid);
                if is_c(&e) {
                    hi = mid;
                    f_hi = Self::closeness(&e, center);
                } else {
                    lo = mid;
                    f_lo = Self::closeness(&e, center);
                }
            }
        }
        let e = self.eigs(hi);
        let z = e
            .iter()
            .filter(|z| z.im.abs() > COMPLEX_TOL * z.norm())
            .min_by(|a, b| a.re.total_cmp(&b.re))
            .expect("bracket top is not complex");
        let w2 = z.re;
        let below = self.omega2.iter().filter(|&&l| l < w2).count();
        Coalescence {
            beta: 0.5 * (lo + hi),
            omega: w2.max(0.0).sqrt(),
            pair: (below.saturating_sub(1), below),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(7);
        for deg in 0..=13 {
            let num: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg)).sum();
            let exact = if deg % 2 == 1 {
                0.0
            } else {
                2.0 / (deg as f64 + 1.0)
            };
            assert!(
                (num - exact).abs() < 1e-14,
                "degree {deg}: {num} vs {exact}"
            );
        }
    }

    #[test]
    fn bubble_basis_is_orthonormal_and_derivatives_match_differences() {
        let (x, w) = gauss_legendre(40);
        for k in 0..=2 {
            let g = bubble_basis(k, 12, &x, &w);
            for i in 0..12 {
                for j in 0..12 {
                    let s: f64 = (0..x.len())
                        .map(|q| w[q] * g[0][(q, i)] * g[0][(q, j)])
                        .sum();
                    let e = if i == j { 1.0 } else { 0.0 };
                    assert!((s - e).abs() < 1e-12, "k={k} ({i},{j}): {s}");
                }
            }
            // derivatives by central differences at two arbitrary points
            let pts = [0.3, -0.71];
            let hh = 1e-5;
            let wt = [1.0; 3];
            for &p0 in &pts {
                // the same normalisation applies to the three points, so differences are consistent
                let c = bubble_basis(k, 12, &[p0 - hh, p0, p0 + hh], &wt);
                for j in 0..12 {
                    let d1 = (c[0][(2, j)] - c[0][(0, j)]) / (2.0 * hh);
                    let d2 = (c[0][(2, j)] - 2.0 * c[0][(1, j)] + c[0][(0, j)]) / (hh * hh);
                    let sc = c[0][(1, j)].abs().max(c[1][(1, j)].abs()).max(1.0);
                    assert!(
                        (d1 - c[1][(1, j)]).abs() < 1e-6 * sc,
                        "k={k} j={j} d1 {d1} vs {}",
                        c[1][(1, j)]
                    );
                    assert!(
                        (d2 - c[2][(1, j)]).abs() < 1e-3 * sc.max(c[2][(1, j)].abs()),
                        "k={k} j={j} d2"
                    );
                }
            }
        }
    }

    /// Two-dimensional pinned panel in its sine modes (D = i0 = L = 1, so β = λ): ω_m² = (mπ)⁴,
    /// K̄a_mn = ∫ φ_m φ_n' = 2mn(1 − (−1)^{m+n})/(m² − n²) for φ_m = √2 sin mπx. Dowell's
    /// λ_cr = 343.36 (modes 1–2). The adaptive march must agree with a uniform 0.05 % march.
    #[test]
    fn pinned_panel_in_sine_modes() {
        let n = 16;
        let pi = std::f64::consts::PI;
        let omega2: Vec<f64> = (1..=n).map(|m| (m as f64 * pi).powi(4)).collect();
        let kabar = Mat::<f64>::from_fn(n, n, |i, j| {
            let (m, k) = ((i + 1) as f64, (j + 1) as f64);
            if (i + j) % 2 == 0 {
                0.0
            } else {
                4.0 * m * k / (m * m - k * k)
            }
        });
        let sys = ModalFlutter {
            omega2,
            kabar,
            ignore_above: f64::INFINITY,
        };
        let c = sys.coalescence(pi.powi(4)).unwrap();
        println!(
            "pinned panel, 16 sine modes: lambda_cr = {:.4}, pair {:?}",
            c.beta, c.pair
        );
        assert!((c.beta / 343.36 - 1.0).abs() < 2e-4, "{}", c.beta);
        assert_eq!(c.pair, (0, 1));
        let mut b = 0.0;
        while !sys.is_complex(b) {
            b += 5e-4 * 343.0;
        }
        assert!(
            c.beta <= b && c.beta > b - 5e-4 * 343.0,
            "uniform march: {b}"
        );
        // the guided search on a 4-mode truncation agrees with the full search
        let g = sys.coalescence_guided(4, pi.powi(4)).unwrap();
        assert!((g.beta / c.beta - 1.0).abs() < 1e-6);
    }

    /// A weak pair that opens first and never closes, and a strong pair that opens inside
    /// its complex interval (block-diagonal K̄a: modes 1–2 with ω² = 1, 1.0014 and coupling
    /// ±1.4e-3, onset at β = Δ/κ = 0.5, strength ≈ 5e-5 just past it; modes 3–4 with ω² = 4,
    /// 6.25 and coupling ±1, onset at 1.125): with `min_strength` 1e-4 the search must step
    /// past the weak pair and find the strong one at its closed-form onset (the march
    /// before pair tracking returned nothing: the weak pair stays complex).
    #[test]
    fn a_strong_pair_inside_a_weak_pairs_interval_is_found() {
        let omega2 = vec![1.0, 1.0014, 4.0, 6.25];
        let kabar = Mat::<f64>::from_fn(4, 4, |i, j| match (i, j) {
            (0, 1) => 1.4e-3,
            (1, 0) => -1.4e-3,
            (2, 3) => 1.0,
            (3, 2) => -1.0,
            _ => 0.0,
        });
        let sys = ModalFlutter {
            omega2,
            kabar,
            ignore_above: f64::INFINITY,
        };
        let weak = sys.coalescence(1.0).unwrap();
        assert!((weak.beta / 0.5 - 1.0).abs() < 1e-6, "{}", weak.beta);
        let s = sys.strength(&weak);
        assert!(s > 2e-5 && s < 1e-4, "weak strength {s}");
        let c = sys
            .coalescence_at_least(usize::MAX, 1.0, 1e-4, f64::INFINITY)
            .unwrap();
        assert!((c.beta / 1.125 - 1.0).abs() < 1e-6, "{}", c.beta);
        assert!(
            (c.omega - (0.5f64 * (4.0 + 6.25)).sqrt()).abs() < 1e-3,
            "{}",
            c.omega
        );
    }
}
