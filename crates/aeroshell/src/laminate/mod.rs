//! Classical lamination theory: orthotropic plies, rotated stiffness Q̄(θ), the A, B, D
//! matrices, the thermal resultants N_T, M_T, and the layup-code parser.

mod abd;
mod layup;
mod material;
mod ply;
mod thermal;

pub use abd::{Abd, Laminate};
pub use layup::parse_layup;
pub use material::Material;
pub use ply::Ply;
pub(crate) use ply::alpha_bar;
pub use ply::qbar;
pub use thermal::ThermalResultants;
