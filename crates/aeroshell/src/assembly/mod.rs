//! DOF numbering and sparse assembly: the pattern is built once, values refilled.

mod dof_map;
mod pattern;
mod product;
mod restrict;
mod rows;

pub use dof_map::DofMap;
pub use pattern::Pattern;
pub use product::spmm;
pub(crate) use product::{spmm_into, spmm_t_into, spmm_t_pair_into};
pub(crate) use restrict::restricted;
pub(crate) use rows::RowShared;
