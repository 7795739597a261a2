#!/usr/bin/env bash
# Re-runs the copper Taylor bar (radius 3.2 mm, length 32.4 mm, 227 m/s onto a rigid wall; J2
# with linear hardening, Mie-Gruneisen; ../shared/references/sph.md) as a quarter model with two
# symmetry planes at 5 and 10 particles per radius, to 120 us (at rest), and draws the top's
# height and the foot's radius against time beside the reported final values (21.4-21.7 mm,
# 6.9-7.1 mm). Needs a built xefg (bash scripts/build.sh); about 4 minutes on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/taylor-bar-copper}"
xefg="$root/build/bin/xefg"
mkdir -p "$out"
scene="$root/apps/sph/taylor-bar-quarter.toml"
"$xefg" run "$scene" --out "$out/d0-0.64mm" --force --set output.vtk=false --set time.end=1.2e-4 > /dev/null
"$xefg" run "$scene" --out "$out/d0-0.32mm" --force --set output.vtk=false --set time.end=1.2e-4 \
  --set sph.spacing=0.00032 > /dev/null
"${PYTHON:-/usr/bin/python3}" "$here/plot_taylor.py" "$out" d0-0.64mm:0.00064 d0-0.32mm:0.00032
