"""``Model``: a meshed, constrained structure ready for ``modes()`` and ``flutter()``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, NamedTuple

import numpy as np
import scipy.sparse
from numpy.typing import ArrayLike, NDArray

from . import _native
from .flutter import FlutterResult
from .geometry import BoundaryConditions, Geometry, geometry_from_native
from .laminate import Laminate

if TYPE_CHECKING:
    from .case import CaseLike

__all__ = ["Matrices", "Model"]

CircumferentialModel = Literal["symmetric_strip", "cyclic_strip", "full"]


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


class Model:
    """A structure: ``geometry`` made of ``laminate``, held by ``boundary``, meshed with
    ``nx`` × ``ny`` elements (``None``: converged defaults). Cylinders and cones need ``n``,
    the circumferential wave number, and a ``circumferential_model``:
    ``"symmetric_strip"`` (the seed's; exact for walls without bending–twisting coupling),
    ``"cyclic_strip"`` (exact for any laminate) or ``"full"`` (the whole circumference).

    A model pickles as its inputs and is rebuilt on unpickling.
    """

    def __init__(
        self,
        geometry: Geometry,
        laminate: Laminate,
        boundary: BoundaryConditions | None = None,
        nx: int | None = None,
        ny: int | None = None,
        n: int | None = None,
        circumferential_model: CircumferentialModel = "symmetric_strip",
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
        from .case import Case

        c = Case.of(case)
        self = cls.__new__(cls)
        self._args = ()
        self._case = c
        self._model = c._case.model()
        return self

    # -- pickling: the inputs, rebuilt on load
    def __reduce__(self) -> tuple[Any, ...]:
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
        extend_past_strong: float | None = 1.0,
        min_strength: float = 1e-4,
    ) -> FlutterResult:
        """The flutter boundary in a supersonic flow at ``flow_angle_deg`` from α1.

        ``curvature_correction`` (needs ``mach``) adds the piston-theory term c·w/(2R2√(M²−1)).
        Aerodynamic damping: ``mu`` directly, or ``velocity`` with ``mach`` for
        μ = β (M²−2)/((M²−1) V). ``damping_ratio`` is a modal structural ζ of every mode.
        ``modes`` fixes the modal basis (default: raised until β_cr converges);
        ``beta_max`` limits the search (default: from the modal spectrum).
        ``full_order_check`` verifies β_cr on the full system (small meshes only).
        ``extend_past_strong``: the search ends at this factor × the first strong
        coalescence's β (default 1: at it; e.g. 1.5 for loci past flutter in a
        coalescence plot; ``None``: at ``beta_max``). ``coalescences`` lists every
        interval opening below ``beta_searched``. ``min_strength``: coalescences weaker than
        this (growth rate over frequency just past onset) are listed but are not β_cr
        (near-crossings of nearly uncoupled modes, with no converged value); 0 makes β_cr
        the first coalescence of any strength.
        """
        d = self._model.flutter(
            flow_angle_deg, mach, curvature_correction, mu, velocity, damping_ratio, modes, beta_max,
            full_order_check, extend_past_strong, min_strength,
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
        complex vector)."""
        v = np.ascontiguousarray(np.real(np.asarray(vector)), dtype=np.float64)
        return self._model.nodal_displacements(v)
