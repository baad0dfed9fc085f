"""Flutter boundaries (core `flutter`): the literature's plate values and the result object."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import LAMBDA_SCALE, OMEGA_SCALE

import aeroshell as ae


@pytest.fixture(scope="module")
def ss_result(ss_plate: ae.Model) -> ae.FlutterResult:
    return ss_plate.flutter()


def test_ss_plate_dowell(ss_result: ae.FlutterResult) -> None:
    """Simply supported isotropic square plate: λ_cr = 512.6, ω a²√(ρh/D) = 43.0."""
    assert ss_result.beta_cr is not None and ss_result.omega_cr is not None
    lam = ss_result.beta_cr * LAMBDA_SCALE
    assert lam == pytest.approx(512.6, rel=3e-3)
    assert ss_result.lambda_cr == pytest.approx(lam, rel=1e-12)
    assert ss_result.omega_cr * OMEGA_SCALE == pytest.approx(43.0, rel=1e-2)
    assert ss_result.coalescing_modes == (1, 2)


def test_clamped_plate(clamped_plate: ae.Model) -> None:
    r = clamped_plate.flutter()
    assert r.beta_cr is not None
    assert r.beta_cr * LAMBDA_SCALE == pytest.approx(850.0, rel=5e-3)


def test_result_contents(ss_result: ae.FlutterResult, ss_plate: ae.Model) -> None:
    r = ss_result
    assert r.has_flutter
    # converged: three counts agreed to the core's tolerance (1e-3), and the last count, of
    # at least twice their modes (at most 120), verified the agreement
    assert r.converged
    last, a, b, c = (s.beta_g for s in r.history[-1:-5:-1])
    assert last is not None and a is not None and b is not None and c is not None
    assert max(abs(a - b), abs(a - c)) <= 1e-3 * abs(a)
    assert abs(last - a) <= 1e-3 * abs(last)
    assert r.history[-1].modes >= min(2 * r.history[-2].modes, 120)
    assert r.coalescences and r.coalescences[0].beta_onset == r.beta_cr
    assert r.coalescences[0].modes == r.coalescing_modes
    assert r.beta_g is not None and r.beta_g > r.beta_cr  # type: ignore[operator]
    assert r.structural_damping_g == 0.01 and r.undamped_beta_cr == r.beta_cr
    assert r.humps == () and r.warnings == ()
    assert r.damped is None
    assert r.modes_used == len(r.frequencies)
    assert np.all(np.diff(r.frequencies) >= -1e-9 * r.frequencies[-1])  # ascending; (2,1) and (1,2) are a pair
    branches, samples = r.loci.frequency.shape
    assert branches == r.modes_used and samples == len(r.loci.beta) > 2
    assert r.loci.growth.shape == r.loci.frequency.shape == r.loci.damping.shape
    assert r.mode is not None and r.mode.shape == (ss_plate.dofs,)
    assert np.abs(r.mode).max() == pytest.approx(1.0)
    assert r.history and r.history[-1].modes == r.modes_used
    assert r.beta_max > r.beta_cr  # type: ignore[operator]
    assert r.max_residual <= 1e-5  # the core's residual tolerance (EigenOptions default)
    with pytest.raises(ValueError):
        r.frequencies[0] = 0.0  # read-only


def test_square_plate_flow_angle_symmetry(ss_plate: ae.Model, ss_result: ae.FlutterResult) -> None:
    r90 = ss_plate.flutter(flow_angle_deg=90.0)
    assert r90.beta_cr == pytest.approx(ss_result.beta_cr, rel=1e-5)


def test_fixed_modes_and_beta_max(ss_plate: ae.Model, ss_result: ae.FlutterResult) -> None:
    first = ss_result.history[0]
    r = ss_plate.flutter(modes=first.modes)
    assert r.modes_used == first.modes and r.converged and [s.modes for s in r.history] == [first.modes]
    assert r.beta_cr == pytest.approx(first.beta_cr, rel=1e-6)
    assert r.beta_g == pytest.approx(first.beta_g, rel=1e-6)
    none = ss_plate.flutter(beta_max=0.5 * ss_result.beta_cr)  # type: ignore[operator]
    assert none.beta_cr is None and not none.has_flutter and none.mode is None


def test_search_extension(ss_plate: ae.Model, ss_result: ae.FlutterResult) -> None:
    """The default search ends at β_g; ``extend_past_boundary`` goes on."""
    beta_g = ss_result.beta_g
    assert beta_g is not None
    assert ss_result.beta_searched >= beta_g
    assert all(c.beta_onset <= ss_result.beta_searched for c in ss_result.coalescences)
    past = ss_plate.flutter(extend_past_boundary=1.5)
    assert past.beta_cr == ss_result.beta_cr and past.beta_g == beta_g
    assert past.beta_searched == pytest.approx(min(1.5 * beta_g, past.beta_max), rel=1e-12)
    assert len(past.loci.beta) > len(ss_result.loci.beta)
    with pytest.raises(ValueError, match="extend_past_boundary"):
        ss_plate.flutter(extend_past_boundary=0.5)


def test_structural_damping_g(ss_plate: ae.Model, ss_result: ae.FlutterResult) -> None:
    """β_g grows with g (the required damping g = |Im λ| / Re λ of the coalesced pair rises
    from 0 at the onset), the onset β_cr stays; g = 0 gives β_g = β_cr; a negative g is
    refused naming the key."""
    r = ss_result
    assert r.beta_g is not None and r.beta_cr is not None
    zero = ss_plate.flutter(structural_damping_g=0.0)
    assert zero.beta_g == zero.beta_cr == pytest.approx(r.beta_cr, rel=1e-6)
    more = ss_plate.flutter(structural_damping_g=0.03)
    assert more.beta_cr == pytest.approx(r.beta_cr, rel=1e-6)
    assert more.beta_g is not None and more.beta_g > r.beta_g
    assert more.structural_damping_g == 0.03
    with pytest.raises(ValueError, match="flutter.structural_damping_g"):
        ss_plate.flutter(structural_damping_g=-0.01)


def test_damping_raises_the_boundary(ss_plate: ae.Model, ss_result: ae.FlutterResult) -> None:
    r = ss_plate.flutter(mu=1e-3 * ss_plate.dofs, damping_ratio=0.0)
    assert r.damped is not None and r.damped.beta is not None
    assert r.damped.beta >= ss_result.beta_cr * 0.999  # type: ignore[operator]
    # With damping the headline is the damped boundary (g defaults to 0).
    assert r.beta_cr == r.damped.beta and r.structural_damping_g == 0.0
    assert r.undamped_beta_cr == pytest.approx(ss_result.beta_cr, rel=1e-6)
    z = ss_plate.flutter(damping_ratio=0.02)
    assert z.damped is not None and z.damped.beta is not None
    mv = ss_plate.flutter(mach=2.0, velocity=600.0)
    assert mv.damped is not None and mv.damped.mu is not None


def test_curvature_correction_needs_mach(plate_laminate: ae.Laminate) -> None:
    panel = ae.Model(ae.CylindricalPanel(1.0, 1.0, 5.0), plate_laminate, ae.BoundaryConditions("simply_supported"), nx=6, ny=6)
    plain = panel.flutter()
    corr = panel.flutter(mach=2.0, curvature_correction=True)
    assert plain.beta_cr is not None and corr.beta_cr is not None
    assert corr.beta_cr != pytest.approx(plain.beta_cr, rel=1e-9)
    with pytest.raises(ae.InputError, match="aero.mach"):
        panel.flutter(curvature_correction=True)


def test_wide_plate_loop_goes_past_120_modes() -> None:
    """A wide SS [0] graphite–epoxy plate in flow across its short side (10 × 30): the
    loop goes on past 120 modes to converge, within 1e-3 of the Navier–Galerkin value
    578.909 (the Rust test `flutter::wide_orthotropic_plates_converge_against_navier`)."""
    mat = ae.Material(e1=20.0e6, e2=1.4e6, g12=0.8e6, nu12=0.3, rho=0.148e-3)
    model = ae.Model(ae.Plate(10.0, 30.0), ae.Laminate.single(mat, 0.1), ae.BoundaryConditions("simply_supported"))
    r = model.flutter()
    assert r.converged and r.modes_used > 120
    assert r.beta_cr == pytest.approx(578.909, rel=1e-3)
    assert [s.modes for s in r.history][-3:] == [120, 180, 270]


def test_hump_below_g_is_listed_not_counted() -> None:
    """The clamped [0] plate of the seed's Fig. 1 (E1/E2 = 5): modes 3–4 coalesce weakly
    at β ≈ 103.6 and split again near 132 (a hump, peak g below 0.01), before the strong
    modes 1–3 onset near 287.6 (the Rust tests `flutter::hump_inside_one_step_is_found` and
    `flutter::march_agrees_with_a_uniform_scan`). At g = 0 the hump is the boundary."""
    mat = ae.Material(e1=5.0e6, e2=1.0e6, g12=0.35e6, nu12=0.3, rho=0.15e-3)
    bc = ae.BoundaryConditions("clamped")
    model = ae.Model(ae.Plate(10.0, 10.0), ae.Laminate.single(mat, 0.1), bc, nx=8, ny=8)
    res = model.flutter()
    assert res.coalescing_modes == (1, 3)
    assert res.beta_cr == pytest.approx(287.58, rel=1e-3)
    hump = res.humps[0]
    assert hump.modes == (3, 4) and hump.beta_onset == pytest.approx(103.59, rel=1e-3)
    assert hump.beta_end is not None and hump.beta_end == pytest.approx(132.04, rel=1e-3)
    assert 0.0 < hump.peak_g < 0.01
    zero = model.flutter(structural_damping_g=0.0)
    assert zero.coalescing_modes == (3, 4)
    assert zero.beta_cr == pytest.approx(103.59, rel=1e-3) and zero.beta_g == zero.beta_cr


def test_trailing_edge_clamped_panel_reports_static_divergence() -> None:
    """A panel clamped at its trailing edge x = a, free elsewhere (ν = 0: exact cylindrical
    bending) diverges at the beam value λ = β a³/D = 6.3297 (root of Σ (−λ)ᵏ/(3k)!, the
    Rust test `flutter::trailing_edge_clamped_panel_diverges_at_the_beam_value`); clamped
    at the leading edge it flutters and never diverges."""
    mat = ae.Material.isotropic(1.0e7, 0.0, 2.5e-4)
    lam = ae.Laminate.single(mat, 0.01)
    plate = ae.Plate(1.0, 1.0)
    res = ae.Model(plate, lam, ae.BoundaryConditions("free", x1="clamped")).flutter()
    assert res.divergence is not None and res.divergence.mode == 1
    assert res.lambda_div == pytest.approx(6.329703, rel=1e-4)
    res = ae.Model(plate, lam, ae.BoundaryConditions("free", x0="clamped")).flutter()
    assert res.divergence is None and res.lambda_div is None and res.has_flutter


def test_reprs_are_one_screen(ss_result: ae.FlutterResult) -> None:
    """``print(result)`` gives the headline values, not the arrays; the data stays in the
    attributes, ``to_dict()`` and ``to_pandas()``."""
    text = repr(ss_result)
    assert "\n" not in text and len(text) < 400, text
    assert "beta_g=" in text and "coalescing_modes=(1, 2)" in text
    assert repr(ss_result.loci).startswith("Loci(branches=")
    d = ss_result.to_dict()
    assert d["beta_g"] == ss_result.beta_g and isinstance(d["frequencies"], list)
    pd = pytest.importorskip("pandas")
    table = ss_result.to_pandas()
    assert isinstance(table, pd.DataFrame) and len(table) == len(ss_result.coalescences)


def test_defaults_come_from_the_core(ss_result: ae.FlutterResult) -> None:
    """The Python signature's defaults are the core's (read from Rust at import), and the
    native signature states the same (``stubtest`` holds the stub to it)."""
    import inspect

    from aeroshell import _native

    d = _native.flutter_defaults()
    py = inspect.signature(ae.Model.flutter).parameters
    assert py["extend_past_boundary"].default == d["extend_past_boundary"]
    native = inspect.signature(_native.Model.flutter).parameters
    assert native["extend_past_boundary"].default == d["extend_past_boundary"]
    assert ss_result.structural_damping_g == d["structural_damping_g"]
    assert d["min_modes"] <= d["max_modes"] and 0 < d["mesh_tolerance"] < 0.1
