//! Linear buckling: the lowest load factors μ of (K + μ K_G) φ = 0, μ scaling the whole
//! prestress (thermal and mechanical together).
//!
//! K is the model's stiffness without prestress and K_G that of the prestress at μ = 1.
//! Rigid in-plane motion the edges leave (the axial translation of a strip whose ends
//! leave u free) is held by point supports first ([`crate::supports`]): it is a null
//! vector of both K and K_G, so holding it changes no buckling factor. The pencil is
//! solved by [`crate::eigen::buckling_modes`].

use super::{Prestress, PrestressField};
use crate::Model;
use crate::assembly::restricted;
use crate::eigen::{EigenMethod, EigenOptions, buckling_modes};
use crate::error::Result;
use faer::Mat;

/// Knobs of the buckling solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BucklingOptions {
    /// Buckling factors wanted (the lowest; fewer when fewer are positive).
    pub count: usize,
    /// Eigen-solver path, dense limit, residual tolerance and parallelism.
    pub eigen: EigenOptions,
}

impl Default for BucklingOptions {
    fn default() -> Self {
        Self {
            count: 4,
            eigen: EigenOptions::default(),
        }
    }
}

/// The buckling factors of a prestress and their modes.
#[derive(Debug, Clone)]
pub struct Buckling {
    /// μ ascending: μ times the prestress buckles the structure.
    pub factors: Vec<f64>,
    /// Buckling modes (the model's DOFs, one per column, K-normalised: φᵀ K φ = 1).
    pub modes: Mat<f64>,
    /// μ₁ ΔT: the temperature change at buckling (with the other loads scaled alike);
    /// none without a temperature change.
    pub delta_t_cr: Option<f64>,
    /// μ₁ dT/dz: the through-thickness gradient at buckling; none without one.
    pub delta_t_gradient_cr: Option<f64>,
    /// The prestress at μ = 1.
    pub field: PrestressField,
    /// Where the linear factor is only an estimate, or a load went into a support (the
    /// prestress's warnings).
    pub warnings: Vec<String>,
    /// ‖(K + μ K_G) φ‖ / ‖K φ‖ of each pair.
    pub residuals: Vec<f64>,
    /// The eigen-solver path taken.
    pub method: EigenMethod,
}

impl Buckling {
    /// The lowest buckling factor μ₁.
    pub fn buckling_factor(&self) -> f64 {
        self.factors[0]
    }
}

impl Model {
    /// The lowest buckling factors of `load` on this structure (its stiffness without
    /// any prestress it carries), with modes, ΔT_cr and the prestress's warnings. A
    /// prestress without compression anywhere is refused (it has no positive factor).
    pub fn buckling(&self, load: &Prestress, opts: &BucklingOptions) -> Result<Buckling> {
        let field = self.prestress_field(load)?;
        self.buckling_of(field, opts)
    }

    /// As [`Model::buckling`] for a prestress state already computed on this model.
    pub(crate) fn buckling_of(
        &self,
        field: PrestressField,
        opts: &BucklingOptions,
    ) -> Result<Buckling> {
        let kg = self.geometric_stiffness(&field.resultants)?;
        let (k, dofs) = (self.base_stiffness(), self.dof_map());
        let n = dofs.len();
        let keep = if self.boundary().has_movable(self.geometry().is_revolution()) {
            vec![true; n]
        } else {
            crate::supports::without_rigid_motion(k, self.mass(), dofs)?.0
        };
        let all = keep.iter().all(|&x| x);
        let found = if all {
            buckling_modes(k, &kg, opts.count.min(n), &opts.eigen)?
        } else {
            let (kr, gr) = (restricted(k, &keep), restricted(&kg, &keep));
            buckling_modes(&kr, &gr, opts.count.min(kr.nrows()), &opts.eigen)?
        };
        let mut modes = Mat::<f64>::zeros(n, found.factors.len());
        let mut r = 0;
        for (i, &kp) in keep.iter().enumerate() {
            if kp {
                for c in 0..found.factors.len() {
                    modes[(i, c)] = found.vectors[(r, c)];
                }
                r += 1;
            }
        }
        let mu = found.factors[0];
        let load = field.load;
        Ok(Buckling {
            delta_t_cr: (load.delta_t != 0.0).then_some(mu * load.delta_t),
            delta_t_gradient_cr: (load.delta_t_gradient != 0.0)
                .then_some(mu * load.delta_t_gradient),
            warnings: field.warnings.clone(),
            factors: found.factors,
            modes,
            field,
            residuals: found.residuals,
            method: found.method,
        })
    }
}
