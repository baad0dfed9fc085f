//! Open panels: flat plate, cylindrical, spherical and doubly curved shallow panels.

use super::{Metric, Surface};
use crate::error::{Result, positive};

/// Flat rectangular plate a × b: A1 = A2 = 1, no curvature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plate {
    /// Length along α1 = x.
    pub a: f64,
    /// Width along α2 = y.
    pub b: f64,
}

impl Plate {
    /// A validated plate.
    pub fn new(a: f64, b: f64) -> Result<Self> {
        Ok(Self {
            a: positive("geometry.length", a)?,
            b: positive("geometry.width", b)?,
        })
    }
}

impl Surface for Plate {
    fn metric(&self, _: f64, _: f64) -> Metric {
        Metric::FLAT
    }
    fn position(&self, x: f64, y: f64) -> [f64; 3] {
        [x, y, 0.0]
    }
    fn extent(&self) -> (f64, f64) {
        (self.a, self.b)
    }
}

/// Cylindrical panel, axis along α1 = x, α2 = arc length y: A1 = A2 = 1, 1/R2 = 1/R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CylindricalPanel {
    /// Axial length.
    pub(crate) a: f64,
    /// Arc width.
    pub(crate) b: f64,
    /// Radius.
    pub(crate) r: f64,
}

impl CylindricalPanel {
    /// A validated cylindrical panel.
    pub(crate) fn new(a: f64, b: f64, r: f64) -> Result<Self> {
        Ok(Self {
            a: positive("geometry.length", a)?,
            b: positive("geometry.width", b)?,
            r: positive("geometry.radius", r)?,
        })
    }
}

impl Surface for CylindricalPanel {
    fn metric(&self, _: f64, _: f64) -> Metric {
        Metric {
            k2: 1.0 / self.r,
            ..Metric::FLAT
        }
    }
    fn position(&self, x: f64, y: f64) -> [f64; 3] {
        let t = (y - 0.5 * self.b) / self.r;
        [x, self.r * t.sin(), self.r * (t.cos() - 1.0)]
    }
    fn extent(&self) -> (f64, f64) {
        (self.a, self.b)
    }
}

/// Spherical panel of radius R, exact: α1 = meridian arc s measured from the panel
/// edge, α2 = parallel arc at the equator. With φ = (s − a/2)/R the latitude,
/// A1 = 1, A2 = cos φ, 1/R1 = 1/R2 = 1/R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SphericalPanel {
    /// Meridian arc length.
    pub(crate) a: f64,
    /// Equatorial arc width.
    pub(crate) b: f64,
    /// Radius.
    pub(crate) r: f64,
}

impl SphericalPanel {
    /// A validated spherical panel (a < πR so the panel stays off the poles).
    pub(crate) fn new(a: f64, b: f64, r: f64) -> Result<Self> {
        let s = Self {
            a: positive("geometry.length", a)?,
            b: positive("geometry.width", b)?,
            r: positive("geometry.radius", r)?,
        };
        if a >= 0.9 * std::f64::consts::PI * r {
            return Err(crate::Error::invalid(
                "geometry.length",
                a,
                "< 0.9 π radius (panel must stay off the poles)",
            ));
        }
        Ok(s)
    }
}

impl Surface for SphericalPanel {
    fn metric(&self, s: f64, _: f64) -> Metric {
        let phi = (s - 0.5 * self.a) / self.r;
        let k = 1.0 / self.r;
        Metric {
            a2: phi.cos(),
            a2_1: -phi.sin() * k,
            k1: k,
            k2: k,
            ..Metric::FLAT
        }
    }
    fn position(&self, s: f64, y: f64) -> [f64; 3] {
        let phi = (s - 0.5 * self.a) / self.r;
        let th = (y - 0.5 * self.b) / self.r;
        let rr = self.r * phi.cos();
        [self.r * phi.sin(), rr * th.sin(), rr * th.cos() - self.r]
    }
    fn extent(&self) -> (f64, f64) {
        (self.a, self.b)
    }
}

/// Doubly curved shallow panel: A1 = A2 = 1, 1/R1 = 1/Rx, 1/R2 = 1/Ry (either may be 0
/// through an infinite radius).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DoublyCurvedPanel {
    /// Length along x.
    pub(crate) a: f64,
    /// Width along y.
    pub(crate) b: f64,
    /// Radius of curvature along x (may be infinite).
    pub(crate) rx: f64,
    /// Radius of curvature along y (may be infinite).
    pub(crate) ry: f64,
}

impl DoublyCurvedPanel {
    /// A validated doubly curved panel; a radius must be non-zero (its sign gives the
    /// side of the centre of curvature, ±∞ for none).
    pub(crate) fn new(a: f64, b: f64, rx: f64, ry: f64) -> Result<Self> {
        for (k, v) in [("geometry.radius_x", rx), ("geometry.radius_y", ry)] {
            if v.is_nan() || v == 0.0 {
                return Err(crate::Error::invalid(
                    k,
                    v,
                    "non-zero (inf for no curvature)",
                ));
            }
        }
        Ok(Self {
            a: positive("geometry.length", a)?,
            b: positive("geometry.width", b)?,
            rx,
            ry,
        })
    }
}

impl Surface for DoublyCurvedPanel {
    fn metric(&self, _: f64, _: f64) -> Metric {
        Metric {
            k1: 1.0 / self.rx,
            k2: 1.0 / self.ry,
            ..Metric::FLAT
        }
    }
    fn position(&self, x: f64, y: f64) -> [f64; 3] {
        let (dx, dy) = (x - 0.5 * self.a, y - 0.5 * self.b);
        [x, y, -0.5 * (dx * dx / self.rx + dy * dy / self.ry)]
    }
    fn extent(&self) -> (f64, f64) {
        (self.a, self.b)
    }
}
