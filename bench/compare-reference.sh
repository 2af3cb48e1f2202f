#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The SciPy-style reference (../shared/reference/refblend.py, not part of the product) and
# springblend_bench on the same pair in the same run: per-step times and their ratio.
#
#   bench/compare-reference.sh [SOURCE TARGET [STEPS]]    (default: the bundled finger, 12 steps)
#
# The reference needs PyPI packages in its own virtual environment (REF_VENV, default
# ~/.venv-ref), made on the first run: python3 -m venv, pip install numpy scipy tetgen trimesh.
set -euo pipefail
cd "$(dirname "$0")/.."
SOURCE="${1:-examples/data/finger/finger0.ply}"
TARGET="${2:-examples/data/finger/finger1.ply}"
STEPS="${3:-12}"
REFERENCE="${REFERENCE:-../shared/reference/refblend.py}"
REF_VENV="${REF_VENV:-$HOME/.venv-ref}"
BENCH="${BUILD_DIR:-build}/bin/springblend_bench"
[ -f "$REFERENCE" ] || { echo "no reference at $REFERENCE"; exit 2; }
[ -x "$BENCH" ] || { echo "build first (./run build): no $BENCH"; exit 2; }
if [ ! -x "$REF_VENV/bin/python" ]; then
  python3 -m venv "$REF_VENV"
  "$REF_VENV/bin/pip" install -q numpy scipy tetgen trimesh
fi
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
"$REF_VENV/bin/python" "$REFERENCE" "$SOURCE" "$TARGET" --steps "$STEPS" --json "$json" > /dev/null
reference=$("$REF_VENV/bin/python" -c "import json,sys; print(json.load(open(sys.argv[1]))['solve_s_per_step'])" "$json")
ours=$("$BENCH" --steps "$STEPS" --repetitions 3 "$SOURCE" "$TARGET" 2>/dev/null | awk 'NR==2 {print $6 / 1000}')
python3 - "$reference" "$ours" "$STEPS" <<'PY'
import sys
ref, ours, steps = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
print(f"{steps} steps: reference {ref * 1000:.0f} ms per step, springblend {ours * 1000:.0f} ms per step (median of 3): {ref / ours:.1f} times faster")
PY
