//! Truncated cone: α1 = s along the generator from the small end, α2 = θ,
//! A1 = 1, A2 = r(s) = r1 + s sin α, 1/R1 = 0, 1/R2 = cos α / r(s).

use super::{Metric, Surface};
use crate::error::{Error, Result, positive};

/// Cone frustum: generator length L, small-end radius r1, semi-vertex angle α.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    /// Generator (slant) length.
    pub length: f64,
    /// Small-end radius.
    pub r1: f64,
    /// Semi-vertex angle in radians.
    pub alpha: f64,
}

impl Cone {
    /// A validated cone; the semi-vertex angle is in degrees, 0 ≤ α < 90.
    pub fn new(length: f64, r1: f64, semi_vertex_deg: f64) -> Result<Self> {
        if !(semi_vertex_deg.is_finite() && (0.0..90.0).contains(&semi_vertex_deg)) {
            return Err(Error::invalid(
                "geometry.semi_vertex_deg",
                semi_vertex_deg,
                "in [0, 90)",
            ));
        }
        Ok(Self {
            length: positive("geometry.length", length)?,
            r1: positive("geometry.radius", r1)?,
            alpha: semi_vertex_deg.to_radians(),
        })
    }

    /// Radius of the parallel at s.
    pub(crate) fn radius_at(&self, s: f64) -> f64 {
        self.r1 + s * self.alpha.sin()
    }
}

impl Surface for Cone {
    fn metric(&self, s: f64, _: f64) -> Metric {
        let (sa, ca) = self.alpha.sin_cos();
        let r = self.radius_at(s);
        Metric {
            a2: r,
            a2_1: sa,
            k2: ca / r,
            k2_1: -ca * sa / (r * r),
            ..Metric::FLAT
        }
    }
    fn position(&self, s: f64, t: f64) -> [f64; 3] {
        let r = self.radius_at(s);
        [s * self.alpha.cos(), r * t.sin(), r * t.cos()]
    }
    fn extent(&self) -> (f64, f64) {
        (self.length, 2.0 * std::f64::consts::PI)
    }
    fn is_revolution(&self) -> bool {
        true
    }
}
