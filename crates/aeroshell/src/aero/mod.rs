//! First-order piston-theory aerodynamic operators (formulation.md, "Aerodynamics").

mod piston;
mod w_block;

pub(crate) use piston::aero_blocks as piston_blocks;
#[cfg(test)]
pub(crate) use piston::aero_element;
pub use piston::{AeroOperators, flow_stiffness};
pub(crate) use piston::{element_from_w_blocks, flow_coefficients};
pub(crate) use w_block::{AeroOperator, AeroWBlock};
