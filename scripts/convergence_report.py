#!/usr/bin/env python3
"""Convergence of the headline over every case that `bash scripts/run-cases.sh` left in
out/: per case, the points solved, those whose mesh was checked, those flagged
unconverged (`mode_count_converged` or `mesh_converged` false), those with warnings, and
for `minimize` sweeps the minima that did not converge. Prints a markdown table.

    python3 scripts/convergence_report.py [OUT_DIR]
"""
import json
import sys
from pathlib import Path

OUT = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "out"


def main() -> None:
    rows = []
    total = {"points": 0, "ok": 0, "checked": 0, "flagged": 0, "warned": 0}
    for f in sorted(OUT.glob("*/results.json")):
        d = json.loads(f.read_text())
        pts = d["points"]
        ok = [p for p in pts if p["status"] == "ok"]
        checked = [p for p in ok if p.get("mesh_converged") is not None]
        flagged = [p for p in ok if p.get("mode_count_converged") is False or p.get("mesh_converged") is False]
        warned = [p for p in ok if p.get("warnings")]
        crit = [c for c in d.get("critical") or [] if c.get("converged") is False]
        row = {"points": len(pts), "ok": len(ok), "checked": len(checked), "flagged": len(flagged), "warned": len(warned)}
        for k in total:
            total[k] += row[k]
        rows.append((f.parent.name, row, len(crit), len(d.get("critical") or [])))
    print("| case | points | ok | mesh checked | flagged unconverged | with warnings | unconverged minima |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r, c, n in rows:
        print(f"| {name} | {r['points']} | {r['ok']} | {r['checked']} | {r['flagged']} | {r['warned']} | {c} of {n} |")
    share = 100.0 * total["flagged"] / max(total["ok"], 1)
    print(
        f"| all | {total['points']} | {total['ok']} | {total['checked']} | {total['flagged']} ({share:.1f} %) "
        f"| {total['warned']} | |"
    )


if __name__ == "__main__":
    main()
