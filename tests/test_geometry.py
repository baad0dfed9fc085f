"""Surfaces and edge conditions (core `surface`, `mesh::boundary`, `Model` geometry data)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import aeroshell as ae

ALL = [
    ae.Plate(1.0, 0.5),
    ae.CylindricalPanel(1.0, 0.5, 2.0),
    ae.SphericalPanel(1.0, 0.5, 3.0),
    ae.DoublyCurvedPanel(1.0, 0.5, 3.0, 4.0),
    ae.Cylinder(2.0, 0.5),
    ae.Cone(2.0, 0.5, 10.0),
]


@pytest.mark.parametrize("g", ALL, ids=lambda g: g.kind)
def test_kinds_and_case_tables(g: ae.Geometry) -> None:
    d = g.to_dict()
    assert d["kind"] == g.kind
    assert type(g)(**{k: v for k, v in d.items() if k != "kind"}) == g
    assert g.is_revolution == (g.kind in ("cylinder", "cone"))
    assert g.reference_length == (0.5 if g.is_revolution else 1.0)


@pytest.mark.parametrize("g", ALL, ids=lambda g: g.kind)
def test_every_geometry_meshes(g: ae.Geometry, plate_laminate: ae.Laminate) -> None:
    n = 4 if g.is_revolution else None
    ny = None if g.is_revolution else 3  # a shell's default model is a ring: one element around
    model = ae.Model(g, plate_laminate, ae.BoundaryConditions("clamped"), nx=3, ny=ny, n=n)
    assert model.geometry == g
    assert model.dofs > 0
    assert model.node_positions().shape == (model.nodes, 3)
    assert model.dof_map().shape == (model.nodes, 12)


def test_cylinder_nodes_on_the_surface(plate_laminate: ae.Laminate) -> None:
    r = 0.5
    model = ae.Model(ae.Cylinder(2.0, r), plate_laminate, ae.BoundaryConditions("simply_supported"), nx=4, ny=3, n=3,
                     circumferential_model="symmetric_strip")
    p = model.node_positions()
    np.testing.assert_allclose(np.hypot(p[:, 1], p[:, 2]), r, rtol=1e-12)
    a = model.node_coordinates()
    assert a[:, 1].max() == pytest.approx(math.pi / 3)  # symmetric strip: π/n wide
    assert p[:, 0].max() == pytest.approx(2.0)


def test_cylindrical_panel_nodes_on_the_arc(plate_laminate: ae.Laminate) -> None:
    r = 2.0
    model = ae.Model(ae.CylindricalPanel(1.0, 0.5, r), plate_laminate, ae.BoundaryConditions("clamped"), nx=2, ny=4)
    p = model.node_positions()
    np.testing.assert_allclose(np.hypot(p[:, 1], p[:, 2] + r), r, rtol=1e-12)


def test_cyclic_and_full_circumferential_models(plate_laminate: ae.Laminate) -> None:
    g = ae.Cylinder(2.0, 0.5)
    bc = ae.BoundaryConditions("simply_supported")
    cyc = ae.Model(g, plate_laminate, bc, nx=4, ny=4, n=3, circumferential_model="cyclic_strip")
    assert cyc.native.periodic
    assert cyc.node_coordinates()[:, 1].max() < 2 * math.pi / 3
    sym = ae.Model(g, plate_laminate, bc, nx=4, ny=4, n=3, circumferential_model="symmetric_strip")
    assert not sym.native.periodic
    # an isotropic wall on an even ny: the quarter wave, half the elements
    assert sym.quarter_strip and sym.mesh_size == (4, 2)
    assert sym.node_coordinates()[:, 1].max() == pytest.approx(math.pi / 6)
    odd = ae.Model(g, plate_laminate, bc, nx=4, ny=3, n=3, circumferential_model="symmetric_strip")
    assert not odd.quarter_strip and odd.mesh_size == (4, 3)
    assert not cyc.quarter_strip


def test_boundary_overrides() -> None:
    bc = ae.BoundaryConditions("clamped", x1="free", y0="simply_supported")
    n = bc._native()
    assert (n.x0, n.x1, n.y0, n.y1) == ("clamped", "free", "simply_supported", "clamped")
    assert bc.to_dict() == {"edges": "clamped", "x1": "free", "y0": "simply_supported"}
    only_edges = ae.BoundaryConditions(None, x0="clamped", x1="clamped", y0="free", y1="free")
    assert only_edges._native().y1 == "free"


def test_edge_conditions_constrain_dofs(plate_laminate: ae.Laminate) -> None:
    """Clamped removes more DOFs than simply supported, which removes more than free."""
    counts = {}
    for edges in ("clamped", "simply_supported_immovable", "simply_supported", "free"):
        m = ae.Model(ae.Plate(1.0, 1.0), plate_laminate, ae.BoundaryConditions(edges), nx=3, ny=3)  # type: ignore[arg-type]
        dm = m.dof_map()
        assert (dm >= 0).sum() == m.dofs
        counts[edges] = m.dofs
    assert counts["clamped"] < counts["simply_supported_immovable"] < counts["simply_supported"] < counts["free"]
    assert counts["free"] == 16 * 12
