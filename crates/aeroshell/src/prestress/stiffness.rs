//! A model's prestress state, its geometric stiffness K_G, and the prestressed model of
//! stiffness K + K_G that every analysis of a model (natural modes, flutter, damping,
//! the required-damping boundary, mesh studies) takes as it is.

use super::axisymmetric::axisymmetric_resultants;
use super::membrane::membrane_resultants;
use super::static_solve::solved_resultants;
use super::{BucklingOptions, Prestress, PrestressField, PrestressState, Resultants};
use crate::Model;
use crate::eigen::ShiftInvert;
use crate::element::{geometric_matrix, ring_geometric_matrix};
use crate::error::{Error, Result};
use crate::model::Geometry;
use faer::Par;
use faer::sparse::SparseColMat;

/// Why a linear buckling factor of this structure and load is only an estimate: a
/// curved wall, a thermal moment or an extension–bending coupling bends it before it
/// buckles, and the linear model has no such pre-deflection.
fn estimate_warnings(model: &Model, load: &Prestress, field: &PrestressField) -> Vec<String> {
    let mut out = Vec::new();
    if !matches!(model.geometry(), Geometry::Plate { .. }) {
        out.push(
            "the structure is curved: the prestress bends it before it buckles (a bending \
             pre-deflection the linear model leaves out), so a buckling factor is only an estimate"
                .to_string(),
        );
    }
    let h = model.laminate().thickness();
    if !field.thermal.no_moment(h) {
        out.push(
            "the thermal moment M_T is not zero (an unsymmetric laminate or a through-thickness \
             gradient): it bends the wall before it buckles, so a buckling factor is only an \
             estimate"
                .to_string(),
        );
    }
    let abd = model.laminate().abd();
    let coupled = abd.b.abs().max() > 1e-12 * abd.a.abs().max() * h;
    let in_plane = load.nx != 0.0 || load.ny != 0.0 || load.nxy != 0.0 || load.axial_load != 0.0;
    if coupled && (in_plane || load.is_thermal()) {
        out.push(
            "the laminate couples extension and bending (B is not zero): the in-plane \
             prestress bends it before it buckles, so a buckling factor is only an estimate"
                .to_string(),
        );
    }
    out
}

impl Model {
    /// The membrane state of `load` on this model: the resultants at every Gauss point
    /// by the linear static solve or as the uniform membrane state
    /// ([`PrestressState`]), the thermal resultants, and the warnings (curvature,
    /// M_T ≠ 0, B ≠ 0: a buckling factor is then an estimate; a load that goes into the
    /// supports). A temperature change needs a ply with thermal expansion.
    pub fn prestress_field(&self, load: &Prestress) -> Result<PrestressField> {
        load.validate(self.surface())?;
        if load.is_thermal() && !self.laminate().plies().iter().any(|p| p.material.expands()) {
            let (key, value) = if load.delta_t != 0.0 {
                ("prestress.delta_t", load.delta_t)
            } else {
                ("prestress.delta_t_gradient", load.delta_t_gradient)
            };
            return Err(Error::invalid(
                key,
                value,
                "0 when no ply material has a thermal expansion (materials' alpha1, alpha2)",
            ));
        }
        let thermal = self
            .laminate()
            .thermal_resultants(load.delta_t, load.delta_t_gradient);
        let mut warnings = Vec::new();
        let resultants = match load.state {
            PrestressState::Membrane => membrane_resultants(self, load, &thermal),
            PrestressState::Solved if self.geometry().is_revolution() => {
                axisymmetric_resultants(self, load, &thermal, &mut warnings)?
            }
            PrestressState::Solved => solved_resultants(self, load, &thermal, &mut warnings)?,
        };
        let mut field = PrestressField {
            load: *load,
            resultants,
            thermal,
            warnings: Vec::new(),
        };
        let mut all = estimate_warnings(self, load, &field);
        all.append(&mut warnings);
        field.warnings = all;
        Ok(field)
    }

    /// K_G of the resultants `r` (those of [`Model::prestress_field`] on this model, or
    /// of an equally laid out state), assembled on the model's pattern: the surface
    /// element's ([`geometric_matrix`]) or the ring's ([`ring_geometric_matrix`]).
    pub(crate) fn geometric_stiffness(&self, r: &Resultants) -> Result<SparseColMat<usize, f64>> {
        let (mesh, surface) = (self.mesh(), self.surface());
        let order = self.quadrature_order();
        let ring = self.ring_waves();
        let per = if ring.is_some() { order } else { order * order };
        let count = mesh.element_count();
        if r.order != order || r.per_element != per || r.values.len() != per * count {
            return Err(Error::invalid(
                "prestress.resultants",
                format!(
                    "{} values, {} per element at order {}",
                    r.values.len(),
                    r.per_element,
                    r.order
                ),
                format!(
                    "{per} per element at order {order} on {count} elements (this model's Gauss points)"
                ),
            ));
        }
        let element = |e: usize| -> Vec<f64> {
            let rect = mesh.element_rect(e);
            let at = |p: usize| r.at(e, p);
            let kg = match ring {
                Some(n) => ring_geometric_matrix(surface, &rect, n, order, at),
                None => geometric_matrix(surface, &rect, order, at),
            };
            kg.as_slice().to_vec()
        };
        // On a shell of revolution the elements of an axial row share their matrix when
        // they share their resultants (an axisymmetric state).
        let nx = mesh.nx();
        let per_row = surface.is_revolution()
            && (0..count).all(|e| {
                let first = e % nx;
                (0..per).all(|p| r.at(e, p) == r.at(first, p))
            });
        if per_row {
            use rayon::prelude::*;
            let rows: Vec<Vec<f64>> = (0..nx).into_par_iter().map(element).collect();
            Ok(self.pattern().assemble(count, |e| rows[e % nx].clone()))
        } else {
            Ok(self.pattern().assemble(count, element))
        }
    }

    /// This structure prestressed by `load`: a model of stiffness K + K_G (every other
    /// operator shared) that keeps the prestress for output ([`Model::prestress`]), so
    /// natural modes, flutter, damping and mesh studies of it include the prestress.
    /// The prestress must lie below buckling: where K + K_G is not positive definite the
    /// linear model does not hold, and the load is refused with its buckling factor.
    /// On a prestressed model the new prestress replaces the old one.
    pub fn prestressed(&self, load: &Prestress) -> Result<Model> {
        let field = self.prestress_field(load)?;
        let kg = self.geometric_stiffness(&field.resultants)?;
        let mut k = self.base_stiffness().clone();
        for (x, g) in k.val_mut().iter_mut().zip(kg.val()) {
            *x += g;
        }
        if ShiftInvert::new(&k, self.mass(), None, Par::Seq).is_err() {
            let factor = self
                .buckling_of(field, &BucklingOptions::default())
                .map(|b| format!(" (buckling factor {:.6})", b.buckling_factor()))
                .unwrap_or_default();
            return Err(Error::invalid(
                "prestress",
                load.describe(),
                format!(
                    "below the buckling load: K + K_G must be positive definite{factor}; \
                     the linear prestress does not hold at or beyond buckling"
                ),
            ));
        }
        self.with_prestress(field, &kg)
    }
}
