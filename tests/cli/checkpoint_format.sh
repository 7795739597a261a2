#!/usr/bin/env bash
# CLI cases of issue 28, point 5: the one checkpoint format (framework/io/checkpoint.hpp). Each
# case writes a real checkpoint (an SPH or an upsetting run), damages or swaps it, and checks that
# the restart is refused with exit 2, a message naming the file and the reason, and the run
# folder left as it was. The file is read and patched by checkpoint_tool.py, which parses the
# documented layout on its own. Usage: checkpoint_format.sh XEFG SRC WORK CASE.
# Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
scenes="$hostile/scenes"
py=/usr/bin/python3
tool="$(dirname "$0")/checkpoint_tool.py"
# sph_checkpointed SCENE DIR: the scene stopped after 20 steps with a checkpoint.
sph_checkpointed() {
  expect 0 "status ok" "$xefg" run "$1" --out "$2" --set time.checkpoint_every=10 --set time.max_steps=20 \
    --set output.vtk=false
  [ -f "$2/checkpoint.bin" ] || fail "no SPH checkpoint in $2"
}
# ups_checkpointed DIR: the 4 x 6 upsetting stopped after 2 steps (a max_steps stop checkpoints).
ups_checkpointed() {
  expect 0 "status ok" "$xefg" run "$scenes/ups.toml" --out "$1" --set steps.max_steps=2
  [ -f "$1/checkpoint.bin" ] || fail "no forging checkpoint in $1"
}
header() { "$py" "$tool" header "$1" | sed -n "s/^$2=//p"; }

case "$case" in
  # The header names what wrote the file: the kind of run, the app, the scene hash that
  # run.json keeps (one hash of the scene's bytes for both), and the build.
  ckpt_header_names_the_run)
    sph_checkpointed "$scenes/sph-one.toml" "$dir/s"
    [ "$(header "$dir/s/checkpoint.bin" kind)" = sph ] || fail "kind $(header "$dir/s/checkpoint.bin" kind)"
    [ "$(header "$dir/s/checkpoint.bin" app)" = sph ] || fail "app $(header "$dir/s/checkpoint.bin" app)"
    [ "$(header "$dir/s/checkpoint.bin" scene_hash)" = "$(json_get "$dir/s/run.json" "s['scene_fnv1a64']")" ] ||
      fail "the scene hash is not run.json's"
    header "$dir/s/checkpoint.bin" build_id | grep -Eq "^xefg plugin ABI [0-9]+, (gcc|clang) " || fail "no build id"
    sections=$("$py" "$tool" sections "$dir/s/checkpoint.bin" | awk '{print $1}' | tr '\n' ' ')
    [ "$sections" = "run particles " ] || fail "SPH sections: $sections"
    ups_checkpointed "$dir/u"
    [ "$(header "$dir/u/checkpoint.bin" kind)" = forming ] || fail "kind $(header "$dir/u/checkpoint.bin" kind)"
    [ "$(header "$dir/u/checkpoint.bin" app)" = upsetting ] || fail "app $(header "$dir/u/checkpoint.bin" app)"
    sections=$("$py" "$tool" sections "$dir/u/checkpoint.bin" | awk '{print $1}' | tr '\n' ' ')
    [ "$sections" = "mesh forming solver record " ] || fail "forming sections: $sections" ;;
  # A flipped byte in the particles' state: the checksum refuses it; the good file restarts.
  ckpt_flipped_byte)
    sph_checkpointed "$scenes/sph-one.toml" "$dir/r"
    cp "$dir/r/checkpoint.bin" "$dir/good.bin"
    "$py" "$tool" patch "$dir/r/checkpoint.bin" particles 3 B 0x5a || fail "patching failed"
    cmp -s "$dir/good.bin" "$dir/r/checkpoint.bin" && fail "the patch changed nothing"
    unchanged_restart "$dir/r" "^error: restart: .*/r/checkpoint\.bin: corrupt checkpoint \(the checksum does not match the contents\)" \
      --set time.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set time.max_steps=0 ;;
  # Another format version (the checksum covers the payload, not the frame).
  ckpt_wrong_version)
    ups_checkpointed "$dir/r"
    "$py" "$tool" version "$dir/r/checkpoint.bin" 4 || fail "patching failed"
    unchanged_restart "$dir/r" "^error: restart: .*/r/checkpoint\.bin is a checkpoint of format version 4; this xefg reads version 5 \(run it again\)" \
      --set steps.max_steps=0 ;;
  # A checkpoint of the per-run format before this one (magic XEFGSPH1, version 4).
  ckpt_earlier_format)
    sph_checkpointed "$scenes/sph-one.toml" "$dir/r"
    printf 'XEFGSPH1\004\000\000\000' > "$dir/r/checkpoint.bin"
    unchanged_restart "$dir/r" "^error: restart: .*/r/checkpoint\.bin is a checkpoint of an earlier xefg \(format XEFGSPH1\); this xefg reads format version 5" \
      --set time.max_steps=0 ;;
  # The checkpoint of another scene: the same physics, but a scene file whose bytes differ (a
  # comment) — the hash that run.json keeps decides, as for the scene file of a restart.
  ckpt_other_scene)
    cp "$scenes/sph-one.toml" "$dir/a.toml"
    { echo "# another scene file"; cat "$scenes/sph-one.toml"; } > "$dir/b.toml"
    sph_checkpointed "$dir/a.toml" "$dir/a"
    sph_checkpointed "$dir/b.toml" "$dir/b"
    cp "$dir/a/checkpoint.bin" "$dir/b/checkpoint.bin"
    ha=$(json_get "$dir/a/run.json" "s['scene_fnv1a64']") hb=$(json_get "$dir/b/run.json" "s['scene_fnv1a64']")
    [ "$ha" != "$hb" ] || fail "the two scenes have one hash"
    unchanged_restart "$dir/b" "^error: restart: .*/b/checkpoint\.bin is the checkpoint of another scene \(its scene hash $ha, this scene's $hb\): a restart continues the run that wrote it" \
      --set time.max_steps=0 ;;
  # The checkpoint of another app: a forming checkpoint given to an SPH restart, and an
  # upsetting checkpoint whose header says another forming app.
  ckpt_other_app)
    ups_checkpointed "$dir/u"
    sph_checkpointed "$scenes/sph-one.toml" "$dir/s"
    cp "$dir/u/checkpoint.bin" "$dir/s/checkpoint.bin"
    unchanged_restart "$dir/s" "^error: restart: .*/s/checkpoint\.bin is not the checkpoint of an SPH run \(it is the checkpoint of a forming run\)" \
      --set time.max_steps=0
    "$py" "$tool" header-field "$dir/u/checkpoint.bin" app wheel-forging || fail "patching failed"
    unchanged_restart "$dir/u" "^error: restart: .*/u/checkpoint\.bin is the checkpoint of the app 'wheel-forging', not of this scene's app 'upsetting'" \
      --set steps.max_steps=0 ;;
  # A section this build does not read is refused, not skipped: its state would be lost.
  ckpt_unknown_section)
    ups_checkpointed "$dir/r"
    cp "$dir/r/checkpoint.bin" "$dir/good.bin"
    "$py" "$tool" add-section "$dir/r/checkpoint.bin" damage 16 || fail "patching failed"
    unchanged_restart "$dir/r" "^error: restart: .*/r/checkpoint\.bin: corrupt checkpoint \(section 'damage' is not one that a forming run of this xefg reads: a checkpoint of another layout\)" \
      --set steps.max_steps=0
    cp "$dir/good.bin" "$dir/r/checkpoint.bin"
    expect 0 "status ok" "$xefg" run --restart "$dir/r" --set steps.max_steps=0 ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
