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
