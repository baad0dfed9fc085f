"""Plots (matplotlib, imported only when a function here is called).

Install with ``pip install 'aeroshell[plot]'``. Every function draws on ``ax`` (a new
figure's axes when ``None``) and returns the axes.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from .case import SweepResult
    from .flutter import FlutterResult
    from .model import Model

__all__ = ["coalescence_diagram", "mode_shape", "stability_diagram", "sweep_curve", "vg"]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise ImportError("aeroshell.plot needs matplotlib: pip install 'aeroshell[plot]'") from e
    return plt


def _axes(ax: Axes | None, projection: str | None = None) -> Axes:
    if ax is not None:
        return ax
    plt = _pyplot()
    fig = plt.figure()
    a: Axes = fig.add_subplot(projection=projection)
    return a


def coalescence_diagram(result: FlutterResult, ax: Axes | None = None, growth: bool = True) -> Axes:
    """Frequency of each branch against β (solid), growth rates (dashed, when ``growth``),
    and β_cr (dotted vertical line): the seed's frequency-coalescence plots."""
    ax = _axes(ax)
    loci = result.loci
    for i, f in enumerate(loci.frequency):
        (line,) = ax.plot(loci.beta, f, lw=1.2, label=f"mode {i + 1}" if i < 10 else None)
        if growth and np.any(loci.growth[i] > 0):
            ax.plot(loci.beta, loci.growth[i], ls="--", lw=0.8, color=line.get_color())
    if result.beta_cr is not None:
        modes = result.coalescing_modes
        label = f"β_cr = {result.beta_cr:.4g}" + (f" (modes {modes[0]}, {modes[1]})" if modes else "")
        ax.axvline(result.beta_cr, ls=":", color="k", label=label)
    ax.set_xlabel("β")
    ax.set_ylabel("frequency, growth rate (rad/s)")
    ax.legend(fontsize="small")
    return ax


def vg(result: FlutterResult, axes: Sequence[Axes] | None = None, branches: int = 8) -> tuple[Axes, Axes]:
    """The V-g and V-f plots flutter engineers read first: the required damping
    g = |Im λ| / Re λ (top) and the frequency Re √λ (bottom) of the lowest ``branches``
    branches and the coalescing pair against β, with the structural damping g (dashed red)
    and β_g (dotted). ``axes``: two axes to draw on (default: a new figure). Pass a result
    searched past its boundary (``extend_past_boundary=1.5``) to see the branch cross g."""
    if axes is None:
        plt = _pyplot()
        fig, (top, bottom) = plt.subplots(2, 1, sharex=True)
    else:
        top, bottom = axes[0], axes[1]
    loci = result.loci
    pair = result.coalescing_modes or (0, 0)
    g_line = result.structural_damping_g
    clip = 4.0 * g_line if g_line > 0 else 0.05
    for i in range(loci.frequency.shape[0]):
        if i >= branches and i + 1 not in pair:
            continue
        label = f"mode {i + 1}"
        g = np.where(np.isfinite(loci.damping[i]) & (loci.damping[i] <= clip), loci.damping[i], np.nan)
        (line,) = top.plot(loci.beta, g, lw=1.2, label=label)
        bottom.plot(loci.beta, loci.frequency[i], lw=1.2, color=line.get_color(), label=label)
    top.axhline(g_line, ls="--", color="r", lw=1.0, label=f"g = {g_line:g}")
    if result.beta_g is not None:
        for a in (top, bottom):
            a.axvline(result.beta_g, ls=":", color="k")
    top.set_ylabel("required damping g")
    bottom.set_ylabel("frequency (rad/s)")
    bottom.set_xlabel("β")
    top.legend(fontsize="small")
    return top, bottom


def sweep_curve(
    sweep_result: SweepResult,
    x: str,
    y: str,
    ax: Axes | None = None,
    by: Sequence[str] | None = None,
    **plot_kwargs: Any,
) -> Axes:
    """``y`` against ``x`` over a sweep's points (e.g. ``x="theta_deg"``, ``y="lambda_cr"``).

    ``y`` may be any numeric record key (``beta_star_cr``, ``beta_star_g``, ``lambda_g``,
    …) or ``frequency_K`` for the K-th natural frequency. The points are grouped into one
    line per combination of the keys in
    ``by`` (default: every other swept key). Points without a value (no flutter, failed)
    are left out."""
    ax = _axes(ax)
    swept = [k for k in _swept_keys(sweep_result) if k != x]
    groups: dict[tuple[Any, ...], list[tuple[float, float]]] = {}
    keys = list(by) if by is not None else swept
    for p in sweep_result.points:
        xv, yv = p.get(x), _value(p, y)
        if xv is None or yv is None:
            continue
        groups.setdefault(tuple(p.get(k) for k in keys), []).append((float(xv), float(yv)))
    for g, pts in groups.items():
        pts.sort()
        label = ", ".join(f"{k} = {v:g}" if isinstance(v, (int, float)) else f"{k} = {v}" for k, v in zip(keys, g))
        ax.plot([a for a, _ in pts], [b for _, b in pts], marker="o", label=label or None, **plot_kwargs)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    if keys:
        ax.legend(fontsize="small")
    return ax


def _buckling_fraction(p: dict[str, Any], key: str) -> float | None:
    """A point's fraction of buckling: its ``prestress.buckling_fraction``, else 1/μ₁ of
    its prestress (0 where the swept load is 0; None for a load that does not buckle)."""
    v = p.get(key)
    if not isinstance(v, (int, float)):
        return None
    if key == "prestress.buckling_fraction":
        return float(v)
    mu = p.get("buckling_factor")
    if isinstance(mu, (int, float)) and mu > 0:
        return 1.0 / float(mu)
    return 0.0 if v == 0 else None


def stability_diagram(
    sweep_result: SweepResult,
    key: str | None = None,
    y: str = "lambda_cr",
    ax: Axes | None = None,
    divergence: bool = True,
) -> Axes:
    """Dowell's stability diagram of a sweep of the prestress (as the CLI's
    stability.svg): ``y`` (default λ_cr = β_cr a³/D, or any record key such as
    ``beta_star_cr``) against the fraction of buckling N/N_cr = ΔT/ΔT_cr, the swept
    ``prestress.buckling_fraction`` or 1/``buckling_factor`` of the swept load ``key``
    (default: the first swept ``prestress.*`` key), one line per combination of the other
    swept keys; with ``divergence`` the λ of a static divergence where one is found
    (only when ``y`` is ``lambda_cr``); buckling at 1 dashed. Raises ``ValueError`` when
    no prestress key is swept."""
    swept = _swept_keys(sweep_result)
    if key is None:
        key = next((k for k in swept if k.startswith("prestress.") and k != "prestress.state"), None)
    if key is None or key not in swept:
        raise ValueError(f"stability_diagram: key {key!r} is not a swept prestress key (swept: {swept})")
    ax = _axes(ax)
    others = [k for k in swept if k != key]
    groups: dict[tuple[Any, ...], tuple[list[tuple[float, float]], list[tuple[float, float]]]] = {}
    for p in sweep_result.points:
        x = _buckling_fraction(p, key)
        if x is None:
            continue
        flutter, div = groups.setdefault(tuple(p.get(k) for k in others), ([], []))
        yv = _value(p, y)
        if yv is not None:
            flutter.append((x, yv))
        d = p.get("divergence")
        if divergence and y == "lambda_cr" and isinstance(d, dict) and d.get("lambda") is not None:
            div.append((x, float(d["lambda"])))
    for g, (flutter, div) in groups.items():
        label = ", ".join(f"{k} = {v}" for k, v in zip(others, g))
        flutter.sort()
        (line,) = ax.plot([a for a, _ in flutter], [b for _, b in flutter], marker="o",
                          label=f"flutter {y}" + (f", {label}" if label else ""))
        if div:
            div.sort()
            ax.plot([a for a, _ in div], [b for _, b in div], marker="s", ls="--", color=line.get_color(),
                    label="static divergence" + (f", {label}" if label else ""))
    ax.axvline(1.0, ls="--", color="k", lw=1.0, label="buckling (N = N_cr)")
    ax.set_xlabel("fraction of buckling N/N_cr = ΔT/ΔT_cr")
    ax.set_ylabel(y)
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize="small")
    return ax


def _swept_keys(r: SweepResult) -> list[str]:
    sweep = r.case.get("sweep") or {}
    return [k for k in sweep if k != "minimize"]


def _value(p: dict[str, Any], y: str) -> float | None:
    if y.startswith("frequency_") and y[len("frequency_") :].isdigit():
        freqs = p.get("frequencies_rad_s") or []
        k = int(y[len("frequency_") :])
        return float(freqs[k - 1]) if 0 < k <= len(freqs) else None
    v = p.get(y)
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def _ring_surface(
    model: Model, vector: ArrayLike, n: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """A ring's generator nodes on 8 parallels per wave (at least 48, as the CLI's VTU):
    positions, (α1, α2) and w, each parallels × nodes. The nodes lie on the parallel
    θ = 0, (x, 0, r); the parallel θ is (x, r sin θ, r cos θ)."""
    stations = max(8 * n, 48)
    theta = 2.0 * np.pi * np.arange(stations) / stations
    s = model.node_coordinates()[:, 0]
    at0 = model.node_positions()
    x, r = at0[:, 0], at0[:, 2]
    w = np.array([model.displacements_at(vector, t)[:, 2] for t in theta])
    sin, cos = np.sin(theta)[:, None], np.cos(theta)[:, None]
    pos = np.stack(np.broadcast_arrays(x[None, :], r[None, :] * sin, r[None, :] * cos), axis=-1)
    coords = np.stack(np.broadcast_arrays(s[None, :], theta[:, None]), axis=-1)
    return pos, coords, w


def mode_shape(model: Model, vector: ArrayLike, ax: Axes | None = None, levels: int = 21) -> Axes:
    """The normal displacement w of a free-DOF vector (a natural mode ``shapes[:, k]`` or a
    complex flutter mode, whose real part is drawn) on the real geometry; a ring's around
    the whole circumference (:meth:`~aeroshell.Model.displacements_at`).

    Flat structures get a filled contour in the plane. Curved ones are drawn as a 3-D
    surface coloured by w, or, when a 2-D ``ax`` is given, as a contour over the surface
    coordinates (α1, α2)."""
    native = model.native
    rows, cols = native.grid_shape
    if model.ring_waves is not None:
        pos, coords, wg = _ring_surface(model, vector, model.ring_waves)
    else:
        w = model.nodal_displacements(vector)[:, 2]
        pos = model.node_positions().reshape(rows, cols, 3)
        coords = model.node_coordinates().reshape(rows, cols, 2)
        wg = w.reshape(rows, cols)
    if native.periodic:  # close the circumference
        pos = np.concatenate([pos, pos[:1]], axis=0)
        coords = np.concatenate([coords, coords[:1]], axis=0)
        coords[-1, :, 1] = coords[-2, :, 1] + (coords[1, :, 1] - coords[0, :, 1])
        wg = np.concatenate([wg, wg[:1]], axis=0)
    flat = np.ptp(pos[..., 2]) <= 1e-9 * max(np.ptp(pos[..., 0]), np.ptp(pos[..., 1]), 1e-300)
    scale = np.max(np.abs(wg)) or 1.0
    if flat:
        ax = _axes(ax)
        cs = ax.contourf(pos[..., 0], pos[..., 1], wg / scale, levels=levels, cmap="RdBu_r")
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.figure.colorbar(cs, ax=ax, label="w / max|w|")
        return ax
    if ax is not None and getattr(ax, "name", "") != "3d":
        cs = ax.contourf(coords[..., 0], coords[..., 1], wg / scale, levels=levels, cmap="RdBu_r")
        ax.set_xlabel("α1")
        ax.set_ylabel("α2")
        ax.figure.colorbar(cs, ax=ax, label="w / max|w|")
        return ax
    ax = _axes(ax, projection="3d")
    from matplotlib import cm, colors

    norm = colors.Normalize(-1.0, 1.0)
    ax.plot_surface(  # type: ignore[attr-defined]
        pos[..., 0], pos[..., 1], pos[..., 2], facecolors=cm.RdBu_r(norm(wg / scale)), shade=False, linewidth=0
    )
    ax.figure.colorbar(cm.ScalarMappable(norm=norm, cmap="RdBu_r"), ax=ax, label="w / max|w|", shrink=0.7)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")  # type: ignore[attr-defined]
    return ax
