//! aeroshell: supersonic flutter of laminated composite plates, curved panels,
//! cylinders and cones by the finite element method.
//!
//! A [`Model`] is a surface ([`Geometry`]), a laminate ([`laminate::Laminate`], classical
//! lamination theory), edge conditions ([`mesh::Boundary`]) and a structured mesh of
//! 48-DOF bicubic-Hermite Sanders–Koiter shell elements; its stiffness, mass and
//! piston-theory operators are assembled once on one sparse pattern. [`Model::modes`]
//! solves K φ = ω² M φ ([`eigen`]); [`Model::flutter`] reduces the aeroelastic system to
//! the natural modes and finds the first coalescence of Ω² + β K̄a, raising the mode
//! count until β_cr has converged ([`flutter`]).
//!
//! The simply supported isotropic square plate: λ_cr = β a³ / D = 512.6 (Dowell).
//!
//! ```
//! use aeroshell::flutter::{Flow, FlutterBases, FlutterOptions};
//! use aeroshell::laminate::{Laminate, Material};
//! use aeroshell::mesh::{Boundary, EdgeCondition};
//! use aeroshell::{Geometry, Model, ModelOptions};
//!
//! let alu = Material::isotropic(10.0e6, 0.3, 2.588e-4)?;
//! let plate = Model::new(
//!     Geometry::Plate { length: 10.0, width: 10.0 },
//!     Laminate::single(alu, 0.1)?,
//!     Boundary::all(EdgeCondition::SimplySupported),
//!     ModelOptions::default(),
//! )?;
//! let r = plate.flutter(&Flow::default(), &FlutterOptions::default())?;
//! let d = 10.0e6 * 0.1f64.powi(3) / (12.0 * (1.0 - 0.09));
//! let lambda = r.beta_cr.expect("flutter below the search limit") * 10.0f64.powi(3) / d;
//! assert!((lambda - 512.6).abs() < 0.003 * 512.6, "lambda_cr = {lambda}");
//! assert_eq!(r.coalescing_modes, Some((1, 2)));
//!
//! // A flow-angle sweep shares the natural modes and their projections; each point
//! // stops at its boundary β_g (`Some(1.0)` × β_g) at the options' structural damping.
//! let bases = FlutterBases::new(&plate, &FlutterOptions::default())?;
//! let at = |psi: f64| {
//!     bases.flutter_at(&Flow { flow_angle_deg: psi, ..Flow::default() }, Some(1.0), None)
//!         .map(|r| r.beta_cr.expect("flutter"))
//! };
//! // A square isotropic plate: flow along x and along y give the same boundary.
//! assert!((at(0.0)? - at(90.0)?).abs() < 1e-6 * at(0.0)?);
//! # Ok::<(), aeroshell::Error>(())
//! ```
pub mod aero;
pub mod assembly;
pub mod eigen;
pub mod element;
pub mod error;
pub mod flutter;
pub mod harmonic;
pub mod laminate;
pub mod mesh;
pub mod model;
pub mod prestress;
pub mod study;
pub(crate) mod supports;
pub mod surface;
pub use error::{Error, Result};
pub use model::{CircumferentialModel, Geometry, Model, ModelOptions};
