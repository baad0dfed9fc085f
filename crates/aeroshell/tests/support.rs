//! Builders shared by the integration tests.

use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{CircumferentialModel, Geometry, Model, ModelOptions};

/// Steel-like isotropic material of the seed's cylinder.
pub fn steel() -> Material {
    Material::isotropic(30.0e6, 0.3, 7.33e-4).unwrap()
}

/// Aluminium-like isotropic material of the seed's cone.
pub fn cone_alloy() -> Material {
    Material::isotropic(6.5e6, 0.29, 8.33e-4).unwrap()
}

/// The seed's boron–epoxy (Table 2).
pub fn boron_epoxy() -> Material {
    Material::new(31.0e6, 2.7e6, 0.75e6, 0.28, 0.192e-3).unwrap()
}

/// The seed's graphite–epoxy of the shell examples (Figs. 7–12).
pub fn graphite_epoxy() -> Material {
    Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap()
}

/// Isotropic plate material (E = 1e7, ν = 0.3, ρ = 2.5e-4).
pub fn alu() -> Material {
    Material::isotropic(1.0e7, 0.3, 2.5e-4).unwrap()
}

/// D = E h³ / (12 (1 − ν²)) of an isotropic material.
pub fn rigidity(m: &Material, h: f64) -> f64 {
    m.e1 * h.powi(3) / (12.0 * (1.0 - m.nu12 * m.nu12))
}

/// A square plate a = b = 10 of thickness h with all edges `edge` on an nx × ny mesh.
pub fn square_plate(lam: Laminate, edge: EdgeCondition, nx: usize) -> Model {
    Model::new(
        Geometry::Plate {
            length: 10.0,
            width: 10.0,
        },
        lam,
        Boundary::all(edge),
        ModelOptions {
            nx: Some(nx),
            ny: Some(nx),
            ..Default::default()
        },
    )
    .unwrap()
}

/// The seed's cylinder (L = 40, R = 20), simply supported, as the default symmetric
/// strip of `n` waves with wall `lam`.
pub fn seed_strip(lam: Laminate, n: usize) -> Model {
    Model::new(
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        lam,
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(n),
            circumferential: CircumferentialModel::SymmetricStrip,
            ..Default::default()
        },
    )
    .unwrap()
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The default flutter search of `model` at flow angle ψ and structural damping `g`
/// (`None`: the default).
pub fn flutter_at(model: &Model, psi: f64, g: Option<f64>) -> aeroshell::flutter::FlutterResult {
    model
        .flutter(
            &aeroshell::flutter::Flow {
                flow_angle_deg: psi,
                ..Default::default()
            },
            &aeroshell::flutter::FlutterOptions {
                structural_damping_g: g,
                ..Default::default()
            },
        )
        .unwrap()
}
