"""aeroshell.plot draws (Agg backend, no display)."""

from __future__ import annotations

import pytest
from conftest import sweep_case

import aeroshell as ae

mpl = pytest.importorskip("matplotlib")
mpl.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from aeroshell import plot  # noqa: E402


def test_coalescence_diagram(small_plate: ae.Model) -> None:
    r = small_plate.flutter(modes=6)
    ax = plot.coalescence_diagram(r)
    assert len(ax.lines) >= r.modes_used
    plt.close("all")


def test_sweep_curve() -> None:
    s = ae.sweep(sweep_case())
    ax = plot.sweep_curve(s, "theta_deg", "lambda_cr")
    assert len(ax.lines) == 2  # one per flow angle
    ax = plot.sweep_curve(s, "theta_deg", "frequency_1", by=[])
    assert len(ax.lines) == 1
    ax = plot.sweep_curve(s, "theta_deg", "beta_star_g")
    want = [p["beta_star_g"] for p in s.points if p.get("beta_star_g") is not None]
    drawn = [y for line in ax.lines for y in line.get_ydata()]
    assert want and sorted(drawn) == pytest.approx(sorted(want))
    plt.close("all")


def test_vg(small_plate: ae.Model) -> None:
    r = small_plate.flutter(modes=6, extend_past_boundary=1.5)
    top, bottom = plot.vg(r)
    marks = 0 if r.beta_g is None else 1  # the dotted beta_g line
    assert len(bottom.lines) == 6 + marks  # one per branch
    assert len(top.lines) == 7 + marks  # the branches and the g line
    assert any(list(line.get_ydata()) == [r.structural_damping_g] * 2 for line in top.lines)
    plt.close("all")


def test_mode_shape_plate(small_plate: ae.Model, tmp_path: object) -> None:
    _, phi = small_plate.modes(2)
    ax = plot.mode_shape(small_plate, phi[:, 1])
    assert ax.name != "3d"
    r = small_plate.flutter(modes=6)
    assert r.mode is not None
    plot.mode_shape(small_plate, r.mode)
    plt.close("all")


def test_mode_shape_shell(plate_laminate: ae.Laminate) -> None:
    m = ae.Model(ae.Cylinder(2.0, 0.5), plate_laminate, ae.BoundaryConditions("clamped"), nx=6, ny=4, n=3,
                 circumferential_model="cyclic_strip")
    _, phi = m.modes(1)
    ax = plot.mode_shape(m, phi[:, 0])
    assert ax.name == "3d"
    fig, ax2 = plt.subplots()
    assert plot.mode_shape(m, phi[:, 0], ax=ax2) is ax2
    plt.close("all")


def test_stability_diagram() -> None:
    """The heated SS-immovable plate of test_prestress over the fraction of buckling: one
    flutter line at the swept fractions, λ_cr falling, the buckling line at 1; a sweep
    without a prestress key is refused."""
    from test_prestress import heated_plate

    d = heated_plate(delta_t=1.0)
    d["mesh"] = {"nx": 6, "ny": 6, "converge": False}
    d["sweep"] = {"prestress.buckling_fraction": [0.0, 0.5, 0.9]}
    s = ae.sweep(d)
    ax = plot.stability_diagram(s)
    flutter = ax.lines[0]
    assert list(flutter.get_xdata()) == [0.0, 0.5, 0.9]
    lam = [p["lambda_cr"] for p in s.points]
    assert list(flutter.get_ydata()) == lam and lam[0] > lam[1] > lam[2]
    assert list(ax.lines[-1].get_xdata()) == [1.0, 1.0]
    # over delta_t: the fraction is 1/buckling_factor of each point
    d["sweep"] = {"prestress.delta_t": [0.0, 5.0]}
    s = ae.sweep(d)
    ax = plot.stability_diagram(s, y="beta_star_cr")
    x = list(ax.lines[0].get_xdata())
    assert x[0] == 0.0 and x[1] == pytest.approx(5.0 / s.points[1]["delta_t_cr"], rel=1e-12)
    with pytest.raises(ValueError, match="not a swept prestress key"):
        plot.stability_diagram(ae.sweep(sweep_case()))
    plt.close("all")
