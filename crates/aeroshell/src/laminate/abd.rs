//! A laminate and its A, B, D stiffness matrices.

use super::{Material, Ply, parse_layup, qbar};
use crate::error::{Error, Result, positive};
use nalgebra::{Matrix3, Matrix6};

/// Stacking of plies from bottom (z = −h/2) to top.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "LaminateFields")]
pub struct Laminate {
    plies: Vec<Ply>,
}

/// Laminate stiffness: N = A ε + B κ, M = B ε + D κ (γ12 and 2κ12 as shear entries).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Abd {
    /// Extensional stiffness.
    pub a: Matrix3<f64>,
    /// Coupling stiffness.
    pub b: Matrix3<f64>,
    /// Bending stiffness.
    pub d: Matrix3<f64>,
}

impl Abd {
    /// The 6×6 matrix [[A, B], [B, D]].
    pub fn matrix(&self) -> Matrix6<f64> {
        let mut c = Matrix6::zeros();
        c.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.a);
        c.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.b);
        c.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.b);
        c.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.d);
        c
    }

    /// True when the wall is its own mirror image about an α1 line: no coupling between
    /// the normal strains and curvatures (ε1, ε2, κ1, κ2) and the shear and twist
    /// (γ12, κ12), i.e. A16 = A26 = B16 = B26 = D16 = D26 = 0 (each within 10⁻¹² of
    /// √(Cii Cjj)). Reflection θ → −θ flips γ12 and κ12 only, so such a wall (isotropic,
    /// cross-ply, specially orthotropic) has modes even or odd about every generator.
    pub fn is_reflection_symmetric(&self) -> bool {
        let c = self.matrix();
        [0usize, 1, 3, 4].iter().all(|&i| {
            [2usize, 5]
                .iter()
                .all(|&j| c[(i, j)].abs() <= 1e-12 * (c[(i, i)] * c[(j, j)]).abs().sqrt())
        })
    }
}

impl Laminate {
    /// A laminate from explicit plies (bottom first); every thickness must be > 0, every
    /// angle finite and every material valid (its fields are public, so it is checked
    /// again here: keys `laminate.plies[i].material.e1`, …).
    pub fn new(plies: Vec<Ply>) -> Result<Self> {
        if plies.is_empty() {
            return Err(Error::invalid("laminate.plies", "[]", "a non-empty list"));
        }
        for (i, p) in plies.iter().enumerate() {
            p.material
                .validate(&format!("laminate.plies[{i}].material"))?;
            positive(&format!("laminate.plies[{i}].thickness"), p.thickness)?;
            if !p.angle_deg.is_finite() {
                return Err(Error::invalid(
                    format!("laminate.plies[{i}].angle_deg"),
                    p.angle_deg,
                    "finite",
                ));
            }
        }
        Ok(Self { plies })
    }

    /// Plies of one material at the given angles sharing the total `thickness` equally.
    pub fn from_angles(material: Material, angles_deg: &[f64], thickness: f64) -> Result<Self> {
        positive("laminate.thickness", thickness)?;
        if angles_deg.is_empty() {
            return Err(Error::invalid(
                "laminate.angles_deg",
                "[]",
                "a non-empty list",
            ));
        }
        if let Some(i) = angles_deg.iter().position(|a| !a.is_finite()) {
            return Err(Error::invalid(
                format!("laminate.angles_deg[{i}]"),
                angles_deg[i],
                "finite",
            ));
        }
        let t = thickness / angles_deg.len() as f64;
        Self::new(
            angles_deg
                .iter()
                .map(|&a| Ply {
                    material,
                    angle_deg: a,
                    thickness: t,
                })
                .collect(),
        )
    }

    /// Plies from a layup code such as `[0/±θ/90]s`, symbols substituted from `symbols`.
    pub fn from_layup(
        material: Material,
        code: &str,
        thickness: f64,
        symbols: &[(&str, f64)],
    ) -> Result<Self> {
        let angles = parse_layup(code, symbols)?;
        Self::from_angles(material, &angles, thickness)
    }

    /// A single isotropic layer.
    pub fn single(material: Material, thickness: f64) -> Result<Self> {
        Self::from_angles(material, &[0.0], thickness)
    }

    /// The plies, bottom first.
    pub fn plies(&self) -> &[Ply] {
        &self.plies
    }

    /// Total thickness h.
    pub fn thickness(&self) -> f64 {
        self.plies.iter().map(|p| p.thickness).sum()
    }

    /// Mass per unit area I0 = Σ ρk tk.
    pub fn areal_density(&self) -> f64 {
        self.plies
            .iter()
            .map(|p| p.material.rho * p.thickness)
            .sum()
    }

    /// [A, B, D] = Σk Q̄k ∫ (1, z, z²) dz over ply k.
    pub fn abd(&self) -> Abd {
        let h = self.thickness();
        let mut z0 = -0.5 * h;
        let (mut a, mut b, mut d) = (Matrix3::zeros(), Matrix3::zeros(), Matrix3::zeros());
        for p in &self.plies {
            let z1 = z0 + p.thickness;
            let q = qbar(&p.material.q(), p.angle_deg);
            a += q * (z1 - z0);
            b += q * ((z1 * z1 - z0 * z0) / 2.0);
            d += q * ((z1 * z1 * z1 - z0 * z0 * z0) / 3.0);
            z0 = z1;
        }
        Abd { a, b, d }
    }

    /// The seed's reference flexural rigidity D = E2 h³ / (12 (1 − ν12²)) of the first ply's material.
    pub fn reference_rigidity(&self) -> f64 {
        let m = self.plies[0].material;
        let h = self.thickness();
        m.e2 * h.powi(3) / (12.0 * (1.0 - m.nu12 * m.nu12))
    }
}

/// The serialized fields of a [`Laminate`]; deserializing validates them.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LaminateFields {
    plies: Vec<Ply>,
}

impl TryFrom<LaminateFields> for Laminate {
    type Error = Error;
    fn try_from(f: LaminateFields) -> Result<Self> {
        Laminate::new(f.plies)
    }
}
