"""Materials and laminates (classical lamination theory).

>>> from aeroshell import Material, Laminate
>>> m = Material(e1=31.0e6, e2=2.7e6, g12=0.75e6, nu12=0.28, rho=0.192e-3)
>>> lam = Laminate.from_layup(m, "[0/±θ/90]s", thickness=0.1, theta=30)
>>> [p.angle_deg for p in lam.plies]
[0.0, 30.0, -30.0, 90.0, 90.0, -30.0, 30.0, 0.0]
>>> A, B, D = lam.abd()
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from . import _native

__all__ = ["Laminate", "Material", "Ply", "parse_layup"]


@dataclass(frozen=True)
class Material:
    """Orthotropic lamina: moduli along (1) and across (2) the fibres, shear modulus,
    major Poisson ratio, mass density per unit volume and the thermal expansion
    coefficients along (``alpha1``) and across (``alpha2``) the fibres (strain per unit
    temperature change; 0: no thermal strain, needed only for a heated prestress).
    Validated on construction (``InputError`` naming the key, e.g. ``material.nu12``,
    ``material.alpha1``)."""

    e1: float
    e2: float
    g12: float
    nu12: float
    rho: float
    alpha1: float = 0.0
    alpha2: float = 0.0

    def __post_init__(self) -> None:
        self._native()

    def _native(self) -> _native.Material:
        return _native.Material(self.e1, self.e2, self.g12, self.nu12, self.rho, self.alpha1, self.alpha2)

    @classmethod
    def isotropic(cls, e: float, nu: float, rho: float, alpha: float = 0.0) -> Material:
        """An isotropic material, G = E / (2 (1 + ν)), thermal expansion ``alpha`` in
        every direction."""
        return _material_of(_native.Material.isotropic(e, nu, rho, alpha))

    def q(self) -> NDArray[np.float64]:
        """Reduced plane-stress stiffness Q in the principal axes (3×3)."""
        return self._native().q()


def _material_of(m: _native.Material) -> Material:
    """The Material of a native one."""
    return Material(m.e1, m.e2, m.g12, m.nu12, m.rho, m.alpha1, m.alpha2)


@dataclass(frozen=True)
class Ply:
    """One ply: material, fibre angle from α1 (degrees) and thickness."""

    material: Material
    angle_deg: float
    thickness: float


def parse_layup(code: str, **symbols: float) -> list[float]:
    """The ply angles (degrees, bottom first) of a layup code such as ``[0/±θ/90]s``."""
    return _native.Laminate.parse_layup(code, dict(symbols) or None)


@dataclass(frozen=True)
class Laminate:
    """A stack of plies, bottom (z = −h/2) first."""

    plies: tuple[Ply, ...]
    _lam: _native.Laminate = field(init=False, repr=False, compare=False)

    def __init__(self, plies: Iterable[Ply]) -> None:
        plies = tuple(plies)
        lam = _native.Laminate([(p.material._native(), p.angle_deg, p.thickness) for p in plies])
        object.__setattr__(self, "plies", plies)
        object.__setattr__(self, "_lam", lam)

    @classmethod
    def from_angles(cls, material: Material, angles_deg: Sequence[float], thickness: float) -> Laminate:
        """Plies of one material at ``angles_deg`` sharing ``thickness`` equally."""
        lam = _native.Laminate.from_angles(material._native(), list(angles_deg), thickness)
        return cls._from_native(lam)

    @classmethod
    def from_layup(cls, material: Material, code: str, thickness: float, **symbols: float) -> Laminate:
        """Plies from a layup code (``[0/90]2s``, ``[(±45)2]s``, ``[0/±θ/90]s``); symbols
        by keyword, ``theta=30`` (or ``θ=30``)."""
        lam = _native.Laminate.from_layup(material._native(), code, thickness, dict(symbols) or None)
        return cls._from_native(lam)

    @classmethod
    def single(cls, material: Material, thickness: float) -> Laminate:
        """One layer of ``material``."""
        return cls.from_angles(material, [0.0], thickness)

    @classmethod
    def _from_native(cls, lam: _native.Laminate) -> Laminate:
        return cls(Ply(_material_of(m), a, t) for m, a, t in lam.plies)

    @property
    def thickness(self) -> float:
        """Total thickness h."""
        return self._lam.thickness

    @property
    def areal_density(self) -> float:
        """Mass per unit area Σ ρk tk."""
        return self._lam.areal_density

    @property
    def angles_deg(self) -> list[float]:
        """Ply angles, bottom first."""
        return [p.angle_deg for p in self.plies]

    @property
    def reference_rigidity(self) -> float:
        """D = E2 h³ / (12 (1 − ν12²)) of the first ply's material (the seed's λ)."""
        return self._lam.reference_rigidity

    def abd(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """The extensional, coupling and bending stiffness (A, B, D), each 3×3:
        N = A ε + B κ, M = B ε + D κ (γ12 and 2κ12 as the shear entries)."""
        return self._lam.abd()

    def __getstate__(self) -> dict[str, object]:
        return {"plies": self.plies}

    def __setstate__(self, state: dict[str, object]) -> None:
        plies = state["plies"]
        assert isinstance(plies, tuple)
        Laminate.__init__(self, plies)
