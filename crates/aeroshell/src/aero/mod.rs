//! First-order piston-theory aerodynamic operators (formulation.md, "Aerodynamics").

mod piston;
mod w_block;

pub(crate) use piston::aero_blocks as piston_blocks;
pub use piston::{
    AeroOperators, aero_element, element_from_w_blocks, flow_coefficients, flow_stiffness,
};
pub(crate) use w_block::{AeroOperator, AeroWBlock};
