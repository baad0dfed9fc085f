//! Closed circular cylinder: α1 = x, α2 = θ, A1 = 1, A2 = R, 1/R2 = 1/R.

use super::{Metric, Surface};
use crate::error::{Result, positive};

/// Circular cylinder of length L and radius R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Cylinder {
    /// Length.
    pub(crate) length: f64,
    /// Radius.
    pub(crate) r: f64,
}

impl Cylinder {
    /// A validated cylinder.
    pub(crate) fn new(length: f64, r: f64) -> Result<Self> {
        Ok(Self {
            length: positive("geometry.length", length)?,
            r: positive("geometry.radius", r)?,
        })
    }
}

impl Surface for Cylinder {
    fn metric(&self, _: f64, _: f64) -> Metric {
        Metric {
            a2: self.r,
            k2: 1.0 / self.r,
            ..Metric::FLAT
        }
    }
    fn position(&self, x: f64, t: f64) -> [f64; 3] {
        [x, self.r * t.sin(), self.r * t.cos()]
    }
    fn extent(&self) -> (f64, f64) {
        (self.length, 2.0 * std::f64::consts::PI)
    }
    fn is_revolution(&self) -> bool {
        true
    }
}
