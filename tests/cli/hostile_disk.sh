#!/usr/bin/env bash
# The hostile-user reproducers about the disk (shared/hostile: D02, D03 a full disk; G06 a rerun
# after SIGKILL). A full disk is a 160 kB tmpfs mounted for the case; where mounting is not
# allowed (not root), the case prints SKIPPED and CTest reports it skipped, not passed.
# Usage: hostile_disk.sh XEFG SRC WORK CASE.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
scenes="$hostile/scenes"
# full_disk: mounts a small tmpfs at $dir/full (unmounted when the case ends).
full_disk() {
  mkdir -p "$dir/full"
  if ! mount -t tmpfs -o size=160k tmpfs "$dir/full" 2> /dev/null; then
    echo "SKIPPED: cannot mount a tmpfs here (needs root)"; exit 0
  fi
  trap 'umount "$dir/full"' EXIT
}
case "$case" in
  hostile_disk_full_sph)
    # D02: frames fill the disk mid-run: exit 1, the cause named, nothing half-written.
    full_disk
    expect 1 "No space left on device" "$xefg" run "$scenes/sph-one.toml" --out "$dir/full/d02" \
      --set time.output_interval=0.0005 --set time.end=0.02
    left=$(find "$dir/full" -name '*.tmp.*' | head -3)
    [ -z "$left" ] || fail "temporaries left on the full disk: $left" ;;
  hostile_disk_full_forging)
    # D03: the forging run's frames and summary on a full disk: exit 1, the cause named.
    full_disk
    expect 1 "No space left on device" "$xefg" run "$scenes/ups.toml" --out "$dir/full/d03" \
      --set output.vtk_every=1 --set mesh.nr=10 --set mesh.nz=15
    left=$(find "$dir/full" -name '*.tmp.*' | head -3)
    [ -z "$left" ] || fail "temporaries left on the full disk: $left" ;;
  hostile_disk_rerun_after_sigkill)
    # G06: SIGKILL leaves a temporary in flight; the next run into the folder clears it and runs.
    "$xefg" run "$scenes/sph.toml" --out "$dir/g06" --set sph.spacing=0.01 --set time.output_interval=1e-5 \
      > "$dir/a.txt" 2>&1 &
    pid=$!
    for _ in $(seq 300); do [ -n "$(ls "$dir/g06" 2>/dev/null | grep vtp)" ] && break; sleep 0.02; done
    sleep 0.3
    kill -KILL $pid
    wait $pid 2> /dev/null
    expect 0 "status ok" "$xefg" run "$scenes/sph-one.toml" --out "$dir/g06"
    left=$(find "$dir/g06" -name '*.tmp.*' | head -3)
    [ -z "$left" ] || fail "stale temporaries after the rerun: $left"
    # Only the new run's frames remain: as many .vtp files as particles.pvd lists.
    frames=$(find "$dir/g06" -name 'particles_*.vtp' | wc -l)
    listed=$(grep -c "<DataSet" "$dir/g06/particles.pvd")
    [ "$frames" -eq "$listed" ] || fail "$frames frames on disk, particles.pvd lists $listed: the killed run's are left" ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
