//! First-order piston-theory aerodynamic operators (formulation.md, "Aerodynamics").

mod piston;
mod w_block;

pub use piston::{AeroOperators, aero_element, flow_coefficients, flow_stiffness};
pub(crate) use w_block::{AeroOperator, AeroWBlock};
