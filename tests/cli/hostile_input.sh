#!/usr/bin/env bash
# CLI cases of issue 27 ("Trust for the new wings"), classes 4 and 9 of the hostile report:
# inconsistent input is refused before the run, and input problems are input errors (exit 2)
# naming the file (or --set), line and key. Each case reruns the report's reproducer
# (tests/scenes/hostile, commands of its cases.tsv). Usage: hostile_input.sh XEFG SRC WORK CASE.
# Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
scenes="$hostile/scenes"
# refused REGEX ARGS...: `xefg run ARGS --out $dir/o` is an input error (exit 2) whose message
# matches REGEX, and it leaves no summary.json (nothing was run).
refused() {
  local regex=$1; shift
  expect 2 "$regex" "$xefg" run "$@" --out "$dir/o"
  [ ! -e "$dir/o/summary.json" ] || fail "an input error left a summary.json"
}
# runs ARGS...: `xefg run ARGS --out $dir/o` succeeds with status ok.
runs() {
  expect 0 "status ok" "$xefg" run "$@" --out "$dir/o"
  [ "$(json_get "$dir/o/summary.json" "s['status']")" = ok ] || fail "summary.json is not ok"
}
small_sph=(--set sph.spacing=0.05 --set time.end=0.002 --set time.output_interval=0.002)
case "$case" in
  # S16: a second block offset by d0/2 in x and y (particles 0.707 d0 apart) doubles the mass.
  hostile_input_s16_overlap_offset)
    refused "sph-overlap2\.toml:[0-9]+:[0-9]+: key 'block\[1\]\.box' overlaps block\[0\]: particles .* are 0\.70[0-9]* d0 apart" \
      "$scenes/sph-overlap2.toml" ;;
  # Blocks that only touch (a shared face: particles d0 apart) stay accepted.
  hostile_input_touching_blocks_run)
    runs "$scenes/sph-one.toml" "${small_sph[@]}" --set 'block=[{box=[0.0,0.0,0.5,0.5]},{box=[0.5,0.0,1.0,0.5]}]' ;;
  # S25: a periodic axis of no extent, named with the key.
  hostile_input_s25_periodic_zero)
    refused "sph-per\.toml:[0-9]+:[0-9]+: key 'sph\.periodic_hi' the periodic box has no extent along axis 0" \
      "$scenes/sph-per.toml" ;;
  # S26: a periodic box of 0.01 m on a 1 m block folded every particle onto the others.
  hostile_input_s26_periodic_smaller_than_block)
    refused "sph-per2\.toml:[0-9]+:[0-9]+: key 'sph\.periodic_hi' with periodic_lo makes the periodic box \[0, 0\.01\) m along axis 0, which does not hold block\[0\]" \
      "$scenes/sph-per2.toml" ;;
  # S37: a symmetry plane through a block without `keep`: the ghosts sit on real particles.
  hostile_input_s37_symmetry_through_block)
    refused "--set symmetry=.*: key 'symmetry\[0\]\.point' cuts block\[0\] \(no .keep.\)" \
      "$scenes/sph-one.toml" --set 'symmetry=[{point=[0.5,0.0],normal=[1.0,0.0]}]'
    # The remedy the message names: keep the side the plane does not mirror.
    runs "$scenes/sph-one.toml" "${small_sph[@]}" --set 'symmetry=[{point=[0.5,0.0],normal=[1.0,0.0]}]' \
      --set 'block[0].keep="x > 0.5"' ;;
  # S35/S36: too many or non-orthogonal symmetry planes, named with the plane's key.
  hostile_input_s35_three_symmetry_planes_2d)
    refused "--set symmetry=.*: key 'symmetry\[2\]\.normal' symmetry plane 2 is one too many: a 2D model takes at most 2" \
      "$scenes/sph-one.toml" \
      --set 'symmetry=[{point=[0.0,0.0],normal=[1.0,0.0]},{point=[0.0,0.0],normal=[0.0,1.0]},{point=[0.0,0.0],normal=[1.0,1.0]}]' ;;
  hostile_input_s36_symmetry_not_orthogonal)
    refused "--set symmetry=.*: key 'symmetry\[1\]\.normal' symmetry planes 0 and 1 are not orthogonal" \
      "$scenes/sph-one.toml" --set 'symmetry=[{point=[0.0,0.0],normal=[1.0,0.0]},{point=[0.0,0.0],normal=[1.0,1.0]}]' ;;
  # S20: velocity_expression 1/(x-0.01) is infinite at the first particle column (x = 0.01).
  hostile_input_s20_expression_not_finite)
    refused "sph-div0\.toml:[0-9]+:[0-9]+: key 'block\[0\]\.velocity_expression\[0\]': expression '1/\(x-0\.01\)' is not finite \(inf\) at \(x, y, z\) = \(0\.01, " \
      "$scenes/sph-div0.toml" ;;
  # A39 (control): SPH holds time.max_steps in 64 bits, so 2^32 + 1 runs to the end time.
  hostile_input_a39_sph_max_steps_2pow32plus1)
    runs "$scenes/sph-one.toml" "${small_sph[@]}" --set time.max_steps=4294967297
    [ "$(json_get "$dir/o/summary.json" "s['end_time_s'] == 0.002 and s['steps'] > 1")" = True ] ||
      fail "the run did not reach its end time" ;;
  # A36/A38: the forging apps hold these counts in an int: 2^32 + 1 was truncated to 1.
  hostile_input_a36_max_steps_2pow32plus1)
    refused "--set steps\.max_steps=4294967297: key 'steps\.max_steps' = 4294967297 is outside the range this program holds it in, \[-2147483648, 2147483647\]" \
      "$scenes/ups.toml" --set steps.max_steps=4294967297 ;;
  hostile_input_a38_checkpoint_every_2pow32plus1)
    refused "--set output\.checkpoint_every=4294967297: key 'output\.checkpoint_every' = 4294967297 is outside the range" \
      "$scenes/ups.toml" --set output.checkpoint_every=4294967297 ;;
  # F18/F19: remap.spacing = 100 (50) mm on a 10 x 15 mm billet remeshed it to 4 nodes.
  hostile_input_f18_remap_spacing_huge)
    refused "--set remap\.spacing=100: key 'remap\.spacing' = 100 mm is outside \[[0-9.e-]+, 2\.5\] mm for this body \(10 x 15 mm\): a re-discretisation needs at least 4 spacings" \
      "$scenes/ups.toml" --set remap.every_steps=1 --set remap.spacing=100 ;;
  hostile_input_f19_remap_spacing_huge_efg)
    refused "key 'remap\.spacing' = 50 mm is outside \[[0-9.e-]+, 2\.5\] mm" \
      "$scenes/ups.toml" --set method.type=efg --set bc.method=transformation --set remap.every_steps=1 \
      --set remap.spacing=50 ;;
  # M06: remap.spacing = 1e-4 failed mid-run naming PolygonMeshOptions::max_vertices.
  hostile_input_m06_remap_spacing_tiny)
    refused "key 'remap\.spacing' = 0\.0001 mm is outside \[0\.00[0-9]+, 2\.5\] mm .* more than the mesher's limit of 2000000" \
      "$scenes/ups.toml" --set remap.every_steps=1 --set remap.spacing=1e-4
    grep -q "PolygonMeshOptions" "$dir/out.txt" && fail "the message names the mesher's option, not the key"
    # A spacing inside the range remaps.
    runs "$scenes/ups.toml" --set remap.every_steps=1 --set remap.spacing=2.0 --set steps.max_steps=2 \
      --set output.vtk=false
    [ "$(json_get "$dir/o/summary.json" "len(s['remaps'])")" -ge 1 ] || fail "no re-discretisation" ;;
  # C01: a crack outside the body, now with the key that placed it.
  hostile_input_c01_crack_outside)
    refused "--set crack\[0\]\.points=.*: key 'crack\[0\]\.points': no crack tip lies in the mesh" \
      "$scenes/crack.toml" --set 'crack[0].points=[20.0, 20.0, 30.0, 20.0]' ;;
  # C03: a self-intersecting crack polyline (K_I 99 % off) is refused, naming the segments.
  hostile_input_c03_crack_self_intersecting)
    refused "key 'crack\[0\]\.points' segments 0 \(\(-1, 0\) to \(3, 0\)\) and 2 \(\(3, 2\) to \(2, -2\)\) of the crack meet" \
      "$scenes/crack.toml" --set 'crack[0].points=[-1.0, 0.0, 3.0, 0.0, 3.0, 2.0, 2.0, -2.0]' ;;
  # C04: a crack along the x = 0 boundary cut no cell and reported K_II = 0.84.
  hostile_input_c04_crack_along_boundary)
    refused "key 'crack\[0\]\.points': the crack cuts no cell's interior and splits no node's support: it runs along the boundary" \
      "$scenes/crack.toml" --set 'crack[0].points=[0.0, -9.0, 0.0, 3.0]' ;;
  # C05b (control): a crack along interior cell edges, tip on a node, still runs (4 % K_I error).
  hostile_input_crack_along_interior_edges_runs)
    runs "$scenes/crack.toml" --set 'geometry.divisions=[14,16]'
    /usr/bin/python3 - "$dir/o/summary.json" <<'PY' || fail "K_I of the crack along edges is not within 10 % of 9.372"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["crack"]["heaviside_nodes"] > 0 and abs(s["K_I"] - 9.372) / 9.372 < 0.1, (s["K_I"], s["crack"])
PY
    ;;
  # SO04: a traction 1/(x-x) was blamed on rigid-body modes.
  hostile_input_so04_traction_not_finite)
    refused "--set traction\[0\]\.t=.*: key 'traction\[0\]\.t\[1\]': expression '1/\(x-x\)' is not finite \((inf|-?nan)\) at \(x, y, z\)" \
      "$scenes/crack.toml" --set 'traction[0].t=["0", "1/(x-x)"]' ;;
  # SO07: a point load outside the mesh failed at run time.
  hostile_input_so07_point_load_outside)
    refused "--set point_load=.*: key 'point_load\[0\]\.at' \(100 100\) lies outside the mesh" \
      "$scenes/crack.toml" --set 'point_load=[{at=[100.0,100.0], force=[1.0,0.0]}]' ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
