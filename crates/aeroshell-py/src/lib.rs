//! Python bindings of aeroshell: the extension module `aeroshell._native`.
//!
//! The typed, documented API is the pure-Python package `aeroshell` (python/aeroshell/),
//! which wraps these classes; `_native.pyi` states their exact signatures. Layout mirrors
//! the core: [`laminate`], [`geometry`], [`model`], [`flutter`], [`case`]; [`error`] is the
//! one conversion of core and case errors into Python exceptions.
//!
//! Every computation runs with the GIL released (`py.detach`) inside `catch_unwind`, so a
//! panic surfaces as `AeroshellError("internal error: …")`.

mod case;
mod convert;
mod error;
mod flutter;
mod geometry;
mod laminate;
mod model;

use pyo3::prelude::*;

/// The extension module.
#[pymodule]
mod _native {
    use super::*;
    use crate::error::{Error, NAMES, PyResultA, run, types};

    #[pymodule_export]
    use crate::case::PyCase;
    #[pymodule_export]
    use crate::geometry::PyBoundary;
    #[pymodule_export]
    use crate::geometry::PyGeometry;
    #[pymodule_export]
    use crate::laminate::PyLaminate;
    #[pymodule_export]
    use crate::laminate::PyMaterial;
    #[pymodule_export]
    use crate::model::PyModel;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        let py = m.py();
        for (name, ty) in NAMES.iter().zip(types(py)?) {
            m.add(*name, ty.bind(py))?;
        }
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        Ok(())
    }

    /// Runs every point of `case` (its sweep, or the one analysis) and returns the
    /// results as JSON text: `{"case": …, "points": […], "critical": …}`, the records of
    /// the CLI's results.json. `threads = None` uses every core.
    #[pyfunction]
    #[pyo3(signature = (case, threads = None, progress = false, structural_damping_g = None))]
    fn run_case(
        py: Python<'_>,
        case: &crate::case::PyCase,
        threads: Option<usize>,
        progress: bool,
        structural_damping_g: Option<f64>,
    ) -> PyResultA<String> {
        if threads == Some(0) {
            return Err(Error::invalid("threads", 0, ">= 1 (or None for every core)").into());
        }
        Ok(run(py, || {
            crate::case::run_json(&case.case, threads, progress, structural_damping_g)
        })?)
    }

    /// The circumferential models' case-file names, in the order the docs list them
    /// (`aeroshell::CircumferentialModel::ALL`): the `Literal` of the Python package is
    /// checked against it.
    #[pyfunction]
    fn circumferential_models() -> Vec<&'static str> {
        aeroshell::CircumferentialModel::ALL
            .iter()
            .map(|m| m.name())
            .collect()
    }

    /// The defaults of the flutter search (`aeroshell::flutter::FlutterOptions`) and the
    /// mesh study (`aeroshell::study::StudyOptions`), for the Python package to read
    /// rather than retype: `structural_damping_g` (undamped flow; 0 with damping),
    /// `extend_past_boundary`, `min_modes`, `max_modes`, `mode_tolerance`,
    /// `refine_tolerance`, `trusted_fraction`, `mesh_tolerance`, `mesh_refinements`.
    #[pyfunction]
    fn flutter_defaults(py: Python<'_>) -> PyResultA<Bound<'_, PyAny>> {
        let f = aeroshell::flutter::FlutterOptions::default();
        let s = aeroshell::study::StudyOptions::default();
        let v = serde_json::json!({
            "structural_damping_g": aeroshell::flutter::DEFAULT_STRUCTURAL_DAMPING_G,
            "extend_past_boundary": f.extend_past_boundary,
            "min_modes": f.min_modes,
            "max_modes": f.max_modes,
            "mode_tolerance": f.mode_tolerance,
            "refine_tolerance": f.refine_tolerance,
            "trusted_fraction": f.trusted_fraction,
            "mesh_tolerance": s.tolerance,
            "mesh_refinements": s.refinements,
        });
        Ok(crate::convert::to_py(py, &v)?)
    }

    /// Raises the exception an error of `kind` maps to (tests of the error mapping):
    /// invalid, layup, unconstrained, eigen, linalg, too_large, case_parse, case_sweep,
    /// case_io, panic.
    #[pyfunction]
    fn _raise_error(py: Python<'_>, kind: &str) -> PyResultA<()> {
        use aeroshell::Error as C;
        use aeroshell_sweep::CaseError;
        let e: Error = match kind {
            "invalid" => C::invalid("test.key", 1, "> 2").into(),
            "layup" => C::Layup {
                code: "[0/".into(),
                position: 4,
                message: "unterminated stack".into(),
            }
            .into(),
            "unconstrained" => C::Unconstrained { count: 3 }.into(),
            "eigen" => C::EigenNotConverged {
                requested: 6,
                converged: 2,
                residual: 1e-3,
            }
            .into(),
            "linalg" => C::linalg("test factorization", "not positive definite").into(),
            "too_large" => C::TooLarge {
                message: "test: 1e12 bytes > 1e10".into(),
            }
            .into(),
            "case_parse" => CaseError::Parse {
                message: "unknown field `widht`, expected one of ...".into(),
            }
            .into(),
            "case_sweep" => CaseError::Sweep {
                key: "sweep.\"mesh.nx\"".into(),
                value: "0".into(),
                message: "bad".into(),
            }
            .into(),
            "case_io" => CaseError::Io {
                path: "missing.toml".into(),
                message: "No such file".into(),
            }
            .into(),
            "panic" => return Ok(run(py, || -> Result<(), Error> { panic!("test panic") })?),
            _ => Error::invalid("kind", format!("\"{kind}\""), "a known test kind"),
        };
        Err(e.into())
    }
}
