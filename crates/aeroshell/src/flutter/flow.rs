//! The flow over the structure: angle, curvature correction, aerodynamic and modal
//! damping (seed eq. 7–8, formulation.md "Aerodynamics").

use crate::error::{Error, Result};

/// How aerodynamic damping μ is given (seed eq. 8).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AeroDamping {
    /// A fixed μ.
    Mu(f64),
    /// μ = β (M∞² − 2) / ((M∞² − 1) V), growing with β.
    MachVelocity {
        /// Mach number M∞ > √2.
        mach: f64,
        /// Freestream speed V.
        velocity: f64,
    },
}

impl AeroDamping {
    /// μ at dynamic-pressure parameter β.
    pub(crate) fn mu(&self, beta: f64) -> f64 {
        match *self {
            AeroDamping::Mu(m) => m,
            AeroDamping::MachVelocity { mach, velocity } => {
                let m2 = mach * mach;
                beta * (m2 - 2.0) / ((m2 - 1.0) * velocity)
            }
        }
    }
}

/// The flow: angle, curvature correction and damping.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Flow {
    /// Flow angle ψ from α1, degrees.
    pub flow_angle_deg: f64,
    /// `Some(M∞)` switches the piston-theory curvature correction on.
    pub curvature_mach: Option<f64>,
    /// Aerodynamic damping; `None` for the undamped (coalescence) boundary.
    pub damping: Option<AeroDamping>,
    /// Modal structural damping ratio ζ of every mode.
    pub damping_ratio: f64,
}

impl Flow {
    /// Whether the flow damps the modes (aerodynamic μ or a modal ratio ζ > 0).
    pub(crate) fn is_damped(&self) -> bool {
        self.damping.is_some() || self.damping_ratio > 0.0
    }

    /// A flow angle ψ (degrees) is finite and within two turns either way: room for
    /// offset arithmetic (ψ + 90°, ψ − 360°); beyond is a typo, and far beyond cos ψ and
    /// sin ψ carry no digits. The case reader checks `aero.flow_angle_deg` with it too.
    pub fn check_angle(flow_angle_deg: f64) -> Result<f64> {
        let psi = crate::error::finite("aero.flow_angle_deg", flow_angle_deg)?;
        if psi.abs() > 720.0 {
            return Err(Error::invalid(
                "aero.flow_angle_deg",
                psi,
                "in [-720, 720] degrees",
            ));
        }
        Ok(psi)
    }

    /// Checks the flow parameters.
    pub fn validate(&self) -> Result<()> {
        Self::check_angle(self.flow_angle_deg)?;
        if let Some(m) = self.curvature_mach
            && !(m.is_finite() && m > 1.0)
        {
            return Err(Error::invalid(
                "aero.mach",
                m,
                "> 1 for the curvature correction",
            ));
        }
        match self.damping {
            Some(AeroDamping::Mu(mu)) if !(mu.is_finite() && mu >= 0.0) => {
                return Err(Error::invalid("aero.mu", mu, ">= 0"));
            }
            Some(AeroDamping::MachVelocity { mach, velocity }) => {
                if !(mach.is_finite() && mach > std::f64::consts::SQRT_2) {
                    return Err(Error::invalid(
                        "aero.mach",
                        mach,
                        "> sqrt(2) when damping derives mu from mach and velocity",
                    ));
                }
                crate::error::positive("aero.velocity", velocity)?;
            }
            _ => {}
        }
        if !(self.damping_ratio.is_finite() && self.damping_ratio >= 0.0) {
            return Err(Error::invalid(
                "modes.damping_ratio",
                self.damping_ratio,
                ">= 0",
            ));
        }
        Ok(())
    }
}
