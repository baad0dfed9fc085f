#!/usr/bin/env python3
"""Minima over n of the seed's fibre-angle studies (Figs. 8-11) on the default mesh and on
one refined by 1.5 in each direction (a ring: along the generator; a strip: also around),
each without the mesh check, and their relative change per fibre angle.

    python3 scripts/minima_refinement.py [CASE.toml ...]   # default: cases/fig0[89]*, fig1[01]*

Builds the release CLI, writes to out/minima_refinement/, prints one line per minimum and
the largest change per case.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "out" / "minima_refinement"
DEFAULT = sorted(ROOT.glob("cases/fig0[89]_*.toml")) + sorted(ROOT.glob("cases/fig1[01]_*.toml"))
RING = {"harmonic", "harmonic_standing", "harmonic_pair"}


def model_of(text: str) -> str:
    m = re.search(r'circumferential_model\s*=\s*"([a-z_]+)"', text)
    return m.group(1) if m else "harmonic"


def run(case: Path, mesh: str, tag: str) -> dict:
    out = OUT / f"{case.stem}_{tag}"
    out.mkdir(parents=True, exist_ok=True)
    toml = out / "case.toml"
    toml.write_text(case.read_text() + f"\n[mesh]\n{mesh}converge = false\n")
    subprocess.run(
        [str(ROOT / "target/release/sweep"), str(toml), "--out", str(out), "--threads", "2", "--quiet"],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return json.loads((out / "results.json").read_text())


def main() -> int:
    subprocess.run(["cargo", "build", "--release", "--bin", "sweep", "--quiet"], cwd=ROOT, check=True)
    cases = [Path(a) for a in sys.argv[1:]] or DEFAULT
    worst_all = 0.0
    for case in cases:
        ring = model_of(case.read_text()) in RING
        coarse = run(case, "", "default")
        # The default mesh of the case (its points' mesh without the check), 1.5 x finer.
        p0 = coarse["points"][0]
        nx, ny = math.ceil(1.5 * p0["mesh_nx"]), math.ceil(1.5 * p0["mesh_ny"])
        fine = f"nx = {nx}\n" if ring else f"nx = {nx}\nny = {ny}\n"
        refined = run(case, fine, "refined")
        worst = 0.0
        for a, b in zip(coarse["critical"], refined["critical"]):
            if a["quantity"] not in ("beta_cr", "beta_star_g") or a["minimum"] is None or b["minimum"] is None:
                continue
            d = abs(b["minimum"] - a["minimum"]) / abs(a["minimum"])
            worst = max(worst, d)
            print(
                f"{case.stem} theta {a.get('theta_deg')}: {a['quantity']} min {a['minimum']:.6g} at n = {a['value']}"
                f" -> {b['minimum']:.6g} at n = {b['value']} ({100 * d:.3f} %)"
            )
        print(f"{case.stem}: largest change of a minimum {100 * worst:.3f} % ({'ring' if ring else 'strip'})")
        worst_all = max(worst_all, worst)
    print(f"all: largest change {100 * worst_all:.3f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
