//! `Case`: a case file (aeroshell-sweep `case`), its sweep plan, the model and flow it
//! describes, and `run_case`.

use crate::convert::to_py;
use crate::error::{Error, PyResultA, run};
use crate::flutter::Request;
use crate::model::PyModel;
use aeroshell::Model;
use aeroshell_sweep::{Case, load_case, plan};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A sweep point: its swept values by key and its own case.
type PointCase = (Vec<(String, f64)>, PyCase);

/// A validated case: one analysis, or a sweep of analyses.
#[pyclass(name = "Case", module = "aeroshell._native", frozen)]
pub struct PyCase {
    pub(crate) case: Case,
    /// The TOML text it was read from (for pickling).
    source: String,
}

/// The core model of a case without a sweep.
pub(crate) fn model_of(case: &Case) -> Result<Model, Error> {
    if case.sweep.is_some() {
        return Err(Error::Input {
            key: "sweep".into(),
            message: "sweep: a model is one analysis; this case has a [sweep] (use run_case, or Case.points() for the point cases)".into(),
        });
    }
    let c = aeroshell_sweep::model::build(case)?;
    Ok(c.model()?.model)
}

/// Every point of `case`, solved in parallel: the JSON of the CLI's results.json.
/// `structural_damping_g`, when given, replaces the case's `[flutter]` value.
pub(crate) fn run_json(
    case: &Case,
    threads: Option<usize>,
    progress: bool,
    structural_damping_g: Option<f64>,
) -> Result<String, Error> {
    let mut case = case.clone();
    if let Some(g) = structural_damping_g {
        case.flutter.structural_damping_g = Some(g);
        case.flutter.validate()?;
    }
    let out = aeroshell_sweep::run_case(&case, &aeroshell_sweep::RunOptions { threads, progress })?;
    serde_json::to_string(&out).map_err(|e| Error::Internal(e.to_string()))
}

/// The flutter request of a case: its flow and search options as the case runner maps
/// them (`aeroshell_sweep::model::build`, the one case → core mapping), as the keyword
/// arguments of `Model.flutter`.
pub(crate) fn request_of(case: &Case) -> Result<Request, Error> {
    use aeroshell::flutter::AeroDamping;
    let core = aeroshell_sweep::model::build(case)?;
    let (flow, f) = (core.flow, core.flutter);
    let (mu, velocity, damping_mach) = match flow.damping {
        Some(AeroDamping::Mu(mu)) => (Some(mu), None, None),
        Some(AeroDamping::MachVelocity { mach, velocity }) => (None, Some(velocity), Some(mach)),
        None => (None, None, None),
    };
    Ok(Request {
        flow_angle_deg: flow.flow_angle_deg,
        mach: flow.curvature_mach.or(damping_mach).or(case.aero.mach),
        curvature_correction: flow.curvature_mach.is_some(),
        mu,
        velocity,
        damping_ratio: flow.damping_ratio,
        modes: f.modes,
        beta_max: f.beta_max,
        full_order_check: f.full_order_check,
        extend_past_boundary: f.extend_past_boundary,
        structural_damping_g: f.structural_damping_g,
        converge: case.mesh.converges(),
    })
}

impl PyCase {
    fn from_text(py: Python<'_>, source: String) -> Result<Self, Error> {
        let case = run(py, || Case::from_toml_str(&source))?;
        Ok(Self { case, source })
    }
}

#[pymethods]
impl PyCase {
    /// Parses and validates TOML text (case-format.md).
    #[new]
    fn new(py: Python<'_>, toml: String) -> PyResultA<Self> {
        Ok(Self::from_text(py, toml)?)
    }

    /// Reads and validates a case file.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResultA<Self> {
        let case = run(py, || load_case(&path))?;
        let source = std::fs::read_to_string(&path).map_err(|e| Error::Input {
            key: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(Self { case, source })
    }

    /// The TOML text the case was read from.
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// The title.
    #[getter]
    fn title(&self) -> &str {
        &self.case.title
    }

    /// True when the solver chooses and converges the mesh (`[mesh]` leaves nx, ny out,
    /// or `converge = true`): the case runner and `Model.flutter` then study β_g on finer
    /// meshes.
    #[getter]
    fn converges(&self) -> bool {
        self.case.mesh.converges()
    }

    /// True when the case has a `[sweep]`.
    #[getter]
    fn has_sweep(&self) -> bool {
        self.case.sweep.is_some()
    }

    /// The case as read, defaults filled in, as plain data.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResultA<Bound<'py, PyAny>> {
        let v = serde_json::to_value(&self.case).map_err(|e| Error::Internal(e.to_string()))?;
        Ok(to_py(py, &v)?)
    }

    /// The sweep's points in order: (swept values by key, the point's own case).
    fn points(&self, py: Python<'_>) -> PyResultA<Vec<PointCase>> {
        let pts = run(py, || plan(&self.case))?;
        let mut out = Vec::with_capacity(pts.len());
        for p in pts {
            let source = toml_text(&p.case)?;
            out.push((
                p.params,
                PyCase {
                    case: p.case,
                    source,
                },
            ));
        }
        Ok(out)
    }

    /// The model of a case without a sweep.
    fn model(&self, py: Python<'_>) -> PyResultA<PyModel> {
        Ok(PyModel(run(py, || model_of(&self.case))?))
    }

    /// Keyword arguments of `Model.flutter` from `[aero]`, `[modes]` and `[flutter]`.
    fn flutter_kwargs(&self) -> PyResultA<Vec<(&'static str, Option<f64>)>> {
        let r = request_of(&self.case)?;
        Ok(vec![
            ("flow_angle_deg", Some(r.flow_angle_deg)),
            ("mach", r.mach),
            (
                "curvature_correction",
                Some(f64::from(u8::from(r.curvature_correction))),
            ),
            ("mu", r.mu),
            ("velocity", r.velocity),
            ("damping_ratio", Some(r.damping_ratio)),
            ("modes", r.modes.map(|m| m as f64)),
            ("beta_max", r.beta_max),
            ("structural_damping_g", r.structural_damping_g),
        ])
    }

    fn __getnewargs__(&self) -> (&str,) {
        (&self.source,)
    }

    fn __repr__(&self) -> String {
        format!("Case(title={:?})", self.case.title)
    }
}

/// A point case as TOML text.
fn toml_text(case: &Case) -> Result<String, Error> {
    toml::to_string(case).map_err(|e| Error::Internal(format!("case as TOML: {e}")))
}
