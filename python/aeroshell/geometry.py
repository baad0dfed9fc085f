"""Reference surfaces and edge conditions (formulation.md, "Surfaces" and "Boundary
conditions"). All dimensions are in the user's consistent units; angles in degrees.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import ClassVar, Literal, Union

from . import _native

__all__ = [
    "BoundaryConditions",
    "Cone",
    "Cylinder",
    "CylindricalPanel",
    "DoublyCurvedPanel",
    "EdgeName",
    "Geometry",
    "Plate",
    "SphericalPanel",
]

EdgeName = Literal[
    "clamped", "simply_supported", "simply_supported_immovable", "simply_supported_movable", "clamped_movable", "free"
]


class _Surface:
    """Shared behaviour: validation on construction and the native object."""

    kind: ClassVar[str]

    def __post_init__(self) -> None:
        self._native()

    def _native(self) -> _native.Geometry:
        return _native.Geometry(self.kind, **asdict(self))  # type: ignore[call-overload]

    @property
    def is_revolution(self) -> bool:
        """True for closed shells of revolution (cylinder, cone)."""
        return self.kind in ("cylinder", "cone")

    @property
    def reference_length(self) -> float:
        """The seed's reference length: the side a of a plate or panel, the (small-end)
        radius of a cylinder or cone."""
        return self._native().reference_length

    def to_dict(self) -> dict[str, object]:
        """The case file's ``[geometry]`` table."""
        return {"kind": self.kind, **asdict(self)}  # type: ignore[call-overload]


@dataclass(frozen=True)
class Plate(_Surface):
    """Flat rectangular plate ``length`` (along x, the flow at ψ = 0) × ``width``."""

    kind: ClassVar[str] = "plate"
    length: float
    width: float


@dataclass(frozen=True)
class CylindricalPanel(_Surface):
    """Cylindrical panel, axis along x; ``width`` is the arc length."""

    kind: ClassVar[str] = "cylindrical_panel"
    length: float
    width: float
    radius: float


@dataclass(frozen=True)
class SphericalPanel(_Surface):
    """Spherical panel: ``length`` along the meridian, ``width`` along the parallel (arcs)."""

    kind: ClassVar[str] = "spherical_panel"
    length: float
    width: float
    radius: float


@dataclass(frozen=True)
class DoublyCurvedPanel(_Surface):
    """Shallow doubly curved panel with radii of curvature along x and y (sign = direction)."""

    kind: ClassVar[str] = "doubly_curved_panel"
    length: float
    width: float
    radius_x: float
    radius_y: float


@dataclass(frozen=True)
class Cylinder(_Surface):
    """Closed circular cylinder: ``length`` along the generator, ``radius``."""

    kind: ClassVar[str] = "cylinder"
    length: float
    radius: float


@dataclass(frozen=True)
class Cone(_Surface):
    """Truncated cone: generator ``length``, small-end ``radius``, semi-vertex angle in [0, 90)."""

    kind: ClassVar[str] = "cone"
    length: float
    radius: float
    semi_vertex_deg: float


Geometry = Union[Plate, CylindricalPanel, SphericalPanel, DoublyCurvedPanel, Cylinder, Cone]
"""Any of the six surfaces."""

_KINDS: dict[str, type[_Surface]] = {
    c.kind: c for c in (Plate, CylindricalPanel, SphericalPanel, DoublyCurvedPanel, Cylinder, Cone)
}


def geometry_from_native(g: _native.Geometry) -> Geometry:
    """The dataclass of a native geometry."""
    cls = _KINDS[g.kind]
    return cls(**dict(g.dimensions()))  # type: ignore[return-value]


_EDGES: tuple[Literal["x0", "x1", "y0", "y1"], ...] = ("x0", "x1", "y0", "y1")


@dataclass(frozen=True)
class BoundaryConditions:
    """Edge conditions: ``edges`` on every edge unless overridden per edge. x0, x1 are the
    edges α1 = 0, a; y0, y1 the edges α2 = 0, b (plates and panels; cylinders and cones
    use only the ends x0, x1).

    clamped: u = v = w = ∂w/∂n = 0; simply_supported: w = 0 and the tangential in-plane
    displacement = 0 (S2); simply_supported_immovable: u = v = w = 0 (S1);
    simply_supported_movable: w = 0, in-plane free (S4; point supports hold the rigid
    in-plane motion); clamped_movable: w = ∂w/∂n = 0, in-plane free; free: nothing.
    """

    edges: EdgeName | None = "clamped"
    x0: EdgeName | None = None
    x1: EdgeName | None = None
    y0: EdgeName | None = None
    y1: EdgeName | None = None

    def __post_init__(self) -> None:
        # Checks the names given; a missing edge is an error only once the geometry is known.
        _native.Boundary(*(self.edge(n, "free") for n in _EDGES))

    def edge(self, name: Literal["x0", "x1", "y0", "y1"], default: str | None = None) -> str:
        """The condition on one edge (``default`` when neither it nor ``edges`` is given)."""
        own: str | None = getattr(self, name)
        if own is not None:
            return own
        if self.edges is not None:
            return self.edges
        if default is not None:
            return default
        err = _native.InputError(f"boundary.edges must be given when boundary.{name} is not, got nothing")
        err.key = "boundary.edges"
        raise err

    def _native(self, revolution: bool = False) -> _native.Boundary:
        # Shells of revolution have only the ends; their y edges are set by the core.
        y = "free" if revolution else None
        return _native.Boundary(self.edge("x0"), self.edge("x1"), self.edge("y0", y), self.edge("y1", y))

    def to_dict(self) -> dict[str, str]:
        """The case file's ``[boundary]`` table."""
        return {k: v for k, v in asdict(self).items() if v is not None}
