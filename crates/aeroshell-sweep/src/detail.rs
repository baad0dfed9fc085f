//! Per-point data too large for `results.json`, kept for a few points only: the
//! eigenvalue loci (coalescence diagrams) and the mode shapes (VTK).

use crate::nondim::Scales;
use crate::shapes::ShapeField;
use aeroshell::flutter::Loci;

/// Points of a sweep that keep details: all of them up to this many, else the first
/// point and the critical points of `minimize` (up to this many).
pub const DETAIL_POINTS: usize = 16;

/// Points with details search on to this factor × the first strong coalescence's β
/// (the other points stop at it), so that their coalescence diagrams show the loci
/// past the flutter onset, as the seed's Figs. 14–17.
pub const DIAGRAM_EXTENSION: f64 = 1.5;

/// Loci and shapes of one point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointDetail {
    /// The point.
    pub index: usize,
    /// Its nondimensional scales (β* on the diagram's axis).
    pub scales: Scales,
    /// Re √λ and Im √λ of every branch against β.
    pub loci: Loci,
    /// β_cr, marked on the diagram.
    pub beta_cr: Option<f64>,
    /// The coalescing pair (1-based basis modes = loci branches), drawn even when high.
    pub coalescing_modes: Option<[usize; 2]>,
    /// Mode shapes on the 3-D surface.
    pub shapes: ShapeField,
}
