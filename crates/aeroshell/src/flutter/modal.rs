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
    /// On a strip exact for its wall ([`Model::is_exact_strip`]): the share of harmonic
    /// n in each kept mode (1 in the limit of a fine circumferential mesh); `None`
    /// elsewhere.
    pub purity: Option<Vec<f64>>,
    /// The kept natural modes on the FE DOFs (for expanding flutter modes).
    pub phi: Mat<f64>,
    /// The natural modes were every mode of the model and those left out are decoupled
    /// from the flow (no w, or another harmonic of an exact strip): the basis is the whole
    /// discrete space, its boundary the full-order one, with no modal truncation.
    pub complete: bool,
}

/// The flow-independent part of the reduction: the kept modes and the projections
/// K̄1 = Φᵀ K1 Φ, K̄2 = Φᵀ K2 Φ, K̄c = Φᵀ Kc Φ, C̄0 = Φᵀ C0 Φ, so that the reduced
/// system of any flow is K̄a = cos ψ K̄1 + sin ψ K̄2 + c K̄c without touching the
/// finite-element DOFs again (a flow-angle sweep reuses it). Each projection is formed
/// on first use (a flow along α1 without curvature correction or damping needs K̄1
/// only) and then shared by every flow and clone.
#[derive(Debug, Clone)]
pub(crate) struct ModalBasis {
    /// The kept modes.
    pub(crate) modes: Arc<KeptModes>,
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

/// Relative spread of ω² within which kept modes count as one degenerate eigenspace
/// (the eigen-solver's round-off on a repeated ω² stays below it).
const DEGENERATE: f64 = 1e-9;

/// A natural mode with ω² below this share of the largest is a zero-frequency (rigid)
/// mode: round-off on a rigid mode stays far below it, the lowest elastic mode far above.
const RIGID_SHARE: f64 = 1e-7;

/// The largest ω² that [`RIGID_SHARE`] is a share of is taken over this many lowest
/// modes: a complete basis reaches the top of the discrete spectrum (the in-plane modes
/// of a fine ring lie at 10⁷ × its lowest bending ω²), which would lift the bar above
/// elastic modes, while the round-off on a rigid mode scales with the top itself and
/// stays far below the share of the 120th.
const RIGID_REFERENCE_MODES: usize = 120;

/// A rigid mode whose share of w ([`Model::w_fraction`]) is below this carries no
/// transverse displacement (an axial translation) and is dropped from the basis.
const NO_W: f64 = 1e-6;

/// Rotates each degenerate cluster of kept modes (ω² equal within [`DEGENERATE`]) onto the
/// eigenvectors of S = K̄1ᵀ K̄1 restricted to it, in descending order of S. Any orthonormal basis of a degenerate
/// eigenspace is a set of natural modes, and the eigen-solver returns an arbitrary one;
/// on a square isotropic plate the pair (1, 2), (2, 1) comes out mixed, the mix couples
/// the spanwise families that the plate keeps apart, and the march cannot split K̄a
/// into blocks ([`super::blocks`]). S commutes with every symmetry that K1 keeps, and
/// the pure modes of such a pair have no common K̄1 partner (S is diagonal on them)
/// and different couplings (distinct entries), so its eigenvectors are the pure modes.
/// Where S is itself degenerate on a cluster the rotation is merely another valid basis.
/// Ω² is unchanged; the mode shapes `phi` are rotated with it. `k1` projects K1 on a
/// DOF-space basis; returns K̄1 of the rotated modes when there was a cluster.
fn adapt_degenerate(
    phi: &mut Mat<f64>,
    omega2: &[f64],
    k1: impl Fn(faer::MatRef<'_, f64>) -> Mat<f64>,
) -> Result<Option<Mat<f64>>> {
    let n = omega2.len();
    let mut clusters = Vec::new();
    let mut start = 0;
    for i in 1..=n {
        let split = i == n || omega2[i] - omega2[start] > DEGENERATE * omega2[i].abs();
        if split {
            if i - start > 1 {
                clusters.push(start..i);
            }
            start = i;
        }
    }
    if clusters.is_empty() {
        return Ok(None);
    }
    let mut ka = k1(phi.as_ref());
    for c in clusters {
        let k = c.len();
        let s = Mat::from_fn(k, k, |a, b| {
            (0..n)
                .map(|r| ka[(r, c.start + a)] * ka[(r, c.start + b)])
                .sum::<f64>()
        });
        let (_, u) =
            crate::eigen::block::sym_eigen(s.as_ref(), faer::Par::Seq, "degenerate modes")?;
        // The most strongly coupled first (descending S): on the square plate the
        // streamwise (2, 1) before (1, 2), so the classical pair is "modes 1 and 2".
        let u = Mat::from_fn(k, k, |r, j| u[(r, k - 1 - j)]);
        let rotated = phi.subcols(c.start, k) * &u;
        phi.subcols_mut(c.start, k).copy_from(&rotated);
        // K̄1 of the rotated modes, Qᵀ K̄1 Q, so that it is not projected again.
        let cols = ka.subcols(c.start, k) * &u;
        ka.subcols_mut(c.start, k).copy_from(&cols);
        let rows = u.transpose() * ka.subrows(c.start, k);
        ka.subrows_mut(c.start, k).copy_from(&rows);
    }
    Ok(Some(ka))
}

impl Projections {
    fn get(&self, op: AeroOperator) -> &Mat<f64> {
        self.done[op as usize].get_or_init(|| self.operators.project(op, self.modes.phi.as_ref()))
    }
}

impl Reduced {
    /// Projects the aerodynamic operators of `model` for `flow` on the kept `modes`: a
    /// zero-frequency mode carrying no w is dropped (one carrying w is an error: the
    /// structure is unconstrained), and on a strip the modes of other circumferential
    /// harmonics are left out ([`KeptModes`] lists both).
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
    pub(crate) fn c0(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::C0)
    }
}

impl ModalBasis {
    /// Classifies `modes` and projects the aerodynamic operators of `model` on the kept
    /// ones. A zero-frequency mode carrying no w (axial translation of a shell with
    /// free u) is dropped; one carrying w means the structure is unconstrained; on a
    /// strip, modes of other circumferential harmonics are left out.
    pub(crate) fn new(model: &Model, modes: &Modes) -> Result<Self> {
        let wmax = modes
            .omega2
            .iter()
            .take(RIGID_REFERENCE_MODES)
            .copied()
            .fold(0.0, f64::max);
        let mut kept = Vec::new();
        let mut dropped = Vec::new();
        let mut rigid_w = 0;
        let mut other_harmonics = Vec::new();
        let family = model
            .strip_harmonics()
            .map(|(n, table)| (n, table.dominant_and_share_many(modes.vectors.as_ref(), n)));
        for (i, &w2) in modes.omega2.iter().enumerate() {
            let col = || -> Vec<f64> { modes.vectors.col(i).iter().copied().collect() };
            if let Some((n, family)) = &family
                && w2 >= RIGID_SHARE * wmax
                && family[i].0 != *n
            {
                other_harmonics.push(i);
                continue;
            }
            if w2 < RIGID_SHARE * wmax {
                if model.w_fraction(&col()) < NO_W {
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
        let purity = match &family {
            Some((_, family)) if model.is_exact_strip() => {
                Some(kept.iter().map(|&i| family[i].1).collect())
            }
            _ => None,
        };
        let mut phi = Mat::from_fn(modes.vectors.nrows(), kept.len(), |r, c| {
            modes.vectors[(r, kept[c])]
        });
        let omega2: Vec<f64> = kept.iter().map(|&i| modes.omega2[i]).collect();
        let operators = model.aero_w_block();
        let k1 = adapt_degenerate(&mut phi, &omega2, |p| {
            operators.project(AeroOperator::K1, p)
        })?;
        let complete =
            modes.len() >= model.dofs() && (other_harmonics.is_empty() || model.is_exact_strip());
        let modes = Arc::new(KeptModes {
            omega2,
            kept,
            dropped,
            other_harmonics,
            purity,
            phi,
            complete,
        });
        let done: [OnceLock<Mat<f64>>; 4] = Default::default();
        if let Some(k1) = k1 {
            let _ = done[AeroOperator::K1 as usize].set(k1);
        }
        Ok(Self {
            projections: Arc::new(Projections {
                operators: Arc::clone(operators),
                modes: Arc::clone(&modes),
                done,
            }),
            modes,
        })
    }

    /// The reduced system for `flow`: K̄a = cos ψ K̄1 + sin ψ K̄2 + c K̄c with the
    /// coefficients of [`flow_stiffness`]. A term whose coefficient is zero (sin ψ at
    /// ψ = 0, c without the curvature correction) is left out, unprojected.
    pub(crate) fn reduced(&self, flow: &Flow) -> Reduced {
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
    #[cfg(test)]
    pub(crate) fn k1(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::K1)
    }
    /// Φᵀ K2 Φ, flow along α2.
    #[cfg(test)]
    pub(crate) fn k2(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::K2)
    }
    /// Φᵀ Kc Φ, the curvature correction.
    #[cfg(test)]
    pub(crate) fn kc(&self) -> &Mat<f64> {
        self.projections.get(AeroOperator::Kc)
    }

    /// ω² of the kept modes.
    #[cfg(test)]
    pub(crate) fn omega2(&self) -> &[f64] {
        &self.modes.omega2
    }
    /// Number of kept modes.
    pub(crate) fn len(&self) -> usize {
        self.modes.omega2.len()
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

    /// The square simply supported isotropic plate's degenerate pairs ((1, 2) and (2, 1),
    /// …) come out of the eigen-solver mixed; rotated onto the eigenvectors of K̄1ᵀ K̄1
    /// the kept modes stay natural modes (Φᵀ M Φ = I, Φᵀ K Φ = Ω² to round-off) and K̄a
    /// of a flow along x or y splits into blocks (40 modes: 7, 7, 7, 6 and 13; the
    /// unrotated mix is one block of 40).
    #[test]
    fn degenerate_pairs_are_rotated_onto_the_flow_symmetry() {
        let alu = Material::isotropic(10.0e6, 0.3, 2.588e-4).unwrap();
        let model = Model::new(
            Geometry::Plate {
                length: 10.0,
                width: 10.0,
            },
            Laminate::single(alu, 0.1).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                nx: Some(6),
                ny: Some(6),
                ..Default::default()
            },
        )
        .unwrap();
        let (modes, _) = model.modes(40, &EigenOptions::default()).unwrap();
        let w = &modes.omega2;
        assert!(
            (w[2] - w[1]).abs() <= 1e-9 * w[2],
            "(1, 2) and (2, 1) degenerate"
        );
        let basis = ModalBasis::new(&model, &modes).unwrap();
        let phi = &basis.modes.phi;
        let n = phi.ncols();
        let kphi = crate::assembly::spmm(model.stiffness(), phi.as_ref());
        let mphi = crate::assembly::spmm(model.mass(), phi.as_ref());
        let (k, m) = (phi.transpose() * &kphi, phi.transpose() * &mphi);
        let wmax = basis.omega2().iter().copied().fold(0.0, f64::max);
        for i in 0..n {
            for j in 0..n {
                let (ki, mi) = if i == j {
                    (basis.omega2()[i], 1.0)
                } else {
                    (0.0, 0.0)
                };
                assert!((k[(i, j)] - ki).abs() <= 1e-9 * wmax, "K {i} {j}");
                assert!((m[(i, j)] - mi).abs() <= 1e-9, "M {i} {j}");
            }
        }
        let mut split = 0;
        for psi in [0.0, 90.0] {
            let red = basis.reduced(&Flow {
                flow_angle_deg: psi,
                ..Default::default()
            });
            let blocks = super::super::blocks::groups(red.ka.as_ref());
            let largest = blocks.iter().map(|b| b.len()).max().unwrap();
            assert!(
                blocks.len() >= 4 && largest <= n / 2,
                "psi {psi}: {blocks:?}"
            );
            split = blocks.len();
        }
        // K̄1 came rotated from the unrotated projection; it is that of the rotated modes.
        let direct = model.aero_w_block().project(AeroOperator::K1, phi.as_ref());
        let scale = direct.norm_max();
        for i in 0..n {
            for j in 0..n {
                assert!((basis.k1()[(i, j)] - direct[(i, j)]).abs() <= 1e-12 * scale);
            }
        }
        let mut raw = phi.clone();
        for (c, &k) in basis.modes.kept.iter().enumerate() {
            raw.col_mut(c).copy_from(modes.vectors.col(k));
        }
        let ka = model.aero_w_block().project(AeroOperator::K1, raw.as_ref());
        let mixed = super::super::blocks::groups(ka.as_ref()).len();
        assert!(mixed < split, "unrotated {mixed}, rotated {split} blocks");
    }
}
