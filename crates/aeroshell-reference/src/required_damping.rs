//! Flutter boundary by required structural damping (the V-g criterion), by a plain uniform scan
//! in β and bisection: no branch tracking of the core crate's kind, no shared code.
//!
//! For the undamped reduced problem A(β) = Ω² + β K̄a (Ω² = diag ω_i², K̄a the modal
//! aerodynamic stiffness, non-symmetric), an eigenvalue λ is made harmonic by hysteretic
//! damping on the whole operator, −ω² q + (1 + i g)(Ω² + β K̄a) q = 0, i.e. λ = ω²/(1 + i g), when
//!
//! g(β) = |Im λ| / Re λ   ([`required_g`]; with s = |Im √λ| / Re √λ, g = 2s/(1 − s²)).
//!
//! A real λ needs g = 0, so g ≥ G > 0 needs a complex pair: this boundary is never below the
//! pair's coalescence onset, and G → 0 gives that onset back. With G the available damping:
//!
//! - β_g: the least β at which a trusted eigenvalue reaches g = G;
//! - the onset of that pair's complex interval (β_cr), `None` if it is complex from the first
//!   sample (then β_cr = β_g);
//! - humps: the other complex intervals opening below β_g, with their peak g (< G).
//!
//! Damping on the structural stiffness alone behaves differently ([`TwoModes`]): the K
//! method's (1 + i g) Ω² + β K̄a, or viscous modal damping 2ζω_i, can make a branch unstable
//! (require g > 0) below the undamped onset, and its boundary as the damping vanishes stays
//! below it unless the damping is proportional to the whole operator (Ziegler–Bolotin).
//! Closed forms on two modes are in [`TwoModes`] and its tests.

use super::Wall;
use super::numerics::{COMPLEX_TOL, ModalFlutter, eigenvalues_seq};
use super::ritz_panel::{PanelGeom, family_matrices};
use super::ritz_plate::PlateRitz;
use super::ritz_shell::{ShellGeom, ShellRitz};
use faer::{Mat, c64};

/// Relative width to which β_g, onsets and ends are bisected.
const BISECT_TOL: f64 = 1e-9;

/// The damping g = |Im λ| / Re λ that makes the eigenvalue λ of Ω² + β K̄a harmonic under
/// (1 + i g)(Ω² + β K̄a). 0 for a real λ (|Im λ| ≤ [`COMPLEX_TOL`] |λ|, including a real
/// λ ≤ 0: divergence, not flutter); +∞ for a complex λ with Re λ ≤ 0 (no finite g helps). The
/// searches of this module count only finite values: a pair that is complex at Re λ ≤ 0 (met
/// at ω² ≤ 0, divergence) is not flutter while Re λ ≤ 0.
pub fn required_g(lam: c64) -> f64 {
    if lam.im.abs() <= COMPLEX_TOL * lam.norm() {
        0.0
    } else if lam.re <= 0.0 {
        f64::INFINITY
    } else {
        lam.im.abs() / lam.re
    }
}

/// One complex interval of a pair passed below β_g (a hump: its peak g stays below G).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hump {
    /// Onset β (bisected); `None` if complex from the first sample.
    pub onset: Option<f64>,
    /// End β (bisected); `None` if still complex at β_g.
    pub end: Option<f64>,
    /// Peak g over the interval (up to β_g if still open), refined by golden section.
    pub peak_g: f64,
    /// Re λ of the pair at its onset (or at the first sample): which ω² the pair is at.
    pub omega2: f64,
}

/// The required-damping boundary of [`required_damping_blocks`].
#[derive(Debug, Clone, PartialEq)]
pub struct GBoundary {
    /// The least β at which a trusted eigenvalue has g ≥ G (relative 1e-9).
    pub beta_g: f64,
    /// Onset of that pair's complex interval (β_cr); `None` if complex from the first sample.
    pub beta_onset: Option<f64>,
    /// That eigenvalue λ (Im λ > 0) at β_g.
    pub omega2_at_g: c64,
    /// The other complex intervals that open below β_g, by onset.
    pub humps: Vec<Hump>,
}

impl GBoundary {
    /// β_cr: the onset, or β_g for a pair complex from the first sample.
    pub fn beta_cr(&self) -> f64 {
        self.beta_onset.unwrap_or(self.beta_g)
    }
}

impl ModalFlutter {
    /// [`required_damping_blocks`] on this system alone.
    pub fn required_damping(
        &self,
        g: f64,
        trusted_omega2: f64,
        beta_max: f64,
        samples: usize,
    ) -> Option<GBoundary> {
        required_damping_blocks(
            std::slice::from_ref(self),
            g,
            trusted_omega2,
            beta_max,
            samples,
        )
    }
}

fn is_complex(z: &c64) -> bool {
    z.im.abs() > COMPLEX_TOL * z.norm()
}

/// g of an eigenvalue as the searches count it: finite [`required_g`], else 0.
fn counted_g(z: &c64) -> f64 {
    let g = required_g(*z);
    if g.is_finite() { g } else { 0.0 }
}

/// The eigenvalue of `e` nearest `r` among the complex ones with Im > 0 and the real ones.
fn nearest(e: &[c64], r: c64) -> c64 {
    e.iter()
        .copied()
        .filter(|z| z.im >= 0.0 || !is_complex(z))
        .min_by(|x, y| (x - r).norm().total_cmp(&(y - r).norm()))
        .unwrap_or(r)
}

/// Bisection of [lo, hi] (`test` false at lo, true at hi) to hi − lo ≤ 1e-9 hi; the midpoint.
fn bisect(mut lo: f64, mut hi: f64, mut test: impl FnMut(f64) -> bool) -> f64 {
    while hi - lo > BISECT_TOL * hi.abs() {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if test(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// A complex interval while the scan follows it.
struct Interval {
    onset: Option<f64>,
    omega2: f64,
    /// λ (Im > 0) and β at the last sample.
    lam: c64,
    beta: f64,
    peak_g: f64,
    peak_beta: f64,
    peak_lam: c64,
    /// Samples (or onset/end) either side of the peak sample.
    peak_left: f64,
    peak_right: Option<f64>,
    end: Option<f64>,
}

impl Interval {
    fn record(&mut self, beta: f64, lam: c64) {
        let g = counted_g(&lam);
        if self.peak_right.is_none() {
            self.peak_right = Some(beta);
        }
        if g > self.peak_g {
            self.peak_g = g;
            self.peak_beta = beta;
            self.peak_lam = lam;
            self.peak_left = self.beta;
            self.peak_right = None;
        }
        self.lam = lam;
        self.beta = beta;
    }

    fn hump(&self) -> Hump {
        Hump {
            onset: self.onset,
            end: self.end,
            peak_g: self.peak_g,
            omega2: self.omega2,
        }
    }
}

/// Required-damping boundary of the block-diagonal system of `blocks` (independent symmetry
/// classes of one structure: the eigenvalues are the union of theirs), eigenvalues with
/// Re λ ≥ `trusted_omega2` left out (a truncated basis's top modes coalesce as artefacts; the
/// same cut as [`ModalFlutter::coalescence_at_least`]).
///
/// Method: β_i = i β_max / `samples`, i = 1..=samples; at each sample the trusted eigenvalues
/// (one dense solve per block). The complex ones (Im > 0) are matched to the open intervals of
/// the previous sample by nearest distance (greedy); an unmatched one opens an interval, whose
/// onset is bisected on "the eigenvalue nearest the pair is complex", an unmatched interval
/// closes, its end bisected alike. The first sample where max g ≥ G (max g > 0 for G = 0) over
/// the trusted eigenvalues gives a bracket for β_g, bisected on that same predicate to 1e-9;
/// the pair is the interval holding the eigenvalue of largest g there. A closed interval's
/// peak is refined by golden section on its pair's g; if that reaches G between samples,
/// β_g is bisected inside it. Limits: an interval shorter than a sample step may be missed,
/// and a pair closing while another opens nearby within one step is not told apart.
/// `None` if nothing reaches G up to `beta_max`.
pub fn required_damping_blocks(
    blocks: &[ModalFlutter],
    g: f64,
    trusted_omega2: f64,
    beta_max: f64,
    samples: usize,
) -> Option<GBoundary> {
    assert!(g >= 0.0 && beta_max > 0.0 && samples >= 2);
    let eig = |beta: f64| -> Vec<c64> {
        blocks
            .iter()
            .flat_map(|b| b.eigs(beta))
            .filter(|z| z.re < trusted_omega2)
            .collect()
    };
    let max_g = |e: &[c64]| -> (f64, Option<c64>) {
        e.iter()
            .filter(|z| z.im > 0.0 && is_complex(z))
            .map(|z| (counted_g(z), *z))
            .filter(|x| x.0 > 0.0)
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map_or((0.0, None), |(v, z)| (v, Some(z)))
    };
    let reaches = |gv: f64| gv > 0.0 && gv >= g;
    // g of the pair tracked from `r` (updated in place).
    let tracked_g = |beta: f64, r: &mut c64| -> f64 {
        let z = nearest(&eig(beta), *r);
        if is_complex(&z) {
            *r = z;
            counted_g(&z)
        } else {
            0.0
        }
    };
    // bisected onset (complex at hi) or end (complex at lo) of the pair tracked from `r`
    let transition = |lo: f64, hi: f64, r: c64, complex_at_hi: bool| -> f64 {
        let mut r = r;
        bisect(lo, hi, |b| {
            let z = nearest(&eig(b), r);
            let c = is_complex(&z);
            if c {
                r = z;
            }
            c == complex_at_hi
        })
    };
    // golden-section maximum (g, β) of the tracked g on [l, r] from `lam`
    let refine_peak = |l: f64, rt: f64, lam: c64| -> (f64, f64) {
        let phi = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (l, rt);
        let mut r = lam;
        let mut x1 = b - phi * (b - a);
        let mut x2 = a + phi * (b - a);
        let mut f1 = tracked_g(x1, &mut r.clone());
        let mut f2 = tracked_g(x2, &mut r);
        while b - a > 1e-10 * b.abs() {
            if f1 < f2 {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + phi * (b - a);
                f2 = tracked_g(x2, &mut r);
            } else {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - phi * (b - a);
                f1 = tracked_g(x1, &mut r);
            }
        }
        if f1 > f2 { (f1, x1) } else { (f2, x2) }
    };

    let mut open: Vec<Interval> = Vec::new();
    let mut closed: Vec<Interval> = Vec::new();
    let mut prev = 0.0;
    for i in 1..=samples {
        let beta = beta_max * i as f64 / samples as f64;
        let e = eig(beta);
        let cx: Vec<c64> = e
            .iter()
            .copied()
            .filter(|z| z.im > 0.0 && is_complex(z))
            .collect();
        // greedy nearest matching of open intervals to the complex eigenvalues
        let mut cand: Vec<(f64, usize, usize)> = Vec::new();
        for (k, iv) in open.iter().enumerate() {
            for (j, z) in cx.iter().enumerate() {
                cand.push(((iv.lam - z).norm(), k, j));
            }
        }
        cand.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut of_interval = vec![None; open.len()];
        let mut taken = vec![false; cx.len()];
        for (_, k, j) in cand {
            if of_interval[k].is_none() && !taken[j] {
                of_interval[k] = Some(j);
                taken[j] = true;
            }
        }
        // intervals that closed in (prev, beta]
        let mut still = Vec::new();
        for (k, mut iv) in open.into_iter().enumerate() {
            match of_interval[k] {
                Some(j) => still.push((iv, j)),
                None => {
                    let end = transition(prev, beta, iv.lam, false);
                    iv.end = Some(end);
                    let right = iv.peak_right.unwrap_or(end);
                    if iv.peak_left < iv.peak_beta && iv.peak_beta < right {
                        let (pg, pb) = refine_peak(iv.peak_left, right, iv.peak_lam);
                        if pg > iv.peak_g {
                            (iv.peak_g, iv.peak_beta) = (pg, pb);
                        }
                    }
                    closed.push(iv);
                }
            }
        }
        // a closed interval whose refined peak reaches G between samples
        if let Some(pos) = closed
            .iter()
            .position(|iv| iv.end.is_some_and(|e| e > prev) && reaches(iv.peak_g))
        {
            let iv = closed.remove(pos);
            let mut r = iv.peak_lam;
            let lo = iv.peak_left;
            let beta_g = bisect(lo, iv.peak_beta, |b| reaches(tracked_g(b, &mut r)));
            let lam = nearest(&eig(beta_g), r);
            let mut humps: Vec<Hump> = closed
                .iter()
                .chain(still.iter().map(|(iv, _)| iv))
                .filter(|h| h.onset.is_none_or(|o| o < beta_g) && h.omega2 > 0.0)
                .map(|h| Hump {
                    end: h.end.filter(|&e| e < beta_g),
                    ..h.hump()
                })
                .collect();
            humps.sort_by(|x, y| x.onset.unwrap_or(0.0).total_cmp(&y.onset.unwrap_or(0.0)));
            return Some(GBoundary {
                beta_g,
                beta_onset: iv.onset,
                omega2_at_g: lam,
                humps,
            });
        }
        open = Vec::new();
        for (mut iv, j) in still {
            iv.lam = cx[j];
            open.push(iv);
        }
        // new intervals for the unmatched ones
        for (j, z) in cx.iter().enumerate() {
            if taken[j] {
                continue;
            }
            let onset = (i > 1).then(|| transition(prev, beta, *z, true));
            let omega2 = match onset {
                Some(o) => nearest(&eig(o), *z).re,
                None => z.re,
            };
            open.push(Interval {
                onset,
                omega2,
                lam: *z,
                beta: onset.unwrap_or(prev),
                peak_g: 0.0,
                peak_beta: onset.unwrap_or(prev),
                peak_lam: *z,
                peak_left: onset.unwrap_or(prev),
                peak_right: None,
                end: None,
            });
        }
        // the crossing
        let (gmax, zmax) = max_g(&e);
        if reaches(gmax) {
            let zmax = zmax.unwrap();
            let mut hi_e = e.clone();
            let beta_g = bisect(prev, beta, |b| {
                let eb = eig(b);
                let ok = reaches(max_g(&eb).0);
                if ok {
                    hi_e = eb;
                }
                ok
            });
            let lam = max_g(&hi_e).1.unwrap_or(zmax);
            let pos = open
                .iter()
                .enumerate()
                .min_by(|x, y| (x.1.lam - zmax).norm().total_cmp(&(y.1.lam - zmax).norm()))
                .map(|x| x.0)
                .expect("the crossing eigenvalue belongs to an interval");
            let flutter = open.remove(pos);
            let mut humps: Vec<Hump> = closed
                .iter()
                .map(Interval::hump)
                .chain(open.iter_mut().map(|iv| {
                    // the open ones up to β_g: its g there, and the samples below it
                    let mut r = iv.lam;
                    let at_g = tracked_g(beta_g, &mut r);
                    let right = iv.peak_right.unwrap_or(beta_g);
                    let mut peak = iv.peak_g.max(at_g);
                    if iv.peak_left < iv.peak_beta && iv.peak_beta < right {
                        peak = peak.max(refine_peak(iv.peak_left, right, iv.peak_lam).0);
                    }
                    Hump {
                        peak_g: peak,
                        ..iv.hump()
                    }
                }))
                .filter(|h| h.omega2 > 0.0)
                .collect();
            humps.sort_by(|x, y| x.onset.unwrap_or(0.0).total_cmp(&y.onset.unwrap_or(0.0)));
            return Some(GBoundary {
                beta_g,
                beta_onset: flutter.onset.map(|o| o.min(beta_g)),
                omega2_at_g: lam,
                humps,
            });
        }
        for iv in open.iter_mut() {
            let z = iv.lam;
            iv.record(beta, z);
        }
        prev = beta;
    }
    None
}

/// Two modes, A(β) = diag(a1, a2) + β K̄a (a_i = ω_i², K̄a a general real 2×2): the
/// required-damping boundary in closed form, and the boundaries of damping on the structural
/// stiffness alone, which can fall below the undamped onset.
///
/// With p_i = a_i + β k_ii, m = (p1 + p2)/2 and disc = (p2 − p1)² + 4 β² k12 k21, the
/// eigenvalues are m ± √disc / 2; complex for disc < 0, with g = √(−disc) / (2m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoModes {
    /// a1 = ω1², a2 = ω2².
    pub omega2: [f64; 2],
    /// K̄a per unit β.
    pub kabar: [[f64; 2]; 2],
}

/// Least positive root of c2 β² + c1 β + c0 (c0 > 0).
fn least_positive_root(c2: f64, c1: f64, c0: f64) -> Option<f64> {
    let scale = c2.abs().max(c1.abs()).max(c0.abs());
    if c2.abs() <= 1e-14 * scale {
        let r = -c0 / c1;
        return (r.is_finite() && r > 0.0).then_some(r);
    }
    let d = c1 * c1 - 4.0 * c2 * c0;
    if d < 0.0 {
        return None;
    }
    let q = -0.5 * (c1 + c1.signum() * d.sqrt());
    [q / c2, c0 / q]
        .into_iter()
        .filter(|r| r.is_finite() && *r > 0.0)
        .min_by(f64::total_cmp)
}

impl TwoModes {
    /// The reduced system as a [`ModalFlutter`].
    pub fn system(&self) -> ModalFlutter {
        ModalFlutter {
            omega2: self.omega2.to_vec(),
            kabar: Mat::from_fn(2, 2, |i, j| self.kabar[i][j]),
            ignore_above: f64::INFINITY,
        }
    }

    /// m(β) = Re λ of the pair.
    fn mean(&self, beta: f64) -> f64 {
        0.5 * (self.omega2[0] + self.omega2[1] + beta * (self.kabar[0][0] + self.kabar[1][1]))
    }

    /// β_g in closed form: the least β > 0 with disc + 4 G² m² = 0 (g = G), a quadratic in β:
    /// (Δ + β Δk)² + 4 β² k12 k21 + 4 G² (M + β T)² with Δ = a2 − a1, Δk = k22 − k11,
    /// M = (a1 + a2)/2, T = (k11 + k22)/2. G = 0 gives the coalescence onset. `None` if there
    /// is none or the pair is there at m ≤ 0 (divergence).
    pub fn beta_g(&self, g: f64) -> Option<f64> {
        let [a1, a2] = self.omega2;
        let k = self.kabar;
        let (dl, dk) = (a2 - a1, k[1][1] - k[0][0]);
        let (mm, t) = (0.5 * (a1 + a2), 0.5 * (k[0][0] + k[1][1]));
        let g2 = g * g;
        let c2 = dk * dk + 4.0 * k[0][1] * k[1][0] + 4.0 * g2 * t * t;
        let c1 = 2.0 * dl * dk + 8.0 * g2 * mm * t;
        let c0 = dl * dl + 4.0 * g2 * mm * mm;
        least_positive_root(c2, c1, c0).filter(|&b| self.mean(b) > 0.0)
    }

    /// The undamped coalescence onset β* ([`TwoModes::beta_g`] at G = 0).
    pub fn onset(&self) -> Option<f64> {
        self.beta_g(0.0)
    }

    /// The K method with damping on the stiffness alone: harmonic solutions
    /// det((I + i g D) Ω² + β K̄a − ω² I) = 0 with D = diag(`share`) (the K method's
    /// (1 + i g) Ω² is share = [1, 1]). With P_i = a_i + β k_ii − ω², e_i = g d_i a_i:
    /// (P1 + i e1)(P2 + i e2) = β² k12 k21, so Im: P1 d2 a2 + P2 d1 a1 = 0 (linear in ω²) and
    /// Re: g² d1 d2 a1 a2 = P1 P2 − β² k12 k21. The required g of the branch with g ≠ 0, or
    /// `None` where it has no real solution with ω² > 0 (d1 d2 = 0: never).
    pub fn k_method_required_g(&self, beta: f64, share: [f64; 2]) -> Option<f64> {
        let [a1, a2] = self.omega2;
        let [d1, d2] = share;
        let k = self.kabar;
        let den = d1 * a1 + d2 * a2;
        if d1 * d2 <= 0.0 || den <= 0.0 {
            return None;
        }
        let w2 = (d2 * a2 * (a1 + beta * k[0][0]) + d1 * a1 * (a2 + beta * k[1][1])) / den;
        let p1 = a1 + beta * k[0][0] - w2;
        let p2 = a2 + beta * k[1][1] - w2;
        let g2 = (p1 * p2 - beta * beta * k[0][1] * k[1][0]) / (d1 * d2 * a1 * a2);
        (g2 > 0.0 && w2 > 0.0).then(|| g2.sqrt())
    }

    /// The K-method boundary: least β in (0, β_max] with [`TwoModes::k_method_required_g`]
    /// ≥ G > 0; uniform scan of `samples`, bisection to 1e-9.
    pub fn k_method_boundary(
        &self,
        g: f64,
        share: [f64; 2],
        beta_max: f64,
        samples: usize,
    ) -> Option<f64> {
        let hit = |b: f64| self.k_method_required_g(b, share).is_some_and(|x| x >= g);
        scan_first(hit, beta_max, samples)
    }

    /// Viscous modal damping on the structure alone, s² q + s C q + (Ω² + β K̄a) q = 0 with
    /// C = diag(2 ζ d_i ω_i) (today's modal ζ is share = [1, 1]): least β in (0, β_max] at
    /// which a root (eigenvalue of the companion matrix [[0, I], [−A, −C]]) has
    /// Re s > 1e-12 |s|; uniform scan of `samples`, bisection to 1e-9.
    pub fn modal_zeta_boundary(
        &self,
        zeta: f64,
        share: [f64; 2],
        beta_max: f64,
        samples: usize,
    ) -> Option<f64> {
        let unstable = |b: f64| {
            let c = [
                2.0 * zeta * share[0] * self.omega2[0].sqrt(),
                2.0 * zeta * share[1] * self.omega2[1].sqrt(),
            ];
            let comp = Mat::<f64>::from_fn(4, 4, |i, j| match (i, j) {
                (0, 2) | (1, 3) => 1.0,
                (2 | 3, 0 | 1) => {
                    let (r, s) = (i - 2, j);
                    -(b * self.kabar[r][s] + if r == s { self.omega2[r] } else { 0.0 })
                }
                (2 | 3, 2 | 3) if i == j => -c[i - 2],
                _ => 0.0,
            });
            eigenvalues_seq(&comp)
                .iter()
                .any(|s| s.re > 1e-12 * s.norm())
        };
        scan_first(unstable, beta_max, samples)
    }
}

/// First β of a uniform scan of (0, β_max] where `hit` holds, bisected to 1e-9.
fn scan_first(hit: impl Fn(f64) -> bool, beta_max: f64, samples: usize) -> Option<f64> {
    let mut prev = 0.0;
    for i in 1..=samples {
        let b = beta_max * i as f64 / samples as f64;
        if hit(b) {
            return Some(bisect(prev, b, &hit));
        }
        prev = b;
    }
    None
}

/// ω² below which eigenvalues are trusted: the natural ω² of mode ⌊f N⌋ (0-based) of the
/// ascending `all_w2` (the cut of [`ModalFlutter::coalescence_at_least`]; f = 1: all).
fn trusted_cut(all_w2: &[f64], trusted_fraction: f64) -> f64 {
    let t = (trusted_fraction * all_w2.len() as f64) as usize;
    all_w2.get(t).copied().unwrap_or(f64::INFINITY)
}

impl PlateRitz {
    /// Required-damping boundary of these matrices (assembled for `flow_angle_deg`): the
    /// symmetry classes of [`PlateRitz::symmetry_classes`] as independent blocks, each in its
    /// natural modes (all of them, or the lowest `n_modes` overall), eigenvalues above the
    /// natural ω² of mode ⌊`trusted_fraction` N⌋ left out; [`required_damping_blocks`].
    pub fn required_damping(
        &self,
        wall: &Wall,
        flow_angle_deg: f64,
        n_modes: Option<usize>,
        trusted_fraction: f64,
        g: f64,
        beta_max: f64,
        samples: usize,
    ) -> Option<GBoundary> {
        let (blocks, all_w2) = self.modal_blocks(wall, flow_angle_deg, n_modes);
        let cut = trusted_cut(&all_w2, trusted_fraction);
        required_damping_blocks(&blocks, g, cut, beta_max, samples)
    }
}

/// Required-damping boundary of the flat a × b plate ([`PlateRitz::new`], p × p functions per
/// field, flow at ψ = `flow_angle_deg` from x); see [`PlateRitz::required_damping`].
pub fn plate_required_damping(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n_modes: Option<usize>,
    trusted_fraction: f64,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> Option<GBoundary> {
    PlateRitz::new(wall, a, b, clamped, p, flow_angle_deg).required_damping(
        wall,
        flow_angle_deg,
        n_modes,
        trusted_fraction,
        g,
        beta_max,
        samples,
    )
}

/// Required-damping boundary of the shallow curved panel `geom` by the curved Ritz
/// ([`PlateRitz::curved`]); see [`PlateRitz::required_damping`].
pub fn curved_required_damping(
    wall: &Wall,
    geom: &PanelGeom,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n_modes: Option<usize>,
    trusted_fraction: f64,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> Option<GBoundary> {
    PlateRitz::curved(wall, geom, clamped, p, flow_angle_deg).required_damping(
        wall,
        flow_angle_deg,
        n_modes,
        trusted_fraction,
        g,
        beta_max,
        samples,
    )
}

/// Required-damping boundary of the n-th family of the simply supported double-Fourier panel
/// (Galerkin over m = 1..=mmax, the transverse modes with ω² ≤ 1e4 ω1² kept, as
/// [`super::ritz_panel::panel_flutter_n`]; all of them trusted).
pub fn panel_required_damping_n(
    wall: &Wall,
    geom: &PanelGeom,
    n: usize,
    mmax: usize,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> Option<GBoundary> {
    let [k, m, ka] = family_matrices(wall, geom, n, mmax);
    let (lam, _) = super::numerics::sym_gen_eig_lowest(&k, &m, 3 * mmax);
    let keep = lam.iter().filter(|&&l| l <= 1e4 * lam[0]).count();
    ModalFlutter::new(&k, &m, &ka, Some(keep)).required_damping(g, f64::INFINITY, beta_max, samples)
}

/// The panel's boundary: the least β_g over n = 1..=nmax of [`panel_required_damping_n`],
/// with that n.
pub fn panel_required_damping(
    wall: &Wall,
    geom: &PanelGeom,
    nmax: usize,
    mmax: usize,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> Option<(usize, GBoundary)> {
    (1..=nmax)
        .filter_map(|n| {
            panel_required_damping_n(wall, geom, n, mmax, g, beta_max, samples).map(|b| (n, b))
        })
        .min_by(|x, y| x.1.beta_g.total_cmp(&y.1.beta_g))
}

/// Required-damping boundary of a cylinder or cone at circumferential wave number n
/// ([`ShellRitz::new`], `terms` functions per field, the whole Ritz space in its natural
/// modes, eigenvalues above the natural ω² of mode ⌊`trusted_fraction` N⌋ left out).
pub fn shell_required_damping(
    wall: &Wall,
    geom: &ShellGeom,
    n: usize,
    terms: usize,
    trusted_fraction: f64,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> Option<GBoundary> {
    let r = ShellRitz::new(wall, geom, n, terms);
    let sys = ModalFlutter::new(&r.k, &r.m, &r.ka, None);
    let cut = trusted_cut(&sys.omega2, trusted_fraction);
    sys.required_damping(g, cut, beta_max, samples)
}

#[cfg(test)]
mod tests {
    use super::super::rigidity;
    use super::super::ritz_panel::panel_flutter;
    use super::super::ritz_plate::plate_flutter_modes;
    use super::super::ritz_shell::shell_flutter;
    use super::*;

    const SKEW: TwoModes = TwoModes {
        omega2: [1.0, 4.0],
        kabar: [[0.0, 1.0], [-1.0, 0.0]],
    };

    /// A = [[1, β], [−β, 4]]: λ = 2.5 ± √(2.25 − β²), complex above β = 1.5 with
    /// g = √(β² − 2.25) / 2.5, so β_g = √(2.25 + (2.5 G)²) and the onset is 1.5; G = 0 gives
    /// β_g = onset. The scan (400 samples) against the closed forms to 1e-9.
    #[test]
    fn two_mode_beta_g_closed_form() {
        let sys = SKEW.system();
        for g in [0.0f64, 1e-3, 0.01, 0.1, 0.5] {
            let exact = (2.25 + (2.5 * g).powi(2)).sqrt();
            assert!((SKEW.beta_g(g).unwrap() / exact - 1.0).abs() < 1e-14);
            let b = sys.required_damping(g, f64::INFINITY, 4.0, 400).unwrap();
            assert!((b.beta_g / exact - 1.0).abs() < 1e-9, "G {g}: {}", b.beta_g);
            let onset = b.beta_onset.unwrap();
            assert!((onset / 1.5 - 1.0).abs() < 1e-9, "G {g}: onset {onset}");
            assert!(b.humps.is_empty());
            assert!((b.omega2_at_g.re - 2.5).abs() < 1e-12);
            assert!(
                (required_g(b.omega2_at_g) - g).abs() < 1e-6,
                "{:?}",
                b.omega2_at_g
            );
            if g == 0.0 {
                assert!((b.beta_g / onset - 1.0).abs() < 1e-9);
            }
        }
        assert_eq!(required_g(c64::new(3.0, 0.0)), 0.0);
        assert_eq!(required_g(c64::new(-3.0, 0.0)), 0.0);
        assert_eq!(required_g(c64::new(-1.0, 0.5)), f64::INFINITY);
        assert!((required_g(c64::new(2.0, -0.5)) - 0.25).abs() < 1e-15);
    }

    /// Equal ω² (a degenerate pair): λ = 1 ± iβ is complex from β = 0⁺ with g = β, so
    /// β_g = G and there is no onset. A pair meeting at ω² ≤ 0 (p_i = a_i − 4β, coupling
    /// ±0.1: complex from β = 15 at Re λ = 2.5 − 4β < 0) is divergence and never counted.
    #[test]
    fn complex_from_zero_has_no_onset_and_divergence_is_not_counted() {
        let deg = TwoModes {
            omega2: [1.0, 1.0],
            kabar: [[0.0, 1.0], [-1.0, 0.0]],
        };
        let b = deg
            .system()
            .required_damping(0.02, f64::INFINITY, 1.0, 400)
            .unwrap();
        assert!((b.beta_g / 0.02 - 1.0).abs() < 1e-9, "{}", b.beta_g);
        assert_eq!(b.beta_onset, None);
        assert_eq!(b.beta_cr(), b.beta_g);
        let div = TwoModes {
            omega2: [1.0, 4.0],
            kabar: [[-4.0, 0.1], [-0.1, -4.0]],
        };
        assert_eq!(div.onset(), None);
        assert!(
            div.system()
                .required_damping(0.0, f64::INFINITY, 40.0, 400)
                .is_none()
        );
    }

    /// A hump: modes 1–2 with K̄a = [[1, κ], [−κ, −3]], κ = 0.2, give p1 = 1 + β, p2 = 4 − 3β,
    /// complex on (3/(4 + 2κ), 3/(4 − 2κ)) with g = √N / (5 − 2β), N = c β² + 24 β − 9,
    /// c = 4κ² − 16; the peak (dg/dβ = 0 ⇔ N'(5 − 2β) + 4N = 0) is at β = −84/(10c + 48).
    /// Modes 3–4 (ω² = 9, 16, K̄a = [[0, 1], [−1, 0]]) flutter at onset 3.5 with
    /// g = √(β² − 12.25)/12.5. With G above the hump's peak the hump is listed (onset, end,
    /// peak to the closed forms) and β_g is the second pair's; with G below it β_g lies on the
    /// hump (root of (c − 4G²) β² + (24 + 20G²) β − 9 − 25G² = 0) and the onset is the hump's.
    #[test]
    fn hump_below_g_is_listed_and_not_counted() {
        let kap = 0.2;
        let kabar = Mat::<f64>::from_fn(4, 4, |i, j| match (i, j) {
            (0, 0) => 1.0,
            (0, 1) => kap,
            (1, 0) => -kap,
            (1, 1) => -3.0,
            (2, 3) => 1.0,
            (3, 2) => -1.0,
            _ => 0.0,
        });
        let sys = ModalFlutter {
            omega2: vec![1.0, 4.0, 9.0, 16.0],
            kabar,
            ignore_above: f64::INFINITY,
        };
        let c = 4.0 * kap * kap - 16.0;
        let (on, end) = (3.0 / (4.0 + 2.0 * kap), 3.0 / (4.0 - 2.0 * kap));
        let bp = -84.0 / (10.0 * c + 48.0);
        let peak = (c * bp * bp + 24.0 * bp - 9.0).sqrt() / (5.0 - 2.0 * bp);
        println!("hump: onset {on}, end {end}, peak g {peak} at beta {bp}");
        assert!(peak > 0.08 && peak < 0.09);

        let b = sys.required_damping(0.1, f64::INFINITY, 5.0, 2000).unwrap();
        let exact = (12.25f64 + (12.5 * 0.1f64).powi(2)).sqrt();
        assert!((b.beta_g / exact - 1.0).abs() < 1e-9, "{}", b.beta_g);
        assert!((b.beta_onset.unwrap() / 3.5 - 1.0).abs() < 1e-9);
        assert_eq!(b.humps.len(), 1, "{:?}", b.humps);
        let h = b.humps[0];
        println!("listed: {h:?}");
        assert!((h.onset.unwrap() / on - 1.0).abs() < 1e-9);
        assert!((h.end.unwrap() / end - 1.0).abs() < 1e-9);
        assert!(
            (h.peak_g / peak - 1.0).abs() < 1e-9,
            "{} vs {peak}",
            h.peak_g
        );

        let g: f64 = 0.05;
        let (q2, q1, q0) = (c - 4.0 * g * g, 24.0 + 20.0 * g * g, -9.0 - 25.0 * g * g);
        let root = (-q1 + (q1 * q1 - 4.0 * q2 * q0).sqrt()) / (2.0 * q2);
        assert!(root > on && root < bp, "{root}");
        let b = sys.required_damping(g, f64::INFINITY, 5.0, 2000).unwrap();
        assert!(
            (b.beta_g / root - 1.0).abs() < 1e-9,
            "{} vs {root}",
            b.beta_g
        );
        assert!((b.beta_onset.unwrap() / on - 1.0).abs() < 1e-9);
        assert!(b.humps.is_empty());

        let b = sys.required_damping(0.0, f64::INFINITY, 5.0, 2000).unwrap();
        assert!((b.beta_g / on - 1.0).abs() < 1e-9);
        assert!((b.beta_onset.unwrap() / on - 1.0).abs() < 1e-9);
    }

    /// Whole-operator damping against damping on the structure alone, A = [[1, β], [−β, 4]]
    /// (onset β* = 1.5):
    /// - (1 + i g)(Ω² + β K̄a): β_g = √(2.25 + 6.25 G²) ≥ β* for every G (scan = closed form);
    /// - the K method, (I + i g D) Ω² + β K̄a: its branch with g ≠ 0 has
    ///   g² = β² κ² / (d1 d2 a1 a2) − Δ² / (d1 a1 + d2 a2)², so its boundary is
    ///   β_K = √(d1 d2 a1 a2) √(G² + Δ² / (d1 a1 + d2 a2)²) / κ, → 2 √(d1 a1 d2 a2) / (d1 a1 + d2 a2)
    ///   × β* as G → 0⁺: 1.2 for the plain (1 + i g) Ω² (D = I), below β*; only an equal
    ///   share d1 a1 = d2 a2 (damping ∝ the identity, not the stiffness) keeps β*;
    /// - viscous modal damping 2ζω_i: as ζ → 0⁺ the boundary tends to 2√(ω1 ω2)/(ω1 + ω2) β* =
    ///   1.4142 (Ziegler–Bolotin), and with one mode damped alone to 0.
    #[test]
    fn whole_operator_damping_never_lowers_the_boundary_stiffness_damping_does() {
        let (a1, a2, kap) = (1.0f64, 4.0f64, 1.0f64);
        let onset = SKEW.onset().unwrap();
        assert!((onset - 1.5).abs() < 1e-14);
        let sys = SKEW.system();
        for g in [1e-4, 1e-3, 1e-2, 0.1] {
            let b = sys.required_damping(g, f64::INFINITY, 4.0, 4000).unwrap();
            assert!(b.beta_g >= onset);
            assert!((b.beta_g / SKEW.beta_g(g).unwrap() - 1.0).abs() < 1e-9);
            for share in [[1.0, 1.0], [1.0, 0.25], [1.0, 3.0]] {
                let [d1, d2] = share;
                let den = d1 * a1 + d2 * a2;
                let exact = (d1 * d2 * a1 * a2).sqrt()
                    * (g * g + (a2 - a1).powi(2) / (den * den)).sqrt()
                    / kap;
                let bk = SKEW.k_method_boundary(g, share, 4.0, 4000).unwrap();
                println!("G {g}: beta_g {:.8}, K method {share:?} {bk:.8}", b.beta_g);
                assert!((bk / exact - 1.0).abs() < 1e-8, "{bk} vs {exact}");
            }
        }
        let bk = SKEW.k_method_boundary(1e-4, [1.0, 1.0], 4.0, 4000).unwrap();
        assert!((bk - 1.2).abs() < 1e-6 && bk < onset, "{bk}");
        let eq = SKEW
            .k_method_boundary(1e-4, [1.0, 0.25], 4.0, 4000)
            .unwrap();
        assert!(eq >= onset, "{eq}");
        assert!(
            SKEW.k_method_boundary(1e-2, [1.0, 0.0], 4.0, 4000)
                .is_none()
        );

        let limit = 2.0 * 2f64.sqrt() / 3.0 * onset;
        let bz = SKEW
            .modal_zeta_boundary(1e-3, [1.0, 1.0], 4.0, 4000)
            .unwrap();
        let one = SKEW
            .modal_zeta_boundary(1e-3, [1.0, 0.0], 4.0, 4000)
            .unwrap();
        println!("modal zeta 1e-3: both modes {bz:.6} (limit {limit:.6}), mode 1 alone {one:.3e}");
        assert!(bz < onset && (bz / limit - 1.0).abs() < 1e-3, "{bz}");
        assert!(one < 0.1 * onset, "{one}");
    }

    const E: f64 = 70e9;
    const NU: f64 = 0.3;
    const RHO: f64 = 2700.0;
    const H: f64 = 0.002;
    const A: f64 = 0.5;

    /// Isotropic square plates, flow along x, p = 10, full Ritz space: with G = 0 the
    /// boundary is the first coalescence of [`plate_flutter_modes`] (SS: Dowell's
    /// λ = β a³/D ≈ 512.6; clamped ≈ 850); with G = 0.01 β_g lies slightly above it and the
    /// onset is the G = 0 one. Values printed in λ for the core's tests.
    #[test]
    fn plate_wrapper_matches_first_coalescence() {
        let wall = Wall::isotropic(E, NU, RHO, H);
        let d = rigidity(E, NU, H);
        let lam = |beta: f64| beta * A.powi(3) / d;
        for (clamped, lam_max, samples) in [(false, 1000.0, 2000), (true, 1500.0, 3000)] {
            let beta_max = lam_max * d / A.powi(3);
            let c = plate_flutter_modes(&wall, A, A, clamped, 10, 0.0, None).unwrap();
            let b0 = plate_required_damping(
                &wall, A, A, clamped, 10, 0.0, None, 1.0, 0.0, beta_max, samples,
            )
            .unwrap();
            let b1 = plate_required_damping(
                &wall, A, A, clamped, 10, 0.0, None, 1.0, 0.01, beta_max, samples,
            )
            .unwrap();
            let t = plate_required_damping(
                &wall,
                A,
                A,
                clamped,
                10,
                0.0,
                None,
                2.0 / 3.0,
                0.01,
                beta_max,
                samples,
            )
            .unwrap();
            let on1 = b1.beta_onset.unwrap();
            println!(
                "plate clamped={clamped}: coalescence lambda {:.6}; G = 0: lambda_g {:.6}, onset {:.6}; G = 0.01: lambda_g {:.6}, onset {:.6}, omega2 {:?}, humps {:?}; trusted 2/3: lambda_g {:.6} onset {:.6}",
                lam(c.beta),
                lam(b0.beta_g),
                lam(b0.beta_cr()),
                lam(b1.beta_g),
                lam(on1),
                b1.omega2_at_g,
                b1.humps,
                lam(t.beta_g),
                lam(t.beta_cr())
            );
            assert!((b0.beta_g / c.beta - 1.0).abs() < 1e-6);
            assert!((b0.beta_cr() / b0.beta_g - 1.0).abs() < 1e-8);
            assert!((on1 / b0.beta_g - 1.0).abs() < 1e-8);
            assert!(b1.beta_g > on1 && b1.beta_g < 1.01 * on1);
            assert!((required_g(b1.omega2_at_g) - 0.01).abs() < 1e-6);
            if !clamped {
                assert!((lam(b1.beta_g) / 512.6 - 1.0).abs() < 3e-3);
            }
        }
    }

    /// The double-Fourier panel in its flat limit (Dowell's 512.6 at n = 1) and a steel
    /// cylinder (n = 16, the seed's Fig. 6 minimum): G = 0 gives the first coalescence of
    /// [`panel_flutter`] / [`shell_flutter`], G = 0.01 a β_g just above it.
    #[test]
    fn panel_and_shell_wrappers_match_first_coalescence() {
        let (e, nu, rho, h) = (1e7, 0.3, 2.5e-4, 0.1);
        let wall = Wall::isotropic(e, nu, rho, h);
        let g = PanelGeom::cylindrical(10.0, 10.0, 1e12);
        let (beta, n, _) = panel_flutter(&wall, &g, 4, 16).unwrap();
        let beta_max = 2.0 * beta;
        let (n0, b0) = panel_required_damping(&wall, &g, 4, 16, 0.0, beta_max, 1000).unwrap();
        let (n1, b1) = panel_required_damping(&wall, &g, 4, 16, 0.01, beta_max, 1000).unwrap();
        let d = rigidity(e, nu, h);
        println!(
            "flat panel: lambda_cr {:.5} (n {n}); G = 0: {:.5} (n {n0}); G = 0.01: lambda_g {:.5}, onset {:.5} (n {n1})",
            beta * 1e3 / d,
            b0.beta_g * 1e3 / d,
            b1.beta_g * 1e3 / d,
            b1.beta_cr() * 1e3 / d
        );
        assert_eq!((n0, n1), (n, n));
        assert!((b0.beta_g / beta - 1.0).abs() < 1e-6);
        assert!((b1.beta_cr() / b0.beta_g - 1.0).abs() < 1e-8);
        assert!(b1.beta_g > b1.beta_cr() && b1.beta_g < 1.01 * b1.beta_cr());

        let steel = Wall::isotropic(30e6, 0.3, 7.33e-4, 0.04);
        let cyl = ShellGeom {
            length: 40.0,
            r1: 20.0,
            semi_vertex_deg: 0.0,
            clamped: false,
        };
        let c = shell_flutter(&steel, &cyl, 16, 28).unwrap();
        let s0 =
            shell_required_damping(&steel, &cyl, 16, 28, 1.0, 0.0, 2.0 * c.beta, 1000).unwrap();
        let s1 =
            shell_required_damping(&steel, &cyl, 16, 28, 1.0, 0.01, 2.0 * c.beta, 1000).unwrap();
        println!(
            "cylinder n = 16: beta_cr {:.6}; G = 0: {:.6}; G = 0.01: beta_g {:.6}, onset {:.6}, humps {:?}",
            c.beta,
            s0.beta_g,
            s1.beta_g,
            s1.beta_cr(),
            s1.humps
        );
        assert!((s0.beta_g / c.beta - 1.0).abs() < 1e-6);
        assert!(s1.beta_g >= s1.beta_cr() && s1.beta_cr() >= s0.beta_g * (1.0 - 1e-8));
    }
}
