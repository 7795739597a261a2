#!/usr/bin/env bash
# Re-runs the seed paper's Figs. 10-11 (the wheel forging, axisymmetric; needs a built xefg:
# bash scripts/build.sh): EFG with adaptive R and without (Newton), and with adaptive R by
# explicit dynamics, then the plastic-strain panels at the four published strokes and the
# spacing and force charts.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
out="${1:-$root/out/lsdyna-meshfree-2009/wheel}"
scene="$root/apps/forging/wheel-forging.toml"
"$root/build/bin/xefg" run "$scene" --out "$out/with_r" --force
"$root/build/bin/xefg" run "$scene" --out "$out/without_r" --force --set remap.every_steps=0
# LS-DYNA's way: explicit dynamics (the leapfrog, lumped mass) over the press's 0.25 s, with
# the density scaled by 1000 and adaptive R.
"$root/build/bin/xefg" run "$scene" --out "$out/explicit_r" --force --set dynamics.driver='"explicit"' \
  --set dynamics.mass_scaling=1e3 --set steps.max_step=0.0025
"${PYTHON:-/usr/bin/python3}" "$here/plot_wheel.py" "$out"
