#!/usr/bin/env bash
# Thread scaling of the `sweep` CLI on a large sweep, with the machine's own ceiling beside
# it: the speed-up of 2 threads over 1, and the speed-up two independent one-thread runs of
# the same sweep get when run at the same time (what the cores give with no shared work
# at all). Default case: the seed's Fig. 8 study restricted to θ = 0, 40, 80° (75 strip
# models, each its own structure). Also checks that both thread counts give identical CSV.
#   bash benches/compare/scaling.sh [CASE.toml]
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --bin sweep --quiet
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case=${1:-}
if [ -z "$case" ]; then
  case=$tmp/case.toml
  sed -E 's/^theta_deg = .*/theta_deg = [0, 40, 80]/' cases/fig08_cylinder_0pmtheta90_theta.toml > "$case"
fi
run() { ./target/release/sweep "$case" --out "$tmp/$1" --threads "$2" --quiet > /dev/null; }
now() { date +%s.%N; }
t0=$(now); run one 1; t1=$(now); run two 2; t2=$(now)
run a 1 & run b 1 & wait
t3=$(now)
one=$(echo "$t1 - $t0" | bc); two=$(echo "$t2 - $t1" | bc); pair=$(echo "$t3 - $t2" | bc)
cmp -s "$tmp/one/results.csv" "$tmp/two/results.csv" && same=identical || same=DIFFERENT
printf '1 thread %.2f s, 2 threads %.2f s: speed-up %.2fx (results %s)\n' "$one" "$two" "$(echo "$one / $two" | bc -l)" "$same"
printf 'two 1-thread runs at once: %.2f s, machine ceiling %.2fx\n' "$pair" "$(echo "2 * $one / $pair" | bc -l)"
