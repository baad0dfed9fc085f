//! The undamped coalescence search: march β from 0 with steps set by how fast the
//! eigenvalues of Ω² + β K̄a approach each other, bracket every change between real
//! and complex of a pair of trusted branches, and refine it on the pair's
//! discriminant.
//!
//! Near a coalescence at β* two eigenvalues behave as λ± ≈ λ* ± c √(β* − β), so the
//! discriminant d(β) = Re (λ+ − λ−)² is linear through its root: positive while the
//! pair is real and distinct, −4 (Im λ)² once it is complex. A safeguarded regula
//! falsi (Illinois) on d brackets β* to the requested precision in a few solves,
//! where bisection needs ≈ 20.
//!
//! A step that ends with every trusted branch in its old state can still span a whole
//! complex interval; a coupled pair that swapped order or whose discriminant may have
//! dipped below zero inside it shortens the step (`may_hide_interval`). The eigenvalues
//! come block by block where K̄a decouples ([`super::blocks`]), and branches are matched
//! within their block.
//!
//! Along the way it tracks the required damping g = |Im λ| / Re λ of every open interval
//! (formulation.md, "Required damping"): the boundary β_g is the first β where one
//! reaches the search's `g`, bracketed like the changes of state; each interval keeps
//! its peak g.
//!
//! The march is resumable ([`March::run`]): the mode-count loop stops it at β_g, and
//! the basis it settles on carries on from there to the final stop without marching
//! again from β = 0.

use super::blocks::BlockSolver;
use super::required_damping::{required_g, required_g_rate};
use super::result::{Coalescence, Divergence, Loci};
use super::tracking::match_branches;
use crate::eigen::nonsymmetric::{NonsymmetricWork, eigenvalues_into};
use crate::error::Result;
use faer::{Mat, MatMut, MatRef, c64};

/// Knobs of one search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CoalescenceSearch {
    /// Search limit.
    pub(crate) beta_max: f64,
    /// Relative precision of each refined boundary.
    pub(crate) refine_tolerance: f64,
    /// Keep the eigenvalue loci.
    pub(crate) record_loci: bool,
    /// Where to stop before the limit.
    pub(crate) stop: Stop,
    /// Branches at or above this index (the top of a truncated basis) are not trusted:
    /// their coalescences are truncation artefacts and are neither reported nor refined.
    pub(crate) trusted: usize,
    /// Structural damping g ≥ 0: β_g is the first β where an interval's required damping
    /// reaches it (0: the first onset of any interval).
    pub(crate) g: f64,
}

/// Step control of the march (all factors dimensionless; β in the units of the search).
///
/// The defaults trade eigenvalue solves against the risk of stepping over a short
/// interval; every value changes where the march samples β and so the last digits of a
/// refined boundary, not what it brackets.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct MarchOptions {
    /// Shortest step, relative to β: a hump narrower than this share of its β may be
    /// stepped over.
    pub min_step: f64,
    /// Shortest step near β = 0, relative to the search limit β_max.
    pub min_step_near_zero: f64,
    /// Longest step: β_max divided by this.
    pub steps_to_limit: f64,
    /// A step grows at most this many times over the last one.
    pub max_growth: f64,
    /// A step that holds a change of state is halved until it spans at most this share of
    /// β: across a long step the branches that change state (and their neighbours) cannot
    /// be told apart by continuity.
    pub event_step: f64,
    /// With a guide β (the previous mode count's β_g), a step that would pass one of these multiples of
    /// it ends there instead, so that the onset near the guide falls into a short step.
    pub guide_marks: [f64; 2],
    /// Share of the linear extrapolation's distance to where two real trusted branches
    /// meet that a step may take. Near a coalescence the gap closes as √(β* − β), so the
    /// linear prediction lies 2 (β* − β) ahead: ½ lands on β*.
    pub real_gap_share: f64,
    /// Share of the β a complex trusted pair needs, by linear extrapolation of Im λ, to
    /// close back onto the real axis that a step may take.
    pub complex_gap_share: f64,
    /// Share of the β at which the first- or second-order terms close a gap between two
    /// trusted modes that the first step from β = 0 may take (second order in β: piston
    /// theory leaves K̄a's diagonal nearly zero).
    pub first_step_share: f64,
    /// Multiple of the linear extrapolation's distance to the search's g that a step may
    /// take while an interval's required damping is below it: g grows as √(β − β_onset)
    /// past an onset, so the extrapolation undershoots and the crossing falls inside the
    /// next step or the one after it.
    pub g_step_factor: f64,
}

impl Default for MarchOptions {
    fn default() -> Self {
        Self {
            min_step: 1e-3,
            min_step_near_zero: 1e-6,
            steps_to_limit: 64.0,
            max_growth: 3.0,
            event_step: 0.05,
            guide_marks: [0.98, 1.02],
            real_gap_share: 0.5,
            complex_gap_share: 0.3,
            first_step_share: 0.3,
            g_step_factor: 2.0,
        }
    }
}

impl MarchOptions {
    /// Checks the knobs: finite and positive, `event_step` and the shares in (0, 1],
    /// `max_growth` ≥ 1.
    pub(crate) fn validate(&self) -> Result<()> {
        use crate::error::Error;
        let check = |key: &str, v: f64, ok: bool, want: &str| {
            if v.is_finite() && ok {
                Ok(())
            } else {
                Err(Error::invalid(
                    format!("flutter.march.{key}"),
                    v,
                    want.to_string(),
                ))
            }
        };
        for (key, v) in [
            ("min_step", self.min_step),
            ("min_step_near_zero", self.min_step_near_zero),
            ("steps_to_limit", self.steps_to_limit),
            ("g_step_factor", self.g_step_factor),
            ("guide_marks", self.guide_marks[0]),
            ("guide_marks", self.guide_marks[1]),
        ] {
            check(key, v, v > 0.0, "> 0")?;
        }
        for (key, v) in [
            ("event_step", self.event_step),
            ("real_gap_share", self.real_gap_share),
            ("complex_gap_share", self.complex_gap_share),
            ("first_step_share", self.first_step_share),
        ] {
            check(key, v, v > 0.0 && v <= 1.0, "in (0, 1]")?;
        }
        check(
            "max_growth",
            self.max_growth,
            self.max_growth >= 1.0,
            ">= 1",
        )
    }
}

/// When a search may end before its limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Stop {
    /// At β_g, where the required damping of an open interval first reaches the search's
    /// `g` (enough for the mode-count loop; the intervals on the way are recorded).
    AtG,
    /// At `extend` × β_g.
    PastG {
        /// Factor on β_g (≥ 1).
        extend: f64,
    },
    /// Only at the limit.
    Limit,
}

impl Stop {
    /// The β at which a search whose boundary is `crossing` may end.
    fn limit(&self, crossing: Option<&GCrossing>, beta_max: f64) -> f64 {
        let at = match (*self, crossing) {
            (Stop::AtG, Some(c)) => Some(c.beta),
            (Stop::PastG { extend }, Some(c)) => Some(extend * c.beta),
            _ => None,
        };
        at.map_or(beta_max, |b| b.min(beta_max))
    }
}

/// Where the required damping of an interval first reaches the search's g: β_g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GCrossing {
    /// β_g.
    pub(crate) beta: f64,
    /// The interval (index into [`March::found`]) whose pair reaches g.
    pub(crate) interval: usize,
    /// Its eigenvalue λ = ω² there (Im λ > 0).
    pub(crate) lam: c64,
}

/// Eigenvalues ω² of Ω² + β K̄a.
pub(crate) fn eigenvalues(omega2: &[f64], ka: MatRef<'_, f64>, beta: f64) -> Result<Vec<c64>> {
    let n = omega2.len();
    let mut a = Mat::zeros(n, n);
    solve_into(omega2, ka, beta, a.as_mut(), &mut NonsymmetricWork::new())
}

/// Eigenvalues ω² of Ω² + β K̄a, the matrix formed in `a` (n × n) and solved in
/// `work` by the eigenvalues-only QR of [`crate::eigen::nonsymmetric`].
fn solve_into(
    omega2: &[f64],
    ka: MatRef<'_, f64>,
    beta: f64,
    mut a: MatMut<'_, f64>,
    work: &mut NonsymmetricWork,
) -> Result<Vec<c64>> {
    for (j, &w) in omega2.iter().enumerate() {
        for i in 0..omega2.len() {
            a[(i, j)] = beta * ka[(i, j)];
        }
        a[(j, j)] += w;
    }
    let mut lam = Vec::with_capacity(omega2.len());
    eigenvalues_into(a.as_ref(), work, &mut lam)?;
    Ok(lam)
}

/// |Im λ| above this share of |λ| makes a branch complex ([`is_complex`]): round-off on
/// exactly decoupled or degenerate modes stays far below it, and the interval of a pair
/// just past its onset (|Im λ| ∝ √(β − β*)) is above it within a refine tolerance.
pub(super) const COMPLEX_SHARE: f64 = 1e-7;

/// Relative gap of two natural ω² below which a pair is degenerate at β = 0: one that
/// turns complex at once (the helical pair of an angle-ply shell of revolution) has no
/// onset of its own. Such pairs are equal to round-off of the eigen-solver; distinct
/// modes of a discretised structure lie orders of magnitude further apart.
pub(super) const DEGENERATE_GAP: f64 = 1e-6;

/// Whether natural ω² `a` and `b` are one degenerate value ([`DEGENERATE_GAP`]).
pub(super) fn is_degenerate(a: f64, b: f64) -> bool {
    (b - a).abs() <= DEGENERATE_GAP * a.abs().max(b.abs())
}

/// Two ω² closer than this share of the largest |λ| are one (degenerate) value: their
/// gap is round-off and cannot be extrapolated.
const ROUND_OFF_GAP: f64 = 1e-10;

/// The shortest step [`March::accept`] divides by, relative to β_max: a guard against a
/// zero-length step, far below any step the march takes.
const MIN_DIVISOR_STEP: f64 = 1e-12;

/// A refined peak g is kept only up to this multiple of the largest sample: a vertex
/// whose g rises further matched the wrong eigenvalue.
const PEAK_MAX_RISE: f64 = 2.0;

/// |Im λ| at or below this share of the largest |λ| is round-off of the eigen-solve
/// (its backward error is of the order of machine precision times the matrix norm):
/// a guard under [`COMPLEX_SHARE`] for the lowest branches of a wide basis.
const ROUND_OFF_IM: f64 = 1e-12;

/// The largest |λ|: the scale of the eigen-solve's round-off ([`is_complex`]).
pub(super) fn complex_scale(lam: &[c64]) -> f64 {
    lam.iter().map(|z| z.norm()).fold(0.0, f64::max)
}

/// Whether a branch is complex: |Im λ| above [`COMPLEX_SHARE`] of its own |λ| and above
/// round-off ([`ROUND_OFF_IM`] of `scale`, the largest |λ|). Relative to its own |λ|, so
/// that a wide basis (a ring's in-plane modes reach ω² 10⁵ × the flutter pair's) does not
/// raise the bar of its lowest pairs and find their onset late.
pub(super) fn is_complex(z: c64, scale: f64) -> bool {
    let im = z.im.abs();
    im > COMPLEX_SHARE * z.norm() && im > ROUND_OFF_IM * scale
}

/// Which branches are complex.
fn complex_state(lam: &[c64]) -> Vec<bool> {
    let scale = complex_scale(lam);
    lam.iter().map(|&z| is_complex(z, scale)).collect()
}

fn predict(lam: &[c64], dlam: &[c64], step: f64) -> Vec<c64> {
    lam.iter().zip(dlam).map(|(l, d)| l + d * step).collect()
}

/// Largest safe step: [`MarchOptions::real_gap_share`] of the β at which the linear
/// extrapolation of two real trusted branches meets, or
/// [`MarchOptions::complex_gap_share`] of the β a complex trusted pair needs to close
/// back onto the real axis. Pairs closer than round-off (degenerate modes) cannot be
/// extrapolated and are left out.
fn safe_step(
    lam: &[c64],
    dlam: &[c64],
    state: &[bool],
    trusted: usize,
    opts: &MarchOptions,
) -> f64 {
    let t = trusted.min(lam.len());
    let scale = lam.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut step = f64::INFINITY;
    for i in 0..t {
        if state[i] {
            let rate = -dlam[i].im * lam[i].im.signum();
            if rate > 0.0 {
                step = step.min(opts.complex_gap_share * lam[i].im.abs() / rate);
            }
            continue;
        }
        for j in i + 1..t {
            if state[j] {
                continue;
            }
            let gap = lam[j].re - lam[i].re;
            if gap.abs() <= ROUND_OFF_GAP * scale {
                continue;
            }
            let closing = -(dlam[j].re - dlam[i].re) * gap.signum();
            if closing > 0.0 {
                step = step.min(opts.real_gap_share * gap.abs() / closing);
            }
        }
    }
    step
}

/// The first step from β = 0. Piston theory gives K̄a a (nearly) zero diagonal, so
/// λi(β) ≈ ωi² + β K̄a_ii + β² Σ_j K̄a_ij K̄a_ji / (ωi² − ωj²) moves at second order
/// and the linear rule of [`safe_step`] sees nothing: [`MarchOptions::first_step_share`]
/// of the β at which the first- or second-order terms close a gap between two trusted
/// modes.
fn first_step(omega2: &[f64], ka: MatRef<'_, f64>, trusted: usize, opts: &MarchOptions) -> f64 {
    let n = omega2.len();
    let t = trusted.min(n);
    let scale = omega2.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let curv: Vec<f64> = (0..t)
        .map(|i| {
            (0..n)
                .filter(|&j| (omega2[i] - omega2[j]).abs() > ROUND_OFF_GAP * scale)
                .map(|j| ka[(i, j)] * ka[(j, i)] / (omega2[i] - omega2[j]))
                .sum()
        })
        .collect();
    let mut step = f64::INFINITY;
    for i in 0..t {
        for j in i + 1..t {
            let gap = omega2[j] - omega2[i];
            if gap.abs() <= ROUND_OFF_GAP * scale {
                continue;
            }
            let slope = -(ka[(j, j)] - ka[(i, i)]) * gap.signum();
            let accel = -(curv[j] - curv[i]) * gap.signum();
            if slope > 0.0 {
                step = step.min(opts.first_step_share * gap.abs() / slope);
            }
            if accel > 0.0 {
                step = step.min(opts.first_step_share * (gap.abs() / accel).sqrt());
            }
        }
    }
    step
}

/// A change of state of one pair of branches inside a step.
#[derive(Debug, Clone, Copy)]
struct Event {
    pair: (usize, usize),
    onset: bool,
}

/// Where an event was refined to: the first β of the new state and the eigenvalues
/// there (tracked; where K̄a decouples, the probes solve the pair's block alone).
struct Refined {
    hi: f64,
    lam_hi: Vec<c64>,
    event: Event,
    /// Only the pair's block was solved at `hi` (the other entries are predictions).
    partial: bool,
}

/// A coalescence march over Ω² + β K̄a, resumable with another stop rule.
#[derive(Debug, Clone)]
pub(crate) struct March {
    omega2: Vec<f64>,
    ka: Mat<f64>,
    search: CoalescenceSearch,
    opts: MarchOptions,
    beta: f64,
    lam: Vec<c64>,
    dlam: Vec<c64>,
    state: Vec<bool>,
    found: Vec<Coalescence>,
    open: Vec<usize>,
    /// Zero crossings of real trusted branches (static divergence), in order of β.
    diverged: Vec<Divergence>,
    loci: Loci,
    solves: usize,
    last_step: f64,
    /// Where the first onset is expected (see [`March::guide`]).
    guide: Option<f64>,
    /// β_g, once found.
    crossing: Option<GCrossing>,
    /// (interval, peak g, its β) of the intervals open at β_g, as they stood there.
    peaks_at_g: Vec<(usize, f64, f64)>,
    /// (β, g, λ) samples of each open interval (index of `found`), for its peak.
    trace: Vec<Vec<(f64, f64, c64)>>,
    /// The eigenvalue solves, block by block where K̄a decouples.
    solver: BlockSolver,
}

impl March {
    /// A march at β = 0 on the basis (Ω², K̄a) with the default [`MarchOptions`].
    #[cfg(test)]
    pub(crate) fn new(omega2: &[f64], ka: MatRef<'_, f64>, search: &CoalescenceSearch) -> Self {
        Self::with_options(omega2, ka, search, &MarchOptions::default())
    }

    /// A march at β = 0 on the basis (Ω², K̄a), its steps controlled by `opts`.
    pub(crate) fn with_options(
        omega2: &[f64],
        ka: MatRef<'_, f64>,
        search: &CoalescenceSearch,
        opts: &MarchOptions,
    ) -> Self {
        let n = omega2.len();
        let lam: Vec<c64> = omega2.iter().map(|&w| c64::new(w, 0.0)).collect();
        let mut loci = Loci::default();
        if search.record_loci {
            loci.push(0.0, &lam);
        }
        Self {
            omega2: omega2.to_vec(),
            ka: ka.to_owned(),
            search: *search,
            opts: *opts,
            beta: 0.0,
            dlam: (0..n).map(|i| c64::new(ka[(i, i)], 0.0)).collect(),
            lam,
            state: vec![false; n],
            found: Vec::new(),
            open: Vec::new(),
            diverged: Vec::new(),
            loci,
            solves: 0,
            last_step: 0.0,
            guide: None,
            crossing: None,
            peaks_at_g: Vec::new(),
            trace: Vec::new(),
            solver: BlockSolver::new(ka),
        }
    }

    /// Coalescences found so far, in order of onset.
    pub(crate) fn found(&self) -> &[Coalescence] {
        &self.found
    }

    /// Static divergences found so far (a real branch ω² through zero), in order of β.
    pub(crate) fn divergences(&self) -> &[Divergence] {
        &self.diverged
    }

    /// β_g, once the march has passed it.
    pub(crate) fn crossing(&self) -> Option<&GCrossing> {
        self.crossing.as_ref()
    }

    /// The peak g (and its β) of each interval open at β_g over its part below β_g:
    /// (index into [`March::found`], peak g, β).
    pub(crate) fn peaks_at_g(&self) -> &[(usize, f64, f64)] {
        &self.peaks_at_g
    }

    /// The β reached.
    pub(crate) fn beta(&self) -> f64 {
        self.beta
    }

    /// Eigenvalue solves spent so far.
    #[cfg(test)]
    pub(crate) fn solves(&self) -> usize {
        self.solves
    }

    /// The coalescences (the peaks of open intervals refined) and the loci.
    pub(crate) fn finish(mut self) -> Result<(Vec<Coalescence>, Loci)> {
        for k in self.open.clone() {
            self.refine_peak(k)?;
        }
        Ok((self.found, self.loci))
    }

    /// The eigenvalues at `beta`, entry i continuing branch i from its prediction
    /// `pred[i]`; each block's eigenvalues are matched to its own branches only (an
    /// eigenvalue of one block cannot continue a branch of another).
    fn tracked(&mut self, beta: f64, pred: &[c64]) -> Result<Vec<c64>> {
        self.solves += 1;
        let lam = self
            .solver
            .eigenvalues(&self.omega2, self.ka.as_ref(), beta)?;
        let groups = self.solver.groups();
        if groups.len() == 1 {
            return Ok(match_branches(pred, &lam));
        }
        let mut out = vec![c64::new(0.0, 0.0); lam.len()];
        let mut start = 0;
        for g in groups {
            let p: Vec<c64> = g.iter().map(|&i| pred[i]).collect();
            let m = match_branches(&p, &lam[start..start + g.len()]);
            for (&i, z) in g.iter().zip(m) {
                out[i] = z;
            }
            start += g.len();
        }
        Ok(out)
    }

    /// As [`March::tracked`] on block `k` alone: its branches solved and matched, every
    /// other entry left at its prediction.
    fn tracked_block(&mut self, k: usize, beta: f64, pred: &[c64]) -> Result<Vec<c64>> {
        self.solves += 1;
        let lam = self
            .solver
            .block_eigenvalues(k, &self.omega2, self.ka.as_ref(), beta)?;
        let g = &self.solver.groups()[k];
        let p: Vec<c64> = g.iter().map(|&i| pred[i]).collect();
        let mut out = pred.to_vec();
        for (&i, z) in g.iter().zip(match_branches(&p, &lam)) {
            out[i] = z;
        }
        Ok(out)
    }

    /// The block of the pair (a, b) when K̄a decouples and both lie in it: its events
    /// and its g are refined on that block alone.
    fn pair_block(&self, (a, b): (usize, usize)) -> Option<usize> {
        let k = self.solver.block_of(a);
        (self.solver.blocks() > 1 && self.solver.block_of(b) == k).then_some(k)
    }

    /// Whether a complex interval of a coupled pair of trusted branches may lie wholly
    /// inside the step of length `h` to `new`, real at both ends. Two branches of one
    /// block cannot pass each other and stay real (they meet and turn complex, or veer
    /// apart), so a pair that changed order did one of the two inside the step, and
    /// the step cannot tell which (a clamped [0] plate's modes 3–4 are complex on
    /// 103.6 < β < 132, inside a step from 35 to 141 that is otherwise plain). A pair in
    /// its order may also have dipped under: its discriminant D = (λj − λi)², smooth
    /// through a coalescence and negative inside, is modelled by the quadratic through
    /// D and D′ at the start and D at the end, and an interior minimum below zero says
    /// so. Branches of different blocks cross freely and are not looked at.
    fn may_hide_interval(&self, new: &[c64], h: f64) -> bool {
        let t = self.search.trusted.min(new.len());
        let scale = complex_scale(new);
        let real = |k: usize| k < t && !self.state[k] && !is_complex(new[k], scale);
        for g in self.solver.groups() {
            let idx: Vec<usize> = g.iter().copied().filter(|&k| real(k)).collect();
            for (a, &i) in idx.iter().enumerate() {
                for &j in &idx[a + 1..] {
                    let g0 = self.lam[j].re - self.lam[i].re;
                    let g1 = new[j].re - new[i].re;
                    if g0 * g1 < 0.0 {
                        return true;
                    }
                    let d0 = g0 * g0;
                    let d0p = 2.0 * g0 * (self.dlam[j].re - self.dlam[i].re);
                    let c = (g1 * g1 - d0 - d0p * h) / (h * h);
                    if c > 0.0 && d0p < 0.0 {
                        let tm = -d0p / (2.0 * c);
                        if tm < h && d0 + d0p * tm + c * tm * tm < 0.0 {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    /// Expects the first onset near `beta` (the mode-count loop passes the previous
    /// count's β_g, which adding modes moves little): a step that would pass one of the
    /// [`MarchOptions::guide_marks`] × `beta` ends there instead, and the refinement of a
    /// bracket that holds `beta` probes it first. Steps only get shorter and the bracket
    /// logic is unchanged, so the onset is the unguided one to the refine tolerance
    /// (`guide_probes_the_bracket_first`); the march saves the halvings of a step over
    /// the onset, and the refinement starts next to the root.
    pub(crate) fn guide(&mut self, beta: f64) {
        self.guide = (beta.is_finite() && beta > 0.0).then_some(beta);
    }

    /// Number of decoupled blocks of Ω² + β K̄a the solves work on.
    #[cfg(test)]
    pub(crate) fn blocks(&self) -> usize {
        self.solver.blocks()
    }

    /// Marches on until `stop` (given what has been found so far) or the limit.
    pub(crate) fn run(&mut self, stop: Stop) -> Result<()> {
        let (s, o) = (self.search, self.opts);
        // Steps between `min_step` β (`min_step_near_zero` β_max near 0) and
        // β_max / `steps_to_limit`, each at most `max_growth` × the last.
        let dmax = s.beta_max / o.steps_to_limit;
        let mut limit = stop.limit(self.crossing.as_ref(), s.beta_max);
        while self.beta < limit {
            let dmin = (o.min_step * self.beta)
                .max(o.min_step_near_zero * s.beta_max)
                .min(dmax);
            let rule = if self.beta == 0.0 {
                first_step(&self.omega2, self.ka.as_ref(), s.trusted, &o)
            } else {
                safe_step(&self.lam, &self.dlam, &self.state, s.trusted, &o)
                    .min(o.max_growth * self.last_step)
                    .min(self.g_step())
            };
            let mut step = rule.clamp(dmin, dmax).min(limit - self.beta);
            if let Some(g) = self.guide {
                let mark = o
                    .guide_marks
                    .map(|f| f * g)
                    .into_iter()
                    .find(|&m| self.beta < m - dmin && self.beta + step > m);
                if let Some(m) = mark {
                    step = m - self.beta;
                }
            }
            // A step over a change of state is halved until it spans at most `event_step`
            // × β.
            let (nb, new, events) = loop {
                let nb = self.beta + step;
                let new = self.tracked(nb, &predict(&self.lam, &self.dlam, step))?;
                let events = self.events(&new, &complex_state(&new));
                // Also with an event in the step: another pair may hide an earlier one.
                if self.beta > 0.0 && 0.5 * step >= dmin && self.may_hide_interval(&new, step) {
                    step *= 0.5;
                    continue;
                }
                if events.is_empty()
                    || self.beta == 0.0
                    || step <= o.event_step * self.beta
                    || 0.5 * step < dmin
                {
                    break (nb, new, events);
                }
                step *= 0.5;
            };
            let events = if self.beta == 0.0 {
                self.open_from_zero(events)
            } else {
                events
            };
            // Refine every event of the step; the earliest one ends it (none: a plain step).
            let mut first: Option<Refined> = None;
            for ev in events {
                let r = self.refine(ev, nb, &new)?;
                if first.as_ref().is_none_or(|f| r.hi < f.hi) {
                    first = Some(r);
                }
            }
            let Some(mut r) = first else {
                self.find_divergence(nb, &new)?;
                self.check_g(nb, &new)?;
                self.accept(nb, new);
                limit = stop.limit(self.crossing.as_ref(), s.beta_max);
                continue;
            };
            if r.partial {
                // The step ends at the refined change of state: every block there.
                r.lam_hi = self.tracked(r.hi, &r.lam_hi)?;
            }
            let (a, b) = r.event.pair;
            // The intervals open before the event, up to it.
            self.check_g(r.hi, &r.lam_hi)?;
            if r.event.onset {
                let omega = r.lam_hi[a].re.max(0.0).sqrt();
                let c = Coalescence::opened((a, b), r.hi, omega);
                self.found.push(c);
                self.trace.push(vec![(r.hi, 0.0, r.lam_hi[a])]);
                let k = self.found.len() - 1;
                self.open.push(k);
                // With g = 0 the boundary is the first onset of a pair meeting at ω² > 0.
                if s.g <= 0.0 && omega > 0.0 && self.crossing.is_none() {
                    self.crossing = Some(GCrossing {
                        beta: r.hi,
                        interval: k,
                        lam: r.lam_hi[a],
                    });
                    self.peaks_at_g = self.peaks_below(r.hi);
                }
            } else if let Some(pos) = self
                .open
                .iter()
                .position(|&k| self.found[k].modes0 == (a, b))
            {
                let k = self.open.remove(pos);
                self.found[k].beta_end = Some(r.hi);
                self.refine_peak(k)?;
            }
            self.find_divergence(r.hi, &r.lam_hi)?;
            self.accept(r.hi, r.lam_hi);
            limit = stop.limit(self.crossing.as_ref(), s.beta_max);
        }
        Ok(())
    }

    /// Opens at β = 0⁺ the intervals of the onsets of the first step whose pair is
    /// degenerate at β = 0 ([`DEGENERATE_GAP`]; the helical pair of an angle-ply shell of
    /// revolution): such a pair turns complex at once, with no onset to bracket (the
    /// bracket would close on 0 only as far as round-off lets it tell complex from real).
    /// Returns the other events. With g = 0 the boundary would be 0⁺ itself: such pairs
    /// are then bracketed like the others.
    fn open_from_zero(&mut self, events: Vec<Event>) -> Vec<Event> {
        if self.search.g <= 0.0 {
            return events;
        }
        let (degenerate, rest): (Vec<Event>, Vec<Event>) = events.into_iter().partition(|e| {
            let (a, b) = (self.omega2[e.pair.0], self.omega2[e.pair.1]);
            e.onset && is_degenerate(a, b)
        });
        for e in degenerate {
            let lam0 = c64::new(self.omega2[e.pair.0], 0.0);
            self.found
                .push(Coalescence::opened(e.pair, 0.0, lam0.re.max(0.0).sqrt()));
            self.trace.push(vec![(0.0, 0.0, lam0)]);
            self.open.push(self.found.len() - 1);
        }
        rest
    }

    /// The longest step over which no open interval's required damping can pass the
    /// search's g unseen: [`MarchOptions::g_step_factor`] × the linear extrapolation's
    /// distance to it. Unlimited once β_g is known.
    fn g_step(&self) -> f64 {
        let g = self.search.g;
        if g <= 0.0 || self.crossing.is_some() {
            return f64::INFINITY;
        }
        let mut step = f64::INFINITY;
        for &k in &self.open {
            let i = self.found[k].modes0.0;
            let (lam, dlam) = (self.lam[i], self.dlam[i]);
            let now = required_g(lam);
            if lam.re <= 0.0 || now >= g {
                continue;
            }
            let rate = required_g_rate(lam, dlam);
            if rate > 0.0 {
                step = step.min(self.opts.g_step_factor * (g - now) / rate);
            }
        }
        step
    }

    /// The step to `beta` (tracked eigenvalues `new`): samples every open interval's
    /// required damping there, and brackets β_g when one passes the search's g inside the
    /// step (the earliest, refined to the refine tolerance on g − g_s, on the pair's block).
    fn check_g(&mut self, beta: f64, new: &[c64]) -> Result<()> {
        let g = self.search.g;
        let mut first: Option<GCrossing> = None;
        for k in self.open.clone() {
            let (a, b) = self.found[k].modes0;
            let now = required_g(new[a]);
            self.trace[k].push((beta, now, new[a]));
            let c = &mut self.found[k];
            if now > c.peak_g {
                c.peak_g = now;
                c.beta_peak = beta;
            }
            let meets = g > 0.0 && self.crossing.is_none() && c.omega > 0.0 && now >= g;
            if !meets {
                continue;
            }
            let block = self.pair_block((a, b));
            let side = |m: &[c64]| {
                let x = required_g(m[a]) - g;
                (x >= 0.0, x.abs())
            };
            let lo = (self.beta, self.lam.clone(), side(&self.lam).1);
            let hi = (beta, new.to_vec(), -side(new).1);
            let probe = self.guide.filter(|&p| p > self.beta && p < beta);
            let (x, lam_x) = self.bracket(block, lo, hi, probe, side)?;
            if first.as_ref().is_none_or(|f| x < f.beta) {
                first = Some(GCrossing {
                    beta: x,
                    interval: k,
                    lam: c64::new(lam_x[a].re, lam_x[a].im.abs()),
                });
            }
        }
        if let Some(x) = first {
            self.crossing = first;
            self.peaks_at_g = self.peaks_below(x.beta);
        }
        Ok(())
    }

    /// (interval, peak g, β) of every open interval up to `beta`: over its samples below
    /// it and its g at `beta`, interpolated linearly between the samples around it.
    fn peaks_below(&self, beta: f64) -> Vec<(usize, f64, f64)> {
        self.open
            .iter()
            .map(|&k| {
                let t = &self.trace[k];
                let below = t.iter().filter(|s| s.0 <= beta);
                let mut best = below
                    .max_by(|x, y| x.1.total_cmp(&y.1))
                    .map_or((0.0, self.found[k].beta_onset), |s| (s.1, s.0));
                let j = t.partition_point(|s| s.0 <= beta);
                if j > 0 && j < t.len() {
                    let ((b0, g0, _), (b1, g1, _)) = (t[j - 1], t[j]);
                    let at = g0 + (g1 - g0) * (beta - b0) / (b1 - b0);
                    if at.is_finite() && at > best.0 {
                        best = (at, beta);
                    }
                }
                (k, best.0, best.1)
            })
            .collect()
    }

    /// Refines the peak g of interval `k` from its samples: the vertex of the parabola
    /// through the largest sample and its neighbours, solved on the pair's block (kept
    /// when higher). The samples are dropped.
    fn refine_peak(&mut self, k: usize) -> Result<()> {
        let samples = std::mem::take(&mut self.trace[k]);
        let Some(j) = (0..samples.len()).max_by(|&x, &y| samples[x].1.total_cmp(&samples[y].1))
        else {
            return Ok(());
        };
        if j == 0 || j + 1 >= samples.len() {
            return Ok(());
        }
        let ((x0, y0, _), (x1, y1, l1), (x2, y2, _)) = (samples[j - 1], samples[j], samples[j + 1]);
        let den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0);
        if !(den.abs() > 0.0 && y1.is_finite()) {
            return Ok(());
        }
        let x = x1 - 0.5 * ((x1 - x0).powi(2) * (y1 - y2) - (x1 - x2).powi(2) * (y1 - y0)) / den;
        if !(x > x0 && x < x2) {
            return Ok(());
        }
        let (a, b) = self.found[k].modes0;
        let lam = match self.pair_block((a, b)) {
            Some(blk) => self
                .solver
                .block_eigenvalues(blk, &self.omega2, self.ka.as_ref(), x)?,
            None => self.solver.eigenvalues(&self.omega2, self.ka.as_ref(), x)?,
        };
        self.solves += 1;
        // The pair's eigenvalue at the vertex: the complex one nearest to the sample's.
        let target = c64::new(l1.re, l1.im.abs());
        let best = lam
            .into_iter()
            .filter(|z| z.im > 0.0)
            .min_by(|p, q| (*p - target).norm().total_cmp(&(*q - target).norm()))
            .map(required_g);
        if let Some(gv) = best
            && gv > self.found[k].peak_g
            && gv <= PEAK_MAX_RISE * y1
        {
            self.found[k].peak_g = gv;
            self.found[k].beta_peak = x;
        }
        Ok(())
    }

    /// Records every trusted branch that is real at both ends of the step to `beta`
    /// (eigenvalues `new`) and whose ω² passes from > 0 to ≤ 0 inside it: static
    /// divergence, K + β Ka singular. The root is refined to the refine tolerance by
    /// Illinois regula falsi on ω² itself, which is smooth (and nearly linear) through
    /// it, on the branch's block alone.
    fn find_divergence(&mut self, beta: f64, new: &[c64]) -> Result<()> {
        let t = self.search.trusted.min(new.len());
        let scale = complex_scale(new);
        let crossing: Vec<usize> = (0..t)
            .filter(|&i| {
                !self.state[i]
                    && !is_complex(new[i], scale)
                    && self.lam[i].re > 0.0
                    && new[i].re <= 0.0
            })
            .collect();
        for i in crossing {
            let block = (self.solver.blocks() > 1).then(|| self.solver.block_of(i));
            let lo = (self.beta, self.lam.clone(), self.lam[i].re);
            let hi = (beta, new.to_vec(), new[i].re);
            let (hi, _) = self.bracket(block, lo, hi, None, |m| (m[i].re <= 0.0, m[i].re.abs()))?;
            self.diverged.push(Divergence {
                branch: i,
                mode: i + 1,
                beta: hi,
            });
        }
        self.diverged.sort_by(|a, b| a.beta.total_cmp(&b.beta));
        Ok(())
    }

    /// Takes the step to `beta` with tracked eigenvalues `new`.
    fn accept(&mut self, beta: f64, new: Vec<c64>) {
        let h = (beta - self.beta).max(self.search.beta_max * MIN_DIVISOR_STEP);
        self.last_step = h;
        self.dlam = new
            .iter()
            .zip(&self.lam)
            .map(|(a, b)| (a - b) / h)
            .collect();
        self.beta = beta;
        self.state = complex_state(&new);
        self.lam = new;
        if self.search.record_loci {
            self.loci.push(self.beta, &self.lam);
        }
    }

    /// The changes of state from `self.state` to `new_state` that matter: onsets of
    /// pairs of trusted branches and ends of intervals already reported.
    fn events(&self, new: &[c64], new_state: &[bool]) -> Vec<Event> {
        let n = new.len();
        let onset: Vec<usize> = (0..n).filter(|&i| new_state[i] && !self.state[i]).collect();
        let ended: Vec<usize> = (0..n).filter(|&i| !new_state[i] && self.state[i]).collect();
        let mut out = Vec::new();
        for pair in pairs(&onset, new, &self.omega2) {
            if pair.1 < self.search.trusted {
                out.push(Event { pair, onset: true });
            }
        }
        for pair in pairs(&ended, &self.lam, &self.omega2) {
            if self.open.iter().any(|&k| self.found[k].modes0 == pair) {
                out.push(Event { pair, onset: false });
            }
        }
        out
    }

    /// Safeguarded Illinois regula falsi on a bracket of a change of state, to the refine
    /// tolerance: `lo` and `hi` are (β, tracked eigenvalues, f) with f > 0 on the old
    /// side and f < 0 on the new one; `side(λ)` says whether eigenvalues λ are on the new
    /// side and gives |f| there. `probe` is tried first; the probes solve block `block`
    /// alone when given. Returns the first β of the new state and its eigenvalues.
    fn bracket(
        &mut self,
        block: Option<usize>,
        lo: (f64, Vec<c64>, f64),
        hi: (f64, Vec<c64>, f64),
        mut probe: Option<f64>,
        side: impl Fn(&[c64]) -> (bool, f64),
    ) -> Result<(f64, Vec<c64>)> {
        let tol = self.search.refine_tolerance;
        let ((mut lo, mut lam_lo, mut f_lo), (mut hi, mut lam_hi, mut f_hi)) = (lo, hi);
        let mut last = 0i8;
        while hi - lo > tol * hi {
            let pad = 0.5 * tol * hi;
            let x = if let Some(g) = probe.take() {
                g
            } else if f_lo > 0.0 && f_hi < 0.0 {
                lo + (hi - lo) * f_lo / (f_lo - f_hi)
            } else {
                0.5 * (lo + hi)
            };
            let x = x.clamp(lo + pad, hi - pad);
            let t = (x - lo) / (hi - lo);
            let pred: Vec<c64> = lam_lo
                .iter()
                .zip(&lam_hi)
                .map(|(l, h)| l + (h - l) * t)
                .collect();
            let m = match block {
                Some(k) => self.tracked_block(k, x, &pred)?,
                None => self.tracked(x, &pred)?,
            };
            let (new, fx) = side(&m);
            if new {
                hi = x;
                lam_hi = m;
                f_hi = -fx;
                if last == 1 {
                    f_lo *= 0.5;
                }
                last = 1;
            } else {
                lo = x;
                lam_lo = m;
                f_lo = fx;
                if last == -1 {
                    f_hi *= 0.5;
                }
                last = -1;
            }
        }
        Ok((hi, lam_hi))
    }

    /// Brackets the change of state of `ev.pair` inside (β, nb] to the refine
    /// tolerance by Illinois regula falsi on the pair's discriminant, the bracket kept
    /// by the pair's state (real or complex) at each probe.
    fn refine(&mut self, ev: Event, nb: f64, lam_nb: &[c64]) -> Result<Refined> {
        let (a, b) = ev.pair;
        let block = self.pair_block(ev.pair);
        let disc = |l: &[c64]| {
            let d = l[a] - l[b];
            (d * d).re
        };
        // The pair is in its new state when both branches are complex (onset) or both
        // real (end).
        let is_new = |l: &[c64]| {
            let scale = complex_scale(l);
            let c = (is_complex(l[a], scale), is_complex(l[b], scale));
            if ev.onset { c.0 && c.1 } else { !c.0 && !c.1 }
        };
        let probe = self.guide.filter(|&g| g > self.beta && g < nb);
        // |f| on either side; f > 0 on the old side, < 0 on the new one.
        let sign = if ev.onset { 1.0 } else { -1.0 };
        let lo = (self.beta, self.lam.clone(), (sign * disc(&self.lam)).abs());
        let hi = (nb, lam_nb.to_vec(), -(sign * disc(lam_nb)).abs());
        let (hi, lam_hi) = self.bracket(block, lo, hi, probe, |m| {
            (is_new(m), (sign * disc(m)).abs())
        })?;
        Ok(Refined {
            hi,
            lam_hi,
            event: ev,
            partial: block.is_some() && hi != nb,
        })
    }
}

/// Every coalescence interval of Ω² + β K̄a for 0 < β ≤ beta_max, in order of onset.
#[cfg(test)]
pub(crate) fn coalescences(
    omega2: &[f64],
    ka: MatRef<'_, f64>,
    s: &CoalescenceSearch,
) -> Result<(Vec<Coalescence>, Loci)> {
    let mut m = March::new(omega2, ka, s);
    m.run(s.stop)?;
    m.finish()
}

/// Groups branches that changed state together into conjugate pairs (ascending).
fn pairs(idx: &[usize], lam: &[c64], omega2: &[f64]) -> Vec<(usize, usize)> {
    let mut left: Vec<usize> = idx.to_vec();
    let mut out = Vec::new();
    while let Some(a) = left.pop() {
        if left.is_empty() {
            break;
        }
        let dist = |b: usize| (lam[b] - lam[a].conj()).norm();
        let best = left.iter().map(|&b| dist(b)).fold(f64::INFINITY, f64::min);
        // Two copies of one coalescence (a mirror-symmetric wall's mode and its rotation,
        // uncoupled) give the same conjugate twice: of the partners as close as the best,
        // the one not degenerate with `a` at β = 0 is its coalescence partner.
        let tie = best + ROUND_OFF_IM * lam[a].norm();
        let k = left
            .iter()
            .position(|&b| dist(b) <= tie && !is_degenerate(omega2[a], omega2[b]))
            .or_else(|| left.iter().position(|&b| dist(b) <= tie))
            .expect("non-empty");
        let b = left.remove(k);
        out.push((a.min(b), a.max(b)));
    }
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two modes coupled antisymmetrically: Ω² = diag(1, 4), K̄a = [[0, 1], [−1, 0]];
    /// λ = 2.5 ± √(2.25 − β²) coalesces at β* = 1.5 exactly. K̄a and a search to β = 10
    /// refined to 1e-9.
    fn antisymmetric_pair() -> (Mat<f64>, CoalescenceSearch) {
        let ka = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (1, 0) => -1.0,
            _ => 0.0,
        });
        let s = CoalescenceSearch {
            beta_max: 10.0,
            refine_tolerance: 1e-9,
            record_loci: false,
            stop: Stop::Limit,
            trusted: 2,
            g: 0.0,
        };
        (ka, s)
    }

    /// The pair of [`antisymmetric_pair`]: onset at 1.5 to the tolerance.
    #[test]
    fn two_mode_coalescence_is_refined_to_tolerance() {
        let (ka, s) = antisymmetric_pair();
        let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &s);
        m.run(Stop::AtG).unwrap();
        let found = m.found().to_vec();
        assert_eq!(found.len(), 1);
        let c = &found[0];
        assert_eq!(c.modes0, (0, 1));
        assert!((c.beta_onset - 1.5).abs() <= 2e-9 * 1.5, "{}", c.beta_onset);
        assert!((c.omega - 2.5f64.sqrt()).abs() < 1e-3);
        assert!(
            m.solves() < 60,
            "{} eigenvalue solves for one onset",
            m.solves()
        );
        // Resuming to the limit finds nothing more (the pair stays complex).
        m.run(Stop::Limit).unwrap();
        assert_eq!(m.found().len(), 1);
        assert_eq!(m.beta(), 10.0);
    }

    /// β_g of [`antisymmetric_pair`]: past β* = 1.5, λ = 2.5 ± i √(β² − 2.25), so g =
    /// √(β² − 2.25) / 2.5 and β_g = √(2.25 + (2.5 g)²), refined to the tolerance; the
    /// onset is unchanged, and g = 0 gives β_g at the onset.
    #[test]
    fn beta_g_of_two_modes_is_the_closed_form() {
        let (ka, s) = antisymmetric_pair();
        for g in [0.0, 0.01, 0.05, 0.3] {
            let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &CoalescenceSearch { g, ..s });
            m.run(Stop::AtG).unwrap();
            let x = *m.crossing().expect("beta_g");
            let want = (2.25 + (2.5 * g) * (2.5 * g)).sqrt();
            assert!(
                (x.beta - want).abs() <= 3e-9 * want,
                "g {g}: {} vs {want}",
                x.beta
            );
            if g > 0.0 {
                assert!((required_g(x.lam) - g).abs() <= 1e-6 * g, "{:?}", x.lam);
            }
            assert!((m.found()[x.interval].beta_onset - 1.5).abs() <= 3e-9);
            assert!(m.beta() >= x.beta);
        }
    }

    /// A hump below g is passed with its peak: [[1, β], [−β, 4 − β/1.2]]… the interval of
    /// [`interval_end_is_refined`] (complex on (0.5, 1.5), Re λ = 2.5 − 2β, λ = Re ± i
    /// √(−d)/2 with d = 9 − 24β + 12β²) has g(β) = √(−d) / (2 (2.5 − 2β)); its peak on the
    /// interval is refined within 1e-3 of a dense scan, and a g above the peak passes it
    /// while one below it stops on it.
    #[test]
    fn hump_peak_is_measured_and_passed_below_g() {
        let ka = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (1, 0) => -1.0,
            (1, 1) => -4.0,
            _ => 0.0,
        });
        let g_of = |b: f64| {
            let d = 9.0 - 24.0 * b + 12.0 * b * b;
            let re = 2.5 - 2.0 * b;
            if d < 0.0 && re > 0.0 {
                (-d).sqrt() / (2.0 * re)
            } else {
                0.0
            }
        };
        // Re λ reaches 0 at β = 1.25, inside the interval: restrict the search below it.
        let peak_scan = (0..=20000)
            .map(|k| 0.5 + 0.6 * k as f64 / 20000.0)
            .map(g_of)
            .fold(0.0, f64::max);
        let s = CoalescenceSearch {
            beta_max: 0.9,
            refine_tolerance: 1e-9,
            record_loci: false,
            stop: Stop::Limit,
            trusted: 2,
            g: 10.0,
        };
        let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &s);
        m.run(Stop::AtG).unwrap();
        assert!(m.crossing().is_none());
        let (found, _) = m.finish().unwrap();
        assert_eq!(found.len(), 1);
        let want = (0..=20000)
            .map(|k| 0.5 + 0.4 * k as f64 / 20000.0)
            .map(g_of)
            .fold(0.0, f64::max);
        assert!(peak_scan >= want);
        assert!(
            (found[0].peak_g - want).abs() <= 1e-3 * want,
            "{} vs {want}",
            found[0].peak_g
        );
        let low = want / 2.0;
        let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &CoalescenceSearch { g: low, ..s });
        m.run(Stop::AtG).unwrap();
        let x = m.crossing().expect("a g below the peak is reached");
        assert!((g_of(x.beta) - low).abs() <= 1e-6, "{x:?}");
    }

    /// A guide near the onset changes neither the onset (to the refine tolerance) nor
    /// the steps, and saves refinement solves.
    #[test]
    fn guide_probes_the_bracket_first() {
        let (ka, s) = antisymmetric_pair();
        let run = |guide: Option<f64>| {
            let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &s);
            if let Some(g) = guide {
                m.guide(g);
            }
            m.run(Stop::AtG).unwrap();
            (m.found()[0].beta_onset, m.solves())
        };
        let (plain, n_plain) = run(None);
        let (guided, n_guided) = run(Some(1.5 * (1.0 + 1e-4)));
        assert!((plain - 1.5).abs() <= 2e-9 * 1.5 && (guided - 1.5).abs() <= 2e-9 * 1.5);
        assert!(n_guided < n_plain, "{n_guided} vs {n_plain} solves");
    }

    /// A hump: K̄a couples the pair and a diagonal term separates them again, so the
    /// interval opens and closes; both ends are refined.
    #[test]
    fn interval_end_is_refined() {
        // λ = 2.5 + β²/2 … use Ω² + β K̄a with K̄a = [[-1, 1], [-1, 1]] · … instead:
        // A(β) = [[1 − β, β], [−β, 4 + β]] has discriminant (3 + 2β)² − 4β²
        //      = 9 + 12β > 0 for β > 0: no coalescence. Use [[1, β], [−β, 4 − 4β]]:
        // (3 − 4β)² − 4β² = 9 − 24β + 12β² → roots β = 1 ∓ 0.5: complex on (0.5, 1.5).
        let ka = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (1, 0) => -1.0,
            (1, 1) => -4.0,
            _ => 0.0,
        });
        let s = CoalescenceSearch {
            beta_max: 2.0,
            refine_tolerance: 1e-9,
            record_loci: true,
            stop: Stop::Limit,
            trusted: 2,
            g: 0.0,
        };
        let (found, loci) = coalescences(&[1.0, 4.0], ka.as_ref(), &s).unwrap();
        assert_eq!(found.len(), 1, "{found:?}");
        assert!((found[0].beta_onset - 0.5).abs() < 2e-9, "{:?}", found[0]);
        let end = found[0].beta_end.expect("interval closes");
        assert!((end - 1.5).abs() < 3e-9, "{end}");
        assert_eq!(*loci.beta.last().unwrap(), 2.0);
    }

    /// Static divergence: det(Ω² + β K̄a) = 0 with a real branch through zero. Coupled,
    /// Ω² = diag(1, 4), K̄a = [[−1, 0.1], [−0.1, 0]]: det = 4 (1 − β) + 0.01 β² vanishes
    /// at β = (4 − √15.84)/0.02 ≈ 1.0025; decoupled (K̄a = diag(−1, 0.5), two blocks) at
    /// β = 1. Both refined to the tolerance, no coalescence reported.
    #[test]
    fn divergence_is_refined_to_tolerance() {
        let s = CoalescenceSearch {
            beta_max: 3.0,
            refine_tolerance: 1e-9,
            record_loci: false,
            stop: Stop::Limit,
            trusted: 2,
            g: 0.0,
        };
        let coupled = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => -1.0,
            (0, 1) => 0.1,
            (1, 0) => -0.1,
            _ => 0.0,
        });
        let decoupled = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => -1.0,
            (1, 1) => 0.5,
            _ => 0.0,
        });
        let exact = (4.0 - 15.84f64.sqrt()) / 0.02;
        for (ka, want, blocks) in [(coupled, exact, 1), (decoupled, 1.0, 2)] {
            let mut m = March::new(&[1.0, 4.0], ka.as_ref(), &s);
            assert_eq!(m.blocks(), blocks);
            m.run(Stop::Limit).unwrap();
            let d = m.divergences();
            assert_eq!(d.len(), 1, "{d:?}");
            assert_eq!(d[0].branch, 0);
            assert!(
                (d[0].beta - want).abs() <= 2e-9 * want,
                "{} vs {want}",
                d[0].beta
            );
            assert!(m.found().is_empty(), "{:?}", m.found());
        }
    }

    /// The march's first coalescence (of any strength) against a brute-force search that
    /// knows nothing of step control or branch tracking: 4000 uniform samples of β up to
    /// 1.02 × the march's onset, each solved by faer's general eigen-solver, and the first
    /// sample with a complex eigenvalue below the trusted cut (midway between ω² of the last
    /// trusted and the first untrusted mode) bisected 40 times. The cases are ones where weak
    /// humps come first: the clamped [0] and [45] plates of the seed's Fig. 1 (modes 3–4
    /// closing again at 132; modes 6–7 at strength 1.3e-4) and a [(±40)2]s cylinder strip at
    /// n = 7 (the seed's Fig. 9). Agreement to the march's refine tolerance (measured
    /// ≤ 5e-7; asserted 1e-5), and the scan finds nothing earlier.
    #[test]
    fn march_agrees_with_a_uniform_scan() {
        use crate::eigen::EigenOptions;
        use crate::flutter::Flow;
        use crate::flutter::modal::ModalBasis;
        use crate::laminate::{Laminate, Material};
        use crate::mesh::{Boundary, EdgeCondition};
        use crate::model::{CircumferentialModel, Geometry, Model, ModelOptions};
        use aeroshell_reference::numerics::eigenvalues_seq;
        let unidirectional = Material::new(5.0e6, 1.0e6, 0.35e6, 0.3, 0.15e-3).unwrap();
        let graphite_epoxy = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        // The seed's Fig. 1 square plate (a = b = 10, h = 0.1) clamped on an 8 × 8 mesh, and
        // its simply supported cylinder (L = 40, R = 20) as the default symmetric strip.
        let square_plate = |lam: Laminate, edge: EdgeCondition, nx: usize| {
            let o = ModelOptions {
                nx: Some(nx),
                ny: Some(nx),
                ..Default::default()
            };
            let g = Geometry::Plate {
                length: 10.0,
                width: 10.0,
            };
            Model::new(g, lam, Boundary::all(edge), o).unwrap()
        };
        let seed_strip = |lam: Laminate, n: usize| {
            let o = ModelOptions {
                n: Some(n),
                circumferential: CircumferentialModel::SymmetricStrip,
                ..Default::default()
            };
            let g = Geometry::Cylinder {
                length: 40.0,
                radius: 20.0,
            };
            Model::new(g, lam, Boundary::all(EdgeCondition::SimplySupported), o).unwrap()
        };
        let plate = |angle: f64| {
            square_plate(
                Laminate::from_angles(unidirectional, &[angle], 0.1).unwrap(),
                EdgeCondition::Clamped,
                8,
            )
        };
        let strip = seed_strip(
            Laminate::from_layup(graphite_epoxy, "[(±θ)2]s", 0.04, &[("θ", 40.0)]).unwrap(),
            7,
        );
        for (name, model, computed, count) in [
            ("clamped [0]", plate(0.0), 60, 60),
            ("clamped [45]", plate(45.0), 60, 60),
            ("[(±40)2]s strip, n = 7", strip, 120, 27),
        ] {
            let (modes, _) = model.modes(computed, &EigenOptions::default()).unwrap();
            let red = ModalBasis::new(&model, &modes)
                .unwrap()
                .reduced(&Flow::default());
            let n = red.len().min(count);
            let om = &red.modes.omega2[..n];
            let ka = red.ka.submatrix(0, 0, n, n).to_owned();
            let trusted = (2 * n).div_ceil(3);
            let wmax = om.iter().copied().fold(0.0, f64::max);
            let search = CoalescenceSearch {
                beta_max: 4.0 * wmax / ka.norm_l2(),
                refine_tolerance: 1e-6,
                record_loci: false,
                stop: Stop::AtG,
                trusted,
                g: 0.0,
            };
            let (found, _) = coalescences(om, ka.as_ref(), &search).unwrap();
            let march = found[0].beta_onset;
            let cut = 0.5 * (om[trusted - 1] + om[trusted]);
            let complex_below_cut = |beta: f64| {
                let a = Mat::from_fn(n, n, |i, j| {
                    beta * ka[(i, j)] + if i == j { om[i] } else { 0.0 }
                });
                let e = eigenvalues_seq(&a);
                let thr = 1e-7 * e.iter().map(|z| z.norm()).fold(0.0, f64::max);
                e.iter().any(|z| z.im.abs() > thr && z.re < cut)
            };
            let top = 1.02 * march;
            let steps = 4000;
            let first = (1..=steps)
                .map(|k| top * k as f64 / steps as f64)
                .find(|&b| complex_below_cut(b))
                .expect("the scan finds the march's onset");
            let (mut lo, mut hi) = (first - top / steps as f64, first);
            for _ in 0..40 {
                let m = 0.5 * (lo + hi);
                if complex_below_cut(m) {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            println!(
                "{name}: march {march:.6} ({:?}), scan {hi:.6}",
                found[0].modes0
            );
            assert!(rel(march, hi) < 1e-5, "{name}: march {march} scan {hi}");
        }
    }

    /// The march's β_g on two modes (Ω² = diag(1, 6.25), K̄a = [[0, 1], [−1, 0]], onset
    /// 2.625) at g = 1e-4 … 0.03 against the closed form √(2.625² + (3.625 g)²) of the
    /// reference crate (`TwoModes::beta_g`) within 2e-6 (refine tolerance 1e-6; measured
    /// 8.3e-7, 4.7e-7, 7.5e-8, 1.4e-7), never below the onset (the λ reported there needs
    /// g 9.4e-4 at g = 1e-4: within 1e-6 of the onset, g ∝ √(β − β*) is not resolved). The
    /// plate side of "damping on the whole operator never lowers a boundary" is
    /// `whole_operator_g_never_lowers_the_boundary_modal_zeta_does` (tests/required_damping.rs).
    #[test]
    fn beta_g_on_two_modes_is_at_or_above_the_onset() {
        use aeroshell_reference::required_damping::TwoModes;
        let gs = [1e-4, 1e-3, 0.01, 0.03];
        let two = TwoModes {
            omega2: [1.0, 6.25],
            kabar: [[0.0, 1.0], [-1.0, 0.0]],
        };
        let onset = two.onset().unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(onset, 2.625) < 1e-14);
        let ka = Mat::from_fn(2, 2, |i, j| two.kabar[i][j]);
        for g in gs {
            let mut march = March::new(
                &two.omega2,
                ka.as_ref(),
                &CoalescenceSearch {
                    beta_max: 10.0,
                    refine_tolerance: 1e-6,
                    record_loci: false,
                    stop: Stop::AtG,
                    trusted: 2,
                    g,
                },
            );
            march.run(Stop::AtG).unwrap();
            let c = *march.crossing().expect("two modes reach g");
            let exact = two.beta_g(g).unwrap();
            println!(
                "two modes, g {g}: march beta_g {:.10}, closed form {exact:.10}, g there {:.6e}",
                c.beta,
                required_g(c.lam)
            );
            assert!(c.beta >= onset && rel(c.beta, exact) < 2e-6, "{}", c.beta);
        }
    }
}
