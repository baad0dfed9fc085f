#!/usr/bin/env bash
# Runs every case in cases/ with the release CLI and prints one timing line per case;
# results go to out/<case>/ (results.json, results.csv, SVG plots). Cases with an
# [expected] table are also checked (--check). MESH_CHECK=off runs them with
# `[mesh] converge = false` appended (no mesh-convergence check of weak coalescences;
# none of the cases has a [mesh] table), for timing the solver without it.
#   [MESH_CHECK=off] bash scripts/run-cases.sh [THREADS]
set -uo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
cargo build --release --bin sweep --quiet
start=$(date +%s.%N)
status=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in cases/*.toml; do
  name=$(basename "$f" .toml)
  if [ "${MESH_CHECK:-on}" = off ]; then
    { cat "$f"; printf '\n[mesh]\nconverge = false\n'; } > "$tmp/$name.toml"
    f="$tmp/$name.toml"
  fi
  check=""
  grep -q '^\[expected\]' "$f" && check="--check"
  t0=$(date +%s.%N)
  if ./target/release/sweep "$f" --out "out/$name" --threads "$threads" --quiet $check > "out/$name.log" 2>&1; then r=ok; else r="FAILED (see out/$name.log)"; status=1; fi
  printf '%-48s %8.2f s  %s\n' "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" "$r"
done
printf 'all cases: %.1f s on %s threads\n' "$(echo "$(date +%s.%N) - $start" | bc)" "$threads"
exit $status
