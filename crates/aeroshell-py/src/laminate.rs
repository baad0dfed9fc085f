//! `Material` and `Laminate`: classical lamination theory (core `laminate`).

use crate::error::{Error, PyResultA, run};
use aeroshell::laminate::{Laminate, Material, Ply, parse_layup};
use numpy::IntoPyArray;
use numpy::PyArray2;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use std::collections::BTreeMap;

/// An orthotropic ply material (validated).
#[pyclass(
    name = "Material",
    module = "aeroshell._native",
    frozen,
    eq,
    from_py_object
)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PyMaterial(pub(crate) Material);

#[pymethods]
impl PyMaterial {
    /// alpha1, alpha2: thermal expansion along and across the fibres (0: none).
    #[new]
    #[pyo3(signature = (e1, e2, g12, nu12, rho, alpha1 = 0.0, alpha2 = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        e1: f64,
        e2: f64,
        g12: f64,
        nu12: f64,
        rho: f64,
        alpha1: f64,
        alpha2: f64,
    ) -> PyResultA<Self> {
        Ok(Self(run(py, || {
            Material::new(e1, e2, g12, nu12, rho)?.with_expansion(alpha1, alpha2)
        })?))
    }

    /// Isotropic: G = E / (2 (1 + nu)), thermal expansion alpha in every direction.
    #[staticmethod]
    #[pyo3(signature = (e, nu, rho, alpha = 0.0))]
    fn isotropic(py: Python<'_>, e: f64, nu: f64, rho: f64, alpha: f64) -> PyResultA<Self> {
        Ok(Self(run(py, || {
            Material::isotropic(e, nu, rho)?.with_expansion_named("material", alpha, alpha)
        })?))
    }

    #[getter]
    fn e1(&self) -> f64 {
        self.0.e1
    }
    #[getter]
    fn e2(&self) -> f64 {
        self.0.e2
    }
    #[getter]
    fn g12(&self) -> f64 {
        self.0.g12
    }
    #[getter]
    fn nu12(&self) -> f64 {
        self.0.nu12
    }
    #[getter]
    fn rho(&self) -> f64 {
        self.0.rho
    }
    #[getter]
    fn alpha1(&self) -> f64 {
        self.0.alpha1
    }
    #[getter]
    fn alpha2(&self) -> f64 {
        self.0.alpha2
    }

    /// Reduced plane-stress stiffness Q in the principal axes (3×3).
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix3(py, &self.0.q())
    }

    fn __getnewargs__(&self) -> (f64, f64, f64, f64, f64, f64, f64) {
        let m = self.0;
        (m.e1, m.e2, m.g12, m.nu12, m.rho, m.alpha1, m.alpha2)
    }

    fn __repr__(&self) -> String {
        let m = self.0;
        format!(
            "Material(e1={:?}, e2={:?}, g12={:?}, nu12={:?}, rho={:?}, alpha1={:?}, alpha2={:?})",
            m.e1, m.e2, m.g12, m.nu12, m.rho, m.alpha1, m.alpha2
        )
    }
}

/// A stack of plies, bottom (z = -h/2) first.
#[pyclass(
    name = "Laminate",
    module = "aeroshell._native",
    frozen,
    eq,
    from_py_object
)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyLaminate(pub(crate) Laminate);

/// Greek letters and their ASCII names: either spelling finds the symbol in a code.
const ALIASES: [(&str, &str); 6] = [
    ("theta", "θ"),
    ("phi", "φ"),
    ("psi", "ψ"),
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
];

/// Symbol values under both spellings (a spelling given explicitly wins).
fn with_aliases(symbols: &BTreeMap<String, f64>) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = symbols.iter().map(|(k, v)| (k.clone(), *v)).collect();
    for (k, v) in symbols {
        for (a, g) in ALIASES {
            let other = if k == a {
                g
            } else if k == g {
                a
            } else {
                continue;
            };
            if !symbols.contains_key(other) {
                out.push((other.to_string(), *v));
            }
        }
    }
    out
}

fn angles_of(
    code: &str,
    symbols: Option<BTreeMap<String, f64>>,
) -> Result<Vec<f64>, aeroshell::Error> {
    let owned = with_aliases(&symbols.unwrap_or_default());
    let refs: Vec<(&str, f64)> = owned.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    parse_layup(code, &refs)
}

#[pymethods]
impl PyLaminate {
    /// Explicit plies `(material, angle_deg, thickness)`, bottom first.
    #[new]
    fn new(py: Python<'_>, plies: Vec<(PyMaterial, f64, f64)>) -> PyResultA<Self> {
        let plies = plies
            .into_iter()
            .map(|(m, angle_deg, thickness)| Ply {
                material: m.0,
                angle_deg,
                thickness,
            })
            .collect();
        Ok(Self(run(py, || Laminate::new(plies))?))
    }

    /// One material at the given angles, sharing `thickness` equally.
    #[staticmethod]
    fn from_angles(
        py: Python<'_>,
        material: PyMaterial,
        angles_deg: Vec<f64>,
        thickness: f64,
    ) -> PyResultA<Self> {
        Ok(Self(run(py, || {
            Laminate::from_angles(material.0, &angles_deg, thickness)
        })?))
    }

    /// From a layup code such as `[0/±θ/90]s`; `symbols` gives θ (as `theta` or `θ`).
    #[staticmethod]
    #[pyo3(signature = (material, code, thickness, symbols = None))]
    fn from_layup(
        py: Python<'_>,
        material: PyMaterial,
        code: String,
        thickness: f64,
        symbols: Option<BTreeMap<String, f64>>,
    ) -> PyResultA<Self> {
        let lam = run(py, || -> Result<_, Error> {
            let angles = angles_of(&code, symbols)?;
            Ok(Laminate::from_angles(material.0, &angles, thickness)?)
        })?;
        Ok(Self(lam))
    }

    /// The ply angles of a layup code, bottom first.
    #[staticmethod]
    #[pyo3(signature = (code, symbols = None))]
    fn parse_layup(
        py: Python<'_>,
        code: String,
        symbols: Option<BTreeMap<String, f64>>,
    ) -> PyResultA<Vec<f64>> {
        Ok(run(py, || angles_of(&code, symbols))?)
    }

    /// The plies as `(material, angle_deg, thickness)`, bottom first.
    #[getter]
    fn plies(&self) -> Vec<(PyMaterial, f64, f64)> {
        self.0
            .plies()
            .iter()
            .map(|p| (PyMaterial(p.material), p.angle_deg, p.thickness))
            .collect()
    }

    /// Total thickness h.
    #[getter]
    fn thickness(&self) -> f64 {
        self.0.thickness()
    }

    /// Mass per unit area.
    #[getter]
    fn areal_density(&self) -> f64 {
        self.0.areal_density()
    }

    /// D = E2 h³ / (12 (1 - nu12²)) of the first ply's material (the seed's reference).
    #[getter]
    fn reference_rigidity(&self) -> f64 {
        self.0.reference_rigidity()
    }

    /// (A, B, D), each 3×3.
    fn abd<'py>(&self, py: Python<'py>) -> Abd<'py> {
        let abd = self.0.abd();
        (
            matrix3(py, &abd.a),
            matrix3(py, &abd.b),
            matrix3(py, &abd.d),
        )
    }

    fn __getnewargs__(&self) -> (Vec<(PyMaterial, f64, f64)>,) {
        (self.plies(),)
    }

    fn __repr__(&self) -> String {
        let angles: Vec<f64> = self.0.plies().iter().map(|p| p.angle_deg).collect();
        format!(
            "Laminate(angles_deg={angles:?}, thickness={:?})",
            self.0.thickness()
        )
    }
}

/// (A, B, D) as numpy arrays.
type Abd<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

/// A 3×3 matrix (nalgebra) as a numpy array.
pub(crate) fn matrix3<'py, M: std::ops::Index<(usize, usize), Output = f64>>(
    py: Python<'py>,
    m: &M,
) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((3, 3), |(i, j)| m[(i, j)]).into_pyarray(py)
}
