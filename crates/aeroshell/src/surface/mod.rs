//! Reference surfaces in orthogonal lines-of-curvature coordinates (α1, α2).
//!
//! A surface gives the Lamé parameters A1, A2, the principal curvatures 1/R1, 1/R2 and
//! their first derivatives at a point, plus a 3-D position for output. α1 is the
//! reference direction: flow at ψ = 0 runs along +α1 (formulation.md, "Surfaces").

mod cone;
mod cylinder;
mod panel;

pub use cone::Cone;
pub(crate) use cylinder::Cylinder;
pub use panel::Plate;
pub(crate) use panel::{CylindricalPanel, DoublyCurvedPanel, SphericalPanel};

/// Lamé parameters, curvatures and their first derivatives at one point.
/// `a1_2` is ∂A1/∂α2, `a2_1` is ∂A2/∂α1, `k2_1` is ∂(1/R2)/∂α1, and so on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct Metric {
    pub a1: f64,
    pub a2: f64,
    pub a1_1: f64,
    pub a1_2: f64,
    pub a2_1: f64,
    pub a2_2: f64,
    pub k1: f64,
    pub k2: f64,
    pub k1_1: f64,
    pub k1_2: f64,
    pub k2_1: f64,
    pub k2_2: f64,
}

impl Metric {
    /// A flat metric with unit Lamé parameters.
    pub(crate) const FLAT: Metric = Metric {
        a1: 1.0,
        a2: 1.0,
        a1_1: 0.0,
        a1_2: 0.0,
        a2_1: 0.0,
        a2_2: 0.0,
        k1: 0.0,
        k2: 0.0,
        k1_1: 0.0,
        k1_2: 0.0,
        k2_1: 0.0,
        k2_2: 0.0,
    };
}

/// A reference surface over the parameter rectangle [0, ℓ1] × [0, ℓ2].
pub trait Surface: Send + Sync + std::fmt::Debug {
    /// Metric at (α1, α2).
    fn metric(&self, a1: f64, a2: f64) -> Metric;
    /// Cartesian position of (α1, α2), for plots and VTK.
    fn position(&self, a1: f64, a2: f64) -> [f64; 3];
    /// Parameter extent (ℓ1, ℓ2) of the whole modelled surface; for shells of
    /// revolution ℓ2 = 2π.
    fn extent(&self) -> (f64, f64);
    /// True for closed shells of revolution (α2 = θ periodic).
    fn is_revolution(&self) -> bool {
        false
    }
}
