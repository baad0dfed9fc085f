//! A ply and the rotated reduced stiffness Q̄(θ).

use super::Material;
use nalgebra::{Matrix3, Vector3};

/// One ply: material, fibre angle from α1 (degrees, positive towards α2) and thickness.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Ply {
    /// Ply material.
    pub material: Material,
    /// Fibre angle from α1 in degrees.
    pub angle_deg: f64,
    /// Ply thickness.
    pub thickness: f64,
}

/// Q̄ = T⁻¹ Q T⁻ᵀ (engineering shear): the standard transformed reduced stiffness,
/// Q̄11 = Q11 c⁴ + 2(Q12 + 2Q66) s²c² + Q22 s⁴, …, Q̄16 = (Q11 − Q12 − 2Q66) s c³ + (Q12 − Q22 + 2Q66) s³ c, …
pub fn qbar(q: &Matrix3<f64>, angle_deg: f64) -> Matrix3<f64> {
    let t = angle_deg.to_radians();
    let (s, c) = t.sin_cos();
    let (q11, q12, q22, q66) = (q[(0, 0)], q[(0, 1)], q[(1, 1)], q[(2, 2)]);
    let (c2, s2) = (c * c, s * s);
    let (c4, s4, s2c2) = (c2 * c2, s2 * s2, s2 * c2);
    let b11 = q11 * c4 + 2.0 * (q12 + 2.0 * q66) * s2c2 + q22 * s4;
    let b22 = q11 * s4 + 2.0 * (q12 + 2.0 * q66) * s2c2 + q22 * c4;
    let b12 = (q11 + q22 - 4.0 * q66) * s2c2 + q12 * (s4 + c4);
    let b66 = (q11 + q22 - 2.0 * q12 - 2.0 * q66) * s2c2 + q66 * (s4 + c4);
    let b16 = (q11 - q12 - 2.0 * q66) * s * c2 * c + (q12 - q22 + 2.0 * q66) * s2 * s * c;
    let b26 = (q11 - q12 - 2.0 * q66) * s2 * s * c + (q12 - q22 + 2.0 * q66) * s * c2 * c;
    Matrix3::new(b11, b12, b16, b12, b22, b26, b16, b26, b66)
}

/// The thermal expansion of a ply rotated by θ in the laminate axes, engineering shear:
/// ᾱ = (α1 c² + α2 s², α1 s² + α2 c², 2 (α1 − α2) s c), the strain a free ply takes per
/// unit temperature rise.
pub(crate) fn alpha_bar(material: &Material, angle_deg: f64) -> Vector3<f64> {
    let (s, c) = angle_deg.to_radians().sin_cos();
    let (a1, a2) = (material.alpha1, material.alpha2);
    Vector3::new(
        a1 * c * c + a2 * s * s,
        a1 * s * s + a2 * c * c,
        2.0 * (a1 - a2) * s * c,
    )
}
