"""A prestressed case through run_case and Case.model(): the heated simply supported
immovable isotropic square plate of cases/thermal_plate_ss_immovable.toml (ΔT_cr =
2π² D (1 − ν)/(E α h a²) = 10.5446), on an 8 × 8 mesh."""

from __future__ import annotations

import math
from typing import Any

import pytest

import aeroshell as ae


def heated_plate(**prestress: Any) -> dict[str, Any]:
    return {
        "title": "heated SS-immovable plate",
        "materials": {
            "alu": {"e1": 1.0e7, "e2": 1.0e7, "g12": 1.0e7 / 2.6, "nu12": 0.3, "rho": 2.5e-4,
                    "alpha1": 1.2e-5, "alpha2": 1.2e-5},
        },
        "laminate": {"material": "alu", "layup": "[0]", "thickness": 0.1},
        "geometry": {"kind": "plate", "length": 10.0, "width": 10.0},
        "boundary": {"edges": "simply_supported_immovable"},
        "mesh": {"nx": 8, "ny": 8, "converge": False},
        "aero": {},
        "prestress": prestress,
    }


def test_heating_lowers_flutter_and_reports_thermal_buckling() -> None:
    d = 1.0e7 * 0.1**3 / (12 * (1 - 0.3**2))
    closed = 2 * math.pi**2 * d * 0.7 / (1.0e7 * 1.2e-5 * 0.1 * 100.0)
    cold = ae.run_case(ae.Case.from_dict(heated_plate()))[0]
    hot = ae.run_case(ae.Case.from_dict(heated_plate(delta_t=9.49)))[0]
    assert cold["status"] == "ok" and hot["status"] == "ok"
    assert cold["buckling_factor"] is None and cold["delta_t_cr"] is None
    assert hot["delta_t_cr"] == pytest.approx(closed, rel=1e-4)
    assert hot["buckling_factor"] * 9.49 == pytest.approx(hot["delta_t_cr"], rel=1e-9)
    # the record carries the held expansion N11 = N22 = −E α h ΔT/(1 − ν), N12 = 0
    held = -1.0e7 * 1.2e-5 * 0.1 * 9.49 / 0.7
    r = hot["prestress_resultants"]
    assert cold["prestress_resultants"] is None and len(r["elements"]) == 64
    for c in ("n11", "n22"):
        assert r[c] == pytest.approx([held, held], rel=1e-9)
    assert max(abs(x) for x in r["n12"]) < 1e-9 * abs(held)
    # λ_cr 512.4 → 359.4 at 0.9 ΔT_cr (the reference Ritz: 512.65, 359.56).
    assert cold["lambda_cr"] == pytest.approx(512.65, rel=1e-3)
    assert hot["lambda_cr"] == pytest.approx(359.56, rel=1e-3)
    # The case's model carries the prestress: its flutter is the record's.
    model = ae.Case.from_dict(heated_plate(delta_t=9.49)).model()
    assert model.flutter(converge=False).beta_cr == pytest.approx(hot["beta_cr"], rel=1e-9)


def test_prestress_errors_name_key_value_and_rule() -> None:
    with pytest.raises(ae.AeroshellError, match=r"prestress\.buckling_fraction must be in \[0, 1\)"):
        ae.Case.from_dict(heated_plate(delta_t=1.0, buckling_fraction=1.5))
    with pytest.raises(ae.AeroshellError, match="below the buckling load"):
        ae.Case.from_dict(heated_plate(delta_t=12.0)).model()


def s4_plate() -> ae.Model:
    alu = ae.Material.isotropic(1.0e7, 0.3, 2.5e-4)
    lam = ae.Laminate.single(alu, 0.1)
    return ae.Model(ae.Plate(10.0, 10.0), lam, ae.BoundaryConditions("simply_supported_movable"), nx=8, ny=8)


def test_model_buckling_and_prestressed_flutter() -> None:
    """The S4 isotropic square plate in uniaxial compression: k = N_cr b²/(π² D) = 4
    (the core's test: 1.6e-5 on 8 × 8); compression lowers λ_cr, and a prestressed model
    pickles with its prestress."""
    import pickle

    d = 1.0e7 * 0.1**3 / (12 * (1 - 0.3**2))
    model = s4_plate()
    b = model.buckling(nx=-1.0, count=2)
    assert b.factors[0] * 100.0 / (math.pi**2 * d) == pytest.approx(4.0, rel=1e-4)
    assert b.modes.shape == (model.dofs, 2) and b.delta_t_cr is None and b.warnings == []
    ncr = float(b.factors[0])
    cold = model.flutter(converge=False).beta_cr
    hot = model.prestressed(nx=-0.6 * ncr)
    loaded = hot.flutter(converge=False).beta_cr
    assert cold is not None and loaded is not None and loaded < cold
    back = pickle.loads(pickle.dumps(hot))
    assert back.flutter(converge=False).beta_cr == pytest.approx(loaded, rel=1e-12)
    with pytest.raises(ae.InputError, match="below the buckling load"):
        model.prestressed(nx=-1.1 * ncr)


def test_material_thermal_expansion() -> None:
    """Material(alpha1, alpha2) and Material.isotropic(alpha): the heated SS-immovable
    isotropic square plate built in Python buckles at ΔT_cr = 2π² D (1 − ν)/(E α h a²)
    (10.5446; 8 × 8 mesh, within 1e-4 as the case test); a cold material refuses a
    temperature change; a non-finite coefficient is refused naming its key."""
    import pickle

    alu = ae.Material.isotropic(1.0e7, 0.3, 2.5e-4, alpha=1.2e-5)
    assert (alu.alpha1, alu.alpha2) == (1.2e-5, 1.2e-5)
    ortho = ae.Material(e1=21.0e6, e2=1.4e6, g12=0.6e6, nu12=0.3, rho=1.5e-4, alpha1=-0.5e-6, alpha2=15e-6)
    assert pickle.loads(pickle.dumps(ortho)) == ortho
    lam = ae.Laminate.single(alu, 0.1)
    assert lam.plies[0].material == alu
    model = ae.Model(ae.Plate(10.0, 10.0), lam, ae.BoundaryConditions("simply_supported_immovable"), nx=8, ny=8)
    d = 1.0e7 * 0.1**3 / (12 * (1 - 0.3**2))
    closed = 2 * math.pi**2 * d * 0.7 / (1.0e7 * 1.2e-5 * 0.1 * 100.0)
    b = model.buckling(delta_t=1.0, count=1)
    assert b.delta_t_cr == pytest.approx(closed, rel=1e-4)
    cold = ae.Laminate.single(ae.Material.isotropic(1.0e7, 0.3, 2.5e-4), 0.1)
    cold_model = ae.Model(ae.Plate(10.0, 10.0), cold, ae.BoundaryConditions("simply_supported_immovable"), nx=4, ny=4)
    with pytest.raises(ae.InputError, match=r"prestress\.delta_t .*thermal expansion"):
        cold_model.buckling(delta_t=1.0)
    with pytest.raises(ae.InputError, match=r"material\.alpha1 must be finite, got NaN"):
        ae.Material(e1=1.0e7, e2=1.0e7, g12=3.8e6, nu12=0.3, rho=2.5e-4, alpha1=math.nan)
    with pytest.raises(ae.InputError, match=r"material\.alpha1 must be finite, got inf"):
        ae.Material.isotropic(1.0e7, 0.3, 2.5e-4, alpha=math.inf)
