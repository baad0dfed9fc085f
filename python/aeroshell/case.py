"""Case files (case-format.md) and sweeps.

A case is given as a path to a TOML file, a dictionary with the file's tables, TOML text
(:meth:`Case.from_toml`) or a :class:`Case`. :func:`run_case` and :func:`sweep` solve
every point and return a :class:`SweepResult` whose ``points`` are the records of the
``sweep`` CLI's results.json.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from . import _native
from .model import Case, CaseLike

if TYPE_CHECKING:
    import pandas

__all__ = ["Case", "CaseLike", "SweepResult", "run_case", "sweep"]

@dataclass(frozen=True)
class SweepResult:
    """The results of a case: ``case`` as read (defaults filled in), one record per point
    in sweep order (``points``, the CLI's results.json records: the swept values by key,
    ``status``, ``frequencies_rad_s``, ``beta_cr``, ``omega_cr_rad_s``,
    ``coalescing_modes``, ``beta_star_cr``, ``lambda_cr``, ``omega_star_cr``, …) and the
    ``minimize`` results (``critical``)."""

    case: dict[str, Any]
    points: list[dict[str, Any]]
    critical: list[dict[str, Any]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.points)

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return iter(self.points)

    def __getitem__(self, i: int) -> dict[str, Any]:
        return self.points[i]

    @property
    def ok(self) -> bool:
        """True when every point solved (``status == "ok"``)."""
        return all(p.get("status") == "ok" for p in self.points)

    def to_json(self) -> str:
        """The results.json text."""
        return json.dumps({"case": self.case, "points": self.points, "critical": self.critical}, indent=2)

    def to_pandas(self) -> pandas.DataFrame:
        """One row per point. Scalar entries become columns; ``frequencies_rad_s`` becomes
        ``frequency_1``, ``frequency_2``, …; ``coalescing_modes`` a tuple; nested records
        (coalescences, history, boundary) stay as objects. Needs pandas
        (``pip install aeroshell[pandas]``)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - exercised when pandas is missing
            raise ImportError(
                "SweepResult.to_pandas() needs pandas: pip install 'aeroshell[pandas]' (or pip install pandas)"
            ) from e
        rows = []
        for p in self.points:
            row = dict(p)
            freqs = row.get("frequencies_rad_s") or []
            for i, w in enumerate(freqs, start=1):
                row[f"frequency_{i}"] = w
            if isinstance(row.get("coalescing_modes"), list):
                row["coalescing_modes"] = tuple(row["coalescing_modes"])
            rows.append(row)
        return pd.DataFrame(rows)

    def __repr__(self) -> str:
        ok = sum(p.get("status") == "ok" for p in self.points)
        flagged = sum(p.get("mode_count_converged") is False or p.get("mesh_converged") is False for p in self.points)
        warned = sum(bool(p.get("warnings")) for p in self.points)
        title = self.case.get("title", "")
        return (
            f"SweepResult(title={title!r}, points={len(self.points)}, ok={ok}, "
            f"unconverged={flagged}, with_warnings={warned}, critical={len(self.critical)})"
        )

    def to_dict(self) -> dict[str, Any]:
        """The results.json object: ``case``, ``points``, ``critical``."""
        return {"case": self.case, "points": self.points, "critical": self.critical}

    @classmethod
    def _from_json(cls, text: str) -> SweepResult:
        d = json.loads(text)
        return cls(case=d["case"], points=d["points"], critical=d.get("critical") or [])


def run_case(
    case: CaseLike,
    threads: int | None = 1,
    progress: bool = False,
    structural_damping_g: float | None = None,
) -> SweepResult:
    """Solves every point of a case (its sweep, or the one analysis) on ``threads`` worker
    threads (default 1: the unit of work to hand to dask or multiprocessing; ``None``: every
    core). A point that fails carries its reason in ``status``; only an invalid case raises.
    ``structural_damping_g``, when given, replaces the case's ``[flutter]`` value (see
    :meth:`Model.flutter`). With the default mesh, each point's ``beta_g`` is confirmed on
    one finer mesh, and refined further until it settles within 0.5 % where it moved or its
    mode-count loop did not converge (``mesh_history``, ``mesh_converged``;
    ``[mesh] converge = false`` turns it off)."""
    c = Case.of(case)
    return SweepResult._from_json(_native.run_case(c._case, threads, progress, structural_damping_g))


def sweep(
    case: CaseLike,
    threads: int | None = None,
    progress: bool = False,
    structural_damping_g: float | None = None,
) -> SweepResult:
    """As :func:`run_case`, in parallel over the points on every core by default."""
    return run_case(case, threads=threads, progress=progress, structural_damping_g=structural_damping_g)
