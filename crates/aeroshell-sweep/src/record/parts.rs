//! The structured parts of a point record: coalescence intervals, the damped boundary,
//! static divergence, the mode-count history, the edge conditions and the prestress
//! resultants.

use crate::nondim::Scales;
use aeroshell::flutter::{Coalescence, DampedBoundary, Divergence};
use aeroshell::prestress::Resultants;
use serde::Serialize;

/// One coalescence interval: modes `[i, j]` (1-based, numbered as `frequencies_rad_s`)
/// turn complex at `beta_onset` and real again at `beta_end`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoalescenceRecord {
    /// The pair, 1-based, ascending.
    pub modes: [usize; 2],
    /// β at onset.
    pub beta_onset: f64,
    /// β* at onset.
    pub beta_star_onset: f64,
    /// β where the pair splits again (null: not below the search limit).
    pub beta_end: Option<f64>,
    /// Frequency at onset, rad/s.
    pub omega: f64,
    /// Largest required damping g of the pair over the interval (up to `beta_searched`
    /// when it does not close); null where it is unbounded (the pair reached Re λ ≤ 0).
    pub peak_g: Option<f64>,
    /// β of that peak.
    pub beta_peak: f64,
}

/// The pair as 1-based modes of the flutter basis, ascending.
pub(super) fn basis_pair(c: &Coalescence) -> [usize; 2] {
    let (i, j) = c.modes0;
    [i.min(j) + 1, i.max(j) + 1]
}

impl CoalescenceRecord {
    pub(super) fn new(c: &Coalescence, s: &Scales) -> Self {
        Self {
            modes: basis_pair(c),
            beta_onset: c.beta_onset,
            beta_star_onset: s.beta_star(c.beta_onset),
            beta_end: c.beta_end,
            omega: c.omega,
            peak_g: c.peak_g.is_finite().then_some(c.peak_g),
            beta_peak: c.beta_peak,
        }
    }
}

/// The damped boundary (aerodynamic damping μ and/or modal damping ζ).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedRecord {
    /// First β with a growing root (null: none below the search limit).
    pub beta: Option<f64>,
    /// β* of it.
    pub beta_star: Option<f64>,
    /// |Im s| of that root, rad/s.
    pub omega: Option<f64>,
    /// μ there.
    pub mu: Option<f64>,
    /// The seed's eq. 16 estimate of the same boundary.
    pub beta_eq16: Option<f64>,
    /// First β at which a root's required damping 2 Re s / |Im s| reaches
    /// `structural_damping_g` (= `beta` at g = 0).
    pub beta_g: Option<f64>,
}

impl DampedRecord {
    pub(super) fn new(d: &DampedBoundary, s: &Scales) -> Self {
        Self {
            beta: d.beta,
            beta_star: d.beta.map(|b| s.beta_star(b)),
            omega: d.omega,
            mu: d.mu,
            beta_eq16: d.beta_eq16,
            beta_g: d.beta_g,
        }
    }
}

/// Static divergence: a real branch's ω² through zero (K + β Ka singular).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DivergenceRecord {
    /// The diverging mode, 1-based as `frequencies_rad_s`.
    pub mode: usize,
    /// β of divergence.
    pub beta: f64,
    /// β* of it.
    pub beta_star: f64,
    /// λ of it.
    pub lambda: f64,
}

impl DivergenceRecord {
    pub(super) fn new(d: &Divergence, s: &Scales) -> Self {
        Self {
            mode: d.branch + 1,
            beta: d.beta,
            beta_star: s.beta_star(d.beta),
            lambda: s.lambda(d.beta),
        }
    }
}

/// One mesh of the mesh-convergence check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeshStepRecord {
    /// Elements along α1.
    pub nx: usize,
    /// Elements along α2.
    pub ny: usize,
    /// β_g on it (the check judges it).
    pub beta_g: Option<f64>,
    /// β_cr on it.
    pub beta_cr: Option<f64>,
}

/// One step of the mode-count convergence loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeCountRecord {
    /// Modes kept.
    pub modes: usize,
    /// β_g found with them (the loop converges on it).
    pub beta_g: Option<f64>,
    /// β_cr found with them.
    pub beta_cr: Option<f64>,
}

/// V-g and V-f data: at each β of the march, each tracked branch's frequency (rad/s) and
/// required damping g (0 on a real branch).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LociRecord {
    /// β of each sample.
    pub beta: Vec<f64>,
    /// β* of each sample.
    pub beta_star: Vec<f64>,
    /// frequency[branch][sample], rad/s (branch i starts at mode i + 1).
    pub frequency: Vec<Vec<f64>>,
    /// g[branch][sample]; null where a complex root has Re λ ≤ 0 (no damping makes it
    /// harmonic).
    pub g: Vec<Vec<Option<f64>>>,
}

impl LociRecord {
    /// The record of `loci`.
    pub fn new(loci: &aeroshell::flutter::Loci, s: &Scales) -> Self {
        Self {
            beta: loci.beta.clone(),
            beta_star: loci.beta.iter().map(|&b| s.beta_star(b)).collect(),
            frequency: loci.frequency.clone(),
            g: loci
                .damping
                .iter()
                .map(|b| b.iter().map(|&g| g.is_finite().then_some(g)).collect())
                .collect(),
        }
    }
}

/// Edge conditions as applied, by edge; on shells of revolution y0, y1 are `symmetry`
/// (symmetric strip) or `periodic` (cyclic strip, full mesh, ring).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct BoundaryNames {
    /// α1 = 0.
    pub x0: String,
    /// α1 = a.
    pub x1: String,
    /// α2 = 0.
    pub y0: String,
    /// α2 = b.
    pub y1: String,
}

impl BoundaryNames {
    /// `x0=clamped;x1=…` for tables.
    pub fn joined(&self) -> String {
        format!(
            "x0={};x1={};y0={};y1={}",
            self.x0, self.x1, self.y0, self.y1
        )
    }
}

/// The membrane prestress resultants N11, N22, N12 (force per unit length, compression
/// negative) of a prestressed point, as applied (after any `buckling_fraction` scaling):
/// their least and largest values over the Gauss points, and each element's
/// Gauss-weighted mean (element e = j nx + i, i along α1; a ring's generator elements).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResultantsRecord {
    /// [least, largest] N11.
    pub n11: [f64; 2],
    /// [least, largest] N22.
    pub n22: [f64; 2],
    /// [least, largest] N12.
    pub n12: [f64; 2],
    /// (N11, N22, N12) of each element.
    pub elements: Vec<[f64; 3]>,
}

impl ResultantsRecord {
    /// The record of the resultants `r`.
    pub fn new(r: &Resultants) -> Self {
        let [n11, n22, n12] = r.range();
        Self {
            n11,
            n22,
            n12,
            elements: r.element_means(),
        }
    }
}
