#!/usr/bin/env bash
# CLI robustness cases (issue 10, "Robustness"): each reproduces a finding of trying the CLI as
# a hostile new user, and checks the exit code and the message. Usage: robustness.sh XEFG SRC
# WORK CASE. Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
q4="$src/apps/cantilever/fem-q4.toml"
study_file() {  # a tiny study of the Q4 cantilever; $1 holds extra top-level lines, $2 variants
  cat > "$dir/study.toml" <<TOML
scene = "$q4"
$1
[levels]
"mesh.nx" = [4, 8]
"mesh.ny" = [1, 2]
$2
TOML
}
case "$case" in
  parse_error_exit_2)
    expect 2 "scene is required|required" "$xefg" run
    expect 2 "subcommand is required" "$xefg" bogus
    expect 2 "--nope" "$xefg" run "$q4" --nope ;;
  out_is_a_file)
    touch "$dir/file"
    expect 2 "output directory '.*file' is a file" "$xefg" run "$q4" --out "$dir/file" ;;
  out_cannot_be_created)
    expect 2 "output directory '/proc/xefg-out' cannot be created" "$xefg" run "$q4" --out /proc/xefg-out ;;
  unknown_simd_value)
    expect 2 "XEFG_SIMD = 'avx512' is not one of" env XEFG_SIMD=avx512 "$xefg" run "$q4" --out "$dir/o" ;;
  simd_recorded)
    expect 0 "status ok" env XEFG_SIMD=sse2 "$xefg" run "$q4" --out "$dir/o"
    grep -q '"simd": "sse2"' "$dir/o/summary.json" || fail "summary.json does not record simd sse2" ;;
  inf_is_refused)
    expect 2 "key 'load.P' must be a finite number, got inf" "$xefg" run "$q4" --out "$dir/o" --set load.P=inf
    expect 2 "must be a finite number, got inf" "$xefg" run "$q4" --out "$dir/o" --set material.E=inf ;;
  non_finite_is_failure)
    expect 1 "non-finite results .*extreme" "$xefg" run "$q4" --out "$dir/o" --set material.E=1e-300
    grep -q '"status": "failed"' "$dir/o/summary.json" || fail "summary.json is not failed"
    if grep -q 'null' "$dir/o/summary.json"; then
      grep -q '"error": "non-finite' "$dir/o/summary.json" || fail "null in summary.json without the diagnostic"
    fi ;;
  extreme_scale_keeps_relative_errors)
    expect 0 "status ok" "$xefg" run "$q4" --out "$dir/o" --set material.E=1e200
    /usr/bin/python3 - "$dir/o/summary.json" <<'PY' || fail "E = 1e200 lost the relative error"
import json, sys
s = json.load(open(sys.argv[1]))
assert abs(s["errors"]["l2_rel"] - 0.0281145172926) < 1e-8, s["errors"]
assert s["errors"]["relative_to"] == "exact"
PY
    ;;
  run_owns_its_folder)
    expect 0 "status ok" "$xefg" run "$q4" --out "$dir/o"
    [ -f "$dir/o/cantilever.vtu" ] || fail "no cantilever.vtu"
    touch "$dir/o/.cantilever.vtu.tmp.12345"
    expect 0 "cleared the earlier run" "$xefg" run "$q4" --out "$dir/o" --set output.vtk=false
    [ ! -e "$dir/o/cantilever.vtu" ] || fail "the previous run's cantilever.vtu is still there"
    [ ! -e "$dir/o/.cantilever.vtu.tmp.12345" ] || fail "a stale temporary is still there"
    echo "notes" > "$dir/o/my_notes.txt"
    expect 2 "holds files that are not an xefg run's .*--force" "$xefg" run "$q4" --out "$dir/o"
    expect 0 "status ok" "$xefg" run "$q4" --out "$dir/o" --force
    [ ! -e "$dir/o/my_notes.txt" ] || fail "--force did not clear the folder"
    # A folder that holds no xefg run: a user's CSV there is not ours, so it is refused, not cleared.
    mkdir -p "$dir/data" && echo "x,y" > "$dir/data/measurements.csv"
    expect 2 "holds files that are not an xefg run's .*measurements.csv" "$xefg" run "$q4" --out "$dir/data"
    [ -f "$dir/data/measurements.csv" ] || fail "a user's CSV was deleted" ;;
  failed_run_replaces_old_summary)
    expect 0 "status ok" "$xefg" run "$q4" --out "$dir/o"
    expect 1 "status failed" "$xefg" run "$q4" --out "$dir/o" --set method.type=fem-t3 --set bc.method=nitsche \
      --set bc.nitsche_factor=1e-300 --set material.E=1e-300
    grep -q '"status": "failed"' "$dir/o/summary.json" || fail "the old ok summary is still there"
    [ ! -e "$dir/o/cantilever.vtu" ] || fail "the old cantilever.vtu is beside the failed summary" ;;
  interrupt_writes_failed_summary)
    # ~0.9 M dofs: the solve takes seconds; interrupt once the run has started (its folder exists).
    "$xefg" run "$q4" --out "$dir/o" --set mesh.nx=1500 --set mesh.ny=300 > "$dir/out.txt" 2>&1 &
    pid=$!
    for _ in $(seq 100); do [ -d "$dir/o" ] && break; sleep 0.05; done
    sleep 0.5
    kill -INT $pid
    wait $pid
    code=$?
    [ "$code" -eq 130 ] || fail "exit $code after SIGINT, expected 130: $(cat "$dir/out.txt")"
    grep -q '"status": "failed"' "$dir/o/summary.json" || fail "no failed summary.json after SIGINT"
    grep -q 'interrupted' "$dir/o/summary.json" || fail "the summary does not say interrupted" ;;
  study_shell_injection)
    study_file "title = \"it's; touch $dir/pwned; echo\"" '[[variant]]
label = "Q4"'
    expect 0 "work_precision.png" "$xefg" study "$dir/study.toml" --out "$dir/it's out"
    [ ! -e "$dir/pwned" ] || fail "the title ran a shell command"
    [ -f "$dir/it's out/work_precision.png" ] || fail "no chart in a folder with an apostrophe" ;;
  study_label_is_not_a_path)
    study_file "" '[[variant]]
label = "../../x"'
    expect 2 "study.toml:[0-9]+:[0-9]+: variant label '../../x' names a run folder" "$xefg" study "$dir/study.toml" --out "$dir/o"
    study_file "" '[[variant]]
label = "/abs"'
    expect 2 "variant label '/abs' names a run folder" "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_duplicate_labels)
    study_file "" '[[variant]]
label = "Q4"
[[variant]]
label = "Q4"'
    expect 2 "variant label 'Q4' is used twice" "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_unknown_variant_key)
    study_file "" '[[variant]]
label = "Q4"
sets = ["mesh.nx=2"]'
    expect 2 "study.toml:[0-9]+:[0-9]+: unknown key 'sets' in \[\[variant\]\].*did you mean 'set'" "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_unknown_y_key)
    study_file 'y = ["errors.energy_rell"]' ""
    expect 2 "y key 'errors.energy_rell' is in no run's summary.*did you mean 'errors.energy_rel'" "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_empty_levels)
    cat > "$dir/study.toml" <<TOML
scene = "$q4"
[levels]
TOML
    expect 2 "\[levels\] is empty" "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_bad_set_names_the_study)
    study_file "" '[[variant]]
label = "Q4"
set = ["mesh.nx"]'
    expect 2 "study.toml:[0-9]+:[0-9]+: \[\[variant\]\] 'Q4', set: " "$xefg" study "$dir/study.toml" --out "$dir/o" ;;
  study_failed_chart_is_not_announced)
    study_file "" ""
    expect 0 "wrote .*study.csv \(2 runs" env PYTHON=/bin/false "$xefg" study "$dir/study.toml" --out "$dir/o"
    if grep -q "wrote .*work_precision.png" "$dir/out.txt"; then fail "a failed chart was announced"; fi ;;
  size_guard)
    expect 2 "structured mesh of 100000 x 100000 Q4 cells: about 1e\+10 nodes .* above the memory limit" \
      "$xefg" run "$q4" --out "$dir/o" --set mesh.nx=100000 --set mesh.ny=100000
    expect 2 "above the memory limit of 1 MB" env XEFG_MAX_MEMORY_MB=1 "$xefg" run "$q4" --out "$dir/o" --set mesh.nx=400
    expect 0 "status ok" env XEFG_MAX_MEMORY_MB=1 "$xefg" run "$q4" --out "$dir/o" ;;
  huge_value_is_not_echoed)
    { echo 'app = "cantilever"'; printf 'model = "'; head -c 2000000 /dev/zero | tr '\0' 'x'; echo '"'; } > "$dir/huge.toml"
    expect 2 "is not one of" "$xefg" run "$dir/huge.toml" --out "$dir/o"
    [ "$(wc -c < "$dir/out.txt")" -lt 2000 ] || fail "the message echoes the 2 MB value ($(wc -c < "$dir/out.txt") bytes)" ;;
  methods_offered_run)
    # A 2D app offers only 2D methods: fem-h8 is unknown there, not an internal error.
    expect 2 "unknown method 'fem-h8'; known: efg, fem-q4" "$xefg" run "$q4" --out "$dir/o" --set method.type=fem-h8
    "$xefg" describe cantilever > "$dir/describe.txt" 2>&1
    if grep -q "fem-h8" "$dir/describe.txt"; then fail "describe cantilever offers fem-h8"; fi
    grep -q "fem-h8" <("$xefg" describe solid) || fail "describe solid does not offer fem-h8"
    # The thick cylinder runs every 2D method it offers, EFG included.
    expect 0 "status ok  method efg" "$xefg" run "$src/apps/thick_cylinder/fem-q4.toml" --out "$dir/o" \
      --set method.type=efg --set bc.method=lagrange ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
