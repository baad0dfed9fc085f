"""Case dictionaries, files and sweeps (aeroshell-sweep) through run_case / sweep."""

from __future__ import annotations

import copy
import re
from pathlib import Path
from typing import Any

import pytest
from conftest import ROOT, plate_case, sweep_case

import aeroshell as ae
from aeroshell._toml import dumps

CASES = sorted((ROOT / "cases").glob("*.toml"))
# One of each kind where present (a plate, a cylinder, a cone, a panel), else the first few.
PREFERRED = ["table2_boron_clamped_0090", "fig06_cylinder_isotropic_nscan", "table4_cone_isotropic_n4_7",
             "table5_spherical_panel_0090"]
CHOSEN = [p for p in CASES if p.stem in PREFERRED] or CASES[:3]


def test_dict_case_model_matches_direct_model(boron_epoxy: ae.Material) -> None:
    case = ae.Case.from_dict(plate_case())
    assert not case.has_sweep and case.title.startswith("boron")
    model = case.model()
    lam = ae.Laminate.from_layup(boron_epoxy, "[0/±θ/90]s", 0.1, theta=45)
    direct = ae.Model(ae.Plate(10.0, 10.0), lam, ae.BoundaryConditions("simply_supported"), nx=4, ny=4)
    assert model.dofs == direct.dofs
    assert model.modes(4)[0] == pytest.approx(direct.modes(4)[0], rel=1e-12)
    kw = case.flutter_kwargs()
    assert kw["modes"] == 10 and kw["curvature_correction"] is False
    r = model.flutter(**kw)
    s = ae.run_case(case)
    p = s.points[0]
    assert p["status"] == "ok"
    assert p["beta_cr"] == pytest.approx(r.beta_cr, rel=1e-9)
    assert p["lambda_cr"] == pytest.approx(r.lambda_cr, rel=1e-9)
    assert tuple(p["coalescing_modes"]) == r.coalescing_modes


def test_sweep_points_and_threads() -> None:
    case = ae.Case.from_dict(sweep_case())
    pts = case.points()
    assert [p for p, _ in pts] == [
        {"theta_deg": 0.0, "flow_angle_deg": 0.0},
        {"theta_deg": 0.0, "flow_angle_deg": 90.0},
        {"theta_deg": 45.0, "flow_angle_deg": 0.0},
        {"theta_deg": 45.0, "flow_angle_deg": 90.0},
    ]
    with pytest.raises(ae.InputError, match="sweep"):
        case.model()
    one = ae.sweep(case, threads=1)
    two = ae.sweep(case, threads=2)
    assert len(one) == 4 and one.ok
    assert [p["beta_cr"] for p in one] == [p["beta_cr"] for p in two]
    # the point cases are the sweep's points
    r = pts[2][1].model().flutter(**pts[2][1].flutter_kwargs())
    assert one[2]["beta_cr"] == pytest.approx(r.beta_cr, rel=1e-9)


def test_to_pandas() -> None:
    pd = pytest.importorskip("pandas")
    s = ae.sweep(sweep_case())
    df = s.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 4
    for col in ("theta_deg", "flow_angle_deg", "beta_cr", "lambda_cr", "frequency_1", "status"):
        assert col in df.columns
    assert "lambda_cr" in s.to_json()
    text = repr(s)
    assert "\n" not in text and "points=4" in text and "ok=4" in text, text
    assert s.to_dict()["points"] == s.points


def test_minimize_adds_critical() -> None:
    case = plate_case(sweep={"theta_deg": [0.0, 45.0, 90.0], "minimize": "beta_cr"})
    s = ae.sweep(case)
    assert s.ok
    assert s.critical, "a minimize sweep reports critical points"


def test_toml_writer_roundtrip() -> None:
    d = plate_case(sweep={"theta_deg": [0, 45], "materials.boron.e2": [2.7e6, 3.0e6]})
    text = dumps(d)
    assert '"materials.boron.e2" = [2700000.0, 3000000.0]' in text
    assert ae.Case.from_toml(text) == ae.Case.from_dict(d)
    again = ae.Case.from_dict(ae.Case.from_dict(plate_case()).to_dict())
    assert again == ae.Case.from_dict(plate_case())


def quick(d: dict[str, Any]) -> dict[str, Any]:
    """A case cut down for a test: coarse mesh, few modes, two values per swept list."""
    d = copy.deepcopy(d)
    d.pop("expected", None)
    shell = d.get("geometry", {}).get("kind") in ("cylinder", "cone")
    ring = shell and d.get("shell", {}).get("circumferential_model", "harmonic").startswith("harmonic")
    d["mesh"] = {"nx": 6} if ring else {"nx": 6, "ny": 2 if shell else 4}
    d.setdefault("modes", {})["count"] = 8
    sweep = d.get("sweep") or {}
    for k, v in list(sweep.items()):
        if k == "minimize":
            continue
        if isinstance(v, str) and (m := re.fullmatch(r"\s*(-?\d+)\s*\.\.=?\s*(-?\d+)\s*", v)):
            a = int(m.group(1))
            sweep[k] = [a, a + 1]
        elif isinstance(v, list):
            sweep[k] = v[:2]
        if k in ("mesh.nx", "mesh.ny", "modes.count"):
            sweep.pop(k)
    return d


@pytest.mark.skipif(not CASES, reason="no case files in cases/ yet")
@pytest.mark.parametrize("path", CHOSEN, ids=lambda p: Path(p).stem)
def test_case_files_run(path: Path) -> None:
    case = ae.Case.load(path)
    small = quick(case.to_dict())
    result = ae.sweep(small)
    assert len(result) >= 1
    assert all(isinstance(p["status"], str) for p in result)
    assert any(p["status"] == "ok" for p in result), [p["status"] for p in result]


def test_beta_g_is_confirmed_on_a_finer_mesh() -> None:
    """A T300 [45/−45]s square plate: the 8 × 8 hump (modes 6–7 from β* 44.7) is passed,
    and β_g of the strong modes 1–2 (β_cr* ≈ 223.5) is confirmed on 12 × 12 within 0.5 %
    (the Rust test `plate::beta_g_is_confirmed_on_a_finer_mesh`); ``converge = false``
    keeps the default mesh, and so does ``Model.flutter(converge=False)``; the case's model
    converges by default, to the same numbers as run_case."""
    d: dict[str, Any] = {
        "title": "T300 [45/-45]s square plate",
        "materials": {"t300": {"e1": 181.0e9, "e2": 10.3e9, "g12": 7.17e9, "nu12": 0.28, "rho": 1600.0}},
        "laminate": {"material": "t300", "layup": "[45/-45]s", "thickness": 0.002},
        "geometry": {"kind": "plate", "length": 0.3, "width": 0.3},
        "boundary": {"edges": "simply_supported"},
        "aero": {},
    }
    p = ae.run_case(ae.Case.from_dict(d))[0]
    assert p["mesh_converged"] is True and (p["mesh_nx"], p["mesh_ny"]) == (12, 12)
    assert [(h["nx"], h["ny"]) for h in p["mesh_history"]] == [(8, 8), (12, 12)]
    assert p["beta_star_cr"] == pytest.approx(223.5, rel=2e-3)
    off = copy.deepcopy(d)
    off["mesh"] = {"converge": False}
    q = ae.run_case(ae.Case.from_dict(off))[0]
    assert q["mesh_history"] is None and q["beta_star_cr"] == pytest.approx(223.5, rel=5e-3)
    assert q["humps"][0]["modes"] == [6, 7] and q["humps"][0]["beta_star_onset"] == pytest.approx(44.69, rel=2e-3)
    r = ae.Case.from_dict(d).model().flutter(converge=False)
    assert r.beta_star_cr == pytest.approx(q["beta_star_cr"], rel=1e-9)
    assert r.beta_star_g == pytest.approx(q["beta_star_g"], rel=1e-9)
    assert r.mesh_converged is None and r.mesh_history is None
    # One path: the case's model converges as run_case does, to the last digit.
    c = ae.Case.from_dict(d)
    same = c.model().flutter(**c.flutter_kwargs())
    assert same.beta_g == p["beta_g"] and same.beta_cr == p["beta_cr"]
    assert same.mesh_converged is True
    assert [(s.nx, s.ny, s.beta_g) for s in same.mesh_history or ()] == [
        (h["nx"], h["ny"], h["beta_g"]) for h in p["mesh_history"]
    ]


def test_aliased_strip_is_checked_around_the_circumference() -> None:
    """A 60° [0/90/0] T300 cone at n = 2 on the default 2-element quarter strip: a
    14-wave mode leaks into a 2-wave one (``circumferential_purity`` 0.985) and the strong
    β_cr is 3 % low; the case runner refines ny (4, 6, 10) with nx until it settles, as the Rust
    test `cylinder::an_aliased_strip_mode_is_checked_around_the_circumference`. A model
    with ny = 6 has pure modes and that β_cr."""
    d: dict[str, Any] = {
        "title": "60 deg [0/90/0] cone, n = 2",
        "materials": {"t300": {"e1": 181.0e9, "e2": 10.3e9, "g12": 7.17e9, "nu12": 0.28, "rho": 1600.0}},
        "laminate": {"material": "t300", "layup": "[0/90/0]", "thickness": 0.0015},
        "geometry": {"kind": "cone", "length": 0.3, "radius": 0.15, "semi_vertex_deg": 60.0},
        "boundary": {"x0": "clamped", "x1": "simply_supported"},
        "aero": {},
        "shell": {"n": 2, "circumferential_model": "symmetric_strip"},
    }
    p = ae.run_case(ae.Case.from_dict(d))[0]
    assert [(h["nx"], h["ny"]) for h in p["mesh_history"]] == [(20, 4), (30, 6), (45, 10)]
    assert p["mesh_converged"] is True and p["circumferential_purity"] > 0.9999
    coarse = ae.Case.from_dict(d).model().flutter(converge=False)
    assert coarse.circumferential_purity is not None and coarse.circumferential_purity < 0.99999
    assert coarse.beta_cr is not None and coarse.beta_cr < 0.98 * p["beta_cr"]
    fine = copy.deepcopy(d)
    fine["mesh"] = {"nx": 20, "ny": 6}
    r = ae.Case.from_dict(fine).model().flutter()
    assert r.circumferential_purity is not None and r.circumferential_purity > 0.99999
    assert r.beta_cr == pytest.approx(p["beta_cr"], rel=5e-3)
