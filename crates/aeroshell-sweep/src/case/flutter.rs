//! `[flutter]`: the flutter criterion.

use super::CaseError;
use serde::{Deserialize, Serialize};

/// The flutter criterion (formulation.md, "Required damping").
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlutterSpec {
    /// The structural damping g the structure has (hysteretic, on the whole operator):
    /// a branch flutters where the damping it requires reaches it. Absent: 0.01 without
    /// damping in the case, 0 with it (`aero.mu`, `aero.velocity` or
    /// `modes.damping_ratio`), whose boundary is then the damped system's. 0 gives the
    /// first coalescence of any strength.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structural_damping_g: Option<f64>,
}

impl FlutterSpec {
    /// `structural_damping_g` finite and >= 0 (the core's rule).
    pub fn validate(&self) -> Result<(), CaseError> {
        if let Some(g) = self.structural_damping_g {
            aeroshell::flutter::check_structural_damping_g(g)?;
        }
        Ok(())
    }
}
