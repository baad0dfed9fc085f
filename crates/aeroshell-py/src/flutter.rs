//! `Model.flutter`: the flow and search options from keyword arguments, the core
//! `flutter` module, and the result as plain data.

use crate::convert::to_py;
use crate::error::{Error, PyResultA, run};
use aeroshell::Model;
use aeroshell::flutter::{AeroDamping, Flow, FlutterOptions, FlutterResult};
use pyo3::prelude::*;
use serde_json::{Value, json};

/// The keyword arguments of `Model.flutter`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Request {
    pub flow_angle_deg: f64,
    pub mach: Option<f64>,
    pub curvature_correction: bool,
    pub mu: Option<f64>,
    pub velocity: Option<f64>,
    pub damping_ratio: f64,
    pub modes: Option<usize>,
    pub beta_max: Option<f64>,
    pub full_order_check: bool,
    pub extend_past_boundary: Option<f64>,
    pub structural_damping_g: Option<f64>,
    /// Converge β_g in the mesh (`aeroshell::study`).
    pub converge: bool,
}

impl Request {
    /// The core flow and options; the rules of the case file's `[aero]` and `[modes]`.
    pub(crate) fn to_core(self, dofs: usize) -> Result<(Flow, FlutterOptions), Error> {
        let need_mach = |why: &str| {
            self.mach
                .ok_or_else(|| Error::invalid("aero.mach", "nothing", why))
        };
        let curvature_mach = if self.curvature_correction {
            Some(need_mach("given when curvature_correction = True")?)
        } else {
            None
        };
        let damping = match (self.mu, self.velocity) {
            (Some(_), Some(v)) => {
                return Err(Error::invalid(
                    "aero.velocity",
                    v,
                    "absent when aero.mu is given (μ is then given directly)",
                ));
            }
            (Some(mu), None) => Some(AeroDamping::Mu(mu)),
            (None, Some(velocity)) => Some(AeroDamping::MachVelocity {
                mach: need_mach("given when aero.velocity is (μ from mach and velocity)")?,
                velocity,
            }),
            (None, None) => None,
        };
        if let Some(n) = self.modes {
            if n < 2 {
                return Err(Error::invalid("modes.count", n, ">= 2"));
            }
            if n > dofs {
                return Err(Error::invalid(
                    "modes.count",
                    n,
                    &format!("<= {dofs} (the number of free DOFs)"),
                ));
            }
        }
        let flow = Flow {
            flow_angle_deg: self.flow_angle_deg,
            curvature_mach,
            damping,
            damping_ratio: self.damping_ratio,
        };
        flow.validate()?;
        let opts = FlutterOptions {
            modes: self.modes,
            beta_max: self.beta_max,
            full_order_check: self.full_order_check,
            extend_past_boundary: self.extend_past_boundary,
            structural_damping_g: self.structural_damping_g,
            ..FlutterOptions::default()
        };
        Ok((flow, opts))
    }
}

/// The result as JSON with the seed's nondimensional values added:
/// λ = β a³/D, β* = β a³/(E2 h³), ω* = ω a² √(ρh/(E2 h³)), with a the geometry's reference
/// length, and D, E2, ρ of the first ply's material (as the sweep's records).
pub(crate) fn result_json(model: &Model, r: &FlutterResult) -> Result<Value, Error> {
    let mut v = serde_json::to_value(r).map_err(|e| Error::Internal(e.to_string()))?;
    let lam = model.laminate();
    let a = model.geometry().reference_length();
    let h = lam.thickness();
    let e2h3 = lam.plies()[0].material.e2 * h.powi(3);
    let d = lam.reference_rigidity();
    let rho_h = lam.plies()[0].material.rho * h;
    if let Value::Object(o) = &mut v {
        for (at, beta) in [("cr", r.beta_cr), ("g", r.beta_g)] {
            o.insert(
                format!("lambda_{at}"),
                json!(beta.map(|b| b * a.powi(3) / d)),
            );
            o.insert(
                format!("beta_star_{at}"),
                json!(beta.map(|b| b * a.powi(3) / e2h3)),
            );
        }
        o.insert(
            "omega_star_cr".into(),
            json!(r.omega_cr.map(|w| w * a * a * (rho_h / e2h3).sqrt())),
        );
        o.insert("reference_length".into(), json!(a));
        o.insert("reference_rigidity".into(), json!(d));
    }
    Ok(v)
}

/// Runs the flutter search with the GIL released and returns plain data.
pub(crate) fn flutter<'py>(
    py: Python<'py>,
    model: &Model,
    req: &Request,
) -> PyResultA<Bound<'py, PyAny>> {
    let (flow, opts) = req.to_core(model.dofs())?;
    let converge = req.converge;
    let v = run(py, || -> Result<Value, Error> {
        let (r, verdict) = if converge {
            let study = aeroshell::study::StudyOptions::default();
            model.flutter_converged(&flow, &opts, &study)?
        } else {
            (model.flutter(&flow, &opts)?, None)
        };
        let mut v = result_json(model, &r)?;
        if let Value::Object(o) = &mut v {
            o.insert(
                "mesh_converged".into(),
                json!(verdict.as_ref().map(|v| v.converged)),
            );
            o.insert(
                "mesh_history".into(),
                json!(verdict.as_ref().map(|v| &v.history)),
            );
        }
        Ok(v)
    })?;
    Ok(to_py(py, &v)?)
}
