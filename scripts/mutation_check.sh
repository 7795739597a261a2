#!/usr/bin/env bash
# The mutation check (tests/README.md): applies each mutation patch of physics code to a
# scratch clone of the committed tree, rebuilds incrementally, runs the fast suite (the unit,
# convergence and regression layers) and prints, per mutation, "caught" with the tests that
# failed, or "MISSED". Exit status 1 if any mutation is missed or does not build.
#   scripts/mutation_check.sh                      every tests/mutations/*.patch
#   scripts/mutation_check.sh tests/mutations/03-*.patch
#   SCRATCH=/path JOBS=2 scripts/mutation_check.sh
# About 2 minutes per mutation on 2 cores (an incremental build plus the 3-layer suite), plus
# one full build of the scratch clone.
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
scratch="${SCRATCH:-/tmp/xefg-mutants}"
jobs="${JOBS:-2}"
patches=("$@")
if [ ${#patches[@]} -eq 0 ]; then patches=("$repo"/tests/mutations/*.patch); fi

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
cmake -S "$clone" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DXEFG_BUILD_BENCHMARKS=OFF > "$scratch/configure.log" 2>&1 ||
  { echo "configure failed: $scratch/configure.log"; exit 1; }
echo "building the unmutated tree ($build)"
ninja -C "$build" -j "$jobs" > "$scratch/build.log" 2>&1 || { echo "build failed: $scratch/build.log"; exit 1; }

missed=0
for patch in "${patches[@]}"; do
  name="$(basename "$patch" .patch)"
  what="$(head -1 "$patch" | sed 's/^# //')"
  log="$scratch/$name.log"
  git -C "$clone" checkout -q -- .
  if ! git -C "$clone" apply "$patch" 2> "$log"; then
    printf '%-40s DOES NOT APPLY (%s)\n' "$name" "$log"; missed=1; continue
  fi
  if ! ninja -C "$build" -j "$jobs" >> "$log" 2>&1; then
    printf '%-40s DOES NOT BUILD (%s)\n' "$name" "$log"; missed=1; continue
  fi
  (cd "$build" && ctest -L 'unit|convergence|regression' -j "$jobs" --timeout 600) >> "$log" 2>&1
  failed="$(sed -n 's/^[[:space:]]*[0-9]\+ - \([^ ]*\) (.*)$/\1/p' "$log" | head -4 | paste -sd ' ')"
  if [ -n "$failed" ]; then
    printf '%-40s caught by %s  [%s]\n' "$name" "$failed" "$what"
  else
    printf '%-40s MISSED  [%s]\n' "$name" "$what"; missed=1
  fi
done
git -C "$clone" checkout -q -- .
exit $missed
