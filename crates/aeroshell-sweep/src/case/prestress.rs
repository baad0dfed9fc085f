//! `[prestress]`: a temperature change and in-plane loads that prestress the structure
//! (the core's [`Prestress`]), and optionally its scale as a fraction of buckling.

use super::check::{finite, invalid, quoted};
use super::{CaseError, GeometryKind};
use aeroshell::prestress::{Prestress, PrestressState};
use serde::{Deserialize, Serialize};

/// The loads of [`Prestress`] by their case-file names (compression negative, x along
/// α1), the state, and `buckling_fraction`: when given, the loads are scaled to that
/// fraction of their buckling load (the lowest factor μ₁ of the unprestressed structure),
/// so that only their ratios matter.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PrestressSpec {
    /// Uniform temperature change ΔT (the plies need `alpha1`, `alpha2`).
    pub delta_t: f64,
    /// Through-thickness gradient dT/dz, z towards +w.
    pub delta_t_gradient: f64,
    /// N11 on the α1 edges of a plate or panel.
    pub nx: f64,
    /// N22 on the α2 edges of a plate or panel.
    pub ny: f64,
    /// N12 on the edges of a plate or panel.
    pub nxy: f64,
    /// Axial force per unit circumference of a cylinder or cone.
    pub axial_load: f64,
    /// External pressure (dead load on the +w face).
    pub pressure: f64,
    /// `solved` (default) or `membrane`.
    pub state: PrestressState,
    /// The loads scaled to this fraction of buckling, in [0, 1) (absent: as given).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub buckling_fraction: Option<f64>,
}

impl PrestressSpec {
    /// The core prestress of the given loads (before any `buckling_fraction` scaling).
    pub fn load(&self) -> Prestress {
        Prestress {
            delta_t: self.delta_t,
            delta_t_gradient: self.delta_t_gradient,
            nx: self.nx,
            ny: self.ny,
            nxy: self.nxy,
            axial_load: self.axial_load,
            pressure: self.pressure,
            state: self.state,
        }
    }

    /// Values finite, loads that the kind of structure takes, a fraction in [0, 1) of a
    /// non-zero load, a thermal load only with a material that expands (`expands`).
    pub fn validate(&self, kind: GeometryKind, expands: bool) -> Result<(), CaseError> {
        let load = self.load();
        for (k, v) in load.named() {
            finite(&format!("prestress.{k}"), v)?;
        }
        if kind.is_revolution() {
            for (k, v) in [("nx", self.nx), ("ny", self.ny), ("nxy", self.nxy)] {
                if v != 0.0 {
                    return Err(invalid(
                        format!("prestress.{k}"),
                        v,
                        format!(
                            "0 for kind = {} (give axial_load and pressure)",
                            quoted(kind.name())
                        ),
                    ));
                }
            }
        } else if self.axial_load != 0.0 {
            return Err(invalid(
                "prestress.axial_load",
                self.axial_load,
                format!(
                    "0 for kind = {} (give the edge resultants nx, ny, nxy)",
                    quoted(kind.name())
                ),
            ));
        }
        if load.is_thermal() && !expands {
            let (k, v) = if self.delta_t != 0.0 {
                ("delta_t", self.delta_t)
            } else {
                ("delta_t_gradient", self.delta_t_gradient)
            };
            return Err(invalid(
                format!("prestress.{k}"),
                v,
                "0 when no material has a thermal expansion (materials.NAME.alpha1, alpha2)",
            ));
        }
        if let Some(f) = self.buckling_fraction {
            if !(0.0..1.0).contains(&f) {
                return Err(invalid(
                    "prestress.buckling_fraction",
                    f,
                    "in [0, 1) (at or beyond buckling the linear prestress does not hold)",
                ));
            }
            if load.is_zero() {
                return Err(invalid(
                    "prestress.buckling_fraction",
                    f,
                    "used with a non-zero load (delta_t, delta_t_gradient, nx, ny, nxy, axial_load or pressure)",
                ));
            }
        }
        Ok(())
    }
}
