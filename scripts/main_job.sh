#!/usr/bin/env bash
# The main job: install dependencies, build (Release), run the cantilever method comparison.
# Prints the rates table and leaves out/cantilever/{study.csv, rates.json,
# work_precision.png} and one folder per run with summary.json and cantilever.vtu (ParaView).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Only what the main job runs (the CLI and its libraries), not the tests and benchmarks.
TARGETS=xefg bash scripts/build.sh
out="${OUT:-out/cantilever}"
build/bin/xefg study apps/cantilever/study.toml --out "$out"
/usr/bin/python3 scripts/print_study_table.py "$out/study.csv"
echo "chart: $out/work_precision.png   ParaView: $out/runs/*/cantilever.vtu"
