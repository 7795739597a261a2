#!/usr/bin/env bash
# Re-runs Gray, Monaghan & Swift 2001 (CMAME 190:6641): the oscillating cantilever plate with the
# total Lagrangian solid at 4, 8 and 16 particles through the thickness and the updated
# Lagrangian one (artificial stress) at 8, and the colliding rubber rings with and without
# artificial stress and with the total Lagrangian solid; draws the tip history, the period
# against resolution (thin-plate theory 0.2541 s) and the rings' rebound. Needs a built xefg
# (bash scripts/build.sh); about 2 minutes on 2 cores.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/gray-2001}"
xefg="$root/build/bin/xefg"
mkdir -p "$out"
plate="$root/apps/sph/oscillating-plate.toml"
rings="$root/apps/sph/rubber-rings.toml"
run() { "$xefg" run "$1" --out "$out/$2" --force --set output.vtk=false "${@:3}" > /dev/null; }
run "$plate" plate-tl-4 --set sph.spacing=0.005
run "$plate" plate-tl-8 --set sph.spacing=0.0025
run "$plate" plate-tl-16
run "$plate" plate-ul-8 --set sph.spacing=0.0025 --set sph.solid_formulation=updated_lagrangian \
  --set sph.artificial_stress=0.3 --set sph.velocity_gradient_correction=true --set sph.cfl=0.2
run "$rings" rings-ul-as
run "$rings" rings-ul-no-as --set sph.artificial_stress=0
run "$rings" rings-tl --set sph.artificial_stress=0 --set sph.solid_formulation=total_lagrangian
"${PYTHON:-/usr/bin/python3}" "$here/plot_gray.py" "$out"
