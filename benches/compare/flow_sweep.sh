#!/usr/bin/env bash
# The cost of a flow-angle sweep of 19 angles (ψ = 0, 5, …, 90°) against one point, with
# the release `sweep` CLI on one thread, for the seed's flow-angle cases (the plates of
# Figs. 3–4 on their default 8 × 8 mesh, the panels of Figs. 18–19 on theirs).
# Target (issue 4): the 19 angles cost < 3 × the one point. Prints min-of-3 wall times,
# with the default mesh-convergence check of weak coalescences (which re-solves such
# points on finer meshes, each mesh with its own model and modes) and without it
# (`[mesh] converge = false`: the reuse of one model and its modes across the angles).
#   bash benches/compare/flow_sweep.sh [CASE.toml ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --bin sweep --quiet
cases=("$@")
[ ${#cases[@]} -eq 0 ] && cases=(cases/fig03_pm45_flow_angle.toml cases/fig04_0090_flow_angle.toml
  cases/fig18_cylindrical_panel_flow_angle.toml cases/fig19_spherical_panel_flow_angle.toml)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
best() { # best-of-3 wall time of `sweep $1`
  local t0 t all=""
  for _ in 1 2 3; do
    t0=$(date +%s.%N)
    ./target/release/sweep "$1" --out "$tmp/out" --threads 1 --quiet > /dev/null
    t=$(echo "$(date +%s.%N) - $t0" | bc)
    all="$all $t"
  done
  echo "$all" | awk '{m = $1; for (i = 2; i <= NF; i++) if ($i < m) m = $i; print m}'
}
printf '%-38s %-8s %10s %10s %8s\n' case "mesh" "1 angle" "19 angles" ratio
for f in "${cases[@]}"; do
  name=$(basename "$f" .toml)
  for mode in checked fixed; do
    extra=""
    [ "$mode" = fixed ] && extra=$'\n[mesh]\nconverge = false'
    { sed -E 's/^flow_angle_deg = \[.*\]/flow_angle_deg = [0]/' "$f"; echo "$extra"; } > "$tmp/one.toml"
    { sed -E 's/^flow_angle_deg = \[.*\]/flow_angle_deg = [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90]/' "$f"; echo "$extra"; } > "$tmp/all.toml"
    one=$(best "$tmp/one.toml")
    all=$(best "$tmp/all.toml")
    printf '%-38s %-8s %9.3fs %9.3fs %7.2fx\n' "$name" "$mode" "$one" "$all" "$(echo "$all / $one" | bc -l)"
  done
done
