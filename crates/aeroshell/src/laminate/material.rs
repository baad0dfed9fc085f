//! An orthotropic ply material in its principal axes.

use crate::error::{Error, Result, finite, positive};
use nalgebra::Matrix3;

/// Orthotropic lamina: moduli along (1) and across (2) the fibres, in-plane shear modulus,
/// major Poisson ratio, mass density per unit volume and the coefficients of thermal
/// expansion along and across the fibres (0 unless given: no thermal strain).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "MaterialFields")]
pub struct Material {
    /// E1, along the fibres.
    pub e1: f64,
    /// E2, across the fibres.
    pub e2: f64,
    /// G12.
    pub g12: f64,
    /// ν12, major Poisson ratio.
    pub nu12: f64,
    /// ρ, mass per unit volume.
    pub rho: f64,
    /// α1, thermal expansion along the fibres (strain per unit temperature change).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub alpha1: f64,
    /// α2, thermal expansion across the fibres.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub alpha2: f64,
}

/// Serde's test for leaving an unset expansion coefficient out of the output.
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Material {
    /// A validated orthotropic material: E1, E2, G12, ρ > 0 and ν12² < E1/E2
    /// (positive-definite plane-stress stiffness).
    pub fn new(e1: f64, e2: f64, g12: f64, nu12: f64, rho: f64) -> Result<Self> {
        Self::named("material", e1, e2, g12, nu12, rho)
    }

    /// As [`Material::new`], with error keys prefixed by `prefix` (e.g. `materials.boron`).
    pub fn named(prefix: &str, e1: f64, e2: f64, g12: f64, nu12: f64, rho: f64) -> Result<Self> {
        positive(&format!("{prefix}.e1"), e1)?;
        positive(&format!("{prefix}.e2"), e2)?;
        positive(&format!("{prefix}.g12"), g12)?;
        positive(&format!("{prefix}.rho"), rho)?;
        if !nu12.is_finite() {
            return Err(Error::invalid(format!("{prefix}.nu12"), nu12, "finite"));
        }
        if nu12 * nu12 >= e1 / e2 {
            return Err(Error::invalid(
                format!("{prefix}.nu12"),
                nu12,
                format!("such that nu12^2 < e1/e2 = {:.6}", e1 / e2),
            ));
        }
        Ok(Self {
            e1,
            e2,
            g12,
            nu12,
            rho,
            alpha1: 0.0,
            alpha2: 0.0,
        })
    }

    /// This material with the thermal expansion coefficients α1 (along the fibres) and α2
    /// (across), each finite (errors name `material.alpha1`, `material.alpha2`).
    pub fn with_expansion(self, alpha1: f64, alpha2: f64) -> Result<Self> {
        self.with_expansion_named("material", alpha1, alpha2)
    }

    /// As [`Material::with_expansion`], with error keys prefixed by `prefix`.
    pub fn with_expansion_named(self, prefix: &str, alpha1: f64, alpha2: f64) -> Result<Self> {
        finite(&format!("{prefix}.alpha1"), alpha1)?;
        finite(&format!("{prefix}.alpha2"), alpha2)?;
        Ok(Self {
            alpha1,
            alpha2,
            ..self
        })
    }

    /// True when the material has a thermal expansion (α1 or α2 ≠ 0).
    pub(crate) fn expands(&self) -> bool {
        self.alpha1 != 0.0 || self.alpha2 != 0.0
    }

    /// An isotropic material (G = E / (2(1 + ν))); errors name `material.e`, `material.nu`
    /// and `material.rho`.
    pub fn isotropic(e: f64, nu: f64, rho: f64) -> Result<Self> {
        positive("material.e", e)?;
        if !(nu > -1.0 && nu < 1.0) {
            return Err(Error::invalid("material.nu", nu, "in (-1, 1)"));
        }
        Self::new(e, e, e / (2.0 * (1.0 + nu)), nu, rho)
    }

    /// Checks the rules of [`Material::new`] on a material built field by field, with
    /// error keys prefixed by `prefix`.
    pub(crate) fn validate(&self, prefix: &str) -> Result<()> {
        Self::named(prefix, self.e1, self.e2, self.g12, self.nu12, self.rho)?
            .with_expansion_named(prefix, self.alpha1, self.alpha2)
            .map(drop)
    }

    /// ν21 = ν12 E2 / E1.
    pub(crate) fn nu21(&self) -> f64 {
        self.nu12 * self.e2 / self.e1
    }

    /// Reduced plane-stress stiffness Q in the principal axes (engineering shear strain).
    pub fn q(&self) -> Matrix3<f64> {
        let d = 1.0 - self.nu12 * self.nu21();
        let q11 = self.e1 / d;
        let q22 = self.e2 / d;
        let q12 = self.nu12 * self.e2 / d;
        Matrix3::new(q11, q12, 0.0, q12, q22, 0.0, 0.0, 0.0, self.g12)
    }
}

/// The serialized fields of a [`Material`]; deserializing validates them.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct MaterialFields {
    e1: f64,
    e2: f64,
    g12: f64,
    nu12: f64,
    rho: f64,
    #[serde(default)]
    alpha1: f64,
    #[serde(default)]
    alpha2: f64,
}

impl TryFrom<MaterialFields> for Material {
    type Error = Error;
    fn try_from(f: MaterialFields) -> Result<Self> {
        Material::new(f.e1, f.e2, f.g12, f.nu12, f.rho)?.with_expansion(f.alpha1, f.alpha2)
    }
}
