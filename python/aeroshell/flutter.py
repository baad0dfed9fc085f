"""Flutter results as frozen dataclasses of plain data (picklable, comparable by field).

The boundary follows the required-damping (V-g) criterion: ``beta_g`` is the least β at
which a branch of the undamped reduced problem needs the structural damping g
(``structural_damping_g``), |Im λ| / Re λ = g, and ``beta_cr`` is the onset of that
branch's coalescence; humps whose peak g stays below g are in ``humps``. With aerodynamic
damping μ or a modal damping ratio ζ both are the damped system's (a root crossing into
Re s > 0; its required damping 2 Re s / |Im s| reaching g), the details in ``damped``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["Coalescence", "DampedBoundary", "FlutterResult", "Loci", "MeshStep", "ModeCountStep"]


def _array(values: Any) -> NDArray[np.float64]:
    a = np.asarray(values if values is not None else [], dtype=np.float64)
    a.setflags(write=False)
    return a


def _matrix(rows: list[list[float]]) -> NDArray[np.float64]:
    a = np.asarray(rows, dtype=np.float64) if rows else np.zeros((0, 0))
    a.setflags(write=False)
    return a


def _pair(v: Any) -> tuple[int, int] | None:
    return None if v is None else (int(v[0]), int(v[1]))


@dataclass(frozen=True)
class Coalescence:
    """Two natural modes (1-based) whose ω² meet and turn complex at ``beta_onset`` and
    split again at ``beta_end`` (``None``: not below the search limit). ``peak_g`` is the
    largest required damping of the pair over the interval, at ``beta_peak`` (a hump's
    peak; ``inf`` where the pair reaches Re λ ≤ 0)."""

    modes: tuple[int, int]
    beta_onset: float
    beta_end: float | None
    omega: float
    peak_g: float
    beta_peak: float

    @classmethod
    def _from(cls, d: dict[str, Any]) -> Coalescence:
        modes = _pair(d["modes"])
        assert modes is not None
        peak = d["peak_g"]
        return cls(
            modes, d["beta_onset"], d["beta_end"], d["omega"], float("inf") if peak is None else peak, d["beta_peak"]
        )


@dataclass(frozen=True)
class Divergence:
    """Static divergence: the natural mode ``mode`` (1-based) whose ω² passes through
    zero at ``beta`` (K + β Ka singular: the panel buckles under its own aerodynamic
    load). It may come before ``beta_cr``; the flutter search does not stop at it."""

    mode: int
    beta: float


@dataclass(frozen=True)
class DampedBoundary:
    """The damped boundary: first β with a root in Re s > 0, its frequency |Im s|, μ
    there, and the seed's eq. 16 estimate of the same β."""

    beta: float | None
    omega: float | None
    mu: float | None
    beta_eq16: float | None
    beta_g: float | None = None
    omega_g: float | None = None


@dataclass(frozen=True, eq=False)
class Loci:
    """Eigenvalue loci of the final basis: at each ``beta`` sample, each branch's frequency
    Re √λ, growth rate |Im √λ| and required damping g = |Im λ| / Re λ (branch i starts at
    natural mode i + 1); ``frequency``, ``growth`` and ``damping`` are branches × samples."""

    beta: NDArray[np.float64]
    frequency: NDArray[np.float64]
    growth: NDArray[np.float64]
    damping: NDArray[np.float64]

    def __repr__(self) -> str:
        return f"Loci(branches={self.frequency.shape[0]}, samples={len(self.beta)})"


@dataclass(frozen=True)
class ModeCountStep:
    """One step of the mode-count convergence loop: modes kept, and the β_g (on which the
    loop converges) and β_cr found."""

    modes: int
    beta_g: float | None
    beta_cr: float | None


@dataclass(frozen=True)
class MeshStep:
    """One mesh of a mesh-convergence study: its size and the β_g, β_cr found on it."""

    nx: int
    ny: int
    beta_g: float | None
    beta_cr: float | None


@dataclass(frozen=True, eq=False)
class FlutterResult:
    """The flutter boundary of a model in one flow, and everything around it.

    Nondimensional values follow formulation.md with a the geometry's reference length
    and E2, ν12, ρ of the first ply's material: ``lambda_cr`` = β a³/D,
    ``beta_star_cr`` = β a³/(E2 h³), ``omega_star_cr`` = ω a² √(ρh/(E2 h³)).
    ``circumferential_purity``: on a strip exact for its wall (cyclic, or symmetric
    without bending–twisting coupling), the least share of harmonic n among the modes up
    to β_cr's pair; below 0.99999 the strip's θ mesh is too coarse (raise ``ny``). None on
    a ring, whose harmonic is exact. On a ring of both families (``harmonic_pair``, and
    ``harmonic`` on an angle-ply wall) every natural frequency comes twice, a mode and its
    rotation; an angle-ply pair is complex from β = 0⁺ (a travelling wave: ``beta_cr`` =
    ``beta_g``, said in ``warnings``).
    """

    beta_cr: float | None
    omega_cr: float | None
    coalescing_modes: tuple[int, int] | None
    lambda_cr: float | None
    beta_star_cr: float | None
    omega_star_cr: float | None
    beta_g: float | None
    omega_g: float | None
    lambda_g: float | None
    beta_star_g: float | None
    structural_damping_g: float
    undamped_beta_cr: float | None
    humps: tuple[Coalescence, ...]
    warnings: tuple[str, ...]
    coalescences: tuple[Coalescence, ...]
    divergence: Divergence | None
    damped: DampedBoundary | None
    frequencies: NDArray[np.float64]
    loci: Loci
    mode_re: NDArray[np.float64] | None
    mode_im: NDArray[np.float64] | None
    modes_used: int
    converged: bool
    history: tuple[ModeCountStep, ...]
    beta_max: float
    beta_searched: float
    dropped_modes: tuple[int, ...]
    full_order_beta: float | None
    circumferential_purity: float | None
    max_residual: float
    reference_length: float
    reference_rigidity: float
    mesh_converged: bool | None = None
    mesh_history: tuple[MeshStep, ...] | None = None

    @property
    def mode(self) -> NDArray[np.complex128] | None:
        """The complex flutter mode on the free DOFs (largest component 1), or None."""
        if self.mode_re is None or self.mode_im is None:
            return None
        return self.mode_re + 1j * self.mode_im

    @property
    def lambda_div(self) -> float | None:
        """λ of the static divergence, β_div a³/D (as ``lambda_cr``), or None."""
        if self.divergence is None:
            return None
        return self.divergence.beta * self.reference_length**3 / self.reference_rigidity

    def __repr__(self) -> str:
        def num(v: float | None) -> str:
            return "None" if v is None else f"{v:.6g}"

        conv = self.converged if self.mesh_converged is None else self.converged and self.mesh_converged
        return (
            f"FlutterResult(beta_cr={num(self.beta_cr)}, beta_g={num(self.beta_g)}, "
            f"structural_damping_g={self.structural_damping_g:g}, lambda_cr={num(self.lambda_cr)}, "
            f"coalescing_modes={self.coalescing_modes}, converged={conv}, modes_used={self.modes_used}, "
            f"humps={len(self.humps)}, warnings={len(self.warnings)})"
        )

    def to_dict(self) -> dict[str, Any]:
        """Every field as plain data (arrays as lists, records as dicts)."""

        def plain(v: Any) -> Any:
            if isinstance(v, np.ndarray):
                return v.tolist()
            if dataclasses.is_dataclass(v) and not isinstance(v, type):
                return {f.name: plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
            if isinstance(v, tuple):
                return [plain(x) for x in v]
            return v

        return {f.name: plain(getattr(self, f.name)) for f in dataclasses.fields(self)}

    def to_pandas(self) -> Any:
        """The coalescence intervals as a table (one row each: modes, onset, end, ω, peak g,
        its β; ``is_hump`` for the humps below β_g). Needs pandas."""
        import pandas as pd

        humps = {(h.modes, h.beta_onset) for h in self.humps}
        rows = [
            {
                "modes": c.modes,
                "beta_onset": c.beta_onset,
                "beta_end": c.beta_end,
                "omega": c.omega,
                "peak_g": c.peak_g,
                "beta_peak": c.beta_peak,
                "is_hump": (c.modes, c.beta_onset) in humps,
            }
            for c in self.coalescences
        ]
        return pd.DataFrame(rows)

    @property
    def has_flutter(self) -> bool:
        """True when a coalescence was found below ``beta_max``."""
        return self.beta_cr is not None

    @classmethod
    def _from_native(cls, d: dict[str, Any]) -> FlutterResult:
        info = d["info"]
        loci = d["loci"]
        mode = d["mode"]
        damped = d["damped"]
        return cls(
            beta_cr=d["beta_cr"],
            omega_cr=d["omega_cr"],
            coalescing_modes=_pair(d["coalescing_modes"]),
            lambda_cr=d["lambda_cr"],
            beta_star_cr=d["beta_star_cr"],
            omega_star_cr=d["omega_star_cr"],
            beta_g=d["beta_g"],
            omega_g=d["omega_g"],
            lambda_g=d["lambda_g"],
            beta_star_g=d["beta_star_g"],
            structural_damping_g=d["structural_damping_g"],
            undamped_beta_cr=d["undamped_beta_cr"],
            humps=tuple(Coalescence._from(c) for c in d["humps"]),
            warnings=tuple(d["warnings"]),
            coalescences=tuple(Coalescence._from(c) for c in d["coalescences"]),
            divergence=None
            if d["divergence"] is None
            else Divergence(int(d["divergence"]["mode"]), d["divergence"]["beta"]),
            damped=None if damped is None else DampedBoundary(**damped),
            frequencies=_array(d["frequencies"]),
            loci=Loci(
                beta=_array(loci["beta"]),
                frequency=_matrix(loci["frequency"]),
                growth=_matrix(loci["growth"]),
                damping=_matrix([[float("inf") if g is None else g for g in b] for b in loci["damping"]]),
            ),
            mode_re=None if mode is None else _array(mode["re"]),
            mode_im=None if mode is None else _array(mode["im"]),
            modes_used=info["modes_used"],
            converged=info["converged"],
            history=tuple(ModeCountStep(s["modes"], s["beta_g"], s["beta_cr"]) for s in info["history"]),
            beta_max=info["beta_max"],
            beta_searched=info["beta_searched"],
            dropped_modes=tuple(info["dropped_modes"]),
            full_order_beta=info["full_order_beta"],
            circumferential_purity=info["circumferential_purity"],
            max_residual=info["eigen"]["max_residual"],
            reference_length=d["reference_length"],
            reference_rigidity=d["reference_rigidity"],
            mesh_converged=d.get("mesh_converged"),
            mesh_history=None
            if d.get("mesh_history") is None
            else tuple(MeshStep(s["nx"], s["ny"], s["beta_g"], s["beta_cr"]) for s in d["mesh_history"]),
        )
