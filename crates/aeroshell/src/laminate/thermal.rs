//! Thermal resultants of classical lamination theory.
//!
//! A temperature change ΔT(z) = ΔT + g z through the thickness (z from the mid-surface,
//! positive towards +w) gives each ply the free strain ᾱ ΔT(z); the resultants that hold
//! it are N_T = Σ Q̄ ᾱ ∫ ΔT(z) dz and M_T = Σ Q̄ ᾱ ∫ ΔT(z) z dz over each ply, and the
//! constitutive law becomes N = A ε + B κ − N_T, M = B ε + D κ − M_T (formulation.md,
//! "Prestress and geometric stiffness").

use super::{Laminate, alpha_bar, qbar};
use nalgebra::Vector3;

/// Thermal force and moment resultants (N_T, M_T), each (11, 22, 12) components.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThermalResultants {
    /// N_T = Σ Q̄ ᾱ ∫ ΔT dz.
    pub n: Vector3<f64>,
    /// M_T = Σ Q̄ ᾱ ∫ ΔT z dz.
    pub m: Vector3<f64>,
}

impl ThermalResultants {
    /// True when M_T = 0 (within 10⁻¹² of |N_T| h, or exactly when N_T = 0): no thermal
    /// bending moment.
    pub fn no_moment(&self, thickness: f64) -> bool {
        self.m.abs().max() <= 1e-12 * self.n.abs().max() * thickness
    }
}

impl Laminate {
    /// N_T and M_T for the temperature change ΔT(z) = `delta_t` + `gradient` z (z from the
    /// mid-surface towards +w; `gradient` = dT/dz), each ply's expansion ᾱ rotated to the
    /// laminate axes (`alpha_bar`):
    /// ∫ ΔT dz = ΔT (z1 − z0) + g (z1² − z0²)/2, ∫ ΔT z dz = ΔT (z1² − z0²)/2 + g (z1³ − z0³)/3.
    pub fn thermal_resultants(&self, delta_t: f64, gradient: f64) -> ThermalResultants {
        let mut z0 = -0.5 * self.thickness();
        let mut out = ThermalResultants::default();
        for p in self.plies() {
            let z1 = z0 + p.thickness;
            let qa = qbar(&p.material.q(), p.angle_deg) * alpha_bar(&p.material, p.angle_deg);
            let (d1, d2, d3) = (
                z1 - z0,
                (z1 * z1 - z0 * z0) / 2.0,
                (z1.powi(3) - z0.powi(3)) / 3.0,
            );
            out.n += qa * (delta_t * d1 + gradient * d2);
            out.m += qa * (delta_t * d2 + gradient * d3);
            z0 = z1;
        }
        out
    }
}
