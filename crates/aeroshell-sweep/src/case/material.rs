//! `[materials.NAME]`: a named orthotropic ply material.

use super::CaseError;
use aeroshell::laminate::Material;
use serde::{Deserialize, Serialize};

/// Orthotropic lamina constants, in the case's units (ρ is mass per volume).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// E1, along the fibres.
    pub e1: f64,
    /// E2, across the fibres.
    pub e2: f64,
    /// G12, in-plane shear modulus.
    pub g12: f64,
    /// ν12, major Poisson ratio.
    pub nu12: f64,
    /// ρ, mass density per unit volume.
    pub rho: f64,
    /// α1, thermal expansion along the fibres (optional, 0: none).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub alpha1: f64,
    /// α2, thermal expansion across the fibres (optional, 0: none).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub alpha2: f64,
}

/// Leaves an unset expansion coefficient out of the serialised case.
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl MaterialSpec {
    /// The validated core material; error keys start with `materials.{name}`.
    pub fn to_material(&self, name: &str) -> Result<Material, CaseError> {
        let m = Material::named(
            &format!("materials.{name}"),
            self.e1,
            self.e2,
            self.g12,
            self.nu12,
            self.rho,
        )?
        .with_expansion_named(&format!("materials.{name}"), self.alpha1, self.alpha2)?;
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_rules_apply_with_the_key() {
        let ok = MaterialSpec {
            e1: 31.0e6,
            e2: 2.7e6,
            g12: 0.75e6,
            nu12: 0.28,
            rho: 0.192e-3,
            alpha1: 0.0,
            alpha2: 0.0,
        };
        assert_eq!(ok.to_material("b").unwrap().e1, 31.0e6);
        let bad = MaterialSpec { nu12: 5.0, ..ok };
        let m = bad.to_material("b").unwrap_err().to_string();
        assert!(
            m.starts_with("materials.b.nu12 must be such that nu12^2 < e1/e2"),
            "{m}"
        );
        let nan = MaterialSpec {
            g12: f64::NAN,
            ..ok
        };
        assert_eq!(
            nan.to_material("b").unwrap_err().to_string(),
            "materials.b.g12 must be finite, got NaN"
        );
    }
}
