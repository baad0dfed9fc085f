"""Assembly, natural modes and the operators (core `model`, `eigen`, `aero`)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse.linalg
from conftest import OMEGA_SCALE

import aeroshell as ae


def test_ss_plate_frequencies_closed_form(ss_plate: ae.Model) -> None:
    """ω a² √(ρh/D) = π² (m² + n²): 2π², 5π², 5π², 8π² for the simply supported square plate."""
    freqs, shapes = ss_plate.modes(6)
    assert shapes.shape == (ss_plate.dofs, 6)
    k = freqs * OMEGA_SCALE
    pi2 = math.pi**2
    assert k[0] == pytest.approx(2 * pi2, rel=1e-3)
    assert k[1] == pytest.approx(5 * pi2, rel=1e-3)
    assert k[2] == pytest.approx(5 * pi2, rel=1e-3)
    assert k[3] == pytest.approx(8 * pi2, rel=1e-3)


def test_modes_match_scipy_eigsh(ss_plate: ae.Model) -> None:
    K, M, *_ = ss_plate.matrices()
    w2, _ = scipy.sparse.linalg.eigsh(K, k=6, M=M, sigma=-1.0)
    ref = np.sqrt(np.sort(w2))
    freqs, _ = ss_plate.modes(6)
    np.testing.assert_allclose(freqs, ref, rtol=1e-6)


def test_shapes_are_mass_orthonormal(ss_plate: ae.Model) -> None:
    freqs, phi = ss_plate.modes(5)
    K, M = ss_plate.stiffness(), ss_plate.mass()
    np.testing.assert_allclose(phi.T @ (M @ phi), np.eye(5), atol=1e-8)
    np.testing.assert_allclose(np.diag(phi.T @ (K @ phi)), freqs**2, rtol=1e-8)


def test_operators_shapes_and_symmetry(ss_plate: ae.Model) -> None:
    mats = ss_plate.matrices()
    n = ss_plate.dofs
    for name in ("K", "M", "Ka", "Ca"):
        assert getattr(mats, name).shape == (n, n), name
    for sym in (mats.K, mats.M, mats.Ca):
        assert abs(sym - sym.T).max() <= 1e-12 * abs(sym).max()
    # w = 0 on every edge: ∫ N ∂x Nᵀ is exactly skew (no boundary term).
    assert abs(mats.Ka + mats.Ka.T).max() <= 1e-10 * abs(mats.Ka).max()
    assert abs(mats.Ka).max() > 0
    assert mats.dof_map.shape == (ss_plate.nodes, 12)
    assert mats.dof_map.max() == n - 1


def test_flow_angle_rotates_the_aero_operator(ss_plate: ae.Model) -> None:
    k0 = ss_plate.aero_stiffness(0.0)
    k90 = ss_plate.aero_stiffness(90.0)
    k30 = ss_plate.aero_stiffness(30.0)
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    assert abs(k30 - (c * k0 + s * k90)).max() <= 1e-10 * abs(k0).max()


def test_aero_damping_is_the_w_mass(ss_plate: ae.Model, plate_laminate: ae.Laminate) -> None:
    """Plate: the consistent mass on the w DOFs is ρh ∫ N Nᵀ = ρh Ca (no rotary inertia)."""
    dm = ss_plate.dof_map()
    w = np.sort(dm[:, 8:12][dm[:, 8:12] >= 0])
    M = ss_plate.mass().toarray()[np.ix_(w, w)]
    Ca = ss_plate.aero_damping().toarray()[np.ix_(w, w)]
    np.testing.assert_allclose(M, plate_laminate.areal_density * Ca, rtol=1e-9, atol=1e-12 * abs(M).max())


def test_mode_shape_on_nodes(ss_plate: ae.Model) -> None:
    _, phi = ss_plate.modes(1)
    uvw = ss_plate.nodal_displacements(phi[:, 0])
    x, y = ss_plate.node_positions()[:, :2].T
    edge = (np.isclose(x, 0) | np.isclose(x, 1) | np.isclose(y, 0) | np.isclose(y, 1))
    assert np.abs(uvw[edge, 2]).max() == 0.0
    centre = np.argmin((x - 0.5) ** 2 + (y - 0.5) ** 2)
    assert abs(uvw[centre, 2]) == pytest.approx(np.abs(uvw[:, 2]).max())
    # the fundamental is sin(πx) sin(πy)
    w = uvw[:, 2] / uvw[centre, 2]
    np.testing.assert_allclose(w, np.sin(np.pi * x) * np.sin(np.pi * y), atol=1e-3)


def test_cylinder_strips_agree(plate_laminate: ae.Laminate) -> None:
    """The cyclic strip carries cos nθ and its rotation sin nθ at the symmetric strip's frequency."""
    g = ae.Cylinder(2.0, 0.5)
    bc = ae.BoundaryConditions("clamped")
    sym = ae.Model(g, plate_laminate, bc, nx=6, ny=2, n=3, circumferential_model="symmetric_strip")
    f1, _ = sym.modes(2)
    cyc = ae.Model(g, plate_laminate, bc, nx=6, ny=4, n=3, circumferential_model="cyclic_strip")
    f2, _ = cyc.modes(3)
    assert f2[0] == pytest.approx(f1[0], rel=1e-9)
    assert f2[1] == pytest.approx(f1[0], rel=1e-9)


def test_free_axial_translation_is_a_zero_mode(plate_laminate: ae.Laminate) -> None:
    """Simply supported ends leave u free: the axial translation is a zero-frequency mode
    without w, which the flutter basis drops (formulation.md). It lives on the half-wave
    strip (odd ny); an isotropic wall on an even ny is solved as the quarter wave, whose
    antisymmetry edge holds u, so it has no such mode and the same lowest n-wave mode."""
    g, bc = ae.Cylinder(2.0, 0.5), ae.BoundaryConditions("simply_supported")
    m = ae.Model(g, plate_laminate, bc, nx=6, ny=3, n=3, circumferential_model="symmetric_strip")
    f, phi = m.modes(3)
    assert f[0] < 1e-6 * f[1]
    assert m.native.w_fraction(phi[:, 0]) < 1e-6 < m.native.w_fraction(phi[:, 1])
    quarter = ae.Model(g, plate_laminate, bc, nx=6, ny=2, n=3, circumferential_model="symmetric_strip")
    fq, _ = quarter.modes(2)
    assert fq[0] > 1e-3 * fq[1]


def test_model_info(ss_plate: ae.Model) -> None:
    assert ss_plate.mesh_size == (8, 8)
    assert ss_plate.nodes == 81
    assert isinstance(ss_plate.geometry, ae.Plate)
    assert ss_plate.laminate.thickness == pytest.approx(0.01)
    assert "dofs" in repr(ss_plate)


def test_gil_is_released(ss_plate: ae.Model) -> None:
    """A Python thread keeps running while the core solves (py.detach around computations)."""
    import threading
    import time

    done = threading.Event()

    def work() -> None:
        for _ in range(3):
            ss_plate.flutter()
        done.set()

    t = threading.Thread(target=work)
    ticks = 0
    start = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - start
    # With the GIL held the loop could not run at all while the solve is in Rust.
    assert ticks > 0.1 * elapsed / 0.001
