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
    /// Largest required damping g = |Im λ| / Re λ of the pair over the interval (up to
    /// the β searched when it does not close): a hump's peak.
    pub peak_g: f64,
    /// β of that peak.
    pub beta_peak: f64,
}

impl Coalescence {
    pub(crate) fn opened(modes0: (usize, usize), beta: f64, omega: f64) -> Self {
        Self {
            modes: (modes0.0 + 1, modes0.1 + 1),
            modes0,
            beta_onset: beta,
            beta_end: None,
            omega,
            peak_g: 0.0,
            beta_peak: beta,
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

/// Eigenvalue loci for coalescence and V-g plots: at each β of the march, each branch's
/// frequency Re √λ, growth rate |Im √λ| and required damping g = |Im λ| / Re λ (branch i
/// starts at natural mode i + 1).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Loci {
    /// β of each sample.
    pub beta: Vec<f64>,
    /// frequency[branch][sample], rad/s.
    pub frequency: Vec<Vec<f64>>,
    /// growth[branch][sample], 1/s (positive: growing).
    pub growth: Vec<Vec<f64>>,
    /// damping[branch][sample]: the required damping g (0 on a real branch; infinite
    /// for a complex λ with Re λ ≤ 0).
    pub damping: Vec<Vec<f64>>,
}

impl Loci {
    pub(crate) fn push(&mut self, beta: f64, lam: &[c64]) {
        if self.frequency.is_empty() {
            self.frequency = vec![Vec::new(); lam.len()];
            self.growth = vec![Vec::new(); lam.len()];
            self.damping = vec![Vec::new(); lam.len()];
        }
        self.beta.push(beta);
        for (i, z) in lam.iter().enumerate() {
            let r = z.sqrt();
            self.frequency[i].push(r.re);
            self.growth[i].push(r.im.abs());
            self.damping[i].push(super::required_damping::required_g(*z));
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
    /// β_g found with them (the loop converges on it).
    pub beta_g: Option<f64>,
    /// The onset of β_g's interval.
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
    /// β_g (and β_cr) against mode count.
    pub history: Vec<ModeCountStep>,
    /// Search limit used.
    pub beta_max: f64,
    /// β the undamped search reached: every coalescence interval opening below it is in
    /// [`FlutterResult::coalescences`] (β_g × `extend_past_boundary`, or `beta_max`).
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
    /// First β at which a root's required damping g = 2 Re s / |Im s| reaches the
    /// structural damping g (= `beta` when it is 0).
    pub beta_g: Option<f64>,
    /// |Im s| of that root.
    pub omega_g: Option<f64>,
}

/// The flutter boundary and everything around it.
///
/// The boundary follows the required-damping criterion (formulation.md, "Required
/// damping"): with g = `structural_damping_g`, β_g is the least β at which a trusted
/// branch of Ω² + β K̄a needs damping g, |Im λ| / Re λ = g, and β_cr is the onset of
/// that pair's coalescence interval. Humps (intervals whose peak g stays below g) come
/// before it and do not count. With damping in the flow (μ, ζ) both are the damped
/// system's: β_cr where a root's growth passes zero, β_g where its required damping
/// 2 Re s / |Im s| reaches g.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FlutterResult {
    /// The flutter boundary β_cr (none below the search limit).
    pub beta_cr: Option<f64>,
    /// Frequency at β_cr, rad/s.
    pub omega_cr: Option<f64>,
    /// The coalescing pair (1-based natural modes) of the branch that reaches g.
    pub coalescing_modes: Option<(usize, usize)>,
    /// β_g: the least β at which the required damping reaches `structural_damping_g`.
    pub beta_g: Option<f64>,
    /// Frequency at β_g, rad/s.
    pub omega_g: Option<f64>,
    /// The structural damping g the boundary was found at.
    pub structural_damping_g: f64,
    /// The undamped β_cr (onset of the undamped interval that reaches g; equal to
    /// `beta_cr` without damping in the flow).
    pub undamped_beta_cr: Option<f64>,
    /// The coalescence intervals opening below β_g other than the critical one: humps
    /// whose peak g stays below `structural_damping_g`.
    pub humps: Vec<Coalescence>,
    /// Where the headline needs care: a hump's peak at or above
    /// [`super::FlutterOptions::hump_warning_share`] (½) of `structural_damping_g` (the
    /// boundary then depends on the chosen g), a pair complex from β = 0⁺ (no onset:
    /// β_cr = β_g).
    pub warnings: Vec<String>,
    /// Every coalescence interval opening below `info.beta_searched`.
    pub coalescences: Vec<Coalescence>,
    /// Index in `coalescences` of the interval that reaches g.
    #[serde(skip)]
    pub critical_interval: Option<usize>,
    /// The first static divergence below `info.beta_searched` (a real ω² through zero),
    /// which may come before β_cr: the flutter search does not stop at it.
    pub divergence: Option<Divergence>,
    /// Damped boundary, when the flow has damping or ζ > 0.
    pub damped: Option<DampedBoundary>,
    /// Natural frequencies of the basis, rad/s.
    pub frequencies: Vec<f64>,
    /// Eigenvalue loci of the final basis.
    pub loci: Loci,
    /// Flutter mode at the undamped β_cr (just past onset), or at β_g for a pair complex
    /// from β = 0⁺.
    pub mode: Option<FlutterMode>,
    /// Diagnostics.
    pub info: FlutterInfo,
}

impl FlutterResult {
    /// The undamped coalescence interval whose pair reaches g, out of
    /// [`FlutterResult::coalescences`].
    pub fn critical(&self) -> Option<&Coalescence> {
        self.critical_interval.map(|k| &self.coalescences[k])
    }
}
