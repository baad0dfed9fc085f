//! Flutter results: coalescence intervals, divergence, loci, the flutter mode and the
//! diagnostics of a search.

use crate::eigen::EigenInfo;
use faer::c64;

/// One coalescence interval: two modes whose ω² meet and turn complex at
/// `beta_onset`, and split again at `beta_end` (none below the search limit).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Coalescence {
    /// The two natural modes (1-based, ascending) that coalesce.
    pub modes: (usize, usize),
    /// The same as branch indices in the kept basis (0-based).
    #[serde(skip)]
    pub modes0: (usize, usize),
    /// β where the pair turns complex.
    pub beta_onset: f64,
    /// β where it turns real again.
    pub beta_end: Option<f64>,
    /// Frequency (rad/s) at onset.
    pub omega: f64,
    /// Growth rate over frequency just past onset: small for weak "hump" coalescences.
    pub strength: f64,
}

impl Coalescence {
    pub(crate) fn opened(modes0: (usize, usize), beta: f64, omega: f64) -> Self {
        Self {
            modes: (modes0.0 + 1, modes0.1 + 1),
            modes0,
            beta_onset: beta,
            beta_end: None,
            omega,
            strength: 0.0,
        }
    }
}

/// Static divergence: a real branch's ω² through zero at `beta` (K + β Ka singular; the
/// panel buckles under its own aerodynamic load rather than flutters).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Divergence {
    /// The natural mode (1-based) whose branch crosses zero.
    pub mode: usize,
    /// The same as a branch index of the kept basis (0-based).
    #[serde(skip)]
    pub branch: usize,
    /// β where ω² = 0.
    pub beta: f64,
}

/// Eigenvalue loci for coalescence plots: at each β of the march, each branch's
/// frequency Re √λ and growth rate Im √λ (branch i starts at natural mode i + 1).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Loci {
    /// β of each sample.
    pub beta: Vec<f64>,
    /// frequency[branch][sample], rad/s.
    pub frequency: Vec<Vec<f64>>,
    /// growth[branch][sample], 1/s (positive: growing).
    pub growth: Vec<Vec<f64>>,
}

impl Loci {
    pub(crate) fn push(&mut self, beta: f64, lam: &[c64]) {
        if self.frequency.is_empty() {
            self.frequency = vec![Vec::new(); lam.len()];
            self.growth = vec![Vec::new(); lam.len()];
        }
        self.beta.push(beta);
        for (i, z) in lam.iter().enumerate() {
            let r = z.sqrt();
            self.frequency[i].push(r.re);
            self.growth[i].push(r.im.abs());
        }
    }
}

/// The flutter mode Φ q at onset, on the finite-element DOFs (free DOFs only).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FlutterMode {
    /// Real part, scaled so the largest |component| of the complex vector is 1.
    pub re: Vec<f64>,
    /// Imaginary part.
    pub im: Vec<f64>,
}

/// One step of the mode-count convergence loop.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ModeCountStep {
    /// Modes kept.
    pub modes: usize,
    /// First coalescence found with them.
    pub beta_cr: Option<f64>,
}

/// Diagnostics of a flutter solve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FlutterInfo {
    /// Modes in the final basis.
    pub modes_used: usize,
    /// The mode-count loop met its tolerance (always true for a fixed count).
    pub converged: bool,
    /// The mode count was fixed (`modes` given): no convergence loop ran.
    pub fixed_count: bool,
    /// β_cr against mode count.
    pub history: Vec<ModeCountStep>,
    /// Search limit used.
    pub beta_max: f64,
    /// β the undamped search reached: every coalescence interval opening below it is in
    /// [`FlutterResult::coalescences`] (the first strong onset × `extend_past_strong`,
    /// or `beta_max`).
    pub beta_searched: f64,
    /// Zero-frequency in-plane modes left out of the basis (0-based).
    pub dropped_modes: Vec<usize>,
    /// Natural modes of other circumferential harmonics left out (0-based).
    pub other_harmonic_modes: Vec<usize>,
    /// The natural-mode solve.
    pub eigen: EigenInfo,
    /// β_cr of the full-order system (no modal truncation), when requested.
    pub full_order_beta: Option<f64>,
    /// On a strip exact for its wall ([`Model::is_exact_strip`]), with flutter: the
    /// least share of harmonic n among the kept modes up to the higher of β_cr's pair
    /// (1 on a fine circumferential mesh). Below 1 it measures aliasing of the θ mesh: a
    /// near-degenerate mode of another harmonic (7n on a 2-element quarter strip) leaks
    /// into an n-wave mode whose frequency is converged to 5 digits while its shape,
    /// and so K̄a, is not (a 60° cone at n = 2: share 0.985, β_cr 3 % low).
    pub circumferential_purity: Option<f64>,
    /// Why the mode-count loop stopped short of convergence before its limit: the
    /// next, larger basis of natural modes could not be computed.
    pub basis_error: Option<String>,
}

/// The damped flutter boundary.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DampedBoundary {
    /// First β with a root in Re s > 0 (none below the search limit).
    pub beta: Option<f64>,
    /// |Im s| of that root.
    pub omega: Option<f64>,
    /// μ at that β.
    pub mu: Option<f64>,
    /// The seed's eq. 16 estimate of the same boundary.
    pub beta_eq16: Option<f64>,
}

/// The flutter boundary and everything around it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FlutterResult {
    /// First coalescence β (the seed's β_cr) at least `min_strength` strong, none below
    /// the search limit; weaker ones below it are in `coalescences`.
    pub beta_cr: Option<f64>,
    /// Frequency at β_cr, rad/s.
    pub omega_cr: Option<f64>,
    /// The coalescing pair (1-based natural modes).
    pub coalescing_modes: Option<(usize, usize)>,
    /// Strength of the first coalescence.
    pub strength: Option<f64>,
    /// The first coalescence at least `strong_threshold` strong (may be the first).
    pub first_strong: Option<Coalescence>,
    /// Every coalescence interval opening below `info.beta_searched`.
    pub coalescences: Vec<Coalescence>,
    /// The first static divergence below `info.beta_searched` (a real ω² through zero),
    /// which may come before β_cr: the flutter search does not stop at it.
    pub divergence: Option<Divergence>,
    /// Damped boundary, when the flow has damping or ζ > 0.
    pub damped: Option<DampedBoundary>,
    /// Natural frequencies of the basis, rad/s.
    pub frequencies: Vec<f64>,
    /// Eigenvalue loci of the final basis.
    pub loci: Loci,
    /// Flutter mode at β_cr.
    pub mode: Option<FlutterMode>,
    /// Diagnostics.
    pub info: FlutterInfo,
}

impl FlutterResult {
    /// The coalescence that gives β_cr (the first at least `min_strength` strong), out
    /// of [`FlutterResult::coalescences`], where negligible ones may come before it.
    pub fn critical(&self) -> Option<&Coalescence> {
        let beta = self.beta_cr?;
        self.coalescences
            .iter()
            .find(|c| c.beta_onset == beta && Some(c.modes) == self.coalescing_modes)
    }
}
