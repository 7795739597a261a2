#!/usr/bin/env bash
# Re-runs the 2D dam break (Koshizuka & Oka 1996 experiment; DualSPHysics 5.4's validation case)
# at dp = 0.02 and 0.01 m and draws the surge front x(t) beside the experiment and DualSPHysics'
# dp = 0.01 curve (../shared/references/sph.md), also as Z = x/a against T = t sqrt(2g/a)
# (Martin & Moyce 1952). Needs a built xefg (bash scripts/build.sh); about 3 minutes.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/dam-break-2d}"
xefg="$root/build/bin/xefg"
mkdir -p "$out"
"$xefg" run "$root/apps/sph/dam-break.toml" --out "$out/dp0.02" --force --set output.vtk=false > /dev/null
"$xefg" run "$root/apps/sph/dam-break.toml" --out "$out/dp0.02-leapfrog" --force --set output.vtk=false \
  --set time.method=leapfrog > /dev/null
"$xefg" run "$root/apps/sph/dam-break.toml" --out "$out/dp0.02-leapfrog-alpha0.02" --force --set output.vtk=false \
  --set time.method=leapfrog --set sph.alpha=0.02 > /dev/null
# dp = 0.01 with alpha = 0.02: DualSPHysics' reference run (the scene's alpha = 0.01 at dp = 0.02
# gives the same artificial viscosity alpha h c0 / 8).
"$xefg" run "$root/apps/sph/dam-break.toml" --out "$out/dp0.01-leapfrog" --force --set output.vtk=false \
  --set time.method=leapfrog --set sph.spacing=0.01 --set sph.alpha=0.02 --set front.y_max=0.03 > /dev/null
experiment="${XEFG_REFERENCES:-$root/../shared/references}/dambreak_koshizuka_oka_1996.csv"
"${PYTHON:-/usr/bin/python3}" "$here/plot_front.py" "$out/front.png" "$experiment" \
  "$out/dp0.02" "$out/dp0.02-leapfrog" "$out/dp0.02-leapfrog-alpha0.02" "$out/dp0.01-leapfrog"
