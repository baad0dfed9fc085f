//! What a sweep reports per point ([`PointRecord`]): dimensional and nondimensional
//! results, the model that gave them (edge conditions, circumferential model, mesh,
//! modes) and a status.

mod params;
mod parts;

pub use params::{Param, Params};
pub use parts::{
    BoundaryNames, CoalescenceRecord, DampedRecord, DivergenceRecord, LociRecord, MeshStepRecord,
    ModeCountRecord, ResultantsRecord,
};

use crate::nondim::Scales;
use aeroshell::flutter::FlutterResult;
use parts::basis_pair;
use serde::Serialize;

/// The results of one point; every result is null when the point failed (see `status`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointRecord {
    /// Position in sweep order.
    pub index: usize,
    /// The swept values, by sweep key.
    #[serde(flatten)]
    pub params: Params,
    /// `"ok"`, or why the point has no results.
    pub status: String,
    /// Natural circular frequencies of the flutter basis, ascending; mode K of
    /// `coalescing_modes` and of `frequency_K` is entry K (1-based). On a ring of both
    /// families (`harmonic_pair`, and `harmonic` on a wall with bending–twisting
    /// coupling) each frequency comes twice: a mode and its rotation by π/2n. Zero-frequency in-plane
    /// modes and other harmonics of a strip are not in the basis (`dropped_modes`,
    /// `other_harmonic_modes`). When flutter failed: the lowest computed natural frequencies.
    pub frequencies_rad_s: Option<Vec<f64>>,
    /// ω* of the same modes.
    pub frequency_star: Option<Vec<f64>>,
    /// The structural damping g of the boundary (`flutter.structural_damping_g`, or its
    /// default: 0.01 undamped, 0 with damping in the case).
    pub structural_damping_g: Option<f64>,
    /// The flutter boundary β_cr (null: no flutter below `beta_max`): the onset of the
    /// coalescence interval whose pair reaches g (β_g where the pair is complex from
    /// β = 0⁺); with damping in the case, the damped system's boundary.
    pub beta_cr: Option<f64>,
    /// Frequency at flutter, rad/s.
    pub omega_cr_rad_s: Option<f64>,
    /// The coalescing pair, 1-based modes of `frequencies_rad_s`.
    pub coalescing_modes: Option<[usize; 2]>,
    /// β*_cr = β_cr a³/(E2 h³).
    pub beta_star_cr: Option<f64>,
    /// λ_cr = β_cr a³/D.
    pub lambda_cr: Option<f64>,
    /// ω*_cr = ω_cr a² √(ρh/(E2 h³)).
    pub omega_star_cr: Option<f64>,
    /// β_g: the least β at which the required damping of a branch reaches
    /// `structural_damping_g` (with damping in the case: of a damped root).
    pub beta_g: Option<f64>,
    /// β*_g.
    pub beta_star_g: Option<f64>,
    /// λ_g.
    pub lambda_g: Option<f64>,
    /// Frequency at β_g, rad/s.
    pub omega_g_rad_s: Option<f64>,
    /// The undamped β_cr (equal to `beta_cr` without damping in the case).
    pub undamped_beta_cr: Option<f64>,
    /// The lowest buckling factor μ₁ of the case's `[prestress]` on the structure
    /// without prestress (μ₁ times it buckles the structure; null: no prestress, or no
    /// compression to buckle it, said in `warnings`).
    pub buckling_factor: Option<f64>,
    /// μ₁ ΔT, the temperature change at buckling (null: no thermal prestress).
    pub delta_t_cr: Option<f64>,
    /// The membrane prestress resultants the point was solved with (null: no prestress).
    pub prestress_resultants: Option<ResultantsRecord>,
    /// The coalescence intervals opening below β_g other than β_cr's: humps whose peak g
    /// stays below `structural_damping_g`.
    pub humps: Option<Vec<CoalescenceRecord>>,
    /// Where the headline needs care (a hump's peak g within a factor 2 of
    /// `structural_damping_g`; a pair complex from β = 0⁺); empty when none.
    pub warnings: Vec<String>,
    /// Every coalescence interval found.
    pub coalescences: Option<Vec<CoalescenceRecord>>,
    /// The first static divergence below `beta_searched` (a real ω² through zero; null:
    /// none), which may come before β_cr.
    pub divergence: Option<DivergenceRecord>,
    /// The damped boundary, when the case has damping (μ or ζ).
    pub damped: Option<DampedRecord>,
    /// Modes in the final flutter basis.
    pub modes_used: Option<usize>,
    /// Whether β_g converged in the mode count (null for a fixed `modes.count`: no loop).
    pub mode_count_converged: Option<bool>,
    /// β_g and β_cr against mode count.
    pub mode_count_history: Option<Vec<ModeCountRecord>>,
    /// Whether β_g settled in the mesh-convergence check: confirmed within 0.5 % by one
    /// finer mesh, or (a point whose mode-count loop did not settle, or that moved)
    /// within 0.5 % on the last two of three meshes at least. Null: not checked (no
    /// boundary, a given mesh).
    pub mesh_converged: Option<bool>,
    /// β_g and β_cr on each mesh of the check, the last one reported (null: not checked).
    pub mesh_history: Option<Vec<MeshStepRecord>>,
    /// On a strip exact for its wall (cyclic, or symmetric without bending–twisting
    /// coupling), with flutter: the least share of harmonic n among the kept modes up
    /// to β_cr's pair (1 on a fine circumferential mesh; below 0.99999 the mesh check
    /// refines ny). Null elsewhere.
    pub circumferential_purity: Option<f64>,
    /// The β search limit.
    pub beta_max: Option<f64>,
    /// β the search reached: `coalescences` lists every interval opening below it (the
    /// first strong onset; 1.5 × it for the points with coalescence diagrams).
    pub beta_searched: Option<f64>,
    /// The circumferential model the point was solved with (shells of revolution; null
    /// otherwise): `shell.circumferential_model`, or `harmonic_pair` where `harmonic` on a
    /// mirror-symmetric wall meets flow at an angle in the case
    /// ([`crate::case::Case::circumferential_model`]).
    pub circumferential_model: Option<String>,
    /// Edge conditions as applied.
    pub boundary: BoundaryNames,
    /// Elements along α1.
    pub mesh_nx: usize,
    /// Elements along α2 (1 on a ring: the harmonic is exact around it).
    pub mesh_ny: usize,
    /// Zero-frequency in-plane modes left out of the flutter basis (1-based among all
    /// natural modes; e.g. the axial translation of a shell whose ends leave u free).
    pub dropped_modes: Option<Vec<usize>>,
    /// Natural modes of other circumferential harmonics (0, 2n, … on a strip) left out of
    /// the flutter basis (1-based among all natural modes).
    pub other_harmonic_modes: Option<Vec<usize>>,
    /// Free DOFs of the model.
    pub dofs: Option<usize>,
    /// V-g and V-f data of the tracked branches (only when asked for: `sweep --vg`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loci: Option<LociRecord>,
}

/// How the point was modelled: known before (and without) a solution.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSetup {
    /// Position in sweep order.
    pub index: usize,
    /// Swept values.
    pub params: Params,
    /// Nondimensional scales.
    pub scales: Option<Scales>,
    /// Circumferential model name.
    pub circumferential_model: Option<String>,
    /// Edge conditions.
    pub boundary: BoundaryNames,
    /// Mesh used.
    pub mesh: (usize, usize),
}

impl PointRecord {
    /// A point without results: `status` is the reason; `frequencies` when the modes
    /// are known.
    pub fn failed(setup: &PointSetup, status: String, frequencies: Option<Vec<f64>>) -> Self {
        let star = match (&frequencies, &setup.scales) {
            (Some(f), Some(s)) => Some(f.iter().map(|&w| s.omega_star(w)).collect()),
            _ => None,
        };
        Self {
            index: setup.index,
            params: setup.params.clone(),
            status,
            frequencies_rad_s: frequencies,
            frequency_star: star,
            beta_cr: None,
            omega_cr_rad_s: None,
            coalescing_modes: None,
            beta_star_cr: None,
            lambda_cr: None,
            omega_star_cr: None,
            structural_damping_g: None,
            beta_g: None,
            beta_star_g: None,
            lambda_g: None,
            omega_g_rad_s: None,
            undamped_beta_cr: None,
            buckling_factor: None,
            delta_t_cr: None,
            prestress_resultants: None,
            humps: None,
            warnings: Vec::new(),
            coalescences: None,
            divergence: None,
            damped: None,
            modes_used: None,
            mode_count_converged: None,
            mode_count_history: None,
            mesh_converged: None,
            mesh_history: None,
            circumferential_purity: None,
            beta_max: None,
            beta_searched: None,
            circumferential_model: setup.circumferential_model.clone(),
            boundary: setup.boundary.clone(),
            mesh_nx: setup.mesh.0,
            mesh_ny: setup.mesh.1,
            dropped_modes: None,
            other_harmonic_modes: None,
            dofs: None,
            loci: None,
        }
    }

    /// The record of a solved point.
    pub fn solved(setup: &PointSetup, s: &Scales, r: &FlutterResult, dofs: usize) -> Self {
        // β_cr's pair: humps may open before it.
        let first = r.critical();
        let mut out = Self::failed(setup, "ok".into(), Some(r.frequencies.clone()));
        out.beta_cr = r.beta_cr;
        out.omega_cr_rad_s = r.omega_cr;
        out.coalescing_modes = first.map(basis_pair);
        out.beta_star_cr = r.beta_cr.map(|b| s.beta_star(b));
        out.lambda_cr = r.beta_cr.map(|b| s.lambda(b));
        out.omega_star_cr = r.omega_cr.map(|w| s.omega_star(w));
        out.structural_damping_g = Some(r.structural_damping_g);
        out.beta_g = r.beta_g;
        out.beta_star_g = r.beta_g.map(|b| s.beta_star(b));
        out.lambda_g = r.beta_g.map(|b| s.lambda(b));
        out.omega_g_rad_s = r.omega_g;
        out.undamped_beta_cr = r.undamped_beta_cr;
        let records = |cs: &[aeroshell::flutter::Coalescence]| {
            Some(cs.iter().map(|c| CoalescenceRecord::new(c, s)).collect())
        };
        out.humps = records(&r.humps);
        out.warnings = r.warnings.clone();
        out.coalescences = records(&r.coalescences);
        out.divergence = r.divergence.as_ref().map(|d| DivergenceRecord::new(d, s));
        out.damped = r.damped.as_ref().map(|d| DampedRecord::new(d, s));
        out.modes_used = Some(r.info.modes_used);
        // A fixed `modes.count` ran no convergence loop: null, not true.
        out.mode_count_converged = (!r.info.fixed_count).then_some(r.info.converged);
        out.mode_count_history = Some(
            r.info
                .history
                .iter()
                .map(|h| ModeCountRecord {
                    modes: h.modes,
                    beta_g: h.beta_g,
                    beta_cr: h.beta_cr,
                })
                .collect(),
        );
        out.circumferential_purity = r.info.circumferential_purity;
        out.beta_max = Some(r.info.beta_max);
        out.beta_searched = Some(r.info.beta_searched);
        out.dropped_modes = Some(r.info.dropped_modes.iter().map(|i| i + 1).collect());
        out.other_harmonic_modes =
            Some(r.info.other_harmonic_modes.iter().map(|i| i + 1).collect());
        out.dofs = Some(dofs);
        out
    }

    /// False when the mode-count loop or the mesh check of this point did not converge
    /// (`mode_count_converged` or `mesh_converged` false); true otherwise.
    pub fn is_converged(&self) -> bool {
        self.mode_count_converged != Some(false) && self.mesh_converged != Some(false)
    }

    /// A named scalar result (`beta_cr`, `beta_star_cr`, `lambda_cr`, `omega_cr_rad_s`,
    /// `omega_star_cr`, `beta_g`, `beta_star_g`, `lambda_g`, `undamped_beta_cr`,
    /// `buckling_factor`, `delta_t_cr`,
    /// `frequency_K`, `frequency_star_K`), when the point was solved (status `ok`) and the
    /// value is finite.
    pub fn quantity(&self, name: &str) -> Option<f64> {
        if self.status != "ok" {
            return None;
        }
        let nth = |list: &Option<Vec<f64>>, k: &str| {
            let k: usize = k.parse().ok()?;
            list.as_ref()?.get(k.checked_sub(1)?).copied()
        };
        let v = match name {
            "beta_cr" => self.beta_cr,
            "beta_star_cr" => self.beta_star_cr,
            "lambda_cr" => self.lambda_cr,
            "omega_cr_rad_s" => self.omega_cr_rad_s,
            "omega_star_cr" => self.omega_star_cr,
            "beta_g" => self.beta_g,
            "beta_star_g" => self.beta_star_g,
            "lambda_g" => self.lambda_g,
            "undamped_beta_cr" => self.undamped_beta_cr,
            "buckling_factor" => self.buckling_factor,
            "delta_t_cr" => self.delta_t_cr,
            _ => {
                if let Some(k) = name.strip_prefix("frequency_star_") {
                    nth(&self.frequency_star, k)
                } else if let Some(k) = name.strip_prefix("frequency_") {
                    nth(&self.frequencies_rad_s, k)
                } else {
                    None
                }
            }
        };
        v.filter(|x| x.is_finite())
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A record with no results at `index` with the given params.
    pub(crate) fn blank(index: usize, params: &[(&str, f64)]) -> PointRecord {
        let setup = PointSetup {
            index,
            params: Params(
                params
                    .iter()
                    .map(|&(k, v)| Param {
                        key: k.into(),
                        value: v,
                        integer: k == "n",
                    })
                    .collect(),
            ),
            scales: None,
            circumferential_model: None,
            boundary: BoundaryNames {
                x0: "clamped".into(),
                x1: "clamped".into(),
                y0: "clamped".into(),
                y1: "clamped".into(),
            },
            mesh: (4, 4),
        };
        PointRecord::failed(&setup, "ok".into(), Some(vec![0.5, 2.0, 3.0]))
    }

    #[test]
    fn quantities_and_serialised_params() {
        let mut r = blank(3, &[("theta_deg", 22.5), ("n", 9.0)]);
        r.beta_cr = Some(10.0);
        r.frequency_star = Some(vec![1.0, f64::NAN]);
        assert_eq!(r.quantity("beta_cr"), Some(10.0));
        assert_eq!(r.quantity("frequency_2"), Some(2.0));
        assert_eq!(r.quantity("frequency_star_1"), Some(1.0));
        assert_eq!(r.quantity("frequency_star_2"), None);
        assert_eq!(r.quantity("frequency_0"), None);
        assert_eq!(r.quantity("frequency_4"), None);
        assert_eq!(r.quantity("lambda_cr"), None);
        assert_eq!(r.quantity("beta_g"), None);
        r.beta_g = Some(30.0);
        r.beta_star_g = Some(300.0);
        assert_eq!(r.quantity("beta_g"), Some(30.0));
        assert_eq!(r.quantity("beta_star_g"), Some(300.0));
        assert_eq!(r.quantity("strong_beta_cr"), None);
        r.beta_g = None;
        r.beta_star_g = None;
        let j = serde_json::to_string(&r).unwrap();
        assert!(
            j.starts_with(r#"{"index":3,"theta_deg":22.5,"n":9,"status":"ok","#),
            "{j}"
        );
        assert_eq!(r.params.label(), "theta_deg=22.5 n=9");
    }
}
