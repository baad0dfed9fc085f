#!/usr/bin/env bash
# Every test of aeroshell, Rust and Python, from a fresh clone:
#   bash scripts/test-all.sh
# 1. Rust: all workspace tests, optimised (eigen-solves need it; the release profile
#    is shared with the Python build below, so the core compiles once).
# 2. Python: a virtual environment in .venv, `pip install .[test]` (maturin builds the
#    extension), then pytest (which also runs mypy.stubtest on the stubs).
# Quality gates first: rustfmt and clippy (warnings are errors).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check

echo "== cargo clippy"
cargo clippy --workspace --all-targets --release -- -D warnings

echo "== module cycles"
python3 scripts/check-cycles.py

echo "== cargo test (workspace)"
cargo test --workspace --release

echo "== python package"
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet ".[test]"

echo "== pytest"
.venv/bin/python -m pytest tests -q
