//! `[aero]`: first-order piston theory, flow direction and aerodynamic damping.

use super::CaseError;
use super::check::{finite, invalid, positive_opt};
use aeroshell::flutter::{AeroDamping, Flow};
use serde::{Deserialize, Serialize};

/// Piston-theory settings (formulation.md, "Aerodynamics").
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSpec {
    /// Flow angle ψ from α1 in the tangent plane, degrees (default 0).
    #[serde(default)]
    pub flow_angle_deg: f64,
    /// Freestream Mach number M∞ > 1: needed for `curvature_correction` and for μ from `velocity`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<f64>,
    /// Include the curvature term c·w/(2 R2 √(M∞² − 1)) (default false).
    #[serde(default)]
    pub curvature_correction: bool,
    /// Include aerodynamic damping μ (default false).
    #[serde(default)]
    pub damping: bool,
    /// Freestream speed V, for μ = β (M∞² − 2)/((M∞² − 1) V).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<f64>,
    /// μ given directly (instead of `mach` and `velocity`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// Addition: upper limit of the β search (dimensional); no flutter below it is a result.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_max: Option<f64>,
}

impl AeroSpec {
    /// The core's damping model, `None` without aerodynamic damping (meaningful after
    /// [`AeroSpec::validate`]).
    pub fn damping_model(&self) -> Option<AeroDamping> {
        match (self.damping, self.mu, self.mach, self.velocity) {
            (false, ..) => None,
            (true, Some(mu), ..) => Some(AeroDamping::Mu(mu)),
            (true, None, Some(mach), Some(velocity)) => {
                Some(AeroDamping::MachVelocity { mach, velocity })
            }
            _ => None,
        }
    }

    /// Checks values and the keys each option needs.
    pub fn validate(&self) -> Result<(), CaseError> {
        Flow::check_angle(self.flow_angle_deg)?;
        if let Some(m) = self.mach
            && finite("aero.mach", m)? <= 1.0
        {
            return Err(invalid("aero.mach", m, "> 1 (supersonic)"));
        }
        positive_opt("aero.velocity", self.velocity)?;
        positive_opt("aero.beta_max", self.beta_max)?;
        if let Some(mu) = self.mu
            && finite("aero.mu", mu)? < 0.0
        {
            return Err(invalid("aero.mu", mu, ">= 0"));
        }
        if let (Some(_), Some(v)) = (self.mu, self.velocity) {
            return Err(invalid(
                "aero.velocity",
                v,
                "absent when aero.mu is given (μ is then given directly)",
            ));
        }
        if self.curvature_correction && self.mach.is_none() {
            return Err(invalid(
                "aero.mach",
                "nothing",
                "given when aero.curvature_correction = true",
            ));
        }
        if self.damping && self.mu.is_none() {
            let why = "given when aero.damping = true and aero.mu is not";
            let mach = self
                .mach
                .ok_or_else(|| invalid("aero.mach", "nothing", why))?;
            self.velocity
                .ok_or_else(|| invalid("aero.velocity", "nothing", why))?;
            if mach * mach <= 2.0 {
                return Err(invalid(
                    "aero.mach",
                    mach,
                    "> √2 when μ is derived from aero.mach and aero.velocity (μ ∝ M∞² − 2)",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(a: &AeroSpec) -> String {
        a.validate().unwrap_err().to_string()
    }

    #[test]
    fn rules() {
        AeroSpec::default().validate().unwrap();
        assert_eq!(AeroSpec::default().damping_model(), None);
        let a = AeroSpec {
            mach: Some(0.8),
            ..Default::default()
        };
        assert_eq!(err(&a), "aero.mach must be > 1 (supersonic), got 0.8");
        let a = AeroSpec {
            curvature_correction: true,
            ..Default::default()
        };
        assert_eq!(
            err(&a),
            "aero.mach must be given when aero.curvature_correction = true, got nothing"
        );
        let a = AeroSpec {
            damping: true,
            mach: Some(2.0),
            ..Default::default()
        };
        assert_eq!(
            err(&a),
            "aero.velocity must be given when aero.damping = true and aero.mu is not, got nothing"
        );
        let a = AeroSpec {
            velocity: Some(1.0e4),
            mach: Some(1.3),
            ..a
        };
        assert!(
            err(&a).starts_with("aero.mach must be > √2 when μ is derived"),
            "{}",
            err(&a)
        );
        let a = AeroSpec {
            mach: Some(2.0),
            ..a
        };
        assert_eq!(
            a.damping_model(),
            Some(AeroDamping::MachVelocity {
                mach: 2.0,
                velocity: 1.0e4
            })
        );
        let a = AeroSpec {
            mu: Some(0.002),
            ..a
        };
        assert!(err(&a).starts_with("aero.velocity must be absent when aero.mu is given"));
        let a = AeroSpec {
            velocity: None,
            mach: None,
            ..a
        };
        assert_eq!(a.damping_model(), Some(AeroDamping::Mu(0.002)));
        let a = AeroSpec {
            flow_angle_deg: f64::NAN,
            ..Default::default()
        };
        assert_eq!(err(&a), "aero.flow_angle_deg must be finite, got NaN");
        let a = AeroSpec {
            flow_angle_deg: 1000.0,
            ..Default::default()
        };
        assert_eq!(
            err(&a),
            "aero.flow_angle_deg must be in [-720, 720] degrees, got 1000"
        );
        let a = AeroSpec {
            flow_angle_deg: -720.0,
            ..Default::default()
        };
        assert!(a.validate().is_ok());
        let a = AeroSpec {
            beta_max: Some(-1.0),
            ..Default::default()
        };
        assert_eq!(err(&a), "aero.beta_max must be > 0, got -1");
    }
}
