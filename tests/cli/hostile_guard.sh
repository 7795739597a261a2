#!/usr/bin/env bash
# CLI cases of issue 27 ("Trust for the new wings"), part b: the size guard everywhere, checkpoints
# as untrusted input, a status that tells the truth, foreseeable waste. Each case reproduces a
# finding of the hostile-user report (tests/scenes/hostile, ids in the comments) and checks the
# exit code, the message and the files left. Usage: hostile_guard.sh XEFG SRC WORK CASE.
# Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
scenes="$hostile/scenes"
py=/usr/bin/python3

# patch_checkpoint FILE SECTION OFFSET FORMAT VALUE [fix]: packs VALUE (struct FORMAT, native
# order) at OFFSET of the records of SECTION of the checkpoint (the format of
# framework/io/checkpoint.hpp, read by checkpoint_tool.py); with "fix" the checksum is
# recomputed, so that the reader's checks behind the checksum are reached.
checkpoint_tool="$(dirname "$0")/checkpoint_tool.py"
patch_checkpoint() { "$py" "$checkpoint_tool" patch "$@" || fail "patching $1 failed"; }
# section_offset FILE SECTION: where the records of SECTION begin in FILE.
section_offset() { "$py" "$checkpoint_tool" sections "$1" | awk -v s="$2" '$1 == s { print $2 }'; }
# The forging checkpoint's section "mesh" (forming_checkpoint.cpp, mesh_archive.cpp): int32
# dim, int32 cell type, uint64 node count, the nodes (2 doubles each), uint64 connectivity
# length, int32 entries.
forging_checkpoint() {
  expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r" --set output.checkpoint_every=1
  [ -f "$dir/r/checkpoint.bin" ] || fail "no forging checkpoint.bin"
  cp "$dir/r/checkpoint.bin" "$dir/good.bin"
}
n_forging_nodes() {
  "$py" -c "import struct,sys; print(struct.unpack_from('=Q', open(sys.argv[1],'rb').read(), int(sys.argv[2]) + 8)[0])" \
    "$1" "$(section_offset "$1" mesh)"
}
# The SPH checkpoint's sections (sph_run.cpp): "run" — int32 dim, int64 n, int32 n_stress,
# 8 doubles, 7 int64 counters — and "particles" — the state (x of particle 0 first), ...
sph_checkpoint() {  # the dam break stopped at step 40, a checkpoint every 10 steps
  expect 0 "status ok" "$xefg" run "$scenes/sph.toml" --out "$dir/r" --set time.checkpoint_every=10 \
    --set time.max_steps=40 --set output.vtk=false
}
same_file() { cmp -s "$1" "$2" || fail "$1 changed"; }

case "$case" in
  # E01, E11, E12, E05, E02: a bad XEFG_MAX_MEMORY_MB is refused by every subcommand.
  hostile_guard_memory_variable_everywhere)
    expect 2 "XEFG_MAX_MEMORY_MB = '0' is not a positive number of MB" \
      env XEFG_MAX_MEMORY_MB=0 "$xefg" run "$scenes/sph.toml" --out "$dir/e01"
    [ ! -e "$dir/e01/summary.json" ] || fail "E01 left a summary.json"
    expect 2 "XEFG_MAX_MEMORY_MB = 'abc' is not a positive number of MB" \
      env XEFG_MAX_MEMORY_MB=abc "$xefg" run "$scenes/sph.toml" --out "$dir/e11"
    expect 2 "XEFG_MAX_MEMORY_MB = 'abc' is not a positive number of MB" \
      env XEFG_MAX_MEMORY_MB=abc "$xefg" run "$scenes/lshape.toml" --out "$dir/e12"
    expect 2 "XEFG_MAX_MEMORY_MB = 'abc' is not a positive number of MB" env XEFG_MAX_MEMORY_MB=abc "$xefg" list
    expect 2 "XEFG_MAX_MEMORY_MB = '-1' is not a positive number of MB" env XEFG_MAX_MEMORY_MB=-1 "$xefg" list
    expect 0 "sph" env XEFG_MAX_MEMORY_MB=1000 "$xefg" list ;;
  # E08: a tiny limit prints the estimate and the limit with their digits, not "0 MB".
  hostile_guard_memory_message_digits)
    expect 2 "estimated 0\.[0-9]+ MB, above the memory limit of 0\.001 MB" \
      env XEFG_MAX_MEMORY_MB=0.001 "$xefg" run "$scenes/ups.toml" --out "$dir/o" ;;
  # M04: 44 M SPH particles are refused before anything is allocated, naming the key.
  hostile_guard_sph_particles_over_memory)
    start=$(date +%s)
    expect 2 "sph-one.toml:[0-9]+:[0-9]+: key 'block\[0\]\.box' holds about 4\.44e\+07 particles at sph\.spacing = 0\.00015 m.*above the memory limit of 1000 MB" \
      env XEFG_MAX_MEMORY_MB=1000 "$xefg" run "$scenes/sph-one.toml" --out "$dir/o" --set sph.spacing=1.5e-4
    [ $(($(date +%s) - start)) -le 5 ] || fail "the refusal took more than 5 s (allocated first?)"
    ! ls "$dir/o"/*.vtp > /dev/null 2>&1 || fail "particle files were written" ;;
  # M02, M03, A09: extreme spacings give a correct count or name sph.spacing, exit 2.
  hostile_guard_sph_spacing_extremes)
    expect 2 "key 'block\[0\]\.box' holds about 2e\+24 particles at sph\.spacing = 1e-12 m; too many" \
      env XEFG_MAX_MEMORY_MB=1000 "$xefg" run "$scenes/sph.toml" --out "$dir/m02" --set sph.spacing=1e-12
    expect 2 "key 'sph\.spacing' gives a particle mass rho0 d0\^2 = 0 kg" \
      env XEFG_MAX_MEMORY_MB=1000 "$xefg" run "$scenes/sph.toml" --out "$dir/m03" --set sph.spacing=1e-300
    expect 2 "key 'sph\.spacing' gives a particle mass rho0 d0\^2 = inf kg" \
      "$xefg" run "$scenes/sph.toml" --out "$dir/a09" --set sph.spacing=1e308 ;;
  # M09: a polygon mesh is estimated before meshing (area / size^2) and refused.
  hostile_guard_polygon_over_memory)
    expect 2 "lshape\.toml:[0-9]+:[0-9]+: \[geometry\]: mesh_polygon: max_edge_length = 0\.01 on a domain of area 3: about 3\.46e\+04 nodes.*above the memory limit of 50 MB" \
      env XEFG_MAX_MEMORY_MB=50 "$xefg" run "$scenes/lshape.toml" --out "$dir/o" --set geometry.size=0.01 \
      --set output.vtk=false
    [ ! -e "$dir/o/summary.json" ] || fail "a refused run left a summary.json" ;;
  # M09 (Gmsh): a Gmsh mesh has no estimate before meshing; the mesh as built is checked.
  hostile_guard_gmsh_mesh_over_memory)
    expect 2 "bracket-gmsh\.toml:[0-9]+:[0-9]+: \[geometry\]: the gmsh mesh of [0-9]+ cells: about [0-9.e+]+ nodes.*above the memory limit of 0\.5 MB" \
      env XEFG_MAX_MEMORY_MB=0.5 "$xefg" run "$src/apps/solid/bracket-gmsh.toml" --out "$dir/o"
    [ ! -e "$dir/o/summary.json" ] || fail "a refused run left a summary.json" ;;
  # AD08: uniform refinement stops before the solve that would pass the limit.
  hostile_guard_adaptive_stops_at_memory)
    expect 0 "status ok" env XEFG_MAX_MEMORY_MB=20 "$xefg" run "$scenes/lshape.toml" --out "$dir/o" \
      --set adaptivity.strategy=uniform --set adaptivity.max_cycles=11 --set output.vtk=false
    [ "$(json_get "$dir/o/summary.json" "s['adaptivity']['stop']")" = memory ] || fail "adaptivity.stop is not memory"
    dofs=$(json_get "$dir/o/summary.json" "s['dofs']")
    # 20 MB at the guard's 2 kB per dof (100 MB in the report; smaller here to be fast): at
    # most 10 485 dofs, and the refinement after the last solve would pass them.
    [ "$dofs" -le 10485 ] || fail "the last solve has $dofs dofs, above the limit"
    [ "$(json_get "$dir/o/summary.json" "s['adaptivity']['cycles']")" -lt 11 ] || fail "all 11 cycles ran" ;;
  # R08b: a node count of 2^30 — the checksum refuses the flipped count; behind the checksum
  # the count is bounded by the bytes that remain.
  hostile_guard_forging_checkpoint_node_count)
    forging_checkpoint
    patch_checkpoint "$dir/r/checkpoint.bin" mesh 8 Q $((1 << 30))
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(the checksum does not match" \
      "$xefg" run --restart "$dir/r" --set steps.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    patch_checkpoint "$dir/r/checkpoint.bin" mesh 8 Q $((1 << 30)) fix
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(the node count: a count of 1073741824 exceeds" \
      "$xefg" run --restart "$dir/r" --set steps.max_steps=0 ;;
  # Restarts: the checkpoint's mesh goes through the size guard too. A remap made it finer than
  # the scene's 4 x 6 cells (35 nodes fit 1 MB; the checkpoint's hundreds do not).
  hostile_guard_restart_through_memory_guard)
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r" --set steps.max_steps=2 \
      --set remap.every_steps=1 --set remap.spacing=1.0
    expect 2 "restart: .*/r/checkpoint\.bin: the checkpoint's mesh: about [0-9]+ nodes and [0-9]+ dofs need an estimated [0-9.]+ MB, above the memory limit of 1 MB" \
      env XEFG_MAX_MEMORY_MB=1 "$xefg" run --restart "$dir/r" --set steps.max_steps=3
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set steps.max_steps=3 ;;
  # R08c: an out-of-range connectivity index (a segfault before) is refused.
  hostile_guard_forging_checkpoint_connectivity)
    forging_checkpoint
    nodes=$(n_forging_nodes "$dir/r/checkpoint.bin")
    patch_checkpoint "$dir/r/checkpoint.bin" mesh $((16 + 16 * nodes + 8 + 4 * 5)) i 100000 fix
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(a connectivity entry lies outside the $nodes nodes\)" \
      "$xefg" run --restart "$dir/r" --set steps.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set steps.max_steps=0 ;;
  # R08a, R08d: a cell type of 99 and a NaN node name the checkpoint file.
  hostile_guard_forging_checkpoint_values)
    forging_checkpoint
    patch_checkpoint "$dir/r/checkpoint.bin" mesh 4 i 99 fix
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(cell type 99 is no 2D cell\)" \
      "$xefg" run --restart "$dir/r" --set steps.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    patch_checkpoint "$dir/r/checkpoint.bin" mesh 16 d nan fix
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(a node coordinate is not finite\)" \
      "$xefg" run --restart "$dir/r" --set steps.max_steps=0 ;;
  # R04: a flipped byte in an SPH checkpoint (a particle at about 1e300) is refused.
  hostile_guard_sph_checkpoint_bit_flip)
    sph_checkpoint
    cp "$dir/r/checkpoint.bin" "$dir/good.bin"
    patch_checkpoint "$dir/r/checkpoint.bin" particles 7 B 0x7f
    expect 2 "restart: .*/r/checkpoint\.bin: corrupt checkpoint \(the checksum does not match" \
      "$xefg" run --restart "$dir/r" --set time.max_steps=0
    patch_checkpoint "$dir/r/checkpoint.bin" particles 7 B 0x7f fix
    "$py" -c "import struct,sys; x=struct.unpack_from('=d', open(sys.argv[1],'rb').read(), int(sys.argv[2]))[0]; assert abs(x) > 1e300, x" \
      "$dir/r/checkpoint.bin" "$(section_offset "$dir/r/checkpoint.bin" particles)" || fail "the patch did not move particle 0 to about 1e300"
    patch_checkpoint "$dir/r/checkpoint.bin" run 4 q 7 fix  # another particle count
    expect 2 "restart: .*/r/checkpoint\.bin is not a checkpoint of this scene's" \
      "$xefg" run --restart "$dir/r" --set time.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    truncate -s -1 "$dir/r/checkpoint.bin"
    expect 2 "corrupt checkpoint \(the payload is [0-9]+ bytes, the header says [0-9]+: truncated" \
      "$xefg" run --restart "$dir/r" --set time.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set time.max_steps=0 ;;
  # R00c: a restart's counts are cumulative like its steps, and equal the uninterrupted run's.
  hostile_guard_sph_restart_counts)
    expect 0 "status ok" "$xefg" run "$scenes/sph.toml" --out "$dir/whole" --set time.checkpoint_every=10 \
      --set output.vtk=false
    sph_checkpoint
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set time.max_steps=0
    "$py" - "$dir/whole/summary.json" "$dir/r/summary.json" <<'PY' || fail "the restart's counts differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for key in ("steps", "rhs_evaluations", "steps_stability_limited", "steps_accuracy_limited",
            "error_test_failures", "last_step_s"):
    assert a[key] == b[key], (key, a[key], b[key])
assert a["steps"] > 40, a["steps"]
PY
    ;;
  # R05: a restart of a completed run has nothing to do and leaves the run as it was.
  hostile_guard_sph_restart_completed)
    expect 0 "status ok" "$xefg" run "$scenes/sph.toml" --out "$dir/r" --set time.checkpoint_every=10
    cp "$dir/r/summary.json" "$dir/summary.json"
    cp "$dir/r/energy.csv" "$dir/energy.csv"
    cp "$dir/r/checkpoint.bin" "$dir/checkpoint.bin"
    frames=$(ls "$dir/r"/*.vtp | wc -l)
    expect 0 "nothing to do" "$xefg" run --restart "$dir/r"
    same_file "$dir/energy.csv" "$dir/r/energy.csv"
    same_file "$dir/checkpoint.bin" "$dir/r/checkpoint.bin"
    [ "$(ls "$dir/r"/*.vtp | wc -l)" = "$frames" ] || fail "the restart wrote frames"
    "$py" - "$dir/summary.json" "$dir/r/summary.json" <<'PY' || fail "the summary is not the completed run's"
import json, math, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert b["status"] == "ok", b.get("error")
for key in ("particles", "steps", "end_time_s", "rhs_evaluations", "last_step_s", "energy_drift_rel",
            "fragments", "diagnostics"):
    assert a[key] == b[key], (key, a[key], b[key])
for key in ("particle_steps_per_s", "pair_interactions_per_s"):  # no 0/0 rates
    assert b[key] is None or math.isfinite(b[key]), (key, b[key])
PY
    ;;
  # R17: a restart whose time.end precedes the checkpoint is an input error.
  hostile_guard_sph_restart_end_before_checkpoint)
    sph_checkpoint
    cp "$dir/r/summary.json" "$dir/summary.json"
    expect 2 "restart: time\.end = 0\.001 s precedes the time t = 0\.0[0-9]+ s of the checkpoint .*/r/checkpoint\.bin" \
      "$xefg" run --restart "$dir/r" --set time.end=0.001 --set time.max_steps=0 ;;
  # S21: an overflowing kinetic energy fails the run, naming it.
  hostile_guard_sph_infinite_energy)
    expect 1 "status failed" "$xefg" run "$scenes/sph-v1e300.toml" --out "$dir/o"
    [ "$(json_get "$dir/o/summary.json" "s['status']")" = failed ] || fail "summary.json is not failed"
    json_get "$dir/o/summary.json" "s['error']" | grep -q "the kinetic energy is not finite at t = 0 s" ||
      fail "the error does not name the kinetic energy: $(json_get "$dir/o/summary.json" "s['error']")" ;;
  # S31, S31b, S31c: no pairs is no failure; the closest-pair distance is null.
  hostile_guard_sph_no_pairs)
    for variant in "--set sph.kernel_correction=true" "--set sph.kernel_correction=false"; do
      # shellcheck disable=SC2086
      expect 0 "status ok" "$xefg" run "$scenes/sph-one.toml" --out "$dir/one" \
        --set 'block[0].box=[0.0,0.0,0.02,0.02]' $variant
      [ "$(json_get "$dir/one/summary.json" "s['particles']")" = 1 ] || fail "not a single particle"
      [ "$(json_get "$dir/one/summary.json" "s['diagnostics']['min_pair_distance_m']")" = None ] ||
        fail "min_pair_distance_m is not null"
    done
    expect 0 "status ok" "$xefg" run "$scenes/sph-one.toml" --out "$dir/two" \
      --set 'block=[{kind="fluid",box=[0.0,0.0,0.02,0.02]},{kind="fluid",box=[1.0,1.0,1.02,1.02]}]'
    [ "$(json_get "$dir/two/summary.json" "s['diagnostics']['min_pair_distance_over_d0']")" = None ] ||
      fail "min_pair_distance_over_d0 is not null" ;;
  # S28, S28c: a fixed time.step above the stable step fails at step 1 too.
  hostile_guard_sph_fixed_step_checked_at_step_1)
    expect 1 "status failed" "$xefg" run "$scenes/sph-bigstep.toml" --out "$dir/s28"
    json_get "$dir/s28/summary.json" "s['error']" | grep -Eq "time\.step = 0\.01 s exceeds the stable step .* at step 1," ||
      fail "S28: $(json_get "$dir/s28/summary.json" "s['error']")"
    expect 1 "status failed" "$xefg" run "$scenes/sph.toml" --out "$dir/s28c" --set time.step=0.05 \
      --set time.end=0.05 --set time.output_interval=0.05
    json_get "$dir/s28c/summary.json" "s['error']" | grep -Eq "time\.step = 0\.05 s exceeds the stable step .* at step 1," ||
      fail "S28c: $(json_get "$dir/s28c/summary.json" "s['error']")" ;;
  # S30: an output interval giving ten million frames is refused before the first.
  hostile_guard_sph_output_frames)
    expect 2 "time\.output_interval = 1e-07 s gives about 10000000 output frames up to time\.end = 1 s, more than 10000" \
      "$xefg" run "$scenes/sph-one.toml" --out "$dir/o" --set sph.spacing=0.1 --set time.output_interval=1e-7 \
      --set time.end=1
    ! ls "$dir/o"/*.vtp > /dev/null 2>&1 || fail "frames were written" ;;
  # F17: explicit forging over 1000 s (about 1e9 steps) is refused at the start.
  hostile_guard_explicit_duration)
    expect 2 "dynamics\.duration = 1000 s needs about [0-9.]+e\+[0-9]+ explicit steps of .* more than 1e\+08" \
      "$xefg" run "$scenes/ups.toml" --out "$dir/o" --set dynamics.driver=explicit --set dynamics.duration=1000 ;;
  *)
    fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
