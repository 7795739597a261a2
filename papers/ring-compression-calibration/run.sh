#!/usr/bin/env bash
# The ring-compression calibration chart (Male & Cockcroft 1964): the change of the inner
# diameter against the height reduction of a 6 : 3 : 2 ring for several Coulomb friction
# coefficients, FE Q4 F-bar and EFG, to 50 % reduction (needs a built xefg: bash scripts/build.sh).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/ring-compression-calibration}"
scene="$root/apps/forging/ring-compression.toml"
for mu in 0.0 0.05 0.1 0.2 0.3; do
  "$root/build/bin/xefg" run "$scene" --out "$out/fe_mu$mu" --force \
    --set geometry.friction=$mu --set geometry.reduction=0.5 --set output.vtk=false
done
for mu in 0.0 0.3; do
  "$root/build/bin/xefg" run "$scene" --out "$out/efg_mu$mu" --force --set geometry.friction=$mu \
    --set geometry.reduction=0.5 --set output.vtk=false --set method.type=\"efg\" --set bc.method=\"transformation\"
done
"${PYTHON:-/usr/bin/python3}" "$here/plot_calibration.py" "$out"
