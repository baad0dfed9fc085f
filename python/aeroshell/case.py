"""Case files (case-format.md) and sweeps.

A case is given as a path to a TOML file, a dictionary with the file's tables, TOML text
(:meth:`Case.from_toml`) or a :class:`Case`. :func:`run_case` and :func:`sweep` solve
every point and return a :class:`SweepResult` whose ``points`` are the records of the
``sweep`` CLI's results.json.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

from . import _native
from ._toml import dumps

if TYPE_CHECKING:
    import pandas

    from .model import Model

__all__ = ["Case", "CaseLike", "SweepResult", "run_case", "sweep"]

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
        the default one): the mesh-convergence check of weak coalescences belongs to
        :func:`run_case` and :func:`sweep` only."""
        from .model import Model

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

    @classmethod
    def _from_json(cls, text: str) -> SweepResult:
        d = json.loads(text)
        return cls(case=d["case"], points=d["points"], critical=d.get("critical") or [])


def run_case(case: CaseLike, threads: int | None = 1, progress: bool = False) -> SweepResult:
    """Solves every point of a case (its sweep, or the one analysis) on ``threads`` worker
    threads (default 1: the unit of work to hand to dask or multiprocessing; ``None``: every
    core). A point that fails carries its reason in ``status``; only an invalid case raises.
    With the default mesh, a point whose β_cr is a weak coalescence is solved again on
    finer meshes until β_cr settles within 0.5 %, and a strong β_cr is confirmed on one
    finer mesh (``mesh_history``, ``mesh_converged``; ``[mesh] converge = false`` turns it
    off)."""
    c = Case.of(case)
    return SweepResult._from_json(_native.run_case(c._case, threads, progress))


def sweep(case: CaseLike, threads: int | None = None, progress: bool = False) -> SweepResult:
    """As :func:`run_case`, in parallel over the points on every core by default."""
    return run_case(case, threads=threads, progress=progress)
