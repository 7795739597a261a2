#!/usr/bin/env bash
# Re-runs the seed paper's Figs. 5 and 6 (needs a built xefg: bash scripts/build.sh).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/lsdyna-meshfree-2009}"
"$root/build/bin/xefg" study "$here/fig5_study.toml" --out "$out/fig5"
"$root/build/bin/xefg" study "$here/fig6_study.toml" --out "$out/fig6"
"${PYTHON:-/usr/bin/python3}" "$here/plot_figures.py" "$out"
