//! Normal-modes reduction: K̄a = Φᵀ Ka Φ per unit β, C̄0 = Φᵀ C0 Φ per unit μ, Ω² (seed eq. 14–15).

use super::Flow;
use crate::aero::flow_coefficients;
#[cfg(doc)]
use crate::aero::flow_stiffness;
use crate::assembly::spmm;
use crate::eigen::Modes;
use crate::error::{Error, Result};
use crate::model::Model;
use faer::Mat;
use std::sync::Arc;

/// Which natural modes a basis keeps, and their shapes; shared (not copied) by the
/// reductions of every flow.
#[derive(Debug, Clone)]
pub struct KeptModes {
    /// ω² of the kept modes, ascending.
    pub omega2: Vec<f64>,
    /// Index (0-based) of each kept mode among the natural modes.
    pub kept: Vec<usize>,
    /// Zero-frequency modes without transverse displacement left out of the basis.
    pub dropped: Vec<usize>,
    /// Modes of other circumferential harmonics (0, 2n, 3n, …) left out of the basis of
    /// an n-wave strip.
    pub other_harmonics: Vec<usize>,
    /// The kept natural modes on the FE DOFs (for expanding flutter modes).
    pub phi: Mat<f64>,
}

/// The flow-independent part of the reduction: the kept modes and the projections
/// K̄1 = Φᵀ K1 Φ, K̄2 = Φᵀ K2 Φ, K̄c = Φᵀ Kc Φ, C̄0 = Φᵀ C0 Φ, so that the reduced
/// system of any flow is K̄a = cos ψ K̄1 + sin ψ K̄2 + c K̄c without touching the
/// finite-element DOFs again (a flow-angle sweep reuses it).
#[derive(Debug, Clone)]
pub struct ModalBasis {
    /// The kept modes.
    pub modes: Arc<KeptModes>,
    /// Φᵀ K1 Φ (flow along α1).
    pub k1: Mat<f64>,
    /// Φᵀ K2 Φ (flow along α2).
    pub k2: Mat<f64>,
    /// Φᵀ Kc Φ (curvature correction).
    pub kc: Mat<f64>,
    /// Φᵀ C0 Φ per unit μ.
    pub c0: Mat<f64>,
}

/// The reduced aeroelastic system of one flow on the kept modes.
#[derive(Debug, Clone)]
pub struct Reduced {
    /// The kept modes (Ω² = `modes.omega2`).
    pub modes: Arc<KeptModes>,
    /// Φᵀ Ka Φ per unit β (non-symmetric).
    pub ka: Mat<f64>,
    /// Φᵀ C0 Φ per unit μ.
    pub c0: Mat<f64>,
}

impl Reduced {
    /// Projects the aerodynamic operators of `model` for `flow` on `modes` (see
    /// [`ModalBasis::new`]).
    pub fn new(model: &Model, modes: &Modes, flow: &Flow) -> Result<Self> {
        Ok(ModalBasis::new(model, modes)?.reduced(flow))
    }

    /// ω² of the kept modes.
    pub fn omega2(&self) -> &[f64] {
        &self.modes.omega2
    }
    /// Number of kept modes.
    pub fn len(&self) -> usize {
        self.modes.omega2.len()
    }
    /// True when no mode is kept.
    pub fn is_empty(&self) -> bool {
        self.modes.omega2.is_empty()
    }
}

impl ModalBasis {
    /// Classifies `modes` and projects the aerodynamic operators of `model` on the kept
    /// ones. A zero-frequency mode carrying no w (axial translation of a shell with
    /// free u) is dropped; one carrying w means the structure is unconstrained; on a
    /// strip, modes of other circumferential harmonics are left out.
    pub fn new(model: &Model, modes: &Modes) -> Result<Self> {
        let wmax = modes.omega2.iter().copied().fold(0.0, f64::max);
        let mut kept = Vec::new();
        let mut dropped = Vec::new();
        let mut rigid_w = 0;
        let mut other_harmonics = Vec::new();
        let family = model
            .strip_harmonics()
            .map(|(n, table)| (n, table.dominant_many(modes.vectors.as_ref())));
        for (i, &w2) in modes.omega2.iter().enumerate() {
            let col = || -> Vec<f64> { modes.vectors.col(i).iter().copied().collect() };
            if let Some((n, family)) = &family
                && w2 >= 1e-7 * wmax
                && family[i] != *n
            {
                other_harmonics.push(i);
                continue;
            }
            if w2 < 1e-7 * wmax {
                if model.w_fraction(&col()) < 1e-6 {
                    dropped.push(i);
                } else {
                    rigid_w += 1;
                }
            } else {
                kept.push(i);
            }
        }
        if rigid_w > 0 {
            return Err(Error::Unconstrained {
                count: rigid_w + dropped.len(),
            });
        }
        if kept.len() < 2 {
            return Err(Error::invalid(
                "modes.count",
                modes.len(),
                "large enough to keep at least 2 elastic modes",
            ));
        }
        let ops = model.aero_operators();
        let phi = Mat::from_fn(modes.vectors.nrows(), kept.len(), |r, c| {
            modes.vectors[(r, kept[c])]
        });
        let project = |a| phi.transpose() * spmm(a, phi.as_ref());
        Ok(Self {
            k1: project(&ops.k1),
            k2: project(&ops.k2),
            kc: project(&ops.kc),
            c0: project(&ops.c0),
            modes: Arc::new(KeptModes {
                omega2: kept.iter().map(|&i| modes.omega2[i]).collect(),
                kept,
                dropped,
                other_harmonics,
                phi,
            }),
        })
    }

    /// The reduced system for `flow`: K̄a = cos ψ K̄1 + sin ψ K̄2 + c K̄c with the
    /// coefficients of [`flow_stiffness`].
    pub fn reduced(&self, flow: &Flow) -> Reduced {
        let [c1, c2, cc] = flow_coefficients(flow.flow_angle_deg, flow.curvature_mach);
        let n = self.len();
        Reduced {
            modes: Arc::clone(&self.modes),
            ka: Mat::from_fn(n, n, |i, j| {
                c1 * self.k1[(i, j)] + c2 * self.k2[(i, j)] + cc * self.kc[(i, j)]
            }),
            c0: self.c0.clone(),
        }
    }

    /// ω² of the kept modes.
    pub fn omega2(&self) -> &[f64] {
        &self.modes.omega2
    }
    /// Number of kept modes.
    pub fn len(&self) -> usize {
        self.modes.omega2.len()
    }
    /// True when no mode is kept.
    pub fn is_empty(&self) -> bool {
        self.modes.omega2.is_empty()
    }
}
