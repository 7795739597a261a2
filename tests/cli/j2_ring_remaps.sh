#!/usr/bin/env bash
# CLI cases of the finite-strain J2 law (framework/materials/finite_strain_j2.hpp) through the
# forming run's R-adaptivity: with a yield stress of 1e9 the law stays elastic, and its elastic
# part is Hencky's (tau = lam tr(ln V) I + 2 mu ln V), so the frictionless ring follows the
# Hencky closed form of tests/cli/forming_closed_form.py (typed there, independent of the code).
# After a remap the carried C_p^-1 = b_e has det = J0^2 and P = tau F^-T / J0 (the law's
# reference_volume_ratio). Usage: j2_ring_remaps.sh XEFG SRC WORK CASE.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
py=/usr/bin/python3
closed_form="$src/tests/cli/forming_closed_form.py"
# The ring at 30 % height reduction without friction, elastic J2, a coarse mesh (the state is
# homogeneous) and a stiff platen penalty, as in tests/cli/open_seams.sh.
ring=(--set geometry.friction=0 --set geometry.reduction=0.3 --set geometry.penalty_factor=1e4
  --set mesh.nr=4 --set mesh.nz=3 --set output.vtk=false --set material.yield_stress=1e9)
scene="$src/apps/forging/ring-compression.toml"

case "$case" in
  # Without remaps. Measured: force 1.05e-4 (the penalty's penetration), radius 4.3e-6.
  j2_elastic_ring_closed_form)
    expect 0 "status ok" "$xefg" run "$scene" --out "$dir/o" "${ring[@]}"
    "$py" "$closed_form" "$dir/o/summary.json" hencky 200e3 0.3 30 15 10 2e-4 > "$dir/cf.txt" ||
      fail "$(cat "$dir/cf.txt")" ;;
  # With a remap every 10 steps (4 remaps onto new FE meshes). Measured: force 2.1e-4, radius
  # 1.0e-5 (the neo-Hookean ring of open_seams.sh: 1.5e-4); without 1/J0 the force dropped by
  # J0 at each remap: 2.45 % at the first, 10.4 % after the fourth.
  j2_elastic_ring_remaps_closed_form)
    expect 0 "status ok" "$xefg" run "$scene" --out "$dir/o" "${ring[@]}" --set remap.every_steps=10 \
      --set remap.spacing=2.5
    [ "$(json_get "$dir/o/summary.json" "len(s['remaps'])")" -ge 4 ] || fail "fewer than 4 remaps"
    "$py" "$closed_form" "$dir/o/summary.json" hencky 200e3 0.3 30 15 10 3e-4 > "$dir/cf.txt" ||
      fail "$(cat "$dir/cf.txt")" ;;
  # Plastic: yield stress 20 GPa (yield strain 0.1, so 0.26 of plastic strain by 30 %), the
  # elastic volume ratio J0 of the carried reference about 0.96 after the first remap. The state
  # is homogeneous, so the remap's transfer keeps the plastic work per stress-free volume
  # (w_p / J0 on each side) to round-off and the transfer's small error. Measured: |change|
  # <= 5.0e-6 at the three remaps after yield; with the old side's J0 dropped, 2.5e-2 to 4.1e-2.
  j2_plastic_ring_remaps_keep_the_plastic_work)
    expect 0 "status ok" "$xefg" run "$scene" --out "$dir/o" "${ring[@]}" --set remap.every_steps=10 \
      --set remap.spacing=2.5 --set material.yield_stress=20e3
    "$py" - "$dir/o/summary.json" > "$dir/pw.txt" 2>&1 <<'PY' || fail "$(cat "$dir/pw.txt")"
import json, sys
s = json.load(open(sys.argv[1]))
changes = [r["plastic_work_change"] for r in s["remaps"]]
after_yield = [c for c in changes if c != 0.0]
assert len(after_yield) >= 3, f"fewer than 3 remaps after yield: {changes}"
worst = max(abs(c) for c in after_yield)
assert worst < 1e-4, f"plastic work changed by {worst:.3e} at a remap (bound 1e-4): {changes}"
print("worst", worst)
PY
    ;;
  *)
    fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
