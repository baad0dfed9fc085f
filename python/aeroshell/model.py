"""``Model``: a meshed, constrained structure ready for ``modes()`` and ``flutter()``;
``Case``: a validated case file, whose ``model()`` is a ``Model`` (``Model.from_case``).
The two refer to each other, so they live in one module; :mod:`aeroshell.case` runs
cases (``run_case``, ``sweep``) and re-exports ``Case``."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Literal, NamedTuple, Union

import numpy as np
import scipy.sparse
from numpy.typing import ArrayLike, NDArray

from . import _native
from ._toml import dumps
from .flutter import FlutterResult
from .geometry import BoundaryConditions, Geometry, geometry_from_native
from .laminate import Laminate

__all__ = ["Buckling", "Case", "CaseLike", "CircumferentialModel", "Matrices", "Model"]

CircumferentialModel = Literal[
    "harmonic", "harmonic_standing", "harmonic_pair", "symmetric_strip", "cyclic_strip", "full"
]
"""The core's circumferential models, in its order (``_native.circumferential_models()``,
which a test holds this list to): the ring models ``harmonic`` (default),
``harmonic_standing``, ``harmonic_pair``; the strips ``symmetric_strip``, ``cyclic_strip``;
the whole circumference ``full``. See :class:`Model`."""


#: The core's defaults of the flutter search and the mesh study (read from Rust, not
#: retyped): ``structural_damping_g``, ``extend_past_boundary``, ``min_modes``, …
_FLUTTER_DEFAULTS: dict[str, Any] = _native.flutter_defaults()

class Matrices(NamedTuple):
    """The assembled operators of M q̈ + μ Ca q̇ + (K + β Ka) q = 0 on the free DOFs.

    ``Ka`` is for flow along α1 (ψ = 0) per unit β, ``Ca`` per unit μ; ``dof_map[p, l]`` is
    the free-DOF index of node p's local DOF l (0..12: u, u_ξ, u_η, u_ξη, v, …, w, …, w_ξη),
    −1 where constrained.
    """

    K: scipy.sparse.csc_matrix
    M: scipy.sparse.csc_matrix
    Ka: scipy.sparse.csc_matrix
    Ca: scipy.sparse.csc_matrix
    dof_map: NDArray[np.int64]


def _csc(parts: tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64], tuple[int, int]]) -> scipy.sparse.csc_matrix:
    data, indices, indptr, shape = parts
    return scipy.sparse.csc_matrix((data, indices, indptr), shape=shape)


CaseLike = Union["Case", str, "os.PathLike[str]", Mapping[str, Any]]
"""A path to a case file, a dictionary of its tables, or a :class:`Case`."""


class Case:
    """A validated case: one analysis, or a sweep of analyses. Invalid input raises
    :class:`~aeroshell.InputError` naming the key (``geometry.widht``, ``mesh.nx``, …)."""

    __slots__ = ("_case",)

    def __init__(self, native: _native.Case) -> None:
        self._case = native

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Case:
        """Reads a case file."""
        p = Path(path)
        if not p.is_file():
            raise FileNotFoundError(f"case file not found: {p}")
        return cls(_native.Case.load(os.fspath(p)))

    @classmethod
    def from_toml(cls, text: str) -> Case:
        """Parses TOML text."""
        return cls(_native.Case(text))

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> Case:
        """A case from a dictionary of the file's tables (written as TOML, then read)."""
        return cls.from_toml(dumps(d))

    @classmethod
    def of(cls, case: CaseLike) -> Case:
        """Any accepted form as a :class:`Case`."""
        if isinstance(case, Case):
            return case
        if isinstance(case, Mapping):
            return cls.from_dict(case)
        if isinstance(case, (str, os.PathLike)):
            return cls.load(case)
        raise TypeError(f"expected a case path, dict or Case, got {type(case).__name__}")

    @property
    def title(self) -> str:
        """The case's title."""
        return self._case.title

    @property
    def has_sweep(self) -> bool:
        """True when the case has a ``[sweep]``."""
        return self._case.has_sweep

    @property
    def toml(self) -> str:
        """The TOML text the case was read from."""
        return self._case.source

    def to_dict(self) -> dict[str, Any]:
        """The case as read, defaults filled in."""
        d: dict[str, Any] = self._case.to_dict()
        return d

    def points(self) -> list[tuple[dict[str, float], Case]]:
        """The sweep's points in order (last key fastest): the swept values by key and the
        point's own case (one point with no values without a sweep)."""
        return [(dict(params), Case(c)) for params, c in self._case.points()]

    def model(self) -> Model:
        """The :class:`~aeroshell.Model` of a case without a sweep, on the case's mesh (or
        the default one); its :meth:`Model.flutter` studies β_g on finer meshes as
        :func:`run_case` does where the case leaves the mesh to the solver."""
        return Model.from_case(self)

    def flutter_kwargs(self) -> dict[str, Any]:
        """The keyword arguments of :meth:`Model.flutter` given by ``[aero]`` and ``[modes]``."""
        kw: dict[str, Any] = dict(self._case.flutter_kwargs())
        kw["curvature_correction"] = bool(kw["curvature_correction"])
        if kw["modes"] is not None:
            kw["modes"] = int(kw["modes"])
        return kw

    def __reduce__(self) -> tuple[Any, ...]:
        return (Case.from_toml, (self.toml,))

    def __repr__(self) -> str:
        return f"Case(title={self.title!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Case) and self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]


class Buckling(NamedTuple):
    """Linear buckling of a prestress (:meth:`Model.buckling`)."""

    factors: NDArray[np.float64]
    """μ ascending: μ times the prestress buckles the structure."""
    modes: NDArray[np.float64]
    """Buckling modes, dofs × len(factors), K-normalised."""
    delta_t_cr: float | None
    """μ₁ ΔT, the temperature change at buckling (None without one)."""
    warnings: list[str]
    """Where the factor is only an estimate (curvature, a thermal moment, B ≠ 0)."""


def _prestressed(base: Model, loads: dict[str, Any]) -> Model:
    """Unpickles a prestressed model: ``base`` prestressed by ``loads``."""
    return base.prestressed(**loads)


class Model:
    """A structure: ``geometry`` made of ``laminate``, held by ``boundary``, meshed with
    ``nx`` × ``ny`` elements (``None``: converged defaults). Cylinders and cones need ``n``,
    the circumferential wave number, and take a ``circumferential_model``:

    - ``"harmonic"`` (the core's default, taken for ``None``): the exact single harmonic
      n by ring elements along the generator (``nx`` of them, default 20; ``ny`` absent
      or 1). On a mirror-symmetric
      wall (no A16, A26, B16, B26, D16, D26) one standing family, u, w ∝ cos nθ and
      v ∝ sin nθ, exact in flow along the generator, the only flow it takes (flow at an
      angle raises :class:`~aeroshell.InputError` naming ``"harmonic_pair"``); on any other
      wall both families, as ``"harmonic_pair"``.
    - ``"harmonic_standing"``: always the one standing family, the cos–sin coupling of an
      angle-ply wall dropped (the seed's standing-wave assumption); flow along the
      generator only.
    - ``"harmonic_pair"``: both families, u, v, w each a(s) cos nθ + b(s) sin nθ: exact for
      any wall and flow angle. Every natural frequency comes twice (a mode and its
      rotation by π/2n); on an angle-ply wall the pair is helical, in flow a travelling
      wave complex at every β > 0.
    - ``"symmetric_strip"``: a surface mesh of the strip π/n wide with symmetry edges (the
      seed's; exact for mirror-symmetric walls in flow along the generator);
      ``"cyclic_strip"``: one full wave 2π/n with periodic edges (exact for any laminate);
      ``"full"``: the whole circumference (no ``n``).

    A model pickles as its inputs and is rebuilt on unpickling.
    """

    _base: Model | None = None
    """The structure without prestress of a :meth:`prestressed` model."""
    _loads: dict[str, Any]

    def __init__(
        self,
        geometry: Geometry,
        laminate: Laminate,
        boundary: BoundaryConditions | None = None,
        nx: int | None = None,
        ny: int | None = None,
        n: int | None = None,
        circumferential_model: CircumferentialModel | None = None,
        quadrature: int | None = None,
    ) -> None:
        boundary = BoundaryConditions() if boundary is None else boundary
        self._args: tuple[Any, ...] = (geometry, laminate, boundary, nx, ny, n, circumferential_model, quadrature)
        self._case: Any = None
        self._model = _native.Model(
            geometry._native(),
            laminate._lam,
            boundary._native(geometry.is_revolution),
            nx,
            ny,
            n,
            circumferential_model,
            quadrature,
        )

    @classmethod
    def from_case(cls, case: CaseLike) -> Model:
        """The model of a case file (path), dictionary or :class:`~aeroshell.Case` without
        a ``[sweep]``; its flow settings are in ``model.case.flutter_kwargs()``."""
        c = Case.of(case)
        self = cls.__new__(cls)
        self._args = ()
        self._case = c
        self._model = c._case.model()
        return self

    # -- pickling: the inputs, rebuilt on load
    def __reduce__(self) -> tuple[Any, ...]:
        if self._base is not None:
            return (_prestressed, (self._base, self._loads))
        if self._case is not None:
            return (Model.from_case, (self._case,))
        return (Model, self._args)

    def __repr__(self) -> str:
        return repr(self._model)

    # -- inputs
    @property
    def case(self) -> Any:
        """The :class:`~aeroshell.Case` the model was built from, or None."""
        return self._case

    @property
    def geometry(self) -> Geometry:
        """The geometry."""
        return geometry_from_native(self._model.geometry)

    @property
    def laminate(self) -> Laminate:
        """The laminate."""
        return Laminate._from_native(self._model.laminate)

    @property
    def native(self) -> _native.Model:
        """The extension-module object (for the functions in :mod:`aeroshell.plot`)."""
        return self._model

    # -- sizes
    @property
    def dofs(self) -> int:
        """Free DOFs (equations)."""
        return self._model.dofs

    @property
    def nodes(self) -> int:
        """Distinct mesh nodes."""
        return self._model.nodes

    @property
    def mesh_size(self) -> tuple[int, int]:
        """Elements (nx, ny) used (on a quarter-wave strip, half the ny asked for)."""
        return self._model.mesh_size

    @property
    def ring_waves(self) -> int | None:
        """n of a ring model (``harmonic``, ``harmonic_standing``, ``harmonic_pair``: one
        element row along the generator, the harmonic exact around it); None otherwise."""
        return self._model.ring_waves

    @property
    def standing_ring(self) -> bool:
        """True for a ring of one standing family (u, w ∝ cos nθ, v ∝ sin nθ):
        ``harmonic_standing``, and ``harmonic`` on a mirror-symmetric wall."""
        return self._model.standing_ring

    @property
    def quarter_strip(self) -> bool:
        """True when the symmetric strip of a mirror-symmetric wall (no A16, A26, B16, B26,
        D16, D26) with an even ny is solved as the quarter wave 0 ≤ θ ≤ π/2n: the same
        n-wave modes as the half wave, without its 0, 2n, … families."""
        return self._model.quarter_strip

    # -- operators
    def stiffness(self) -> scipy.sparse.csc_matrix:
        """Stiffness K."""
        return _csc(self._model.stiffness())

    def mass(self) -> scipy.sparse.csc_matrix:
        """Consistent mass M (in-plane inertia included)."""
        return _csc(self._model.mass())

    def aero_stiffness(self, flow_angle_deg: float = 0.0, curvature_mach: float | None = None) -> scipy.sparse.csc_matrix:
        """Aerodynamic stiffness Ka per unit β for flow at ``flow_angle_deg`` from α1;
        ``curvature_mach`` = M∞ switches the piston-theory curvature correction on."""
        return _csc(self._model.aero_stiffness(flow_angle_deg, curvature_mach))

    def aero_damping(self) -> scipy.sparse.csc_matrix:
        """Aerodynamic damping Ca per unit μ (∫ N Nᵀ dA over the w shape functions)."""
        return _csc(dict(self._model.aero_operators())["c0"])

    def matrices(self) -> Matrices:
        """K, M, Ka (ψ = 0, per unit β), Ca (per unit μ) and the DOF map."""
        return Matrices(self.stiffness(), self.mass(), self.aero_stiffness(), self.aero_damping(), self.dof_map())

    def dof_map(self) -> NDArray[np.int64]:
        """nodes × 12 free-DOF indices, −1 where constrained."""
        return self._model.dof_map()

    # -- analyses
    def modes(self, count: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The lowest ``count`` natural modes: circular frequencies (rad/s, ascending) and
        M-orthonormal shapes (dofs × count)."""
        return self._model.modes(count)

    def prestressed(
        self,
        delta_t: float = 0.0,
        delta_t_gradient: float = 0.0,
        nx: float = 0.0,
        ny: float = 0.0,
        nxy: float = 0.0,
        axial_load: float = 0.0,
        pressure: float = 0.0,
        state: Literal["solved", "membrane"] | None = None,
    ) -> Model:
        """This structure prestressed (stiffness K + K_G): a temperature change
        ``delta_t`` (with ``delta_t_gradient`` through the thickness; the plies need a
        thermal expansion), edge resultants ``nx``, ``ny``, ``nxy`` (plates and panels,
        compression negative, x along α1), ``axial_load`` and external ``pressure``
        (cylinders and cones). ``state``: ``"solved"`` (a static solve on this mesh and
        its edges) or ``"membrane"`` (the uniform membrane state); ``None``: the core's
        default (``"solved"``). Every analysis of the
        returned model includes the prestress; a load at or beyond buckling raises
        :class:`~aeroshell.InputError`."""
        loads: dict[str, Any] = dict(
            delta_t=delta_t, delta_t_gradient=delta_t_gradient, nx=nx, ny=ny, nxy=nxy,
            axial_load=axial_load, pressure=pressure, state=state,
        )
        base = self._base or self
        m = Model.__new__(Model)
        m._args = base._args
        m._case = base._case
        m._model = base._model.prestressed(**loads)
        m._base = base
        m._loads = loads
        return m

    def buckling(
        self,
        delta_t: float = 0.0,
        delta_t_gradient: float = 0.0,
        nx: float = 0.0,
        ny: float = 0.0,
        nxy: float = 0.0,
        axial_load: float = 0.0,
        pressure: float = 0.0,
        state: Literal["solved", "membrane"] | None = None,
        count: int | None = None,
    ) -> Buckling:
        """The lowest ``count`` linear buckling factors μ of the loads (as in
        :meth:`prestressed`) on this structure without prestress: μ times the loads
        buckles it (``None``: the core's default count, 4). A load without compression raises :class:`~aeroshell.InputError`."""
        factors, modes, dtcr, warnings = self._model.buckling(
            delta_t, delta_t_gradient, nx, ny, nxy, axial_load, pressure, state, count
        )
        return Buckling(factors, modes, dtcr, warnings)

    def flutter(
        self,
        flow_angle_deg: float = 0.0,
        mach: float | None = None,
        curvature_correction: bool = False,
        mu: float | None = None,
        velocity: float | None = None,
        damping_ratio: float = 0.0,
        modes: int | None = None,
        beta_max: float | None = None,
        full_order_check: bool = False,
        extend_past_boundary: float | None = _FLUTTER_DEFAULTS["extend_past_boundary"],
        structural_damping_g: float | None = None,
        converge: bool | None = None,
    ) -> FlutterResult:
        """The flutter boundary in a supersonic flow at ``flow_angle_deg`` from α1.

        ``curvature_correction`` (needs ``mach``) adds the piston-theory term c·w/(2R2√(M²−1)).
        Aerodynamic damping: ``mu`` directly, or ``velocity`` with ``mach`` for
        μ = β (M²−2)/((M²−1) V). ``damping_ratio`` is a modal structural ζ of every mode.
        ``modes`` fixes the modal basis (default: raised until β_cr converges);
        ``beta_max`` limits the search (default: from the modal spectrum).
        ``full_order_check`` verifies β_cr on the full system (small meshes only).
        ``structural_damping_g``: the damping g the structure has; a branch flutters where
        the damping it requires, |Im λ| / Re λ, reaches it (``beta_g``; ``beta_cr`` is the
        onset of that branch's coalescence). ``None``: 0.01 without damping, 0 with
        ``mu``/``velocity``/``damping_ratio`` (the damped system's boundary); 0 gives the
        first coalescence of any strength. Humps whose peak g stays below it are in
        ``humps``. ``extend_past_boundary``: the search ends at this factor × β_g
        (default 1; e.g. 1.5 for loci past flutter in a coalescence or V-g plot; ``None``:
        at ``beta_max``). ``coalescences`` lists every interval opening below
        ``beta_searched``. ``converge``: study β_g on finer meshes (the case runner's
        mesh check, ``mesh_history``, ``mesh_converged``; the result is that of the last
        mesh); ``None`` does so for a model of a case that leaves the mesh to the solver
        (:meth:`Model.from_case`, as :func:`run_case`), not for a model on a given mesh.
        """
        if converge is None:
            converge = self._case is not None and self._case._case.converges
        d = self._model.flutter(
            flow_angle_deg, mach, curvature_correction, mu, velocity, damping_ratio, modes, beta_max,
            full_order_check, extend_past_boundary, structural_damping_g, converge,
        )
        return FlutterResult._from_native(d)

    # -- fields on the mesh
    def node_positions(self) -> NDArray[np.float64]:
        """Cartesian position of every node on the real surface (nodes × 3)."""
        return self._model.node_positions()

    def node_coordinates(self) -> NDArray[np.float64]:
        """Surface coordinates (α1, α2) of every node (nodes × 2)."""
        return self._model.node_coordinates()

    def nodal_displacements(self, vector: ArrayLike) -> NDArray[np.float64]:
        """(u, v, w) at every node of a free-DOF vector (nodes × 3; the real part of a
        complex vector). On a ring these are the nodes on the parallel θ = 0; see
        :meth:`displacements_at`."""
        v = np.ascontiguousarray(np.real(np.asarray(vector)), dtype=np.float64)
        return self._model.nodal_displacements(v)

    def displacements_at(self, vector: ArrayLike, theta: float) -> NDArray[np.float64]:
        """(u, v, w) of a free-DOF vector on the parallel θ (radians) at every node
        (nodes × 3; the real part of a complex vector): on a ring, each field's
        a(s) cos nθ + b(s) sin nθ at its generator nodes (θ from 0 to 2π maps it around
        the whole circumference); on a surface mesh the nodal values, θ ignored."""
        v = np.ascontiguousarray(np.real(np.asarray(vector)), dtype=np.float64)
        return self._model.displacements_at(v, float(theta))
