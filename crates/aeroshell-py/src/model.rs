//! `Model`: a meshed, constrained structure with K, M and the aerodynamic operators
//! (core `model`, `eigen`, `aero`), plus the node data plots need.

use crate::error::{Error, PyResultA, run};
use crate::geometry::{PyBoundary, PyGeometry};
use crate::laminate::PyLaminate;
use aeroshell::aero::flow_stiffness;
use aeroshell::eigen::EigenOptions;
use aeroshell::element::NODE_DOFS;
use aeroshell::prestress::{BucklingOptions, Prestress, PrestressState};
use aeroshell::{CircumferentialModel, Model, ModelOptions};
use faer::sparse::SparseColMat;
use numpy::ndarray::{Array2, ShapeBuilder};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A CSC matrix as numpy arrays: (data, indices, indptr, (rows, cols)).
pub(crate) type Csc<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<i64>>,
    (usize, usize),
);

/// Natural frequencies and mode shapes as numpy arrays.
type ModesOut<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

/// Buckling factors, modes, ΔT_cr and warnings.
type BucklingOut<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Option<f64>,
    Vec<String>,
);

/// The core prestress of the loads (delta_t, delta_t_gradient, nx, ny, nxy, axial_load,
/// pressure) in the state named `state`.
/// `state` `None`: the core's default ([`PrestressState::default`]).
fn prestress(v: [f64; 7], state: Option<&str>) -> Result<Prestress, Error> {
    Ok(Prestress {
        delta_t: v[0],
        delta_t_gradient: v[1],
        nx: v[2],
        ny: v[3],
        nxy: v[4],
        axial_load: v[5],
        pressure: v[6],
        state: match state {
            Some(s) => PrestressState::parse("prestress.state", s)?,
            None => PrestressState::default(),
        },
    })
}

pub(crate) fn csc<'py>(py: Python<'py>, a: &SparseColMat<usize, f64>) -> Csc<'py> {
    let s = a.symbolic();
    let idx = |v: &[usize]| {
        v.iter()
            .map(|&i| i as i64)
            .collect::<Vec<_>>()
            .into_pyarray(py)
    };
    (
        a.val().to_vec().into_pyarray(py),
        idx(s.row_idx()),
        idx(s.col_ptr()),
        (a.nrows(), a.ncols()),
    )
}

/// Parses a circumferential-model name.
pub(crate) fn circumferential(name: &str) -> Result<CircumferentialModel, Error> {
    Ok(CircumferentialModel::parse(
        "shell.circumferential_model",
        name,
    )?)
}

/// A structure ready for `modes()` and `flutter()`.
#[pyclass(name = "Model", module = "aeroshell._native", frozen)]
pub struct PyModel(pub(crate) Model);

impl PyModel {
    fn check_vector(&self, v: &[f64]) -> Result<(), Error> {
        if v.len() != self.0.dofs() {
            return Err(Error::invalid(
                "vector",
                format!("{} entries", v.len()),
                &format!("{} entries (one per free DOF)", self.0.dofs()),
            ));
        }
        Ok(())
    }
}

#[pymethods]
impl PyModel {
    /// Meshes `geometry`, applies `boundary`, assembles K and M. `n` (circumferential
    /// waves) is required for cylinders and cones; `circumferential_model` is a name of
    /// `CircumferentialModel::ALL` (`None`: the core's default, `CircumferentialModel::default`).
    #[new]
    #[pyo3(signature = (geometry, laminate, boundary, nx = None, ny = None, n = None, circumferential_model = None, quadrature = None))]
    fn new(
        py: Python<'_>,
        geometry: PyGeometry,
        laminate: PyLaminate,
        boundary: PyBoundary,
        nx: Option<usize>,
        ny: Option<usize>,
        n: Option<usize>,
        circumferential_model: Option<&str>,
        quadrature: Option<usize>,
    ) -> PyResultA<Self> {
        let circumferential = match circumferential_model {
            Some(name) => circumferential(name)?,
            None => CircumferentialModel::default(),
        };
        if !geometry.0.is_revolution() && n.is_some() {
            return Err(Error::invalid(
                "shell.n",
                n.unwrap_or_default(),
                &format!(
                    "absent for kind = \"{}\" (only cylinders and cones)",
                    PyGeometry::kind_name(&geometry.0)
                ),
            )
            .into());
        }
        let options = ModelOptions {
            nx,
            ny,
            n,
            circumferential,
            quadrature,
            memory_limit: None,
        };
        Ok(Self(run(py, move || {
            Model::new(geometry.0, laminate.0, boundary.0, options)
        })?))
    }

    /// The geometry.
    #[getter]
    fn geometry(&self) -> PyGeometry {
        PyGeometry(*self.0.geometry())
    }
    /// The laminate.
    #[getter]
    fn laminate(&self) -> PyLaminate {
        PyLaminate(self.0.laminate().clone())
    }
    /// The edge conditions as given.
    #[getter]
    fn boundary(&self) -> PyBoundary {
        PyBoundary(*self.0.boundary())
    }
    /// The options as given (None = default): nx, ny, n, circumferential_model, quadrature.
    fn options<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = self.0.options();
        let d = PyDict::new(py);
        d.set_item("nx", o.nx)?;
        d.set_item("ny", o.ny)?;
        d.set_item("n", o.n)?;
        d.set_item("circumferential_model", o.circumferential.name())?;
        d.set_item("quadrature", o.quadrature)?;
        Ok(d)
    }

    /// Free DOFs (equations).
    #[getter]
    fn dofs(&self) -> usize {
        self.0.dofs()
    }
    /// Distinct mesh nodes.
    #[getter]
    fn nodes(&self) -> usize {
        self.0.mesh().node_count()
    }
    /// Elements (nx, ny) actually used.
    #[getter]
    fn mesh_size(&self) -> (usize, usize) {
        (self.0.mesh().nx(), self.0.mesh().ny())
    }
    /// Node grid shape (rows along α2, columns along α1): node p is row p // cols, column p % cols.
    #[getter]
    fn grid_shape(&self) -> (usize, usize) {
        let m = self.0.mesh();
        (m.node_count() / (m.nx() + 1), m.nx() + 1)
    }
    /// True when the α2 direction closes on itself (cyclic strip, full shell).
    #[getter]
    fn periodic(&self) -> bool {
        self.0.mesh().periodic
    }
    /// True when the symmetric strip is solved as the quarter wave 0 ≤ θ ≤ π/2n (a
    /// mirror-symmetric wall and an even ny: half the elements, the same n-wave modes).
    #[getter]
    fn quarter_strip(&self) -> bool {
        self.0.is_quarter_strip()
    }
    /// n of a ring model (one element row along the generator, the harmonic exact
    /// around it); None on a surface mesh.
    #[getter]
    fn ring_waves(&self) -> Option<usize> {
        self.0.ring_waves()
    }
    /// True for a ring of one standing family (u, w ∝ cos nθ, v ∝ sin nθ).
    #[getter]
    fn standing_ring(&self) -> bool {
        self.0.is_standing_ring()
    }

    /// The lowest `count` natural modes: circular frequencies (rad/s, ascending) and
    /// M-orthonormal shapes (dofs × count).
    fn modes<'py>(&self, py: Python<'py>, count: usize) -> PyResultA<ModesOut<'py>> {
        let (modes, _) = run(py, || self.0.modes(count, &EigenOptions::default()))?;
        let v = &modes.vectors;
        let (r, c) = (v.nrows(), v.ncols());
        let col_major: Vec<f64> = (0..c)
            .flat_map(|j| (0..r).map(move |i| v[(i, j)]))
            .collect();
        let shapes = Array2::from_shape_vec((r, c).f(), col_major)
            .map_err(|e| Error::Internal(e.to_string()))?;
        Ok((
            modes.frequencies().into_pyarray(py),
            shapes.into_pyarray(py),
        ))
    }

    /// This structure prestressed by the loads (core `Prestress`, compression negative,
    /// x along α1; `state` "solved" or "membrane", `None` the core's default): stiffness
    /// K + K_G. Refused at or beyond buckling.
    #[pyo3(signature = (delta_t = 0.0, delta_t_gradient = 0.0, nx = 0.0, ny = 0.0, nxy = 0.0, axial_load = 0.0, pressure = 0.0, state = None))]
    #[allow(clippy::too_many_arguments)]
    fn prestressed(
        &self,
        py: Python<'_>,
        delta_t: f64,
        delta_t_gradient: f64,
        nx: f64,
        ny: f64,
        nxy: f64,
        axial_load: f64,
        pressure: f64,
        state: Option<&str>,
    ) -> PyResultA<Self> {
        let load = prestress(
            [delta_t, delta_t_gradient, nx, ny, nxy, axial_load, pressure],
            state,
        )?;
        Ok(Self(run(py, || self.0.prestressed(&load))?))
    }

    /// The lowest `count` buckling factors μ of the loads (as `prestressed`) on this
    /// structure without prestress: (factors, K-normalised modes dofs × count, ΔT_cr or
    /// None, warnings); `count` `None`: the core's default (`BucklingOptions::default`).
    #[pyo3(signature = (delta_t = 0.0, delta_t_gradient = 0.0, nx = 0.0, ny = 0.0, nxy = 0.0, axial_load = 0.0, pressure = 0.0, state = None, count = None))]
    #[allow(clippy::too_many_arguments)]
    fn buckling<'py>(
        &self,
        py: Python<'py>,
        delta_t: f64,
        delta_t_gradient: f64,
        nx: f64,
        ny: f64,
        nxy: f64,
        axial_load: f64,
        pressure: f64,
        state: Option<&str>,
        count: Option<usize>,
    ) -> PyResultA<BucklingOut<'py>> {
        let load = prestress(
            [delta_t, delta_t_gradient, nx, ny, nxy, axial_load, pressure],
            state,
        )?;
        let defaults = BucklingOptions::default();
        let opts = BucklingOptions {
            count: count.unwrap_or(defaults.count),
            ..defaults
        };
        let b = run(py, || self.0.buckling(&load, &opts))?;
        let v = &b.modes;
        let (r, c) = (v.nrows(), v.ncols());
        let col_major: Vec<f64> = (0..c)
            .flat_map(|j| (0..r).map(move |i| v[(i, j)]))
            .collect();
        let shapes = Array2::from_shape_vec((r, c).f(), col_major)
            .map_err(|e| Error::Internal(e.to_string()))?;
        Ok((
            b.factors.clone().into_pyarray(py),
            shapes.into_pyarray(py),
            b.delta_t_cr,
            b.warnings.clone(),
        ))
    }

    /// Stiffness K (CSC parts).
    fn stiffness<'py>(&self, py: Python<'py>) -> Csc<'py> {
        csc(py, self.0.stiffness())
    }
    /// Consistent mass M (CSC parts).
    fn mass<'py>(&self, py: Python<'py>) -> Csc<'py> {
        csc(py, self.0.mass())
    }

    /// The parameter-free aerodynamic operators k1, k2, kc, c0 (CSC parts).
    fn aero_operators<'py>(&self, py: Python<'py>) -> PyResultA<Vec<(&'static str, Csc<'py>)>> {
        let ops = run(py, || Ok::<_, Error>(self.0.aero_operators()))?;
        Ok(vec![
            ("k1", csc(py, &ops.k1)),
            ("k2", csc(py, &ops.k2)),
            ("kc", csc(py, &ops.kc)),
            ("c0", csc(py, &ops.c0)),
        ])
    }

    /// Ka per unit β for flow angle ψ (degrees); `curvature_mach` switches the curvature
    /// correction on.
    #[pyo3(signature = (flow_angle_deg = 0.0, curvature_mach = None))]
    fn aero_stiffness<'py>(
        &self,
        py: Python<'py>,
        flow_angle_deg: f64,
        curvature_mach: Option<f64>,
    ) -> PyResultA<Csc<'py>> {
        let ka = run(py, || -> Result<_, Error> {
            aeroshell::error::finite("aero.flow_angle_deg", flow_angle_deg)?;
            if let Some(m) = curvature_mach
                && !(m.is_finite() && m > 1.0)
            {
                return Err(Error::invalid(
                    "aero.mach",
                    m,
                    "> 1 for the curvature correction",
                ));
            }
            Ok(flow_stiffness(
                self.0.aero_operators(),
                flow_angle_deg,
                curvature_mach,
            ))
        })?;
        Ok(csc(py, &ka))
    }

    /// Global equation of each (node, local DOF), -1 where constrained: nodes × 12, local
    /// DOFs (u, u_ξ, u_η, u_ξη, v, …, w, …, w_ξη).
    fn dof_map<'py>(&self, py: Python<'py>) -> PyResultA<Bound<'py, PyArray2<i64>>> {
        let slots = self.0.dof_map().slots();
        let v: Vec<i64> = slots.iter().map(|s| s.map_or(-1, |g| g as i64)).collect();
        let a = Array2::from_shape_vec((slots.len() / NODE_DOFS, NODE_DOFS), v)
            .map_err(|e| Error::Internal(e.to_string()))?;
        Ok(a.into_pyarray(py))
    }

    /// Surface coordinates (α1, α2) of every node: nodes × 2.
    fn node_coordinates<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let m = self.0.mesh();
        Array2::from_shape_fn((m.node_count(), 2), |(p, k)| {
            let (i, j) = m.grid(p);
            if k == 0 { m.x[i] } else { m.y[j] }
        })
        .into_pyarray(py)
    }

    /// Cartesian position of every node on the real surface: nodes × 3.
    fn node_positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let m = self.0.mesh();
        let s = self.0.surface();
        let pos: Vec<[f64; 3]> = (0..m.node_count())
            .map(|p| {
                let (i, j) = m.grid(p);
                s.position(m.x[i], m.y[j])
            })
            .collect();
        Array2::from_shape_fn((pos.len(), 3), |(p, k)| pos[p][k]).into_pyarray(py)
    }

    /// Nodal (u, v, w) of a free-DOF vector (constrained = 0): nodes × 3.
    fn nodal_displacements<'py>(
        &self,
        py: Python<'py>,
        vector: PyReadonlyArray1<'py, f64>,
    ) -> PyResultA<Bound<'py, PyArray2<f64>>> {
        let q = vector.as_array().to_vec();
        self.check_vector(&q)?;
        let d = run(py, || Ok::<_, Error>(self.0.nodal_displacements(&q)))?;
        Ok(Array2::from_shape_fn((d.len(), 3), |(p, k)| d[p][k]).into_pyarray(py))
    }

    /// Nodal (u, v, w) of a free-DOF vector on the parallel θ (radians): on a ring, each
    /// field's a(s) cos nθ + b(s) sin nθ at its generator nodes; on a surface mesh the
    /// nodal values (θ ignored). nodes × 3.
    fn displacements_at<'py>(
        &self,
        py: Python<'py>,
        vector: PyReadonlyArray1<'py, f64>,
        theta: f64,
    ) -> PyResultA<Bound<'py, PyArray2<f64>>> {
        let q = vector.as_array().to_vec();
        self.check_vector(&q)?;
        aeroshell::error::finite("theta", theta)?;
        let d = run(py, || Ok::<_, Error>(self.0.displacements_at(&q, theta)))?;
        Ok(Array2::from_shape_fn((d.len(), 3), |(p, k)| d[p][k]).into_pyarray(py))
    }

    /// Share of a vector's M-energy carried by w.
    fn w_fraction(&self, py: Python<'_>, vector: PyReadonlyArray1<'_, f64>) -> PyResultA<f64> {
        let q = vector.as_array().to_vec();
        self.check_vector(&q)?;
        Ok(run(py, || Ok::<_, Error>(self.0.w_fraction(&q)))?)
    }

    /// The seed's reference length a (side of a plate or panel, radius of a shell).
    #[getter]
    fn reference_length(&self) -> f64 {
        self.0.geometry().reference_length()
    }

    /// Flutter boundary; see `aeroshell.Model.flutter`. Returns plain data (dict).
    #[pyo3(signature = (flow_angle_deg = 0.0, mach = None, curvature_correction = false, mu = None, velocity = None, damping_ratio = 0.0, modes = None, beta_max = None, full_order_check = false, extend_past_boundary = aeroshell::flutter::FlutterOptions::default().extend_past_boundary, structural_damping_g = None, converge = false), text_signature = "(self, /, flow_angle_deg=0.0, mach=None, curvature_correction=False, mu=None, velocity=None, damping_ratio=0.0, modes=None, beta_max=None, full_order_check=False, extend_past_boundary=1.0, structural_damping_g=None, converge=False)")]
    fn flutter<'py>(
        &self,
        py: Python<'py>,
        flow_angle_deg: f64,
        mach: Option<f64>,
        curvature_correction: bool,
        mu: Option<f64>,
        velocity: Option<f64>,
        damping_ratio: f64,
        modes: Option<usize>,
        beta_max: Option<f64>,
        full_order_check: bool,
        extend_past_boundary: Option<f64>,
        structural_damping_g: Option<f64>,
        converge: bool,
    ) -> PyResultA<Bound<'py, PyAny>> {
        let req = crate::flutter::Request {
            flow_angle_deg,
            mach,
            curvature_correction,
            mu,
            velocity,
            damping_ratio,
            modes,
            beta_max,
            full_order_check,
            extend_past_boundary,
            structural_damping_g,
            converge,
        };
        crate::flutter::flutter(py, &self.0, &req)
    }

    fn __repr__(&self) -> String {
        let (nx, ny) = self.mesh_size();
        format!(
            "Model(kind={:?}, mesh={nx}x{ny}, dofs={})",
            PyGeometry::kind_name(self.0.geometry()),
            self.0.dofs()
        )
    }
}
