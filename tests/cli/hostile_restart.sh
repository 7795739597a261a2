#!/usr/bin/env bash
# CLI cases of issue 27 (hostile user): the restart and signal reproducers of
# tests/scenes/hostile/cases.tsv that behaved as documented and need a set-up run first (the
# bugs among them are in hostile_guard.sh and hostile_folder.sh). Each case makes the row's
# set-up, runs its command and checks the exit code, the message and the files left.
# Usage: hostile_restart.sh XEFG SRC WORK CASE. Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
scenes="$hostile/scenes"
forging="$src/apps/forging"
# sph_checkpointed DIR [SETS...]: sph-one stopped after 20 steps with a checkpoint.
sph_checkpointed() {
  local out=$1; shift
  expect 0 "status ok" "$xefg" run "$scenes/sph-one.toml" --out "$out" --set time.checkpoint_every=10 \
    --set time.max_steps=20 --set output.vtk=false "$@"
  [ -f "$out/checkpoint.bin" ] || fail "no SPH checkpoint in $out"
}
# ups_checkpointed DIR [SETS...]: the 4 x 6 upsetting stopped after 2 steps (a max_steps stop
# leaves a checkpoint).
ups_checkpointed() {
  local out=$1; shift
  expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$out" --set steps.max_steps=2 "$@"
  [ -f "$out/checkpoint.bin" ] || fail "no forging checkpoint in $out"
}
# status DIR: the status in DIR/summary.json.
status() { json_get "$1/summary.json" "s['status']"; }
# signalled SIGNAL FILE DIR ARGS...: runs xefg run ARGS... into DIR in the background, sends
# SIGNAL once DIR holds FILE, and checks the exit code 128 + signal and a failed summary.json
# that says it was interrupted, with no temporaries left.
signalled() {
  local signal=$1 file=$2 out=$3; shift 3
  "$xefg" run "$@" --out "$out" > "$dir/run.txt" 2>&1 &
  local pid=$!
  for _ in $(seq 1000); do [ -e "$out/$file" ] && break; sleep 0.02; done
  [ -e "$out/$file" ] || { kill -KILL $pid; fail "no $file after 20 s: $(tail -2 "$dir/run.txt")"; }
  kill -"$signal" $pid
  wait $pid
  local code=$? want=130
  [ "$signal" = TERM ] && want=143
  [ "$code" -eq "$want" ] || fail "exit $code after SIG$signal, expected $want: $(tail -2 "$dir/run.txt")"
  [ "$(status "$out")" = failed ] || fail "no failed summary.json after SIG$signal"
  json_get "$out/summary.json" "s['error']" | grep -q "interrupted (SIGINT or SIGTERM)" ||
    fail "the summary does not say interrupted: $(json_get "$out/summary.json" "s['error']")"
  [ -z "$(find "$out" -name '*.tmp.*')" ] || fail "temporaries left: $(find "$out" -name '*.tmp.*')"
}
case "$case" in
  # R01: a folder without run.json (the user's notes in it) is not a run folder.
  hostile_restart_no_run_json)
    mkdir -p "$dir/r01" && echo x > "$dir/r01/notes"
    expect 2 "^error: --restart .*/r01: no run.json there \(not an xefg run folder\)" "$xefg" run --restart "$dir/r01"
    [ "$(ls -A "$dir/r01")" = notes ] || fail "the folder changed: $(ls -A "$dir/r01")" ;;
  # R11: a folder that does not exist.
  hostile_restart_no_such_folder)
    expect 2 "^error: --restart .*/does-not-exist: no run.json there \(not an xefg run folder\)" \
      "$xefg" run --restart "$dir/does-not-exist"
    [ ! -e "$dir/does-not-exist" ] || fail "the restart created the folder" ;;
  # R02: a completed run without checkpoints (base-sph-one) has nothing to restart from.
  hostile_restart_no_checkpoint)
    expect 0 "status ok" "$xefg" run "$scenes/sph-one.toml" --out "$dir/base-sph-one" --set output.vtk=false
    [ ! -e "$dir/base-sph-one/checkpoint.bin" ] || fail "the set-up wrote a checkpoint"
    cp "$dir/base-sph-one/summary.json" "$dir/summary.before"
    expect 2 "^error: restart: no checkpoint .*/base-sph-one/checkpoint\.bin \(set time\.checkpoint_every\)" \
      "$xefg" run --restart "$dir/base-sph-one"
    cmp -s "$dir/summary.before" "$dir/base-sph-one/summary.json" || fail "the refused restart changed summary.json" ;;
  # R03: a checkpoint cut to 100 bytes.
  hostile_restart_truncated_checkpoint)
    sph_checkpointed "$dir/r03"
    truncate -s 100 "$dir/r03/checkpoint.bin"
    unchanged_restart "$dir/r03" \
      "^error: restart: .*/r03/checkpoint\.bin: corrupt checkpoint \(the payload is 72 bytes, the header says [0-9]+: truncated or extended\)" ;;
  # R03b: an empty checkpoint.
  hostile_restart_empty_checkpoint)
    sph_checkpointed "$dir/r03b"
    : > "$dir/r03b/checkpoint.bin"
    unchanged_restart "$dir/r03b" "^error: restart: .*/r03b/checkpoint\.bin is not the checkpoint of an SPH run" ;;
  # R05b: a restart of a completed upsetting run: exit 0, the results as they were.
  hostile_restart_completed_upsetting)
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r05b" --set output.checkpoint_every=5
    [ "$(json_get "$dir/r05b/summary.json" "s['completed']")" = True ] || fail "the set-up did not complete"
    cp "$dir/r05b/force.csv" "$dir/force.before" && cp "$dir/r05b/summary.json" "$dir/summary.before"
    ls -A "$dir/r05b" | sort > "$dir/files.before"
    expect 0 "status ok  method fem-q4" "$xefg" run --restart "$dir/r05b"
    cmp -s "$dir/force.before" "$dir/r05b/force.csv" || fail "force.csv changed"
    ls -A "$dir/r05b" | sort | diff -q - "$dir/files.before" > /dev/null || fail "the files changed: $(ls -A "$dir/r05b")"
    /usr/bin/python3 - "$dir/summary.before" "$dir/r05b/summary.json" <<'PY' || fail "the summary is not the completed run's"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert b["status"] == "ok" and b["completed"], (b["status"], b["completed"])
for key in ("steps", "final_force", "n_dofs", "reduction_reached", "iterations"):
    assert a[key] == b[key], (key, a[key], b[key])
PY
    ;;
  # R07: --set sph.spacing on a restart is refused: the checkpoint fixes the particles.
  hostile_restart_set_spacing_refused)
    sph_checkpointed "$dir/r07"
    unchanged_restart "$dir/r07" \
      "^error: --restart .*/r07: key 'sph\.spacing' = 0\.05 \(the run's 0\.02\) differ from the run, and the checkpoint fixes them" \
      --set sph.spacing=0.05 --set time.max_steps=0 ;;
  # R07b: --set sph.kernel (with sph.cslh) was accepted; now both are fixed keys, and the
  # message names both. sph.kernel alone is named alone.
  hostile_restart_set_kernel_refused)
    sph_checkpointed "$dir/r07b"
    unchanged_restart "$dir/r07b" \
      "^error: --restart .*/r07b: key 'sph\.cslh' = 3\.0 \(the run's .*\), key 'sph\.kernel' = \"cubic_spline\" \(the run's \"wendland_c2\"\) differ from the run" \
      --set sph.kernel=cubic_spline --set sph.cslh=3.0 --set time.max_steps=0
    unchanged_restart "$dir/r07b" \
      "key 'sph\.kernel' = \"cubic_spline\" \(the run's \"wendland_c2\"\) differ from the run, and the checkpoint fixes them" \
      --set sph.kernel=cubic_spline --set time.max_steps=0 ;;
  # R09: an SPH checkpoint.bin copied into a forging run folder.
  hostile_restart_sph_checkpoint_in_forging)
    sph_checkpointed "$dir/sph"
    ups_checkpointed "$dir/r09"
    cp "$dir/sph/checkpoint.bin" "$dir/r09/checkpoint.bin"
    unchanged_restart "$dir/r09" "^error: restart: .*/r09/checkpoint\.bin is not the checkpoint of a forming run" \
      --set steps.max_steps=0 ;;
  # R09b: a forging checkpoint.bin copied into an SPH run folder.
  hostile_restart_forging_checkpoint_in_sph)
    ups_checkpointed "$dir/ups"
    sph_checkpointed "$dir/r09b"
    cp "$dir/ups/checkpoint.bin" "$dir/r09b/checkpoint.bin"
    unchanged_restart "$dir/r09b" "^error: restart: .*/r09b/checkpoint\.bin is not the checkpoint of an SPH run" \
      --set time.max_steps=0 ;;
  # R09c: a ring-compression checkpoint (4 x 4 ring) in an upsetting folder (4 x 6 billet): the
  # checkpoint's header names its app (framework/io/checkpoint.hpp).
  hostile_restart_ring_checkpoint_in_upsetting)
    expect 0 "status ok" "$xefg" run "$forging/ring-compression.toml" --out "$dir/ring" --set mesh.nr=4 \
      --set mesh.nz=4 --set steps.max_steps=2
    ups_checkpointed "$dir/r09c"
    cp "$dir/ring/checkpoint.bin" "$dir/r09c/checkpoint.bin"
    unchanged_restart "$dir/r09c" "^error: restart: .*/r09c/checkpoint\.bin is the checkpoint of the app 'ring-compression', not of this scene's app 'upsetting'" \
      --set steps.max_steps=0 ;;
  # R12: a forging restart across remaps (every 3 steps; stopped at step 7) ends as the
  # uninterrupted run: force.csv, the .pvd series and the last .vtu are byte-identical.
  hostile_restart_forging_across_remap)
    remap=(--set remap.every_steps=3 --set remap.spacing=2.0 --set output.checkpoint_every=1)
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r12" "${remap[@]}"
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r12b" "${remap[@]}" --set steps.max_steps=7
    [ "$(json_get "$dir/r12b/summary.json" "len(s['remaps'])")" = 2 ] || fail "the stopped run did not remap twice"
    expect 0 "status ok  method fem-q4" "$xefg" run --restart "$dir/r12b" --set steps.max_steps=0
    [ "$(json_get "$dir/r12b/summary.json" "len(s['remaps'])")" -gt 2 ] || fail "the continuation did not remap"
    last=$(ls "$dir/r12" | grep -E '^forming_[0-9]+\.vtu$' | sort -t_ -k2 -n | tail -1)
    for f in force.csv forming.pvd "$last"; do
      cmp -s "$dir/r12/$f" "$dir/r12b/$f" || fail "$f differs from the uninterrupted run's"
    done ;;
  # R13: an explicit-dynamics forging restart (stopped at step 5) ends as the uninterrupted run.
  hostile_restart_explicit_forging)
    dyn=(--set dynamics.driver=explicit --set dynamics.mass_scaling=1e6 --set dynamics.duration=0.01)
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r13" "${dyn[@]}"
    expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$dir/r13b" "${dyn[@]}" --set steps.max_steps=5
    [ "$(json_get "$dir/r13b/summary.json" "s['completed']")" = False ] || fail "the stopped run completed"
    expect 0 "status ok  method fem-q4" "$xefg" run --restart "$dir/r13b" --set steps.max_steps=0
    [ "$(json_get "$dir/r13b/summary.json" "s['driver']")" = explicit ] || fail "the continuation is not explicit"
    for f in force.csv forming.pvd; do
      cmp -s "$dir/r13/$f" "$dir/r13b/$f" || fail "$f differs from the uninterrupted run's"
    done ;;
  # R15: --set method.type=efg (with bc.method) on a forging restart is refused.
  hostile_restart_set_method_refused)
    ups_checkpointed "$dir/r15"
    unchanged_restart "$dir/r15" \
      "^error: --restart .*/r15: key 'bc\.method' = \"transformation\" \(the run's \"direct\"\), .*key 'method\.type' = \"efg\" \(the run's \"fem-q4\"\)" \
      --set method.type=efg --set bc.method=transformation --set steps.max_steps=0 ;;
  # R16: --set material.E on a forging restart was accepted; now a fixed key, refused.
  hostile_restart_set_material_refused)
    ups_checkpointed "$dir/r16"
    unchanged_restart "$dir/r16" \
      "^error: --restart .*/r16: key 'material\.E' = 1000\.0 \(the run's 200000\.0\) differ from the run, and the checkpoint fixes them" \
      --set material.E=1000 --set steps.max_steps=0 ;;
  # R18: a particle leaves the domain (a failed run with its checkpoint); a restart with a
  # larger domain.hi was accepted, now the checkpoint fixes the domain: refused.
  hostile_restart_after_domain_exit)
    expect 1 "status failed" "$xefg" run "$scenes/sph-fly.toml" --out "$dir/r18" --set time.checkpoint_every=5 \
      --set output.vtk=false
    json_get "$dir/r18/summary.json" "s['error']" | grep -Eq "SPH: particle [0-9]+ left the domain at step" ||
      fail "the failure does not name the particle: $(json_get "$dir/r18/summary.json" "s['error']")"
    # The domain is a check, not physics: a restart may widen it (documented end: exit 0).
    expect 0 "status ok" "$xefg" run --restart "$dir/r18" --set 'domain.hi=[100.0, 100.0]' ;;
  # G01: SIGINT during an SPH run (dam break, a frame every 0.002 s).
  hostile_restart_sigint_sph)
    signalled INT particles_0.vtp "$dir/g01" "$src/apps/sph/dam-break.toml" --set sph.spacing=0.02 \
      --set time.output_interval=0.002 ;;
  # G03, G05: SIGINT during upsetting once it has a checkpoint, then --restart completes it.
  hostile_restart_sigint_upsetting_then_restart)
    signalled INT checkpoint.bin "$dir/g03" "$forging/upsetting-tied.toml" --set mesh.nr=12 --set mesh.nz=18 \
      --set output.checkpoint_every=2
    expect 0 "status ok  method fem-q4" "$xefg" run --restart "$dir/g03"
    [ "$(status "$dir/g03")" = ok ] || fail "the restart's summary is not ok"
    [ "$(json_get "$dir/g03/summary.json" "s['completed']")" = True ] || fail "the restart did not complete the run" ;;
  # G04: SIGTERM during the wheel forging.
  hostile_restart_sigterm_wheel)
    signalled TERM forming_0.vtu "$dir/g04" "$forging/wheel-forging.toml" --set mesh.nr=18 --set mesh.nz=8 \
      --set remap.spacing=7 ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
