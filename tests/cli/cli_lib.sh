# Shared by the CLI case scripts (robustness.sh, hostile_*.sh): a fresh work folder per case,
# fail, and expect CODE REGEX command... (runs, checks the exit code and that the output
# matches). The caller sets xefg, src, work and case before sourcing this file.
dir="$work/$case"
rm -rf "$dir" && mkdir -p "$dir"
hostile="$src/tests/scenes/hostile"  # the hostile-user reproducers (copied from shared/hostile)
fail() { echo "FAIL $case: $*"; echo "0 passed, 1 failed"; exit 1; }
expect() {
  local code=$1 regex=$2; shift 2
  "$@" > "$dir/out.txt" 2>&1
  local got=$?
  [ "$got" -eq "$code" ] || fail "exit $got, expected $code: $(head -c 600 "$dir/out.txt")"
  grep -Eq -- "$regex" "$dir/out.txt" || fail "output does not match '$regex': $(head -c 600 "$dir/out.txt")"
}
# json_get FILE EXPR: prints a Python expression of the parsed JSON `s` (e.g. s['status']).
json_get() { /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print($2)" "$1"; }
# unchanged_restart DIR REGEX ARGS...: a restart refused with exit 2 and REGEX, leaving DIR's
# files (summary.json, checkpoint.bin) as they were (hostile_restart.sh, checkpoint_format.sh).
unchanged_restart() {
  local out=$1 regex=$2; shift 2
  cp "$out/summary.json" "$dir/summary.before" && cp "$out/checkpoint.bin" "$dir/checkpoint.before"
  ls -A "$out" | sort > "$dir/files.before"
  expect 2 "$regex" "$xefg" run --restart "$out" "$@"
  cmp -s "$dir/summary.before" "$out/summary.json" || fail "the refused restart changed summary.json"
  cmp -s "$dir/checkpoint.before" "$out/checkpoint.bin" || fail "the refused restart changed checkpoint.bin"
  ls -A "$out" | sort | diff -q - "$dir/files.before" > /dev/null || fail "the refused restart changed the files: $(ls -A "$out")"
}
# skip_without_petsc: prints SKIPPED and ends the case when xefg was built without PETSc.
skip_without_petsc() {
  if ! "$xefg" list 2> /dev/null | grep -q "petsc-cg-gamg"; then
    echo "SKIPPED: xefg was built without PETSc (XEFG_PETSC=OFF)"
    exit 0
  fi
}
