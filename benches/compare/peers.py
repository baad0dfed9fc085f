#!/usr/bin/env python3
"""aeroshell side by side with two open-source peers on three flutter cases.

Peers (PyPI): ``panels`` (Ritz plates/shells with Bardell functions, closed-form K, M and
the piston-theory matrix ``calc_kA``) and ``pyfe3d`` (Quad4 FSDT shell elements with
``update_KA_beta``). Neither ships a flutter *search*, only the matrices, so the same
search is put on top of each: the lowest natural modes, the modal reduction
Ω² + β Φᵀ KA Φ, a β march and bisection (to 1e-6) for the first coalescence of two of
the lowest 2/3 of the modes. aeroshell runs its own ``model.flutter()``, twice: the full
search (``aeroshell``: mode count raised until converged) and on a fixed basis of 30
modes like the peers (``aeroshell-30``: ``model.flutter(modes=30)``).

Cases (a = b = 10, h = 0.1, flow along x, μ = 0):
  (a) simply supported isotropic square plate, λ_cr = β a³/D = 512.6 (Dowell);
  (b) clamped isotropic square plate, λ_cr = 851.15;
  (c) clamped [(0/90)2]s boron-epoxy plate (E1 = 31e6, E2 = 2.7e6, G12 = 0.75e6, ν12 = 0.28,
      ρ = 0.192e-3), β* = β a³/(E2 h³) = 452.8 (aeroshell's converged value).

Each code is refined (mesh or Ritz terms) until its value is within 0.5 % of the reference
("equal accuracy"); the table gives value, error, DOFs and wall time of every refinement
tried and marks the first that is within 0.5 %.

The default path (issue 20, target 1), on case (b): ``panels`` at m = n = 12 with its
lowest 60 modes, against what a user runs with every default on (the default mesh with
its mesh check and the mode-count loop) on ``clamped_square_plate.toml`` (the same plate,
ρ = 2.588e-4 as in the Rust tests; λ does not depend on ρ with μ = 0):
``aeroshell.run_case(case)`` and the CLI ``target/release/sweep case --out DIR
--threads 2 --quiet`` (built first with ``cargo build --release --bin sweep``). Each is
timed ``--repeats`` times (default 5; ``panels``: build + search); the table gives the
median, λ_cr and λ_g with their errors against 851.15, whether aeroshell's answer is
certified (``mesh_converged`` and ``mode_count_converged``), the ratio
panels(12/60) / aeroshell and the load average. ``panels`` is run twice: with the common
search, which at m = n = 12 on 60 modes stops at a nearly double pair of higher Ritz
modes (25–26, λ ≈ 355), and with the search on the lowest 1/3 of the modes, which finds
the coalescence of modes 1–2. It follows the tables of a full run; ``--default-path``
runs it alone.

Usage:

    python benches/compare/peers.py                 # creates benches/compare/.venv-peers once
    python benches/compare/peers.py --no-venv       # use the current interpreter's packages
    python benches/compare/peers.py --default-path  # only the default-path timing (case b)

The script re-runs itself inside ``benches/compare/.venv-peers`` (``python -m venv`` +
``pip install panels pyfe3d`` once, this repository's aeroshell whenever its sources changed); if an install fails the
reason is printed and the peer is skipped.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
VENV = HERE / ".venv-peers"
TOL = 0.005  # "equal accuracy": within 0.5 % of the reference

# -- the three cases ---------------------------------------------------------------
A = 10.0
H = 0.1
E_ISO, NU_ISO, RHO_ISO = 10.0e6, 0.3, 2.5e-4
BORON = dict(e1=31.0e6, e2=2.7e6, g12=0.75e6, nu12=0.28, rho=0.192e-3)
STACK = [0.0, 90.0, 0.0, 90.0, 90.0, 0.0, 90.0, 0.0]
CASES = {
    "a": dict(title="(a) SS isotropic square plate", bc="ss", lam="iso", ref=512.6, quantity="lambda"),
    "b": dict(title="(b) clamped isotropic square plate", bc="clamped", lam="iso", ref=851.15, quantity="lambda"),
    "c": dict(title="(c) clamped [(0/90)2]s boron-epoxy", bc="clamped", lam="boron", ref=452.8, quantity="beta*"),
}


def d_iso() -> float:
    return E_ISO * H**3 / (12.0 * (1.0 - NU_ISO**2))


def nondim(case: dict, beta: float | None) -> float | None:
    """λ = β a³/D (isotropic) or β* = β a³/(E2 h³) (boron)."""
    if beta is None:
        return None
    if case["quantity"] == "lambda":
        return beta * A**3 / d_iso()
    return beta * A**3 / (BORON["e2"] * H**3)


# -- venv -----------------------------------------------------------------------------
def source_state() -> str:
    """The repository's commit and uncommitted changes (what the installed aeroshell must
    be built from); a fresh token when git cannot tell, so that it is reinstalled."""
    try:
        head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True, text=True, check=True)
        diff = subprocess.run(["git", "-C", str(REPO), "diff", "HEAD", "--", "crates", "python", "Cargo.toml", "Cargo.lock", "pyproject.toml"],
                              capture_output=True, text=True, check=True)
        return head.stdout.strip() + ":" + hashlib.sha256(diff.stdout.encode()).hexdigest()[:16]
    except Exception:  # noqa: BLE001
        return f"unknown-{time.time()}"


def ensure_venv() -> Path | None:
    """The venv's python: created and the peers installed once; this repository's
    aeroshell (re)installed whenever its sources differ from the build in the venv (a
    stale build would time old code)."""
    py = VENV / "bin" / "python"
    stamp = VENV / ".installed"
    built = VENV / ".aeroshell-source"
    state = source_state()
    try:
        if not py.exists():
            print(f"creating {VENV} ...", flush=True)
            subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        todo = []
        if not (built.exists() and built.read_text().strip() == state):
            todo.append(("aeroshell (this repository) + numpy/scipy", [str(REPO)]))
        if not stamp.exists():
            todo += [("panels", ["panels"]), ("pyfe3d", ["pyfe3d"])]
        for what, args in todo:
            print(f"pip install {what} ...", flush=True)
            r = subprocess.run([str(py), "-m", "pip", "install", "--quiet", *args], capture_output=True, text=True)
            if r.returncode != 0:
                tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
                print(f"  install of {what} FAILED: {' / '.join(tail)}", flush=True)
            elif what.startswith("aeroshell"):
                built.write_text(state + "\n")
        stamp.write_text("ok\n")
        return py
    except Exception as e:  # noqa: BLE001
        print(f"could not set up the venv ({e}); running with the current interpreter", flush=True)
        return None


# -- the common search on reduced modal matrices -----------------------------------------
def modal_search(omega2, kbar, tol: float = 1e-6, trusted_fraction: float = 2 / 3):
    """First β at which two of the lowest 2/3 (``trusted_fraction``) branches of
    eig(Ω² + β K̄) coalesce. March in steps of β_max/256 (β_max = 4 max ω²/‖K̄‖₂) and
    bisect. The sign of K̄ (flow direction) does not matter."""
    import numpy as np
    import scipy.linalg

    n = len(omega2)
    trusted = int(np.ceil(trusted_fraction * n))
    w2t = omega2[trusted - 1]
    a0 = np.diag(omega2)

    def complex_low(beta):
        lam = scipy.linalg.eigvals(a0 + beta * kbar, check_finite=False)
        scale = np.max(np.abs(lam))
        return bool(np.any((np.abs(lam.imag) > 1e-7 * scale) & (lam.real <= 1.05 * w2t)))

    beta_max = 4.0 * float(np.max(omega2)) / float(np.linalg.norm(kbar, 2))
    lo, steps = 0.0, 256
    for i in range(1, steps + 1):
        hi = beta_max * i / steps
        if complex_low(hi):
            break
        lo = hi
    else:
        return None
    while hi - lo > tol * hi:
        mid = 0.5 * (lo + hi)
        if complex_low(mid):
            hi = mid
        else:
            lo = mid
    return hi


def lowest_modes(k, m, count):
    """(ω², Φ M-orthonormal) of the `count` lowest modes: dense up to 800 DOFs."""
    import numpy as np
    import scipy.linalg
    import scipy.sparse
    import scipy.sparse.linalg

    n = k.shape[0]
    if n <= 800:
        kd = k.toarray() if scipy.sparse.issparse(k) else np.asarray(k)
        md = m.toarray() if scipy.sparse.issparse(m) else np.asarray(m)
        kd, md = 0.5 * (kd + kd.T), 0.5 * (md + md.T)
        w2, phi = scipy.linalg.eigh(kd, md, subset_by_index=[0, min(count, n) - 1])
    else:
        k, m = k.tocsc(), m.tocsc()
        dk, dm = k.diagonal(), m.diagonal()
        sigma = -1e-6 * float(np.max(dk[dm > 0] / dm[dm > 0]))
        w2, phi = scipy.sparse.linalg.eigsh(k, k=count, M=m, sigma=sigma, which="LM")
        order = np.argsort(w2)
        w2, phi = w2[order], phi[:, order]
    return w2, phi


# -- aeroshell -------------------------------------------------------------------------
def run_aeroshell(case: dict, levels, modes: int | None = None):
    """aeroshell's ``model.flutter()``: with ``modes=None`` the full search (mode count
    raised until three counts agree within 0.1 %); with ``modes=30`` one fixed basis, the
    same work as the peers' search."""
    import aeroshell as ae

    if case["lam"] == "iso":
        lam = ae.Laminate.single(ae.Material.isotropic(E_ISO, NU_ISO, RHO_ISO), thickness=H)
    else:
        lam = ae.Laminate.from_layup(ae.Material(**BORON), "[(0/90)2]s", thickness=H)
    bc = ae.BoundaryConditions("simply_supported" if case["bc"] == "ss" else "clamped")
    for n in levels:
        t = time.perf_counter()
        model = ae.Model(ae.Plate(A, A), lam, bc, nx=n, ny=n)
        r = model.flutter(modes=modes)
        dt = time.perf_counter() - t
        value = r.lambda_cr if case["quantity"] == "lambda" else r.beta_star_cr
        # aeroshell's λ uses D of the first ply's material, = the isotropic D here.
        yield f"{n}x{n} mesh", model.dofs, value, dt


# -- panels ----------------------------------------------------------------------------
def panels_reduced(case: dict, mn: int, nmodes: int):
    """``panels``' Ritz plate with m = n = ``mn`` terms: (DOFs, ω² and K̄ = Φᵀ KA Φ of
    its lowest ``nmodes`` modes)."""
    import numpy as np
    from panels.shell import Shell

    if case["lam"] == "iso":
        g = E_ISO / (2 * (1 + NU_ISO))
        laminaprop, stack, plyt, rho = (E_ISO, E_ISO, NU_ISO, g, g, g), [0.0], H, RHO_ISO
    else:
        b = BORON
        laminaprop = (b["e1"], b["e2"], b["nu12"], b["g12"], b["g12"], b["g12"])
        stack, plyt, rho = STACK, H / len(STACK), b["rho"]
    s = Shell(a=A, b=A, m=mn, n=mn, stack=stack, plyt=plyt, laminaprop=laminaprop, rho=rho, model="plate_clpt_donnell")
    # u, v, w values removed on every edge (the default); clamped also removes w's slope.
    slope = 0 if case["bc"] == "clamped" else 1
    for e in ("x1", "x2", "y1", "y2"):
        setattr(s, f"{e}w", 0)
        setattr(s, f"{e}wr", slope)
    s.beta = 1.0
    s.flow = "x"
    kc = s.calc_kC(silent=True)
    km = s.calc_kM(silent=True)
    ka = s.calc_kA(silent=True)
    kc, km, ka = kc.tocsr(), km.tocsr(), ka.tocsr()
    # Null rows (removed terms) out.
    keep = np.flatnonzero(np.abs(kc).sum(axis=1).A1 > 0)
    kc, km, ka = kc[keep][:, keep], km[keep][:, keep], ka[keep][:, keep]
    w2, phi = lowest_modes(kc, km, min(nmodes, len(keep)))
    kbar = phi.T @ (ka @ phi)
    return len(keep), w2, kbar


def run_panels(case: dict, levels, nmodes: int = 30, trusted_fraction: float = 2 / 3):
    for mn in levels:
        t = time.perf_counter()
        dofs, w2, kbar = panels_reduced(case, mn, nmodes)
        beta = modal_search(w2, kbar, trusted_fraction=trusted_fraction)
        dt = time.perf_counter() - t
        yield f"m=n={mn}", dofs, nondim(case, beta), dt


def coalescing_pair(omega2, kbar, beta: float):
    """The two modes (1-based) that dominate the complex eigenvector just past ``beta``,
    with their ω* = ω a² √(ρh/D) (isotropic case b): which pair the search stopped at."""
    import numpy as np
    import scipy.linalg

    lam, vec = scipy.linalg.eig(np.diag(omega2) + beta * (1 + 1e-5) * kbar)
    cplx = np.flatnonzero(np.abs(lam.imag) > 1e-7 * np.max(np.abs(lam)))
    if len(cplx) == 0:
        return None
    j = cplx[np.argmin(lam[cplx].real)]
    top = sorted(int(i) for i in np.argsort(np.abs(vec[:, j]))[::-1][:2])
    scale = A**2 * np.sqrt(RHO_ISO * H / d_iso())
    return [(i + 1, float(np.sqrt(omega2[i]) * scale)) for i in top]


# -- pyfe3d ----------------------------------------------------------------------------
def run_pyfe3d(case: dict, levels, nmodes: int = 30):
    import numpy as np
    from scipy.sparse import coo_matrix
    from pyfe3d import DOF, DOUBLE, INT, Quad4, Quad4Data, Quad4Probe
    from pyfe3d.shellprop_utils import isotropic_plate, laminated_plate

    if case["lam"] == "iso":
        prop = isotropic_plate(thickness=H, E=E_ISO, nu=NU_ISO, rho=RHO_ISO)
    else:
        b = BORON
        laminaprop = (b["e1"], b["e2"], b["nu12"], b["g12"], b["g12"], b["g12"])
        prop = laminated_plate(stack=STACK, plyt=H / len(STACK), laminaprop=laminaprop, rho=b["rho"])
    data, probe = Quad4Data(), Quad4Probe()
    for ne in levels:
        t = time.perf_counter()
        nx = ny = ne + 1
        xs, ys = np.linspace(0, A, nx), np.linspace(0, A, ny)
        xm, ym = np.meshgrid(xs, ys)
        nc = np.vstack((xm.T.flatten(), ym.T.flatten(), np.zeros(nx * ny))).T
        x, y = nc[:, 0], nc[:, 1]
        ncf = nc.flatten()
        nids = np.arange(nx * ny).reshape(nx, ny)
        n1s, n2s = nids[:-1, :-1].flatten(), nids[1:, :-1].flatten()
        n3s, n4s = nids[1:, 1:].flatten(), nids[:-1, 1:].flatten()
        nel = len(n1s)
        kr = np.zeros(data.KC0_SPARSE_SIZE * nel, dtype=INT)
        kc_ = np.zeros_like(kr)
        kv = np.zeros(data.KC0_SPARSE_SIZE * nel, dtype=DOUBLE)
        mr = np.zeros(data.M_SPARSE_SIZE * nel, dtype=INT)
        mc = np.zeros_like(mr)
        mv = np.zeros(data.M_SPARSE_SIZE * nel, dtype=DOUBLE)
        ar = np.zeros(data.KA_BETA_SPARSE_SIZE * nel, dtype=INT)
        ac = np.zeros_like(ar)
        av = np.zeros(data.KA_BETA_SPARSE_SIZE * nel, dtype=DOUBLE)
        for i, (n1, n2, n3, n4) in enumerate(zip(n1s, n2s, n3s, n4s)):
            q = Quad4(probe)
            q.n1, q.n2, q.n3, q.n4 = n1, n2, n3, n4
            q.c1, q.c2, q.c3, q.c4 = DOF * n1, DOF * n2, DOF * n3, DOF * n4
            q.init_k_KC0 = i * data.KC0_SPARSE_SIZE
            q.init_k_M = i * data.M_SPARSE_SIZE
            q.init_k_KA_beta = i * data.KA_BETA_SPARSE_SIZE
            q.update_rotation_matrix(ncf)
            q.update_probe_xe(ncf)
            q.update_KC0(kr, kc_, kv, prop)
            q.update_M(mr, mc, mv, prop)
            q.update_KA_beta(ar, ac, av)
        n = DOF * nx * ny
        k = coo_matrix((kv, (kr, kc_)), shape=(n, n)).tocsc()
        m = coo_matrix((mv, (mr, mc)), shape=(n, n)).tocsc()
        ka = coo_matrix((av, (ar, ac)), shape=(n, n)).tocsc()
        fixed = np.zeros(n, dtype=bool)
        xe = np.isclose(x, 0) | np.isclose(x, A)
        ye = np.isclose(y, 0) | np.isclose(y, A)
        edge = xe | ye
        for d in (0, 1, 2):  # u, v, w
            fixed[d::DOF][edge] = True
        if case["bc"] == "clamped":
            fixed[3::DOF][edge] = True
            fixed[4::DOF][edge] = True
        else:  # "hard" simple support: the rotation about the edge's normal is free,
            # the one that is the tangential slope of w (w = 0 along the edge) is not.
            fixed[3::DOF][xe] = True  # r_x ~ w,y on x = const edges
            fixed[4::DOF][ye] = True  # r_y ~ w,x on y = const edges
        fixed[5::DOF] = True  # drilling: irrelevant for a flat plate
        free = ~fixed
        kuu, muu, kauu = k[free][:, free], m[free][:, free], ka[free][:, free]
        w2, phi = lowest_modes(kuu, muu, nmodes)
        kbar = phi.T @ (kauu @ phi)
        beta = modal_search(w2, kbar)
        dt = time.perf_counter() - t
        yield f"{ne}x{ne} Quad4", int(free.sum()), nondim(case, beta), dt


# -- the default path: panels 12/60 against run_case and the sweep CLI --------------------
PLATE_CASE = HERE / "clamped_square_plate.toml"  # case (b) as a case file, every default on
SWEEP_BIN = REPO / "target" / "release" / "sweep"


def load() -> str:
    try:
        return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover - not on every platform
        return "load average ?"


def build_sweep() -> str | None:
    """``cargo build --release --bin sweep`` (a no-op when up to date): None when the
    binary is current, else the reason (a binary left from an earlier build is then used)."""
    try:
        r = subprocess.run(["cargo", "build", "--release", "--bin", "sweep"], cwd=REPO, capture_output=True, text=True)
    except OSError as e:
        return f"cargo not run ({e})"
    if r.returncode != 0:
        tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
        return "cargo build failed: " + " / ".join(tail)
    return None


def certified(point: dict) -> bool:
    return point.get("mesh_converged") is True and point.get("mode_count_converged") is True


def time_panels_12_60(repeats: int, trusted_fraction: float = 2 / 3):
    """``panels`` at m = n = 12 with 60 modes on case (b): (times, DOFs, λ_cr)."""
    case = CASES["b"]
    times, dofs, value = [], None, None
    for _ in range(repeats):
        for _label, dofs, value, dt in run_panels(case, [12], nmodes=60, trusted_fraction=trusted_fraction):
            times.append(dt)
    return times, dofs, value


def time_run_case(repeats: int):
    """``aeroshell.run_case(case file)``, every default (threads=1): (times, point)."""
    import aeroshell as ae

    times, point = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        r = ae.run_case(str(PLATE_CASE))
        times.append(time.perf_counter() - t)
        point = r.points[0]
    return times, point


def time_sweep_cli(repeats: int, threads: int = 2):
    """``sweep CASE --out DIR --threads 2 --quiet``, a fresh DIR each run (process start,
    results.json and the default SVG plots included): (times, point)."""
    times, point = [], None
    for _ in range(repeats):
        out = Path(tempfile.mkdtemp(prefix="peers-sweep-"))
        try:
            cmd = [str(SWEEP_BIN), str(PLATE_CASE), "--out", str(out), "--threads", str(threads), "--quiet"]
            t = time.perf_counter()
            r = subprocess.run(cmd, capture_output=True, text=True)
            dt = time.perf_counter() - t
            if r.returncode != 0:
                tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
                raise RuntimeError(f"sweep exited {r.returncode}: {' / '.join(tail)}")
            times.append(dt)
            point = json.loads((out / "results.json").read_text())["points"][0]
        finally:
            shutil.rmtree(out, ignore_errors=True)
    return times, point


def default_path(repeats: int, available: dict) -> None:
    """The table of issue 20, target 1 (see the module's docstring). ``panels`` is timed
    with the common search (first coalescence among the lowest 2/3 = 40 of the 60 modes)
    and, because at m = n = 12 that one stops at a nearly double pair of higher modes of
    the Ritz basis (modes 25–26, ω* ≈ 469; the pair is split at m = n = 10 and 14 and lies
    outside the 20 trusted modes of a 30-mode basis), also with the search restricted to
    the lowest 1/3 = 20 modes, which finds the coalescence of modes 1–2."""
    ref = CASES["b"]["ref"]
    print(f"\nDefault path, {CASES['b']['title']}: reference λ_cr = {ref}; wall time = median of {repeats} runs")
    print(f"before: {load()}", flush=True)

    def err(v):
        return "—" if v is None else f"{100 * (v - ref) / ref:+.3f} %"

    def val(v):
        return "—" if v is None else f"{v:.2f}"

    def fail(e):
        return f"failed: {type(e).__name__}: {e}"

    rows = []  # dicts: code, path, dofs, lam, lam_g, cert, times, note
    peers_t = {}  # panels' medians, by the search
    if available.get("panels") is None:
        for frac, what in ((2 / 3, "common search, lowest 2/3 = 40"), (1 / 3, "search on the lowest 1/3 = 20")):
            path = f"m=n=12, lowest 60 modes, {what} (build + search)"
            try:
                times, dofs, lam = time_panels_12_60(repeats, frac)
                note = ""
                try:  # untimed: which pair the search stopped at
                    _, w2, kbar = panels_reduced(CASES["b"], 12, 60)
                    beta = None if lam is None else lam * d_iso() / A**3
                    pair = None if beta is None else coalescing_pair(w2, kbar, beta)
                    if pair:
                        note = "modes " + " & ".join(f"{i} (ω* {w:.2f})" for i, w in pair)
                except Exception as e:  # noqa: BLE001
                    note = f"pair not found: {type(e).__name__}: {e}"
                peers_t[frac] = statistics.median(times)
                rows.append(dict(code="panels", path=path, dofs=dofs, lam=lam, lam_g=None, cert="—", times=times, note=note))
            except Exception as e:  # noqa: BLE001
                rows.append(dict(code="panels", path=path, note=fail(e)))
    else:
        rows.append(dict(code="panels", path="m=n=12, 60 modes", note=f"cannot run: {available['panels']}"))

    def aeroshell_row(path, pt, times):
        dofs = f"{pt.get('dofs')} ({pt.get('mesh_nx')}x{pt.get('mesh_ny')}, {pt.get('modes_used')} modes)"
        return dict(code="aeroshell", path=path, dofs=dofs, lam=pt.get("lambda_cr"), lam_g=pt.get("lambda_g"),
                    cert="yes" if certified(pt) else "NO", times=times, note=f"status {pt.get('status')}")

    path = f"run_case({PLATE_CASE.name}), threads=1 (its default)"
    if available.get("aeroshell") is None:
        try:
            times, pt = time_run_case(repeats)
            rows.append(aeroshell_row(path, pt, times))
        except Exception as e:  # noqa: BLE001
            rows.append(dict(code="aeroshell", path=path, note=fail(e)))
    else:
        rows.append(dict(code="aeroshell", path=path, note=f"cannot run: {available['aeroshell']}"))
    why = build_sweep()
    if why is not None:
        print(f"note: {why}; {'using the existing ' + str(SWEEP_BIN) if SWEEP_BIN.exists() else 'no sweep binary'}")
    path = f"sweep {PLATE_CASE.name} --out DIR --threads 2 --quiet"
    if SWEEP_BIN.exists():
        try:
            times, pt = time_sweep_cli(repeats)
            rows.append(aeroshell_row(path, pt, times))
        except Exception as e:  # noqa: BLE001
            rows.append(dict(code="aeroshell", path=path, note=fail(e)))
    else:
        rows.append(dict(code="aeroshell", path=path, note=f"cannot run: {SWEEP_BIN} missing"))
    print(f"after: {load()}")
    print("| code | path | DOFs | λ_cr | error | λ_g | error | certified | wall s (median) | runs s | |")
    print("|---|---|---|---:|---:|---:|---:|---|---:|---|---|")
    for r in rows:
        if "times" not in r:
            print(f"| {r['code']} | {r['path']} | | | | | | | | | {r['note']} |")
            continue
        runs = " ".join(f"{t:.3f}" for t in r["times"])
        print(f"| {r['code']} | {r['path']} | {r['dofs']} | {val(r['lam'])} | {err(r['lam'])} | {val(r['lam_g'])} | "
              f"{err(r['lam_g'])} | {r['cert']} | {statistics.median(r['times']):.3f} | {runs} | {r['note']} |")
    print("\npanels(12/60) wall time ÷ aeroshell wall time (> 1: aeroshell faster; issue 20, target 1, asks ≥ 4×,"
          " within 0.5 % and certified):")
    print("| aeroshell path | ÷ panels, common search | ÷ panels, lowest-1/3 search |")
    print("|---|---:|---:|")
    for r in rows:
        if r["code"] != "aeroshell" or "times" not in r:
            continue
        med = statistics.median(r["times"])
        cols = ["—" if frac not in peers_t else f"{peers_t[frac] / med:.2f}×" for frac in (2 / 3, 1 / 3)]
        print(f"| {r['path']} | {cols[0]} | {cols[1]} |")


# -- driver ----------------------------------------------------------------------------
def guarded(run, case, levels):
    """Runs each refinement on its own so that one failure (reported as a string value)
    does not end the others."""
    for level in levels:
        t = time.perf_counter()
        try:
            yield from run(case, [level])
        except Exception as e:  # noqa: BLE001
            yield f"level {level}", "—", f"{type(e).__name__}: {e}", time.perf_counter() - t



LEVELS = {
    "aeroshell": [2, 3, 4, 6, 8],
    "aeroshell-30": [2, 3, 4, 6, 8],
    "panels": [6, 8, 10, 12, 15],
    "pyfe3d": [10, 20, 30, 40, 60],
}
RUNNERS = {
    "aeroshell": run_aeroshell,
    "aeroshell-30": lambda case, levels: run_aeroshell(case, levels, modes=30),
    "panels": run_panels,
    "pyfe3d": run_pyfe3d,
}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--no-venv", action="store_true", help="use the current interpreter")
    p.add_argument("--cases", default="abc")
    p.add_argument("--budget", type=float, default=90.0, help="seconds per code and case before giving up refining")
    p.add_argument("--default-path", action="store_true",
                   help="only the default-path timing on case (b): panels m=n=12/60 modes vs aeroshell.run_case and the sweep CLI")
    p.add_argument("--repeats", type=int, default=5, help="runs per timing of the default path (the median is reported)")
    a = p.parse_args()
    if not a.no_venv and os.environ.get("AEROSHELL_PEERS_INNER") != "1":
        py = ensure_venv()
        if py is not None:
            env = dict(os.environ, AEROSHELL_PEERS_INNER="1")
            env.setdefault("OMP_NUM_THREADS", "1")
            env.setdefault("OPENBLAS_NUM_THREADS", "1")
            return subprocess.run([str(py), __file__, *sys.argv[1:]], env=env).returncode
    available = {}
    for name in RUNNERS:
        try:
            __import__("aeroshell" if name.startswith("aeroshell") else name)
            available[name] = None
        except Exception as e:  # noqa: BLE001
            available[name] = f"not importable: {type(e).__name__}: {e}"
    import platform

    print(f"python {platform.python_version()}, {os.cpu_count()} CPUs, BLAS threads {os.environ.get('OPENBLAS_NUM_THREADS', '?')}")
    for name in RUNNERS:
        if available[name] is None:
            mod = __import__("aeroshell" if name.startswith("aeroshell") else name)
            print(f"  {name} {getattr(mod, '__version__', '?')}")
        else:
            print(f"  {name}: {available[name]}")
    if a.default_path:
        default_path(a.repeats, available)
        return 0
    summary = []
    for key in a.cases:
        case = CASES[key]
        q = "λ_cr" if case["quantity"] == "lambda" else "β*_cr"
        print(f"\n{case['title']}: reference {q} = {case['ref']}")
        print(f"| code | discretisation | DOFs | {q} | error | wall s | |")
        print("|---|---|---:|---:|---:|---:|---|")
        for name, run in RUNNERS.items():
            if available[name] is not None:
                print(f"| {name} | — | — | — | — | — | cannot run: {available[name]} |")
                summary.append((key, name, None))
                continue
            hit, spent = None, 0.0
            try:
                for label, dofs, value, dt in guarded(run, case, LEVELS[name]):
                    spent += dt
                    if isinstance(value, str):  # this refinement failed; try the next
                        print(f"| {name} | {label} | {dofs} | — | — | {dt:.3f} | failed: {value} |", flush=True)
                        continue
                    err = None if value is None else (value - case["ref"]) / case["ref"]
                    ok = err is not None and abs(err) <= TOL
                    mark = "≤ 0.5 %" if ok and hit is None else ""
                    vs = "none" if value is None else f"{value:.2f}"
                    es = "—" if err is None else f"{100 * err:+.2f} %"
                    print(f"| {name} | {label} | {dofs} | {vs} | {es} | {dt:.3f} | {mark} |", flush=True)
                    if ok and hit is None:
                        hit = (label, dofs, value, dt)
                        break
                    if spent > a.budget:
                        print(f"| {name} | … | | | | | stopped refining after {spent:.0f} s |")
                        break
            except Exception as e:  # noqa: BLE001
                print(f"| {name} | — | — | — | — | — | failed: {type(e).__name__}: {e} |")
            summary.append((key, name, hit))
    print("\nAt equal accuracy (first discretisation within 0.5 % of the reference):")
    print("| case | code | discretisation | DOFs | value | wall s |")
    print("|---|---|---|---:|---:|---:|")
    for key, name, hit in summary:
        if hit is None:
            print(f"| {key} | {name} | not reached | | | |")
        else:
            label, dofs, value, dt = hit
            print(f"| {key} | {name} | {label} | {dofs} | {value:.2f} | {dt:.3f} |")
    if "b" in a.cases:
        default_path(a.repeats, available)
    return 0


if __name__ == "__main__":
    sys.exit(main())
