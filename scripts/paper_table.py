#!/usr/bin/env python3
"""Sets the seed paper's numbers beside aeroshell's, from the results that
`bash scripts/run-cases.sh` leaves in out/. Prints the README's "Reproducing the paper"
table (markdown). The seed's values are copied from its tables and text."""
import json
import sys
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "out"


def points(case):
    return json.loads((OUT / case / "results.json").read_text())["points"]


def critical(case):
    return json.loads((OUT / case / "results.json").read_text()).get("critical", [])


def fmt(x, d=1):
    return "—" if x is None else f"{x:.{d}f}"


def gap(ours, seed):
    if ours is None or seed is None:
        return "—"
    return f"{100.0 * (ours - seed) / seed:+.1f} %"


rows = []


def row(item, quantity, seed, ours, case, d=1):
    rows.append((item, quantity, fmt(seed, d) if isinstance(seed, float) else str(seed),
                 fmt(ours, d) if isinstance(ours, float) or ours is None else str(ours),
                 gap(ours, seed) if isinstance(seed, float) and isinstance(ours, float) else "—", case))


def main():
    for case, lay, b, w in [("table2_boron_clamped_0090_2s", "[(0/90)2]s", 472.0, 46.80),
                            ("table2_boron_clamped_0090", "[0/90]", 194.0, 31.46)]:
        p = points(case)[0]
        row(f"Table 2 {lay}", "β*_cr", b, p["beta_star_cr"], case)
        row(f"Table 2 {lay}", "\"λ_cr\" = ω*_cr", w, p["omega_star_cr"], case, 2)
    pts = points("table4_cone_isotropic_n4_7")
    for p, s in zip(pts, [991.0, 576.0, 620.0, 647.0]):
        row(f"Table 4, n = {p['n']}", "β r₁³/D", s, p["lambda_cr"], "table4_cone_isotropic_n4_7")
    c = critical("table4_cone_isotropic_n4_7")
    row("Table 4", "n of min β", 5, c[0]["value"] if c else None, "table4_cone_isotropic_n4_7")
    for case, name, f1, wcr, bs in [
        ("table5_cylindrical_panel_0090", "cyl. panel [0/90]", 7.62, 3867.0, 300.0),
        ("table5_cylindrical_panel_pm45", "cyl. panel [45/-45]", 6.53, 3425.0, 260.0),
        ("table5_spherical_panel_0090", "sph. panel [0/90]", 9.96, 4055.0, 120.0),
        ("table5_spherical_panel_pm45", "sph. panel [45/-45]", 9.56, 3927.0, 114.0),
    ]:
        p = points(case)[0]
        row(f"Table 5 {name}", "lowest ω*", f1, p["frequency_star"][0], case, 2)
        row(f"Table 5 {name}", "ω_cr (rad/s)", wcr, p["omega_cr_rad_s"], case, 0)
        row(f"Table 5 {name}", "β*_cr", bs, p["beta_star_cr"], case)
    for case, fig, seed_n in [("fig06_cylinder_isotropic_nscan", "Fig. 6", 16),
                              ("fig07_cylinder_quasi_iso_nscan", "Fig. 7", 17)]:
        c = critical(case)
        row(fig, "n of min β_cr", seed_n, c[0]["value"] if c else None, case)
        pts = points(case)
        wmin = min((p for p in pts if p["omega_cr_rad_s"] is not None), key=lambda p: p["omega_cr_rad_s"])
        row(fig, "n of min ω_cr", 11, wmin["n"], case)
    p = points("fig04_0090_flow_angle")
    row("Fig. 4 [(0/90)2]s, ψ = 0", "β*_cr", 600.0, p[0]["beta_star_cr"], "fig04_0090_flow_angle")
    def arg(pts, key, f):
        """The swept value(s) where β* is extreme (f = max or min); ties within 1e-6 joined by "="."""
        vals = [q for q in pts if q["beta_star_cr"] is not None]
        best = f(q["beta_star_cr"] for q in vals)
        tied = [q[key] for q in vals if abs(q["beta_star_cr"] - best) <= 1e-6 * abs(best)]
        return " = ".join(str(t) for t in tied)

    row("Fig. 4", "ψ of max / min β*", "0 / 90", f"{arg(p, 'flow_angle_deg', max)} / {arg(p, 'flow_angle_deg', min)}", "fig04_0090_flow_angle")
    p = points("fig03_pm45_flow_angle")
    row("Fig. 3 [(±45)2]s", "ψ of max / min β*", "45 / 0 and 90", f"{arg(p, 'flow_angle_deg', max)} / {arg(p, 'flow_angle_deg', min)}", "fig03_pm45_flow_angle")
    for case in ["fig14_cylindrical_panel_0090_coalescence", "fig15_cylindrical_panel_pm45_coalescence",
                 "fig16_spherical_panel_0090_coalescence", "fig17_spherical_panel_pm45_coalescence"]:
        seed = {"fig14": "1 & 3", "fig15": "1 & 2", "fig16": "1 & 2", "fig17": "1 & 2"}[case[:5]]
        p = points(case)[0]
        m = p["coalescing_modes"]
        row(f"Fig. {case[3:5]}", "coalescing modes", seed, f"{m[0]} & {m[1]}" if m else None, case)
    print("| seed item | quantity | seed | aeroshell | gap | case |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r[:5]) + f" | `{r[5]}` |")


if __name__ == "__main__":
    sys.exit(main())
