"""The ring models of shells of revolution (core `element::ring`, `model`; the sweep's
`cylinder` tests): the default ``harmonic``, ``harmonic_standing`` and ``harmonic_pair``."""

from __future__ import annotations

import inspect
import math
import typing
from typing import Any

import numpy as np
import pytest

import aeroshell as ae
from aeroshell import _native, plot

#: A thin isotropic steel cylinder (lb, in, s), the sweep tests' `support::cylinder`.
STEEL = ae.Material(e1=30.0e6, e2=30.0e6, g12=11.538e6, nu12=0.3, rho=7.33e-4)
WALL = ae.Laminate.single(STEEL, 0.04)
CYLINDER = ae.Cylinder(15.0, 8.0)
SS = ae.BoundaryConditions("simply_supported")


def cylinder_case(shell: dict[str, Any], sweep: dict[str, Any] | None = None, **extra: Any) -> dict[str, Any]:
    d: dict[str, Any] = {
        "title": "tiny cylinder",
        "materials": {"steel": {"e1": 30.0e6, "e2": 30.0e6, "g12": 11.538e6, "nu12": 0.3, "rho": 7.33e-4}},
        "laminate": {"material": "steel", "angles_deg": [0], "thickness": 0.04},
        "geometry": {"kind": "cylinder", "length": 15.0, "radius": 8.0},
        "boundary": {"edges": "simply_supported"},
        "mesh": {"nx": 6},
        "modes": {"count": 10},
        "aero": {},
        "shell": shell,
        **extra,
    }
    if sweep is not None:
        d["sweep"] = sweep
    return d


def test_the_literal_is_the_cores_list() -> None:
    assert list(typing.get_args(ae.CircumferentialModel)) == _native.circumferential_models()


def test_harmonic_is_the_default() -> None:
    # The default is the core's: the Python class and the extension pass None, not a name.
    for cls in (ae.Model, _native.Model):
        assert inspect.signature(cls).parameters["circumferential_model"].default is None
    m = ae.Model(CYLINDER, WALL, SS, nx=6, n=12)
    assert m.native.options()["circumferential_model"] == "harmonic"
    assert m.ring_waves == 12 and m.standing_ring and m.mesh_size == (6, 1)
    strip = ae.Model(CYLINDER, WALL, SS, nx=6, ny=4, n=12, circumferential_model="symmetric_strip")
    assert strip.ring_waves is None and not strip.standing_ring
    # One ring element per expected half-wave along the generator, at least 20 (this short
    # cylinder: 15.3 half-waves).
    assert ae.Model(CYLINDER, WALL, SS, n=12).mesh_size == (20, 1)


def test_ring_frequencies_are_the_strips_n_wave_frequencies() -> None:
    """An isotropic wall: the ring's standing family is the symmetric strip's n-wave
    family within the strip's circumferential discretisation (the strip's spectrum also
    holds its 3n, 5n, … families); the pair has each twice."""
    for n in (3, 12):
        ring, _ = ae.Model(CYLINDER, WALL, SS, nx=8, n=n).modes(6)
        strip, _ = ae.Model(CYLINDER, WALL, SS, nx=8, ny=6, n=n, circumferential_model="symmetric_strip").modes(40)
        for f in ring:
            assert np.min(np.abs(strip / f - 1.0)) < 1e-3, (n, f)
        pair, _ = ae.Model(CYLINDER, WALL, SS, nx=8, n=n, circumferential_model="harmonic_pair").modes(12)
        np.testing.assert_allclose(pair[0::2], ring, rtol=1e-9)
        np.testing.assert_allclose(pair[1::2], ring, rtol=1e-9)
        standing, _ = ae.Model(CYLINDER, WALL, SS, nx=8, n=n, circumferential_model="harmonic_standing").modes(6)
        np.testing.assert_allclose(standing, ring, rtol=1e-12)


def test_minimum_over_n_matches_the_strip() -> None:
    """β_cr against n: the ring and the symmetric strip have the same least n (12), through
    the case runner and through Model.flutter."""
    scan = {"n": [11, 12, 13], "minimize": ["beta_cr", "frequency_1"]}
    ring = ae.sweep(cylinder_case({}, scan))
    strip = ae.sweep(cylinder_case({"circumferential_model": "symmetric_strip"}, scan))
    for p, q in zip(ring, strip):
        assert p["circumferential_model"] == "harmonic" and (p["mesh_nx"], p["mesh_ny"]) == (6, 1)
        assert p["beta_cr"] == pytest.approx(q["beta_cr"], rel=1e-3)
    assert [c["index"] for c in ring.critical] == [c["index"] for c in strip.critical]
    assert ring.critical[0]["value"] == 12
    beta = {n: ae.Model(CYLINDER, WALL, SS, nx=6, n=n).flutter(modes=10).beta_cr for n in (11, 12, 13)}
    assert min(beta, key=lambda n: beta[n] or math.inf) == 12
    for n, b in beta.items():
        assert b == pytest.approx(ring[n - 11]["beta_cr"], rel=1e-9)


def test_a_ring_has_no_circumferential_mesh() -> None:
    for model in ("harmonic", "harmonic_standing", "harmonic_pair"):
        with pytest.raises(ae.InputError, match="mesh.ny") as e:
            ae.Model(CYLINDER, WALL, SS, nx=6, ny=4, n=3, circumferential_model=model)  # type: ignore[arg-type]
        assert e.value.key == "mesh.ny" and e.value.value == "4"
        assert ae.Model(CYLINDER, WALL, SS, nx=6, ny=1, n=3, circumferential_model=model).mesh_size == (6, 1)  # type: ignore[arg-type]
    with pytest.raises(ae.InputError, match=r'mesh.ny must be 1 \(or absent\) for shell.circumferential_model = "harmonic"'):
        ae.Case.from_dict(cylinder_case({"n": 3}, mesh={"nx": 6, "ny": 4}))
    with pytest.raises(ae.InputError, match="shell.n"):
        ae.Model(CYLINDER, WALL, SS, nx=6)


def test_flow_at_an_angle_on_a_mirror_symmetric_ring() -> None:
    """``harmonic`` on a mirror-symmetric wall is one standing family: flow at an angle
    raises an error naming ``harmonic_pair``, which takes it; a case with flow at an angle
    is solved, and reported, as ``harmonic_pair``."""
    standing = ae.Model(CYLINDER, WALL, SS, nx=6, n=12)
    with pytest.raises(ae.InputError, match="harmonic_pair") as e:
        standing.flutter(flow_angle_deg=30.0, modes=10)
    assert e.value.key == "aero.flow_angle_deg"
    with pytest.raises(ae.InputError, match="harmonic_pair"):
        ae.Model(CYLINDER, WALL, SS, nx=6, n=12, circumferential_model="harmonic_standing").flutter(flow_angle_deg=30.0)
    along = standing.flutter(flow_angle_deg=180.0, modes=10)
    assert along.beta_cr is not None
    pair = ae.Model(CYLINDER, WALL, SS, nx=6, n=12, circumferential_model="harmonic_pair")
    r = pair.flutter(flow_angle_deg=30.0, modes=20)
    assert r.beta_g is not None and math.isfinite(r.beta_g) and r.beta_g > 0.0
    # Along the generator the pair has the standing family's β_g (twice its modes).
    zero = pair.flutter(modes=20)
    assert zero.beta_g == pytest.approx(standing.flutter(modes=10).beta_g, rel=1e-6)
    # The case runner and the case's model pick the pair themselves.
    d = cylinder_case({"n": 12}, aero={"flow_angle_deg": 30.0}, modes={"count": 20})
    case = ae.Case.from_dict(d)
    assert case.model().native.options()["circumferential_model"] == "harmonic_pair"
    p = ae.run_case(case)[0]
    assert p["status"] == "ok" and p["circumferential_model"] == "harmonic_pair"
    assert p["beta_g"] == pytest.approx(r.beta_g, rel=1e-9)
    swept = ae.sweep(cylinder_case({"n": 12}, {"flow_angle_deg": [0, 30]}, modes={"count": 20}))
    assert [q["circumferential_model"] for q in swept] == ["harmonic_pair"] * 2


def test_displacements_around_the_ring() -> None:
    """The standing family: u, w ∝ cos nθ, v ∝ sin nθ at every generator node."""
    n = 5
    m = ae.Model(CYLINDER, WALL, SS, nx=6, n=n)
    _, phi = m.modes(1)
    at0 = m.displacements_at(phi[:, 0], 0.0)
    np.testing.assert_array_equal(at0, m.nodal_displacements(phi[:, 0]))
    quarter = m.displacements_at(phi[:, 0], math.pi / (2 * n))
    for t in np.linspace(0.0, 2.0 * math.pi, 7):
        d = m.displacements_at(phi[:, 0], t)
        c, s = math.cos(n * t), math.sin(n * t)
        np.testing.assert_allclose(d[:, [0, 2]], c * at0[:, [0, 2]], atol=1e-12 * np.abs(at0).max())
        np.testing.assert_allclose(d[:, 1], s * quarter[:, 1], atol=1e-12 * np.abs(at0).max())
    with pytest.raises(ae.InputError, match="theta"):
        m.displacements_at(phi[:, 0], math.nan)


def test_ring_mode_shape_plot() -> None:
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = ae.Model(CYLINDER, WALL, SS, nx=6, n=4)
    _, phi = m.modes(1)
    ax = plot.mode_shape(m, phi[:, 0])
    assert ax.name == "3d"
    fig, ax2 = plt.subplots()
    assert plot.mode_shape(m, phi[:, 0], ax=ax2) is ax2
    plt.close("all")


def test_the_mesh_study_of_a_ring_refines_the_generator_only() -> None:
    """Model.flutter(converge=True) and the case runner: nx refined, ny stays 1, the same
    history (the Rust test `cylinder::a_ring_mesh_check_refines_along_the_generator_only`)."""
    d = cylinder_case({"n": 12})
    del d["mesh"]
    case = ae.Case.from_dict(d)
    r = case.model().flutter(**case.flutter_kwargs())
    assert r.mesh_history is not None and len(r.mesh_history) >= 2
    assert [s.ny for s in r.mesh_history] == [1] * len(r.mesh_history)
    assert [s.nx for s in r.mesh_history][:2] == [20, 30]
    p = ae.run_case(case)[0]
    assert [(h["nx"], h["ny"], h["beta_g"]) for h in p["mesh_history"]] == [
        (s.nx, s.ny, s.beta_g) for s in r.mesh_history
    ]
