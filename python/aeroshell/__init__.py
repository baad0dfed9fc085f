"""aeroshell: supersonic flutter of laminated composite plates and shells.

Finite elements (4-node, 48-DOF bicubic Hermite shells, Sanders–Koiter), first-order
piston theory, modal reduction and a coalescence march. The numerics are in Rust; this
package is a thin typed layer over the extension module ``aeroshell._native``.

>>> import aeroshell as ae
>>> steel = ae.Material.isotropic(e=200e9, nu=0.3, rho=7800.0)
>>> lam = ae.Laminate.single(steel, thickness=0.002)
>>> model = ae.Model(ae.Plate(0.5, 0.5), lam, ae.BoundaryConditions("simply_supported"))
>>> result = model.flutter()
>>> round(result.lambda_cr)  # β_cr a³/D, Dowell's 512.6 ... # doctest: +SKIP
"""

from __future__ import annotations

from ._native import __version__
from .case import Case, CaseLike, SweepResult, run_case, sweep
from .errors import AeroshellError, ConvergenceError, InputError, TooLargeError, UnconstrainedError
from .flutter import Coalescence, DampedBoundary, Divergence, FlutterResult, Loci, MeshStep, ModeCountStep
from .geometry import (
    BoundaryConditions,
    Cone,
    Cylinder,
    CylindricalPanel,
    DoublyCurvedPanel,
    Geometry,
    Plate,
    SphericalPanel,
)
from .laminate import Laminate, Material, Ply, parse_layup
from .model import CircumferentialModel, Matrices, Model

__all__ = [
    "AeroshellError",
    "BoundaryConditions",
    "Case",
    "CaseLike",
    "CircumferentialModel",
    "Coalescence",
    "Cone",
    "ConvergenceError",
    "Cylinder",
    "CylindricalPanel",
    "DampedBoundary",
    "Divergence",
    "DoublyCurvedPanel",
    "FlutterResult",
    "Geometry",
    "InputError",
    "Laminate",
    "Loci",
    "Material",
    "Matrices",
    "MeshStep",
    "ModeCountStep",
    "Model",
    "Ply",
    "SphericalPanel",
    "SweepResult",
    "TooLargeError",
    "UnconstrainedError",
    "__version__",
    "parse_layup",
    "run_case",
    "sweep",
]
