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
# The regression test's coarse node set (18 x 8 cells, 7 mm) over the full stroke: its punch
# forces at the five strokes against tests/regression/data/wheel_forging_newton_forces.csv
# (the test runs the first 68 mm, three of them; this run checks all five, within 0.5 %).
"$root/build/bin/xefg" run "$scene" --out "$out/coarse_with_r" --force --set mesh.nr=18 --set mesh.nz=8 \
  --set remap.spacing=7.0 --set remap.every_steps=10 --set output.vtk=false
"${PYTHON:-/usr/bin/python3}" - "$out/coarse_with_r/summary.json" "$root/tests/regression/data/wheel_forging_newton_forces.csv" <<'PY'
import csv, json, sys
forces = {round(f["stroke"], 6): f["force"] for f in json.load(open(sys.argv[1]))["forces"]}
worst = 0.0
for row in csv.DictReader(open(sys.argv[2])):
    d, stored = float(row["stroke_mm"]), float(row["force_N"])
    ratio = forces[round(d, 6)] / stored
    worst = max(worst, abs(ratio - 1.0))
    print(f"stroke {d:5.1f} mm: {forces[round(d, 6)]:.0f} N, stored {stored:.0f} N, ratio {ratio:.4f}")
sys.exit(0 if worst <= 0.005 else 1)
PY
