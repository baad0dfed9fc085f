//! Normal-modes reduction: K̄a = Φᵀ Ka Φ per unit β, C̄0 = Φᵀ C0 Φ per unit μ, Ω² (seed eq. 14–15).

use super::Flow;
#[cfg(doc)]
use crate::aero::flow_stiffness;
use crate::aero::{AeroOperator, AeroWBlock, flow_coefficients};
use crate::eigen::Modes;
use crate::error::{Error, Result};
use crate::model::Model;
use faer::Mat;
use std::sync::{Arc, OnceLock};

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
/// finite-element DOFs again (a flow-angle sweep reuses it). Each projection is formed
/// on first use (a flow along α1 without curvature correction or damping needs K̄1
/// only) and then shared by every flow and clone.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    /// The kept modes.
    pub modes: Arc<KeptModes>,
    projections: Arc<Projections>,
}

/// The reduced aeroelastic system of one flow on the kept modes.
#[derive(Debug, Clone)]
pub struct Reduced {
    /// The kept modes (Ω² = `modes.omega2`).
    pub modes: Arc<KeptModes>,
    /// Φᵀ Ka Φ per unit β (non-symmetric).
    pub ka: Mat<f64>,
    projections: Arc<Projections>,
}

/// Φᵀ A Φ of the four aerodynamic operators (in [`AeroOperator`] order) on the kept
/// modes, each computed on first use.
#[derive(Debug)]
struct Projections {
    operators: Arc<AeroWBlock>,
    modes: Arc<KeptModes>,
    done: [OnceLock<Mat<f64>>; 4],
}

impl Projections {
    fn get(&self, op: AeroOperator) -> &Mat<f64> {
        self.done[op as usize].get_or_init(|| self.operators.project(op, self.modes.phi.as_ref()))
    }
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
    /// Φᵀ C0 Φ per unit μ (computed on first use).
    pub fn c0(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::C0)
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
        let phi = Mat::from_fn(modes.vectors.nrows(), kept.len(), |r, c| {
            modes.vectors[(r, kept[c])]
        });
        let modes = Arc::new(KeptModes {
            omega2: kept.iter().map(|&i| modes.omega2[i]).collect(),
            kept,
            dropped,
            other_harmonics,
            phi,
        });
        Ok(Self {
            projections: Arc::new(Projections {
                operators: Arc::clone(model.aero_w_block()),
                modes: Arc::clone(&modes),
                done: Default::default(),
            }),
            modes,
        })
    }

    /// The reduced system for `flow`: K̄a = cos ψ K̄1 + sin ψ K̄2 + c K̄c with the
    /// coefficients of [`flow_stiffness`]. A term whose coefficient is zero (sin ψ at
    /// ψ = 0, c without the curvature correction) is left out, unprojected.
    pub fn reduced(&self, flow: &Flow) -> Reduced {
        let [c1, c2, cc] = flow_coefficients(flow.flow_angle_deg, flow.curvature_mach);
        let terms: Vec<(f64, &Mat<f64>)> = [
            (c1, AeroOperator::K1),
            (c2, AeroOperator::K2),
            (cc, AeroOperator::Kc),
        ]
        .into_iter()
        .filter(|&(c, _)| c != 0.0)
        .map(|(c, op)| (c, self.projections.get(op)))
        .collect();
        let n = self.len();
        Reduced {
            modes: Arc::clone(&self.modes),
            // Summed left to right as c1 K̄1 + c2 K̄2 + cc K̄c.
            ka: Mat::from_fn(n, n, |i, j| {
                terms
                    .iter()
                    .map(|&(c, a)| c * a[(i, j)])
                    .reduce(|s, t| s + t)
                    .unwrap_or(0.0)
            }),
            projections: Arc::clone(&self.projections),
        }
    }

    /// Φᵀ K1 Φ, flow along α1 (computed on first use, as are the others).
    pub fn k1(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::K1)
    }
    /// Φᵀ K2 Φ, flow along α2.
    pub fn k2(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::K2)
    }
    /// Φᵀ Kc Φ, the curvature correction.
    pub fn kc(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::Kc)
    }
    /// Φᵀ C0 Φ per unit μ.
    pub fn c0(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::C0)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eigen::EigenOptions;
    use crate::flutter::AeroDamping;
    use crate::laminate::{Laminate, Material};
    use crate::mesh::{Boundary, EdgeCondition};
    use crate::model::{Geometry, ModelOptions};

    /// A flow along α1 without curvature correction or damping projects K1 only; a
    /// flow with every term adds them in the order of `c1 K̄1 + c2 K̄2 + cc K̄c`.
    #[test]
    fn projections_are_formed_when_a_flow_needs_them() {
        let alu = Material::isotropic(10.0e6, 0.3, 2.588e-4).unwrap();
        let model = Model::new(
            Geometry::CylindricalPanel {
                length: 10.0,
                width: 8.0,
                radius: 20.0,
            },
            Laminate::single(alu, 0.1).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                nx: Some(4),
                ny: Some(4),
                ..Default::default()
            },
        )
        .unwrap();
        let (modes, _) = model.modes(12, &EigenOptions::default()).unwrap();
        let basis = ModalBasis::new(&model, &modes).unwrap();
        let formed = |b: &ModalBasis| b.projections.done.each_ref().map(|d| d.get().is_some());
        assert_eq!(formed(&basis), [false; 4]);
        let red = basis.reduced(&Flow::default());
        assert_eq!(formed(&basis), [true, false, false, false]);
        assert_eq!(red.ka, *basis.k1());
        let flow = Flow {
            flow_angle_deg: 30.0,
            curvature_mach: Some(2.0),
            damping: Some(AeroDamping::Mu(0.1)),
            damping_ratio: 0.0,
        };
        let red = basis.reduced(&flow);
        assert_eq!(formed(&basis), [true, true, true, false]);
        let [c1, c2, cc] = flow_coefficients(30.0, Some(2.0));
        let n = basis.len();
        let ka = Mat::from_fn(n, n, |i, j| {
            c1 * basis.k1()[(i, j)] + c2 * basis.k2()[(i, j)] + cc * basis.kc()[(i, j)]
        });
        assert_eq!(red.ka, ka);
        assert!(red.c0().norm_l2() > 0.0);
        assert_eq!(formed(&basis), [true; 4]);
    }
}
