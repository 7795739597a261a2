#!/usr/bin/env bash
# The mutation check (tests/README.md): applies each mutation patch of physics code to a
# scratch clone of the committed tree, rebuilds incrementally and runs the tests the patch
# names on its second line (`# tests: <ctest -R regex>`: its module's tests and the accuracy
# tests that cover it), printing per mutation "caught by" the tests that failed, or "MISSED".
# The selection is kept honest: a patch the selection misses is re-run against the whole
# unit, convergence and regression layers, and "MISSED BY ITS SELECTION" (caught by the full
# layers: widen its `# tests:` line) is a finding like a miss. Exit status 1 if any mutation
# is missed, missed by its selection, or does not apply or build.
#   scripts/mutation_check.sh                       every tests/mutations/*.patch
#   scripts/mutation_check.sh tests/mutations/03-*.patch
#   scripts/mutation_check.sh --full [patches]      the three whole layers for every patch
#   SCRATCH=/path JOBS=2 MUTATION_FULL=1 CMAKE_CXX_COMPILER_LAUNCHER=ccache scripts/mutation_check.sh
# Builds and tests run under `nice -n 10`. With the compiler cache and a scratch folder under
# the cache's base dir (. /work/ccache.env; SCRATCH=/work/wt/mutants) the first build is mostly
# cache hits; the test binaries are not relinked when only the shared library changes.
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
scratch="${SCRATCH:-/tmp/xefg-mutants}"
jobs="${JOBS:-2}"
full="${MUTATION_FULL:-0}"
if [ "${1:-}" = "--full" ]; then full=1; shift; fi
patches=("$@")
if [ ${#patches[@]} -eq 0 ]; then patches=("$repo"/tests/mutations/*.patch); fi
for i in "${!patches[@]}"; do patches[$i]="$(cd "$(dirname "${patches[$i]}")" && pwd)/$(basename "${patches[$i]}")"; done
layers='unit|convergence|regression'
quiet=(nice -n 10)
start_all=$SECONDS

mkdir -p "$scratch"
clone="$scratch/xefg"
if [ ! -d "$clone/.git" ]; then
  git clone -q "$repo" "$clone"
else
  git -C "$clone" fetch -q "$repo" HEAD && git -C "$clone" checkout -q -f FETCH_HEAD
fi
git -C "$clone" checkout -q -- . && git -C "$clone" clean -qfd
# The tests read ../shared/references next to the repository.
if [ -d "$repo/../shared" ] && [ ! -e "$scratch/shared" ]; then ln -s "$(cd "$repo/../shared" && pwd)" "$scratch/shared"; fi
build="$clone/build"
launcher=()
if [ -n "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER"); fi
"${quiet[@]}" cmake -S "$clone" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DXEFG_BUILD_BENCHMARKS=OFF \
  -DCMAKE_LINK_DEPENDS_NO_SHARED=ON "${launcher[@]}" > "$scratch/configure.log" 2>&1 ||
  { echo "configure failed: $scratch/configure.log"; exit 1; }
echo "building the unmutated tree ($build)"
"${quiet[@]}" ninja -C "$build" -j "$jobs" > "$scratch/build.log" 2>&1 || { echo "build failed: $scratch/build.log"; exit 1; }
echo "built in $((SECONDS - start_all)) s"

# The names of the tests that failed in a ctest log (its summary lines "  12 - name (Failed)";
# a parametrised test has "  # GetParam() = …" before the parenthesis).
failed_tests() { sed -n 's/^[[:space:]]*[0-9]\+ - \([^ ]*\) .*(.*)$/\1/p' "$1" | head -4 | paste -sd ' '; }

missed=0
for patch in "${patches[@]}"; do
  name="$(basename "$patch" .patch)"
  what="$(head -1 "$patch" | sed 's/^# //')"
  selection="$(sed -n '2s/^# tests: //p' "$patch")"
  log="$scratch/$name.log"
  start=$SECONDS
  git -C "$clone" checkout -q -- .
  if ! git -C "$clone" apply "$patch" 2> "$log"; then
    printf '%-44s DOES NOT APPLY (%s)\n' "$name" "$log"; missed=1; continue
  fi
  if ! "${quiet[@]}" ninja -C "$build" -j "$jobs" >> "$log" 2>&1; then
    printf '%-44s DOES NOT BUILD (%s)\n' "$name" "$log"; missed=1; continue
  fi
  how="selection"
  if [ "$full" = 1 ] || [ -z "$selection" ]; then
    how="full layers"
    (cd "$build" && "${quiet[@]}" ctest -L "$layers" -j "$jobs" --timeout 600) >> "$log" 2>&1
  else
    (cd "$build" && "${quiet[@]}" ctest -R "$selection" -j "$jobs" --timeout 600) >> "$log" 2>&1
  fi
  failed="$(failed_tests "$log")"
  if [ -z "$failed" ] && [ "$how" = selection ]; then
    # Honesty: the selection missed it; does the whole suite catch it?
    echo "--- full layers" >> "$log"
    (cd "$build" && "${quiet[@]}" ctest -L "$layers" -j "$jobs" --timeout 600) >> "$log" 2>&1
    failed="$(sed -n '/^--- full layers/,$p' "$log" | failed_tests /dev/stdin)"
    if [ -n "$failed" ]; then
      printf '%-44s MISSED BY ITS SELECTION, caught by the full layers: %s (%d s)  [%s]\n' "$name" "$failed" \
        $((SECONDS - start)) "$what"
      missed=1
      continue
    fi
  fi
  if [ -n "$failed" ]; then
    printf '%-44s caught by %s (%s, %d s)  [%s]\n' "$name" "$failed" "$how" $((SECONDS - start)) "$what"
  else
    printf '%-44s MISSED (%d s)  [%s]\n' "$name" $((SECONDS - start)) "$what"; missed=1
  fi
done
git -C "$clone" checkout -q -- .
echo "total $((SECONDS - start_all)) s for ${#patches[@]} patches"
exit $missed
